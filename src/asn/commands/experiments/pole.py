"""`asn experiment pole`: BSA83's pole balancing, scored as BSA83 score it; tables, JSON, PNG.

    asn experiment pole [--count R] [--trials T] [--seed S] [--cap N]
                        [--task bsa83|gym|both] [--arithmetic float|fixed|both]
                        [--learner NAME ...] [--workers W] [--no-progress]
                        [--json [PATH]] [--plot DIR]

Parses, calls :func:`asn.experiments.pole.experiment`, prints.  ``--count``
is the number of runs (``--runs`` is accepted for it, its older name).
``--cap N`` is BSA83's run cap: a bsa83 run ends once it has lasted N steps
in all, its interrupted and unrun trials padded as the paper pads them
(:mod:`asn.pole.scoring`); the second measure counts the runs in which one
trial lasted N steps.  ``--task`` is BSA83's cart-pole (bsa83, the default),
Gymnasium's CartPole-v1 (gym, the optional extra ``asn[gym]``; its own
500-step truncation) or both.  ``--arithmetic`` runs the ASE and the ACE in
float, in 16-bit cells (:mod:`asn.pole.fixed`) or both (the default; the
baselines are float).  ``--workers`` runs that many runs at once (default:
every core).  The tables fit 80 columns: per condition the mean over runs of
the steps until failure in bins of five trials, then each headline figure
with its 95% bootstrap interval over runs, the paired comparisons, and BSA83's
own statements beside ours.  ``--json`` writes the plain data (to stdout
without a path); ``--plot DIR`` writes ``pole.png`` (DIR made if missing).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import textwrap
from pathlib import Path

from asn.commands.arguments import int_from, positive_int
from asn.commands.jobs import JobError, check_json_target, check_output, progress_bar, say_written
from asn.experiments import pole as lab
from asn.files import atomic_write_text

NAME = "asn experiment pole"
WIDTH = 80


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The options of `asn experiment pole`."""
    parser.add_argument(
        "--count",
        "--runs",
        dest="count",
        type=int_from(1),
        default=lab.RUNS,
        metavar="R",
        help=f"runs, run k from seed + k (default {lab.RUNS}; --runs is the same)",
    )
    parser.add_argument(
        "--trials", type=int_from(1), default=100, help="trials a run (default 100, BSA83's)"
    )
    parser.add_argument(
        "--seed", type=int_from(0), default=0, help="run k draws from seed + k (default 0)"
    )
    parser.add_argument(
        "--cap",
        type=int_from(1),
        default=lab.CAP,
        metavar="N",
        help="steps a bsa83 run may last in all, BSA83's run cap (default 500000); "
        "the second measure: a trial that lasts N steps",
    )
    parser.add_argument(
        "--task",
        choices=(*lab.TASKS, "both"),
        default="bsa83",
        help="BSA83's cart-pole, Gymnasium's CartPole-v1 (gym), or both (default bsa83)",
    )
    parser.add_argument(
        "--arithmetic",
        choices=(*lab.ARITHMETICS, "both"),
        default="both",
        help="the ASE and ACE in float64 (1983's), 16-bit fixed point, or both (default both)",
    )
    parser.add_argument(
        "--learner",
        action="append",
        choices=lab.LEARNERS,
        help="a learner (repeatable; default all: ase-ace ase q random)",
    )
    parser.add_argument(
        "--workers", type=positive_int, metavar="W", help="runs at once (default: every core)"
    )
    parser.add_argument(
        "--no-progress", action="store_true", help="no progress bar, even on a terminal"
    )
    parser.add_argument(
        "--json",
        nargs="?",
        const="-",
        metavar="PATH",
        help="write the results as JSON (to stdout without PATH)",
    )
    parser.add_argument("--plot", metavar="DIR", help="write pole.png into DIR (made if missing)")


def run(args: argparse.Namespace) -> int:
    """Run the experiment; print the tables (and JSON, PNG); the exit status."""
    learners = args.learner or list(lab.LEARNERS)
    tasks = list(lab.TASKS) if args.task == "both" else [args.task]
    try:
        for task in tasks:
            lab.check_task(task)
        if args.plot is not None:
            _check_matplotlib()
            check_output(Path(args.plot) / "pole.png")
        check_json_target(args.json)
    except (lab.ExperimentError, _Refused, JobError) as e:
        sys.stderr.write(f"{NAME}: {e}\n")
        return 2
    workers = args.workers or os.cpu_count() or 1
    with progress_bar(args, "experiment pole", unit="runs") as bar:
        result = lab.experiment(
            learners,
            args.count,
            args.trials,
            args.seed,
            args.cap,
            tasks=tasks,
            arithmetic=args.arithmetic,
            workers=workers,
            progress=bar,
        )
    try:
        _write(args, result)
    except OSError as e:
        sys.stderr.write(f"{NAME}: {e}\n")
        return 1
    return 0


class _Refused(Exception):
    """An option this installation cannot honour (matplotlib missing)."""


def _check_matplotlib() -> None:
    from asn.plots import MissingExtra, check_matplotlib

    try:
        check_matplotlib()
    except MissingExtra as e:
        raise _Refused(str(e)) from None


def _write(args: argparse.Namespace, result: dict) -> None:
    if args.json == "-":
        sys.stdout.write(json.dumps(result) + "\n")
    else:
        sys.stdout.write(table(result))
        if args.json is not None:
            atomic_write_text(args.json, json.dumps(result, indent=1) + "\n")
            say_written(args.json)
    if args.plot is not None:
        _plot(result, Path(args.plot) / "pole.png")


TASK_TITLES = {
    "bsa83": "BSA83's cart-pole",
    "gym": "Gymnasium's CartPole-v1",
}


def label(row: dict) -> str:
    """A condition's name in the tables: the learner and its arithmetic."""
    return f"{row['learner']} {row['arithmetic']}"


def table(result: dict) -> str:
    """Each task's tables, 80 columns wide, and BSA83's statements beside ours."""
    lines: list[str] = []
    for task, block in result["tasks"].items():
        lines += _curves(result, task, block) + [""] + _figures(result, block) + [""]
        lines += _comparisons(result, block)
        if task == "bsa83":
            lines += [""] + _paper(result, block)
        lines.append("")
    return "\n".join(lines[:-1]) + "\n"


def _marks(bins: int) -> list[int]:
    """Up to six bins to print: the first, the last and four between."""
    return sorted({i * bins // 5 for i in range(5)} | {bins - 1})


def _curve_of(row: dict) -> list[float]:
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
    count = len(_curve_of(block["perfect"]))
    marks = _marks(count)
    names = [f"{5 * m + 1}-{min(5 * m + 5, trials)}" for m in marks]
    lines = head + [f"{'condition':<15}" + "".join(f"{n:>9}" for n in names)]
    rows = [(label(r), _curve_of(r)) for r in block["conditions"]]
    rows.append(("perfect", _curve_of(block["perfect"])))
    for name, curve in rows:
        lines.append(f"{name:<15}" + "".join(f"{curve[m]:>9,.0f}" for m in marks))
    return lines


def _share(figure: dict, runs: int) -> str:
    low, high = figure["interval"]
    return f"{round(figure['value'] * runs)}/{runs} ({low:.2f}-{high:.2f})"


def _steps(figure: dict) -> str:
    low, high = figure["interval"]
    return f"{figure['value']:,.0f} ({low:,.0f}-{high:,.0f})"


def _figures(result: dict, block: dict) -> list[str]:
    """The headline figures with their 95% bootstrap intervals over runs."""
    runs, cap = result["runs"], f"{block['cap']:,}"
    if block["scoring"] != "run cap":
        lines = [f"{'condition':<15}{'runs with a trial of ' + cap + ' (95%)':>30}"]
        for row in block["conditions"]:
            lines.append(f"{label(row):<15}{_share(row['reached_cap'], runs):>30}")
        return lines
    lines = [
        "95% bootstrap intervals over runs; cut: runs the run cap ended before the",
        f"last trial; trial of {cap}: runs in which one trial lasted {cap} steps",
        f"{'condition':<15}{'peak bin':>25}{'cut':>19}{'trial of ' + cap:>19}",
    ]
    for row in block["conditions"]:
        scores = row["run_cap"]
        lines.append(
            f"{label(row):<15}{_steps(scores['peak_bin']):>25}"
            f"{_share(scores['cut_by_cap'], runs):>19}{_share(row['reached_cap'], runs):>19}"
        )
    return lines


def _comparisons(result: dict, block: dict) -> list[str]:
    """The paired sign tests, one line each."""
    lines = ["paired over the same seeds (each run's mean scored trial; sign test):"]
    for c in block["comparisons"]:
        first, second = " ".join(c["first"]), " ".join(c["second"])
        lines.append(
            f"  {first} vs {second}: longer in {c['first_longer']}, shorter in "
            f"{c['second_longer']} of {result['runs']} runs (p = {c['p']:.2g})"
        )
    return lines


def _paper(result: dict, block: dict) -> list[str]:
    """BSA83's statements, each with the figure of ours it speaks of."""
    rows = {(r["learner"], r["arithmetic"]): r for r in block["conditions"]}
    ours = {
        "ase-ace runs cut by the cap": lambda r: _share(r["run_cap"]["cut_by_cap"], result["runs"]),
        "ase-ace peak": lambda r: _steps(r["run_cap"]["peak_bin"]),
        "ase alone": lambda r: "peak bin " + _steps(r["run_cap"]["peak_bin"]),
    }
    lines = ["BSA83 (10 runs each) beside ours:"]
    for claim in result["paper"]:
        said = f'"{claim["text"]}"' if claim["quoted"] else claim["text"]
        text = f"{claim['where']}: {said}"
        learner = "ase" if claim["claim"] == "ase alone" else "ase-ace"
        measure = ours.get(claim["claim"])
        here = [f"{a} {measure(r)}" for (n, a), r in rows.items() if n == learner and measure]
        if here:
            text += "; here " + ", ".join(here)
        lines += _wrap(text)
    return lines


def _wrap(text: str) -> list[str]:
    """A statement wrapped to the table's width, never between 500 and 000."""
    kept = text.replace("500 000", "500\x00000")
    wrapped = textwrap.wrap(kept, WIDTH, initial_indent="  ", subsequent_indent="    ")
    return [line.replace("\x00", " ") for line in wrapped]


def figure(result: dict):
    """A panel per task: the binned mean curve of each condition against trials.

    BSA83's panel is on a log axis (its curves span 20 to 500,000 steps) and
    shows the perfect controller's line; trials are counted in whole numbers.
    """
    from matplotlib.figure import Figure
    from matplotlib.ticker import MaxNLocator

    tasks = list(result["tasks"])
    fig = Figure(figsize=(7 * len(tasks), 4.8), layout="constrained")
    for i, task in enumerate(tasks):
        block = result["tasks"][task]
        ax = fig.add_subplot(1, len(tasks), i + 1)
        for k, row in enumerate(block["conditions"]):
            curve = _curve_of(row)
            ends = [min(5 * (m + 1), result["trials"]) for m in range(len(curve))]
            style = "--" if row["arithmetic"] == "fixed" else "-"
            ax.plot(ends, curve, style, color=f"C{k}", marker=".", label=label(row))
        ax.axhline(block["cap"], color="grey", linewidth=0.8, label="perfect")
        if task == "bsa83":
            ax.set_yscale("log")
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
        ax.set_xlabel("TRIALS (a point per bin of 5)")
        ax.set_ylabel("TIME STEPS UNTIL FAILURE (mean of runs)")
        ax.set_title(f"{TASK_TITLES[task]}, {result['runs']} runs, {block['scoring']}")
        ax.legend(fontsize="small", loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.suptitle("Cart-pole (after Barto, Sutton and Anderson 1983, Fig. 4)")
    return fig


def _plot(result: dict, path: Path) -> None:
    from asn.plots import save_png

    path.parent.mkdir(parents=True, exist_ok=True)
    save_png(figure(result), path)
    say_written(path)
