"""The `asn` command line: the only package that parses arguments.

`asn` alone (or `asn FILE`) is the FORTH shell; `asn replay` replays
Appendix A; `asn census`, `asn sweep` and `asn plot` run the batch jobs of
:mod:`asn.census` and :mod:`asn.plots`. Each subcommand is one small module
here over library calls, imported only when it runs; nothing in the library
imports this package. `asn --help` is made from the parsers themselves: the
shell's options, and each subcommand of :data:`SUBCOMMANDS` in the first
sentence of its parser's description. Ports no FORTH word.
"""

from __future__ import annotations

import importlib
import os
import sys
import textwrap
from collections.abc import Callable, Sequence
from importlib import metadata

SUBCOMMANDS = {
    "replay": "asn.commands.replay:main",
    "census": "asn.commands.census:main",
    "sweep": "asn.commands.sweep:main",
    "plot": "asn.commands.plot:main",
    "experiment": "asn.commands.experiment:main",
    "report": "asn.commands.report:main",
    "plant": "asn.commands.plant:main",
    "shell": "asn.commands.shell:subcommand",
}
"""Each subcommand's function, as module:function, imported only when it runs."""

Command = Callable[[list[str]], int | None]


def command(name: str) -> Command:
    """The function that runs subcommand `name`."""
    module, function = SUBCOMMANDS[name].split(":")
    return getattr(importlib.import_module(module), function)


def summary(name: str) -> str:
    """Subcommand `name` in one sentence: its parser's description, else its docstring's."""
    module = importlib.import_module(SUBCOMMANDS[name].split(":")[0])
    make = getattr(module, "parser", None) or getattr(module, "_parser", None)
    text = make().description if make is not None else None
    if not text:
        text = (module.__doc__ or name).split("\n")[0].split("`: ", 1)[-1]
    first = " ".join(text.split()).split(". ")[0].rstrip(".")
    return first[:1].upper() + first[1:] + "."


def subcommand_lines(width: int = 79) -> str:
    """The help's table of subcommands: one entry each, wrapped to `width`."""
    entries = [(name, summary(name)) for name in SUBCOMMANDS]
    entries.append(("help", "This text (also -h, --help)."))
    column = max(len(name) for name, _ in entries) + 4
    lines = []
    for name, text in entries:
        lead = f"  {name}".ljust(column)
        lines += textwrap.wrap(text, width, initial_indent=lead, subsequent_indent=" " * column)
    return "\n".join(lines)


def help_text() -> str:
    """`asn --help`: the shell's parser's help, whose epilog lists the subcommands."""
    from asn.commands.shell import parser

    return parser().format_help()


def version() -> str:
    """The installed package's version, from its metadata."""
    try:
        return metadata.version("asn")
    except metadata.PackageNotFoundError:
        return "unknown (not installed)"


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the `asn` console command; returns the exit status."""
    args = list(sys.argv[1:] if argv is None else argv)
    if args and args[0] in ("help", "-h", "--help"):
        sys.stdout.write(help_text())
        return 0
    if args[:1] == ["--version"]:
        sys.stdout.write(f"asn {version()}\n")
        return 0
    if args and args[0] in SUBCOMMANDS:
        return _run(command(args[0]), args[1:])
    late = misplaced_subcommand(args)
    if late is not None:
        sys.stderr.write(late)
        return 2
    from asn.commands.shell import main as shell

    return _run(shell, args)


def misplaced_subcommand(args: list[str]) -> str | None:
    """The hint for a subcommand after the shell's options (`asn --rnd 5 replay`), or None.

    A word is the shell's FILE when no option before it takes it as a value;
    a FILE that names a subcommand and is no file is the subcommand, late.
    """
    from asn.commands.shell import parser

    valued = {
        option
        for action in parser()._actions
        if action.nargs != 0
        for option in action.option_strings
    }
    previous = None
    for at, word in enumerate(args):
        taken, previous = previous in valued, word
        if taken or word.startswith("-") and word != "--":
            continue
        if word in SUBCOMMANDS and not os.path.exists(word):
            return (
                f"asn: {word} after {' '.join(args[:at])} is a subcommand, and options of "
                f"the shell come after the file; subcommand first: asn {word} ...\n"
            )
        return None
    return None


def _run(function: Command, argv: list[str]) -> int:
    try:
        status = function(argv)
    except KeyboardInterrupt:
        sys.stderr.write("asn: interrupted\n")
        return 130
    except BrokenPipeError:
        return 0
    return int(status or 0)
