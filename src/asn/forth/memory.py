"""The 64 KB byte-addressed memory of a 16-bit FORTH-79 system (a PDP-11's).

Not a port of any block: this is the machine underneath blocks 300-319, the
part that tests/original/shim.fs gives gforth. It holds the dictionary's data
space and supplies the FORTH-79 words that work on memory and on doubles:
`@ ! C@ C! +!`, CMOVE, FILL, MOVE, HERE, ALLOT, `,`, PAD, COUNT, -TRAILING,
CONVERT, the pictured numeric output `<# # #S HOLD SIGN #>`, and U* U/MOD D+
D< DNEGATE. It knows no interpreter and no terminal.

Choices where FORTH-79 is silent:

- A cell is two bytes, low byte first (the PDP-11's order), read as a signed
  16-bit value. Odd cell addresses are allowed: the PDP-11 trapped on them,
  FORTH-79 does not define them, and the gforth shim (the listing's oracle)
  allows them; the listing itself never makes one.
- An address is a cell read as unsigned: -1 is 65535. Any int in
  -32768..65535 is accepted; anything else, or an access that runs past
  65535, raises BadAddress and changes nothing.
- The layout (:data:`LAYOUT`): system variables at 0x0040, the terminal
  input buffer at 0x0100, data space from 0x2000 (as the shim: the listing's
  variables get the same addresses), two block buffers at 0xF800 and 0xFC00.
- PAD is HERE + 68 (fig-FORTH's offset) and holds 64 bytes; the pictured
  numeric output is built down from PAD, so it may hold 68 characters.
  Data space ends where PAD's 64 bytes would meet the block buffers.

>>> m = Memory()
>>> m.store(m.here, -2); m.fetch(m.here), m.c_fetch(m.here), m.c_fetch(m.here + 1)
(-2, 254, 255)
>>> m.begin_number(); m.digits(*split(1982), 10); m.text(*m.end_number())
(0, 0)
'1982'
>>> u_star(-1, -1)                      # 65535 * 65535 as (low, high)
(1, -2)
"""

from __future__ import annotations

from asn.cells import cell, ucell

SIZE = 1 << 16
LAST = SIZE - 1
ORIGIN = 0x2000  # the first byte of data space (HERE at start)
TIB = 0x0100  # the terminal input buffer
TIB_SIZE = 128
BUFFERS = (0xF800, 0xFC00)  # the block buffers, 1024 bytes each
PAD_OFFSET = 68  # PAD is HERE + 68
PAD_SIZE = 64  # FORTH-79: PAD holds at least 64 characters
LAYOUT = {  # the system variables' cells
    "BASE": 0x0040,
    "STATE": 0x0042,
    ">IN": 0x0044,
    "BLK": 0x0046,
    "SCR": 0x0048,
    "CONTEXT": 0x004A,
    "CURRENT": 0x004C,
}
DIGITS = "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZ"


# == errors ===================================================================
class DataSpaceError(Exception):
    """A one-line error from memory; nothing was changed."""


class BadAddress(DataSpaceError):
    """An address outside 0..65535, or an access that runs past 65535."""


class DictionaryFull(DataSpaceError):
    """ALLOT (or `,`) would take HERE past the end of data space, or below its start."""


class BadCount(DataSpaceError):
    """A negative character count where FORTH-79 calls it an error (-TRAILING)."""


class PictureError(DataSpaceError):
    """`# HOLD SIGN #>` outside `<# ... #>`, a picture too long, or a bad BASE."""


def address(a: int) -> int:
    """An address from a cell: signed or unsigned 16-bit, as 0..65535.

    >>> address(-1), address(8192)
    (65535, 8192)
    """
    if not -(SIZE // 2) <= a <= LAST:
        raise BadAddress(f"ADDRESS {a} OUTSIDE 0..{LAST}")
    return a & LAST


# == doubles: two cells, low cell under high cell ===========================
def double(lo: int, hi: int) -> int:
    """The signed 32-bit double held in the cells (lo, hi).

    >>> double(-1, -1), double(0, 1), double(-1, 0)
    (-1, 65536, 65535)
    """
    u = (ucell(hi) << 16) | ucell(lo)
    return u - (1 << 32) if u >> 31 else u


def split(d: int) -> tuple[int, int]:
    """The double d (wrapped to 32 bits) as cells (lo, hi).

    >>> split(-1), split(65536), split(1 << 32)
    ((-1, -1), (0, 1), (0, 0))
    """
    return cell(d), cell(d >> 16)


def u_star(a: int, b: int) -> tuple[int, int]:
    """U* ( un1 un2 -- ud ) the unsigned product of two cells, as a double."""
    return split(ucell(a) * ucell(b))


def u_slash_mod(lo: int, hi: int, u: int) -> tuple[int, int]:
    """U/MOD ( ud un -- urem uquot ) unsigned division of a double by a cell.

    A quotient past 16 bits (undefined in FORTH-79, an overflow on the
    PDP-11) keeps its low 16 bits, as every other cell does here.
    """
    divisor = ucell(u)  # 0 raises ZeroDivisionError
    dividend = double(lo, hi) & 0xFFFFFFFF
    return cell(dividend % divisor), cell(dividend // divisor)


def d_plus(lo1: int, hi1: int, lo2: int, hi2: int) -> tuple[int, int]:
    """D+ ( d1 d2 -- d3 ) the 32-bit sum, wrapped."""
    return split(double(lo1, hi1) + double(lo2, hi2))


def d_less(lo1: int, hi1: int, lo2: int, hi2: int) -> int:
    """D< ( d1 d2 -- flag ) 1 if d1 < d2 (signed), else 0."""
    return 1 if double(lo1, hi1) < double(lo2, hi2) else 0


def dnegate(lo: int, hi: int) -> tuple[int, int]:
    """DNEGATE ( d -- -d ) wrapped: the most negative double stays itself."""
    return split(-double(lo, hi))


# == the memory ================================================================
class Memory:
    """64 KB of bytes, the data-space pointer HERE and the pictured-number pointer."""

    def __init__(self, origin: int = ORIGIN, limit: int = BUFFERS[0]):
        self.bytes = bytearray(SIZE)
        self.origin = origin
        self.limit = limit  # data space + PAD end below this
        self.here = origin
        self.hld: int | None = None  # the picture's first character, between <# and #>

    # -- checked addresses -------------------------------------------------
    def _span(self, a: int, n: int, word: str) -> int:
        """The start of n bytes at a, all inside memory, else BadAddress."""
        start = address(a)
        if start + n - 1 > LAST:
            raise BadAddress(f"{word} AT {start} RUNS PAST {LAST}")
        return start

    # -- cells and bytes ------------------------------------------------------
    def fetch(self, a: int) -> int:
        """@ ( addr -- n ) the cell at addr (low byte first)."""
        at = self._span(a, 2, "@")
        return cell(self.bytes[at] | (self.bytes[at + 1] << 8))

    def store(self, a: int, n: int) -> None:
        """! ( n addr -- ) store the cell n at addr."""
        at = self._span(a, 2, "!")
        u = ucell(n)
        self.bytes[at] = u & 0xFF
        self.bytes[at + 1] = u >> 8

    def plus_store(self, a: int, n: int) -> None:
        """+! ( n addr -- ) add n to the cell at addr, wrapped."""
        self.store(a, self.fetch(a) + n)

    def c_fetch(self, a: int) -> int:
        """C@ ( addr -- byte ) 0..255."""
        return self.bytes[address(a)]

    def c_store(self, a: int, n: int) -> None:
        """C! ( n addr -- ) store the low 8 bits of n."""
        self.bytes[address(a)] = n & 0xFF

    # -- ranges ---------------------------------------------------------------
    def cmove(self, src: int, dst: int, n: int) -> None:
        """CMOVE ( addr1 addr2 n -- ) n bytes, the lowest address first.

        Byte by byte, so an overlapping move up repeats the first bytes, as
        FORTH-79 specifies; n <= 0 moves nothing.
        """
        s, d = self._span(src, n, "CMOVE"), self._span(dst, n, "CMOVE")
        for i in range(n):
            self.bytes[d + i] = self.bytes[s + i]

    def move(self, src: int, dst: int, n: int) -> None:
        """MOVE ( addr1 addr2 n -- ) n cells, the cell at addr1 first; n <= 0 none."""
        s, d = self._span(src, 2 * n, "MOVE"), self._span(dst, 2 * n, "MOVE")
        for i in range(0, 2 * n, 2):
            self.bytes[d + i : d + i + 2] = self.bytes[s + i : s + i + 2]

    def fill(self, a: int, n: int, byte: int) -> None:
        """FILL ( addr n byte -- ) n copies of byte from addr; n <= 0 none."""
        if n <= 0:
            return
        at = self._span(a, n, "FILL")
        self.bytes[at : at + n] = bytes([byte & 0xFF]) * n

    # -- data space -------------------------------------------------------------
    @property
    def end(self) -> int:
        """The highest HERE: PAD's 64 bytes still fit below the limit."""
        return self.limit - PAD_OFFSET - PAD_SIZE

    def allot(self, n: int) -> None:
        """ALLOT ( n -- ) add n bytes (n may be negative) to data space."""
        new = self.here + n
        if new > self.end:
            raise DictionaryFull(f"DICTIONARY FULL: {n} ALLOT AT HERE {self.here}")
        if new < self.origin:
            raise DictionaryFull(f"{n} ALLOT WOULD TAKE HERE BELOW {self.origin}")
        self.here = new

    def comma(self, n: int) -> None:
        """, ( n -- ) store n at HERE and allot its two bytes."""
        at = self.here
        self.allot(2)
        self.store(at, n)

    def c_comma(self, n: int) -> None:
        """C, ( byte -- ) store a byte at HERE and allot it."""
        at = self.here
        self.allot(1)
        self.c_store(at, n)

    def pad(self) -> int:
        """PAD ( -- addr ) a scratch area of 64 bytes, 68 above HERE."""
        return self.here + PAD_OFFSET

    # -- text -------------------------------------------------------------------
    def text(self, a: int, n: int) -> str:
        """The n characters at a, for TYPE; n <= 0 is the empty text."""
        if n <= 0:
            return ""
        at = self._span(a, n, "TYPE")
        return self.bytes[at : at + n].decode("latin-1")

    def put_text(self, a: int, text: str) -> None:
        """Store text's characters (each as one byte) from a."""
        data = text.encode("latin-1", "replace")
        at = self._span(a, len(data), "TEXT")
        self.bytes[at : at + len(data)] = data

    def put_counted(self, a: int, text: str) -> int:
        """Store text as a counted string at a (count byte, characters, a blank).

        This is what WORD leaves.
        """
        if len(text) > 255:
            raise BadCount(f"STRING OF {len(text)} CHARACTERS, MORE THAN 255")
        self._span(a, len(text) + 2, "WORD")
        self.c_store(a, len(text))
        self.put_text(address(a) + 1, text + " ")
        return address(a)

    def count(self, a: int) -> tuple[int, int]:
        """COUNT ( addr -- addr+1 n ) the text of a counted string."""
        n = self.c_fetch(a)
        return cell(address(a) + 1), n

    def trailing(self, a: int, n: int) -> tuple[int, int]:
        """-TRAILING ( addr n1 -- addr n2 ) n without the trailing blanks."""
        if n < 0:
            raise BadCount(f"-TRAILING WITH A NEGATIVE COUNT {n}")
        at = self._span(a, n, "-TRAILING")
        while n > 0 and self.bytes[at + n - 1] == 0x20:
            n -= 1
        return a, n

    def convert(self, lo: int, hi: int, a: int, base: int) -> tuple[int, int, int]:
        """CONVERT ( d1 addr1 -- d2 addr2 ) accumulate the digits from addr1+1.

        addr2 is the first character that is not a digit in base; the double
        wraps at 32 bits.
        """
        check_base(base)
        d, at = double(lo, hi), address(a) + 1
        while at <= LAST and (digit := _digit(self.bytes[at], base)) is not None:
            d = d * base + digit
            at += 1
        if at > LAST:
            raise BadAddress(f"CONVERT RUNS PAST {LAST}")
        return (*split(d), cell(at))

    # -- pictured numeric output --------------------------------------------------
    def begin_number(self) -> None:
        """<# ( -- ) start a picture, built down from PAD."""
        self.hld = self.pad()

    def hold(self, char: int) -> None:
        """HOLD ( char -- ) put char before the picture's characters."""
        if self.hld is None:
            raise PictureError("HOLD OUTSIDE <# #>")
        if self.hld <= self.here:
            raise PictureError(f"PICTURED NUMBER LONGER THAN {PAD_OFFSET} CHARACTERS")
        self.hld -= 1
        self.c_store(self.hld, char)

    def digit(self, lo: int, hi: int, base: int) -> tuple[int, int]:
        """# ( ud1 -- ud2 ) hold the next digit of the unsigned double; ud2 = ud1 / BASE."""
        check_base(base)
        if self.hld is None:
            raise PictureError("# OUTSIDE <# #>")
        ud = double(lo, hi) & 0xFFFFFFFF
        self.hold(ord(DIGITS[ud % base]))
        return split(ud // base)

    def digits(self, lo: int, hi: int, base: int) -> tuple[int, int]:
        """#S ( ud -- 0 0 ) hold every digit; one 0 for zero."""
        lo, hi = self.digit(lo, hi, base)
        while lo or hi:
            lo, hi = self.digit(lo, hi, base)
        return lo, hi

    def sign(self, n: int) -> None:
        """SIGN ( n d -- d ) hold "-" if n is negative (FORTH-79: n under the double)."""
        if n < 0:
            self.hold(ord("-"))

    def end_number(self) -> tuple[int, int]:
        """#> ( d -- addr n ) end the picture: its address and length, for TYPE."""
        if self.hld is None:
            raise PictureError("#> WITHOUT <#")
        at, self.hld = self.hld, None
        return at, self.pad() - at


def check_base(base: int) -> None:
    """A BASE digits can be shown in (2..36), else PictureError naming it."""
    if not 2 <= base <= len(DIGITS):
        raise PictureError(f"BASE {base} OUTSIDE 2..{len(DIGITS)}")


def _digit(byte: int, base: int) -> int | None:
    """The value of a digit character in base (upper-case letters), or None."""
    value = DIGITS.find(chr(byte))
    return value if 0 <= value < base else None
