"""The FORTH-79 interpreter, outer and inner, on 16-bit cells, knowing nothing of the ASN.

The 1982 users drove the ASN by typing FORTH (Appendix A) into a FORTH-79
system; :class:`Forth` is that system: a data stack of 16-bit cells, a
return stack, a dictionary with vocabularies, the outer interpreter (a
line's words, a LOADed block's, an INCLUDEd file's) and the inner one (a
colon definition's execution tokens), on the 64 KB memory of
:mod:`asn.forth.bound`. It ports no block itself; the words it runs are
the families of :mod:`asn.forth.primitives` (the whole Required Word Set,
the double-number words, HEX and the block words), then the prelude in
FORTH (:mod:`asn.forth.prelude`), so `300 LOAD` compiles the listing
itself (blocks 300-319). The listing's words ported to Python are bound
onto it by :mod:`asn.words`. It knows nothing of terminals: it reads lines
(KEY, EXPECT and QUERY through :attr:`Forth.read_line`) and writes text to
the stream it is given.

- A colon definition's code is a list of execution tokens (:class:`Word`
  objects), a runtime word such as LIT or BRANCH followed by its inline
  operand; return addresses, DO loops and `>R` cells share one return
  stack (:attr:`Forth.rstack`).
- Headers and code stay in Python; data fields live in memory (CREATE's
  address is HERE). `'` and FIND give the data address, or for a word
  without one a token from 0x0200-0x0FFF; EXECUTE maps it back.
- BASE STATE >IN BLK CONTEXT CURRENT are cells of memory's layout bound to
  attributes, and the ASN's variables cells bound to the machine (from
  0x1000): :class:`asn.forth.bound.Memory`.
- LOAD reads a block as 1,024 characters, each 64-character line's end
  ending a word; `-->` goes on in the next block with a definition open.
- Errors are one line (:mod:`asn.forth.errors`); the names the shell and
  the vocabulary use are importable from here too.

>>> import io
>>> f = Forth(out=io.StringIO())
>>> f.interpret("2 3 + 7 * .  : SQ DUP * ;  -4 SQ .")
>>> f.out.getvalue()
'35 16 '
>>> f.interpret("40000 .")
>>> f.out.getvalue()[-7:]
'-25536 '
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Protocol

from asn.cells import cell, ucell
from asn.files import same_file
from asn.forth import memory as mem
from asn.forth import source
from asn.forth.blocks import BlockBuffers, BlockError, BlocksFile, shipped_path
from asn.forth.bound import Getter, Memory, Setter
from asn.forth.control_words import LIT
from asn.forth.dictionary import Definition, Run, Word
from asn.forth.errors import (
    Abort,
    BadAddress,
    BlockFault,
    Bye,
    DivisionByZero,
    FileFailure,
    ForthError,
    IncludeError,
    Interrupted,
    LoadError,
    MemoryFault,
    MissingName,
    NotAWord,
    Protected,
    Quit,
    ReturnStackError,
    ReturnStackFull,
    StackOverflow,
    StackUnderflow,
    StructureError,
    UnknownWord,
    Unwind,
    WordError,
)
from asn.forth.limits import ELECTIVES, MAX_DEPTH, MAX_INCLUDE, MAX_LOAD, RETURN_DEPTH, TOKENS
from asn.forth.prelude import PRELUDE
from asn.forth.primitives import define_primitives
from asn.forth.reader import BlockReader, Reader, parse_number

__all__ = [
    "Bye",
    "FileFailure",
    "Forth",
    "ForthError",
    "Interrupted",
    "MissingName",
    "Run",
    "WordError",
    "Writer",
]


class Writer(Protocol):
    """Where the interpreter's text goes: anything with write(str)."""

    def write(self, text: str, /) -> int: ...


class Forth:
    """The FORTH system: data stack, return stack, dictionary, memory, input.

    `read_line` (set by the shell) gives KEY, EXPECT and QUERY their input:
    the next line typed or piped, or None at the end of input.
    """

    def __init__(self, out: Writer | None = None, *, blocks: str | None = None):
        self.out = out
        self.stack: list[int] = []
        self.rstack: list = []  # frames (code, ip), DO loops [index, limit], >R cells
        self.dictionary: list[Word] = []
        self.memory: Memory = Memory()
        self.forth_vocabulary = self.memory.cell_of()
        self.words: dict[str, Word] = {}
        self.vocabularies: dict[int, dict[str, Word]] = {self.forth_vocabulary: self.words}
        self.context = self.current = self.forth_vocabulary
        self.compiling: Definition | None = None
        self.state = 0  # STATE: 1 while compiling
        self.base = 10  # BASE
        self.blk = 0  # BLK: the block being LOADed, 0 for the terminal
        self.reader = Reader("")
        self.read_line: Callable[[], str | None] | None = None
        self.keys = ""  # KEY's characters left from the last line read
        self.interrupt_requested = False
        self.code: list = []  # the inner interpreter's code and ip,
        self.ip = 0  # handed to inline words
        self._includes = 0
        self._loads = 0
        self._xts: dict[int, Word] = {}
        self._next_token = TOKENS[0]
        self._blocks: BlockBuffers | None = None
        self.blocks_path = blocks
        self.guarded_files: tuple[str, ...] = ()  # the shell's --log: no word reads or writes it
        self.guarded_named = False  # whether a word named one of them (and was refused)
        self._bind_system_variables()
        define_primitives(self)
        for line in PRELUDE.splitlines():
            self.interpret(line)
        self.fence = len(self.dictionary)

    def _bind_system_variables(self) -> None:
        """BASE STATE >IN BLK CONTEXT CURRENT: cells of memory's layout, kept here."""
        m, at = self.memory, mem.LAYOUT

        def attribute(
            name: str, check: Callable[[int], int] = lambda v: v
        ) -> tuple[Getter, Setter]:
            return (lambda: getattr(self, name), lambda v: setattr(self, name, check(v)))

        m.bind(*attribute("base"), at=at["BASE"])
        m.bind(*attribute("state"), at=at["STATE"])
        m.bind(lambda: self.reader.pos, self._set_in, at=at[">IN"])
        m.bind(*attribute("blk"), at=at["BLK"])
        m.bind(*attribute("context", self._vocabulary_id), at=at["CONTEXT"])
        m.bind(*attribute("current", self._vocabulary_id), at=at["CURRENT"])

    def _set_in(self, value: int) -> None:
        self.reader.pos = min(max(ucell(value), 0), len(self.reader.line))

    def _vocabulary_id(self, value: int) -> int:
        if ucell(value) not in self.vocabularies:
            raise WordError(f"{value} IS NOT A VOCABULARY")
        return ucell(value)

    # -- output and the stack ------------------------------------------------
    def write(self, text: str) -> None:
        if self.out is not None:
            self.out.write(text)

    def push(self, n: int) -> None:
        stack = self.stack
        if len(stack) >= MAX_DEPTH:
            raise StackOverflow()
        if not -32768 <= n <= 32767:
            n = cell(n)
        stack.append(n)

    def pop(self) -> int:
        if not self.stack:
            raise StackUnderflow()
        return self.stack.pop()

    def push_all(self, values) -> None:
        for v in values:
            self.push(v)

    def pops(self, n: int) -> list[int]:
        """The top n cells, deepest first: ( a b c -- ) gives [a, b, c]."""
        if len(self.stack) < n:
            raise StackUnderflow()
        values = self.stack[-n:]
        del self.stack[-n:]
        return values

    # -- the dictionary ------------------------------------------------------
    def define(
        self,
        name: str,
        run: Run | None = None,
        *,
        code: list | None = None,
        immediate: bool = False,
        doc: str = "",
        data: int | None = None,
        here: int | None = None,
    ) -> Word:
        """Add a word to CURRENT; a redefinition shadows the older one, as in FORTH."""
        word = Word(
            name.upper(),
            run,
            code,
            immediate,
            doc,
            data=data,
            here=self.memory.here if here is None else here,
            vocabulary=self.current,
        )
        self.dictionary.append(word)
        self.vocabularies[self.current][word.name] = word
        if data is not None:
            self._xts[data] = word
        return word

    def create(self, name: str) -> str:
        """A user's new name: warn `NAME ISN'T UNIQUE` if it shadows one."""
        name = name.upper()
        if self.find(name) is not None:
            self.write(f"{name} ISN'T UNIQUE\n")
        return name

    def variable(self, name: str, getter: Getter, setter: Setter, doc: str = "") -> None:
        """A word pushing the address of a cell read and written through the pair."""
        address = self.memory.bind(getter, setter)
        self.define(name, lambda f: f.push(address), doc=doc or "( -- addr )", data=address)

    def constant(self, name: str, value_of: Getter, doc: str = "") -> None:
        self.define(name, lambda f: f.push(value_of()), doc=doc or "( -- n )")

    def find(self, name: str) -> Word | None:
        """The word `name` in CONTEXT, then in FORTH; None if neither has it."""
        name = name.upper()
        if self.context != self.forth_vocabulary:
            word = self.vocabularies[self.context].get(name)
            if word is not None:
                return word
        return self.words.get(name)

    def token(self, word: Word) -> int:
        """`'` and FIND's execution token: the data address, or a number of its own."""
        if word.data is not None:
            return word.data
        for xt, known in self._xts.items():
            if known is word:
                return xt
        if self._next_token >= TOKENS[1]:
            raise WordError("NO EXECUTION TOKENS LEFT")
        xt, self._next_token = self._next_token, self._next_token + 2
        self._xts[xt] = word
        return xt

    def word_of(self, xt: int) -> Word:
        """EXECUTE's word for a token from `'` or FIND."""
        word = self._xts.get(ucell(xt))
        if word is None or word not in self.dictionary:
            raise NotAWord(f"{xt} IS NOT AN EXECUTION TOKEN")
        return word

    def forget(self, name: str) -> None:
        """FORGET: the newest `name` and every word defined after it; HERE goes back."""
        word = self.find(name)
        if word is None:
            raise UnknownWord(name)
        at = max(i for i, w in enumerate(self.dictionary) if w is word)
        if at < self.fence:
            raise Protected(word.name)
        self.memory.here = word.here
        del self.dictionary[at:]
        for words in self.vocabularies.values():
            words.clear()
        for w in self.dictionary:
            self.vocabularies[w.vocabulary][w.name] = w
        if self.context not in self._live_vocabularies():
            self.context = self.forth_vocabulary
        if self.current not in self._live_vocabularies():
            self.current = self.forth_vocabulary

    def _live_vocabularies(self) -> set:
        return {self.forth_vocabulary} | {
            w.data for w in self.dictionary if w.data in self.vocabularies
        }

    def protect(self) -> None:
        """Move FORGET's fence above every word defined so far."""
        self.fence = len(self.dictionary)

    # -- the outer interpreter -------------------------------------------------
    def interpret(self, line: str) -> None:
        """Interpret one input line; ForthError ends it with the stack cleared.

        A failed line leaves what it did before the failing word; the rest of
        the line is not run, a definition under way is dropped, and the
        stacks are emptied, as FORTH-79's ABORT does. A Ctrl-C left over from
        an earlier line is forgotten. ABORT and QUIT end the line silently.
        """
        self.interrupt_requested = False
        try:
            self._interpret_line(line)
        except Abort:
            self.reset()
        except Quit:
            self.rstack.clear()
            self.compiling, self.state, self.blk = None, 0, 0
        except ForthError:
            self.reset()
            raise
        except RecursionError:
            self.reset()
            raise ReturnStackFull() from None

    def _interpret_line(self, line: str) -> None:
        saved, self.reader = self.reader, Reader(line)
        try:
            self._interpret_input()
        finally:
            self.reader = saved

    def _interpret_input(self) -> None:
        """The outer interpreter over the input stream (it may move on: QUERY, -->)."""
        while (token := self.reader.word()) is not None:
            if self.interrupt_requested:  # `0 >IN !` loops here, calling no word
                self._interrupt()
            self._token(token)

    def _token(self, token: str) -> None:
        word = self.find(token)
        if word is not None:
            if self.state and not word.immediate:
                self.compile(word)
            else:
                self.execute(word)
            return
        n = parse_number(token, self.base)
        if n is None:
            raise UnknownWord(token)
        if self.state:
            self.compile(LIT, n)
        else:
            self.push(n)

    def compile(self, *items: object) -> None:
        if self.compiling is None:
            raise StructureError("] WITHOUT A DEFINITION TO COMPILE INTO")
        self.compiling.code += items

    def finish(self) -> None:
        """End of input: a definition still open is an error."""
        if self.compiling is not None:
            name = self.compiling.name
            self.reset()
            raise StructureError(f"{name} : UNTERMINATED DEFINITION")

    def reset(self) -> None:
        """ABORT: empty the stacks, leave compilation."""
        self.stack.clear()
        self.rstack.clear()
        self.compiling = None
        self.state = 0
        self.blk = 0
        self.memory.hld = None

    def include(self, path: str) -> None:
        """INCLUDE: interpret the lines of a file as they come, naming the line of an error.

        The file is read as asn.forth.source reads it: at most
        MAX_INCLUDE_BYTES, a Ctrl-C heard while a read waits (a named pipe).
        """
        if self._includes >= MAX_INCLUDE:
            raise FileFailure("INCLUDE", path, "TOO DEEPLY NESTED")
        self.check_guarded("INCLUDE", path)
        fd = source.open_source("INCLUDE", path)
        lines = source.lines(fd, "INCLUDE", path, self._check)
        self._includes += 1
        number = 0
        try:
            for number, line in enumerate(lines, 1):
                self._include_line(path, number, line)
        except Interrupted as e:  # while a read waited
            raise IncludeError(path, number + 1, e) from None
        finally:
            self._includes -= 1
            lines.close()

    def _include_line(self, path: str, number: int, line: str) -> None:
        try:
            self._interpret_line(line)
        except (IncludeError, LoadError, Unwind):
            raise
        except ForthError as e:
            raise IncludeError(path, number, e) from None

    def check_guarded(self, word: str, path: str) -> None:
        """FileFailure if `path` is one of :attr:`guarded_files` (the session's log,
        which replaces its file when the shell ends): refused, both files kept."""
        for guarded in self.guarded_files:
            if same_file(path, guarded):
                self.guarded_named = True
                raise FileFailure(word, path, f"IS THE SESSION'S LOG {guarded}, NOT TOUCHED")

    # -- blocks ----------------------------------------------------------------
    @property
    def blocks(self) -> BlockBuffers:
        """The block buffers over the blocks file (the shipped one unless --blocks)."""
        if self._blocks is None:
            self.open_blocks(self.blocks_path or shipped_path())
        return self._blocks  # type: ignore[return-value]

    @property
    def opened_blocks(self) -> BlockBuffers | None:
        """The block buffers if a blocks file has been opened, else None (none is opened)."""
        return self._blocks

    def open_blocks(self, path) -> None:
        """Use the blocks file at `path`; BlockFault (one line) if it cannot be used."""
        try:
            self._blocks = BlockBuffers(self.memory, BlocksFile(path))
        except BlockError as e:
            raise BlockFault(str(e)) from None
        self.blocks_path = str(path)

    def block_text(self, n: int) -> str:
        """Block n's 1,024 characters, through BLOCK."""
        address = self.blocks.block(n)
        return self.memory.bytes[address : address + 1024].decode("latin-1")

    def load(self, n: int) -> None:
        """LOAD: interpret block n with BLK = n; an error names the block."""
        block = ucell(n)
        if block == 0:
            raise BlockFault("0 LOAD: BLOCK 0 IS NEVER LOADED (BLK 0 IS THE TERMINAL)")
        if self._loads >= MAX_LOAD:
            raise BlockFault(f"LOAD NESTED {MAX_LOAD} DEEP AT BLOCK {block}: A LOAD THAT RECURSES?")
        if block != ELECTIVES and self._needs_electives():
            self.load(ELECTIVES)
        text = self._converted(lambda: self.block_text(block))
        saved = self.reader, self.blk
        self.reader, self.blk = BlockReader(text), block
        self._loads += 1
        try:
            self._interpret_input()
        except (LoadError, Unwind):
            raise
        except ForthError as e:
            raise LoadError(self.blk, e) from None
        finally:
            self._loads -= 1
            self.reader, self.blk = saved

    def _needs_electives(self) -> bool:
        """The shipped file's words VAR CON ARRAY 0SET 1+! D* (block 280) are not loaded yet.

        The listing uses them from its first line (block 300 loads 280 only
        at its end): the 1982 system had them before the listing was loaded.
        """
        return self.find("VAR") is None and self.blocks.file.path == shipped_path()

    def next_block(self) -> None:
        """-->: go on interpreting at the start of the next block."""
        if self.blk == 0:
            raise BlockFault("--> OUTSIDE A LOAD")
        block = self.blk + 1
        self.reader = BlockReader(self._converted(lambda: self.block_text(block)))
        self.blk = block

    def _converted(self, action: Callable[[], str]) -> str:
        try:
            return action()
        except BlockError as e:
            raise BlockFault(str(e)) from None

    # -- the terminal's input --------------------------------------------------
    def input_line(self, word: str) -> str:
        """The next line of input for KEY EXPECT QUERY (the terminal or the pipe)."""
        line = self.read_line() if self.read_line is not None else None
        if line is None:
            raise WordError("END OF INPUT", word)
        return line.rstrip("\r\n")

    def key(self) -> int:
        """KEY: the next character typed (a line at a time), its end as a newline (13)."""
        if not self.keys:
            self.keys = self.input_line("KEY") + "\r"
        char, self.keys = self.keys[0], self.keys[1:]
        return ord(char) & 0x7F

    # -- the inner interpreter -------------------------------------------------
    def execute(self, word: Word) -> None:
        """Run one word: a primitive directly, a colon definition to its end."""
        if word.code is None:
            try:
                word.run(self)  # type: ignore[misc]
            except WordError as e:
                raise _named(e, word) from None
            except ZeroDivisionError:
                raise DivisionByZero(word=word.name) from None
            except (mem.DataSpaceError, BlockError) as e:
                raise _fault(e) from None
            return
        self.run_code(word, word.code)

    def run_code(self, word: Word, code: list, ip: int = 0) -> None:
        """The inner interpreter: execution tokens until the outermost EXIT.

        Every word call first looks at the Ctrl-C flag, so any word stops
        within one call of an interrupt.
        """
        rs = self.rstack
        base = len(rs)
        saved = self.code, self.ip
        if base >= RETURN_DEPTH:
            raise ReturnStackFull()
        rs.append(None)  # returns to the outer interpreter
        xt = word
        try:
            while True:
                if ip >= len(code):  # EXIT
                    frame = rs.pop()
                    if frame is None:
                        return
                    if type(frame) is not tuple:
                        raise ReturnStackError("RETURN STACK UNBALANCED AT ;")
                    code, ip = frame
                    continue
                xt = code[ip]
                ip += 1
                if self.interrupt_requested:
                    self._interrupt()
                if xt.code is not None:
                    if len(rs) >= RETURN_DEPTH:
                        raise ReturnStackFull()
                    rs.append((code, ip))
                    code, ip = xt.code, 0
                elif xt.inline:
                    self.code, self.ip = code, ip
                    xt.run(self)
                    code, ip = self.code, self.ip
                else:
                    xt.run(self)
        except WordError as e:
            raise _named(e, xt) from None
        except ZeroDivisionError:
            raise DivisionByZero(word=xt.name) from None
        except (mem.DataSpaceError, BlockError) as e:
            raise _fault(e) from None
        finally:
            del rs[base:]
            self.code, self.ip = saved

    def _interrupt(self) -> None:
        self.interrupt_requested = False
        raise Interrupted()

    def _check(self) -> None:
        """Interrupted if Ctrl-C was pressed since the last look."""
        if self.interrupt_requested:
            self._interrupt()


def _fault(e: Exception) -> ForthError:
    """asn.forth.memory's and asn.forth.blocks' errors as the interpreter's one-line errors."""
    if isinstance(e, mem.BadAddress):
        return BadAddress(str(e))
    if isinstance(e, mem.DataSpaceError):
        return MemoryFault(str(e))
    return BlockFault(str(e))


def _named(error: WordError, word: Word) -> WordError:
    if error.word is None:
        error.word = word.name
    return error
