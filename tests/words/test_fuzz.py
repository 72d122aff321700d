"""Fuzzing the interpreter: no token stream gets a Python exception past it."""

import contextlib
import io

import pytest

from asn import Machine
from asn.shell.repl import Output
from asn.words.vocabulary import AsnForth as Forth

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st

from asn.forth.errors import ForthError  # noqa: E402

WORDS = (
    "+ - * / MOD */ /MOD DUP DROP SWAP OVER ROT ?DUP 2DUP 2DROP NEGATE ABS MIN MAX "
    "= < > 0= 0< 0> AND OR XOR 1+ 1- 2* 2/ . ? ! @ +! .S CR SPACE SPACES EMIT DEPTH "
    ': ; IF ELSE THEN DO LOOP +LOOP I J LEAVE BEGIN UNTIL ( ) ." " VARIABLE CONSTANT '
    "MOVE-TO !GOAL INIT STEPS TEST LONG SHORT VERY-SHORT SHOW-NET SHOW-STATE SHOW-PRMS "
    "SENSE ACT EVAL CALC-ACT LEARN-NET TRACES ZERO-NET REINF UPDATE-WS CELLNC SHOWPOS "
    "RANDOM CHOOSE DIST GAUSS *E 10^ CLAMP HELP WORDS "
    "C STD P POLD R NSTEPS LONGV DEBUG STEPSIZE RND WEXP XEXP SEXP YEXP CEXP PEXP "
    "NUM-CELLS NUM-INPUTS COLUMNS @W !W @X !X @S !S @Y !Y @POS !POS @GOAL "
    "FORGET INCLUDE X1 FOO move-to"
).split()
TOKENS = st.one_of(
    st.sampled_from(WORDS),
    st.integers(-40, 40).map(str),
    st.sampled_from(["32767", "-32768", "65535", "100000", "-1", "0", "1" * 5000, "-" + "9" * 40]),
    st.text(alphabet='!@#:;."()-0123456789AZ ', min_size=1, max_size=4),
)


class BudgetForth(Forth):
    """Stops runaway loops and long runs, as a user's Ctrl-C would."""

    ticks = 0
    _flag = False

    @property
    def interrupt_requested(self):  # read at every word call and every step
        self.ticks += 1
        return self._flag or self.ticks > 2000

    @interrupt_requested.setter
    def interrupt_requested(self, value):
        self._flag = value


@settings(max_examples=300, deadline=None)
@given(st.lists(st.lists(TOKENS, max_size=12), min_size=1, max_size=6))
def test_fuzz_no_exception_escapes_and_cells_stay_16_bit(lines):
    buffer = io.StringIO()
    out = Output(buffer)
    f = BudgetForth(Machine(), out=out)
    f.progress = lambda: contextlib.nullcontext(
        lambda done, total: done >= 60 and setattr(f, "interrupt_requested", True)
    )
    for tokens in lines:
        line = " ".join(tokens)
        f.ticks = 0
        try:
            f.interpret(line)
        except ForthError as e:
            assert "\n" not in str(e)
        assert all(-32768 <= v <= 32767 for v in f.stack)
        m = f.machine
        assert all(
            -32768 <= v <= 32767
            for v in (*m.position, m.c, m.std, m.p, m.pold, m.r, m.nsteps, m.longv, m.debug)
        )
        assert 0 <= m.rnd <= 65535
        assert ((-32768 <= m.weights) & (m.weights <= 32767)).all()
    assert "INTERNAL ERROR" not in buffer.getvalue()
