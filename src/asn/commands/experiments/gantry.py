"""`asn experiment gantry`: the 1982 ASN on the MuJoCo gantry against the crude arm.

Over :func:`asn.experiments.gantry.experiment`; needs the optional extra
`asn[gantry]` (MuJoCo), and matplotlib for the trajectory of --plot.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from asn.census import APPENDIX_A, TAIL
from asn.commands.arguments import checkpoints, frozen_steps, int_from
from asn.commands.jobs import (
    JobError,
    check_json_target,
    check_output,
    make_folder,
    progress_bar,
    reason,
    say_written,
)
from asn.core.plant import PlantError
from asn.experiments import gantry as lab

NAME = "experiment gantry"


def _settles(text: str) -> list[float]:
    try:
        values = [float(part) for part in text.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"not seconds: {text!r}") from None
    if not all(0 < v <= 10 for v in values):
        raise argparse.ArgumentTypeError(f"settling times are seconds in (0, 10], got {text!r}")
    return values


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The experiment's options."""
    parser.add_argument(
        "--count",
        type=int_from(1, 65536, "1..65536"),
        default=lab.COUNT,
        metavar="N",
        help=f"RND states spread evenly over 0..65535, 45974 among them (default {lab.COUNT})",
    )
    parser.add_argument(
        "--settle",
        type=_settles,
        metavar="S[,S...]",
        default=list(lab.SETTLES),
        help="the gantry's settling times per ACT, simulated seconds "
        f"(default {','.join(f'{s:g}' for s in lab.SETTLES)})",
    )
    parser.add_argument(
        "--learn-steps",
        type=checkpoints,
        metavar="N[,N...]",
        default="1000,2000",
        help="learning checkpoints, increasing (default: 1000,2000)",
    )
    parser.add_argument(
        "--frozen-steps",
        type=frozen_steps,
        default=100,
        metavar="N",
        help=f"steps of each frozen run (default: 100; at least {TAIL})",
    )
    parser.add_argument(
        "--json",
        nargs="?",
        const="-",
        metavar="PATH",
        help="write the results as JSON to PATH, or to stdout with no PATH",
    )
    parser.add_argument(
        "--plot", metavar="DIR", help="write gantry.png and gantry-trajectory.png into DIR"
    )
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")


def run(args: argparse.Namespace) -> int:
    """Run the experiment, print its table (or JSON); the exit status."""
    try:
        _check_targets(args)
        _run(args)
    except JobError as error:
        sys.stderr.write(f"asn {NAME}: {error}\n")
        return error.status
    except PlantError as error:
        sys.stderr.write(f"asn {NAME}: {error}\n")
        return 1
    return 0


def _check_targets(args: argparse.Namespace) -> None:
    check_json_target(args.json)
    if args.plot is not None:
        make_folder(args.plot, f"--plot {args.plot}")
        for name in ("gantry.png", "gantry-trajectory.png"):
            check_output(Path(args.plot) / name)
    from asn.plants.gantry import gantry_available

    missing = gantry_available()
    if missing:
        raise JobError(missing, 2)


def _run(args: argparse.Namespace) -> None:
    rnds = lab.sample(args.count)
    session = APPENDIX_A.replace(learn_steps=args.learn_steps, frozen_steps=args.frozen_steps)
    runs: dict = {}
    with progress_bar(args, "experiment gantry", unit="runs") as bar:
        document = lab.experiment(rnds, args.settle, session=session, progress=bar, keep=runs)
    if args.json == "-":
        sys.stdout.write(json.dumps(document, indent=1) + "\n")
    else:
        sys.stdout.write(lab.format_experiment(document))
    if args.json not in (None, "-"):
        _write(args.json, lambda p: _write_json(p, document))
        say_written(args.json)
    if args.plot is not None:
        _plots(Path(args.plot), runs, args.settle[0], session)


def _write_json(path, document: dict) -> None:
    from asn.files import atomic_write_text

    atomic_write_text(path, json.dumps(document, indent=1) + "\n")


def _plots(folder: Path, runs: dict, settle: float, session) -> None:
    reference = lab.APPENDIX_A_RND
    if not any(r.rnd == reference for r in runs["crude"]):
        reference = runs["crude"][0].rnd
    _write(folder / "gantry.png", lambda p: lab.picture(p, reference, settle, session))
    say_written(folder / "gantry.png")
    try:
        _write(folder / "gantry-trajectory.png", lambda p: lab.plot_trajectory(p, runs, reference))
    except ImportError:
        raise JobError("the trajectory needs matplotlib: pip install 'asn[plot]'", 2) from None
    say_written(folder / "gantry-trajectory.png")


def _write(path, write) -> None:
    try:
        write(path)
    except OSError as error:  # FileWriteError among them
        raise JobError(f"cannot write {path}: {reason(error)}") from None
