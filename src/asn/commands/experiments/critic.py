"""`asn experiment critic`: infrequent evaluation and the critic.

See :mod:`asn.experiments.critic`. Besides the options every experiment
takes, `--arithmetic` defaults to both (one table each), `--wide` adds the
session figures of every checkpoint above the 80-column table and `--sweep`
adds the declared sweep of the payoff critic's resolution (a table more).
"""

from __future__ import annotations

import argparse

from asn.commands.experiments.common import add_arguments as add_common
from asn.commands.experiments.common import run_experiment
from asn.experiments import critic

DEFAULT_COUNT = critic.COUNT


DEFAULT_ARITHMETIC = "both"  # both arithmetics, one table each


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """`asn experiment critic`'s options: the ones every experiment takes, and --sweep."""
    add_common(parser, DEFAULT_COUNT, critic.run)
    boxes = ", ".join(str(k) for k in critic.SWEEP)
    parser.add_argument(
        "--sweep",
        action="store_true",
        help=f"also the payoff critic on {boxes} boxes per joint (declared; off by default)",
    )


def run(args: argparse.Namespace) -> int:
    """Run the experiment; the exit status."""
    if args.arithmetic is None:
        args.arithmetic = DEFAULT_ARITHMETIC
    return run_experiment(critic.EXPERIMENT, args, sweep=args.sweep)
