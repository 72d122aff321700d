"""Text: numbers and characters out, comments, and the words that read the input.

Ports no block; implements FORTH-79's `. U. D. D.R .S CR SPACES EMIT TYPE
WORDS`, the pictured numeric output `<# # #S HOLD SIGN #>` and CONVERT
(on asn.forth.memory), `." ( \\` and the input words WORD KEY EXPECT QUERY.
Numbers print in BASE; KEY EXPECT and QUERY read lines through
:meth:`Forth.input_line`.

>>> import io
>>> from asn.forth.interpreter import Forth
>>> f = Forth(out=io.StringIO())
>>> f.interpret('-1 U. 255 HEX . DECIMAL ." OK" ( a comment ) 65 EMIT')
>>> f.out.getvalue()
'65535 FF OKA'
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from asn.cells import cell, ucell
from asn.forth import memory as mem
from asn.forth.control_words import TEXT
from asn.forth.dictionary import Immediate, Primitive
from asn.forth.errors import StructureError

if TYPE_CHECKING:
    from asn.forth.interpreter import Forth


def dot(n: int) -> str:
    """`.`: the signed number and one blank."""
    return f"{cell(n)} "


def _dot_s(f: Forth) -> None:
    f.write(f"<{len(f.stack)}> " + "".join(dot(v) for v in f.stack))


def _emit(f: Forth) -> None:
    """EMIT ( c -- ) the character of the low 7 bits: the terminal's ASCII."""
    f.write(chr(ucell(f.pop()) & 0x7F))


def _words(f: Forth) -> None:
    line, lines = "", []
    for word in reversed(f.dictionary):
        if len(line) + len(word.name) + 1 > 64:
            lines.append(line.rstrip())
            line = ""
        line += word.name + " "
    lines.append(line.rstrip())
    f.write("\n".join(lines) + "\n")


def _text(f: Forth) -> None:
    """." ( -- ) print text up to the next `"`."""
    text = f.reader.upto('"')
    if text is None:
        raise StructureError('." WITHOUT ITS CLOSING "')
    if f.state:
        f.compile(TEXT, text)
    else:
        f.write(text)


def _paren(f: Forth) -> None:
    """( ( -- ) a comment up to `)` on the same line."""
    if f.reader.upto(")") is None:
        raise StructureError("( WITHOUT ITS CLOSING )")


def _backslash(f: Forth) -> None:
    """\\ ( -- ) a comment to the end of the line (of a block's 64-character line)."""
    if f.blk:
        r = f.reader
        r.pos = min(len(r.line), ((r.pos - 1) // 64 + 1) * 64)
    else:
        f.reader.rest()


def _number_text(f: Forth, n: int) -> str:
    """n in BASE, signed (n < 0 gets a minus)."""
    if f.base == 10:
        return str(n)
    digits, u = "", abs(n)
    mem.check_base(f.base)
    while True:
        digits = mem.DIGITS[u % f.base] + digits
        u //= f.base
        if not u:
            return ("-" if n < 0 else "") + digits


def _dot_base(f: Forth) -> None:
    """. ( n -- ) the signed number in BASE and one blank."""
    f.write(_number_text(f, f.pop()) + " ")


def _u_dot(f: Forth) -> None:
    """U. ( u -- ) the unsigned number in BASE and one blank."""
    f.write(_number_text(f, ucell(f.pop())) + " ")


def _d_dot(f: Forth) -> None:
    """D. ( d -- ) the signed double in BASE and one blank."""
    lo, hi = f.pops(2)
    f.write(_number_text(f, mem.double(lo, hi)) + " ")


def _d_dot_r(f: Forth) -> None:
    """D.R ( d n -- ) the signed double right-aligned in n characters."""
    lo, hi, width = f.pops(3)
    f.write(_number_text(f, mem.double(lo, hi)).rjust(width))


def _type(f: Forth) -> None:
    """TYPE ( addr n -- ) the n characters at addr."""
    a, n = f.pops(2)
    f.write(f.memory.text(a, n))


def _word_word(f: Forth) -> None:
    """WORD ( char -- addr ) the next text up to char, as a counted string at HERE."""
    delimiter = chr(f.pop() & 0xFF)
    text = f.reader.parse(" " if delimiter.isspace() else delimiter)
    f.push(f.memory.put_counted(f.memory.here, text[:255]))


def _expect(f: Forth) -> None:
    """EXPECT ( addr n -- ) up to n characters of the next line to addr, then a null.

    FORTH-79: no action (no line read) for n <= 0.
    """
    a, n = f.pops(2)
    if n <= 0:
        return
    text = f.input_line("EXPECT")[:n]
    f.memory.put_text(a, text)
    if len(text) < n:
        f.memory.c_store(mem.address(a) + len(text), 0)


def _query(f: Forth) -> None:
    """QUERY ( -- ) read a line into the terminal input buffer and interpret it next."""
    line = f.input_line("QUERY")[: mem.TIB_SIZE]
    f.memory.put_text(mem.TIB, line)
    f.reader.line, f.reader.pos = line, 0


def _picture(f: Forth, op: str) -> None:
    m = f.memory
    if op == "<#":
        m.begin_number()
    elif op == "#":
        lo, hi = f.pops(2)
        f.push_all(m.digit(lo, hi, f.base))
    elif op == "#S":
        lo, hi = f.pops(2)
        f.push_all(m.digits(lo, hi, f.base))
    elif op == "HOLD":
        m.hold(f.pop())
    elif op == "SIGN":
        n, lo, hi = f.pops(3)
        m.sign(n)
        f.push_all((lo, hi))
    else:
        f.pops(2)
        f.push_all(m.end_number())


def _convert(f: Forth) -> None:
    """CONVERT ( d1 addr1 -- d2 addr2 ) add the digits after addr1 to d1."""
    lo, hi, a = f.pops(3)
    f.push_all(f.memory.convert(lo, hi, a, f.base))


PRIMITIVES: list[Primitive] = [
    (".S", _dot_s, "( -- ) show the stack"),
    ("CR", lambda f: f.write("\n"), "( -- )"),
    ("SPACES", lambda f: f.write(" " * max(0, f.pop())), "( n -- )"),
    ("EMIT", _emit, "( c -- )"),
    ("WORDS", _words, "( -- ) list the dictionary"),
    ("TYPE", _type, "( addr n -- )"),
    ("CONVERT", _convert, "( d1 addr1 -- d2 addr2 )"),
    ("<#", lambda f: _picture(f, "<#"), "( -- ) start a pictured number"),
    ("#", lambda f: _picture(f, "#"), "( ud1 -- ud2 )"),
    ("#S", lambda f: _picture(f, "#S"), "( ud -- 0 0 )"),
    ("HOLD", lambda f: _picture(f, "HOLD"), "( char -- )"),
    ("SIGN", lambda f: _picture(f, "SIGN"), "( n d -- d )"),
    ("#>", lambda f: _picture(f, "#>"), "( d -- addr n )"),
    (".", _dot_base, "( n -- )"),
    ("U.", _u_dot, "( u -- )"),
    ("D.", _d_dot, "( d -- )"),
    ("D.R", _d_dot_r, "( d n -- )"),
    ("WORD", _word_word, "( char -- addr )"),
    ("KEY", lambda f: f.push(f.key()), "( -- char )"),
    ("EXPECT", _expect, "( addr n -- )"),
    ("QUERY", _query, "( -- )"),
]
IMMEDIATE: list[Immediate] = [
    ('."', _text),
    ("(", _paren),
    ("\\", _backslash),
]
