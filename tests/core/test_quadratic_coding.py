"""The quadratic coding (``"quadratic"``): u^2/10, u and 1.00 per joint, in which P is linear.

A table of positions and their cells and floats; the weights
(1000, -200 g, g^2) per joint that make v . x the payoff P = sum (p - g)^2
(exactly in float, to within the truncation of u^2/10 in cells); and the
payoff critic's own rule, v += beta (P - v.x) x / |x|^2, learning P from
readings at a fixed set of positions and predicting it at others.
"""

from __future__ import annotations

import random

import numpy as np
import pytest

from asn.core.config import Config
from asn.core.encoders import ENCODER_FORMS, QUADRATIC_SCALE, encode, encode_float
from asn.core.evaluation import Learning, norm_cells

QUADRATIC = ENCODER_FORMS["quadratic"]
PAYOFF = dict(critic=True, critic_kind="payoff", evaluation="every", critic_encoder="quadratic")


def coding(joints: int = 3, arithmetic: str = "fixed") -> Config:
    """The payoff critic's quadratic coding of `joints` joints."""
    coded = Config(joints=joints, arithmetic=arithmetic, **PAYOFF).critic_coding
    assert coded is not None and coded.encoder == "quadratic"
    return coded


def test_the_asn_may_not_take_it():
    """Its inputs leave 0..1.00, which the batch's ASN assumes: the critic's only."""
    with pytest.raises(ValueError, match="^encoder must be one of 'ramps', 'boxes', 'tiles', "):
        Config(encoder="quadratic")
    assert QUADRATIC.critic_only and not ENCODER_FORMS["boxes"].critic_only
    assert Config(**PAYOFF).critic_inputs == 9


# (position, cells): u held in -100..100, then `u u 10 */`, u, 100 per joint
CODES = [
    ((0,), [0, 0, 100]),
    ((3,), [0, 3, 100]),  # 9 / 10 truncates to 0
    ((4,), [1, 4, 100]),
    ((-35,), [122, -35, 100]),
    ((100,), [1000, 100, 100]),
    ((-100,), [1000, -100, 100]),
    ((101,), [1000, 100, 100]),  # held at the workspace's edge
    ((-32768,), [1000, -100, 100]),
    ((7, -10, 55), [4, 7, 100, 10, -10, 100, 302, 55, 100]),
]


@pytest.mark.parametrize("position, cells", CODES)
def test_the_cells_of_a_position(position, cells):
    config = coding(len(position))
    assert encode(config, position) == cells
    array = QUADRATIC.array(config, np.array(position).reshape(-1, 1))
    assert array.ravel().tolist() == cells and array.dtype == np.int16


@pytest.mark.parametrize("position, cells", CODES)
def test_the_floats_are_the_cells_unscaled_and_untruncated(position, cells):
    config = coding(len(position), "float")
    u = [min(max(p, -100), 100) for p in position]
    want = [f for ui in u for f in (ui * ui / 1000, ui / 100, 1.0)]
    assert encode_float(config, [float(p) for p in position]).tolist() == pytest.approx(want)
    assert QUADRATIC_SCALE == 10


def test_the_cells_hold_without_wrap_over_the_workspace():
    """Every input at most 1000, and N (sum of `x x 100 */`) of three joints in a cell."""
    config = coding()
    edges = [(p, q, r) for p in (-100, 0, 100) for q in (-100, 100) for r in (-100, 99)]
    for position in edges:
        xs = encode(config, position)
        assert max(abs(x) for x in xs) <= 1000
        assert norm_cells(xs) == sum(x * x // 100 for x in xs) <= 30600


def ideal_weights(goal) -> list[int]:
    """v with v . x = sum (u - g)^2: 1000 on u^2/10, -200 g on u, g^2 on 1.00."""
    return [w for g in goal for w in (100 * QUADRATIC_SCALE, -200 * g, g * g)]


def payoff(position, goal) -> int:
    return sum((p - g) ** 2 for p, g in zip(position, goal, strict=True))


# (position, goal): P stays a cell
HELD = [
    ((0, 0, 0), (0, 0, 0)),
    ((10, 10, 10), (0, 0, 0)),
    ((-3, 2, 1), (0, 0, 0)),
    ((50, 20, -70), (0, 0, 0)),
    ((60, -60, 60), (20, -30, 10)),
    ((-100, 100, 0), (-50, 50, 7)),
    ((1, -1, 99), (1, -1, 99)),
]


def payoff_critic(arithmetic: str) -> Learning:
    return Learning(Config(arithmetic=arithmetic, **PAYOFF))


@pytest.mark.parametrize("position, goal", HELD)
def test_the_payoff_is_linear_in_the_coding(position, goal):
    fixed, floating = payoff_critic("fixed"), payoff_critic("float")
    fixed.v = ideal_weights(goal)
    floating.v = [float(w) for w in ideal_weights(goal)]
    coding = fixed.config.critic_coding
    p = payoff(position, goal)
    cells = encode(coding, position)
    assert p - 10 * len(position) < fixed.predict(cells) <= p  # u^2/10 truncates
    x = encode_float(floating.config.critic_coding, [float(q) for q in position])
    assert floating.predict(list(x)) == pytest.approx(p, abs=1e-9)


def test_the_ideal_weights_are_cells_for_goals_in_the_workspace():
    assert max(abs(w) for w in ideal_weights((-100, 100, 0))) <= 32767


def positions(seed: int, count: int) -> list[tuple[int, int, int]]:
    rng = random.Random(seed)
    return [tuple(rng.randint(-100, 100) for _ in range(3)) for _ in range(count)]


def learned_errors(encoder: str, arithmetic: str, sweeps: int, **sizes) -> list[float]:
    """Readings of P at 40 positions, `sweeps` times over; |v.x - P| at 20 others."""
    goal = (20, -30, 10)
    config = Config(
        critic=True,
        critic_kind="payoff",
        evaluation="every",
        critic_encoder=encoder,
        arithmetic=arithmetic,
        **sizes,
    )
    critic, coding = Learning(config), config.critic_coding

    def x(position):
        if arithmetic == "fixed":
            return encode(coding, position)
        return list(encode_float(coding, [float(p) for p in position]))

    for _ in range(sweeps):
        for position in positions(1, 40):
            critic.learn_payoff(payoff(position, goal), x(position))
    return [abs(critic.predict(x(q)) - payoff(q, goal)) for q in positions(2, 20)]


def test_the_float_critic_learns_to_predict_p():
    errors = learned_errors("quadratic", "float", 200)
    assert max(errors) < 1e-3  # P is 3,000 to 20,000 here


def test_boxes_do_not_predict_p_where_they_did_not_read_it():
    errors = learned_errors("boxes", "float", 200, boxes=20)
    assert np.mean(errors) > 1000


def test_the_fixed_critic_learns_p_to_within_its_truncations():
    """In cells a step of v under one unit truncates to 0: v stops short."""
    errors = learned_errors("quadratic", "fixed", 200)
    assert np.mean(errors) < 100 and max(errors) < 300
    assert max(errors) > 10  # not the float's
