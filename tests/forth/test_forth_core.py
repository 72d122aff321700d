"""The FORTH-79 interpreter alone, with no ASN: limits, loops, errors, FORGET, INCLUDE.

Expected values come from FORTH-79's rules (stated with each table) or from
gforth with the listing's 16-bit shim (tests/original/test_forth_edges.py
holds the same rows against it).
"""

import ast
import io
import threading
import time
from pathlib import Path

import pytest

from asn.forth import interpreter as forth_module
from asn.forth import prelude
from asn.forth.errors import (
    BadAddress,
    CompileOnly,
    DivisionByZero,
    FileFailure,
    ForthError,
    IncludeError,
    Interrupted,
    MissingName,
    NotInLoop,
    Protected,
    ReturnStackFull,
    StackOverflow,
    StackUnderflow,
    StructureError,
    UnknownWord,
)
from asn.forth.interpreter import Forth
from asn.forth.limits import MAX_DEPTH, RETURN_DEPTH


class Budget:
    """A primitive that interrupts the interpreter after `n` calls (a runaway guard)."""

    def __init__(self, n):
        self.n = n

    def __call__(self, f):
        self.n -= 1
        if self.n <= 0:
            f.interrupt_requested = True


def run(*lines, budget=None):
    f = Forth(out=io.StringIO())
    f.define("BUDGET", Budget(budget or 10_000))
    for line in lines:
        f.interpret(line)
    return f


def printed(*lines):
    return run(*lines).out.getvalue()


def test_the_forth_room_builds_no_machine_and_imports_no_asn():
    """Every module of asn.forth imports only the cells floor, atomic files and itself."""
    f = Forth()
    assert not hasattr(f, "machine")
    room = Path(forth_module.__file__).parent
    imported = set()
    for module in room.glob("*.py"):
        tree = ast.parse(module.read_text())
        imported |= {
            node.module
            for node in ast.walk(tree)
            if isinstance(node, ast.ImportFrom) and (node.module or "").startswith("asn")
        }
    outside = {name for name in imported if not name.startswith("asn.forth")}
    assert outside == {"asn.cells", "asn.files"}
    assert {"asn.forth.errors", "asn.forth.reader", "asn.forth.primitives"} <= imported
    assert f.find("MOVE-TO") is None and f.find("STEPS") is None


# == the return stack: calls, loops, their limits ===============================
def test_colon_calls_unnest_so_many_calls_in_all_are_fine():
    f = run(": SQ DUP * ; : T 300 0 DO I SQ DROP LOOP ; T", ": U 3 0 DO T LOOP ; U")
    assert f.stack == [] and f.rstack == []


def _chain(f, n):
    """N0 .. Nn, each calling the one before: Nk nests k+1 deep."""
    f.interpret(": N0 DEPTH DROP ;")
    for k in range(1, n + 1):
        f.interpret(f": N{k} N{k - 1} ;")


def test_an_error_aborts_a_full_stack_and_the_return_stack():
    f = run("1 2 3")
    with pytest.raises(UnknownWord):
        f.interpret(": W 1 0 DO FROB LOOP ;")
    with pytest.raises(StackUnderflow):
        f.interpret(": W 2 0 DO DROP DROP DROP DROP LOOP ; 1 2 3 W")
    assert f.stack == [] and f.rstack == [] and f.compiling is None


def test_nesting_counts_calls_and_loops_on_one_return_stack():
    f = run()
    _chain(f, RETURN_DEPTH)
    f.interpret(f"N{RETURN_DEPTH - 1}")  # 256 entries: the limit
    with pytest.raises(ReturnStackFull, match="^RETURN STACK FULL$"):
        f.interpret(f"N{RETURN_DEPTH}")  # 257
    f.interpret(f": D 1 0 DO N{RETURN_DEPTH - 3} LOOP ; D")  # D, its loop, 254 calls
    with pytest.raises(ReturnStackFull):
        f.interpret(f": E 1 0 DO N{RETURN_DEPTH - 2} LOOP ; E")
    f.interpret("1 2")
    assert f.stack == [1, 2] and f.rstack == []


@pytest.mark.parametrize("count, fails", [(MAX_DEPTH, False), (MAX_DEPTH + 1, True)])
def test_data_stack_limit_exactly(count, fails):
    f = run()
    if fails:
        with pytest.raises(StackOverflow, match="^STACK FULL$"):
            f.interpret("1 " * count)
        assert f.stack == []
    else:
        f.interpret("1 " * count)
        assert len(f.stack) == MAX_DEPTH


def test_a_full_stack_names_the_word_that_overflowed():
    f = run("1 " * MAX_DEPTH)
    with pytest.raises(StackOverflow, match="^DUP STACK FULL$"):
        f.interpret("DUP")


# == DO loops by FORTH-79's rules ===============================================
# LOOP adds 1, +LOOP n adds n (wrapped to 16 bits); with n >= 0 the loop ends
# when the new index >= limit, with n < 0 when it is < limit; the body runs once
# before any test; LEAVE sets the limit to the index.
LOOP_CASES = [
    (": T 5 0 DO I . LOOP ; T", "0 1 2 3 4 "),
    (": T 0 0 DO I . LOOP ; T", "0 "),
    (": T 0 5 DO I . LOOP ; T", "5 "),
    (": T 10 0 DO I . 3 +LOOP ; T", "0 3 6 9 "),
    (": T -3 3 DO I . -2 +LOOP ; T", "3 1 -1 -3 "),
    # the index wraps past 32767: FORTH-79 (and gforth with the shim) runs on
    (": T 32767 32760 DO I . I 0< IF LEAVE THEN 5 +LOOP ; T", "32760 32765 -32766 "),
    (": T 32767 32766 DO I . LOOP ; T", "32766 "),
    (": T -32768 -32766 DO I . I 0> IF LEAVE THEN -1 +LOOP ; T", "-32766 -32767 -32768 32767 "),
    # 0 +LOOP: zero counts as positive, the index stays
    (": T 3 5 DO I . 0 +LOOP ; T", "5 "),
    (": T 5 3 DO I . I 3 = IF LEAVE THEN 0 +LOOP ; T", "3 "),
    (": T 3 0 DO 2 0 DO J . I . LOOP LOOP ; T", "0 0 0 1 1 0 1 1 2 0 2 1 "),
    (": T 10 0 DO I . I 2 = IF LEAVE THEN LOOP ; T", "0 1 2 "),
]


@pytest.mark.parametrize("line, output", LOOP_CASES)
def test_do_loops(line, output):
    assert printed(line.replace("DO ", "DO BUDGET ", 1)) == output


def test_zero_plus_loop_below_the_limit_runs_until_interrupted():
    f = Forth(out=io.StringIO())
    f.define("BUDGET", Budget(50))
    with pytest.raises(Interrupted):
        f.interpret(": T 5 0 DO BUDGET 0 +LOOP ; T")


def test_i_outside_a_loop_in_a_called_word():
    with pytest.raises(NotInLoop, match="^NOT IN A DO LOOP$"):
        run(": W I ; : T 2 0 DO W LOOP ; T")
    with pytest.raises(NotInLoop):
        run(": T 2 0 DO J LOOP ; T")


# == Ctrl-C: checked at every word call ===========================================
def test_interrupt_is_seen_at_the_next_word_call():
    f = Forth(out=io.StringIO())
    f.define("TICK", lambda f: setattr(f, "interrupt_requested", True))
    with pytest.raises(Interrupted, match="^INTERRUPTED$"):
        f.interpret(": W TICK 1 . ; W")
    assert f.out.getvalue() == ""  # `1 .` never ran
    f.interpret("2 .")  # the flag does not outlive the line
    assert f.out.getvalue() == "2 "


def test_a_ctrl_c_left_from_an_earlier_line_does_not_interrupt_the_next():
    f = run(": W 1 DROP ;")
    f.interrupt_requested = True
    f.interpret("W 1 2")
    assert f.stack == [1, 2]


def test_interrupt_stops_2_to_the_27_calls_within_a_fraction_of_a_second():
    f = run(": A0 1 DROP ;", *(f": A{k} A{k - 1} A{k - 1} ;" for k in range(1, 28)))
    timer = threading.Timer(0.2, lambda: setattr(f, "interrupt_requested", True))
    start = time.monotonic()
    timer.start()
    with pytest.raises(Interrupted):
        f.interpret("A27")
    assert time.monotonic() - start < 2.0
    assert f.rstack == [] and f.stack == []


# == words that read a name when they run =========================================
STACK_CASES = [
    (": EQU CONSTANT ; 5 EQU FIVE FIVE FIVE +", [10]),
    (": VAR VARIABLE ; VAR V 7 V ! V @", [7]),
    ("VARIABLE V 3 V ! V ? 4 V +! V @", [7]),
    ("1 2 2DUP 2DROP ?DUP 0 ?DUP 5 NOT 0 NOT", [1, 2, 2, 0, 0, 1]),
    ("7 3 5 */MOD -7 3 5 */MOD 300 300 7 */MOD", [1, 4, -1, -4, 1, 12857]),
    ("-7 2 / -7 2 MOD 7 -2 /MOD", [-3, -1, 1, -3]),
    ("1 2 3 ROT -8 2/ 6 2* 40000", [2, 3, 1, -4, 12, -25536]),
]


@pytest.mark.parametrize("line, stack", STACK_CASES)
def test_stack_effects(line, stack):
    assert run(line).stack == stack


OUTPUT_CASES = [
    ("65 EMIT 193 EMIT 97 EMIT", "AAa"),  # EMIT sends the low 7 bits: ASCII
    ("128 EMIT -1 EMIT 255 EMIT", "\x00\x7f\x7f"),
    ("3 SPACES 0 SPACES -5 SPACES 66 EMIT SPACE 67 EMIT", "   B C"),
    ("VARIABLE V 9 V ! V ?", "9 "),
    ('." A B" : T ." C D" CR ; T', "A BC D\n"),
    ("1 2 .S", "<2> 1 2 "),
]


@pytest.mark.parametrize("line, output", OUTPUT_CASES)
def test_output(line, output):
    assert printed(line) == output


# == FORGET and redefinition ========================================================
def test_redefinition_warns_and_shadows_and_forget_uncovers():
    f = run(": HALF 2 / ;", ": HALF 3 / ;", "12 HALF")
    assert f.out.getvalue() == "HALF ISN'T UNIQUE\n" and f.stack == [4]
    f.interpret("FORGET HALF 12 HALF")
    assert f.stack == [4, 6]
    f.interpret("FORGET HALF")
    assert f.find("HALF") is None


def test_forget_removes_the_later_words_too():
    f = run(": A 1 ;", ": B A 1 + ;", "VARIABLE V", "FORGET B")
    assert f.find("A") is not None and f.find("B") is None and f.find("V") is None


def test_forget_a_redefined_system_word_gives_the_system_word_back():
    f = run(": DUP 1 ;", "FORGET DUP", "5 DUP")
    assert f.stack == [5, 5]


def test_words_compiled_before_a_redefinition_keep_the_old_word():
    f = run(": T 1 ;", ": U T ;", ": T 2 ;", "U T")
    assert f.stack == [1, 2]


# == INCLUDE =========================================================================
def test_include_runs_a_file_and_names_the_line_of_an_error(tmp_path):
    path = tmp_path / "lib.fs"
    path.write_text(": SQ DUP * ;\n3 SQ .\nFROB\n4 .\n")
    f = run()
    with pytest.raises(IncludeError) as info:
        f.interpret(f"INCLUDE {path}")
    assert str(info.value) == f"{path}:3: FROB ?"
    assert isinstance(info.value.cause, UnknownWord)
    assert f.out.getvalue() == "9 " and f.find("SQ") is not None


def test_include_may_open_a_definition_over_lines(tmp_path):
    (tmp_path / "a.fs").write_text(": TWICE\nDUP +\n;\n")
    assert run(f"INCLUDE {tmp_path / 'a.fs'} 4 TWICE").stack == [8]


def test_include_that_includes_itself_stops(tmp_path):
    path = tmp_path / "loop.fs"
    path.write_text(f"INCLUDE {path}\n")
    with pytest.raises(IncludeError, match="INCLUDE .*: TOO DEEPLY NESTED$"):
        run(f"INCLUDE {path}")


# == every error is one line, of its own class ===========================================
ERROR_CASES = [
    ("FOO", UnknownWord, "FOO ?"),
    ("DROP", StackUnderflow, "DROP STACK EMPTY"),
    ("1 +", StackUnderflow, "+ STACK EMPTY"),
    (": T DROP ; T", StackUnderflow, "DROP STACK EMPTY"),
    ("1 2DUP", StackUnderflow, "OVER STACK EMPTY"),  # the prelude's 2DUP is OVER OVER
    ("1 0 /", DivisionByZero, "/ DIVISION BY ZERO"),
    ("1 0 MOD", DivisionByZero, "MOD DIVISION BY ZERO"),
    ("1 2 0 */MOD", DivisionByZero, "*/MOD DIVISION BY ZERO"),
    (": T 0 / ; 1 T", DivisionByZero, "/ DIVISION BY ZERO"),
    (";", StructureError, "; WITHOUT :"),
    (": X : Y ;", StructureError, ": INSIDE THE DEFINITION OF X"),
    (": X IF ;", StructureError, "X : IF WITHOUT ITS END"),
    (": X BEGIN ;", StructureError, "X : BEGIN WITHOUT ITS END"),
    (": X THEN ;", StructureError, "THEN WITHOUT IF OR ELSE"),
    (": X ELSE ;", StructureError, "ELSE WITHOUT IF"),
    (": X LOOP ;", StructureError, "LOOP WITHOUT DO"),
    (": X +LOOP ;", StructureError, "+LOOP WITHOUT DO"),
    (": X UNTIL ;", StructureError, "UNTIL WITHOUT BEGIN"),
    ('." NO END', StructureError, '." WITHOUT ITS CLOSING "'),
    ("1 ( NO END", StructureError, "( WITHOUT ITS CLOSING )"),
    (":", MissingName, ": NEEDS A NAME"),
    ("VARIABLE", MissingName, "VARIABLE NEEDS A NAME"),
    ("FORGET", MissingName, "FORGET NEEDS A NAME"),
    ("INCLUDE", MissingName, "INCLUDE NEEDS A NAME"),
    ("CONSTANT K", StackUnderflow, "CONSTANT STACK EMPTY"),
    ("IF", CompileOnly, "IF ONLY INSIDE A DEFINITION"),
    ("ELSE", CompileOnly, "ELSE ONLY INSIDE A DEFINITION"),
    ("THEN", CompileOnly, "THEN ONLY INSIDE A DEFINITION"),
    ("DO", CompileOnly, "DO ONLY INSIDE A DEFINITION"),
    ("LOOP", CompileOnly, "LOOP ONLY INSIDE A DEFINITION"),
    ("+LOOP", CompileOnly, "+LOOP ONLY INSIDE A DEFINITION"),
    ("BEGIN", CompileOnly, "BEGIN ONLY INSIDE A DEFINITION"),
    ("UNTIL", CompileOnly, "UNTIL ONLY INSIDE A DEFINITION"),
    ("I", CompileOnly, "I ONLY INSIDE A DEFINITION"),
    ("J", CompileOnly, "J ONLY INSIDE A DEFINITION"),
    ("LEAVE", CompileOnly, "LEAVE ONLY INSIDE A DEFINITION"),
    ("-1 @", BadAddress, "@ AT 65535 RUNS PAST 65535"),
    ("1 -1 !", BadAddress, "! AT 65535 RUNS PAST 65535"),
    ("1 -1 +!", BadAddress, "@ AT 65535 RUNS PAST 65535"),
    ("FORGET NOSUCH", UnknownWord, "NOSUCH ?"),
    ("FORGET DUP", Protected, "FORGET DUP: IN THE PROTECTED DICTIONARY"),
    ("INCLUDE /no/such.fs", FileFailure, "INCLUDE /no/such.fs: No such file or directory"),
]


@pytest.mark.parametrize("line, kind, message", ERROR_CASES)
def test_errors_are_one_line_of_their_class_and_abort(line, kind, message):
    f = run()
    with pytest.raises(kind) as info:
        f.interpret(line)
    assert str(info.value) == message and "\n" not in message
    assert isinstance(info.value, ForthError)
    assert f.stack == [] and f.rstack == [] and f.compiling is None


def test_unterminated_definition_at_the_end():
    f = run(": HALF 5")
    with pytest.raises(StructureError, match="^HALF : UNTERMINATED DEFINITION$"):
        f.finish()
    assert f.find("HALF") is None and f.compiling is None
    f.finish()  # nothing open: no error


def test_the_prelude_is_forth():
    assert prelude.PRELUDE.count(":") == prelude.PRELUDE.count(";")
    f = Forth()
    for name in ("?", "2DUP", "2DROP", "?DUP", "NOT", "SPACE"):
        assert f.find(name).code is not None, name
    assert f.find("DUP").code is None


def test_the_dictionary_order_names_every_primitive_once():
    from asn.forth import primitives

    assert len(primitives.ORDER) == len(set(primitives.ORDER))
    assert set(primitives.ORDER) == set(primitives.table())
    f = Forth()
    assert [w.name for w in f.dictionary[: len(primitives.ORDER)]] == primitives.ORDER
