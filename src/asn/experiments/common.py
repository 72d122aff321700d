"""What the experiments of "Beyond 1982" share: batches, tasks, measures.

Not a word of the listing. Each experiment is a census: one or more
configurations of the general core (:class:`asn.core.config.Config`), each run
from many RND states on a :class:`asn.batch.Batch`. The work is cut into
tasks (a configuration, its parameters and a chunk of states), run on a
:mod:`concurrent.futures` executor (a local process pool by default, or a
Dask cluster's executor) and put back together in order, so the figures are
the same whichever executor ran them and however the states were chunked:
every machine's run depends only on its own RND state.

- :func:`make_batch`: a Batch of one configuration (the 1982 one through
  today's fast path, any other through the general exact path);
- :func:`run_session`: Appendix A's session (INIT, learning to the
  checkpoints, then frozen runs) for one configuration and goal, measured
  exactly: distance at each checkpoint, the payoff curve, each frozen run's
  end, distance and period (:func:`asn.census.period`);
- :func:`run_tasks`: tasks on an executor, results in order;
- :func:`distance`, :func:`summary`: the measures the tables print, each
  headline figure with its 95% bootstrap interval over the states and the
  perfect controller's bound beside it (:mod:`asn.experiments.measures`);
- :func:`arithmetics`: `--arithmetic fixed|float|both` as the arithmetics
  run, each configuration in each (:func:`in_arithmetics`), the float ones
  with `--noise lcg|independent`'s noise (:func:`with_noise`).
"""

from __future__ import annotations

import textwrap
from collections.abc import Callable, Sequence
from concurrent.futures import Executor
from typing import Any

import numpy as np

from asn.batch import Batch
from asn.census import APPENDIX_A, Session, frozen_runs, learn, period
from asn.census.runners import DEFAULT_CHUNK, Task, chunk_states, execute, run_task, states
from asn.core.config import ARITHMETICS, NOISES, Config
from asn.experiments.measures import (
    bootstrap_interval,
    evidence,
    paired_difference,
    paired_sign_test,
    perfect_bound,
    share_evidence,
)

__all__ = [
    "DEFAULT_CHUNK",
    "make_batch",
    "run_session",
    "run_tasks",
    "distance",
    "summary",
    "states",
    "Task",
    "options_of",
    "merge",
    "ARITHMETIC_CHOICES",
    "arithmetics",
    "in_arithmetics",
    "NOISES",
    "with_noise",
    "noise_line",
    "session_bound",
    "interval",
]

ProgressFunction = Callable[[int, int], None]
"""Told (machine-steps done, machine-steps in all) as a job goes."""


CONFIG_1982 = Config()
"""The 1982 program's configuration."""

ARITHMETIC_CHOICES = ("fixed", "float", "both")
"""What --arithmetic takes: one arithmetic, or both side by side."""


def arithmetics(choice: str) -> tuple[str, ...]:
    """The arithmetics a choice of :data:`ARITHMETIC_CHOICES` runs.

    >>> arithmetics("both"), arithmetics("float")
    (('fixed', 'float'), ('float',))
    """
    if choice not in ARITHMETIC_CHOICES:
        raise ValueError(f"arithmetic must be fixed, float or both, not {choice!r}")
    return ARITHMETICS if choice == "both" else (choice,)


def in_arithmetics(
    configs: Sequence[Config], choice: str, noise: str = "lcg"
) -> list[tuple[str, Config]]:
    """Each configuration in each arithmetic of `choice`, the arithmetic
    varying slowest: (arithmetic, configuration) pairs; the float ones
    draw `noise` (:func:`with_noise`)."""
    return [
        (a, with_noise(config.replace(arithmetic=a), noise))
        for a in arithmetics(choice)
        for config in configs
    ]


def with_noise(config: Config, noise: str) -> Config:
    """`config` drawing `noise` if it is float; fixed point keeps the listing's RND.

    >>> with_noise(Config(arithmetic="float"), "independent").noise
    'independent'
    >>> with_noise(Config(), "independent").noise
    'lcg'
    """
    if noise not in NOISES:
        raise ValueError(f"noise must be {' or '.join(NOISES)}, not {noise!r}")
    return config.replace(noise=noise) if config.arithmetic == "float" else config


def noise_line(document: dict) -> str:
    """A line saying the float runs drew streams of their own, where they did."""
    if document.get("noise") != "independent":
        return ""
    return "float's noise: a stream per run (--noise independent); fixed's the listing's RND\n"


def options_of(config: Config) -> dict[str, Any]:
    """The keyword options that differ from 1982's (none for Config())."""
    default = Config().to_dict()
    return {k: v for k, v in config.to_dict().items() if default[k] != v}


def make_batch(
    rnds, config: Config, *, start=(10, 10, 10), c: int = 100, std: int = 200, r: int = 13
) -> Batch:
    """Appendix A's first phase for `config`: R set, MOVE-TO start, INIT."""
    b = Batch(rnds, start, c=c, std=std, r=r, **options_of(config))
    b.init()
    return b


def move_goal(b: Batch, goals) -> None:
    """!GOAL, then EVAL and TRACES, so the first REINF after a move compares
    two payoffs of the same goal (the listing's !GOAL evaluates nothing)."""
    b.set_goal(goals)
    b.eval()
    b.traces()


def distance(position, goal) -> np.ndarray:
    """Euclidean distance over the last axis, in float64 (never wrapped).

    >>> distance([[3, 4, 0], [0, 0, 0]], [0, 0, 0]).tolist()
    [5.0, 0.0]
    """
    error = np.asarray(position, dtype=np.float64) - np.asarray(goal, dtype=np.float64)
    return np.sqrt((error * error).sum(axis=-1))


def run_session(
    rnds,
    config: Config = CONFIG_1982,
    goal=(0, 0, 0),
    session: Session = APPENDIX_A,
    curve_every: int = 0,
) -> dict:
    """Appendix A's session for `config`, the goal moved to `goal` after INIT.

    Returns arrays with the machines on the last axis: "rnd" (M,),
    "distance" (L, M) at each learning checkpoint, "frozen_distance",
    "frozen_period" (F, M) and "frozen_end" (F, M, joints) of each frozen
    run; with `curve_every`, "curve" (P, M), the distance every
    `curve_every` learning steps.
    """
    rnds = np.asarray(rnds, dtype=np.int64).reshape(-1)
    b = make_batch(rnds, config, start=session.start, c=session.c, std=session.std, r=session.r)
    goal = tuple(int(g) for g in goal)
    if any(goal):
        move_goal(b, goal)
    out: dict[str, Any] = {"rnd": rnds.copy()}
    out.update(learning_summary(b, session, curve_every))
    out.update(frozen_summary(b, session))
    return out


def learning_summary(b: Batch, session: Session, every: int) -> dict:
    done, at, curve = 0, [], []
    for checkpoint in session.learn_steps:
        record = learn(b, checkpoint - done, every=every)
        if record is not None:
            curve.append(np.sqrt(record["distance2"]))
        done = checkpoint
        at.append(distance(b.position, b.goal))
    out = {"distance": np.stack(at)}
    if every:
        out["curve"] = np.concatenate(curve)
    return out


def frozen_summary(b: Batch, session: Session) -> dict:
    ends, periods, final = [], [], []
    for tail in frozen_runs(b, session):
        ends.append(np.asarray(tail[-1]))
        periods.append(period(tail))
        final.append(distance(tail[-1], b.goal))
    return {
        "frozen_end": np.stack(ends),
        "frozen_period": np.stack(periods),
        "frozen_distance": np.stack(final),
    }


# -- tasks on an executor ------------------------------------------------------


def chunks(rnds: np.ndarray, chunk: int | None = None) -> list[np.ndarray]:
    """The states cut into pieces of `chunk` (default :data:`DEFAULT_CHUNK`)."""
    return chunk_states(rnds, DEFAULT_CHUNK if chunk is None else int(chunk))


def run_tasks(
    tasks: Sequence[Task],
    executor: Executor | None = None,
    workers: int | None = None,
    progress: ProgressFunction | None = None,
) -> list[dict]:
    """Each task's result, in the order of `tasks`.

    On `executor` if given; else on a process pool of `workers` processes
    (default: every core), or here with one worker or one task.
    `progress(done, total)` counts machine-steps as tasks end.
    """
    costs = [len(task.rnds) * task.steps for task in tasks]
    return execute(run_task, tasks, costs, executor, workers, progress)


def merge(pieces: Sequence[dict]) -> dict:
    """Chunks' results joined along the machines' axis (the last but the
    joints' for "frozen_end", the last otherwise).

    >>> merge([{"rnd": np.array([1])}, {"rnd": np.array([2, 3])}])["rnd"].tolist()
    [1, 2, 3]
    """
    out = {}
    for name in pieces[0]:
        axis = -2 if name == "frozen_end" else -1
        out[name] = np.concatenate([p[name] for p in pieces], axis=axis)
    return out


# -- measures -------------------------------------------------------------------


def summary(values) -> dict[str, float]:
    """Median, quartiles and mean of `values` (floats, JSON-ready).

    >>> summary([1, 2, 3, 4, 10])
    {'q25': 2.0, 'median': 3.0, 'q75': 4.0, 'mean': 4.0}
    """
    values = np.asarray(values, dtype=np.float64)
    q25, median, q75 = np.percentile(values, [25, 50, 75])
    return {
        "q25": float(q25),
        "median": float(median),
        "q75": float(q75),
        "mean": float(values.mean()),
    }


def outcomes(periods) -> dict[str, float]:
    """Shares of frozen runs stopped (period 1), oscillating (2), in a
    longer cycle (3 or more) or unsettled (0).

    >>> outcomes([1, 1, 2, 0])
    {'stopped': 0.5, 'oscillating': 0.25, 'cycle': 0.0, 'unsettled': 0.25}
    """
    p = np.asarray(periods).reshape(-1)
    n = max(1, p.size)
    return {
        "stopped": float((p == 1).sum() / n),
        "oscillating": float((p == 2).sum() / n),
        "cycle": float((p >= 3).sum() / n),
        "unsettled": float((p == 0).sum() / n),
    }


def interval(values, statistic=np.median, rnds=None) -> list[float]:
    """The 95% interval of `statistic` over the states (the last axis of
    `values`), as a JSON list: with the states' `rnds`, the moving-block
    bootstrap along RND's cycle (:func:`asn.experiments.measures.block_interval`);
    without, the iid bootstrap of independent runs."""
    if rnds is None:
        return list(bootstrap_interval(values, statistic))
    return evidence(values, rnds, statistic)["interval"]


def session_bound(session: Session = APPENDIX_A, goal=(0, 0, 0)) -> dict:
    """What a perfect controller reaches in the session's steps: the median
    distance at each learning checkpoint from the session's start, and of
    the frozen runs from their starts (:func:`asn.experiments.measures.perfect_bound`).
    `goal` is one goal, or one per state (M, joints)."""
    goals = np.atleast_2d(np.asarray(goal, dtype=float))
    checkpoints = {
        str(n): float(np.median(perfect_bound([session.start], goals, n)))
        for n in session.learn_steps
    }
    starts = np.asarray(session.frozen_starts, dtype=float)[:, None, :]
    frozen = perfect_bound(starts, goals[None], session.frozen_steps)
    return {"distance": checkpoints, "frozen_distance": float(np.median(frozen))}


def session_summary(result: dict, session: Session = APPENDIX_A, goal=(0, 0, 0)) -> dict:
    """The figures of one configuration's session: distance at each
    checkpoint, frozen distance and frozen outcomes (JSON-ready), each
    median and share with its 95% interval over the states, and the bound
    for `goal`. Each median carries "n" (states), "n_effective" and the
    "block" of its interval (:func:`asn.experiments.measures.evidence`,
    the states in cycle order by their "rnd", as given without one); the
    share within 1 has the Clopper-Pearson interval at n_effective states.
    Every configuration runs; "built" stays True so that readers of earlier
    JSON files read these alike."""
    rnds = result.get("rnd")
    checkpoints = {
        str(n): {**summary(result["distance"][i]), **evidence(result["distance"][i], rnds)}
        for i, n in enumerate(session.learn_steps)
    }
    frozen = np.asarray(result["frozen_distance"])
    within = share_evidence(frozen <= 1, rnds)
    return {
        "built": True,
        "distance": checkpoints,
        "frozen_distance": {**summary(frozen), **evidence(frozen, rnds)},
        "frozen_within_1": float((frozen <= 1).mean()),
        "frozen_within_1_interval": within["interval"],
        "frozen_within_1_n_effective": within["n_effective"],
        "frozen": outcomes(result["frozen_period"]),
        "bound": session_bound(session, goal),
    }


def arithmetic_difference(fixed: dict, floating: dict) -> dict:
    """Fixed point against float over the same states, by each state's mean
    frozen distance: the effect (the mean paired difference, fixed minus
    float, with its paired block-bootstrap interval, "n" and "n_effective"),
    "differ" where that interval excludes 0, and the paired sign test's p
    (which counts the states as independent)."""
    a = np.asarray(fixed["frozen_distance"]).mean(axis=0)
    b = np.asarray(floating["frozen_distance"]).mean(axis=0)
    effect = paired_difference(a, b, fixed.get("rnd"))
    return {**effect, "sign_test_p": paired_sign_test(a, b)}


def sessions(
    configs: Sequence[Config],
    rnds,
    *,
    goals: Sequence | None = None,
    session: Session = APPENDIX_A,
    curve_every: int = 0,
    executor: Executor | None = None,
    workers: int | None = None,
    chunk: int | None = None,
    progress: ProgressFunction | None = None,
) -> list[dict]:
    """:func:`run_session` for each configuration (and its goal, default
    0 0 0), over the same states; one merged result per configuration."""
    rnds = np.asarray(rnds, dtype=np.int64).reshape(-1)
    goals = list(goals) if goals is not None else [(0, 0, 0)] * len(configs)
    if len(goals) != len(configs):
        raise ValueError("one goal per configuration")
    pieces = chunks(rnds, chunk)
    tasks = [
        Task(
            run_session,
            (
                ("config", config),
                ("goal", tuple(goal)),
                ("session", session),
                ("curve_every", curve_every),
            ),
            piece,
            session.steps_per_run(),
        )
        for config, goal in zip(configs, goals, strict=True)
        for piece in pieces
    ]
    results = run_tasks(tasks, executor, workers, progress)
    n = len(pieces)
    return [merge(results[k * n : (k + 1) * n]) for k in range(len(configs))]


def curve_summary(names: Sequence[str], results: Sequence[dict], every: int) -> dict:
    """The median and quartiles of each result's distance curve, by name."""
    out = {}
    for name, result in zip(names, results, strict=True):
        curve = result["curve"]
        q25, median, q75 = np.percentile(curve, [25, 50, 75], axis=-1)
        out[str(name)] = {
            "every": every,
            "q25": q25.tolist(),
            "median": median.tolist(),
            "q75": q75.tolist(),
        }
    return out


def figure_header(checkpoints: Sequence[int], intervals: bool = False) -> str:
    """The columns of :func:`figure_columns`, for these learning checkpoints
    (with `intervals`, the frozen median's and d<=1's and the bound)."""
    return (
        "".join(f"{'d@' + str(n):>8}" for n in checkpoints)
        + f"{'frozen d':>10}{'d<=1':>7}{'stopped':>9}{'oscill':>8}{'cycle':>7}"
        f"{'unsett':>8}"
        + (
            f"{'frozen 95% interval':>21}{'n_eff':>7}{'d<=1 95% interval':>19}{'bound':>7}"
            if intervals
            else ""
        )
    )


def figure_columns(row: dict, checkpoints: Sequence[int]) -> str:
    """One row's medians and frozen outcomes, and its intervals and bound
    where it has them."""
    f = row["frozen"]
    return (
        "".join(f"{row['distance'][str(n)]['median']:>8.2f}" for n in checkpoints)
        + f"{row['frozen_distance']['median']:>10.2f}{row['frozen_within_1']:>7.0%}"
        f"{f['stopped']:>9.0%}{f['oscillating']:>8.0%}{f['cycle']:>7.0%}"
        f"{f['unsettled']:>8.0%}"
        + (_interval_columns(row) if "interval" in row["frozen_distance"] else "")
    )


def _interval_columns(row: dict) -> str:
    """The wide table's interval and bound columns."""
    share = [f"{v:.0%}" for v in row["frozen_within_1_interval"]]
    return (
        f"{interval_text(*row['frozen_distance']['interval']):>21}"
        f"{effective_text(row['frozen_distance']):>7}"
        f"{'[' + ', '.join(share) + ']':>19}{row['bound']['frozen_distance']:>7.1f}"
    )


def figure_table(
    document: dict, title: str, column: str, key: str, width: int, wide: bool = False
) -> str:
    """A printed table of session figures: `title`, then the header under
    `column` and a line per row, each named by its `key`, in `width` columns.

    The default fits 80 columns (:func:`short_header`); `wide` is the long
    form (:func:`figure_header`). Rows of both arithmetics (a row's
    "arithmetic", where `key` is not it) print as one table per arithmetic.
    """
    steps = document["session"]["learn_steps"]
    header, columns = (
        (figure_header(steps, True), figure_columns)
        if wide
        else (short_header(steps), short_columns)
    )
    lines = [title]
    for name, rows in _by_arithmetic(document["rows"], key):
        if name:
            lines.append(ARITHMETIC_TITLES[name])
        lines.append(f"{column:<{width}}" + header)
        lines += [f"{row[key]:<{width}}" + columns(row, steps) for row in rows]
    return "\n".join(lines) + "\n"


ARITHMETIC_TITLES = {"fixed": "in fixed point (16-bit cells):", "float": "in float64:"}


def _by_arithmetic(rows: Sequence[dict], key: str) -> list[tuple[str, list[dict]]]:
    """The rows grouped by their "arithmetic", in order; one unnamed group
    when they carry none (or `key` is the arithmetic itself)."""
    if key == "arithmetic" or not any("arithmetic" in row for row in rows):
        return [("", list(rows))]
    names = list(dict.fromkeys(row["arithmetic"] for row in rows))
    return [(name, [row for row in rows if row["arithmetic"] == name]) for name in names]


def short_header(checkpoints: Sequence[int]) -> str:
    """The columns of :func:`short_columns`: the last checkpoint's median,
    the frozen median, its 95% interval, the states it counts as
    independent (n_effective), the perfect controller's bound, the share
    within 1 and the share stopped."""
    return (
        f"{'d@' + str(checkpoints[-1]):>8}{'frozen d':>9}{'95% interval':>17}{'n_eff':>7}"
        f"{'bound':>6}{'d<=1':>6}{'stop':>6}"
    )


def short_columns(row: dict, checkpoints: Sequence[int]) -> str:
    """One row's figures under :func:`short_header` (59 columns)."""
    frozen = row["frozen_distance"]
    low, high = frozen["interval"]
    return (
        f"{row['distance'][str(checkpoints[-1])]['median']:>8.2f}{frozen['median']:>9.2f}"
        f" {interval_text(low, high):>16}{effective_text(frozen):>7}"
        f"{row['bound']['frozen_distance']:>6.1f}"
        f"{row['frozen_within_1']:>6.0%}{row['frozen']['stopped']:>6.0%}"
    )


def wrapped(text: str) -> str:
    """A paragraph in lines of at most 80 columns, each ended.

    >>> wrapped("a " * 50).count("\\n")
    2
    """
    return "\n".join(textwrap.wrap(text, 80)) + "\n"


def p_text(p: float) -> str:
    """A p-value as printed: two figures, or under the smallest a float
    resolves here (an exact sign test over thousands of states underflows).

    >>> p_text(0.0312), p_text(0.0), p_text(1.0)
    ('p = 0.031', 'p < 1e-300', 'p = 1')
    """
    return "p < 1e-300" if p < 1e-300 else f"p = {p:.2g}"


def effect_text(effect: dict) -> str:
    """A paired difference (:func:`asn.experiments.measures.paired_difference`)
    as the text leads with it: the effect, its interval, the states and how
    many count as independent.

    >>> effect_text({"difference": -0.27, "interval": [-0.34, -0.2], "n": 1024,
    ...              "n_effective": 758.0})
    '-0.27 [-0.34, -0.20] (1,024 states, 758 effective)'
    """
    low, high = effect["interval"]
    return (
        f"{effect['difference']:+.2f} {interval_text(low, high)} "
        f"({effect['n']:,} states, {effect['n_effective']:,.0f} effective)"
    )


def effective_text(figure: dict) -> str:
    """A figure's n_effective as printed: whole states, "-" where it has none.

    >>> effective_text({"n_effective": 565.5}), effective_text({})
    ('566', '-')
    """
    found = figure.get("n_effective")
    return "-" if found is None else f"{found:,.0f}"


def interval_text(low: float, high: float) -> str:
    """An interval as "[low, high]".

    >>> interval_text(2.8312, 3.6)
    '[2.83, 3.60]'
    """
    return f"[{low:.2f}, {high:.2f}]"
