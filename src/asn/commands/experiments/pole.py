"""`asn experiment pole`: BSA83's pole balancing, scored as BSA83 score it; tables, JSON, PNG.

    asn experiment pole [--count R] [--trials T] [--seed S] [--cap N]
                        [--task bsa83|gym|both] [--arithmetic float|fixed|both]
                        [--learner NAME ...] [--workers W] [--no-progress]
                        [--json [PATH]] [--plot DIR]

Parses, calls :func:`asn.experiments.pole.experiment`, prints its
:func:`~asn.experiments.pole.format_table`.  ``--count``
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
from pathlib import Path

from asn.commands.arguments import int_from, positive_int
from asn.commands.jobs import JobError, check_json_target, check_output, progress_bar, say_written
from asn.experiments import pole as lab
from asn.files import atomic_write_text

NAME = "asn experiment pole"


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
        sys.stdout.write(lab.format_table(result))
        if args.json is not None:
            atomic_write_text(args.json, json.dumps(result, indent=1) + "\n")
            say_written(args.json)
    if args.plot is not None:
        _plot(result, Path(args.plot) / "pole.png")


def _plot(result: dict, path: Path) -> None:
    from asn.plots import pole_figure, save_png

    path.parent.mkdir(parents=True, exist_ok=True)
    save_png(pole_figure(result), path)
    say_written(path)
