"""`asn experiment NAME [...]`: the experiments of "Beyond 1982".

Each experiment is a record of :data:`asn.experiments.registry.EXPERIMENTS`
(its name and what it measures) and a module NAME of
:mod:`asn.commands.experiments` (its options and its run), imported only
when it runs.
"""

from __future__ import annotations

import importlib
import sys
from collections.abc import Sequence

from asn.commands.parser import Parser
from asn.experiments.registry import EXPERIMENTS, named


def main(argv: Sequence[str]) -> int:
    """Run one experiment; the exit status (2, with the usage, for no NAME)."""
    args = list(argv)
    if not args:
        sys.stderr.write(_usage())
        return 2
    if args[0] in ("-h", "--help"):
        sys.stdout.write(_usage())
        return 0
    record = named(args[0])
    if record is None:
        known = ", ".join(e.name for e in EXPERIMENTS)
        sys.stderr.write(f"asn experiment: unknown experiment {args[0]!r} (one of {known})\n")
        return 2
    module = importlib.import_module(f"asn.commands.experiments.{record.name}")
    parser = Parser(prog=f"asn experiment {record.name}", description=record.about)
    module.add_arguments(parser)
    return int(module.run(parser.parse_args(args[1:])) or 0)


def _usage() -> str:
    lines = ["usage: asn experiment NAME [options]   (asn experiment NAME --help)", ""]
    lines += [f"  {e.name:<15} {e.about}" for e in EXPERIMENTS]
    return "\n".join(lines) + "\n"
