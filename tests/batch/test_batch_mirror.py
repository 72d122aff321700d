"""The fast engine, the plain mirror (tests/batch_mirror.py) and the scalar
machine, held equal with ==.

The mirror is the listing read into int64 numpy with no shortcuts; the
scalar Machine is the port the golden replay checks. The mirror is held
equal to the Machine on samples, and the fast Batch equal to the mirror
over every RND state for the whole census session.
"""

import numpy as np
import pytest

from asn import Machine
from asn.batch import Batch
from asn.census import APPENDIX_A, run_session
from support import batch_mirror as mirror
from support.lanes1982 import batch_states, configurations, scalar_machine, scalar_state

FIELDS = ("rnd", "start", "goal", "c", "std", "stepsize", "r")


def mirror_states(m) -> list[dict]:
    arrays = mirror.state(m)
    return [{k: v[i].tolist() for k, v in arrays.items()} for i in range(len(m.rnd))]


def assert_same(batch: Batch, m, rows=slice(None)) -> None:
    """Every array of the fast batch equals the mirror's, machine by machine."""
    views = {
        "position": batch.position,
        "weights": batch.weights,
        "x": batch.x,
        "s": batch.s,
        "y": batch.y,
        "rnd": batch.rnd,
        "payoff": batch.payoff,
        "old_payoff": batch.old_payoff,
        "reinforcement": batch.reinforcement,
    }
    for name, ours in mirror.state(m).items():
        theirs = views[name][rows]
        assert ours.shape == theirs.shape, name
        differ = np.flatnonzero((ours != theirs).reshape(len(theirs), -1).any(axis=1))
        assert not len(differ), f"{name} differs for machines {differ[:10]}"


# -- the mirror against the scalar machine -------------------------------------


def test_the_mirror_equals_the_scalar_machine_on_random_configurations():
    """Hundreds of configurations (far starts where P wraps, any C, STD,
    STEPSIZE, goal, R), several runs of steps each."""
    cfg = configurations(seed=8, blocks=40)  # 320 machines
    m = mirror.Machines(*(cfg[k] for k in FIELDS))
    scalars = [scalar_machine(*(cfg[k][i] for k in FIELDS)) for i in range(len(cfg["rnd"]))]
    for n in (1, 7, 32):
        mirror.steps(m, n)
        for machine in scalars:
            machine.steps(n)
        assert mirror_states(m) == [scalar_state(s) for s in scalars]


def test_the_mirror_runs_whole_sessions_as_the_scalar_machine():
    """Appendix A's session (learning, then the frozen runs) for three RND
    states; the mirror alone reaches the appendix's position after 2,000."""
    s, rnds = APPENDIX_A, [45974, 0, 65535]
    m = mirror.Machines(rnds, s.start, (0, 0, 0), s.c, s.std, 1, s.r)
    mirror.init(m)
    machines = []
    for rnd in rnds:
        machine = Machine(rnd, c=s.c, std=s.std)
        machine.r = s.r
        machine.move_to(*s.start)
        machine.init()
        machines.append(machine)

    def run(n):
        mirror.steps(m, n)
        for machine in machines:
            machine.steps(n)
        assert mirror_states(m) == [scalar_state(machine) for machine in machines]

    done = 0
    for checkpoint in s.learn_steps:
        run(checkpoint - done)
        done = checkpoint
    assert m.pos[:, 0].tolist() == [1, 3, 1]  # Appendix A, step 2000
    m.c[:] = m.std[:] = 0
    for machine in machines:
        machine.c = machine.std = 0
    for start in s.frozen_starts:
        mirror.move_to(m, start)
        for machine in machines:
            machine.move_to(*start)
        run(s.frozen_steps)


# -- the cell that is its own negative, at STD 0 --------------------------------

# start, weights (all), R wanted at the step, and the Y the cells take.
# x = 100 (a joint at 57 or beyond) times R = 8192, -8192 or 24576 wraps to
# -32768, whose negative is itself: a Y of 0 must leave its weights alone.
SELF_NEGATIVE = [
    ((60, 0, 0), 0, 8192, 0),
    ((0, -60, 0), 0, -8192, 0),
    ((0, 0, 90), 0, 24576, 0),
    ((60, 60, -60), 0, 8192, 0),
    ((60, 0, 0), -100, 8192, -100),
    ((60, 0, 0), 100, 8192, 100),
    ((-75, 0, 0), -100, 24576, -100),
]


@pytest.mark.parametrize("start, weight, r, y", SELF_NEGATIVE)
def test_std_0_r_8192_x_100(start, weight, r, y):
    b = Batch([45974], start, std=0)
    m = mirror.Machines([45974], start, (0, 0, 0), 100, 0, 1, 0)
    machine = scalar_machine(45974, start, (0, 0, 0), 100, 0, 1)
    b.weights = np.full((3, 6), weight)
    m.w[...] = weight
    machine.weights = np.full((3, 6), weight)
    # P after the step: the arm moves by Y, so POLD = that P + r gives R = r.
    after = np.array(start) + y // 100
    pold = int(mirror.wrap((after * after).sum() + r))
    b.old_payoff, m.pold[:], machine.pold = pold, pold, pold
    b.steps(1)
    mirror.steps(m, 1)
    machine.steps(1)
    assert b.y.tolist() == [[y] * 3] and b.reinforcement.tolist() == [r]
    assert (b.x == 100).any()
    assert batch_states(b) == mirror_states(m) == [scalar_state(machine)]
    changed = b.weights[0] != weight
    if y == 0:
        assert not changed.any()
    else:
        assert changed[:, b.x[0] == 100].all()


# -- the fast engine against the mirror -------------------------------------------


def test_the_fast_engine_equals_the_mirror_on_random_configurations():
    """The table paths (shared C, STD, STEPSIZE, goal) and the general ones."""
    cfg = configurations(seed=88, blocks=64)
    b = Batch(*(cfg[k] for k in FIELDS[:-1]), r=cfg["r"], chunk=8)
    m = mirror.Machines(*(cfg[k] for k in FIELDS))
    for n in (1, 3, 40):
        b.steps(n)
        mirror.steps(m, n)
        assert_same(b, m)


PART = 16384  # the census in four parts, one a test, so the workers spread them


@pytest.mark.slow
@pytest.mark.parametrize("lo", range(0, 1 << 16, PART))
def test_the_fast_engine_equals_the_mirror_for_the_whole_census(lo):
    """All 65,536 RND states through Appendix A's session, a quarter a test, as
    the census runs it: full state every 250 learning steps, every position of
    every frozen run, and the census's own arrays (run_session)."""
    s = APPENDIX_A
    rnds = np.arange(lo, lo + PART)
    b = Batch(rnds, s.start, c=s.c, std=s.std, r=s.r)
    b.init()
    marks = list(range(250, s.learn_steps[-1] + 1, 250))
    assert set(s.learn_steps) <= set(marks)
    states, done = [], 0
    for mark in marks:
        b.steps(mark - done)
        done = mark
        states.append(b.subset(np.arange(len(b))))  # a copy
    b.c, b.std = 0, 0
    paths = []
    for start in s.frozen_starts:
        b.move_to(start)
        paths.append(b.steps(s.frozen_steps, every=1, record=("position",))["position"])
    census = run_session(rnds, s)

    rows = slice(0, PART)
    m = mirror.Machines(rnds, s.start, (0, 0, 0), s.c, s.std, 1, s.r)
    mirror.init(m)
    done = 0
    for mark, fast in zip(marks, states):
        mirror.steps(m, mark - done)
        done = mark
        assert_same(fast, m, rows)
        if mark in s.learn_steps:
            k = s.learn_steps.index(mark)
            assert (census["position"][k] == m.pos.T).all()
    assert (census["weights"] == np.moveaxis(m.w, 2, 0)).all()
    m.c[:] = m.std[:] = 0
    for f, start in enumerate(s.frozen_starts):
        mirror.move_to(m, start)
        for t in range(s.frozen_steps):
            mirror.steps(m, 1)
            assert (paths[f][t] == m.pos.T).all(), (start, t)
        assert (census["frozen_end"][f] == m.pos.T).all()
    assert_same(b, m, rows)
