"""`asn plot KIND [...]`: figures of a run or of a census, written as PNG files.

Over :mod:`asn.plots` (matplotlib, the optional extra asn[plot]). A folder
or file that cannot be written is one line naming the user's path and the
reason in words: `asn plot: --out /etc/passwd is a file, not a folder`.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path

from asn import plots
from asn.census import APPENDIX_A, Session, census
from asn.commands.arguments import add_session_arguments, positive_int, rnd_state, states_from
from asn.commands.jobs import JobError, make_folder, reason, say_written
from asn.commands.parser import Parser
from asn.core.machine import APPENDIX_A_RND
from asn.progress import Progress

RUN_KINDS = [
    ("trajectory", "the joints against steps, and the path in the workspace"),
    ("learning", "the payoff P against steps"),
    ("weights", "the weights as a heat map after learning"),
]


class PlotError(Exception):
    """A figure that cannot be written: a one-line message and an exit status."""

    def __init__(self, message: str, status: int = 1):
        super().__init__(message)
        self.status = status


def parser() -> argparse.ArgumentParser:
    """`asn plot`'s arguments: one subcommand per kind of figure."""
    p = Parser(
        prog="asn plot",
        description="Draw figures of a run or of a census as PNG files "
        "(needs the extra asn[plot]).",
    )
    kinds = p.add_subparsers(dest="kind", required=True, metavar="KIND")
    for kind, text in RUN_KINDS:
        sub = kinds.add_parser(kind, help=text, description=f"One run: {text}.")
        sub.add_argument(
            "--rnd",
            type=rnd_state,
            default=APPENDIX_A_RND,
            help=f"the RND state (default {APPENDIX_A_RND})",
        )
        add_session_arguments(sub, states=False, workers=False)
        _out_option(sub)
    sub = kinds.add_parser(
        "census",
        help="learning curve quartiles and distances of a census",
        description="A census: median and quartiles of the payoff "
        "against steps, and the distances at the checkpoints.",
    )
    add_session_arguments(sub)
    sub.add_argument(
        "--curve-every",
        type=positive_int,
        default=20,
        metavar="N",
        help="sample the payoff every N steps (default 20)",
    )
    _out_option(sub)
    return p


def _out_option(sub: argparse.ArgumentParser) -> None:
    sub.add_argument(
        "--out",
        default=".",
        metavar="DIR",
        help="folder for the PNG files, made if need be (default: here)",
    )


def main(argv: Sequence[str] | None = None) -> int:
    """`asn plot KIND [...]`: write the figures, print their paths; the exit status."""
    args = parser().parse_args(argv)
    session = APPENDIX_A.replace(learn_steps=args.learn_steps)
    try:
        plots.check_matplotlib()
        out = make_folder(args.out, f"--out {args.out}")
        for name, fig in _figures(args, session):
            say_written(_save(fig, out / name))
    except plots.MissingExtra as error:
        sys.stderr.write(f"asn plot: {error}\n")
        return 2
    except (PlotError, JobError) as error:
        sys.stderr.write(f"asn plot: {error}\n")
        return error.status
    return 0


def _save(fig, path: Path) -> Path:
    try:
        return plots.save_png(fig, path)
    except OSError as error:
        raise PlotError(f"cannot write {path}: {reason(error)}") from None


def _figures(args: argparse.Namespace, session: Session) -> list:
    if args.kind == "census":
        with Progress("census", unit="machine-steps") as progress:
            result = census(
                states_from(args),
                session=session,
                curve_every=args.curve_every,
                workers=args.workers,
                progress=progress,
            )
        return [
            ("census-learning.png", plots.census_learning_figure(result)),
            ("census-distance.png", plots.census_distance_figure(result)),
        ]
    trace = plots.session_trace(args.rnd, session)
    if args.kind == "trajectory":
        return [(f"trajectory-{args.rnd}.png", plots.trajectory_figure(trace))]
    if args.kind == "learning":
        return [(f"learning-{args.rnd}.png", plots.learning_figure(trace))]
    title = f"rnd {args.rnd}: weights after {session.learn_steps[-1]} steps"
    return [(f"weights-{args.rnd}.png", plots.weights_figure(trace["weights"], title=title))]
