"""How often the goal-only evaluation rewards the arm while it learns.

Not a word of the listing, whose REINF (block 306) reads R = POLD - P after
every step. The critic experiment's "goal only" row
(:mod:`asn.experiments.critic`) replaces it by R = +100 on a step that ends
with every joint within :data:`RADIUS` of the goal, -100 on one that ends
outside the workspace, else 0 (:mod:`asn.core.evaluation`); its arm ends
far from the goal. Whether that is because it never sees a reward is
measured here: Appendix A's learning phase (`13 R !`, `10 10 10 MOVE-TO`,
INIT, C 100 and STD 200, the last checkpoint's 2,000 STEPS) under that
schedule, the position recorded after every step, and each state counted
as reaching the rewarded region if any step ends in it
(:func:`rewarded_steps`, the region :func:`asn.core.evaluation.at_goal`
tests, on unwrapped positions). :func:`rewarded_share` gives the share of
states that reach it, with its Clopper-Pearson interval at the states that
count as independent along RND's cycle (n_effective), and how many of the
steps were rewarded.
"""

from __future__ import annotations

import numpy as np

from asn.census import APPENDIX_A, Session
from asn.core.config import Config
from asn.experiments.common import (
    Task,
    arithmetics,
    chunks,
    make_batch,
    merge,
    run_tasks,
    states,
    with_noise,
)
from asn.experiments.measures import share_evidence

__all__ = [
    "RADIUS",
    "GOAL_ONLY",
    "PIECE",
    "in_region",
    "rewarded_steps",
    "first_rewarded",
    "run_rewarded",
    "rewarded_summary",
    "rewarded_tasks",
    "rewarded_document",
    "rewarded_share",
    "format_lines",
]

RADIUS = 5
"""The goal region's half-width, joint units: the critic experiment's."""

GOAL_ONLY = Config(evaluation="goal", goal_radius=RADIUS)
"""The critic experiment's "goal only" configuration (fixed point)."""

PIECE = 100
"""Learning steps recorded at a time (a piece's positions, then its counts)."""


def in_region(positions, goal, radius: int = RADIUS) -> np.ndarray:
    """Every joint within `radius` of the goal: positions (..., joints).

    >>> in_region([[5, -5, 0], [6, 0, 0]], [0, 0, 0]).tolist()
    [True, False]
    """
    error = np.asarray(positions, dtype=np.float64) - np.asarray(goal, dtype=np.float64)
    return np.asarray((np.abs(error) <= radius).all(axis=-1))


def rewarded_steps(positions, goal, radius: int = RADIUS) -> np.ndarray:
    """Per machine, the steps whose end position is in the region:
    positions (steps, M, joints).

    >>> rewarded_steps([[[0, 0, 0], [9, 9, 9]], [[1, 1, 1], [5, 5, 5]]], [0, 0, 0]).tolist()
    [2, 1]
    """
    return in_region(positions, goal, radius).sum(axis=0)


def first_rewarded(positions, goal, radius: int = RADIUS) -> np.ndarray:
    """Per machine, the first step (from 1) whose end position is in the
    region, 0 where none is: positions (steps, M, joints).

    >>> first_rewarded([[[9, 9, 9], [9, 9, 9]], [[1, 1, 1], [9, 9, 9]]], [0, 0, 0]).tolist()
    [2, 0]
    """
    inside = in_region(positions, goal, radius)
    return np.where(inside.any(axis=0), inside.argmax(axis=0) + 1, 0)


def run_rewarded(
    rnds,
    arithmetic: str = "fixed",
    session: Session = APPENDIX_A,
    radius: int = RADIUS,
    noise: str = "lcg",
) -> dict:
    """The goal-only learning phase of `session` from each state (float
    drawing `noise`, :mod:`asn.cells.noise`): "rnd"
    (M,), "rewarded" (M,), the learning steps that ended in the region of
    goal 0 0 0, and "first" (M,), the first of them (counted from 1; 0
    where none)."""
    rnds = np.asarray(rnds, dtype=np.int64).reshape(-1)
    config = with_noise(GOAL_ONLY.replace(goal_radius=radius, arithmetic=arithmetic), noise)
    b = make_batch(rnds, config, start=session.start, c=session.c, std=session.std, r=session.r)
    counts = np.zeros(len(rnds), dtype=np.int64)
    first = np.zeros(len(rnds), dtype=np.int64)
    total = session.learn_steps[-1]
    for done in range(0, total, PIECE):
        positions = b.steps(min(PIECE, total - done), every=1, record=("position",))["position"]
        counts += rewarded_steps(positions, b.goal, radius)
        here = first_rewarded(positions, b.goal, radius)
        first = np.where((first == 0) & (here > 0), done + here, first)
    return {"rnd": rnds.copy(), "rewarded": counts, "first": first}


def rewarded_summary(rewarded, rnds=None, arithmetic: str = "fixed", first=None) -> dict:
    """The figures of each state's rewarded steps, JSON-ready: the share
    of states rewarded at least once ("share", with "interval", "n",
    "n_effective": :func:`asn.experiments.measures.share_evidence`),
    "reached" (how many states), the rewarded steps' median and mean
    among the states that reached the region and their mean over all
    states, and with `first` (each state's first rewarded step, 0 for
    none) its median among them; None where no state reached it.

    >>> s = rewarded_summary([0, 3, 1, 0], first=[0, 7, 2, 0])
    >>> s["share"], s["reached"], s["median_rewarded"], s["median_first"]
    (0.5, 2, 2.0, 4.5)
    >>> s["mean_rewarded_all"], rewarded_summary([0, 0])["median_rewarded"]
    (1.0, None)
    """
    counts = np.asarray(rewarded, dtype=np.int64).reshape(-1)
    reached = counts > 0
    among = counts[reached]
    out = {
        "arithmetic": arithmetic,
        **share_evidence(reached, rnds),
        "reached": int(among.size),
        "median_rewarded": _median(among),
        "mean_rewarded": float(among.mean()) if among.size else None,
        "mean_rewarded_all": float(counts.mean()),
    }
    if first is not None:
        out["median_first"] = _median(np.asarray(first).reshape(-1)[reached])
    return out


def _median(values: np.ndarray) -> float | None:
    return float(np.median(values)) if values.size else None


def rewarded_tasks(
    pieces, kinds, session: Session = APPENDIX_A, radius: int = RADIUS, noise: str = "lcg"
) -> list[Task]:
    """The measure's tasks: :func:`run_rewarded` on each piece of states
    in each arithmetic of `kinds` (the arithmetic varying slowest), float
    drawing `noise`."""
    return [
        Task(
            run_rewarded,
            (("arithmetic", a), ("session", session), ("radius", radius), ("noise", noise)),
            piece,
            session.learn_steps[-1],
        )
        for a in kinds
        for piece in pieces
    ]


def rewarded_document(results, kinds, session: Session = APPENDIX_A, radius: int = RADIUS) -> dict:
    """The tasks' results (:func:`rewarded_tasks`' order) as the measure's
    JSON: the learning steps, the radius, the start and a
    :func:`rewarded_summary` per arithmetic ("rows")."""
    n = len(results) // len(kinds)
    merged = [merge(results[k * n : (k + 1) * n]) for k in range(len(kinds))]
    return {
        "learn_steps": session.learn_steps[-1],
        "radius": radius,
        "start": list(session.start),
        "rows": [
            rewarded_summary(m["rewarded"], m["rnd"], a, m["first"])
            for a, m in zip(kinds, merged, strict=True)
        ],
    }


def rewarded_share(
    count=None,
    *,
    arithmetic: str = "both",
    session: Session = APPENDIX_A,
    radius: int = RADIUS,
    chunk: int | None = None,
    executor=None,
    workers: int | None = None,
    progress=None,
) -> dict:
    """The measure over `count` states (a count along the cycle, a list of
    states, or all if None: :func:`asn.experiments.common.states`) in each
    arithmetic of `arithmetic`: :func:`rewarded_document`."""
    kinds = arithmetics(arithmetic)
    tasks = rewarded_tasks(chunks(states(count), chunk), kinds, session, radius)
    return rewarded_document(run_tasks(tasks, executor, workers, progress), kinds, session, radius)


def format_lines(document: dict) -> list[str]:
    """The measure as a paragraph's sentences, one per arithmetic."""
    told = []
    for row in document["rows"]:
        low, high = row["interval"]
        steps = _steps_text(row)
        told.append(
            f"{row['arithmetic']} {row['share']:.0%} [{low:.0%}, {high:.0%}] of "
            f"{row['n']:,} states ({row['n_effective']:,.0f} effective), {steps}"
        )
    return [
        f'goal-only evaluation (the critic\'s "goal only" row), rewarded share: the states '
        f"whose arm ends a learning step within {document['radius']} of the goal on every joint "
        f"(R = +100) in the {document['learn_steps']:,} steps: " + "; ".join(told)
    ]


def _steps_text(row: dict) -> str:
    """How many steps were rewarded among the states rewarded, and when first.

    >>> _steps_text({"median_rewarded": 9.0, "median_first": 133.0})
    'a median 9 rewarded steps among them, the first a median 133 steps in'
    >>> _steps_text({"median_rewarded": None})
    'no step rewarded'
    """
    median = row["median_rewarded"]
    if median is None:
        return "no step rewarded"
    told = f"a median {median:g} rewarded steps among them"
    if row.get("median_first") is not None:
        told += f", the first a median {row['median_first']:g} steps in"
    return told
