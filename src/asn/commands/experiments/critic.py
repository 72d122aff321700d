"""`asn experiment critic`: infrequent evaluation and the critic.

See :mod:`asn.experiments.critic`. Besides the options every experiment
takes, `--arithmetic` defaults to both (one table each) and `--wide` adds the
session figures of every checkpoint above the 80-column table.
"""

from __future__ import annotations

import argparse

from asn.commands.experiments.common import add_arguments as add_common
from asn.commands.experiments.common import run_experiment
from asn.experiments import critic

DEFAULT_COUNT = critic.COUNT


DEFAULT_ARITHMETIC = "both"  # both arithmetics, one table each


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """`asn experiment critic`'s options: the ones every experiment takes."""
    add_common(parser, DEFAULT_COUNT, critic.run)


def run(args: argparse.Namespace) -> int:
    """Run the experiment; the exit status."""
    if args.arithmetic is None:
        args.arithmetic = DEFAULT_ARITHMETIC
    return run_experiment(critic.EXPERIMENT, args)
