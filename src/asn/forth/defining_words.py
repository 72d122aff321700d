"""The compiler, the defining words, vocabularies and the words that leave a line.

Ports no block; implements FORTH-79's `: ;` VARIABLE CONSTANT CREATE DOES>
IMMEDIATE `[COMPILE]` COMPILE LITERAL `[ ]` `'` FIND EXECUTE FORGET,
VOCABULARY DEFINITIONS FORTH, ABORT QUIT and 79-STANDARD; and two words of
this system: INCLUDE FILE and BYE. `'` and FIND give a word's execution
token (:meth:`Forth.token`); DOES> makes the newest word push its address
and run the rest of the defining word.

>>> import io
>>> from asn.forth.interpreter import Forth
>>> f = Forth(out=io.StringIO())
>>> f.interpret(": CON CREATE , DOES> @ ;  7 CON SEVEN  SEVEN ' SEVEN EXECUTE +")
>>> f.stack
[14]
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from asn.cells import ucell
from asn.forth.control_words import LIT
from asn.forth.dictionary import (
    Definition,
    Immediate,
    Primitive,
    Word,
    compiles,
    definition,
    parse_name,
)
from asn.forth.errors import Abort, Bye, Quit, StructureError, UnknownWord

if TYPE_CHECKING:
    from asn.forth.interpreter import Forth


def _colon(f: Forth) -> None:
    """: NAME ( -- ) start a definition in CURRENT, which becomes CONTEXT too."""
    if f.compiling is not None:
        raise StructureError(f": INSIDE THE DEFINITION OF {f.compiling.name}")
    f.compiling = Definition(f.create(parse_name(f, ":")), here=f.memory.here)
    f.context = f.current  # FORTH-79: CONTEXT becomes CURRENT
    f.state = 1


def _semicolon(f: Forth) -> None:
    """; ( -- ) end a definition and add it to the dictionary."""
    d = f.compiling
    if d is None:
        raise StructureError("; WITHOUT :")
    if d.control:
        raise StructureError(f"{d.name} : {d.control[-1][0]} WITHOUT ITS END")
    f.compiling, f.state = None, 0
    f.define(d.name, code=d.code, here=d.here)


def _variable(f: Forth) -> None:
    """VARIABLE NAME ( -- ) a cell of the user's in data space, starting at 0."""
    created(f, "VARIABLE").doc = "( -- addr )"
    f.memory.comma(0)


def _constant(f: Forth) -> None:
    """n CONSTANT NAME ( n -- )."""
    name = f.create(parse_name(f, "CONSTANT"))
    value = f.pop()
    f.define(name, lambda f: f.push(value), doc="( -- n )")


def _forget(f: Forth) -> None:
    """FORGET NAME ( -- ) remove NAME and every word defined after it."""
    f.forget(parse_name(f, "FORGET"))


def _include(f: Forth) -> None:
    """INCLUDE FILE ( -- ) interpret the lines of FILE."""
    f.include(parse_name(f, "INCLUDE"))


def _bye(f: Forth) -> None:
    raise Bye()


def created(f: Forth, word: str) -> Word:
    """The word CREATE makes: it pushes its data field's address, HERE."""
    name = f.create(parse_name(f, word))
    here = f.memory.here
    return f.define(name, lambda f: f.push(here), doc="( -- addr )", data=here, here=here)


def _create_word(f: Forth) -> None:
    """CREATE NAME ( -- ) a word pushing the address of the data space after it."""
    created(f, "CREATE")


def _does_runtime(f: Forth) -> None:
    """(DOES>) ( -- ) the newest word runs the rest of this definition; exit."""
    word = f.dictionary[-1] if f.dictionary else None
    if word is None or word.data is None:
        raise StructureError("DOES> WITHOUT A WORD MADE BY CREATE")
    code, start, data = f.code, f.ip, word.data

    def child(f: Forth) -> None:
        f.push(data)
        f.run_code(word, code, start)

    word.run, word.doc = child, "( -- addr ) made by a defining word"
    f.ip = len(f.code)


def _does(f: Forth) -> None:
    """DOES> ( -- ) end the defining part; the rest is what each child does."""
    definition(f, "DOES>")
    f.compile(DOES)


DOES = Word("(DOES>)", _does_runtime, inline=True)


def _compile_runtime(f: Forth) -> None:
    """COMPILE ( -- ) compile the word compiled after it (when this definition runs)."""
    xt = f.code[f.ip]
    f.ip += 1
    definition(f, "COMPILE").code.append(xt)


def _bracket_compile(f: Forth) -> None:
    """[COMPILE] NAME ( -- ) compile NAME, even an immediate word."""
    d = definition(f, "[COMPILE]")
    name = parse_name(f, "[COMPILE]")
    word = f.find(name)
    if word is None:
        raise UnknownWord(name)
    d.code.append(word)


def _literal(f: Forth) -> None:
    """LITERAL ( n -- ) compile n as a number the definition pushes."""
    n = f.pop()
    if f.state:
        f.compile(LIT, n)
    else:
        f.push(n)


def _left_bracket(f: Forth) -> None:
    """[ ( -- ) interpret the words that follow, inside a definition."""
    f.state = 0


def _right_bracket(f: Forth) -> None:
    """] ( -- ) compile the words that follow again."""
    if f.compiling is None:
        raise StructureError("] WITHOUT A DEFINITION TO COMPILE INTO")
    f.state = 1


def _immediate(f: Forth) -> None:
    """IMMEDIATE ( -- ) the newest word runs even while compiling."""
    if not f.dictionary:
        raise StructureError("IMMEDIATE WITHOUT A WORD")
    f.dictionary[-1].immediate = True


def _tick(f: Forth) -> None:
    """' NAME ( -- addr ) NAME's execution token (compiled as a number inside a definition)."""
    name = parse_name(f, "'")
    word = f.find(name)
    if word is None:
        raise UnknownWord(name)
    xt = f.token(word)
    if f.state:
        f.compile(LIT, xt)
    else:
        f.push(xt)


def _find(f: Forth) -> None:
    """FIND NAME ( -- addr ) NAME's execution token, or 0 if no word has that name."""
    word = f.find(parse_name(f, "FIND"))
    f.push(0 if word is None else f.token(word))


def _execute(f: Forth) -> None:
    """EXECUTE ( addr -- ) run the word of an execution token."""
    f.execute(f.word_of(f.pop()))


def _vocabulary(f: Forth) -> None:
    """VOCABULARY NAME ( -- ) a vocabulary; NAME makes it the CONTEXT."""
    word = created(f, "VOCABULARY")
    f.memory.comma(0)
    vocabulary = ucell(word.data)  # type: ignore[arg-type]
    f.vocabularies[vocabulary] = {}

    def run(f: Forth) -> None:
        f.context = vocabulary

    word.run, word.doc = run, "( -- ) search this vocabulary first"


def _definitions(f: Forth) -> None:
    """DEFINITIONS ( -- ) new words go into the CONTEXT vocabulary."""
    f.current = f.context


def _forth_word(f: Forth) -> None:
    """FORTH ( -- ) search the FORTH vocabulary only."""
    f.context = f.forth_vocabulary


def _abort(f: Forth) -> None:
    """ABORT ( -- ) empty both stacks, back to the terminal, no message."""
    raise Abort("ABORT")


def _quit(f: Forth) -> None:
    """QUIT ( -- ) empty the return stack, back to the terminal, no message."""
    raise Quit("QUIT")


PRIMITIVES: list[Primitive] = [
    ("BYE", _bye, "( -- ) leave the shell"),
    ("VARIABLE", _variable, "VARIABLE NAME ( -- )"),
    ("CONSTANT", _constant, "n CONSTANT NAME ( n -- )"),
    ("FORGET", _forget, "FORGET NAME ( -- )"),
    ("INCLUDE", _include, "INCLUDE FILE ( -- ) run a file's lines"),
    ("CREATE", _create_word, "CREATE NAME ( -- )"),
    ("IMMEDIATE", _immediate, "( -- )"),
    ("FIND", _find, "FIND NAME ( -- addr|0 )"),
    ("EXECUTE", _execute, "( addr -- )"),
    ("ABORT", _abort, "( -- )"),
    ("QUIT", _quit, "( -- )"),
    ("79-STANDARD", lambda f: None, "( -- ) this is a FORTH-79 system"),
    ("VOCABULARY", _vocabulary, "VOCABULARY NAME ( -- )"),
    ("DEFINITIONS", _definitions, "( -- )"),
    ("FORTH", _forth_word, "( -- )"),
]
IMMEDIATE: list[Immediate] = [
    (":", _colon),
    (";", _semicolon),
    ("DOES>", _does),
    ("[COMPILE]", _bracket_compile),
    ("LITERAL", _literal),
    ("[", _left_bracket),
    ("]", _right_bracket),
    ("'", _tick),
    ("COMPILE", compiles(Word("COMPILE", _compile_runtime, inline=True), "COMPILE")),
]
