"""`asn experiment critic`: infrequent evaluation and the critic.

See :mod:`asn.experiments.critic`. Besides the options every experiment
takes, `--arithmetic` defaults to both (one table each) and `--wide` adds the
session figures of every checkpoint above the 80-column table.
"""

from __future__ import annotations

import argparse

from asn.commands.experiments.common import add_arguments as add_common
from asn.commands.experiments.common import curves_and_frozen, run_experiment
from asn.experiments import critic

DEFAULT_COUNT = 1024  # a sample: both arithmetics of 12 conditions


DEFAULT_ARITHMETIC = "both"  # both arithmetics, one table each


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """`asn experiment critic`'s options: the ones every experiment takes."""
    add_common(parser, DEFAULT_COUNT, critic.run)


_figures = curves_and_frozen("critic", "condition", "infrequent evaluation and the critic")


def figures(document: dict) -> dict:
    """The PNGs --plot writes: critic-curves.png and critic-frozen.png, each
    row named by its condition and arithmetic."""
    rows = [_named(row) for row in document["rows"]]
    return _figures({**document, "rows": rows})


def _named(row: dict) -> dict:
    """The row, its condition followed by its arithmetic where it has one."""
    kind = row.get("arithmetic")
    return {**row, "condition": f"{row['condition']}, {kind}"} if kind else row


def run(args: argparse.Namespace) -> int:
    """Run the experiment; the exit status."""
    if args.arithmetic is None:
        args.arithmetic = DEFAULT_ARITHMETIC
    return run_experiment("critic", args, critic.run, critic.format_table, figures)
