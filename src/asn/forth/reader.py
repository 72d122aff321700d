"""The input stream: words split on blanks, text up to a delimiter, numbers in BASE.

Ports no block; implements FORTH-79's input conventions: a word is the text
between blanks (or, in a LOADed block, up to the end of a 64-character
line), WORD's text runs up to its delimiter, and a number is read in BASE
(2..36) and wrapped to a 16-bit cell. >IN is :attr:`Reader.pos`.

>>> r = Reader('  2 3 + ." HI" ( a comment )')
>>> r.word(), r.word(), r.word(), r.word(), r.upto('"')
('2', '3', '+', '."', 'HI')
"""

from __future__ import annotations

import re

from asn.cells import cell
from asn.forth import memory as mem

_NUMBER = re.compile(r"-?[0-9]+\Z")


def parse_number(token: str, base: int = 10) -> int | None:
    """A FORTH-79 decimal number, wrapped to a 16-bit cell; None if not one.

    Only the last 16 digits matter (10**16 is a multiple of 2**16), so a
    number of any length is read without reading all of it.

    >>> parse_number("-80"), parse_number("45974"), parse_number("1.5")
    (-80, -19562, None)
    >>> parse_number("1" * 5000) == parse_number("1" * 16)
    True
    """
    if base != 10:
        return _parse_in_base(token, base)
    if not _NUMBER.match(token):
        return None
    sign = -1 if token.startswith("-") else 1
    return cell(sign * int(token.lstrip("-")[-16:]))


def _parse_in_base(token: str, base: int) -> int | None:
    """A number in BASE 2..36 (digits 0-9 then A-Z, either case); None if not one.

    >>> _parse_in_base("-ff", 16), _parse_in_base("101", 2), _parse_in_base("2", 2)
    (-255, 5, None)
    """
    digits = token[1:] if token.startswith("-") else token
    if not digits or not 2 <= base <= 36:
        return None
    value = 0
    for c in digits.upper():
        d = mem.DIGITS.find(c)
        if not 0 <= d < base:
            return None
        value = (value * base + d) & 0xFFFFFFFF
    return cell(-value if token.startswith("-") else value)


class Reader:
    """The input stream of one line: words split on blanks, text up to a char."""

    def __init__(self, line: str):
        self.line = line
        self.pos = 0

    def word(self) -> str | None:
        """The next blank-delimited word, or None at the end of the line."""
        line, n = self.line, len(self.line)
        while self.pos < n and line[self.pos].isspace():
            self.pos += 1
        if self.pos >= n:
            return None
        start = self.pos
        while self.pos < n and not line[self.pos].isspace():
            self.pos += 1
        return line[start : self.pos]

    def upto(self, delimiter: str) -> str | None:
        """Text up to `delimiter` (consumed), skipping one blank first; None if absent."""
        if self.pos < len(self.line) and self.line[self.pos].isspace():
            self.pos += 1
        end = self.line.find(delimiter, self.pos)
        if end < 0:
            return None
        text = self.line[self.pos : end]
        self.pos = end + 1
        return text

    def rest(self) -> str:
        text = self.line[self.pos :]
        self.pos = len(self.line)
        return text

    def parse(self, delimiter: str) -> str:
        """WORD's text: skip leading delimiters, then up to the next (consumed) or the end."""
        if delimiter == " ":
            return self.word() or ""
        line, n = self.line, len(self.line)
        if self.pos < n and line[self.pos].isspace():
            self.pos += 1  # the blank that ended WORD's own name
        while self.pos < n and line[self.pos] == delimiter:
            self.pos += 1
        end = line.find(delimiter, self.pos)
        end = n if end < 0 else end
        text = line[self.pos : end]
        self.pos = min(end + 1, n)
        return text


class BlockReader(Reader):
    """A block's 1,024 characters, where the end of each 64-character line ends a word.

    FORTH-79 reads a block as one stream; the listing as transcribed has a
    line (block 310, line 10) whose last word touches the first of the
    next, which a 1982 screen editor would not have let stand.
    """

    def word(self) -> str | None:
        line, n = self.line, len(self.line)
        while self.pos < n and line[self.pos].isspace():
            self.pos += 1
        if self.pos >= n:
            return None
        start = self.pos
        self.pos += 1
        while self.pos < n and not line[self.pos].isspace() and self.pos % 64:
            self.pos += 1
        return line[start : self.pos]
