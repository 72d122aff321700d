"""The session, phase by phase, on a :class:`asn.batch.Batch` of machines.

Not a word of the listing; each phase types what Appendix A types, for every
machine at once:

1. `13 R !` (left from earlier work: it never reaches the trajectory, since
   the first REINF uses the POLD that INIT's TRACES set), `10 10 10
   MOVE-TO`, INIT (:func:`session_batch`);
2. learning STEPS with C 100 and STD 200 to the last checkpoint, 2,000 in
   the appendix's 10 + 90 + 900 + 1000 (STEPS' runs simply add up) (:func:`learn`);
3. `0 C ! 0 STD !`, then the five frozen runs: MOVE-TO each start of the
   results table, 100 STEPS (:func:`frozen_runs`).

:func:`run_session` runs the three and measures, exactly, from the cells:

- the *payoff* of a position: the sum of squared joint errors from the goal,
  unwrapped in 64 bits (the program's P is the same sum wrapped to 16 bits,
  which only far-out positions reach);
- a frozen run's *period*: with C 0 and STD 0 the next position is a function
  of the position alone, so once a position recurs the run is periodic. From
  the last :data:`TAIL` positions (steps 93 to 100) the period is the least k
  in 1..TAIL-1 with position(100) equal to position(100-k), or 0 if there is
  none: 1 is *stopped*, 2 *oscillating*, 3 or more a longer *cycle*, 0
  *unsettled* (:func:`period`).
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Sequence

import numpy as np

from asn.batch import Batch
from asn.census.session import APPENDIX_A, TAIL, Session

PIECE = 250  # learning steps between progress reports

StepCounter = Callable[[int], None]
"""Told the machine-steps done since it was last told."""


def session_batch(rnds, session: Session = APPENDIX_A) -> Batch:
    """Phase 1: a machine per RND state, R set, MOVE-TO, INIT."""
    b = Batch(rnds, session.start, c=session.c, std=session.std, r=session.r, config=session.config)
    b.init()
    return b


def learn(
    b: Batch,
    n: int,
    *,
    every: int = 0,
    record: Sequence[str] = ("distance2",),
    progress: StepCounter | None = None,
) -> dict | None:
    """Phase 2: n learning steps, run in pieces of about :data:`PIECE` steps.

    `progress(machine_steps)` is told after each piece. With ``every`` > 0,
    returns what :meth:`Batch.steps` records every `every` steps, the
    pieces put together, and "steps": the step of each row, counted in
    this call from 1.
    """
    if n < 1:
        raise ValueError("learning needs at least one step")
    records, steps, done = [], [], 0
    for piece in _pieces(n, every):
        recorded = b.steps(piece, every=every, record=record)
        if every:
            records.append(recorded)
            steps.append(done + every * np.arange(1, piece // every + 1))
        done += piece
        _tell(progress, piece * len(b))
    if not every:
        return None
    out = {name: np.concatenate([r[name] for r in records]) for name in record}
    out["steps"] = np.concatenate(steps)
    return out


def frozen_runs(b: Batch, session: Session = APPENDIX_A, keep: int = TAIL) -> Iterator[np.ndarray]:
    """Phase 3: `0 C ! 0 STD !`, then each frozen run, MOVE-TO and its STEPS.

    Yields, run after run, its last `keep` positions, shape (keep, M, 3);
    ``keep=session.frozen_steps`` gives the whole path.
    """
    if not 1 <= keep <= session.frozen_steps:
        raise ValueError(f"keep must be 1..{session.frozen_steps}")
    b.c = 0
    b.std = 0
    for start in session.frozen_starts:
        b.move_to(start)
        if keep < session.frozen_steps:  # (b.steps(0) would be a step)
            b.steps(session.frozen_steps - keep)
        yield b.steps(keep, every=1, record=("position",))["position"]


def run_session(rnds, session: Session = APPENDIX_A, progress: StepCounter | None = None) -> dict:
    """Run the session for each RND state in `rnds`; a dict of numpy arrays.

    Keys (M states, L learning checkpoints, F frozen runs):
    "rnd" (M,); "learn_steps" (L,); "position" (L, M, 3) and "payoff"
    (L, M), exact, at each checkpoint; "weights" (M, 3, 6) after learning;
    "frozen_end" (F, M, 3), "frozen_period" (F, M) and "frozen_payoff"
    (F, M) of each frozen run; with ``session.curve_every`` > 0,
    "curve_steps" (P,) and "curve" (P, M), the exact payoff every
    curve_every learning steps. `progress(steps)` is told machine-steps
    as they are done.
    """
    rnds = np.asarray(rnds, dtype=np.int64).reshape(-1)
    b = session_batch(rnds, session)
    out = {"rnd": rnds.copy(), "learn_steps": np.array(session.learn_steps)}
    out.update(_learning_phase(b, session, progress))
    out["weights"] = b.weights.astype(np.int16)
    out.update(_frozen_phase(b, session, progress))
    return out


def _learning_phase(b: Batch, session: Session, progress) -> dict:
    positions, payoffs, curve, curve_steps = [], [], [], []
    done = 0
    every = session.curve_every
    for checkpoint in session.learn_steps:
        record = learn(b, checkpoint - done, every=every, progress=progress)
        if record is not None:
            curve.append(record["distance2"])
            curve_steps.append(done + record["steps"])
        done = checkpoint
        positions.append(b.position)
        payoffs.append(exact_payoff(b.position, b.goal))
    out = {"position": np.stack(positions), "payoff": np.stack(payoffs)}
    if every:
        out["curve_steps"] = np.concatenate(curve_steps)
        out["curve"] = np.concatenate(curve).astype(np.int64)
    return out


def _frozen_phase(b: Batch, session: Session, progress) -> dict:
    ends, periods, final = [], [], []
    for tail in frozen_runs(b, session):
        ends.append(tail[-1].astype(np.int64))
        periods.append(period(tail))
        final.append(exact_payoff(tail[-1], b.goal))
        _tell(progress, session.frozen_steps * len(b))
    return {
        "frozen_end": np.stack(ends),
        "frozen_period": np.stack(periods),
        "frozen_payoff": np.stack(final),
    }


def _pieces(n: int, every: int, size: int = PIECE) -> list[int]:
    """n steps cut into runs of about `size` (whole multiples of `every`)."""
    if every:
        size = max(every, size - size % every)
    return [size] * (n // size) + ([n % size] if n % size else [])


def _tell(progress: StepCounter | None, steps: int) -> None:
    if progress is not None:
        progress(steps)


def exact_payoff(position, goal) -> np.ndarray:
    """The sum of squared joint errors, unwrapped (int64), over the last axis.

    >>> exact_payoff([[10, 10, 10], [0, 2, -3]], [0, 0, 0]).tolist()
    [300, 13]
    """
    error = np.asarray(position, dtype=np.int64) - np.asarray(goal, dtype=np.int64)
    return (error * error).sum(axis=-1)


def period(tail: np.ndarray) -> np.ndarray:
    """Least k with tail[-1] == tail[-1-k], 0 if none (see the module's text).

    `tail` is (steps, runs, 3); the result one period per run.
    """
    last = tail[-1]
    found = np.zeros(tail.shape[1], dtype=np.int8)
    for k in range(len(tail) - 1, 0, -1):
        same = (tail[-1 - k] == last).all(axis=-1)
        found[same] = k
    return found
