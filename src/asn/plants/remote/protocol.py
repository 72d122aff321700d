"""The ASN plant line protocol, version 2: grammar, parsing and formatting.

Not in the listing: the report asked the Robotics Group for four words
(block 313's SENSE, ACT, EVAL and block 314's MOVE-TO, with !GOAL and
STEPSIZE); this is those words as newline-terminated ASCII lines, so a
microcontroller can implement a plant. docs/PROTOCOL.md is the
description for a firmware author; this module is its one implementation,
shared by the server and the driver. Version 2 makes the controller's
first line `HELLO 2` (with `TOKEN t` where the plant asks for one), so
that no text meant for another program (an HTTP request, say) ever moves
the arm: a plant drops a connection at its first line that is not the
protocol.

>>> parse_request("ACT -1 0 1", joints=3)
Request(word='ACT', values=(-1, 0, 1))
>>> format_reply("POS", (10, 4, 6))
'POS 10 4 6\\n'
>>> parse_reply("DIST 152", "EVAL", joints=3)
(152,)
>>> parse_greeting("ASN-PLANT 2 JOINTS 3")
3
>>> parse_hello("HELLO 2 TOKEN s3cret")
Hello(version=2, token='s3cret')
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from typing import NamedTuple

VERSION = 2
MAX_LINE = 80
"""Bytes in a line, its newline included; a longer line is refused."""
MAX_JOINTS = 9
"""So the longest request (MOVE-TO with nine -32768s) fits in MAX_LINE."""
CELL_MIN, CELL_MAX = -32768, 32767
MAX_TOKEN = 64
"""Characters in a token, so `HELLO 2 TOKEN t` fits in MAX_LINE."""

GREETING = "ASN-PLANT"
BUSY = "busy"

# request word -> (values it takes: "joints", 1, or 0; the reply's word)
REQUESTS = {
    "SENSE": ((0,), "POS"),
    "ACT": (("joints",), "POS"),
    "EVAL": ((0,), "DIST"),
    "MOVE-TO": (("joints",), "POS"),
    "GOAL": ((0, "joints"), "GOAL"),
    "STEPSIZE": ((0, 1), "STEPSIZE"),
    "BYE": ((0,), "BYE"),
    "HELLO": ((), GREETING),  # its fields are parse_hello's
}

_NUMBER = re.compile(r"-?[0-9]{1,5}")
_TOKEN = re.compile(rf"[!-~]{{1,{MAX_TOKEN}}}")


class ProtocolError(ValueError):
    """A line that breaks the protocol; its text is the ERR reply's."""


class NotProtocol(ProtocolError):
    """A line that is not the protocol at all: the plant drops the connection."""


class Hello(NamedTuple):
    version: int
    token: str | None


class Request(NamedTuple):
    word: str
    values: tuple[int, ...]


Line = str | bytes


def decode(line: Line) -> str:
    """One received line as text: at most MAX_LINE bytes, printable ASCII
    (a tab is not: fields are separated by spaces), CR LF stripped.

    >>> decode(b"SENSE\\r\\n")
    'SENSE'
    """
    if isinstance(line, str):
        line = line.encode("utf-8")
    body = line[:-1] if line.endswith(b"\n") else line
    if len(body) + 1 > MAX_LINE:
        raise ProtocolError("line too long")
    if any(b > 126 or (b < 32 and b not in (10, 13)) for b in body):
        raise NotProtocol("not printable ASCII")
    text = body.decode("ascii")
    return text[:-1] if text.endswith("\r") else text


def _fields(line: Line) -> list[str]:
    text = decode(line)
    if "\n" in text or "\r" in text:
        raise ProtocolError("more than one line")
    return text.split()  # spaces only: decode refused every other control byte


def _cells(fields: Sequence[str]) -> tuple[int, ...]:
    values = []
    for field in fields:
        if not _NUMBER.fullmatch(field):
            raise ProtocolError(f"not a number: {field[:12]}")
        value = int(field)
        if not CELL_MIN <= value <= CELL_MAX:
            raise ProtocolError(f"out of range: {field}")
        values.append(value)
    return tuple(values)


def _count(counts: tuple, joints: int) -> tuple[int, ...]:
    return tuple(joints if c == "joints" else c for c in counts)


def parse_request(line: Line, joints: int) -> Request:
    """A request line, checked against the grammar; ProtocolError if not."""
    fields = _fields(line)
    if not fields:
        raise ProtocolError("empty request")
    word, args = fields[0], fields[1:]
    if word not in REQUESTS:
        raise NotProtocol(f"unknown request: {word[:16]}")
    if word == "HELLO":
        return Request(word, (parse_hello(line).version,))
    allowed = _count(REQUESTS[word][0], joints)
    if len(args) not in allowed:
        wanted = " or ".join(str(n) for n in allowed)
        raise ProtocolError(f"{word} takes {wanted} values, not {len(args)}")
    return Request(word, _cells(args))


def format_request(word: str, values: Sequence[int] = ()) -> str:
    """A request line as the driver sends it: single spaces, a newline."""
    return " ".join([word, *(str(int(v)) for v in values)]) + "\n"


def format_reply(word: str, values: Sequence[int] = ()) -> str:
    """A reply line: `POS 10 4 6`, `DIST 152`, `BYE`."""
    return format_request(word, values)


def format_error(text: str) -> str:
    """`ERR text`, cut to one printable line that fits in MAX_LINE.

    >>> format_error("bad\\nthing")
    'ERR bad thing\\n'
    """
    clean = "".join(c if " " <= c <= "~" else " " for c in str(text))
    clean = " ".join(clean.split()) or "error"
    return ("ERR " + clean)[: MAX_LINE - 1] + "\n"


class PlantRefused(Exception):
    """The plant answered `ERR text`: well-formed, but a refusal."""


def parse_reply(line: Line, request: str, joints: int) -> tuple[int, ...]:
    """The values of the reply to `request`; PlantRefused on `ERR text`."""
    fields = _fields(line)
    if fields and fields[0] == "ERR":
        raise PlantRefused(" ".join(fields[1:]) or "error")
    expected_word = REQUESTS[request][1]
    if not fields or fields[0] != expected_word:
        raise ProtocolError(f"expected {expected_word}")
    counts = {"POS": joints, "GOAL": joints, "DIST": 1, "STEPSIZE": 1, "BYE": 0}
    if len(fields) - 1 != counts[expected_word]:
        raise ProtocolError(f"{expected_word} with {len(fields) - 1} values")
    return _cells(fields[1:])


def parse_hello(line: Line) -> Hello:
    """`HELLO 2` or `HELLO 2 TOKEN t`: the controller's first line.

    >>> parse_hello("GET / HTTP/1.1")
    Traceback (most recent call last):
    ...
    asn.plants.remote.protocol.NotProtocol: expected HELLO 2 first
    """
    fields = _fields(line)
    if not fields or fields[0] != "HELLO":
        raise NotProtocol(f"expected HELLO {VERSION} first")
    if len(fields) not in (2, 4) or (len(fields) == 4 and fields[2] != "TOKEN"):
        raise NotProtocol(f"HELLO takes a version and TOKEN t: HELLO {VERSION} TOKEN t")
    if fields[1] != str(VERSION):
        raise NotProtocol(f"protocol version {fields[1][:8]}, not {VERSION}")
    token = fields[3] if len(fields) == 4 else None
    if token is not None:
        check_token(token)
    return Hello(VERSION, token)


def format_hello(token: str | None = None) -> str:
    """The controller's first line.

    >>> format_hello(), format_hello("s3cret")
    ('HELLO 2\\n', 'HELLO 2 TOKEN s3cret\\n')
    """
    if token is None:
        return f"HELLO {VERSION}\n"
    return f"HELLO {VERSION} TOKEN {check_token(token)}\n"


def check_token(token: str) -> str:
    """`token` if it is 1 to MAX_TOKEN printable ASCII characters, no spaces."""
    if not _TOKEN.fullmatch(token):
        raise ProtocolError(f"a token is 1 to {MAX_TOKEN} printable characters, no spaces")
    return token


def format_greeting(joints: int) -> str:
    """`ASN-PLANT 2 JOINTS 3`: the first line a plant sends."""
    return f"{GREETING} {VERSION} JOINTS {joints}\n"


def parse_greeting(line: Line) -> int:
    """The joint count of a greeting; PlantRefused on `ERR busy`."""
    fields = _fields(line)
    if fields and fields[0] == "ERR":
        raise PlantRefused(" ".join(fields[1:]) or "error")
    if len(fields) != 4 or fields[0] != GREETING or fields[2] != "JOINTS":
        raise ProtocolError("not an ASN-PLANT greeting")
    if fields[1] != str(VERSION):
        raise ProtocolError(f"protocol version {fields[1][:8]}, not {VERSION}")
    if not re.fullmatch(r"[1-9]", fields[3]):
        raise ProtocolError(f"joint count {fields[3][:8]} not in 1..{MAX_JOINTS}")
    return int(fields[3])
