"""The FORTH interpreter as tables: (line, stack) and (line, output) pairs."""

import contextlib
import io

import pytest

from asn import Machine
from asn.core.fixedpoint import cell
from asn.forth.errors import ForthError, Interrupted, UnknownWord
from asn.words.vocabulary import AsnForth as Forth


def forth():
    return Forth(Machine(), out=io.StringIO())


def run(*lines):
    f = forth()
    for line in lines:
        f.interpret(line)
    return f


STACK_CASES = [
    ("1 2 3", [1, 2, 3]),
    ("40000", [-25536]),
    ("-32769", [32767]),
    ("65535", [-1]),
    ("1" * 5000, [cell(int("1" * 16))]),
    ("-" + "9" * 30, [cell(-int("9" * 30))]),
    ("2 3 +", [5]),
    ("32767 1 +", [-32768]),
    ("2 3 -", [-1]),
    ("300 300 *", [24464]),
    ("-7 2 /", [-3]),
    ("7 -2 /", [-3]),
    ("-7 2 MOD", [-1]),
    ("-7 2 /MOD", [-1, -3]),
    ("-684 100 10000 */", [-6]),
    ("1000 1000 1 */", [16960]),
    ("1 2 DUP", [1, 2, 2]),
    ("1 2 DROP", [1]),
    ("1 2 SWAP", [2, 1]),
    ("1 2 OVER", [1, 2, 1]),
    ("1 2 3 ROT", [2, 3, 1]),
    ("0 ?DUP 5 ?DUP", [0, 5, 5]),
    ("5 NEGATE ABS -32768 ABS", [5, -32768]),
    ("1 2 < 2 1 < 3 3 = 0 0= 5 0< -5 0< 1 0>", [1, 0, 1, 1, 0, 1, 1]),
    ("3 5 MIN 3 5 MAX", [3, 5]),
    ("12 -100 -2 -2 -2 *E", [-12]),
    ("2 10^", [100]),
    ("150 CLAMP -4 CLAMP", [100, 0]),
    ("NUM-CELLS NUM-INPUTS COLUMNS", [3, 6, 7]),
    ("C @ STD @ STEPSIZE @ LONGV @", [100, 200, 1, 1]),
    ("WEXP @ XEXP @ SEXP @ YEXP @ CEXP @ PEXP @", [-2, -2, -2, -2, -4, 0]),
    ("RND @", [45974 - 65536]),
    ("10 C ! C @ 5 C +! C @", [10, 15]),
    (": SQ DUP * ; 7 SQ", [49]),
    (": T 0 DO I LOOP ; 4 T", [0, 1, 2, 3]),
    (": T 0 DO I LOOP ; 0 T", [0]),  # FORTH-79: once, even for 0 0 DO
    (": T 0 4 DO I -1 +LOOP ; T", [4, 3, 2, 1, 0]),
    (": T 2 0 DO 2 0 DO J I LOOP LOOP ; T", [0, 0, 0, 1, 1, 0, 1, 1]),
    (": T IF 1 ELSE 2 THEN ; 0 T 7 T", [2, 1]),
    (": T IF 1 THEN ; 0 T", []),
    (": T 0 BEGIN 1+ DUP 5 = UNTIL ; T", [5]),
    (": T 10 0 DO I DUP 3 = IF LEAVE THEN LOOP ; T", [0, 1, 2, 3]),
    (": T 10 0 DO I 3 = IF LEAVE THEN I LOOP ; T", [0, 1, 2, 3]),  # the index stays
    (": T 0 10 DO I 7 = IF LEAVE THEN I -1 +LOOP ; T", [10, 9, 8, 7]),
    ("VARIABLE V 7 V ! V @ 1 V +! V @", [7, 8]),
    ("9 CONSTANT NINE NINE NINE +", [18]),
    ("1 2 ( a comment ) 3 \\ the rest is ignored 4", [1, 2, 3]),
    ("10 10 10 MOVE-TO P @ POLD @", [300, 300]),
    ("1 2 3 !GOAL 0 @GOAL 1 @GOAL 2 @GOAL", [1, 2, 3]),
    ("5 6 7 MOVE-TO 0 @POS 1 @POS 2 @POS 9 1 !POS 1 @POS", [5, 6, 7, 9]),
    ("10 10 10 MOVE-TO SENSE 0 @X 1 @X", [12, 38]),
    ("42 2 1 !W 2 1 @W", [42]),
    ("10 10 10 MOVE-TO INIT 1 STEPS 0 @Y 0 @S NSTEPS @", [-100, 0, 1]),
    ("1 2 DEPTH", [1, 2, 2]),
]


@pytest.mark.parametrize("line, stack", STACK_CASES)
def test_stack_effects(line, stack):
    assert run(line).stack == stack


OUTPUT_CASES = [
    ("1 2 + .", "3 "),
    ("-5 .", "-5 "),
    ("C ? STD ?", "100 200 "),
    ("1 2 3 .S", "<3> 1 2 3 "),
    ('." HELLO WORLD"', "HELLO WORLD"),
    (': HI ." HI THERE" CR ; HI HI', "HI THERE\nHI THERE\n"),
    ("65 EMIT 3 SPACES 66 EMIT CR", "A   B\n"),
    ("SHOW-PRMS", "C= 100 STD= 200 \n"),
    ("0 C ! 0 STD ! SHOW-PRMS", "C= 0 STD= 0 \n"),
    ("LONG 10 10 10 MOVE-TO", "DISTANCE ENCODER RETURNED 300 \n"),
    ("SHORT 10 10 10 MOVE-TO", ""),
    (
        "SHORT 10 10 10 MOVE-TO 2 STEPS",
        "C= 100 STD= 200 \nSTEP NUMBER 1 POSITION = 9 9 9 \nSTEP NUMBER 2 POSITION = 8 8 8 \n\n",
    ),
    ("VERY-SHORT 10 10 10 MOVE-TO 2 STEPS", "C= 100 STD= 200 \n\nSTEP NUMBER 2 POSITION 8 8 8 \n"),
    (
        "SHORT 10 10 10 MOVE-TO 0 STEPS",  # FORTH-79's DO: one step
        "C= 100 STD= 200 \nSTEP NUMBER 1 POSITION = 9 9 9 \n\n",
    ),
    ("VERY-SHORT SHOW-STATE", ""),
    ("SHORT 1 2 3 MOVE-TO SHOW-STATE", "STEP NUMBER 0 POSITION = 1 2 3 \n"),
    ("SHOWPOS", "0 0 0 "),
]


@pytest.mark.parametrize("line, output", OUTPUT_CASES)
def test_output(line, output):
    assert run(line).out.getvalue() == output


def test_init_output_is_blocks_316_317():
    f = run("SHORT", "10 10 10 MOVE-TO", "INIT")
    assert f.out.getvalue() == (
        "GOAL IS 0 0 0 \nC= 100 STD= 200 \nSTEP NUMBER 0 POSITION = 10 10 10 \n"
    )
    assert f.machine.nsteps == 0 and f.machine.weights.sum() == 0


def test_init_in_long_mode_shows_the_whole_net():
    text = run("10 10 10 MOVE-TO", "INIT").out.getvalue()
    assert text.startswith(
        "DISTANCE ENCODER RETURNED 300 \nGOAL IS 0 0 0 \n"
        "DISTANCE ENCODER RETURNED 300 \nC= 100 STD= 200 \n"
        "STEP NUMBER 0 POSITION = 10 10 10 \n"
        "PAYOFF= 300 OLD PAYOFF= 300 REINFORCEMENT= 0 \n"
        "X   0.00     0.00   0.00   0.00\n"
    )
    assert text.endswith("              DX     DY     DZ\n")


def test_test_word_runs_100_noise_free_moves_and_restores_std():
    f = run("SHORT 10 10 10 MOVE-TO INIT 300 STEPS")
    m = f.machine
    rnd, nsteps, payoff = m.rnd, m.nsteps, m.payoff
    f.out.truncate(0)
    f.out.seek(0)
    f.interpret("LONG TEST")
    lines = f.out.getvalue().splitlines()
    assert len(lines) == 5
    assert all(line.startswith(f"STEP NUMBER {nsteps} POSITION = ") for line in lines)
    assert m.std == 200 and m.longv == 0  # STD back, display left SHORT
    assert m.nsteps == nsteps and m.payoff == payoff  # no count, no EVAL
    assert m.rnd != rnd  # the noise was still drawn
    # the same 100 moves by hand: STD 0, SENSE CALC-ACT ACT
    g = run("SHORT 10 10 10 MOVE-TO INIT 300 STEPS 0 STD !")
    for _ in range(100):
        g.interpret("SENSE CALC-ACT ACT")
    assert g.machine.position == m.position and g.machine.rnd == m.rnd


def test_help_prints_block_319():
    text = run("HELP").out.getvalue()
    assert text.splitlines()[1] == "          AVAILABLE COMMANDS:"
    assert "TEST FIND THE EQUILIBRIUM POSITION OF THE NET (TEST) \n\n" in text
    assert len(text.splitlines()) == 11


def test_debug_traces_star_e_operands_and_results():
    f = run("SHORT 10 10 10 MOVE-TO INIT", "1 DEBUG !")
    f.out.truncate(0)
    f.out.seek(0)
    f.interpret("SENSE CALC-ACT")
    text = f.out.getvalue()
    # per cell: six "w x -2 -2 -2 = term", then "= sum" and "= sum+noise"
    assert text.count("\n0 12 -2 -2 -2 = 0 ") == 9
    assert text.count("\n0 38 -2 -2 -2 = 0 ") == 9
    assert text.count("= ") == 3 * (6 + 2)
    f.out.truncate(0)
    f.out.seek(0)
    f.interpret("ACT EVAL LEARN-NET")
    trace = f.out.getvalue()
    assert "\n12 -100 -2 -2 -2 = -12 " in trace  # x y: 0.12 * -1.00
    assert "\n-12 57 -2 0 -2 = -684 " in trace  # times R
    assert "\n-684 100 -2 -4 -2 = -6 = -6 " in trace  # times C, then the new weight
    assert trace.count("= ") == 3 * 6 * 4


def test_debug_does_not_change_the_run():
    quiet = run("SHORT 10 10 10 MOVE-TO INIT 20 STEPS").machine
    loud = run("SHORT 10 10 10 MOVE-TO INIT 1 DEBUG ! 20 STEPS").machine
    assert quiet.position == loud.position and quiet.rnd == loud.rnd
    assert (quiet.weights == loud.weights).all()


def test_words_are_case_insensitive():
    assert run("10 10 10 move-to p @ dup 1 swap").stack == [300, 1, 300]


def test_rnd_variable_is_the_signed_cell_of_the_state():
    f = run("-1 RND !")
    assert f.machine.rnd == 65535
    f.interpret("RND @")
    assert f.stack == [-1]


def test_words_lists_the_dictionary():
    text = run("WORDS").out.getvalue()
    for name in ("MOVE-TO", "!GOAL", "STEPS", "SHOW-NET", "@W", "DUP", ":", "STEPSIZE"):
        assert name in text.split()


ERROR_CASES = [
    ("FOO", "FOO ?"),
    ("1 2 BAR 3", "BAR ?"),
    ("DROP", "DROP STACK EMPTY"),
    ("1 +", "+ STACK EMPTY"),
    ("1 2 MOVE-TO", "MOVE-TO STACK EMPTY"),
    ("1 0 /", "/ DIVISION BY ZERO"),
    ("1 0 MOD", "MOD DIVISION BY ZERO"),
    ("1 2 0 */", "*/ DIVISION BY ZERO"),
    (";", "; WITHOUT :"),
    (": X : Y ;", ": INSIDE THE DEFINITION OF X"),
    (":", ": NEEDS A NAME"),
    (": X IF ;", "X : IF WITHOUT ITS END"),
    (": X THEN ;", "THEN WITHOUT IF OR ELSE"),
    (": X LOOP ;", "LOOP WITHOUT DO"),
    ("IF", "IF ONLY INSIDE A DEFINITION"),
    ("I", "I ONLY INSIDE A DEFINITION"),
    ('." NO END', '." WITHOUT ITS CLOSING "'),
    ("1 ( NO END", "( WITHOUT ITS CLOSING )"),
    ("-1 @", "@ AT 65535 RUNS PAST 65535"),
    ("1 -1 !", "! AT 65535 RUNS PAST 65535"),
    ("7 @X", "INDEX 7 OUT OF RANGE 0..5"),
    ("3 0 @W", "INDEX 3 OUT OF RANGE 0..2"),
    ("VARIABLE", "VARIABLE NEEDS A NAME"),
    ("CONSTANT K", "CONSTANT STACK EMPTY"),
]


@pytest.mark.parametrize("line, message", ERROR_CASES)
def test_errors_are_one_line_and_clear_the_stack(line, message):
    f = forth()
    with pytest.raises(ForthError) as info:
        f.interpret(line)
    assert str(info.value) == message
    assert f.stack == []
    assert f.compiling is None


def test_an_error_empties_a_full_stack():
    f = run("1 2 3")
    with pytest.raises(ForthError):
        f.interpret("4 5 FOO 6")
    assert f.stack == []


def test_unknown_word_is_forth79s_word_question_mark():
    with pytest.raises(UnknownWord, match=r"^XYZZY \?$"):
        forth().interpret("XYZZY")


def test_a_failed_line_stops_at_the_failing_word():
    f = run("SHORT")
    with pytest.raises(ForthError):
        f.interpret("10 10 10 MOVE-TO NOSUCHWORD 50 50 50 MOVE-TO")
    assert f.machine.position == (10, 10, 10)


def test_a_failed_definition_is_not_added():
    f = forth()
    with pytest.raises(ForthError):
        f.interpret(": BAD 1 NOSUCHWORD ;")
    assert f.find("BAD") is None
    f.interpret(": GOOD 1 ;")
    assert f.find("GOOD") is not None


def test_definitions_may_span_lines_and_must_end():
    f = run(": TRAIN", "1000 STEPS", ";")
    assert f.find("TRAIN").code is not None
    g = run(": HALF 5")
    with pytest.raises(ForthError, match="HALF : UNTERMINATED DEFINITION"):
        g.finish()
    assert g.find("HALF") is None


def test_a_colon_definition_scripts_an_experiment():
    f = run("SHORT 10 10 10 MOVE-TO INIT", ": TRAIN 0 DO 10 STEPS LOOP ;", "VERY-SHORT 3 TRAIN")
    m = Machine()
    m.move_to(10, 10, 10)
    m.init()
    m.steps(30)
    assert f.machine.nsteps == 30 and f.machine.position == m.position


def test_stack_overflow_is_an_error():
    f = forth()
    with pytest.raises(ForthError, match="STACK FULL"):
        f.interpret("1 " * 2000)
    assert f.stack == []


def test_interrupt_stops_steps_at_a_step_boundary():
    f = run("SHORT 10 10 10 MOVE-TO INIT")
    calls = []

    def progress(done, total):
        calls.append(done)
        if done == 7:
            f.interrupt_requested = True

    f.progress = lambda: contextlib.nullcontext(progress)
    with pytest.raises(Interrupted, match="INTERRUPTED AT STEP 7"):
        f.interpret("100 STEPS 50 50 50 MOVE-TO")
    m = Machine()
    m.move_to(10, 10, 10)
    m.init()
    m.steps(7)
    assert f.machine.position == m.position and f.machine.rnd == m.rnd
    assert (f.machine.weights == m.weights).all() and f.machine.payoff == m.payoff
    f.interpret("1 2")  # and the next line runs as usual
    assert f.stack == [1, 2]


def test_interrupt_stops_a_runaway_loop():
    f = forth()
    f.define("TICK", lambda f: setattr(f, "interrupt_requested", True))
    with pytest.raises(ForthError, match="INTERRUPTED"):
        f.interpret(": FOREVER BEGIN TICK 0 UNTIL ; FOREVER")


def test_save_and_restore_words(tmp_path):
    path = tmp_path / "run1"
    f = run("SHORT 10 10 10 MOVE-TO INIT 25 STEPS", f"SAVE {path}")
    assert (tmp_path / "run1.json").exists()
    g = run(f"RESTORE {path}", "25 STEPS")
    f.interpret("25 STEPS")
    assert g.machine.position == f.machine.position and g.machine.nsteps == 50
    with pytest.raises(ForthError) as info:
        g.interpret(f"RESTORE {tmp_path / 'nothing'}")
    assert str(info.value) == f"RESTORE {tmp_path / 'nothing'}.json: No such file or directory"
    assert g.machine.nsteps == 50  # a failed RESTORE changes nothing


def test_save_to_an_impossible_name_is_one_line():
    with pytest.raises(ForthError, match="SAVE a\x00b.json"):
        forth().interpret("SAVE a\x00b")


def test_a_redefinition_is_the_newest_word():
    f = run(": DUP 1 ;", "5 DUP")
    assert f.stack == [5, 1]
    assert f.out.getvalue() == "DUP ISN'T UNIQUE\n"
    f.out.truncate(0)
    f.out.seek(0)
    f.interpret("WORDS")
    assert f.out.getvalue().split()[0] == "DUP"


def test_cellnc_zeroes_s_first_as_the_listing_does():
    """`0 @NC !S` opens CELLNC: a cell that fails mid-sum leaves S at 0."""
    f = run("SHORT 10 10 10 MOVE-TO INIT 5 STEPS")
    assert f.machine.network.s[0] != 0
    f.interpret("20 SEXP !")  # d = 20 + 4: 10^24 wraps to 0, */ by 0
    with pytest.raises(ForthError, match="DIVISION BY ZERO"):
        f.interpret("CALC-ACT")
    assert f.machine.network.s[0] == 0


def test_the_api_runs_any_number_of_steps():
    m = Machine()
    totals = []
    m.steps(70000, should_stop=lambda: True, progress=lambda done, total: totals.append(total))
    assert totals == [70000] and m.nsteps == 1
    m.steps(-5)  # FORTH-79's DO: once
    assert m.nsteps == 2
