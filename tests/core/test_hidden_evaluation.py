"""The two-layer ASN (hidden=H) with the evaluation schedules and the critic.

The schedule's R (every K steps, only at the goal, delayed by D) drives
both layers' UPDATE-WS, and TRACES runs only on the steps the schedule
reads, as on the one-layer machine. Step by step, for a one-joint machine
with two hidden elements and weights set by hand: the steps without a
reading leave both layers alone, and every weight of both layers moves by
block 306's `*E` steps, written out here, with the R the schedule gives
(computed here from the recorded payoffs and positions, not by
asn.core.evaluation). The critic reads the encoded inputs, the hidden layer's
X, and its R_hat drives both layers: one step written out. Then Batch ==
Machine over random configurations (fixed exactly, float64 with ``==`` as
the other float tests), several hundred steps, chunked; SAVE/RESTORE
resuming exactly; each layer's own traces, by hand; a shell
session.
"""

import io
import json
import random

import pytest

from asn import Machine
from asn.batch import Batch
from asn.core.config import Config
from asn.core.plant import FloatArm
from asn.shell.repl import Output, run_lines
from asn.words.vocabulary import AsnForth
from support.general_lanes import assert_same, batch, machines, random_options, random_run

SCHEDULES = [
    {"evaluation": "every", "eval_every": 3},
    {"evaluation": "goal", "goal_radius": 12},
    {"evaluation": "delayed", "delay": 2},
]


# == step by step, block 306's arithmetic written out ================================


def _cell(n: int) -> int:
    return (n + 0x8000) % 0x10000 - 0x8000


def _star_slash(a: int, b: int, c: int) -> int:
    """`a b c */`: 32-bit product, quotient toward zero, wrapped to a cell."""
    product = a * b
    quotient = abs(product) // abs(c)
    return _cell(quotient if (product < 0) == (c < 0) else -quotient)


def _updated(w, x, y, r: int, c: int):
    """Block 306's UPDATE-WS by hand: w + ((x y 100 */) R *) C 10000 */, all cells."""
    return [
        [
            _cell(wji + _star_slash(_cell(_star_slash(xi, yj, 100) * r), c, 10000))
            for wji, xi in zip(row, x, strict=True)
        ]
        for row, yj in zip(w, y, strict=True)
    ]


def _layers(m: Machine):
    return (
        [row[:] for row in m.hidden.w],
        m.hidden.x[:],
        m.hidden.y[:],
        [row[:] for row in m.network.w],
        m.network.x[:],
        m.network.y[:],
    )


def _hand_machine(**schedule) -> Machine:
    m = Machine(4242, joints=1, hidden=2, **schedule)
    m.hidden_weights = [[30, -20], [-10, 40]]
    m.weights = [[25, -35]]
    m.set_goal(5)
    m.move_to(40)
    return m


def test_every_k_learns_only_on_its_readings_in_both_layers():
    m = _hand_machine(evaluation="every", eval_every=3)
    readings = 0
    for _ in range(12):
        last_reading = m.pold
        before = _layers(m)
        m.step()
        if m.nsteps % 3:
            assert m.r == 0 and m.pold == last_reading
            assert _layers(m)[0] == before[0] and _layers(m)[3] == before[3]
        else:
            readings += 1
            assert m.r == _cell(last_reading - m.p) and m.pold == m.p
            hw, hx, hy, w, x, y = _layers(m)
            assert x == hy
            assert hw == _updated(before[0], hx, hy, m.r, m.c)
            assert w == _updated(before[3], x, y, m.r, m.c)
    assert readings == 4 and m.hidden.w != [[30, -20], [-10, 40]]


def test_the_delayed_r_is_the_1982_r_of_d_steps_before_in_both_layers():
    m = _hand_machine(evaluation="delayed", delay=2)
    payoffs, rs = [m.p], []
    for _ in range(10):
        before = _layers(m)
        m.step()
        payoffs.append(m.p)
        rs.append(m.r)
        assert m.pold == m.p  # TRACES after every step
        hw, hx, hy, w, x, y = _layers(m)
        assert hw == _updated(before[0], hx, hy, m.r, m.c)
        assert w == _updated(before[3], x, y, m.r, m.c)
    changes = [payoffs[t - 1] - payoffs[t] for t in range(1, 11)]  # R of 1982, by step
    assert rs == [0, 0] + changes[:8]
    assert any(rs)


def test_the_goal_schedule_pays_both_layers_at_the_goal_and_outside():
    m = _hand_machine(evaluation="goal", goal_radius=34)  # the goal region is -29..39
    seen = set()
    for _ in range(40):
        before = _layers(m)
        m.step()
        distance = abs(m.last_position[0] - 5)
        expected = 100 if distance <= 34 else (-100 if abs(m.last_position[0]) > 150 else 0)
        assert m.r == expected
        seen.add(expected)
        hw, hx, hy, w, x, y = _layers(m)
        assert hw == _updated(before[0], hx, hy, m.r, m.c)
        assert w == _updated(before[3], x, y, m.r, m.c)
    assert 100 in seen and 0 in seen


def test_a_start_outside_the_workspace_is_a_failure_for_both_layers():
    m = Machine(7, joints=1, hidden=3, evaluation="goal", goal_radius=0)
    m.move_to(300)
    before = _layers(m)
    m.step()
    assert m.r == -100 and abs(m.last_position[0]) > 150
    hw, hx, hy, w, x, y = _layers(m)
    assert hw == _updated(before[0], hx, hy, -100, m.c)
    assert w == _updated(before[3], x, y, -100, m.c)


def _ramps(p: int) -> list[int]:
    """SENSE's two inputs of one joint: `p -100 75 */ 25 + CLAMP`, `p 100 75 */ 25 + CLAMP`."""
    return [min(100, max(0, 25 + _star_slash(p, sign, 75))) for sign in (-100, 100)]


def _predict(v, x) -> int:
    """p = v . x: the wrapped sum of `v x 100 */`."""
    total = 0
    for vi, xi in zip(v, x, strict=True):
        total = _cell(total + _star_slash(vi, xi, 100))
    return total


@pytest.mark.parametrize("schedule", [{}, {"evaluation": "every", "eval_every": 2}])
def test_the_critic_reads_the_hidden_layers_x_and_drives_both_layers(schedule):
    m = _hand_machine(critic=True, beta=60, gamma=90, critic_trace=70, **schedule)
    m.learning.v = [40, -30]
    m.learning.xbar = [500, 1200]
    for _ in range(4):
        before = _layers(m)
        v, xbar, pold, start = m.learning.v[:], m.learning.xbar[:], m.pold, m.last_position[0]
        m.step()
        x, x_next = _ramps(start), _ramps(m.last_position[0])
        assert m.hidden.x == x  # the critic's x(t) is the hidden layer's X
        reading = not schedule or m.nsteps % 2 == 0
        r = _cell(pold - m.p) if reading else 0
        xbar = [_cell(b + xi * 30) for b, xi in zip(xbar, x, strict=True)]
        r_hat = _cell(_cell(r + _star_slash(_predict(v, x_next), 90, 100)) - _predict(v, x))
        v = [
            _cell(vi + _star_slash(_star_slash(b, 60, 100), r_hat, 10000))
            for vi, b in zip(v, xbar, strict=True)
        ]
        assert m.r == r_hat
        assert m.learning.v == v
        assert m.learning.xbar == [_star_slash(b, 70, 100) for b in xbar]
        hw, hx, hy, w, x_out, y = _layers(m)
        assert hw == _updated(before[0], hx, hy, r_hat, m.c)
        assert w == _updated(before[3], x_out, y, r_hat, m.c)
    assert m.learning.v != [40, -30]


# == Batch == Machine over random configurations ===================================


def hidden_schedule_options(rng: random.Random, arithmetic: str) -> dict:
    """A random general configuration with a hidden layer and a schedule."""
    options = random_options(rng, arithmetic)
    if arithmetic == "float":
        options["joints"] = min(options["joints"], 7)  # see tests/test_batch_evaluation.py
    options["hidden"] = rng.randint(1, 8)
    if rng.random() < 0.5:
        options.update(
            critic=True,
            beta=rng.randint(0, 100),
            gamma=rng.randint(0, 100),
            critic_trace=rng.randint(0, 99),
        )
    if rng.random() < 0.5:
        options["trace"] = rng.randint(1, 99)
    learns = "critic" in options or "trace" in options
    schedules = ["every", "goal", "delayed"] + (["every-step"] if learns else [])
    options["evaluation"] = rng.choice(schedules)
    options["eval_every"] = rng.randint(2, 9)
    options["goal_radius"] = rng.randint(0, 60)
    options["delay"] = rng.randint(1, 6)
    if rng.random() < 0.3:
        options["obstacle"] = [
            sorted([rng.randint(-60, 60), rng.randint(-60, 60)]) for _ in range(options["joints"])
        ]
    return options


def assert_same_layers(b, ms) -> None:
    """Both layers, the variables, the delay's queue and the critic, machine by machine."""
    assert_same(b, ms)
    for k, m in enumerate(ms):
        where = f"machine {k}"
        assert b.hidden_weights[k].tolist() == [list(row) for row in m.hidden.w], where
        assert b.hidden_x[k].tolist() == list(m.hidden.x), where
        assert b.hidden_s[k].tolist() == list(m.hidden.s), where
        assert b.hidden_y[k].tolist() == list(m.hidden.y), where
        learned = m.learning.to_dict()
        assert b.queue[k].tolist() == learned["queue"], where
        assert b.critic_weights[k].tolist() == learned["v"], where
        assert b.critic_traces[k].tolist() == learned["xbar"], where
        assert b.eligibility[k].tolist() == learned["e"], where
        assert b.hidden_eligibility[k].tolist() == learned.get("he", []), where
        assert len(learned["v"]) == (m.config.inputs if m.config.critic else 0), where


def _run_and_compare(seed: int, arithmetic: str) -> None:
    rng = random.Random(50_000 + seed)
    options = hidden_schedule_options(rng, arithmetic)
    run = random_run(rng, options, rng.randint(1, 5))
    b = batch(run, options, chunk=rng.choice([1, 2, 3, 4096]))
    assert isinstance(b, Batch)
    ms = machines(run, options)
    for n in (rng.randint(150, 300), rng.randint(1, 20)):  # the state carries over
        b.steps(n)
        for m in ms:
            m.steps(n)
        assert_same_layers(b, ms)


def test_the_float_payoff_squares_as_the_batch_does():
    """EVAL's (p - g)**2 went through C's pow, which rounds 2574.1736**2 one bit away
    from the product the batch forms; long float runs reach such positions."""
    d = 2532.1736 + 42
    assert d**2 != d * d  # the case itself
    arm = FloatArm(config=Config(joints=2, arithmetic="float"))
    arm.set_goal(-42, 3)
    arm.move_to(2532.1736, 10.5)
    assert arm.eval() == d * d + 7.5 * 7.5
    b = Batch([1], (0, 0), (-42, 3), joints=2, arithmetic="float")
    b._pos[...] = [[2532.1736], [10.5]]
    b.eval()
    assert b.payoff[0] == arm.eval()


@pytest.mark.parametrize("seed", range(40))
def test_random_configurations_fixed(seed):
    _run_and_compare(seed, "fixed")


@pytest.mark.parametrize("seed", range(20))
def test_random_configurations_float(seed):
    _run_and_compare(1000 + seed, "float")


@pytest.mark.parametrize("schedule", [*SCHEDULES, {"critic": True}])
@pytest.mark.parametrize("arithmetic", ["fixed", "float"])
def test_the_words_between_runs(schedule, arithmetic):
    options = {"hidden": 5, "arithmetic": arithmetic, **schedule}
    run = random_run(random.Random(3), options, 4)
    b, ms = batch(run, options, chunk=3), machines(run, options)
    for word in ("steps", "init", "steps", "move_to", "steps", "set_goal", "steps"):
        if word == "steps":
            b.steps(37)
            for m in ms:
                m.steps(37)
        elif word == "init":
            b.init()
            for m in ms:
                m.init()
        elif word == "move_to":
            b.move_to((40, -20, 10))
            for m in ms:
                m.move_to(40, -20, 10)
        else:
            b.set_goal((-10, 30, 0))
            for m in ms:
                m.set_goal(-10, 30, 0)
        assert_same_layers(b, ms)


# == SAVE and RESTORE ==================================================================


@pytest.mark.parametrize(
    "options",
    [
        {"hidden": 4, "evaluation": "every", "eval_every": 7},
        {"hidden": 3, "evaluation": "delayed", "delay": 5},
        {"hidden": 6, "evaluation": "goal", "goal_radius": 40},
        {"hidden": 2, "evaluation": "delayed", "delay": 3, "arithmetic": "float", "joints": 2},
        {
            "hidden": 5,
            "evaluation": "every",
            "eval_every": 4,
            "arithmetic": "float",
            "obstacle": [[0, 5], [-50, 50], [-50, 50]],
        },
        {"hidden": 4, "critic": True},
        {"hidden": 3, "critic": True, "evaluation": "every", "eval_every": 6, "beta": 90},
        {
            "hidden": 2,
            "critic": True,
            "evaluation": "goal",
            "goal_radius": 40,
            "arithmetic": "float",
        },
        {"hidden": 3, "trace": 60},
        {"hidden": 4, "trace": 30, "critic": True, "evaluation": "every", "eval_every": 7},
        {"hidden": 2, "trace": 85, "evaluation": "delayed", "delay": 2, "arithmetic": "float"},
    ],
)
def test_save_restore_resumes_exactly(tmp_path, options):
    m = Machine(91, **options)
    joints = m.config.joints
    m.move_to(*([35] * joints))
    m.steps(25)  # between readings of every 7 and every 4
    path = tmp_path / "m.json"
    m.save(path)
    data = json.loads(path.read_text())
    assert "hidden" in data and "learning" in data
    assert len(data["learning"]["v"]) == (m.config.inputs if m.config.critic else 0)
    assert len(data["learning"]["queue"]) == (m.config.delay if "delay" in options else 0)
    r = Machine.restore(path)
    assert r.config == m.config and r.to_dict() == m.to_dict()
    m.steps(31)
    r.steps(31)
    assert r.to_dict() == m.to_dict()
    assert r.hidden.w == m.hidden.w and any(any(row) for row in r.hidden.w)


def test_every_k_resumes_between_readings(tmp_path):
    """POLD is the last reading in the file, not the last P: the resumed run reads it."""
    m = Machine(5, hidden=3, evaluation="every", eval_every=10)
    m.move_to(50, 50, 50)
    m.steps(14)
    assert m.pold != m.p
    m.save(tmp_path / "m.json")
    r = Machine.restore(tmp_path / "m.json")
    assert (r.p, r.pold, r.nsteps) == (m.p, m.pold, 14)
    for machine in (m, r):
        machine.steps(6)
    assert r.to_dict() == m.to_dict() and r.pold == r.p


# == both layers with traces =========================================================


def _traced(e, w, x, y, r: int, c: int, delta: int):
    """asn.core.evaluation's rule by hand, one layer: e = e delta 100 */ + x y * (100 - delta)
    100 */, then w + (e R 100 */) C 10000 */, all cells."""
    e2 = [
        [
            _cell(_star_slash(eji, delta, 100) + _star_slash(_cell(xi * yj), 100 - delta, 100))
            for eji, xi in zip(row, x, strict=True)
        ]
        for row, yj in zip(e, y, strict=True)
    ]
    w2 = [
        [
            _cell(wji + _star_slash(_star_slash(eji, r, 100), c, 10000))
            for wji, eji in zip(wrow, erow, strict=True)
        ]
        for wrow, erow in zip(w, e2, strict=True)
    ]
    return e2, w2


@pytest.mark.parametrize("delta", [1, 50, 99])
def test_each_layer_learns_from_its_own_traces(delta):
    m = _hand_machine(trace=delta)
    assert m.learning.e == [[0, 0]] and m.learning.he == [[0, 0], [0, 0]]
    he, e = m.learning.he, m.learning.e
    for step in range(6):
        before = _layers(m)
        he_before, e_before = [row[:] for row in he], [row[:] for row in e]
        m.steps(1)
        hw, hx, hy, w, x_out, y = _layers(m)
        assert x_out == hy  # the hidden Y is the output X
        want_he, want_hw = _traced(he_before, before[0], hx, hy, m.r, m.c, delta)
        want_e, want_w = _traced(e_before, before[3], x_out, y, m.r, m.c, delta)
        assert (m.learning.he, hw) == (want_he, want_hw), step
        assert (m.learning.e, w) == (want_e, want_w), step
        he, e = m.learning.he, m.learning.e
    assert any(any(row) for row in he) and any(any(row) for row in e)


@pytest.mark.parametrize(
    "learning",
    [
        {"trace": 50},
        {"trace": 1, "evaluation": "every"},
        {"trace": 99, "critic": True, "evaluation": "goal"},
    ],
)
def test_a_hidden_layer_with_traces_is_built_and_saved(learning, tmp_path):
    m = Machine(hidden=4, **learning)
    assert len(m.learning.he) == 4 and all(len(row) == m.config.inputs for row in m.learning.he)
    assert len(m.learning.e) == 3 and all(len(row) == 4 for row in m.learning.e)
    b = Batch([1, 2], (10, 10, 10), hidden=3, **learning)
    assert b.hidden_eligibility.shape == (2, 3, 6) and b.eligibility.shape == (2, 3, 3)
    m.move_to(20, 20, 20)
    m.steps(5)
    data = m.to_dict()
    assert len(data["learning"]["he"]) == 4
    one_layer = Machine(**learning).to_dict()
    assert "he" not in one_layer["learning"]  # a one-layer file is as it was


def test_a_file_without_the_hidden_traces_is_refused(tmp_path):
    from asn.core.state import StateFileError

    m = Machine(hidden=2, trace=40)
    m.move_to(30, 30, 30)
    m.steps(4)
    path = tmp_path / "m.json"
    m.save(path)
    data = json.loads(path.read_text())
    del data["learning"]["he"]
    path.write_text(json.dumps(data))
    with pytest.raises(StateFileError, match="field 'learning' must name e, v, xbar, queue, he"):
        Machine.restore(path)
    data["learning"]["he"] = [[0] * 6]
    path.write_text(json.dumps(data))
    with pytest.raises(StateFileError, match="field 'he' must hold 2 rows"):
        Machine.restore(path)


@pytest.mark.parametrize(
    "options",
    [dict(hidden=4, **s) for s in SCHEDULES]
    + [
        {"hidden": 32, "evaluation": "every", "eval_every": 1000},
        {"hidden": 1, "evaluation": "every-step"},
        {"hidden": 1, "critic": True},
        {"hidden": 7, "critic": True, "evaluation": "delayed"},
    ],
)
def test_a_hidden_layer_with_a_schedule_or_the_critic_is_built(options):
    config = Config(**options)
    assert config.hidden == options["hidden"] and not config.is_1982
    assert Machine(**options).hidden.cells == options["hidden"]


# == the shell ===========================================================================


def transcript(lines, machine=None):
    buffer = io.StringIO()
    out = Output(buffer)
    f = AsnForth(machine or Machine(), out=out)
    run_lines(f, lines, out)
    return buffer.getvalue(), f


def test_a_shell_session_with_hidden_and_evaluation():
    text, f = transcript(
        [
            "4 HIDDEN ! EVERY-K EVALUATION ! 3 EVAL-EVERY !",
            "HIDDEN ? EVALUATION ? EVAL-EVERY ?",
            "50 TRACE !",
            "VERY-SHORT 10 10 10 MOVE-TO 20 STEPS",
        ]
    )
    assert text.splitlines()[:3] == [
        "OK 4 HIDDEN ! EVERY-K EVALUATION ! 3 EVAL-EVERY !",
        "OK HIDDEN ? EVALUATION ? EVAL-EVERY ?",
        "4 1 3 OK 50 TRACE !",
    ]
    assert "REFUSED" not in text
    assert f.machine.config == Config(hidden=4, evaluation="every", eval_every=3, trace=50)
    m = Machine(hidden=4, evaluation="every", eval_every=3, trace=50)
    m.very_short()
    m.move_to(10, 10, 10)
    m.steps(20)
    assert f.machine.to_dict() == m.to_dict()
    assert f"STEP NUMBER 20 POSITION {' '.join(map(str, m.last_position))} " in text


def test_a_shell_session_with_hidden_and_the_critic():
    text, f = transcript(
        [
            "3 HIDDEN ! 1 CRITIC ! DELAYED EVALUATION ! 2 DELAY ! CRITIC ?",
            "VERY-SHORT -30 40 10 MOVE-TO 15 STEPS SHOW-NET",
        ]
    )
    assert "REFUSED" not in text and "1 OK" in text
    m = Machine(hidden=3, critic=True, evaluation="delayed", delay=2)
    m.very_short()
    m.move_to(-30, 40, 10)
    m.steps(15)
    assert f.machine.to_dict() == m.to_dict() and any(m.learning.v)
    v_row = text.splitlines()[-2]  # SHOW-NET's last line, then OK
    assert v_row.startswith("V ") and [int(v) for v in v_row.split()[1:]] == m.learning.v
    assert len(m.learning.v) == 6  # one per encoded input, not per hidden Y


def test_the_shell_can_go_from_a_schedule_to_a_hidden_layer_and_back():
    text, f = transcript(
        [
            "AT-GOAL EVALUATION ! 9 GOAL-RADIUS ! 6 HIDDEN !",
            "HIDDEN ? EVALUATION ? GOAL-RADIUS ?",
            "0 HIDDEN ! 1 CRITIC ! CRITIC ? HIDDEN ?",
            "2 HIDDEN ! 5 TRACE !",
            "HIDDEN ? TRACE ?",
        ]
    )
    assert "6 2 9 OK" in text and "1 0 OK" in text
    assert "REFUSED" not in text and text.endswith("2 5 OK \n")
    assert f.machine.config == Config(
        evaluation="goal", goal_radius=9, critic=True, hidden=2, trace=5
    )


@pytest.mark.parametrize("seed", range(12))
def test_random_configurations_with_both_layers_traced(seed):
    """Shorter runs, every one traced: fixed, and float every third."""
    rng = random.Random(77_000 + seed)
    arithmetic = "float" if seed % 3 == 2 else "fixed"
    options = {**hidden_schedule_options(rng, arithmetic), "trace": rng.randint(1, 99)}
    run = random_run(rng, options, rng.randint(1, 4))
    b = batch(run, options, chunk=rng.choice([1, 2, 4096]))
    ms = machines(run, options)
    for n in (rng.randint(20, 60), rng.randint(1, 9)):
        b.steps(n)
        for m in ms:
            m.steps(n)
        assert_same_layers(b, ms)
    assert b.hidden_eligibility.any() and b.eligibility.any()


@pytest.mark.parametrize("arithmetic", ["fixed", "float"])
def test_a_zero_action_adds_nothing_to_either_trace(arithmetic):
    """STD 0 and zero weights: every S + noise is 0, so every Y is 0 and the
    traces stay 0 (x y is 0 however large x is), in the batch as in Machine."""
    options = {"hidden": 3, "trace": 40, "arithmetic": arithmetic}
    b = Batch([5, 6], (30, -30, 30), std=0, **options)
    b.steps(3)
    m = Machine(5, std=0, **options)
    m.move_to(30, -30, 30)
    m.steps(3)
    assert list(m.hidden.y) == [0, 0, 0] and list(m.network.y) == [0, 0, 0]
    assert m.learning.he == [[0] * 6] * 3 and m.learning.e == [[0] * 3] * 3
    for k in range(2):
        assert b.hidden_eligibility[k].tolist() == m.learning.he
        assert b.eligibility[k].tolist() == m.learning.e
        assert b.hidden_weights[k].tolist() == [list(row) for row in m.hidden.w]
