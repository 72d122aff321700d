"""`asn experiment arithmetic`: see :mod:`asn.experiments.arithmetic`."""

from __future__ import annotations

import argparse

from asn.commands.experiments.common import add_arguments as add_common
from asn.commands.experiments.common import run_experiment
from asn.experiments import arithmetic

DEFAULT_COUNT = arithmetic.COUNT


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """`asn experiment arithmetic`'s options: those every experiment takes."""
    add_common(parser, DEFAULT_COUNT, arithmetic.run)


def run(args: argparse.Namespace) -> int:
    """Run the experiment; the exit status."""
    return run_experiment(arithmetic.EXPERIMENT, args)
