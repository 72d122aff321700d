"""Control structures: the runtime words compiled into definitions, and their compilers.

Ports no block; implements FORTH-79's IF ELSE THEN, DO LOOP +LOOP I J LEAVE,
BEGIN UNTIL WHILE REPEAT and EXIT. Each immediate word compiles a runtime
word (LIT BRANCH 0BRANCH (DO) (LOOP) (+LOOP) (.") ...) and its inline
operand into the definition under way; a DO loop is a frame [index, limit]
on the return stack, shared with colon calls and `>R` cells.

>>> import io
>>> from asn.forth.interpreter import Forth
>>> f = Forth(out=io.StringIO())
>>> f.interpret(": T 4 0 DO I 2 MOD IF I . ELSE 0 . THEN LOOP ; T")
>>> f.out.getvalue()
'0 1 0 3 '
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from asn.cells import cell
from asn.forth.dictionary import Definition, Immediate, Run, Word, compiles, definition
from asn.forth.errors import NotInLoop, ReturnStackFull, StructureError
from asn.forth.limits import RETURN_DEPTH

if TYPE_CHECKING:
    from asn.forth.interpreter import Forth


def _lit(f: Forth) -> None:
    """LIT ( -- n ) push the cell compiled after it."""
    f.push(f.code[f.ip])
    f.ip += 1


def _branch(f: Forth) -> None:
    """BRANCH ( -- ) jump to the position compiled after it."""
    f.ip = f.code[f.ip]


def _zero_branch(f: Forth) -> None:
    """0BRANCH ( flag -- ) jump if the flag is 0, else step over the target."""
    if f.pop() == 0:
        f.ip = f.code[f.ip]
    else:
        f.ip += 1


def _text_runtime(f: Forth) -> None:
    """(.") ( -- ) print the text compiled after it."""
    f.write(f.code[f.ip])
    f.ip += 1


def _do_runtime(f: Forth) -> None:
    """(DO) ( limit index -- ) a loop frame [index, limit] on the return stack."""
    limit, index = f.pops(2)
    if len(f.rstack) >= RETURN_DEPTH:
        raise ReturnStackFull()
    f.rstack.append([index, limit])


def _loop_by(f: Forth, step: int) -> None:
    """FORTH-79 LOOP and +LOOP: the index wraps; leave when it reaches the limit.

    With step >= 0 the loop ends when the new index >= limit, with a
    negative step when it is < limit (signed 16-bit comparisons).
    """
    loop = _current_loop(f, 0)
    index = cell(loop[0] + step)
    loop[0] = index
    if index >= loop[1] if step >= 0 else index < loop[1]:
        f.rstack.pop()
        f.ip += 1
    else:
        f.ip = f.code[f.ip]


def _loop_runtime(f: Forth) -> None:
    """(LOOP) ( -- )."""
    _loop_by(f, 1)


def _plus_loop_runtime(f: Forth) -> None:
    """(+LOOP) ( n -- )."""
    _loop_by(f, f.pop())


def _current_loop(f: Forth, depth: int) -> list:
    """The DO loop `depth` loops out, in the definition now running."""
    rs = f.rstack
    at = len(rs) - 1 - depth
    if at < 0 or type(rs[at]) is not list:
        raise NotInLoop()
    return rs[at]


def _i(f: Forth) -> None:
    """I ( -- n ) the innermost loop's index."""
    f.push(_current_loop(f, 0)[0])


def _j(f: Forth) -> None:
    """J ( -- n ) the next outer loop's index."""
    f.push(_current_loop(f, 1)[0])


def _leave(f: Forth) -> None:
    """LEAVE ( -- ) FORTH-79: the limit becomes the index; the next LOOP ends."""
    loop = _current_loop(f, 0)
    loop[1] = loop[0]


def _runtime(name: str, run: Run, inline: bool = False) -> Word:
    return Word(name, run, inline=inline, doc=run.__doc__ or "")


LIT = _runtime("LIT", _lit, inline=True)

BRANCH = _runtime("BRANCH", _branch, inline=True)

ZERO_BRANCH = _runtime("0BRANCH", _zero_branch, inline=True)

TEXT = _runtime('(.")', _text_runtime, inline=True)

DO = _runtime("(DO)", _do_runtime)

LOOP = _runtime("(LOOP)", _loop_runtime, inline=True)

PLUS_LOOP = _runtime("(+LOOP)", _plus_loop_runtime, inline=True)

I = _runtime("I", _i)  # noqa: E741  FORTH's own name

J = _runtime("J", _j)

LEAVE = _runtime("LEAVE", _leave)


def _open(d: Definition, kind: str) -> None:
    d.control.append((kind, len(d.code)))


def _close(d: Definition, kinds: tuple, name: str) -> int:
    if not d.control or d.control[-1][0] not in kinds:
        raise StructureError(f"{name} WITHOUT {' OR '.join(kinds)}")
    return d.control.pop()[1]


def _if(f: Forth) -> None:
    """IF ( flag -- ) compile 0BRANCH to the matching ELSE or THEN."""
    d = definition(f, "IF")
    d.code.append(ZERO_BRANCH)
    _open(d, "IF")
    d.code.append(None)


def _else(f: Forth) -> None:
    """ELSE ( -- ) compile BRANCH to THEN; the IF jumps here."""
    d = definition(f, "ELSE")
    at = _close(d, ("IF",), "ELSE")
    d.code.append(BRANCH)
    _open(d, "ELSE")
    d.code.append(None)
    d.code[at] = len(d.code)


def _then(f: Forth) -> None:
    """THEN ( -- ) resolve the IF's or ELSE's jump to here."""
    d = definition(f, "THEN")
    at = _close(d, ("IF", "ELSE"), "THEN")
    d.code[at] = len(d.code)


def _do(f: Forth) -> None:
    """DO ( limit index -- ) FORTH-79: the body runs at least once."""
    d = definition(f, "DO")
    d.code.append(DO)
    _open(d, "DO")


def _loop_end(name: str, runtime: Word) -> Run:
    def run(f: Forth) -> None:
        d = definition(f, name)
        start = _close(d, ("DO",), name)
        d.code += [runtime, start]

    run.__doc__ = f"{name} close a DO loop"
    return run


def _begin(f: Forth) -> None:
    """BEGIN ( -- ) mark the start of a BEGIN ... UNTIL loop."""
    _open(definition(f, "BEGIN"), "BEGIN")


def _until(f: Forth) -> None:
    """UNTIL ( flag -- ) back to BEGIN while the flag is 0."""
    d = definition(f, "UNTIL")
    start = _close(d, ("BEGIN",), "UNTIL")
    d.code += [ZERO_BRANCH, start]


def _while(f: Forth) -> None:
    """WHILE ( flag -- ) leave the BEGIN ... REPEAT loop when the flag is 0."""
    d = definition(f, "WHILE")
    if not d.control or d.control[-1][0] != "BEGIN":
        raise StructureError("WHILE WITHOUT BEGIN")
    d.code.append(ZERO_BRANCH)
    _open(d, "WHILE")
    d.code.append(None)


def _repeat(f: Forth) -> None:
    """REPEAT ( -- ) back to BEGIN; WHILE's exit comes here."""
    d = definition(f, "REPEAT")
    exit_at = _close(d, ("WHILE",), "REPEAT")
    start = _close(d, ("BEGIN",), "REPEAT")
    d.code += [BRANCH, start]
    d.code[exit_at] = len(d.code)


def _exit_runtime(f: Forth) -> None:
    """EXIT ( -- ) return from this definition now."""
    f.ip = len(f.code)


IMMEDIATE: list[Immediate] = [
    ("IF", _if),
    ("ELSE", _else),
    ("THEN", _then),
    ("DO", _do),
    ("LOOP", _loop_end("LOOP", LOOP)),
    ("+LOOP", _loop_end("+LOOP", PLUS_LOOP)),
    ("BEGIN", _begin),
    ("UNTIL", _until),
    ("I", compiles(I, "I")),
    ("J", compiles(J, "J")),
    ("LEAVE", compiles(LEAVE, "LEAVE")),
    ("WHILE", _while),
    ("REPEAT", _repeat),
    ("EXIT", compiles(Word("EXIT", _exit_runtime, inline=True), "EXIT")),
]
