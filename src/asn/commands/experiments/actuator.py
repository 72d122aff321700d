"""`asn experiment actuator`: the four actuator modes; see :mod:`asn.experiments.actuator`."""

from __future__ import annotations

import argparse

from asn.commands.experiments.common import add_arguments as add_common
from asn.commands.experiments.common import curves_and_frozen, run_experiment
from asn.experiments import actuator

DEFAULT_COUNT = 16384  # a sample: all 65,536 take well over a minute on two cores


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """`asn experiment actuator`'s options: those every experiment takes."""
    add_common(parser, DEFAULT_COUNT, actuator.run)


figures = curves_and_frozen("actuator", "actuator", "actuator modes")
"""The PNGs --plot writes: actuator-curves.png and actuator-frozen.png."""


def run(args: argparse.Namespace) -> int:
    """Run the experiment; the exit status."""
    return run_experiment("actuator", args, actuator.run, actuator.format_table, figures)
