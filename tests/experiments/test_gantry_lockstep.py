"""The gantry experiment's runs stepped together equal the scalar Machine's, run by run.

`run_session` (one Machine, one plant) is the reference; `run_sessions`
steps many machines on the 1982 lane's numpy words with a gantry each, and
`crude_runs` runs the crude arm on the batch engine. Every sensed position,
the weights, the lag and a refusal's words must be the reference's. Needs
MuJoCo for the gantry (skipped without it).
"""

import importlib.util
import os
from concurrent.futures import Executor, Future

import pytest

from asn.census import APPENDIX_A
from asn.core.plant import CartesianManipulator
from asn.experiments import gantry as lab

if not os.environ.get("DISPLAY"):
    os.environ.setdefault("MUJOCO_GL", "egl")
needs_mujoco = pytest.mark.skipif(
    importlib.util.find_spec("mujoco") is None, reason="the gantry needs mujoco"
)

SHORT = APPENDIX_A.replace(learn_steps=(30, 60), frozen_steps=8)
RNDS = [45974, 29590, 13206]


def _reference(rnds, settle, session):
    from asn.plants.gantry import Gantry

    return [lab.run_session(r, Gantry(settle=settle), session) for r in rnds]


def _fields(run):
    return (run.rnd, run.learning, run.frozen, run.weights, run.lag, run.refused)


@needs_mujoco
@pytest.mark.parametrize(
    "settle, session, what",
    [
        (0.1, SHORT, "tracks the crude arm"),
        (0.02, SHORT, "lags"),
        (0.004, SHORT.replace(learn_steps=(40,)), "lags more"),
        (0.002, APPENDIX_A.replace(learn_steps=(900,), frozen_steps=8), "learns beyond the travel"),
        (0.005, APPENDIX_A.replace(learn_steps=(200,)), "runs frozen beyond the travel"),
        (0.1, SHORT.replace(start=(151, 0, 0)), "starts beyond the travel"),
        (
            0.1,
            SHORT.replace(frozen_starts=((50, 20, -70), (160, 0, 0), (10, 70, -55))),
            "a frozen start beyond the travel",
        ),
    ],
)
def test_the_runs_stepped_together_are_the_machines_own(settle, session, what):
    together = lab.run_sessions(RNDS, settle, session)
    alone = _reference(RNDS, settle, session)
    assert [_fields(r) for r in together] == [_fields(r) for r in alone], what


@needs_mujoco
def test_the_cases_above_happen():
    beyond = lab.run_sessions(RNDS[:1], 0.002, APPENDIX_A.replace(learn_steps=(900,)))[0]
    assert beyond.refused.startswith("step 834: gantry: ACT to 36 151 132 is beyond")
    assert len(beyond.learning) == 833 and beyond.weights is None and beyond.frozen == []
    frozen = lab.run_sessions(RNDS[:1], 0.005, APPENDIX_A.replace(learn_steps=(200,)))[0]
    assert frozen.refused.startswith("step 371: gantry: ACT to -151 4 -65 is beyond")
    assert [len(path) for path in frozen.frozen] == [100, 70]
    start = lab.run_sessions(RNDS[:1], 0.1, SHORT.replace(start=(151, 0, 0)))[0]
    assert start.refused.startswith("step 1: gantry: MOVE-TO to 151 0 0 is beyond")
    assert start.learning == [] and start.weights is None
    starts = SHORT.replace(frozen_starts=((50, 20, -70), (160, 0, 0)))
    late = lab.run_sessions(RNDS[:1], 0.1, starts)[0]
    assert late.refused == "step 69: gantry: MOVE-TO to 160 0 0 is beyond the travel of " + (
        "+-150 counts; refused"
    )
    assert len(late.frozen) == 1 and late.weights is not None
    assert lab.run_sessions(RNDS[:1], 0.004, SHORT)[0].lag > 0


def test_the_crude_runs_on_the_batch_are_the_machines_own():
    session = SHORT  # two checkpoints: learning runs to the last
    batch = lab.crude_runs(RNDS, session)
    alone = [lab.run_session(r, CartesianManipulator(), session) for r in RNDS]
    assert [_fields(r) for r in batch] == [_fields(r) for r in alone]
    assert all(isinstance(p, tuple) for r in batch for p in r.learning + r.frozen[0])
    assert [len(r.learning) for r in batch] == [60, 60, 60]


@needs_mujoco
def test_a_copy_of_a_gantry_moves_on_its_own():
    from asn.plants.gantry import Gantry

    g = Gantry(settle=0.01)
    g.move_to(10, 10, 10)
    twin, fresh = g.copy(), Gantry(settle=0.01)
    fresh.move_to(10, 10, 10)
    for moves in [(1, -1, 0), (1, 1, 1), (0, -1, 1)]:
        twin.act(moves)
        fresh.act(moves)
    assert twin.data.qpos.tolist() == fresh.data.qpos.tolist()
    assert twin.data.qvel.tolist() == fresh.data.qvel.tolist()
    assert twin.setpoint == fresh.setpoint == [12, 9, 12]
    assert g.setpoint == [10, 10, 10] and g.sense() == (10, 10, 10)
    assert g.data.ctrl.tolist() == [0.01, 0.01, 0.01] != twin.data.ctrl.tolist()
    assert len(twin.trail) == len(g.trail) + 3 and twin.model is g.model


class _Recorder(Executor):
    """Runs each task as it is submitted, keeping the tasks in order."""

    def __init__(self):
        self.tasks = []

    def submit(self, fn, /, *args, **kwargs):
        self.tasks.append(args[0])
        future = Future()
        future.set_result(fn(*args, **kwargs))
        return future


@needs_mujoco
def test_the_runs_are_tasks_on_the_executor_longest_first(monkeypatch):
    monkeypatch.setattr(lab, "PIECE", 2)
    rnds, settles = RNDS, (0.005, 0.1, 0.02)
    executor = _Recorder()
    session = SHORT.replace(learn_steps=(20,))
    kept = {}
    on_it = lab.experiment(rnds, settles, session=session, executor=executor, keep=kept)
    assert on_it == lab.experiment(rnds, settles, session=session)
    assert [_fields(r) for r in kept["crude"]] == [_fields(r) for r in lab.crude_runs(rnds, session)]
    for settle in settles:  # the pieces put back in the sample's order
        alone = lab.run_sessions(rnds, settle, session)
        assert [_fields(r) for r in kept[settle]] == [_fields(r) for r in alone]
    plants = [(t[1], t[0]) for t in executor.tasks]
    assert plants == [
        (0.1, (45974, 29590)),  # cost 2 runs x (50 MuJoCo steps + 4)
        (0.1, (13206,)),  # 54
        (0.02, (45974, 29590)),  # 2 x (10 + 4)
        (0.02, (13206,)),  # 14
        (0.005, (45974, 29590)),  # 2 x (2 + 4)
        (0.005, (13206,)),  # 6
        (None, (45974, 29590)),
        (None, (13206,)),
    ]
    costs = [lab._cost(t) for t in executor.tasks]
    assert costs == sorted(costs, reverse=True) and costs[-1] == 0


@pytest.mark.parametrize(
    "settle, runs, cost",
    [
        (None, 3, 0.0),
        (0.1, 1, 2500 * 54),
        (0.1, 2, 2 * 2500 * 54),
        (0.002, 1, 2500 * 5),
        (0.0005, 1, 2500 * 5),  # an ACT is at least one MuJoCo step
    ],
)
def test_a_tasks_cost(settle, runs, cost):
    assert lab._cost((tuple(range(runs)), settle, APPENDIX_A)) == cost
