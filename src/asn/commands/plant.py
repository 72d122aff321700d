"""`asn plant serve`: a plant served over TCP with the ASN plant protocol.

`--sim` (the default) serves block 313-314's crude simulated arm;
`--gantry` the MuJoCo gantry (the optional extra `asn[gantry]`). The
server binds to 127.0.0.1 unless `--host` says otherwise, takes one
controller at a time, says on stderr when a controller comes and goes,
and stops on Ctrl-C. A token (`--token-file`, or ASN_PLANT_TOKEN) is
required of every controller when given, and must be given to bind
anything but loopback.
"""

from __future__ import annotations

import argparse
import math
import sys
from collections.abc import Sequence

from asn.commands.parser import Parser
from asn.core.plant import CartesianManipulator, PlantError


def _parser() -> Parser:
    parser = Parser(
        prog="asn plant",
        description="Serve a plant over TCP with the ASN plant protocol (docs/PROTOCOL.md).",
    )
    verbs = parser.add_subparsers(dest="verb", required=True, metavar="serve", parser_class=Parser)
    serve = verbs.add_parser("serve", help="serve a plant until Ctrl-C")
    serve.prog = "asn plant serve"
    serve.add_argument(
        "--port", type=_port, default=7000, help="TCP port (default 7000; 0 picks a free one)"
    )
    serve.add_argument(
        "--host",
        default="127.0.0.1",
        help="address to bind (default 127.0.0.1: this computer only)",
    )
    kind = serve.add_mutually_exclusive_group()
    kind.add_argument(
        "--sim", action="store_true", help="serve the report's simulated arm (the default)"
    )
    kind.add_argument(
        "--gantry", action="store_true", help="serve the MuJoCo gantry (needs asn[gantry])"
    )
    serve.add_argument(
        "--token-file",
        metavar="FILE",
        help="require the token on FILE's first line of every controller "
        "(default: ASN_PLANT_TOKEN, if set); needed to bind beyond 127.0.0.1",
    )
    serve.add_argument(
        "--idle-timeout",
        type=_idle_seconds,
        default=600.0,
        metavar="S",
        help="let a silent controller go after S seconds, at most 86400 (default 600; 0: never)",
    )
    return parser


def _port(text: str) -> int:
    if not text.isdigit() or int(text) > 65535:
        raise ValueError(text)
    return int(text)


_port.__name__ = "port"

MAX_IDLE = 86400.0


def _idle_seconds(text: str) -> float:
    """`--idle-timeout`: 0 (never) or a finite number of seconds up to MAX_IDLE."""
    try:
        seconds = float(text)
    except ValueError:
        seconds = math.nan
    if not (seconds == 0 or 0 < seconds <= MAX_IDLE):
        raise argparse.ArgumentTypeError(
            f"must be 0 (never) or seconds above 0 and at most {MAX_IDLE:g}, not {text!r}"
        )
    return seconds


def _plant(gantry: bool):
    if not gantry:
        return CartesianManipulator(), "the simulated arm"
    from asn.plants.gantry import Gantry

    return Gantry(), "the MuJoCo gantry"


def _log(text: str) -> None:
    """One line on stderr: a controller came, left or was refused."""
    sys.stderr.write(f"asn plant: {text}\n")
    sys.stderr.flush()


def main(argv: Sequence[str] | None = None) -> int:
    """`asn plant serve [--port N] [--host H] [--sim | --gantry]`."""
    args = _parser().parse_args(argv)
    from asn.plants.gantry import NeedsMuJoCo
    from asn.plants.remote import PlantServer
    from asn.plants.remote.server import is_loopback
    from asn.plants.remote.tokens import TOKEN_ENV, find_token

    try:
        token = find_token(token_file=args.token_file)
    except PlantError as e:
        sys.stderr.write(f"asn plant: {e}\n")
        return 2
    if token is None and not is_loopback(args.host):
        sys.stderr.write(
            f"asn plant: --host {args.host} may be reachable from other computers: "
            f"give a token with --token-file FILE or {TOKEN_ENV}\n"
        )
        return 2
    try:
        plant, name = _plant(args.gantry)
    except (ImportError, PlantError) as e:
        sys.stderr.write(f"asn plant: {e}\n")
        return 2 if isinstance(e, ImportError | NeedsMuJoCo) else 1
    try:
        server = PlantServer(
            plant,
            args.host,
            args.port,
            idle_timeout=args.idle_timeout or None,
            token=token,
            log=_log,
        )
    except OSError as e:
        sys.stderr.write(
            f"asn plant: cannot listen on {args.host}:{args.port}: {e.strerror or e}\n"
        )
        return 1
    needs = ", token required" if token is not None else ""
    sys.stdout.write(f"asn plant: serving {name} on {server.url}{needs} (Ctrl-C stops)\n")
    sys.stdout.flush()
    try:
        server.serve_forever()
    except KeyboardInterrupt:
        sys.stdout.write("asn plant: stopped\n")
    finally:
        server.stop()
    return 0
