"""The `asn` shell: the 1982 session typed at an OK prompt.

A thin terminal over :class:`asn.words.AsnForth` (the listing's blocks
300-319 on a FORTH-79 interpreter); the only module that imports
prompt_toolkit. On a terminal it is a prompt-toolkit session with an `OK `
prompt (`COMPILED ` while a definition is open, as gforth says `compiled`),
persistent history, completion of the dictionary's words and a toolbar with
the step, position, C and STD. Piped or given a file it reads lines without
prompt-toolkit and echoes each after the same prompt, so its output reads
like Appendix A:

    OK 10 10 10 MOVE-TO
    DISTANCE ENCODER RETURNED 300

Errors are one line each; no input ends the shell but BYE or end of input.
Ctrl-C stops the running word at its next word call (STEPS at a step
boundary); at the OK prompt it drops the line; in a file or piped script it
stops the script, which exits with status 130.

`--log FILE` writes the session to FILE.part as it goes, each line as soon
as it ends, and renames it FILE when the shell ends, SIGTERM and SIGHUP
included (status 128 + the signal); a SIGKILL leaves FILE.part whole up to
its last line. A log that names an input (the script, the blocks file,
standard input) is refused before the session starts; a word that names it
during the session (INCLUDE, SAVE, RESTORE: :attr:`Forth.guarded_files`) is
refused, and the log then stays in FILE.part, the user's FILE kept.
"""

from __future__ import annotations

import contextlib
import os
import signal
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import TextIO

from asn.core.machine import APPENDIX_A_RND, Machine
from asn.core.plant import PlantError
from asn.files import FileWriteError, GrowingFile, same_file
from asn.forth.interpreter import Bye, Forth, ForthError
from asn.progress import Progress
from asn.words.lines import (
    COMPILING_PROMPT,
    PROMPT,
    Interrupts,
    Output,
    ScriptInterrupted,
    finish,
    prompt,
    run_line,
    run_lines,
)
from asn.words.vocabulary import AsnForth, original_forth

__all__ = [
    "COMPILING_PROMPT",
    "PROMPT",
    "Interrupts",
    "Output",
    "ScriptInterrupted",
    "finish",
    "prompt",
    "run_line",
    "run_lines",
    "run_shell",
    "repl",
    "make_session",
    "toolbar_text",
    "show_progress",
]

HISTORY_ENV = "ASN_HISTORY"


@contextlib.contextmanager
def _bar_for(forth: AsnForth, stream: TextIO) -> Iterator:
    """STEPS' progress bar: VERY-SHORT runs only (the others print each step)."""
    if forth.machine.longv >= 0:
        yield None
        return
    with Progress("STEPS", stream=stream, unit="steps") as bar:

        def report(done: int, total: int) -> None:
            bar(done, total)
            if done >= total or forth.interrupt_requested:
                bar.close()  # before STEPS prints its last line

        yield report


def show_progress(forth: AsnForth, out: Output) -> None:
    """Let STEPS draw a bar on `out`'s stream (silent if it is no terminal)."""
    forth.progress = lambda: _bar_for(forth, out.stream)


# == the terminal ================================================================
def _completer(forth: Forth):
    from prompt_toolkit.completion import Completer, Completion

    class DictionaryCompleter(Completer):
        """Completes the dictionary's words as it grows (WORD=True style)."""

        def get_completions(self, document, complete_event):
            prefix = document.get_word_before_cursor(WORD=True).upper()
            if not prefix:
                return
            for name in sorted(forth.words):
                if name.startswith(prefix):
                    yield Completion(
                        name, start_position=-len(prefix), display_meta=forth.words[name].doc
                    )

    return DictionaryCompleter()


def toolbar_text(machine: Machine) -> str:
    """The bottom toolbar: step, position, C and STD, and a remote arm's URL."""
    position = " ".join(str(v) for v in machine.last_position)
    url = getattr(machine.plant, "url", None)
    remote = f"  PLANT {url}" if url else ""
    fields = f" STEP {machine.nsteps}  POSITION {position}  C= {machine.c}  STD= {machine.std}"
    return fitted(fields + remote, "(HELP, BYE or Ctrl-D)")


TOOLBAR_COLUMNS = 80


def fitted(fields: str, hint: str, columns: int = TOOLBAR_COLUMNS) -> str:
    """The toolbar: its fields, and the hint after them only where it fits in `columns`.

    >>> fitted(" STEP 0", "(BYE)"), fitted(" STEP 0", "(BYE)", columns=10)
    (' STEP 0  (BYE)', ' STEP 0')
    """
    line = f"{fields}  {hint}"
    return line if len(line) <= columns else fields


def toolbar_of(forth: Forth) -> str:
    """The toolbar of either system: the machine's, or read from the listing's variables."""
    machine = getattr(forth, "machine", None)
    if machine is not None:
        return toolbar_text(machine)
    return listing_toolbar(forth)


def listing_toolbar(forth: Forth) -> str:
    """The listing's NSTEPS, POS, C and STD, read from memory (`--original`)."""

    def cell_at(name: str, offset: int = 0) -> str:
        word = forth.find(name)
        if word is None or word.data is None:
            return "?"
        return str(forth.memory.fetch(word.data + offset))

    position = " ".join(cell_at("POS", 2 * i) for i in range(3))
    fields = f" STEP {cell_at('NSTEPS')}  POSITION {position}  C= {cell_at('C')}  "
    return fitted(fields + f"STD= {cell_at('STD')}", "(FORTH-79; BYE or Ctrl-D)")


def _history():
    from prompt_toolkit.history import FileHistory, InMemoryHistory

    path = Path(os.environ.get(HISTORY_ENV) or Path.home() / ".asn_history")
    try:
        path.touch(exist_ok=True)
        return FileHistory(str(path))
    except OSError:
        return InMemoryHistory()


def make_session(forth: Forth, *, input=None, output=None, history=None):
    """The prompt-toolkit session of the REPL (input/output for tests)."""
    from prompt_toolkit import PromptSession

    return PromptSession(
        message=lambda: prompt(forth),
        history=history if history is not None else _history(),
        completer=_completer(forth),
        complete_while_typing=False,
        bottom_toolbar=lambda: toolbar_of(forth),
        input=input,
        output=output,
    )


def _typed(session) -> str | None:
    """A line typed for KEY, EXPECT or QUERY (no prompt); None on Ctrl-D."""
    try:
        return session.prompt("")
    except EOFError:
        return None


def repl(forth: Forth, out: Output, session=None) -> int:
    """The interactive loop: Ctrl-C drops the line, Ctrl-D or BYE leaves."""
    session = session if session is not None else make_session(forth)
    if isinstance(forth, AsnForth):
        show_progress(forth, out)
    forth.read_line = lambda: _typed(session)
    errors = 0
    with Interrupts(forth).installed():
        while True:
            shown = prompt(forth)
            try:
                line = session.prompt()
            except KeyboardInterrupt:
                continue
            except EOFError:
                break
            out.record(f"{shown}{line}\n")
            try:
                errors += not run_line(forth, line, out)
            except Bye:
                break
            if not out.at_line_start:
                out.write("\n")
            out.flush()
    return errors + finish(forth, out)


# == the command ===================================================================
def run_shell(
    file: str | None = None,
    *,
    rnd: int | None = None,
    strict: bool = False,
    interactive: bool = False,
    log: str | None = None,
    original: bool = False,
    blocks: str | None = None,
    plant: str | None = None,
) -> int:
    """`asn [FILE] [-i]`: the REPL on a terminal, else the lines of FILE or stdin.

    `original` starts the FORTH-79 system with the listing loaded (`300
    LOAD`) instead of the Python words; `blocks` opens another blocks
    file; `plant` drives the arm at that URL (asn.remote). Returns the exit
    status: 130 when Ctrl-C stopped a script, 1 with `strict` if a line
    failed, 1 when the plant cannot be reached, 2 when FILE, the blocks file
    or the log cannot be used.
    """
    if log is not None and (problem := _log_problem(log, file, blocks)):
        sys.stderr.write(f"asn: cannot write the log {log}: {problem}\n")
        return 2
    try:
        driver = _connect(plant)
    except PlantError as e:
        sys.stderr.write(f"asn: {str(e).splitlines()[0] if str(e) else type(e).__name__}\n")
        return 1
    try:
        journal = None if log is None else GrowingFile(log)  # a real open, as root too
    except FileWriteError as e:
        sys.stderr.write(f"asn: cannot write the log {log}: {e.strerror}\n")
        _close(driver)
        return 2
    try:
        return _session(file, rnd, strict, interactive, journal, original, blocks, driver)
    finally:
        _close(driver)


def _close(driver) -> None:
    if driver is not None:
        driver.close()


def _connect(url: str | None):
    if url is None:
        return None
    from asn.plants.remote import connect

    return connect(url)


def _session(file, rnd, strict, interactive, journal, original, blocks, driver) -> int:
    out = Output(sys.stdout, journal)
    try:
        forth = _system(out, rnd, original, blocks, driver)
    except ForthError as e:
        sys.stderr.write(f"asn: {e}\n")
        if journal is not None:
            journal.discard()  # no session ran: the last log stays
        return 2
    if journal is not None:
        forth.guarded_files = (journal.path, str(journal.part))
    if isinstance(forth, AsnForth):
        show_progress(forth, out)
    status = 2
    try:
        with _ended_by_signals(journal is not None):
            status = _run(forth, out, file, strict, interactive)
    except SessionEnded as e:
        status = int(str(e.code))
        with contextlib.suppress(OSError):
            sys.stderr.write(f"asn: ended by {signal.Signals(status - 128).name}\n")
    finally:
        with contextlib.suppress(OSError):
            out.flush()
        _warn_unsaved(forth)
        if not _close_log(journal, forth.guarded_named):
            status = 2
    return status


def _system(out: Output, rnd: int | None, original: bool, blocks: str | None, driver) -> Forth:
    """The shell's interpreter: the Python words over a machine, or the listing itself."""
    if original:
        return original_forth(out, blocks=blocks, rnd=APPENDIX_A_RND if rnd is None else rnd)
    machine = Machine(APPENDIX_A_RND if rnd is None else rnd, plant=driver)
    forth = AsnForth(machine, out=out)
    if blocks is not None:
        forth.open_blocks(blocks)
    return forth


def _warn_unsaved(forth: Forth) -> None:
    """UPDATEd blocks never written back: say so when the shell ends."""
    buffers = forth.opened_blocks
    if buffers is not None and buffers.updated_blocks():
        numbers = " ".join(str(n) for n in buffers.updated_blocks())
        sys.stderr.write(f"asn: blocks {numbers} UPDATEd and not saved (SAVE-BUFFERS or FLUSH)\n")


def _run(forth: Forth, out: Output, file: str | None, strict: bool, interactive: bool) -> int:
    errors = 0
    terminal = sys.stdin.isatty() and sys.stdout.isatty()
    interrupts = Interrupts(forth, script=True)
    try:
        with interrupts.installed():
            if file is not None:
                errors += _run_file(forth, out, file, interrupts)
                if errors < 0:
                    return 2
            elif not terminal:
                if hasattr(sys.stdin, "reconfigure"):  # bytes that are not text: U+FFFD
                    sys.stdin.reconfigure(errors="replace")
                errors += run_lines(forth, sys.stdin, out, interrupts)
    except ScriptInterrupted as e:
        out.flush()
        where = file if file is not None else "standard input"
        sys.stderr.write(f"asn: {e} of {where}\n")
        return 130
    if terminal and (file is None or interactive):
        errors += repl(forth, out)
    return 1 if strict and errors else 0


def _run_file(forth: Forth, out: Output, file: str, interrupts: Interrupts) -> int:
    """A script file's lines; -1 if it cannot be read."""
    try:
        with open(file, encoding="utf-8", errors="replace") as f:
            return run_lines(forth, f, out, interrupts)
    except BrokenPipeError:  # stdout closed (`asn FILE | head`): no error of FILE's
        raise
    except OSError as e:
        sys.stderr.write(f"asn: cannot read {file}: {e.strerror}\n")
        return -1


def _log_problem(path: str, file: str | None, blocks: str | None) -> str | None:
    """Why `path` cannot take the log, or None (checked before the session).

    A log over an input would replace it: the script FILE, the blocks file
    (the shipped one when none is named) or the file standard input reads.
    """
    if os.path.isdir(path):
        return "it is a directory"
    folder = os.path.dirname(path) or "."
    if not os.path.isdir(folder):
        return f"no folder {folder}"
    if blocks is None:  # LIST, LOAD and BLOCK read the shipped file
        from asn.forth.blocks import shipped_path

        blocks = str(shipped_path())
    for name, what in ((file, "the script"), (blocks, "the blocks file")):
        if name is not None and same_file(path, name):
            return f"it is {what} {name}"
    if _is_standard_input(path):
        return "it is the file standard input reads"
    return None


def _is_standard_input(path: str) -> bool:
    try:
        return os.path.samestat(os.stat(path), os.fstat(sys.stdin.fileno()))
    except (OSError, ValueError, AttributeError):
        return False


def _close_log(journal: GrowingFile | None, named: bool) -> bool:
    """Rename the log to its name; False (and one line) if that fails.

    When a word `named` the log's file (INCLUDE or SAVE, refused), that file
    is the user's: the log stays in FILE.part beside it, and one line says so.
    """
    if journal is None:
        return True
    try:
        journal.close(keep_part=named)
        if named:
            sys.stderr.write(
                f"asn: the log is kept in {journal.part}: {journal.path} is a file "
                "the session named\n"
            )
        return True
    except OSError as e:
        sys.stderr.write(f"asn: cannot write the log {journal.path}: {e.strerror}\n")
        return False


ENDING_SIGNALS = tuple(
    getattr(signal, name) for name in ("SIGTERM", "SIGHUP") if hasattr(signal, name)
)


class SessionEnded(SystemExit):
    """SIGTERM or SIGHUP while a log is written: the shell ends, the log is kept."""


def _end(signum: int, frame: object) -> None:
    raise SessionEnded(128 + signum)


@contextlib.contextmanager
def _ended_by_signals(logging: bool) -> Iterator[None]:
    """With a log, SIGTERM and SIGHUP end the session as an exit does (status 128 + N)."""
    if not logging:
        yield
        return
    try:
        previous = [(n, signal.signal(n, _end)) for n in ENDING_SIGNALS]
    except ValueError:  # not the main thread: no handlers to set
        yield
        return
    try:
        yield
    finally:
        for number, handler in previous:
            signal.signal(number, handler)
