"""Infrequent evaluation, eligibility traces and the adaptive critic (asn.core.evaluation).

Tables worked by hand (the expected cells are computed in the comments,
`*/` truncating toward zero), each schedule on a table, the machine's
step with them (rollback, SAVE/RESTORE, ZERO-NET, reconfigured), the
shell's words and SHOW-NET's V row. The 1982 configuration's
bit-exactness is held by tests/test_golden.py and tests/original/; here,
only that it never builds the new state and writes the same file.
"""

import io
import json
import math

import numpy as np
import pytest

from asn import Machine
from asn.core.config import Config
from asn.core.evaluation import Learning, reads
from asn.core.plant import PlantError
from asn.core.state import StateFileError
from asn.pole.ace import Critic
from asn.shell.repl import Output, run_lines
from asn.words.vocabulary import AsnForth

# == the critic's step, by hand ==================================================
# One joint (two inputs), beta 50, gamma 95, lambda 80 (BSA83's), v = [300, -200].
#   step 1: x = [25, 25], x' = [24, 26], r = 100
#     xbar = 0 + 20*25 = [500, 500]
#     p(t-1) = 300*25/100 + -200*25/100 = 75 - 50 = 25
#     p(t)   = 300*24/100 + -200*26/100 = 72 - 52 = 20
#     R_hat  = 100 + 20*95/100 - 25 = 100 + 19 - 25 = 94
#     v += (500*50/100 = 250) * 94 / 10000 = 2.35 -> 2:  [302, -198]
#     xbar = 500*80/100 = [400, 400]
#   step 2: x = [24, 26], x' = [23, 27], r = -40
#     xbar = [400 + 480, 400 + 520] = [880, 920]
#     p(t-1) = 7248/100 -> 72, -5148/100 -> -51: 21
#     p(t)   = 6946/100 -> 69, -5346/100 -> -53: 16
#     R_hat  = -40 + 1520/100 (15) - 21 = -46
#     v += 440*-46/10000 = -2.024 -> -2, 460*-46/10000 = -2.116 -> -2: [300, -200]
#     xbar = [704, 736]
#   step 3: x = x' = [0, 100], r = 0
#     xbar = [704, 736 + 2000] = [704, 2736]
#     p(t-1) = p(t) = -200;  R_hat = 0 + -19000/100 (-190) + 200 = 10
#     v += 352*10/10000 = 0.352 -> 0, 1368*10/10000 = 1.368 -> 1: [300, -199]
#     xbar = [563.2 -> 563, 2188.8 -> 2188]
CRITIC_TABLE = [
    ([25, 25], [24, 26], 100, 94, [302, -198], [400, 400]),
    ([24, 26], [23, 27], -40, -46, [300, -200], [704, 736]),
    ([0, 100], [0, 100], 0, 10, [300, -199], [563, 2188]),
]


def test_the_critic_learns_as_worked_by_hand():
    learning = Learning(Config(joints=1, critic=True))
    learning.v = [300, -200]
    for x, x_next, r, r_hat, v, xbar in CRITIC_TABLE:
        assert learning.criticize(r, x, x_next) == r_hat
        assert (learning.v, learning.xbar) == (v, xbar)


def test_the_critic_cells_wrap_as_forth_cells():
    learning = Learning(Config(joints=1, critic=True, beta=100, gamma=0, critic_trace=0))
    learning.v = [32767, 0]
    # xbar = 100*100 = 10000; p(t-1) = 32767; R_hat = 20000 - 32767 = -12767
    # v0 += 10000*100/100 * -12767 / 10000 = -12767
    assert learning.criticize(20000, [100, 0], [0, 0]) == -12767
    assert learning.v == [32767 - 12767, 0]
    # R_hat = -30000 - 20000 wraps to 15536; v0 = 20000 + 15536 wraps to -30000
    assert learning.criticize(-30000, [100, 0], [0, 0]) == 15536
    assert learning.v == [-30000, 0]
    learning.v = [32767, 32767]  # p = 32767 + 32767 wraps to -2
    assert learning.predict([100, 100]) == -2


def test_the_float_critic_is_bsa83s_ace():
    """The same steps as asn.pole.ace.Critic (numpy dots), to rounding."""
    config = Config(joints=2, critic=True, arithmetic="float", beta=30, gamma=90, critic_trace=70)
    learning = Learning(config)
    ace = Critic(4, beta=0.3, gamma=0.9, lam=0.7)
    rng = np.random.default_rng(5)
    for _ in range(20):
        x, x_next = rng.random(4), rng.random(4)
        r = float(rng.normal() * 10)
        expected = ace.step(x, r, x_next, terminal=False)
        assert learning.criticize(r, x.tolist(), x_next.tolist()) == pytest.approx(expected)
        assert learning.v == pytest.approx(ace.v.tolist())
        assert learning.xbar == pytest.approx(ace.xbar.tolist())


# == the traces, by hand ===========================================================
# One cell, two inputs, delta = 50 hundredths.
#   step 1: x = [25, 75], y = 100, R = 20, C = 100
#     x*y = [2500, 7500];  fresh = *50/100 = [1250, 3750];  e = [1250, 3750]
#     dw = (1250*20/100 = 250)*100/10000 = 2.5 -> 2, (750)*100/10000 = 7.5 -> 7
#   step 2: x = [30, 70], y = -100, R = -10, C = 100
#     fresh = [-1500, -3500];  e = [625 - 1500, 1875 - 3500] = [-875, -1625]
#     dw = (8750/100 -> 87)*100/10000 -> 0,  (16250/100 -> 162)*100/10000 -> 1
#   step 3: x = [30, 70], y = 0, R = -10, C = 1000
#     e = [-437.5 -> -437, -812.5 -> -812]
#     dw = (4370/100 -> 43)*1000/10000 -> 4,  (8120/100 -> 81)*1000/10000 -> 8
TRACE_TABLE = [
    ([25, 75], 100, 20, 100, [1250, 3750], [2, 7]),
    ([30, 70], -100, -10, 100, [-875, -1625], [2, 8]),
    ([30, 70], 0, -10, 1000, [-437, -812], [6, 16]),
]


def test_the_traces_learn_as_worked_by_hand():
    learning = Learning(Config(joints=1, trace=50))
    w = [[0, 0]]
    for x, y, r, c, e, weights in TRACE_TABLE:
        learning.update_ws(w, x, [y], r, c)
        assert (learning.e, w) == ([e], [weights])


def test_the_traces_cells_truncate_and_wrap():
    # delta 1: e = 0 + 10000*99/100 = 9900
    #   R 300, C 10000: 9900*300/100 = 29700, *10000/10000 = 29700
    learning = Learning(Config(joints=1, trace=1))
    w = [[0, 0]]
    learning.update_ws(w, [100, 0], [100], 300, 10000)
    assert (learning.e, w) == ([[9900, 0]], [[29700, 0]])
    # e = 9900*1/100 (99) + 9900 = 9999; R 400: 9999*400/100 = 39996 wraps to -25540,
    #   C 100: -25540*100/10000 = -255.4 -> -255; w = 29700 - 255
    learning.update_ws(w, [100, 0], [100], 400, 100)
    assert (learning.e, w) == ([[9999, 0]], [[29445, 0]])


def test_float_traces_by_hand():
    learning = Learning(Config(joints=1, trace=50, arithmetic="float"))
    w = [[0.0, 0.0]]
    learning.update_ws(w, [0.25, 0.75], [1.0], 20.0, 100)
    assert learning.e == [[0.125, 0.375]]
    assert w == [[pytest.approx(0.125 * 20 * 0.01), pytest.approx(0.375 * 20 * 0.01)]]
    learning.update_ws(w, [0.5, 0.0], [-1.0], 10.0, 100)
    assert learning.e == [[0.0625 - 0.25, 0.1875]]
    learning.update_ws(w, [0.5, 0.5], [0.0], 10.0, 100)  # y 0: the traces only decay
    assert learning.e == [[(0.0625 - 0.25) / 2, 0.1875 / 2]]


# == the schedules on tables =======================================================
@pytest.mark.parametrize(
    "nsteps, reading",
    [
        (1, False),
        (2, False),
        (3, True),
        (4, False),
        (6, True),
        (999, True),
        (0, True),
        (-32768, False),
        (-32767, True),  # 32768 % 3 == 2, 32769 % 3 == 0
    ],
)
def test_every_k_reads_on_multiples_of_k(nsteps, reading):
    config = Config(evaluation="every", eval_every=3)
    assert reads(config, nsteps) is reading
    r = Learning(config).reinforcement(300, 320, nsteps, (0, 0, 0), (0, 0, 0))
    assert r == (20 if reading else 0)


GOAL_PAYOFF, FAILURE_PAYOFF = 100, -100  # as asn.core.evaluation documents them


@pytest.mark.parametrize(
    "position, goal, radius, r",
    [
        ((5, -5, 0), (0, 0, 0), 5, GOAL_PAYOFF),
        ((6, 0, 0), (0, 0, 0), 5, 0),
        ((0, 0, 0), (0, 0, 0), 0, GOAL_PAYOFF),
        ((1, 0, 0), (0, 0, 0), 0, 0),
        ((101, 0, 0), (0, 0, 0), 5, FAILURE_PAYOFF),
        ((0, -101, 0), (0, 0, 0), 5, FAILURE_PAYOFF),
        ((100, -100, 100), (0, 0, 0), 5, 0),
        ((101, 0, 0), (100, 0, 0), 5, GOAL_PAYOFF),  # at the goal first
        ((30000, 0, 0), (-30000, 0, 0), 100, FAILURE_PAYOFF),  # unwrapped difference
    ],
)
def test_the_goal_schedule(position, goal, radius, r):
    learning = Learning(Config(evaluation="goal", goal_radius=radius))
    assert learning.reinforcement(10, 99, 1, position, goal) == r
    floats = Learning(Config(evaluation="goal", goal_radius=radius, arithmetic="float"))
    shifted = tuple(p + 0.5 * (p > 0) - 0.5 * (p < 0) for p in position)
    expected = floats.reinforcement(10.0, 99.0, 1, position, goal)
    assert expected == float(r) and type(expected) is float
    if r == FAILURE_PAYOFF:
        assert floats.reinforcement(10.0, 99.0, 1, shifted, goal) == r


def test_the_delayed_schedule():
    learning = Learning(Config(evaluation="delayed", delay=2))
    # the 1982 R's: 320-300 = 20, 300-310 = -10, 310-305 = 5, 305-305 = 0
    payoffs = [(300, 320), (310, 300), (305, 310), (305, 305)]
    got = [learning.reinforcement(p, pold, 1, (), ()) for p, pold in payoffs]
    assert got == [0, 0, 20, -10]
    assert learning.queue == [5, 0]


def test_the_float_schedules_are_unwrapped():
    every = Learning(Config(evaluation="every", eval_every=2, arithmetic="float"))
    assert every.reinforcement(40000.5, 0.25, 2, (), ()) == -40000.25
    assert every.reinforcement(40000.5, 0.25, 3, (), ()) == 0.0
    late = Learning(Config(evaluation="delayed", delay=1, arithmetic="float"))
    assert late.queue == [0.0]
    assert late.reinforcement(-32768.0, 1.0, 1, (), ()) == 0.0
    assert late.queue == [32769.0]
    assert Learning(Config(arithmetic="float", trace=1)).reinforcement(3.0, 1.5, 1, (), ()) == -1.5


def test_the_1982_change_wraps_as_reinf_does():
    learning = Learning(Config(evaluation="delayed", delay=1))
    learning.reinforcement(-32768, 1, 1, (), ())
    assert learning.queue == [-32767]  # 1 - -32768 = 32769 wraps


# == the machine's step ============================================================
def test_every_k_keeps_pold_between_readings_on_a_machine():
    m = Machine(evaluation="every", eval_every=4)
    m.move_to(10, 10, 10)
    m.init()
    last = m.p
    for step in range(1, 13):
        m.step()
        if step % 4:
            assert (m.r, m.pold) == (0, last)
        else:
            assert m.r == last - m.p and m.pold == m.p
            last = m.p


def test_every_step_through_the_learning_is_the_1982_machine():
    """evaluation "every-step" with the critic off and no traces is 1982 itself,
    and a critic of gamma 0 and beta 0 gives R_hat = R - v.x = R (v stays 0)."""
    plain, other = Machine(7), Machine(7, critic=True, beta=0, gamma=0)
    for m in (plain, other):
        m.move_to(10, 10, 10)
        m.init()
        m.steps(60)
    assert other.learning.v == [0] * 6
    assert (other.position, other.r, other.network.w) == (plain.position, plain.r, plain.network.w)


def test_delay_shifts_the_1982_reinforcement():
    plain, late = Machine(11, c=0), Machine(11, c=0, evaluation="delayed", delay=3)
    rs = {id(plain): [], id(late): []}
    for m in (plain, late):
        m.move_to(10, 10, 10)
        m.init()
        for _ in range(10):
            m.step()
            rs[id(m)].append(m.r)
    assert rs[id(late)] == [0, 0, 0] + rs[id(plain)][:7]


def test_the_critic_sees_the_position_act_left():
    """R_hat = R + gamma p(x(t+1)) - p(x(t)): x(t+1) encodes the position ACT left."""
    from asn.core.encoders import ramps

    m = Machine(3, critic=True)
    m.move_to(20, -10, 5)
    m.init()
    v = [100, 200, -300, 400, 50, -60]
    m.learning.v = v[:]
    before, pold = ramps((20, -10, 5)), m.p
    m.step()
    after = ramps(m.last_position)

    def p(x):  # v x 100 */, toward zero, by hand
        return sum(int(vi * xi / 100) for vi, xi in zip(v, x))

    assert m.r == (pold - m.p) + int(p(after) * 95 / 100) - p(before)
    m.step()
    assert m.network.x == after  # the next SENSE reads the same inputs


def test_a_failed_step_leaves_the_learning_as_it_was():
    m = Machine(evaluation="delayed", delay=3, critic=True, trace=40)
    m.move_to(10, 10, 10)
    m.init()
    m.steps(7)
    before = m.to_dict()
    learned = m.learning.snapshot()

    def broken():
        raise PlantError("the wire is cut")

    m.show_state = broken  # after REINF and UPDATE-WS have run
    with pytest.raises(PlantError):
        m.step()
    after = m.to_dict()
    assert m.learning.snapshot() == learned
    before.pop("position"), after.pop("position")  # the plant moved; the machine did not
    assert after == before


def test_zero_net_and_reconfigured_empty_the_learning():
    m = Machine(evaluation="delayed", delay=2, critic=True, trace=30)
    m.move_to(10, 10, 10)
    m.init()
    m.steps(20)
    assert any(m.learning.v) and any(any(row) for row in m.learning.e)
    fresh = m.reconfigured(beta=20)
    assert (fresh.learning.v, fresh.learning.queue) == ([0] * 6, [0, 0])
    m.zero_net()
    assert m.learning.to_dict() == {
        "e": [[0] * 6] * 3,
        "v": [0] * 6,
        "xbar": [0] * 6,
        "queue": [0, 0],
    }


def test_the_1982_machine_builds_no_learning():
    m = Machine(eval_every=7, delay=3, beta=10)  # sizes no option uses
    assert m.learning is None and m.config.is_1982
    assert "learning" not in m.to_dict() and "learning" not in Machine().to_dict()


# == SAVE / RESTORE ================================================================
ROUND_TRIPS = [
    dict(evaluation="every", eval_every=5),
    dict(evaluation="goal", goal_radius=20),
    dict(evaluation="delayed", delay=4),
    dict(trace=90),
    dict(critic=True),
    dict(critic=True, trace=80, evaluation="every", eval_every=3, joints=2, encoder="boxes"),
    dict(critic=True, trace=60, evaluation="delayed", delay=2, arithmetic="float"),
    dict(critic=True, evaluation="goal", goal_inputs=True, actuator="velocity", arithmetic="float"),
]


@pytest.mark.parametrize("options", ROUND_TRIPS)
def test_save_restore_resumes_exactly(tmp_path, options):
    m = Machine(4321, **options)
    joints = m.config.joints
    m.set_goal(*([15] * joints))
    m.move_to(*([-25] * joints))
    m.init()
    m.steps(33)
    path = tmp_path / "m.json"
    m.save(path)
    r = Machine.restore(path)
    assert r.config == m.config and r.learning.to_dict() == m.learning.to_dict()
    m.steps(40)
    r.steps(40)
    assert r.to_dict() == m.to_dict()


BAD_FILES = [
    (lambda d: d.pop("learning"), "field 'learning' must name e, v, xbar, queue"),
    (lambda d: d["learning"].update(v=[0] * 5), "field 'v' must be a list of 6"),
    (lambda d: d["learning"].update(queue=[]), "field 'queue' must be a list of 2"),
    (lambda d: d["learning"].update(e=[[0] * 6]), "field 'e' must hold 3 rows"),
    (lambda d: d["learning"]["e"][0].__setitem__(0, 40000), "field 'e' must be an integer"),
    (lambda d: d["learning"].update(xbar="no"), "field 'xbar' must be a list"),
    (
        lambda d: d["config"].update(critic=False, trace=0, evaluation="every-step"),
        "field 'learning' belongs to another configuration",
    ),
]


@pytest.mark.parametrize("damage, message", BAD_FILES)
def test_a_bad_learning_field_is_refused(damage, message):
    m = Machine(critic=True, trace=10, evaluation="delayed", delay=2)
    data = json.loads(json.dumps(m.to_dict()))
    damage(data)
    with pytest.raises(StateFileError, match=message):
        Machine.from_dict(data)


# == refusals ======================================================================
@pytest.mark.parametrize(
    "options, message",
    [
        (
            dict(evaluation="sometimes"),
            "evaluation must be one of 'every-step', 'every', 'goal', 'delayed', not 'sometimes'",
        ),
        (dict(eval_every=1), "eval_every must be an integer in 2..1000, not 1"),
        (dict(eval_every=1001), "eval_every must be an integer in 2..1000, not 1001"),
        (dict(goal_radius=-1), "goal_radius must be an integer in 0..100, not -1"),
        (dict(delay=0), "delay must be an integer in 1..100, not 0"),
        (dict(delay=101), "delay must be an integer in 1..100, not 101"),
        (dict(trace=100), "trace must be an integer in 0..99, not 100"),
        (dict(trace=-1), "trace must be an integer in 0..99, not -1"),
        (dict(critic=1), "critic must be True or False, not 1"),
        (dict(beta=101), "beta must be an integer in 0..100, not 101"),
        (dict(gamma=-1), "gamma must be an integer in 0..100, not -1"),
        (dict(critic_trace=100), "critic_trace must be an integer in 0..99, not 100"),
        (dict(trace=0.5), "trace must be an integer in 0..99, not 0.5"),
    ],
)
def test_an_impossible_option_is_one_line(options, message):
    with pytest.raises(ValueError, match="^" + message.replace(".", r"\.") + "$"):
        Machine(**options)


@pytest.mark.parametrize(
    "options, learns",
    [
        ({}, False),
        (dict(eval_every=5, goal_radius=3, delay=9, beta=1, gamma=2, critic_trace=3), False),
        (dict(evaluation="every"), True),
        (dict(evaluation="goal"), True),
        (dict(evaluation="delayed"), True),
        (dict(trace=1), True),
        (dict(critic=True), True),
    ],
)
def test_which_options_leave_1982(options, learns):
    config = Config(**options)
    assert config.learns_otherwise is learns and config.is_1982 is not learns


# == the shell =====================================================================
def transcript(lines, machine=None):
    buffer = io.StringIO()
    out = Output(buffer)
    f = AsnForth(machine or Machine(), out=out)
    run_lines(f, lines, out)
    return buffer.getvalue(), f


SHELL = [
    (
        [
            "EVALUATION ? EVAL-EVERY ? GOAL-RADIUS ? DELAY ? TRACE ? CRITIC ? BETA ? GAMMA ? "
            "CRITIC-TRACE ?"
        ],
        "0 10 5 1 0 0 50 95 80 OK \n",
    ),
    (["EVERY-STEP . EVERY-K . AT-GOAL . DELAYED ."], "0 1 2 3 OK \n"),
    (["AT-GOAL EVALUATION ! 1 CRITIC ! 90 TRACE ! EVALUATION ? CRITIC ? TRACE ?"], "2 1 90 OK \n"),
    (
        ["4 EVALUATION !"],
        "EVALUATION 4 REFUSED: EVALUATION must be one of EVERY-STEP (0), "
        "EVERY-K (1), AT-GOAL (2), DELAYED (3)\n",
    ),
    (["1 EVAL-EVERY !"], "EVAL-EVERY 1 REFUSED: eval_every must be an integer in 2..1000, not 1\n"),
    (["100 TRACE !"], "TRACE 100 REFUSED: trace must be an integer in 0..99, not 100\n"),
    (["0 DELAY !"], "DELAY 0 REFUSED: delay must be an integer in 1..100, not 0\n"),
]


@pytest.mark.parametrize("lines, end", SHELL)
def test_the_option_words(lines, end):
    text, _ = transcript(lines)
    assert text.endswith(end) or text.endswith(end + "OK \n")


def test_the_option_words_set_the_machine():
    _, f = transcript(
        [
            "EVERY-K EVALUATION ! 25 EVAL-EVERY ! 1 CRITIC ! 40 BETA ! 90 GAMMA !",
            "70 CRITIC-TRACE ! 33 TRACE ! 9 GOAL-RADIUS ! 4 DELAY !",
        ]
    )
    assert f.machine.config == Config(
        evaluation="every",
        eval_every=25,
        critic=True,
        beta=40,
        gamma=90,
        critic_trace=70,
        trace=33,
        goal_radius=9,
        delay=4,
    )


def test_a_refused_option_changes_nothing():
    _, f = transcript(["1 CRITIC ! 10 10 10 MOVE-TO INIT 5 STEPS"])
    before = f.machine.to_dict()
    run_lines(f, ["9 EVALUATION !", "1001 EVAL-EVERY !", "-1 BETA !"], Output(io.StringIO()))
    assert f.machine.to_dict() == before


def test_help_options_lists_the_new_words():
    text, _ = transcript(["HELP-OPTIONS"])
    for word in (
        "EVAL-EVERY",
        "GOAL-RADIUS",
        "DELAY",
        "TRACE",
        "CRITIC",
        "BETA",
        "GAMMA",
        "CRITIC-TRACE",
        "EVALUATION",
    ):
        assert f"\n  {word} " in text
    assert "\n  EVALUATION     EVERY-STEP         one of EVERY-STEP EVERY-K AT-GOAL DELAYED" in text
    assert "\n  CRITIC         0     0 or 1: the adaptive critic's R (BSA83)\n" in text
    assert "\n  CRITIC-TRACE   80    0..99: the critic's input trace decay, hundredths\n" in text
    on, _ = transcript(["1 CRITIC ! HELP-OPTIONS"])
    assert "\n  CRITIC         1     0 or 1" in on


def test_show_net_ends_with_the_critics_v_row():
    m = Machine(critic=True)
    m.learning.v = [12, -3, 0, 450, -32768, 7]
    text, _ = transcript(["SHOW-NET"], m)
    assert text.endswith(
        "              DX     DY     DZ\n"
        "V              12     -3      0    450 -32768      7\nOK \n"
    )
    plain, _ = transcript(["SHOW-NET"])
    assert "\nV " not in plain and plain.endswith("DZ\nOK \n")
    traced, _ = transcript(["SHOW-NET"], Machine(trace=50, evaluation="every"))
    assert traced == plain


def test_the_float_critics_v_row_is_in_payoff_units():
    m = Machine(critic=True, arithmetic="float")
    m.learning.v = [1.4, -2.6, 0.0, 0.0, 100.2, -0.4]
    text, _ = transcript(["SHOW-NET"], m)
    assert text.endswith("V               1     -3      0      0    100      0\nOK \n")


def test_a_critic_machine_is_saved_and_restored_by_the_shell(tmp_path):
    path = tmp_path / "critic"
    _, f = transcript(
        [
            "1 CRITIC ! 50 TRACE ! DELAYED EVALUATION ! 3 DELAY !",
            "10 10 10 MOVE-TO INIT 17 STEPS",
            f"SAVE {path}",
        ]
    )
    saved = f.machine.to_dict()
    _, g = transcript([f"RESTORE {path}"])
    assert g.machine.to_dict() == saved
    assert math.isfinite(g.machine.learning.v[0])


@pytest.mark.parametrize("options", [dict(evaluation="goal"), dict(trace=5), dict(critic=True)])
def test_the_gymnasium_environment_refuses_the_learning_options(options):
    pytest.importorskip("gymnasium")
    from asn.gym import ManipulatorEnv

    with pytest.raises(ValueError, match="^asn/Manipulator-v0's reward is block 306's R"):
        ManipulatorEnv(**options)
