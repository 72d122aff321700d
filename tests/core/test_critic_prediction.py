"""The payoff critic (``critic_kind="payoff"``): it learns to predict P, and
its prediction stands in for P between readings.

Hand-worked steps of asn.core.evaluation's rule, fixed and float: on a
reading v += beta (P - v.x) x / |x|^2 (in cells: `P p - beta 100 */`, then
`x N */` with N the sum of `x x 100 */`); on any other step R = POLD - v.x
and POLD = v.x.
"""

from __future__ import annotations

import io

import pytest

from asn.core.config import Config
from asn.core.encoders import encode
from asn.core.evaluation import Learning, norm_cells
from asn.core.machine import Machine

PAYOFF = dict(evaluation="every", eval_every=2, critic=True, critic_kind="payoff")


def learning(arithmetic="fixed", **options) -> Learning:
    return Learning(Config(joints=1, arithmetic=arithmetic, **{**PAYOFF, **options}))


# (options, x, v before, P, v after): one reading, in cells
READINGS = [
    # boxes: one input on, N = 100; the prediction moves beta of its error
    (dict(critic_encoder="boxes", boxes=5), [0, 0, 0, 100, 0], [0] * 5, 900, [0, 0, 0, 450, 0]),
    (
        dict(critic_encoder="boxes", boxes=5),
        [0, 0, 0, 100, 0],
        [0, 0, 0, 450, 0],
        1600,
        [0, 0, 0, 1025, 0],
    ),
    # toward zero: -7 * 50 / 100 is -3
    (dict(critic_encoder="boxes", boxes=2), [100, 0], [0, 0], -7, [-3, 0]),
    # beta 100: the whole error
    (dict(critic_encoder="boxes", boxes=2, beta=100), [0, 100], [5, 10], 70, [5, 70]),
    # tiles 2 x 3 at 0: two inputs of 50, N = 50; each moves 50 * 50 / 50
    (
        dict(critic_encoder="tiles", tilings=2, tiles=3),
        [0, 50, 0, 0, 50, 0],
        [0] * 6,
        100,
        [0, 50, 0, 0, 50, 0],
    ),
    # P - v.x wraps (-32000 - 32700 is 836), and so does v (32700 + 418)
    (dict(critic_encoder="boxes", boxes=1), [100], [32700], -32000, [-32418]),
    # the ASN's own ramps: N = 12 * 12 / 100 + 38 * 38 / 100 = 1 + 14
    (dict(), [12, 38], [0, 0], 150, [60, 190]),
]


@pytest.mark.parametrize("options, x, v, p, after", READINGS)
def test_a_reading_moves_the_prediction_by_beta_of_its_error(options, x, v, p, after):
    critic = learning(**options)
    critic.v = list(v)
    assert critic.stand_in(7, p, 123, True, x) == (7, 123)  # R and POLD: the schedule's
    assert critic.v == after


@pytest.mark.parametrize("options, x, v, p, after", READINGS[:5])
def test_the_float_variant_keeps_the_fractions(options, x, v, p, after):
    critic = learning("float", **options)
    critic.v = [float(vi) for vi in v]
    xs = [xi / 100 for xi in x]
    beta = options.get("beta", 50) / 100
    error = p - sum(vi * xi for vi, xi in zip(critic.v, xs, strict=True))
    norm = sum(xi * xi for xi in xs)
    expected = [vi + beta * error * xi / norm for vi, xi in zip(critic.v, xs, strict=True)]
    critic.stand_in(7.0, float(p), 1.5, True, xs)
    assert critic.v == pytest.approx(expected, rel=1e-12)


# (v, x, POLD, R after, POLD after): a step with no reading
STAND_INS = [
    ([0, 0, 0, 450, 0], [0, 0, 0, 100, 0], 900, 450, 450),
    ([0, 0, 0, 450, 0], [0, 100, 0, 0, 0], 900, 900, 0),  # an unvisited box predicts 0
    ([30, 20], [12, 38], 40, 30, 10),  # 30 * 12 / 100 + 20 * 38 / 100 = 3 + 7
    ([-32768], [100], 1, -32767, -32768),  # POLD - v.x wraps
]


@pytest.mark.parametrize("v, x, pold, r, estimate", STAND_INS)
def test_between_readings_the_prediction_stands_in_for_p(v, x, pold, r, estimate):
    critic = learning(critic_encoder="boxes", boxes=len(x)) if len(x) != 2 else learning()
    critic.v = list(v)
    assert critic.stand_in(5, 999, pold, False, x) == (r, estimate)
    assert critic.v == v  # nothing learns without a reading


def test_float_stand_in():
    critic = learning("float", critic_encoder="tiles", tilings=2, tiles=3)
    critic.v = [0.0, 50.0, 0.0, 0.0, 30.0, 0.0]
    assert critic.stand_in(0.0, 9.0, 100.0, False, [0, 0.5, 0, 0, 0.5, 0]) == (60.0, 40.0)


@pytest.mark.parametrize(
    "x, n", [([100, 0, 100], 200), ([25] * 4, 24), ([1] * 50, 1), ([], 1), ([33, 33, 33], 30)]
)
def test_the_norm_is_the_sum_of_x_x_100_star_slash_at_least_one(x, n):
    assert norm_cells(x) == n


def machine(**options) -> Machine:
    m = Machine(out=io.StringIO(), **options)
    m.move_to(10, 10, 10)
    m.init()
    m.c, m.std = 100, 200
    return m


@pytest.mark.parametrize("arithmetic", ["fixed", "float"])
def test_a_machine_between_readings(arithmetic):
    m = machine(
        evaluation="every",
        eval_every=5,
        critic=True,
        critic_kind="payoff",
        critic_encoder="boxes",
        boxes=10,
        arithmetic=arithmetic,
    )
    for _ in range(60):
        pold, v = m.pold, list(m.learning.v)
        m.step()
        coding = m.config.critic_coding
        x = encode(coding, [int(p) for p in m.position])
        if m.nsteps % 5:
            scale = 100 if arithmetic == "fixed" else 1
            estimate = sum(vi * xi / scale for vi, xi in zip(v, x, strict=True)) / (
                1 if arithmetic == "fixed" else 100
            )
            assert m.pold == pytest.approx(estimate)
            assert m.r == pytest.approx(pold - estimate)
            assert m.learning.v == v
        else:
            assert m.pold == m.p
    assert any(m.learning.v)


def test_with_a_reading_every_step_the_actions_are_1982s():
    critic = machine(critic=True, critic_kind="payoff", critic_encoder="tiles")
    plain = machine()
    critic.steps(300)
    plain.steps(300)
    assert critic.position == plain.position
    assert [list(r) for r in critic.network.w] == [list(r) for r in plain.network.w]
    assert any(critic.learning.v)


def test_the_critic_weights_survive_save_and_restore(tmp_path):
    m = machine(evaluation="every", critic=True, critic_kind="payoff", critic_encoder="boxes")
    m.steps(40)
    m.save(tmp_path / "m.json")
    back = Machine.restore(tmp_path / "m.json", out=io.StringIO())
    assert back.learning.v == m.learning.v and len(m.learning.v) == 15


@pytest.mark.parametrize(
    "options, message",
    [
        (dict(critic_kind="payoff"), "critic_kind 'payoff' needs critic=True"),
        (
            dict(critic=True, critic_kind="payoff", evaluation="goal"),
            "critic_kind 'payoff' needs evaluation 'every-step', 'every', not 'goal'",
        ),
        (
            dict(critic=True, critic_encoder="boxes"),
            "critic_encoder 'boxes' needs critic_kind 'payoff'",
        ),
        (dict(critic_kind="td"), "critic_kind must be one of 'ace', 'payoff', not 'td'"),
        (
            dict(critic_encoder="cmac"),
            "critic_encoder must be one of 'inputs', 'boxes', 'tiles', 'quadratic', not 'cmac'",
        ),
    ],
)
def test_an_impossible_critic_is_one_line(options, message):
    with pytest.raises(ValueError) as error:
        Config(**options)
    assert str(error.value) == message


@pytest.mark.parametrize(
    "options, inputs",
    [
        (dict(), 0),
        (dict(critic=True), 6),
        (dict(critic=True, critic_kind="payoff"), 6),
        (dict(critic=True, critic_kind="payoff", critic_encoder="boxes", boxes=20), 60),
        (dict(critic=True, critic_kind="payoff", critic_encoder="tiles", goal_inputs=True), 60),
    ],
)
def test_the_critic_inputs(options, inputs):
    assert Config(**options).critic_inputs == inputs
