"""Plants over a wire: the line protocol, its server, and drivers.

Not in the listing: the report's four plant words (blocks 313-314) carried
to an arm elsewhere. `connect(url)` returns a Plant for

- ``tcp://HOST:PORT`` a plant served with the protocol (:func:`serve`,
  ``asn plant serve``; its token, if it asks for one, from `token=`,
  `token_file=` or ASN_PLANT_TOKEN, see :mod:`asn.plants.remote.tokens`);
- ``serial:PORT?baud=9600`` the protocol over a serial port; PORT is
  anything pyserial's serial_for_url opens: ``serial:///dev/ttyUSB0``,
  ``serial:socket://127.0.0.1:7000``, ``serial:loop://``;
- ``gcode:PORT?firmware=marlin&mm=0.5&box=...`` a 3D printer or CNC
  machine speaking Marlin's or GRBL's G-code (:mod:`asn.plants.remote.gcode`).

Options come as URL query keys or keyword arguments (keywords win).

>>> with PlantServer(CartesianManipulator(position=(10, 10, 10))) as server:
...     with connect(server.url) as arm:
...         arm.act((-1, -1, -1)); arm.sense(), arm.eval()
((9, 9, 9), 243)
"""

from __future__ import annotations

from typing import Any
from urllib.parse import parse_qsl, urlencode

from asn.core.plant import CartesianManipulator, Plant, PlantError  # noqa: F401 (doctest)
from asn.plants.remote.client import TIMEOUT, RemotePlant
from asn.plants.remote.links import SerialLink, SocketLink
from asn.plants.remote.protocol import MAX_LINE, VERSION, ProtocolError
from asn.plants.remote.server import PlantServer, serve
from asn.plants.remote.tokens import find_token

__all__ = [
    "connect",
    "serve",
    "PlantServer",
    "RemotePlant",
    "PlantError",
    "ProtocolError",
    "VERSION",
    "MAX_LINE",
    "TIMEOUT",
    "split_url",
]

SCHEMES = ("tcp", "serial", "gcode")
OPTIONS = ("timeout", "baud", "token_file")


def split_url(url: str, keys: tuple[str, ...]) -> tuple[str, str, dict[str, str]]:
    """(scheme, target, options): the query keys in `keys` taken out.

    Other query keys stay on the target, for pyserial's own URLs.

    >>> split_url("serial:///dev/ttyUSB0?baud=9600", ("baud",))
    ('serial', '/dev/ttyUSB0', {'baud': '9600'})
    >>> split_url("gcode:socket://127.0.0.1:7000?logging=debug&mm=0.5", ("mm",))
    ('gcode', 'socket://127.0.0.1:7000?logging=debug', {'mm': '0.5'})
    """
    scheme, colon, rest = url.partition(":")
    if not colon or scheme not in SCHEMES:
        raise PlantError(f"{url}: not a plant URL (tcp://HOST:PORT, serial:PORT or gcode:PORT)")
    if rest.startswith("//"):
        rest = rest[2:]
    target, _, query = rest.partition("?")
    ours, theirs = {}, []
    for key, value in parse_qsl(query, keep_blank_values=True):
        if key in keys:
            ours[key] = value
        else:
            theirs.append((key, value))
    if theirs and scheme == "tcp":
        raise PlantError(f"{url}: unknown option {theirs[0][0]}")
    if theirs:
        target += "?" + urlencode(theirs)
    if not target:
        raise PlantError(f"{url}: no host or port")
    return scheme, target, ours


def connect(url: str, **options: Any) -> Plant:
    """A Plant for `url` (see the module's docstring); PlantError if it fails."""
    scheme = url.partition(":")[0]
    if scheme == "gcode":
        from asn.plants.remote.gcode import connect_gcode

        return connect_gcode(url, **options)
    scheme, target, found = split_url(url, OPTIONS)
    settings = {**found, **options}
    unknown = set(settings) - {*OPTIONS, "token"}
    if unknown:
        raise PlantError(f"{url}: unknown option {sorted(unknown)[0]}")
    timeout = _number(url, "timeout", settings.get("timeout", TIMEOUT))
    try:
        token = find_token(settings.get("token"), settings.get("token_file"))
    except PlantError as e:
        raise PlantError(f"{url}: {e}") from None
    if scheme == "tcp":
        host, port = _host_port(url, target)
        return RemotePlant(
            lambda: SocketLink.open(host, port, timeout), url, timeout=timeout, token=token
        )
    baud = _baud(url, settings.get("baud", 9600))
    return RemotePlant(
        lambda: SerialLink.open(target, baud, timeout), url, timeout=timeout, token=token
    )


def _host_port(url: str, target: str) -> tuple[str, int]:
    host, colon, port = target.rpartition(":")
    if not colon or not host or not port.isdigit() or not 0 < int(port) < 65536:
        raise PlantError(f"{url}: expected tcp://HOST:PORT")
    return host.strip("[]"), int(port)


MAX_TIMEOUT = 86400.0
"""The longest `timeout` (a day): more is a typo, and inf would overflow."""
MAX_BAUD = 10_000_000


def _number(url: str, key: str, value: Any, most: float = MAX_TIMEOUT) -> float:
    """`value` as a number above 0 and at most `most`; else one line naming `key`."""
    try:
        number = float(value)
    except (TypeError, ValueError, OverflowError):
        raise PlantError(f"{url}: {key} must be a number, not {value!r}") from None
    if not number > 0:
        raise PlantError(f"{url}: {key} must be positive, not {value!r}")
    if not number <= most:
        raise PlantError(f"{url}: {key} must be at most {most:g}, not {value!r}")
    return number


def _baud(url: str, value: Any) -> int:
    number = _number(url, "baud", value, MAX_BAUD)
    if number != int(number):
        raise PlantError(f"{url}: baud must be a whole number, not {value!r}")
    return int(number)
