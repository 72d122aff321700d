"""`asn [FILE]`: the shell's command line (the shell itself is asn.shell).

Its parser's help is `asn --help` too: the shell's options, then every
subcommand in one line (:func:`asn.commands.subcommand_lines`) and where
the history is kept. Ports no FORTH word.
"""

from __future__ import annotations

import argparse
import textwrap
from collections.abc import Sequence
from pathlib import Path

from asn.commands.parser import Parser
from asn.forth.blocks import BLOCK_BYTES


def rnd_state(text: str) -> int:
    """--rnd's value: an RND state 0..65535."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not an integer: {text!r}") from None
    if not 0 <= value <= 0xFFFF:
        raise argparse.ArgumentTypeError(f"{value} is not an RND state 0..65535")
    return value


def blocks_file(text: str) -> str:
    """--blocks's value: a file of whole 1,024-byte blocks (LOAD says the rest)."""
    path = Path(text)
    if not path.is_file():
        raise argparse.ArgumentTypeError(f"no blocks file {text!r}")
    size = path.stat().st_size
    if size == 0 or size % BLOCK_BYTES:
        raise argparse.ArgumentTypeError(
            f"{text!r} has {size:,} bytes, not a whole number of {BLOCK_BYTES:,}-byte blocks"
        )
    return text


HISTORY = """history: the lines typed at the OK prompt are kept in ~/.asn_history,
or in the file the environment variable ASN_HISTORY names (up and down
arrows, Ctrl-R to search); a file that cannot be written keeps the history
for the session only."""


def epilog() -> str:
    """The help's end: every subcommand in one line, and the history."""
    from asn.commands import subcommand_lines

    return (
        "subcommands (asn SUBCOMMAND [options]; asn SUBCOMMAND --help for each):\n"
        f"{subcommand_lines()}\n\n{HISTORY}\n"
    )


DESCRIPTION = (
    "The 1982 ASN FORTH shell. Type HELP at the OK prompt. FILE first, then the "
    "shell's options (asn FILE --rnd 5); or a subcommand first, then its options "
    "(asn SUBCOMMAND [options], below)."
)


class ShellParser(Parser):
    """The shell's parser, whose help ends with :func:`epilog` (made only for the help)."""

    def format_help(self) -> str:
        self.epilog = epilog()
        return super().format_help()


def version() -> str:
    """The installed package's version, from its metadata."""
    from importlib import metadata

    try:
        return metadata.version("asn")
    except metadata.PackageNotFoundError:
        return "unknown"


SUBCOMMAND_DESCRIPTION = (
    "The 1982 ASN FORTH shell. Type HELP at the OK prompt. `asn shell FILE "
    "[options]` is `asn FILE [options]`; `asn --help` lists the other subcommands."
)


def parser(prog: str = "asn") -> Parser:
    """The shell's options: `asn`'s (whose help lists every subcommand), or,
    as `asn shell`, the shell's alone."""
    top = prog == "asn"
    p = (ShellParser if top else Parser)(
        prog=prog,
        description=textwrap.fill(DESCRIPTION if top else SUBCOMMAND_DESCRIPTION, 79),
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("file", nargs="?", help="a file of FORTH lines to run")
    p.add_argument(
        "--rnd",
        type=rnd_state,
        metavar="N",
        default=None,
        help="the starting RND state 0..65535 (default 45974, Appendix A's)",
    )
    p.add_argument("--strict", action="store_true", help="exit with status 1 if any line failed")
    p.add_argument(
        "-i",
        "--interactive",
        action="store_true",
        help="after FILE, stay at the OK prompt (on a terminal)",
    )
    p.add_argument(
        "--log",
        metavar="LOGFILE",
        default=None,
        help="record the session (prompts, input, output) to LOGFILE as it goes "
        "(LOGFILE.part until the shell ends)",
    )
    p.add_argument(
        "--original",
        action="store_true",
        help="start the FORTH-79 system with the 1982 listing itself loaded "
        "(300 LOAD) instead of its words ported to Python",
    )
    p.add_argument(
        "--blocks",
        metavar="FILE",
        type=blocks_file,
        default=None,
        help="the blocks file for LIST, LOAD and BLOCK (default: the shipped "
        "Appendix B, blocks 300-319)",
    )
    p.add_argument(
        "--plant",
        metavar="URL",
        default=None,
        help="drive the arm at URL (tcp://HOST:PORT, serial:...; see asn plant)",
    )
    p.add_argument("--version", action="version", version=f"asn {version()}")
    return p


def subcommand(argv: Sequence[str] | None = None) -> int:
    """`asn shell [FILE] [options]`: the shell, its help its own."""
    return main(argv, prog="asn shell")


def main(argv: Sequence[str] | None = None, prog: str = "asn") -> int:
    """Parse the shell's arguments and run it; returns the exit status."""
    import sys

    from asn.shell.repl import run_shell

    args = parser(prog).parse_args(list(sys.argv[1:] if argv is None else argv))
    if args.original and args.plant:
        sys.stderr.write(
            "asn: --plant drives the Python words' machine, not --original's listing\n"
        )
        return 2
    return run_shell(
        args.file,
        rnd=args.rnd,
        strict=args.strict,
        interactive=args.interactive,
        log=args.log,
        original=args.original,
        blocks=args.blocks,
        plant=args.plant,
    )
