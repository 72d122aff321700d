"""The 1982 ASN on the MuJoCo gantry against the crude simulated arm.

Not in the listing: Appendix A's session (`13 R !`, `10 10 10 MOVE-TO`,
INIT, 2,000 learning STEPS with C 100 and STD 200, then `0 C ! 0 STD !`
and the five frozen runs of 100 STEPS) run by the same :class:`Machine`
from each RND state of a sample, once on block 313-314's crude arm and
once on :class:`asn.plants.gantry.Gantry` for each settling time. The crude arm
moves exactly as ACT says; the gantry's carriages have mass and friction
and get SETTLE seconds to follow their servos, so a carriage may still be
on its way when the next step's SENSE reads the encoders. The measures,
per settling time, over the sample:

- the distance to the goal (Euclidean: the square root of the exact
  payoff, as `asn census` reports it) at each learning checkpoint, and at
  the end of each frozen run;
- *equal* runs: every sensed position of the session, learning and frozen,
  and the weights after learning the same as the crude arm's;
- *lag*: steps at whose end an encoder was not at its set point;
- *divergence*: the first learning step whose sensed position differs from
  the crude arm's (runs that never diverge have none);
- *refused* runs: a set point beyond the gantry's travel ends the run with
  a :class:`PlantError` (the crude arm has no travel); such a run counts in
  no other measure.

:func:`run_session` runs one session on one Machine: the reference, and
what the pictures draw. The experiment runs the same sessions many at a
time (:func:`run_sessions`, :func:`crude_runs`), held equal to it run by
run by the tests.
"""

from __future__ import annotations

import io
import math
from collections.abc import Callable, Sequence
from concurrent.futures import Executor
from dataclasses import dataclass, field

import numpy as np

from asn.batch import Batch
from asn.batch.lane1982 import Lane1982
from asn.cells import cell
from asn.census import APPENDIX_A, TAIL, Session, period
from asn.census.phases import frozen_runs, learn, session_batch
from asn.census.runners import execute
from asn.census.states import cycle_states
from asn.core.machine import APPENDIX_A_RND, Machine
from asn.core.plant import PlantError
from asn.experiments import Experiment

SETTLES = (0.1, 0.025, 0.02, 0.01, 0.005, 0.002)
"""Settling times (simulated seconds per ACT) the experiment compares by default."""
COUNT = 64
"""RND states in the default sample (:func:`asn.census.states.cycle_states`)."""

Progress = Callable[[int, int], None]
"""Told (runs done, runs in all) as the experiment goes."""


@dataclass
class Run:
    """One session on one plant: what it sensed, step by step."""

    rnd: int
    learning: list[tuple[int, ...]] = field(default_factory=list)
    frozen: list[list[tuple[int, ...]]] = field(default_factory=list)
    weights: list[list[int]] | None = None
    lag: int = 0
    refused: str | None = None

    def same_as(self, other: Run) -> bool:
        """Every sensed position and the learned weights equal."""
        return (
            self.refused is None
            and other.refused is None
            and self.learning == other.learning
            and self.frozen == other.frozen
            and self.weights == other.weights
        )

    def divergence(self, other: Run) -> int | None:
        """The first learning step (from 1) whose position differs, or None."""
        for step, (a, b) in enumerate(zip(self.learning, other.learning, strict=False), start=1):
            if a != b:
                return step
        return None


def _lagging(plant, sensed: Sequence[int] | None = None) -> bool:
    """Whether an encoder is not at its set point (never, on the crude arm):
    `sensed`, the plant's SENSE just read, or a SENSE now."""
    setpoint = getattr(plant, "setpoint", None)
    if setpoint is None:
        return False
    return list(plant.sense() if sensed is None else sensed) != list(setpoint)


def _step(m: Machine, run: Run) -> tuple[int, ...]:
    m.step()
    run.lag += _lagging(m.plant)
    return m.position


def _learning(m: Machine, run: Run, session: Session) -> None:
    """`13 R !`, MOVE-TO the start, INIT, the learning STEPS; the weights kept."""
    m.r = session.r
    m.move_to(*session.start)
    m.init()
    for _ in range(session.learn_steps[-1]):
        run.learning.append(_step(m, run))
    run.weights = m.weights.tolist()


def _frozen(m: Machine, run: Run, session: Session) -> None:
    """`0 C ! 0 STD !`, then each frozen run: MOVE-TO its start, its STEPS."""
    m.c = 0
    m.std = 0
    for start in session.frozen_starts:
        m.move_to(*start)
        path: list[tuple[int, ...]] = []
        run.frozen.append(path)
        for _ in range(session.frozen_steps):
            path.append(_step(m, run))


def run_session(
    rnd: int, plant, session: Session = APPENDIX_A, *, between: Callable[[], None] | None = None
) -> Run:
    """The session from RND state `rnd` on `plant`, every sensed position kept.

    `between()` is called after learning, before the frozen runs. A
    PlantError ends the run, said in :attr:`Run.refused`.
    """
    run = Run(int(rnd))
    m = Machine(int(rnd), plant=plant, c=session.c, std=session.std)
    try:
        _learning(m, run, session)
        if between is not None:
            between()
        _frozen(m, run, session)
    except PlantError as e:
        run.refused = f"step {m.nsteps + 1}: {e}"
    return run


class _Lockstep:
    """:func:`run_session` for many RND states on one plant each, the machines
    stepped together: the network by the 1982 lane's numpy words
    (:class:`asn.batch.lane1982.Lane1982`, each machine's arithmetic the
    scalar Machine's), each plant by its own calls. SENSE reads the lane's
    positions, which hold what the plants sensed; EVAL is the distance
    encoder on them, the plant's own EVAL. A machine whose plant refuses
    leaves the rest (its run says why) and is not stepped again."""

    def __init__(self, rnds: Sequence[int], plants: Sequence, session: Session):
        self.session = session
        self.plants = list(plants)
        self.runs = [Run(int(r)) for r in rnds]
        self.live = list(range(len(self.runs)))
        self.nsteps = 0
        self.batch = Batch(
            [r.rnd for r in self.runs], session.start, c=session.c, std=session.std, r=session.r
        )

    def _refuse(self, k: int, error: PlantError) -> None:
        self.runs[k].refused = f"step {cell(self.nsteps) + 1}: {error}"

    def _sensed(self) -> list[tuple[int, ...]]:
        return [tuple(p.sense()) for p in self.plants]

    def move_to(self, start: Sequence[int]) -> None:
        """MOVE-TO on each live plant, then the batch's MOVE-TO to where each sensed."""
        for k in list(self.live):
            try:
                self.plants[k].move_to(*start)
            except PlantError as e:
                self._refuse(k, e)
                self.live.remove(k)
        self.batch.move_to(self._sensed())

    def steps(self, n: int, record: Callable[[Run], list]) -> None:
        """n STEPS of every live machine, each sensed position appended to `record(run)`."""
        lane = Lane1982(self.batch, 0, len(self.batch))
        positions = self._sensed()
        lane.pos[...] = np.array(positions, dtype=np.int16).T
        for _ in range(n):
            lane.sense()
            lane.calc_act()
            moves = lane.sgn.T.tolist()
            for k in list(self.live):
                plant = self.plants[k]
                try:
                    plant.act(moves[k])
                except PlantError as e:
                    self._refuse(k, e)
                    self.live.remove(k)
                    continue
                position = positions[k] = tuple(plant.sense())
                record(self.runs[k]).append(position)
                self.runs[k].lag += _lagging(plant, position)
            lane.pos[...] = np.array(positions, dtype=np.int16).T
            lane.eval()
            lane.learn_net()
            lane.traces()
            self.nsteps += 1
        lane.store(self.batch, 0, len(self.batch))

    def session_runs(self) -> list[Run]:
        """The session (see :func:`run_session`) from INIT on: the plants are at the start."""
        session = self.session
        self.batch.move_to(self._sensed())
        self.batch.init()
        self.steps(session.learn_steps[-1], lambda run: run.learning)
        weights = self.batch.weights
        for k in self.live:
            self.runs[k].weights = weights[k].tolist()
        self.batch.c = 0
        self.batch.std = 0
        for start in session.frozen_starts:
            self.move_to(start)
            for k in self.live:
                self.runs[k].frozen.append([])
            self.steps(session.frozen_steps, lambda run: run.frozen[-1])
        return self.runs


def run_sessions(rnds: Sequence[int], settle: float, session: Session = APPENDIX_A) -> list[Run]:
    """:func:`run_session` from each state of `rnds` on a gantry of its own at
    `settle`, the same runs to the last position, the machines stepped together.

    Each gantry is a copy of one built and moved to the start once: every
    run's MOVE-TO there is the same, from rest at the origin.
    """
    from asn.plants.gantry import Gantry

    first = Gantry(settle=settle)
    try:
        first.move_to(*session.start)
    except PlantError as e:
        return [Run(int(rnd), refused=f"step 1: {e}") for rnd in rnds]
    plants = [first] + [first.copy() for _ in rnds[1:]]
    return _Lockstep(rnds, plants, session).session_runs()


def crude_runs(rnds: Sequence[int], session: Session = APPENDIX_A) -> list[Run]:
    """:func:`run_session` from each state of `rnds` on the crude arm, the same
    runs, on the batch engine (:mod:`asn.census.phases`, compiled where built)."""
    b = session_batch(rnds, session)
    learning = learn(b, session.learn_steps[-1], every=1, record=("position",))
    assert learning is not None  # recorded every step
    weights = b.weights
    frozen = [p.transpose(1, 0, 2) for p in frozen_runs(b, session, keep=session.frozen_steps)]
    return [
        Run(
            int(rnd),
            learning=_path(learning["position"][:, k]),
            frozen=[_path(path[k]) for path in frozen],
            weights=weights[k].tolist(),
        )
        for k, rnd in enumerate(rnds)
    ]


def _path(positions: np.ndarray) -> list[tuple[int, ...]]:
    return [tuple(p) for p in positions.tolist()]


PIECE = 16
"""RND states a task steps together on one gantry setting."""


def _task_runs(task: tuple[tuple[int, ...], float | None, Session]) -> dict[str, list[Run]]:
    """One task of :func:`experiment` ({"runs": [Run]}): RND states, settling
    time (None: the crude arm), session."""
    rnds, settle, session = task
    if settle is None:
        return {"runs": crude_runs(rnds, session)}
    return {"runs": run_sessions(rnds, settle, session)}


def _cost(task: tuple[tuple[int, ...], float | None, Session]) -> float:
    """A task's time, roughly: MuJoCo's steps per ACT and the Python about them
    (worth some four), per machine and step; the crude arm's batch next to nothing."""
    from asn.plants.gantry import TIMESTEP

    rnds, settle, session = task
    if settle is None:
        return 0.0
    return len(rnds) * session.steps_per_run() * (max(1, round(settle / TIMESTEP)) + 4)


def _distance(position: Sequence[int]) -> float:
    """To the goal 0 0 0 that INIT sets."""
    return math.sqrt(sum(int(p) ** 2 for p in position))


def _median(values: Sequence[float]) -> float | None:
    return float(np.median(values)) if len(values) else None


def _plant_summary(runs: Sequence[Run], session: Session) -> dict:
    """Distances at each checkpoint and the frozen runs' ends and periods."""
    done = [r for r in runs if r.refused is None]
    learn = [
        {
            "steps": n,
            "median": _median([_distance(r.learning[n - 1]) for r in done]),
            "max": max((_distance(r.learning[n - 1]) for r in done), default=None),
        }
        for n in session.learn_steps
    ]
    frozen = []
    for f, start in enumerate(session.frozen_starts):
        ends = [r.frozen[f][-1] for r in done]
        periods = [int(period(np.array([r.frozen[f][-TAIL:]]).transpose(1, 0, 2))[0]) for r in done]
        frozen.append(
            {
                "start": list(start),
                "median": _median([_distance(e) for e in ends]),
                "stopped": periods.count(1),
                "periods": periods,
                "ends": [list(e) for e in ends],
            }
        )
    return {"learn": learn, "frozen": frozen}


def _settle_summary(
    settle: float, runs: Sequence[Run], crude: Sequence[Run], session: Session
) -> dict:
    pairs = [(g, c) for g, c in zip(runs, crude, strict=False) if g.refused is None]
    divergences = [g.divergence(c) for g, c in pairs]
    diverged = [d for d in divergences if d is not None]
    same_ends = sum(
        g.frozen[f][-1] == c.frozen[f][-1]
        for g, c in pairs
        for f in range(len(session.frozen_starts))
    )
    return {
        "settle": settle,
        **_plant_summary(runs, session),
        "equal": sum(g.same_as(c) for g, c in pairs),
        "refused": [{"rnd": r.rnd, "why": r.refused} for r in runs if r.refused],
        "lag_steps": sum(g.lag for g, _ in pairs),
        "lagging_runs": sum(g.lag > 0 for g, _ in pairs),
        "diverged": len(diverged),
        "first_divergence": min(diverged, default=None),
        "median_divergence": _median(diverged),
        "frozen_ends_equal": int(same_ends),
    }


def experiment(
    rnds: Sequence[int],
    settles: Sequence[float] = SETTLES,
    *,
    session: Session = APPENDIX_A,
    progress: Progress | None = None,
    keep: dict | None = None,
    executor: Executor | None = None,
    workers: int | None = 1,
) -> dict:
    """The session from each state of `rnds` on the crude arm and the gantry.

    Returns plain JSON: the sample, the crude arm's figures, and one entry
    per settling time (see the module's text). `keep`, if given, receives
    the runs themselves: {"crude": [Run], settle: [Run]}. Each :data:`PIECE`
    states of the sample on one plant are a task
    (:func:`asn.census.runners.execute`), handed out longest first (by
    :func:`_cost`): on `executor` if given, else on a process pool of
    `workers` (None: every core), here with one. `progress` counts runs.
    """
    from asn.plants.gantry import Gantry  # noqa: F401  (without MuJoCo, an ImportError now)

    rnds = [int(r) for r in rnds]
    settles = [float(s) for s in settles]
    if not rnds:
        raise ValueError("no RND states to run")
    if not settles or any(not s > 0 for s in settles):
        raise ValueError("settling times must be positive seconds")
    plants: list[float | None] = [None, *settles]
    pieces = [tuple(rnds[k : k + PIECE]) for k in range(0, len(rnds), PIECE)]
    tasks = [(piece, settle, session) for settle in plants for piece in pieces]
    order = sorted(range(len(tasks)), key=lambda k: -_cost(tasks[k]))  # longest first
    done = execute(
        _task_runs,
        [tasks[k] for k in order],
        [len(tasks[k][0]) for k in order],
        executor,
        workers,
        progress,
    )
    ran = dict(zip(order, done, strict=True))
    runs: dict[float | None, list[Run]] = {s: [] for s in plants}
    for k, (_, settle, _) in enumerate(tasks):
        runs[settle] += ran[k]["runs"]
    crude = runs[None]
    gantry: dict[float, list[Run]] = {s: runs[s] for s in settles}
    if keep is not None:
        keep["crude"] = crude
        keep.update(gantry)
    return {
        "format": "asn-experiment-gantry",
        "version": 1,
        "rnds": rnds,
        "runs": len(rnds),
        "session": session.as_dict(),
        "distance": "Euclidean distance to the goal, sqrt of the exact payoff",
        "crude": _plant_summary(crude, session),
        "gantry": [_settle_summary(s, gantry[s], crude, session) for s in settles],
    }


def sample(count: int = COUNT) -> list[int]:
    """The experiment's sample: `count` states evenly along RND's cycle, 45974 among them."""
    return cycle_states(count).tolist()


def _number(value: float | None) -> str:
    return "-" if value is None else f"{value:.1f}"


def format_experiment(result: dict) -> str:
    """The experiment as a text table, one row per plant."""
    steps = [e["steps"] for e in result["crude"]["learn"]]
    head = (
        f"{'plant':<14}"
        + "".join(f"{'d@' + str(n):>8}" for n in steps)
        + f"{'frozen':>8}{'stop':>6}{'equal':>7}{'lag':>7}{'div':>5}"
        f"{'first':>7}{'refused':>9}\n"
    )
    lines = [
        f"The 1982 session from {result['runs']} RND states: median distance to the "
        "goal after learning\n"
        "and at the end of the frozen runs (all five), frozen runs stopped (period "
        "1),\nruns equal to the crude arm's, steps lagging, runs diverged and the "
        "first\ndivergence, runs refused (beyond the travel).\n\n",
        head,
    ]
    lines.append(_row("crude arm", result["crude"], None))
    for entry in result["gantry"]:
        lines.append(_row(f"gantry {entry['settle']:g} s", entry, entry))
    return "".join(lines)


def _row(name: str, figures: dict, entry: dict | None) -> str:
    learned = "".join(f"{_number(e['median']):>8}" for e in figures["learn"])
    ends = [_distance(end) for f in figures["frozen"] for end in f["ends"]]
    stopped = sum(f["stopped"] for f in figures["frozen"])
    row = f"{name:<14}{learned}{_number(_median(ends)):>8}{stopped:>6}"
    if entry is None:
        return row + f"{'-':>7}{'-':>7}{'-':>5}{'-':>7}{'-':>9}\n"
    first = entry["first_divergence"]
    return (
        row + f"{entry['equal']:>7}{entry['lag_steps']:>7}{entry['diverged']:>5}"
        f"{'-' if first is None else first:>7}{len(entry['refused']):>9}\n"
    )


# -- pictures ------------------------------------------------------------------
def picture(
    path, rnd: int = APPENDIX_A_RND, settle: float = SETTLES[0], session: Session = APPENDIX_A
) -> Run:
    """A PNG of the gantry with the tool's trail over the frozen runs after learning.

    The trail starts once learning is done: what is drawn is the learned
    network driving the carriages from each start of the results table.
    """
    from asn.plants.gantry import Gantry

    g = Gantry(settle=settle)
    run = run_session(rnd, g, session, between=g.trail.clear)
    g.save_picture(path)
    return run


def plot_trajectory(path, runs: dict, rnd: int = APPENDIX_A_RND, frozen: int = 0) -> None:
    """A PNG of one state's first frozen run, joint by joint, on each plant.

    `runs` is what :func:`experiment` keeps: {"crude": [Run], settle: [Run]}.
    Needs matplotlib (the optional extra `asn[plot]`).
    """
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib import pyplot as plt

    from asn.files import atomic_write_bytes

    fig, axes = plt.subplots(3, 1, sharex=True, figsize=(7, 6))
    for name, plant_runs in runs.items():
        run = next(r for r in plant_runs if r.rnd == rnd)
        if len(run.frozen) <= frozen:
            continue
        label = "crude arm" if name == "crude" else f"gantry, settle {name:g} s"
        path_ = np.array(run.frozen[frozen])
        style: dict = dict(color="0.6", linewidth=4) if name == "crude" else {}
        for joint, ax in enumerate(axes):
            ax.plot(
                np.arange(1, len(path_) + 1),
                path_[:, joint],
                label=label,
                drawstyle="steps-post",
                **style,
            )
    for letter, ax in zip("XYZ", axes, strict=False):
        ax.set_ylabel(f"{letter} (counts)")
    axes[0].set_title(f"RND {rnd}: frozen run {frozen + 1} after learning")
    axes[-1].set_xlabel("step")
    axes[0].legend(fontsize="small")
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=100)
    plt.close(fig)
    atomic_write_bytes(path, buffer.getvalue())


# -- the record ----------------------------------------------------------------


def run_sized(
    count: int = COUNT,
    settle: float | None = None,
    learn_steps: str | None = None,
    frozen_steps: int | None = None,
    *,
    executor: Executor | None = None,
    workers: int | None = 1,
) -> dict:
    """The experiment at its command's sizes: `count` states of :func:`sample`,
    one settling time (every one of :data:`SETTLES` if None), the learning
    checkpoints as `--learn-steps` writes them ("100,200") and the frozen
    runs' steps (Appendix A's where None); the runs on `executor` or
    `workers` processes as :func:`experiment`'s."""
    session = APPENDIX_A
    if learn_steps is not None:
        steps = tuple(int(n) for n in str(learn_steps).split(","))
        session = session.replace(learn_steps=steps)
    if frozen_steps is not None:
        session = session.replace(frozen_steps=frozen_steps)
    settles = list(SETTLES) if settle is None else [settle]
    return experiment(sample(count), settles, session=session, executor=executor, workers=workers)


def available() -> str:
    """Why the experiment cannot run here ("" when MuJoCo imports)."""
    try:
        from asn.plants.gantry import gantry_available

        return gantry_available() or ""
    except ImportError:
        return "MuJoCo is not installed (pip install 'asn[gantry]')"


EXPERIMENT = Experiment(
    "gantry",
    "the 1982 ASN on the MuJoCo gantry",
    "the 1982 ASN on the MuJoCo gantry against the crude arm",
    run_sized,
    format_experiment,
    defaults={"count": COUNT},
    quick={"count": 1, "settle": 0.1, "learn_steps": "100,200", "frozen_steps": 20},
    available=available,
)
"""Its pictures need the runs themselves, not the document: `asn experiment gantry --plot`."""
