"""`asn experiment pole`: BSA83's pole balancing, ASE with ACE against ASE alone, and baselines.

Ports no FORTH block.  The experiment of Barto, Sutton and Anderson 1983
(their Figure 4): R runs, each of T trials from the centre (0, 0, 0, 0);
a trial ends at a failure (-1 reinforcement, the cart put back, the
weights kept) and its length is the number of steps until failure,
counting the failing step as Sutton and Anderson's ``pole.c`` does.  A run
is simulated until its T-th failure or until one trial lasts the cap
(500,000 steps, about 2.8 hours of simulated time), and scored two ways
(:func:`summarise`): as BSA83 score it, the cap on the run's total steps
with the paper's padding and Figure 4's bins of five trials
(:mod:`asn.pole.scoring`); and by the trial cap, the runs in which one
trial lasted the cap by itself.  Run k draws from
``numpy.random.default_rng(seed + k)`` alone.

The runs are :mod:`asn.pole.runs`' (numpy lanes, or each run in C through
:mod:`asn.pole.kernel` where the package's build compiled it).  Learners
(:mod:`asn.pole.agents`):

- ``ase-ace``: the ASE driven by the ACE's r_hat (:mod:`asn.pole.ase`, :mod:`asn.pole.ace`);
- ``ase``: the ASE driven by the plant's reinforcement itself;
- ``q``, ``random``: the baselines of :mod:`asn.pole.baselines`.

``arithmetic="fixed"`` runs the two ASE learners in 16-bit cells
(:mod:`asn.pole.fixed`), their noise the listing's GAUSS from RND = seed + k
(the baselines stay float).  :func:`asn.gym.run_gym` runs the learners on
Gymnasium's ``CartPole-v1`` through ``env.step`` (the optional extra
``asn[gym]``), one environment a lane; :func:`experiment` runs the tasks
asked for, ``bsa83`` and ``gym``; :func:`format_table` prints them in 80
columns.

What is independent. A float run draws from a generator of its own, so
float runs are independent.  A fixed-point run draws the listing's one
generator, 8 draws a step: its noise repeats every 8,192 steps and the
fixed runs are phases of that one cycle, RND = seed + k at its own place on
it.  Each fixed row says so (:func:`independence`): the closest two runs'
phases in steps, and n_effective measured from the runs' outcomes in cycle
order (:func:`asn.experiments.measures.dependence`); the seeds are kept as
they are, so the figures are BSA83's runs as the listing's generator gives
them.  Float against fixed pairs runs that share nothing, so it is
compared unpaired (:func:`asn.experiments.measures.unpaired_difference`:
the bootstrap of the difference of means, and Mann-Whitney); ASE with ACE
against ASE alone in one arithmetic stays paired over the same seeds.
Shares of runs have exact (Clopper-Pearson) intervals; each bin of the
curve says how much of it is padding (cut runs' steps never run).
"""

from __future__ import annotations

import textwrap
from collections.abc import Callable, Sequence

import numpy as np

from asn.census.states import cycle_position
from asn.experiments import Experiment
from asn.experiments.measures import (
    bootstrap_interval,
    dependence,
    paired_sign_test,
    share,
    share_interval,
    unpaired_difference,
)
from asn.pole import scoring
from asn.pole.agents import ARITHMETICS, CAP, FIXED_LEARNERS, LEARNERS, check
from asn.pole.agents import PoleError as ExperimentError
from asn.pole.runs import run

RUNS = 30  # runs by default: 30 take well under two minutes with the compiled kernel
TASKS = ("bsa83", "gym")
GYM_STEPS = scoring.GYM_STEPS
WIDTH = 80

Progress = Callable[[int, int], None]
"""progress(done, total): runs finished of all the experiment's runs."""


def experiment(
    learners: Sequence[str] = LEARNERS,
    runs: int = RUNS,
    trials: int = scoring.TRIALS,
    seed: int = 0,
    cap: int = CAP,
    tasks: Sequence[str] = ("bsa83",),
    arithmetic: str = "both",
    *,
    workers: int | None = None,
    progress: Progress | None = None,
) -> dict:
    """Every learner over the same seeds on each task: plain data (lists), ready for JSON.

    ``result["tasks"][task]["conditions"]`` holds one :func:`summarise` per
    learner and arithmetic (``arithmetic`` is float, fixed or both; the
    baselines run in float only), on bsa83 scored by the run cap ``cap``
    and by the trial cap, on gym by CartPole-v1's truncation;
    ``["perfect"]`` is what a controller that never fails scores,
    ``["comparisons"]`` the paired tests over the same seeds, and
    ``result["paper"]`` BSA83's own statements beside the figures.
    ``progress(done, total)`` is told of each run finished.
    """
    arithmetics = arithmetics_of(arithmetic)
    for learner in learners:
        check(learner, runs, trials, cap)
    for task in tasks:
        check_task(task)
    seeds = [seed + k for k in range(runs)]
    plan = conditions(learners, arithmetics)
    tell = _Counter(progress, runs * len(plan) * len(tasks))
    result: dict = {
        "runs": runs,
        "trials": trials,
        "seeds": seeds,
        "arithmetic": arithmetic,
        "paper": [dict(zip(("claim", "text", "where", "quoted"), p, strict=True)) for p in PAPER],
        "tasks": {},
    }
    for task in tasks:
        result["tasks"][task] = _task(task, plan, seeds, trials, cap, workers, tell)
    return result


PAPER = (
    (
        "run cap",
        "Runs consisted of 100 trials unless the run's duration exceeded 500 000 time steps "
        "(approximately 2.8 h of simulated real time), in which case the run was terminated.",
        "p. 843",
        True,
    ),
    (
        "ase-ace runs cut by the cap",
        "Almost all runs of the ASE/ACE system, and one run of the boxes system, were "
        "terminated after 500 000 time steps before all 100 trials took place",
        "p. 843",
        True,
    ),
    (
        "ase-ace peak",
        "the ASE/ACE mean of 10 runs, a point per bin of five trials, rises after trial 60 "
        "and peaks a little above the 80,000 tick near trial 80",
        "p. 843, Fig. 4, as we read it",
        False,
    ),
    (
        "ase alone",
        "We simulated the control problem using an ASE without an ACE, using the same "
        "parameter settings that worked well for the ASE/ACE experiments. The ASE was not "
        "able to attain the level of performance shown by the boxes system.",
        "p. 844, the text (not in Fig. 4)",
        True,
    ),
    (
        "boxes",
        "the boxes system's mean ends near the 7,000 tick at trial 100",
        "p. 843, Fig. 4, as we read it",
        False,
    ),
)
"""BSA83's statements the table sets its figures beside: (claim, text, where, whether the
text is the paper's own words or our reading of its figure)."""


def arithmetics_of(arithmetic: str) -> list[str]:
    """float, fixed or both -> the arithmetics to run; ExperimentError otherwise."""
    if arithmetic == "both":
        return list(ARITHMETICS)
    if arithmetic not in ARITHMETICS:
        raise ExperimentError(f"unknown arithmetic {arithmetic!r} (one of float, fixed, both)")
    return [arithmetic]


def conditions(learners: Sequence[str], arithmetics: Sequence[str]) -> list[tuple[str, str]]:
    """(learner, arithmetic) pairs: the ASE learners in each, a baseline once, in float."""
    plan: list[tuple[str, str]] = []
    for learner in learners:
        if learner in FIXED_LEARNERS:
            plan += [(learner, a) for a in arithmetics]
        else:
            plan.append((learner, "float"))
    return plan


class _Counter:
    """progress(done, total) over the whole experiment, a run at a time."""

    def __init__(self, progress: Progress | None, total: int):
        self.progress, self.total, self.done = progress, total, 0

    def __call__(self, runs: int = 1) -> None:
        self.done += runs
        if self.progress is not None:
            self.progress(self.done, self.total)


def _task(task, plan, seeds, trials, cap, workers, tell) -> dict:
    """One task's conditions, its perfect controller and its comparisons."""
    bsa83 = task == "bsa83"
    task_cap = cap if bsa83 else GYM_STEPS
    rows = []
    for learner, arithmetic in plan:
        if bsa83:
            lengths = run(learner, seeds, trials, cap, arithmetic, workers=workers, done=tell)
        else:
            lengths = _run_gym(learner, seeds, trials, arithmetic)
            tell(len(seeds))
        row = {"learner": learner, "arithmetic": arithmetic}
        row |= summarise(lengths, task_cap, run_cap=bsa83)
        rows.append(row | {"independence": independence(row, seeds, learner, arithmetic)})
    perfect = np.full((len(seeds), trials), task_cap, dtype=np.int64)
    return {
        "cap": task_cap,
        "scoring": "run cap" if bsa83 else "truncation",
        "conditions": rows,
        "perfect": summarise(perfect, task_cap, run_cap=bsa83, intervals=False),
        "comparisons": compare(rows),
    }


FIXED_PERIOD = 65536 // 8
"""Steps after which a fixed-point run's noise repeats: RND's 65,536 draws, 8 a step."""


def independence(summary: dict, seeds: Sequence[int], learner: str, arithmetic: str) -> dict:
    """How many of a condition's runs are independent: "n" (runs) and
    "n_effective"; a float run's generator is its own (n_effective = n),
    a fixed-point run's noise a phase of the listing's one 8,192-step
    cycle: "closest_steps" is the smallest gap between two runs' phases,
    in steps, and n_effective is measured from each run's mean scored
    trial in cycle order (:func:`asn.experiments.measures.dependence`)."""
    n = len(seeds)
    if arithmetic != "fixed" or learner not in FIXED_LEARNERS:
        return {"n": n, "n_effective": float(n), "noise": "a generator per run"}
    rnds = np.asarray(seeds, dtype=np.int64) % 65536
    phases = np.sort(cycle_position(rnds))
    gaps = np.diff(np.append(phases, phases[0] + 65536)) if n > 1 else np.array([65536])
    found = dependence(scored(summary).mean(axis=1), rnds)
    return {
        "n": n,
        "n_effective": round(found.n_effective, 1),
        "noise": f"phases of one {FIXED_PERIOD:,}-step cycle",
        "closest_steps": int(gaps.min()) // 8,
    }


def scored(summary: dict) -> np.ndarray:
    """A condition's per-run lengths as its task scores them (the run cap's, or as run)."""
    run_cap = summary.get("run_cap")
    return np.array(run_cap["lengths"] if run_cap else summary["lengths"])


def compare(rows: Sequence[dict]) -> list[dict]:
    """ASE with ACE against each other condition of its arithmetic, and float against fixed.

    Paired over the same seeds: each run's mean of its scored trials; the
    exact sign test (:func:`asn.experiments.measures.paired_sign_test`).
    """
    named = {(r["learner"], r["arithmetic"]): r for r in rows}
    critics = [key for key in named if key[0] == "ase-ace"]
    pairs = []
    for key in named:
        if key[0] != "ase-ace" and critics:
            same = ("ase-ace", key[1])
            pairs.append((same if same in named else critics[0], key))
    if len(critics) == 2:
        pairs.append((critics[0], critics[1]))
    return [_compare(named[a], named[b]) for a, b in pairs]


def _compare(first: dict, second: dict) -> dict:
    """Paired over the seeds within an arithmetic; unpaired across the two
    (float and fixed runs of a seed share no noise)."""
    a = scored(first).mean(axis=1)
    b = scored(second).mean(axis=1)
    named = {
        "first": [first["learner"], first["arithmetic"]],
        "second": [second["learner"], second["arithmetic"]],
    }
    if first["arithmetic"] != second["arithmetic"]:
        return {**named, "paired": False, **unpaired_difference(a, b)}
    return {
        **named,
        "paired": True,
        "first_longer": int(np.count_nonzero(a > b)),
        "second_longer": int(np.count_nonzero(a < b)),
        "p": paired_sign_test(a, b),
    }


def summarise(lengths: np.ndarray, cap: int, run_cap: bool = True, intervals: bool = True) -> dict:
    """A condition's figures, over runs: the raw lengths, the trial-cap measure and, with
    `run_cap`, BSA83's scoring (each with a 95% bootstrap interval over runs)."""
    lengths = np.asarray(lengths)
    reached = [scoring.trial_reaching(row, cap) for row in lengths]
    summary: dict = {
        "lengths": lengths.tolist(),
        "mean": lengths.mean(axis=0).tolist(),
        "total_steps": int(lengths.sum()),
        "trial_reaching_cap": reached,
        "reached_cap": _share_of([t is not None for t in reached], intervals),
    }
    if not run_cap:
        summary["bins"] = scoring.bins(lengths).mean(axis=0).tolist()
        return summary
    scores = [scoring.run_capped(row, lengths.shape[1], cap) for row in lengths]
    capped = np.array([row for row, _ in scores])
    per_run = scoring.bins(capped)
    interrupted = [trial for _, trial in scores]
    summary["run_cap"] = {
        "lengths": capped.tolist(),
        "interrupted_in_trial": interrupted,
        "bins": per_run.mean(axis=0).tolist(),
        "padded_share": padded_share(lengths, capped, cap).tolist(),
        "cut_by_cap": _share_of([t is not None for t in interrupted], intervals),
        "peak_bin": _statistic(per_run, _peak, intervals),
        "last_bin": _statistic(per_run[:, -1], np.mean, intervals),
    }
    return summary


def ran(lengths, trials: int, cap: int) -> np.ndarray:
    """The steps each trial ran before the run cap (runs, trials): a trial's
    length while the run's total stays under `cap`, the steps left at the
    one the cap cuts, 0 after (and 0 for trials never simulated).

    >>> ran([[3, 4, 5]], 4, 9).tolist()
    [[3, 4, 2, 0]]
    """
    rows = np.zeros((len(lengths), trials), dtype=np.int64)
    for k, row in enumerate(lengths):
        simulated = np.asarray(row, dtype=np.int64)[:trials]
        before = np.concatenate([[0], np.cumsum(simulated)[:-1]])
        rows[k, : simulated.size] = np.minimum(simulated, np.maximum(0, cap - before))
    return rows


def padded_share(lengths, capped, cap: int) -> np.ndarray:
    """Per bin of the mean curve, the share of its steps that is padding:
    1 - (steps run) / (steps scored), over all runs (0 for a bin of none).

    >>> padded_share([[3, 4, 5]], [[3, 4, 4, 4]], 9).tolist()  # bins of 5: one
    [0.4]
    """
    scored_steps = scoring.bins(capped).sum(axis=0)
    run_steps = scoring.bins(ran(lengths, np.shape(capped)[1], cap)).sum(axis=0)
    safe = np.where(scored_steps > 0, scored_steps, 1)
    return np.where(scored_steps > 0, 1.0 - run_steps / safe, 0.0)


def _share_of(flags, intervals: bool) -> dict:
    """A share of runs and its exact (Clopper-Pearson) 95% interval."""
    flags = np.asarray(flags, dtype=bool)
    figure: dict = {"value": share(flags)}
    if intervals:
        figure["interval"] = list(share_interval(int(flags.sum()), max(1, flags.size)))
    return figure


def _peak(per_run: np.ndarray) -> float:
    """The highest bin of the mean curve over runs (Figure 4's peak)."""
    return float(per_run.mean(axis=0).max())


def _statistic(values, statistic, intervals: bool) -> dict:
    """A statistic over runs (a row of `values` each) and its 95% bootstrap interval,
    resampling the runs (:func:`asn.experiments.measures.bootstrap_interval` over their
    indices)."""
    data = np.asarray(values, dtype=float)
    figure: dict = {"value": float(statistic(data))}
    if intervals:
        runs = np.arange(len(data))
        figure["interval"] = list(
            bootstrap_interval(runs, lambda i: statistic(data[i.astype(int)]))
        )
    return figure


def check_task(task: str) -> None:
    """Raise ExperimentError for an unknown task, or the gym task without gymnasium."""
    if task not in TASKS:
        raise ExperimentError(f"unknown task {task!r} (one of {', '.join(TASKS)})")
    if task == "gym":
        _gymnasium()


def _gymnasium():
    try:
        import gymnasium
    except ModuleNotFoundError:
        raise ExperimentError("the gym task needs gymnasium: pip install 'asn[gym]'") from None
    return gymnasium


# == Gymnasium's CartPole-v1, through the environment interface ================


def _run_gym(learner: str, seeds: Sequence[int], trials: int, arithmetic: str) -> np.ndarray:
    from asn.gym import run_gym

    return run_gym(learner, seeds, trials, arithmetic, max_steps=GYM_STEPS)


# == the tables =================================================================

TASK_TITLES = {
    "bsa83": "BSA83's cart-pole",
    "gym": "Gymnasium's CartPole-v1",
}


def label(row: dict) -> str:
    """A condition's name in the tables: the learner and its arithmetic."""
    return f"{row['learner']} {row['arithmetic']}"


def format_table(result: dict) -> str:
    """Each task's tables, 80 columns wide, and BSA83's statements beside ours."""
    lines: list[str] = []
    for task, block in result["tasks"].items():
        lines += _curves(result, task, block) + [""] + _headline(result, block) + [""]
        lines += _comparisons(result, block)
        if task == "bsa83":
            lines += [""] + _paper(result, block)
        lines.append("")
    return "\n".join(lines[:-1]) + "\n"


def _marks(bins: int) -> list[int]:
    """Up to six bins to print: the first, the last and four between."""
    return sorted({i * bins // 5 for i in range(5)} | {bins - 1})


def curve_of(row: dict) -> list[float]:
    return row["run_cap"]["bins"] if "run_cap" in row else row["bins"]


def _curves(result: dict, task: str, block: dict) -> list[str]:
    """Mean steps until failure over runs, bins of five trials, a row per condition."""
    trials, runs = result["trials"], result["runs"]
    if block["scoring"] == "run cap":
        how = (
            f"scored as BSA83 score: a run ends after {block['cap']:,} steps in all, "
            "its cut and unrun trials padded as the paper pads (p. 843)"
        )
    else:
        how = f"each trial truncated at {block['cap']:,} steps, as the environment does"
    head = [
        f"pole, {TASK_TITLES[task]}: {runs} runs x {trials} trials, seeds "
        f"{result['seeds'][0]}-{result['seeds'][-1]}",
        *textwrap.wrap(how, WIDTH),
        "mean steps until failure over the runs, in bins of 5 trials:",
    ]
    count = len(curve_of(block["perfect"]))
    marks = _marks(count)
    names = [f"{5 * m + 1}-{min(5 * m + 5, trials)}" for m in marks]
    lines = head + [f"{'condition':<15}" + "".join(f"{n:>9}" for n in names)]
    rows = [(label(r), curve_of(r)) for r in block["conditions"]]
    rows.append(("perfect", curve_of(block["perfect"])))
    for name, curve in rows:
        lines.append(f"{name:<15}" + "".join(f"{curve[m]:>9,.0f}" for m in marks))
    return lines + _padding(block, marks)


def _padding(block: dict, marks: list[int]) -> list[str]:
    """Each bin's padded share, for the conditions with cut runs."""
    padded = [
        (label(r), r["run_cap"]["padded_share"])
        for r in block["conditions"]
        if "run_cap" in r and any(r["run_cap"].get("padded_share", []))
    ]
    if not padded:
        return []
    lines = ["share of each bin that is padding (steps the run cap left unrun):"]
    for name, shares in padded:
        lines.append(f"{name:<15}" + "".join(f"{shares[m]:>9.0%}" for m in marks))
    return lines


def _share(figure: dict, runs: int) -> str:
    low, high = figure["interval"]
    return f"{round(figure['value'] * runs)}/{runs} [{low:.2f}, {high:.2f}]"


def _steps(figure: dict) -> str:
    low, high = figure["interval"]
    return f"{figure['value']:,.0f} ({low:,.0f}-{high:,.0f})"


def _headline(result: dict, block: dict) -> list[str]:
    """The headline figures with their 95% bootstrap intervals over runs."""
    runs, cap = result["runs"], f"{block['cap']:,}"
    if block["scoring"] != "run cap":
        lines = [f"{'condition':<15}{'runs with a trial of ' + cap + ' (95%)':>30}"]
        for row in block["conditions"]:
            lines.append(f"{label(row):<15}{_share(row['reached_cap'], runs):>30}")
        return lines
    lines = [
        "peak bin: 95% bootstrap over runs; shares: exact 95% (Clopper-Pearson); cut:",
        f"runs the run cap ended before the last trial; trial of {cap}: runs in which",
        f"one trial lasted {cap} steps",
        f"{'condition':<15}{'peak bin':>25}{'cut':>19}{'trial of ' + cap:>19}",
    ]
    for row in block["conditions"]:
        scores = row["run_cap"]
        lines.append(
            f"{label(row):<15}{_steps(scores['peak_bin']):>25}"
            f"{_share(scores['cut_by_cap'], runs):>19}{_share(row['reached_cap'], runs):>19}"
        )
    return lines + _phases(block)


def _phases(block: dict) -> list[str]:
    """What the fixed rows' runs share: one noise cycle, and how close their phases are."""
    fixed = [r for r in block["conditions"] if "closest_steps" in r.get("independence", {})]
    if not fixed:
        return []
    told = ", ".join(
        f"{label(r)} closest {r['independence']['closest_steps']:,} steps apart, "
        f"n_effective {r['independence']['n_effective']:.0f} of {r['independence']['n']}"
        for r in fixed
    )
    return textwrap.wrap(
        f"fixed-point runs are phases of the listing's one {FIXED_PERIOD:,}-step noise "
        f"cycle (RND = seed + k), not independent draws: {told} (n_effective: the "
        "runs that count as independent, from their outcomes in cycle order); float "
        "runs each have a generator of their own",
        WIDTH,
    )


def _comparisons(result: dict, block: dict) -> list[str]:
    """The paired sign tests, one line each."""
    lines = ["each run's mean scored trial; within an arithmetic paired over the same"]
    lines.append("seeds (sign test), float against fixed unpaired (they share no noise):")
    for c in block["comparisons"]:
        first, second = " ".join(c["first"]), " ".join(c["second"])
        if c.get("paired", True):
            text = (
                f"{first} vs {second}: longer in {c['first_longer']}, shorter in "
                f"{c['second_longer']} of {result['runs']} runs (p = {c['p']:.2g})"
            )
        else:
            low, high = c["interval"]
            text = (
                f"{first} less {second}: {c['difference']:+,.0f} steps "
                f"[{low:+,.0f}, {high:+,.0f}] (unpaired bootstrap; Mann-Whitney "
                f"p = {c['mann_whitney_p']:.2g})"
            )
        lines += textwrap.wrap(text, WIDTH, initial_indent="  ", subsequent_indent="    ")
    return lines


def _paper(result: dict, block: dict) -> list[str]:
    """BSA83's statements, each with the figure of ours it speaks of."""
    rows = {(r["learner"], r["arithmetic"]): r for r in block["conditions"]}
    ours = {
        "ase-ace runs cut by the cap": lambda r: _share(r["run_cap"]["cut_by_cap"], result["runs"]),
        "ase-ace peak": lambda r: _steps(r["run_cap"]["peak_bin"]),
        "ase alone": lambda r: "peak bin " + _steps(r["run_cap"]["peak_bin"]),
    }
    sized = comparable(result, block)
    if sized:
        lines = ["BSA83 (10 runs each) beside ours:"]
    else:
        lines = textwrap.wrap(
            f"BSA83 (10 runs of {scoring.TRIALS} trials, run cap {CAP:,}) beside ours: "
            f"not comparable, {result['runs']} runs of {result['trials']} trials, run "
            f"cap {block['cap']:,}; the paper's statements only:",
            WIDTH,
        )
    for claim in result["paper"]:
        said = f'"{claim["text"]}"' if claim["quoted"] else claim["text"]
        text = f"{claim['where']}: {said}"
        learner = "ase" if claim["claim"] == "ase alone" else "ase-ace"
        measure = ours.get(claim["claim"])
        here = [f"{a} {measure(r)}" for (n, a), r in rows.items() if n == learner and measure]
        if here and sized:
            text += "; here " + ", ".join(here)
        lines += _wrap(text)
    return lines


PAPER_RUNS = 10
"""Runs per condition in BSA83's Figure 4."""


def comparable(result: dict, block: dict) -> bool:
    """Whether the figures can stand beside BSA83's: at least the paper's
    runs, its trials and its run cap (a quick run is not comparable)."""
    return (
        result["runs"] >= PAPER_RUNS and result["trials"] >= scoring.TRIALS and block["cap"] >= CAP
    )


def _wrap(text: str) -> list[str]:
    """A statement wrapped to the table's width, never between 500 and 000."""
    kept = text.replace("500 000", "500\x00000")
    wrapped = textwrap.wrap(kept, WIDTH, initial_indent="  ", subsequent_indent="    ")
    return [line.replace("\x00", " ") for line in wrapped]


# == the record =================================================================


def run_sized(runs: int = 10, trials: int = scoring.TRIALS, cap: int = CAP) -> dict:
    """Every learner in both arithmetics on BSA83's task, runs from seed 0."""
    return experiment(LEARNERS, runs, trials, 0, cap, tasks=("bsa83",))


EXPERIMENT = Experiment(
    "pole",
    "the 1983 cart-pole",
    "the 1983 pole balancing: ASE with and without ACE",
    run_sized,
    format_table,
    "pole_figures",
    defaults={"runs": 10, "trials": scoring.TRIALS, "cap": CAP},
    quick={"runs": 2, "trials": 20, "cap": 10000},
)
