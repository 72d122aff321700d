"""Bound cells (the system variables) are two bytes of memory.

A bound cell's value lives elsewhere (an attribute of the interpreter, a
field of the machine); `@ !` reach it through its getter and setter, and so
does every word that reads or writes its bytes, low byte first (the
PDP-11's order, as for any other cell): `C@ C! CMOVE MOVE FILL TYPE
-TRAILING CONVERT EXPECT`, and a cell that straddles it.
"""

import io

import pytest

from asn.forth import memory as mem
from asn.forth.bound import BOUND, Memory
from asn.forth.errors import (
    WordError,
)
from asn.forth.interpreter import Forth
from asn.forth.memory import SIZE


def system(*lines, typed=()):
    """A FORTH system with two bound cells V1 = 0x1234 and V2 = 0x5678, after `lines`."""
    f = Forth(out=io.StringIO())
    f.values = {"V1": 0x1234, "V2": 0x5678}
    for name in f.values:
        f.variable(name, lambda n=name: f.values[n], lambda v, n=name: f.values.__setitem__(n, v))
    queue = iter(typed)
    f.read_line = lambda: next(queue, None)
    for line in lines:
        f.interpret(line)
    return f


BYTES = [
    # (line, stack, V1, V2) with V1 = 0x1234 = 4660 and V2 = 0x5678 = 22136 before
    ("V1 C@ V1 1+ C@", [0x34, 0x12], 0x1234, 0x5678),
    ("V2 C@ V2 1+ C@", [0x78, 0x56], 0x1234, 0x5678),
    ("0 V1 C!", [], 0x1200, 0x5678),
    ("1 V1 1+ C!", [], 0x0134, 0x5678),
    ("-1 V1 1+ C!", [], -0x0100 + 0x34, 0x5678),  # 0xFF34 as a cell
    ("V1 1+ @", [0x7812], 0x1234, 0x5678),  # the cell straddling V1 and V2
    ("0 V1 1+ !", [], 0x0034, 0x5600),
    ("V1 1- @", [0x3400], 0x1234, 0x5678),  # the byte before V1, then V1's low byte
    ("-1 V1 1- !", [], 0x12FF, 0x5678),
    ("V2 1+ @", [0x56], 0x1234, 0x5678),  # V2's high byte, then a byte of memory
    ("-1 V2 1+ !", [], 0x1234, -0x0100 + 0x78),  # 0xFF78 as a cell
    ("V1 1- C@ V2 2+ C@", [0, 0], 0x1234, 0x5678),
    ("V1 PAD 4 CMOVE PAD @ PAD 2+ @", [0x1234, 0x5678], 0x1234, 0x5678),
    ("V2 V1 2 CMOVE", [], 0x5678, 0x5678),
    ("V1 V1 1+ 2 CMOVE", [], 0x3434, 0x5634),  # byte by byte, upward
    ("V2 V1 1 MOVE", [], 0x5678, 0x5678),
    ("V1 PAD 2 MOVE PAD 2+ @", [0x5678], 0x1234, 0x5678),
    ("V2 V1 1+ 1 MOVE", [], 0x7834, 0x5656),  # onto half of each
    ("PAD V1 2 MOVE", [], 0, 0),
    ("PAD V1 1- 2 MOVE", [], 0, 0x5600),
    ("PAD V1 1 MOVE", [], 0, 0x5678),
    ("V1 1+ 2 0 FILL", [], 0x0034, 0x5600),
    ("V1 0 0 FILL", [], 0x1234, 0x5678),
    ("65 V1 ! V1 1 TYPE", [], 65, 0x5678),
    ("8257 V1 ! V1 2 -TRAILING SWAP DROP", [1], 8257, 0x5678),  # "A " as bytes
    ("12852 V1 ! 0 0 V1 1- CONVERT DROP", [42, 0], 12852, 0x5678),  # "42" as bytes
]


@pytest.mark.parametrize("line, stack, v1, v2", BYTES)
def test_a_bound_cell_is_two_bytes_low_byte_first(line, stack, v1, v2):
    f = system(line)
    assert f.stack == stack
    assert f.values == {"V1": v1, "V2": v2}


def test_type_shows_the_bytes_of_a_bound_cell():
    f = system("18760 V1 ! V1 2 TYPE")  # 0x4948: "HI"
    assert f.out.getvalue() == "HI"


def test_expect_writes_the_bytes_of_a_bound_cell():
    f = system("V1 2 EXPECT", typed=["OK"])
    assert f.values["V1"] == ord("O") | ord("K") << 8


def test_expect_of_one_character_keeps_the_cells_high_byte():
    f = system("V1 1 EXPECT", typed=["A"])
    assert f.values == {"V1": 0x1200 | ord("A"), "V2": 0x5678}


SYSTEM_VARIABLES = [
    ("BASE C@ . BASE 1+ C@ .", "10 0 "),
    ("16 BASE C! FF DECIMAL .", "255 "),
    ("BASE PAD 2 CMOVE PAD @ .", "10 "),
    ("16 PAD ! PAD BASE 2 CMOVE BASE @ DECIMAL .", "16 "),
    ("BASE 1 8 FILL BASE @ DECIMAL .", "8 "),
]


@pytest.mark.parametrize("line, printed", SYSTEM_VARIABLES)
def test_the_system_variables_bytes(line, printed):
    f = Forth(out=io.StringIO())
    f.interpret(line)
    assert f.out.getvalue() == printed


def test_a_byte_store_the_setter_refuses_is_a_one_line_error():
    f = Forth(out=io.StringIO())
    with pytest.raises(WordError, match="^C! 4101 IS NOT A VOCABULARY$"):
        f.interpret("5 CONTEXT C!")
    assert f.context == f.forth_vocabulary


class Recorder:
    """A bound cell's value, with the values its setter was given."""

    def __init__(self, value):
        self.value, self.sets = value, []

    def get(self):
        return self.value

    def set(self, v):
        self.value = v
        self.sets.append(v)


def test_bytes_beside_a_bound_cell_leave_its_setter_alone():
    m = Memory()
    cell = Recorder(0x1234)
    at = m.bind(cell.get, cell.set)
    m.c_store(at - 1, 1)
    m.c_store(at + 2, 2)
    m.fill(at + 2, 4, 3)
    m.cmove(at - 6, at - 3, 2)
    m.store(at + 2, 7)
    assert cell.sets == [] and [m.c_fetch(at - 1), m.fetch(at + 2)] == [1, 7]
    m.fill(at + 1, 0, 5)  # no bytes: not even the cell's own
    m.cmove(at, at + 1, 0)
    assert cell.sets == []
    m.fill(at - 1, 2, 0)  # the range ends on the cell's low byte
    assert cell.sets == [0x1200]


def test_a_bound_cell_at_the_last_address_keeps_its_high_byte():
    m = Memory()
    cell = Recorder(0x1200)
    m.bind(cell.get, cell.set, at=mem.LAST)
    m.c_store(mem.LAST, 5)
    assert cell.value == 0x1205 and m.c_fetch(-1) == 5
    assert m.fetch(mem.LAST - 1) == 0x0500


def test_a_bound_cells_bytes_at_either_spelling_of_their_address():
    m = Memory()
    cell = Recorder(0x0102)
    m.bind(cell.get, cell.set, at=0x8000)
    assert [m.c_fetch(-32768), m.c_fetch(-32767), m.c_fetch(0x8001)] == [2, 1, 1]
    m.c_store(-32768, 7)
    assert cell.value == 0x0107


def test_a_cell_straddling_a_lone_bound_cell_from_below():
    m = Memory()
    cell = Recorder(0x1234)
    at = m.bind(cell.get, cell.set, at=BOUND)
    assert m.fetch(at - 1) == 0x3400  # a byte of memory, then the cell's low byte
    m.store(at - 1, -1)
    assert cell.value == 0x12FF and m.c_fetch(at - 1) == 0xFF


def test_a_bound_cell_at_address_0_is_two_bytes_too():
    m = Memory()
    cell = Recorder(0x0102)
    m.bind(cell.get, cell.set, at=0)
    assert [m.c_fetch(0), m.c_fetch(1), m.fetch(1)] == [2, 1, 1]


def test_binding_an_address_again_replaces_its_pair():
    m = Memory()
    first, second = Recorder(1), Recorder(2)
    at = m.bind(first.get, first.set, at=BOUND)
    m.bind(second.get, second.set, at=at)
    m.c_store(at, 9)
    assert (first.sets, second.sets) == ([], [9])


@pytest.mark.parametrize("outside", [mem.SIZE, -32769])
def test_a_byte_access_outside_memory_is_bad_address_and_reaches_no_cell(outside):
    m = Memory()
    cell = Recorder(7)
    m.bind(cell.get, cell.set, at=outside & mem.LAST)
    for access in (
        lambda: m.c_fetch(outside),
        lambda: m.c_store(outside, 1),
        lambda: m.fill(outside, 2, 1),
        lambda: m.fetch(outside),
        lambda: m.store(outside, 1),
    ):
        with pytest.raises(mem.BadAddress):
            access()
    assert cell.sets == [] and cell.value == 7


def test_a_range_running_past_memory_changes_no_bound_cell():
    m = Memory()
    cell = Recorder(7)
    m.bind(cell.get, cell.set, at=mem.LAST - 1)
    with pytest.raises(mem.BadAddress):
        m.fill(mem.LAST - 1, 3, 0)
    assert cell.sets == [] and m.fetch(mem.LAST - 1) == 7


def test_bound_cells_take_even_addresses_from_0x1000():
    from asn.forth.bound import Memory as BoundMemory

    m = BoundMemory()
    assert [m.cell_of(5), m.cell_of(6)] == [0x1000, 0x1002]
    assert [m.fetch(0x1000), m.fetch(0x1002)] == [5, 6]
    m.store(0x1000, 9)
    assert [m.fetch(0x1000), m.fetch(0x1002), m.fetch(m.cell_of())] == [9, 6, 0]


def test_a_bound_cell_is_read_at_either_spelling_of_its_address():
    """-32768 is 0x8000; 65535 is the last address, a cell there is bound, not in memory."""
    from asn.forth.bound import Memory as BoundMemory

    m = BoundMemory()
    box = {0x8000: 11, 0xFFFF: 12}
    for at in box:
        m.bind(lambda at=at: box[at], lambda v, at=at: box.__setitem__(at, v), at=at)
    assert [m.fetch(-32768), m.fetch(0x8000), m.fetch(0xFFFF), m.fetch(-1)] == [11, 11, 12, 12]
    m.store(-32768, 21)
    m.store(0xFFFF, 22)
    assert box == {0x8000: 21, 0xFFFF: 22}


@pytest.mark.parametrize("outside, bound", [(SIZE, 0), (-32769, 0x7FFF)])
def test_an_address_outside_memory_reaches_no_bound_cell(outside, bound):
    """65536 and -32769 are no addresses, though their low 16 bits name bound cells."""
    from asn.forth import memory as mem
    from asn.forth.bound import Memory as BoundMemory

    m = BoundMemory()
    box = [7]
    m.bind(lambda: box[0], lambda v: box.__setitem__(0, v), at=bound)
    with pytest.raises(mem.BadAddress):
        m.fetch(outside)
    with pytest.raises(mem.BadAddress):
        m.store(outside, 9)
    assert box == [7] and m.fetch(bound) == 7
