"""Stack and arithmetic words on 16-bit cells.

Ports no block; implements FORTH-79's `+ - * / MOD /MOD */ */MOD MIN MAX
AND OR XOR = < > U< NEGATE ABS 1+ 1- 2+ 2- 2* 2/ 0= 0< 0>`, DUP SWAP OVER
ROT DROP DEPTH PICK ROLL and the return stack's `>R R> R@`. A true flag is
1 (FORTH-79); `/` and MOD round toward zero, as `*/` does
(:func:`asn.cells.scalar.star_slash`, the listing's one `*/`).

>>> import io
>>> from asn.forth.interpreter import Forth
>>> f = Forth(out=io.StringIO())
>>> f.interpret("-7 2 / -7 2 MOD 1 2 3 3 ROLL 32767 1+")
>>> f.stack
[-3, -1, 2, 3, 1, -32768]
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

from asn.cells import add, cell, mul, star_slash, star_slash_mod, sub, ucell
from asn.forth.dictionary import Primitive, Run
from asn.forth.errors import ReturnStackError, ReturnStackFull, StackUnderflow
from asn.forth.limits import RETURN_DEPTH

if TYPE_CHECKING:
    from asn.forth.interpreter import Forth


def _binary(op: Callable[[int, int], int]) -> Run:
    def run(f: Forth) -> None:
        a, b = f.pops(2)
        f.push(op(a, b))

    return run


def _unary(op: Callable[[int], int]) -> Run:
    def run(f: Forth) -> None:
        f.push(op(f.pop()))

    return run


def flag(ok: bool) -> int:
    """FORTH-79's true flag is 1 (FORTH-83 made it -1)."""
    return 1 if ok else 0


def _divide(a: int, b: int) -> int:
    """FORTH-79 `/`: the quotient rounded toward zero."""
    return star_slash(a, 1, b)


def _mod(a: int, b: int) -> int:
    """FORTH-79 MOD: the remainder, with the sign of the dividend."""
    return cell(a - b * _divide(a, b))


def stack_word(n: int, result: Callable[..., tuple]) -> Run:
    def run(f: Forth) -> None:
        for v in result(*f.pops(n)):
            f.push(v)

    return run


def _drop(f: Forth) -> None:
    f.pop()


BINARY: list[tuple[str, Callable[[int, int], int]]] = [
    ("+", add),
    ("-", sub),
    ("*", mul),
    ("/", _divide),
    ("MOD", _mod),
    ("MIN", min),
    ("MAX", max),
    ("AND", lambda a, b: a & b),
    ("OR", lambda a, b: a | b),
    ("XOR", lambda a, b: a ^ b),
    ("=", lambda a, b: flag(a == b)),
    ("<", lambda a, b: flag(a < b)),
    (">", lambda a, b: flag(a > b)),
    ("U<", lambda a, b: flag(ucell(a) < ucell(b))),
]


UNARY: list[tuple[str, Callable[[int], int]]] = [
    ("NEGATE", lambda a: -a),
    ("ABS", abs),
    ("1+", lambda a: a + 1),
    ("1-", lambda a: a - 1),
    ("2+", lambda a: a + 2),
    ("2-", lambda a: a - 2),
    ("2*", lambda a: a * 2),
    ("2/", lambda a: a >> 1),
    ("0=", lambda a: flag(a == 0)),
    ("0<", lambda a: flag(a < 0)),
    ("0>", lambda a: flag(a > 0)),
]


STACK: list[tuple[str, int, Callable[..., tuple], str]] = [
    ("DUP", 1, lambda a: (a, a), "( a -- a a )"),
    ("SWAP", 2, lambda a, b: (b, a), "( a b -- b a )"),
    ("OVER", 2, lambda a, b: (a, b, a), "( a b -- a b a )"),
    ("ROT", 3, lambda a, b, c: (b, c, a), "( a b c -- b c a )"),
    ("*/", 3, lambda a, b, c: (star_slash(a, b, c),), "( a b c -- a*b/c )"),
    ("*/MOD", 3, star_slash_mod, "( a b c -- rem quot ) of a*b/c"),
    ("/MOD", 2, lambda a, b: (_mod(a, b), _divide(a, b)), "( a b -- rem quot )"),
]


def _to_r(f: Forth) -> None:
    """>R ( n -- ) move n to the return stack."""
    if len(f.rstack) >= RETURN_DEPTH:
        raise ReturnStackFull()
    f.rstack.append(f.pop())


def _r_value(f: Forth) -> int:
    if not f.rstack or type(f.rstack[-1]) is not int:
        raise ReturnStackError()
    return f.rstack[-1]


def _r_from(f: Forth) -> None:
    """R> ( -- n ) move the top of the return stack to the data stack."""
    f.push(_r_value(f))
    f.rstack.pop()


def _pick(f: Forth) -> None:
    """PICK ( n -- m ) FORTH-79: a copy of the n-th cell, 1 PICK is DUP."""
    n = f.pop()
    if not 1 <= n <= len(f.stack):
        raise StackUnderflow(f"{n} PICK: THE STACK HOLDS {len(f.stack)}")
    f.push(f.stack[-n])


def _roll(f: Forth) -> None:
    """ROLL ( n -- ) FORTH-79: the n-th cell to the top, 3 ROLL is ROT."""
    n = f.pop()
    if not 1 <= n <= len(f.stack):
        raise StackUnderflow(f"{n} ROLL: THE STACK HOLDS {len(f.stack)}")
    f.stack.append(f.stack.pop(-n))


PRIMITIVES: list[Primitive] = [
    *[(name, _binary(op), "( a b -- c )") for name, op in BINARY],
    *[(name, _unary(op1), "( a -- b )") for name, op1 in UNARY],
    *[(name, stack_word(n, result), doc) for name, n, result, doc in STACK],
    ("DROP", _drop, "( a -- )"),
    ("DEPTH", lambda f: f.push(len(f.stack)), "( -- n )"),
    (">R", _to_r, "( n -- )"),
    ("R>", _r_from, "( -- n )"),
    ("R@", lambda f: f.push(_r_value(f)), "( -- n )"),
    ("PICK", _pick, "( n1 -- n2 ) 1 PICK is DUP"),
    ("ROLL", _roll, "( n -- ) 3 ROLL is ROT"),
]
