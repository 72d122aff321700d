"""`asn experiment actuator`: the four actuator modes; see :mod:`asn.experiments.actuator`."""

from __future__ import annotations

import argparse

from asn.commands.experiments.common import add_arguments as add_common
from asn.commands.experiments.common import run_experiment
from asn.experiments import actuator

DEFAULT_COUNT = actuator.COUNT


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """`asn experiment actuator`'s options: those every experiment takes."""
    add_common(parser, DEFAULT_COUNT, actuator.run)


def run(args: argparse.Namespace) -> int:
    """Run the experiment; the exit status."""
    return run_experiment(actuator.EXPERIMENT, args)
