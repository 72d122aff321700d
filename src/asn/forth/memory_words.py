"""The words on memory: cells, bytes, ranges, data space and the system variables.

Ports no block; implements FORTH-79's `@ ! +! C@ C! CMOVE MOVE FILL HERE
ALLOT , C, PAD COUNT -TRAILING`, the system variables BASE STATE >IN BLK
SCR CONTEXT CURRENT (each pushes its address in memory's layout) and
DECIMAL HEX, on :class:`asn.forth.bound.Memory`.

>>> import io
>>> from asn.forth.interpreter import Forth
>>> f = Forth(out=io.StringIO())
>>> f.interpret("HERE 2 ALLOT  DUP 1000 SWAP !  DUP 5 SWAP +!  DUP @ SWAP C@")
>>> f.stack
[1005, 237]
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from asn.cells import add
from asn.forth import memory as mem
from asn.forth.dictionary import Primitive

if TYPE_CHECKING:
    from asn.forth.interpreter import Forth


def _store(f: Forth) -> None:
    value, address = f.pops(2)
    f.memory.store(address, value)


def _plus_store(f: Forth) -> None:
    value, address = f.pops(2)
    f.memory.store(address, add(f.memory.fetch(address), value))


PRIMITIVES: list[Primitive] = [
    ("@", lambda f: f.push(f.memory.fetch(f.pop())), "( addr -- n )"),
    ("!", _store, "( n addr -- )"),
    ("+!", _plus_store, "( n addr -- )"),
    ("C@", lambda f: f.push(f.memory.c_fetch(f.pop())), "( addr -- byte )"),
    ("C!", lambda f: f.memory.c_store(*reversed(f.pops(2))), "( n addr -- )"),
    ("CMOVE", lambda f: f.memory.cmove(*f.pops(3)), "( from to n -- )"),
    ("MOVE", lambda f: f.memory.move(*f.pops(3)), "( from to n -- ) n cells"),
    ("FILL", lambda f: f.memory.fill(*f.pops(3)), "( addr n byte -- )"),
    ("HERE", lambda f: f.push(f.memory.here), "( -- addr )"),
    ("ALLOT", lambda f: f.memory.allot(f.pop()), "( n -- )"),
    (",", lambda f: f.memory.comma(f.pop()), "( n -- )"),
    ("C,", lambda f: f.memory.c_comma(f.pop()), "( byte -- )"),
    ("PAD", lambda f: f.push(f.memory.pad()), "( -- addr )"),
    ("COUNT", lambda f: f.push_all(f.memory.count(f.pop())), "( addr -- addr+1 n )"),
    ("-TRAILING", lambda f: f.push_all(f.memory.trailing(*f.pops(2))), "( addr n1 -- addr n2 )"),
    ("BASE", lambda f: f.push(mem.LAYOUT["BASE"]), "( -- addr )"),
    ("STATE", lambda f: f.push(mem.LAYOUT["STATE"]), "( -- addr )"),
    (">IN", lambda f: f.push(mem.LAYOUT[">IN"]), "( -- addr )"),
    ("BLK", lambda f: f.push(mem.LAYOUT["BLK"]), "( -- addr )"),
    ("SCR", lambda f: f.push(mem.LAYOUT["SCR"]), "( -- addr )"),
    ("CONTEXT", lambda f: f.push(mem.LAYOUT["CONTEXT"]), "( -- addr )"),
    ("CURRENT", lambda f: f.push(mem.LAYOUT["CURRENT"]), "( -- addr )"),
    ("DECIMAL", lambda f: setattr(f, "base", 10), "( -- )"),
    ("HEX", lambda f: setattr(f, "base", 16), "( -- )"),
]
