"""The batch engine against the scalar machine, machine by machine, with ==."""

import os
import subprocess
import sys

import numpy as np
import pytest

from asn import Machine, Random
from asn.batch import Batch, arrays
from asn.batch.arrays import c_float_exact, exactness, gauss_table, spread_table
from asn.batch.lane1982 import Lane1982
from asn.core.fixedpoint import cell
from support.lanes1982 import (
    BLOCK,
    STEPS,
    batch_states,
    configurations,
    configured_batch,
    scalar_machine,
    scalar_state,
    scalar_twin,
)


def test_a_thousand_configurations_equal_the_scalar_machine():
    cfg = configurations(seed=1982)
    b = configured_batch(cfg)
    b.steps(STEPS)
    got = batch_states(b)
    wrapped = 0
    for i in range(len(b)):
        m = scalar_twin(cfg, i)
        m.steps(STEPS)
        assert got[i] == scalar_state(m), f"machine {i}"
        error = np.array(m.position) - np.array(m.goal)
        wrapped += int((error * error).sum()) != m.p
    assert len(b) >= 1000
    assert wrapped > 50  # far-out starts did reach wrapped payoffs


def test_long_runs_stay_equal_to_the_scalar_machine():
    """The 25-step table above, over a whole session's length for a few blocks."""
    cfg = configurations(seed=2500, blocks=2)
    b = configured_batch(cfg)
    b.steps(2500)
    got = batch_states(b)
    for i in range(len(b)):
        m = scalar_twin(cfg, i)
        m.steps(2500)
        assert got[i] == scalar_state(m), f"machine {i}"


def test_chunking_does_not_change_the_result():
    cfg = configurations(seed=7, blocks=6)
    args = [cfg[k] for k in ("rnd", "start", "goal", "c", "std", "stepsize")]
    runs = []
    for chunk in (1, 5, 8, 1000):
        b = Batch(*args, chunk=chunk)
        b.steps(9)
        runs.append(batch_states(b))
    assert all(run == runs[0] for run in runs)


@pytest.mark.parametrize("rnd", [45974, 0, 12345])
def test_appendix_a_learning_phase_equals_the_scalar_machine(rnd):
    b = Batch([rnd], (10, 10, 10), r=13)
    b.init()
    m = Machine(rnd)
    m.r = 13
    m.move_to(10, 10, 10)
    m.init()
    for n in (10, 90, 900, 1000):
        b.steps(n)
        m.steps(n)
        assert batch_states(b)[0] == scalar_state(m)
    assert b.nsteps == m.nsteps == 2000


def test_appendix_a_results_table():
    b = Batch(45974, (10, 10, 10), r=13)
    b.init()
    for n in (10, 90, 900, 1000):
        b.steps(n)
    assert b.position.tolist() == [[1, 3, 1]]
    b.c, b.std = 0, 0
    ends = []
    for start in [(50, 20, -70), (-80, 5, -65), (10, 70, -55), (60, 60, 60), (70, -2, -55)]:
        b.move_to(start)
        b.steps(100)
        ends.append(tuple(b.position[0]))
    assert ends == [(0, 2, -3), (0, 3, -3), (0, 2, -3), (0, 2, -3), (0, 3, -3)]


def test_a_cell_that_is_its_own_negative():
    """x R * = -32768 with a negative Y: the update adds V, not -V."""
    pold = np.arange(-32768, 32768)
    b = Batch(np.full(len(pold), 45974), (10, 10, 10), chunk=4096)
    b.old_payoff = pold
    b.steps(1)
    x, r = b.x, b.reinforcement
    u = ((x * r[:, None] + 32768) & 65535) - 32768
    hit = np.flatnonzero((u == -32768).any(axis=1) & (b.y < 0).any(axis=1))
    assert len(hit) >= 4
    rng = np.random.default_rng(0)
    for i in list(hit) + list(rng.integers(0, len(b), 40)):
        m = scalar_machine(45974, (10, 10, 10), (0, 0, 0), 100, 200, 1)
        m.pold = int(pold[i])
        m.step()
        assert batch_states(b.subset([i]))[0] == scalar_state(m), i


def test_init_keeps_r_p_pold_and_rnd_and_resets_the_rest():
    b = Batch([1, 2], start=(5, -5, 7), goal=(1, 1, 1), r=13)
    b.steps(3)
    before = b.rnd, b.reinforcement, b.payoff
    b.init()
    assert (b.rnd == before[0]).all() and (b.reinforcement == before[1]).all()
    assert (b.goal == 0).all() and (b.weights == 0).all() and (b.y == 0).all()
    assert (b.payoff == b.old_payoff).all()
    assert (b.payoff == (b.position**2).sum(axis=1)).all()  # EVAL to goal 0 0 0
    assert b.nsteps == 0
    m = scalar_machine(1, (5, -5, 7), (1, 1, 1), 100, 200, 1, r=13)
    m.steps(3)
    m.init()
    assert batch_states(b)[0] == scalar_state(m)


def test_move_to_and_set_goal_take_one_or_per_machine_values():
    b = Batch([1, 2, 3])
    b.move_to([[1, 2, 3], [40000, 0, 0], [0, 0, -1]])
    assert b.position.tolist() == [[1, 2, 3], [40000 - 65536, 0, 0], [0, 0, -1]]
    assert b.payoff.tolist() == b.old_payoff.tolist()
    b.set_goal((1, 1, 1))
    assert b.goal.tolist() == [[1, 1, 1]] * 3
    b.eval()
    assert b.payoff.tolist()[0] == 0 + 1 + 4


def test_steps_runs_at_least_once_and_counts():
    b = Batch([5, 6], (10, 10, 10))
    b.steps(0)
    b.steps(-3)
    assert b.nsteps == 2
    m = scalar_machine(6, (10, 10, 10), (0, 0, 0), 100, 200, 1)
    m.steps(0)
    m.steps(-3)
    assert batch_states(b)[1] == scalar_state(m)


@pytest.mark.parametrize(
    "n, runs",
    [
        (1, 1),
        (0, 1),
        (-3, 1),
        (-40000, 1),
        (32767, 32767),
        (32768, 32768),
        (40000, 40000),
        (65536, 65536),
        (100000, 100000),
    ],
)
def test_steps_takes_any_python_int(monkeypatch, n, runs):
    """n > 0 runs n steps, of any size (no 16-bit wrap: that is the reader's)."""
    told = []
    monkeypatch.setattr(Lane1982, "run", lambda lane, total, every, out, lo, hi: told.append(total))
    b = Batch([5, 6], (10, 10, 10), chunk=1)
    b.steps(n)
    assert told == [runs, runs]  # each chunk is told the whole run
    assert b.nsteps == cell(runs)


def test_recording_matches_stepping_one_at_a_time():
    b1 = Batch(np.arange(20), (30, -20, 10), chunk=7)
    b2 = Batch(np.arange(20), (30, -20, 10), chunk=7)
    rec = b1.steps(12, every=3, record=("position", "payoff", "reinforcement", "distance2"))
    rows = []
    for t in range(1, 13):
        b2.steps(1)
        if t % 3 == 0:
            rows.append((b2.position, b2.payoff, b2.reinforcement))
    assert rec["position"].shape == (4, 20, 3)
    for k, (pos, p, r) in enumerate(rows):
        assert (rec["position"][k] == pos).all()
        assert (rec["payoff"][k] == p).all() and (rec["reinforcement"][k] == r).all()
        assert (rec["distance2"][k] == (pos**2).sum(axis=1)).all()
    assert b1.steps(2) is None


def test_subset_and_weights_setter():
    b = Batch(np.arange(10), (10, 10, 10))
    b.steps(5)
    sub = b.subset([7, 2])
    assert sub.rnd.tolist() == [b.rnd[7], b.rnd[2]]
    assert (sub.weights == b.weights[[7, 2]]).all()
    sub.weights = np.ones((3, 6))
    assert (sub.weights == 1).all() and not (b.weights[[7, 2]] == 1).all()
    mask = b.rnd % 2 == 0
    assert len(b.subset(mask)) == int(mask.sum())


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"rnd": [1, 2], "start": np.zeros((3, 3))}, "disagree"),
        ({"rnd": 1, "start": (1, 2)}, "shape"),
        ({"rnd": 1, "c": np.zeros((2, 2))}, "one value per machine"),
    ],
)
def test_bad_arguments(kwargs, message):
    with pytest.raises(ValueError, match=message):
        Batch(**kwargs)


def test_only_the_3x6_network():
    with pytest.raises(NotImplementedError):
        Batch(1, cells=2)


def test_unknown_record_field():
    with pytest.raises(ValueError, match="cannot record"):
        Batch(1).steps(1, every=1, record=("speed",))


def test_tables_equal_the_scalar_random_source():
    spread, after = spread_table()
    rng = np.random.default_rng(3)
    for state in list(rng.integers(0, 1 << 16, 200)) + [0, 65535, 45974]:
        r = Random(int(state))
        assert [r.gauss(100) for _ in range(3)] == spread[:, state].tolist()
        assert r.state == after[state]
    for std in (200, 0, 20, -7, 32767):
        table = gauss_table(std).view(np.int16).reshape(-1, 4)
        for state in rng.integers(0, 1 << 16, 50):
            r = Random(int(state))
            assert [r.gauss(std) for _ in range(3)] == table[state, :3].tolist()


def test_the_float32_shortcuts_are_exact_for_every_cell():
    assert exactness() == {"sense": True, "cellnc": True}


@pytest.mark.parametrize(
    "c, exact",
    [(100, True), (10, True), (1, True), (512, True), (-100, True), (999, False), (9999, False)],
)
def test_float32_update_is_used_only_where_exact(c, exact):
    assert c_float_exact(c) is exact


@pytest.mark.parametrize(
    "exact",
    [
        {"sense": False, "cellnc": False},
        {"sense": False, "cellnc": True},
        {"sense": True, "cellnc": False},
    ],
)
def test_a_failed_exactness_check_falls_back_to_the_integer_path(monkeypatch, exact):
    """Force the float32 checks to fail: the integer `*/` gives the same machines."""
    monkeypatch.setenv("ASN_ENGINE", "numpy")  # the checks are the numpy lane's
    cfg = configurations(seed=32, blocks=16)
    args = [cfg[k] for k in ("rnd", "start", "goal", "c", "std", "stepsize")]
    fast = Batch(*args, r=cfg["r"], chunk=BLOCK)
    fast.steps(30)
    monkeypatch.setattr(arrays, "exactness", lambda: dict(exact))
    monkeypatch.setattr(arrays, "c_float_exact", lambda c: False)
    slow = Batch(*args, r=cfg["r"], chunk=BLOCK)
    lane = Lane1982(slow, 0, BLOCK)
    assert (lane.ramps.float, lane.cellnc_float) == (exact["sense"], exact["cellnc"])
    assert not lane.update.c_float
    slow.steps(30)
    assert batch_states(slow) == batch_states(fast)


@pytest.mark.parametrize("engine, checks", [("numpy", "1"), ("", None)])
def test_the_exactness_check_runs_on_first_use(engine, checks):
    """Importing the engine checks nothing; the numpy lane's first chunk does, once;
    the compiled step (where built) never does."""
    script = (
        "import asn.batch as b; n = b.arrays.exactness.cache_info;"
        "before = n().misses; x = b.Batch([1, 2]); after = n().misses;"
        "x.steps(3); print(before, after, n().misses, b.step_engine())"
    )
    env = dict(os.environ, ASN_ENGINE=engine)
    done = subprocess.run(
        [sys.executable, "-c", script], capture_output=True, text=True, check=True, env=env
    )
    before, after, misses, ran = done.stdout.split()
    if checks is None:
        checks = "1" if ran == "numpy" else "0"
    assert [before, after, misses] == ["0", "0", checks]


def test_the_shared_tables_are_read_only():
    """The cached tables serve every batch of a process: none can be changed."""
    spread, after = spread_table()
    for table in (spread, after, gauss_table(200), arrays.spread_packed()):
        assert not table.flags.writeable
        with pytest.raises(ValueError):
            table[0] = 1


def test_progress_is_told_machine_steps_after_each_chunk():
    told = []
    Batch(np.arange(10), chunk=4).steps(3, progress=lambda done, total: told.append((done, total)))
    assert told == [(12, 30), (24, 30), (30, 30)]


def test_a_fresh_batch_holds_what_a_fresh_machine_holds():
    """R 0 by default, RND wrapped to 16 bits on store, as Machine's setters do."""
    b = Batch([7, 8], start=(3, 4, 5), goal=(1, -1, 2))
    m = scalar_machine(8, (3, 4, 5), (1, -1, 2), 100, 200, 1)
    assert batch_states(b)[1] == scalar_state(m)
    assert b.reinforcement.tolist() == [0, 0]
    b.rnd = [70000, -1]
    m.rnd = -1
    assert b.rnd.tolist() == [70000 - 65536, 65535] and m.rnd == 65535
    plain = Batch([8])  # every default
    assert batch_states(plain)[0] == scalar_state(
        scalar_machine(8, (0, 0, 0), (0, 0, 0), 100, 200, 1)
    )
    assert (plain.goal.tolist(), plain.c.tolist(), plain.std.tolist(), plain.stepsize.tolist()) == (
        [[0, 0, 0]],
        [100],
        [200],
        [1],
    )


def test_distance2_is_measured_from_the_goal():
    goal = np.array([3, -40, 25])
    b = Batch(np.arange(6), (10, 10, 10), goal)
    rec = b.steps(4, every=2, record=("position", "distance2"))
    want = ((rec["position"].astype(np.int64) - goal) ** 2).sum(axis=-1)
    assert (rec["distance2"] == want).all() and want.min() > 0


@pytest.mark.parametrize("c", [32, 160, 4000])  # C/gcd(C, 10000) = 2, 2, 2
def test_a_c_whose_float_numerator_is_two(c):
    b = Batch([11, 12], (40, -30, 20), c=c)
    b.steps(20)
    for i, rnd in enumerate((11, 12)):
        m = scalar_machine(rnd, (40, -30, 20), (0, 0, 0), c, 200, 1)
        m.steps(20)
        assert batch_states(b)[i] == scalar_state(m)


def test_recorded_arrays_have_their_types():
    rec = Batch(np.arange(3), (10, 10, 10)).steps(2, every=1, record=RECORD_ALL)
    types = {name: rec[name].dtype for name in RECORD_ALL}
    assert types == {
        "position": np.int16,
        "payoff": np.int16,
        "reinforcement": np.int16,
        "distance2": np.float64,
    }


RECORD_ALL = ("position", "payoff", "reinforcement", "distance2")


@pytest.mark.parametrize("goal", [(0, 7, -3), (0, 0, 5), (4, 0, 0), (0, 0, 0)])
def test_a_goal_off_the_origin_in_any_joint_is_evaluated(goal):
    """EVAL skips the goal only when all of it is 0: x 0 with y or z not counts it."""
    b = Batch([45974, 1], start=(10, 10, 10), goal=goal)
    ms = [scalar_machine(rnd, (10, 10, 10), goal, 100, 200, 1) for rnd in (45974, 1)]
    b.steps(20)
    for m in ms:
        m.steps(20)
    assert batch_states(b) == [scalar_state(m) for m in ms]
