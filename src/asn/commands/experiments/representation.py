"""`asn experiment representation`: see :mod:`asn.experiments.representation`."""

from __future__ import annotations

import argparse

from asn.commands.experiments.common import add_arguments as add_common
from asn.commands.experiments.common import run_experiment
from asn.experiments import representation

DEFAULT_COUNT = representation.COUNT


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """`asn experiment representation`'s options: those every experiment takes."""
    add_common(parser, DEFAULT_COUNT, representation.run)


def run(args: argparse.Namespace) -> int:
    """Run the experiment; the exit status."""
    return run_experiment(representation.EXPERIMENT, args)
