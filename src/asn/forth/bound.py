"""The 64 KB memory with cells bound to values that live elsewhere.

Ports no block. FORTH-79's system variables BASE STATE >IN BLK CONTEXT
CURRENT are cells of :data:`asn.forth.memory.LAYOUT` whose values the
interpreter keeps as attributes, and the ASN's variables (asn.words) are
cells whose values live in the machine: :meth:`Memory.bind` gives each such
cell an address, read and written through a getter and a setter. `@` and
`!` reach them like any other cell.
"""

from __future__ import annotations

import bisect
from collections.abc import Callable

from asn.cells import cell, ucell
from asn.forth import memory as mem

BOUND = 0x1000  # cells the vocabulary binds to values living elsewhere


Getter = Callable[[], int]
Setter = Callable[[int], None]


class Memory(mem.Memory):
    """The 64 KB byte memory (asn.forth.memory), with cells bound to values elsewhere.

    A bound cell (the system variables BASE STATE >IN BLK CONTEXT CURRENT,
    and the ASN's variables, which live in the machine) is read and written
    through a getter and a setter; every other address is a byte of
    :class:`asn.forth.memory.Memory`. The vocabulary's bound cells take even
    addresses from 0x1000, below data space.

    A bound cell is two bytes of memory, low byte first, for every word
    that reads or writes bytes (`C@ C! CMOVE MOVE FILL TYPE -TRAILING
    CONVERT`, EXPECT's and WORD's text) and for a cell that straddles it,
    as for `@` and `!`: its value is copied into its two bytes before they
    are read, and set from them after they are written.

    >>> m = Memory(); box = [300]
    >>> at = m.bind(lambda: box[0], lambda v: box.__setitem__(0, v))
    >>> m.c_fetch(at), m.c_fetch(at + 1)
    (44, 1)
    >>> m.c_store(at, 0); m.fill(at + 1, 1, 2); box
    [512]
    """

    def __init__(self) -> None:
        super().__init__()
        self._get: dict[int, Getter] = {}
        self._set: dict[int, Setter] = {}
        self._next = BOUND
        self._cells: list[int] = []  # the bound addresses, sorted
        self._near: set[int] = set()  # every address whose cell touches one

    def bind(self, getter: Getter, setter: Setter, at: int | None = None) -> int:
        """An address (the next free one, or `at`) whose cell goes through the pair."""
        if at is None:
            at, self._next = self._next, self._next + 2
        if at not in self._get:
            bisect.insort(self._cells, at)
        self._get[at] = getter
        self._set[at] = setter
        self._near |= {at - 1, at, at + 1}
        return at

    def cell_of(self, value: int = 0) -> int:
        """A new bound address holding a cell of its own."""
        box = [cell(value)]
        return self.bind(lambda: box[0], lambda v: box.__setitem__(0, v))

    # -- cells -------------------------------------------------------------------
    def fetch(self, a: int) -> int:
        getter = self._get.get(a & 0xFFFF) if -32768 <= a <= 0xFFFF else None
        if getter is not None:
            return cell(getter())
        if a & 0xFFFF in self._near:  # a cell straddling a bound one
            self._read_through(a, 2)
        return super().fetch(a)

    def store(self, a: int, n: int) -> None:
        setter = self._set.get(a & 0xFFFF) if -32768 <= a <= 0xFFFF else None
        if setter is not None:
            setter(cell(n))
        elif a & 0xFFFF in self._near:
            self._read_through(a, 2)
            super().store(a, n)
            self._write_through(a, 2)
        else:
            super().store(a, n)

    # -- bytes and ranges: a bound cell's two bytes ------------------------------
    def c_fetch(self, a: int) -> int:
        self._read_through(a, 1)
        return super().c_fetch(a)

    def c_store(self, a: int, n: int) -> None:
        self._read_through(a, 1)
        super().c_store(a, n)
        self._write_through(a, 1)

    def cmove(self, src: int, dst: int, n: int) -> None:
        self._read_through(src, n)
        self._read_through(dst, n)
        super().cmove(src, dst, n)
        self._write_through(dst, n)

    def move(self, src: int, dst: int, n: int) -> None:
        self._read_through(src, 2 * n)
        self._read_through(dst, 2 * n)
        super().move(src, dst, n)
        self._write_through(dst, 2 * n)

    def fill(self, a: int, n: int, byte: int) -> None:
        self._read_through(a, n)
        super().fill(a, n, byte)
        self._write_through(a, n)

    def put_text(self, a: int, text: str) -> None:
        self._read_through(a, len(text))
        super().put_text(a, text)
        self._write_through(a, len(text))

    def text(self, a: int, n: int) -> str:
        self._read_through(a, n)
        return super().text(a, n)

    def trailing(self, a: int, n: int) -> tuple[int, int]:
        self._read_through(a, n)
        return super().trailing(a, n)

    def convert(self, lo: int, hi: int, a: int, base: int) -> tuple[int, int, int]:
        self._read_through(a, mem.SIZE)
        return super().convert(lo, hi, a, base)

    def _touched(self, a: int, n: int) -> list[int]:
        """The bound cells with a byte among the n at a.

        An address outside memory is taken by its low 16 bits: the access
        itself then fails (BadAddress) before any cell is set.
        """
        if n <= 0:
            return []
        start, cells = a & mem.LAST, self._cells
        return cells[bisect.bisect_left(cells, start - 1) : bisect.bisect_left(cells, start + n)]

    def _read_through(self, a: int, n: int) -> None:
        """Copy the values of the bound cells among the n bytes at a into their bytes."""
        for at in self._touched(a, n):
            value = ucell(self._get[at]())
            self.bytes[at] = value & 0xFF
            if at < mem.LAST:
                self.bytes[at + 1] = value >> 8

    def _write_through(self, a: int, n: int) -> None:
        """Set the bound cells among the n bytes at a from their bytes."""
        for at in self._touched(a, n):
            high = self.bytes[at + 1] if at < mem.LAST else ucell(self._get[at]()) >> 8
            self._set[at](cell(self.bytes[at] | high << 8))
