"""`asn experiment arithmetic`: see :mod:`asn.experiments.arithmetic`."""

from __future__ import annotations

import argparse

from asn.commands.experiments.common import add_arguments as add_common
from asn.commands.experiments.common import curves_and_frozen, run_experiment
from asn.experiments import arithmetic

DEFAULT_COUNT = 16384  # a sample: all 65,536 take well over a minute on two cores


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """`asn experiment arithmetic`'s options: those every experiment takes."""
    add_common(parser, DEFAULT_COUNT, arithmetic.run)


figures = curves_and_frozen("arithmetic", "arithmetic", "fixed point against float64")
"""The PNGs --plot writes: arithmetic-curves.png and arithmetic-frozen.png."""


def run(args: argparse.Namespace) -> int:
    """Run the experiment; the exit status."""
    return run_experiment("arithmetic", args, arithmetic.run, arithmetic.format_table, figures)
