"""`asn sweep [...]`: the census over a grid of C and STD, as a table or JSON.

Over :func:`asn.census.sweep`, :func:`asn.census.summarize` and
:func:`asn.census.format_sweep`. The general core's options
(:data:`asn.core.config.OPTIONS`, all but ``joints``: the session's starts
are three joints) change the machines' configuration; none given is the 1982
program, the document then as it always was.
"""

from __future__ import annotations

import argparse
from collections.abc import Sequence

from asn.census import APPENDIX_A, VERSION, format_sweep, summarize, sweep
from asn.commands.arguments import add_option_arguments, cells, config_from, states_from
from asn.commands.jobs import add_job_arguments, run_job
from asn.commands.parser import Parser
from asn.core.config import OPTIONS

SWEPT_OPTIONS = tuple(option.name for option in OPTIONS if option.name != "joints")
"""The options `asn sweep` takes: every one but joints (the session's starts are three)."""


def parser() -> argparse.ArgumentParser:
    """`asn sweep`'s arguments."""
    p = Parser(
        prog="asn sweep",
        description="The census over a grid of C and STD (the learning "
        "phase's; the frozen runs always use 0 C ! 0 STD !).",
    )
    p.add_argument(
        "--c",
        type=cells,
        default="10,100",
        metavar="C[,C...]",
        help="values of C (default: 10,100)",
    )
    p.add_argument(
        "--std",
        type=cells,
        default="20,200",
        metavar="STD[,STD...]",
        help="values of STD (default: 20,200)",
    )
    add_job_arguments(p)
    add_option_arguments(p, SWEPT_OPTIONS)
    return p


def main(argv: Sequence[str] | None = None) -> int:
    """`asn sweep [...]`: the census at each (C, STD); the exit status."""
    p = parser()
    args = p.parse_args(argv)
    states = states_from(args)
    base = APPENDIX_A.replace(
        learn_steps=args.learn_steps, frozen_steps=args.frozen_steps, config=config_from(p, args)
    )

    def job(executor, progress):
        points = sweep(
            args.c,
            args.std,
            states,
            session=base,
            executor=executor,
            workers=args.workers,
            chunk=args.chunk,
            progress=progress,
        )
        summaries = [summarize(p["result"], base.replace(c=p["c"], std=p["std"])) for p in points]
        document = {
            "format": "asn-sweep",
            "version": VERSION,
            "c": args.c,
            "std": args.std,
            "points": summaries,
        }
        return document, format_sweep(summaries, wide=args.wide)

    return run_job("sweep", args, job)
