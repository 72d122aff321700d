"""The `asn` shell: Appendix A typed into it, bad input, the REPL, and fuzzing."""

import io
import os
import re
import subprocess
import sys

import pytest

from asn import Machine
from asn.shell.repl import Output, make_session, repl, toolbar_text
from asn.words.vocabulary import AsnForth as Forth
from support.appendix import OCR_DAMAGE
from support.pty import PROMPT_READS, exit_status, pty_expect

# The report's system had R = 13 before INIT, from earlier work (READING.md);
# a fresh `asn` has R = 0, so the piped session sets it first.
PRELUDE = "13 R !"


def asn(stdin: str, *args: str, check_status: int = 0) -> str:
    """Run the real command, as a user would, and return what it printed."""
    result = subprocess.run(
        [sys.executable, "-m", "asn", *args],
        input=stdin,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert result.returncode == check_status, result.stderr
    assert "Traceback" not in result.stdout + result.stderr
    return result.stdout


@pytest.fixture(scope="module")
def piped(appendix):
    """Appendix A's session piped through `asn`."""
    text = asn("\n".join([PRELUDE] + appendix["session"]) + "\n")
    return text.split(f"OK {PRELUDE}\n", 1)[1]


def _segment(text, start, end):
    a = text.index(start)
    return text[a : text.index(end, a)]


def test_piped_session_steps_0_to_10_token_for_token(piped, report_text):
    """Everything from HELP to step 10, against the report, up to the OCR damage."""
    import difflib

    report = _segment(report_text, "OK HELP", "OK\n\nOK SHORT").split()
    report = ["PAYOFF=" if t == "PAYOUT=" else t for t in report]
    ours = _segment(piped, "OK HELP", "OK SHORT").split()
    matcher = difflib.SequenceMatcher(a=report, b=ours, autojunk=False)
    differences = [
        (report[i1:i2], ours[j1:j2])
        for tag, i1, i2, j1, j2 in matcher.get_opcodes()
        if tag != "equal"
    ]
    assert differences == [(r, o) for _, r, o in OCR_DAMAGE]


def _is_number(token):
    return re.fullmatch(r"-?\d+", token) is not None


def test_every_printed_position_line(piped, appendix, report_text):
    report_lines = report_text.split("\n")
    ours = {}
    for line in piped.split("\n"):
        match = re.match(r"STEP NUMBER (\d+) POSITION", line)
        if match:
            ours[int(match.group(1))] = line.split()
    for step, entry in appendix["positions"].items():
        printed = report_lines[entry["line"] - 1].split()
        mine = ours[int(step)]
        assert [t for t in printed if _is_number(t)] == [t for t in mine if _is_number(t)], step
        words = iter(mine)  # OCR drops labels, never adds them
        assert all(token in words for token in printed), (step, printed, mine)
    assert len(ours) == 11 + 90 + 300 + 4


def test_piped_session_has_the_lost_step_2000_line(piped):
    assert "STEP NUMBER 2000 POSITION 1 3 1 \n" in piped


def test_a_fresh_asn_prints_r_zero_at_step_0(appendix):
    text = asn("\n".join(appendix["session"][:4]) + "\n")
    assert "PAYOFF= 300 OLD PAYOFF= 300 REINFORCEMENT= 0 \n" in text


def test_file_argument_and_piped_input_print_the_same(tmp_path):
    session = "SHORT\n10 10 10 MOVE-TO\nINIT\n5 STEPS\nTEST\nSHOW-PRMS\n"
    path = tmp_path / "session.fs"
    path.write_text(session)
    assert asn("", str(path)) == asn(session)


def test_piped_transcript_format():
    assert asn("1 2 + .\nSHOW-PRMS\n") == "OK 1 2 + .\n3 OK SHOW-PRMS\nC= 100 STD= 200 \nOK \n"


@pytest.mark.parametrize(
    "line, message",
    [
        ("FROB", "FROB ?"),
        ("DROP", "DROP STACK EMPTY"),
        ("1 0 /", "/ DIVISION BY ZERO"),
        (";", "; WITHOUT :"),
        ("-1 @", "@ AT 65535 RUNS PAST 65535"),
    ],
)
def test_bad_input_gets_one_line_and_the_shell_goes_on(line, message):
    text = asn(f"{line}\n1 2 + .\n")
    assert text == f"OK {line}\n{message}\nOK 1 2 + .\n3 OK \n"


def test_unterminated_definition_at_end_of_input():
    text = asn(": HALF 5\n")
    assert text == "OK : HALF 5\nCOMPILED \nHALF : UNTERMINATED DEFINITION\n"


def test_strict_mode_exits_1_on_errors_and_0_by_default():
    asn("FROB\n")
    asn("FROB\n", "--strict", check_status=1)
    asn("1 2 +\n", "--strict")


def test_missing_file_is_one_line_on_stderr():
    result = subprocess.run(
        [sys.executable, "-m", "asn", "/no/such/file.fs"], capture_output=True, text=True
    )
    assert result.returncode == 2
    assert result.stderr.strip() == "asn: cannot read /no/such/file.fs: No such file or directory"


def test_bye_ends_the_session():
    assert asn("1 .\nBYE\n2 .\n") == "OK 1 .\n1 OK BYE\n"


def test_binary_garbage_does_not_crash():
    result = subprocess.run(
        [sys.executable, "-m", "asn"],
        input=b"\xff\xfe\x00\x01 DUP\n. .\n",
        capture_output=True,
        timeout=60,
    )
    assert result.returncode == 0
    assert b"Traceback" not in result.stdout + result.stderr


def test_bytes_that_are_not_utf8_under_a_strict_locale():
    env = dict(os.environ, PYTHONIOENCODING="utf-8:strict")
    result = subprocess.run(
        [sys.executable, "-m", "asn"],
        input=b"\xff\xfe 1 .\n",
        capture_output=True,
        timeout=60,
        env=env,
    )
    assert result.returncode == 0
    assert result.stdout.decode() == "OK \ufffd\ufffd 1 .\n\ufffd\ufffd ?\nOK \n"


def test_save_and_restore_from_the_shell(tmp_path):
    path = tmp_path / "state"
    text = asn(
        f"SHORT 10 10 10 MOVE-TO INIT 20 STEPS\nSAVE {path}\nRESTORE {path}\n5 STEPS\n"
        f"RESTORE {tmp_path}/missing\nNSTEPS ?\n"
    )
    assert f"SAVED {path}.json\n" in text and f"RESTORED {path}.json\n" in text
    assert "STEP NUMBER 25 POSITION" in text
    assert f"RESTORE {tmp_path}/missing.json: No such file or directory\n" in text
    assert text.endswith("OK NSTEPS ?\n25 OK \n")


# == the interactive REPL, driven through prompt-toolkit's pipe input ===========
@pytest.fixture
def terminal():
    from prompt_toolkit.history import InMemoryHistory
    from prompt_toolkit.input import create_pipe_input
    from prompt_toolkit.output import DummyOutput

    with create_pipe_input() as pipe:
        buffer = io.StringIO()
        out = Output(buffer)
        forth = Forth(Machine(), out=out)
        session = make_session(forth, input=pipe, output=DummyOutput(), history=InMemoryHistory())
        yield pipe, forth, out, buffer, session


def test_repl_runs_a_command(terminal):
    pipe, forth, out, buffer, session = terminal
    pipe.send_text("2 3 + .\r\x04")
    assert repl(forth, out, session) == 0
    assert buffer.getvalue() == "5 \n"


def _type_slowly(pipe, *chunks, pause=0.3):
    """Keys as a person types them: each chunk after the last prompt is up."""
    import threading
    import time

    def send():
        for chunk in chunks:
            time.sleep(pause)
            pipe.send_text(chunk)

    thread = threading.Thread(target=send, daemon=True)
    thread.start()
    return thread


def test_repl_recalls_history_with_the_up_arrow(terminal):
    pipe, forth, out, buffer, session = terminal
    typing = _type_slowly(pipe, "SHORT 10 10 10 MOVE-TO\r", "1 STEPS\r", "\x1b[A", "\r", "\x04")
    repl(forth, out, session)
    typing.join()
    assert forth.machine.nsteps == 2
    assert buffer.getvalue().count("C= 100 STD= 200") == 2


def test_repl_completes_dictionary_words(terminal):
    pipe, forth, out, buffer, session = terminal
    typing = _type_slowly(pipe, "SHORT 1 2 3 MOVE-", "\t", "\r", "\x04")
    repl(forth, out, session)
    typing.join()
    assert forth.machine.position == (1, 2, 3)


def test_repl_completes_words_defined_in_the_session(terminal):
    pipe, forth, out, buffer, session = terminal
    typing = _type_slowly(pipe, ": SEVENTEEN 17 . ;\r", "SEVENT", "\t", "\r", "\x04")
    repl(forth, out, session)
    typing.join()
    assert buffer.getvalue().endswith("17 \n")


def test_repl_survives_errors_and_ctrl_c(terminal):
    pipe, forth, out, buffer, session = terminal
    pipe.send_text("FROB\rhalf a line\x03DUP\r7 .\r\x04")
    repl(forth, out, session)
    assert buffer.getvalue() == "FROB ?\nDUP STACK EMPTY\n7 \n"


def test_toolbar_shows_step_position_c_and_std():
    m = Machine()
    m.move_to(4, -5, 6)
    m.c = 10
    assert toolbar_text(m).split()[:10] == [
        "STEP",
        "0",
        "POSITION",
        "4",
        "-5",
        "6",
        "C=",
        "10",
        "STD=",
        "200",
    ]


def test_steps_progress_bar_only_in_very_short_mode_and_silent_off_a_terminal():
    from asn.shell.repl import show_progress

    stream = io.StringIO()
    out = Output(stream)
    f = Forth(Machine(), out=out)
    show_progress(f, out)
    f.machine.short()
    with f.progress() as bar:
        assert bar is None  # SHORT prints each step: no bar
    f.machine.very_short()
    with f.progress() as bar:
        bar(10, 5000)
        bar(5000, 5000)
    assert stream.getvalue() == ""  # a StringIO is no terminal
    f.interpret("3000 STEPS")
    assert re.fullmatch(
        r"C= 100 STD= 200 \n\nSTEP NUMBER 3000 POSITION( -?\d+){3} \n", stream.getvalue()
    )


def test_file_then_interactive_with_dash_i(tmp_path):
    """`asn FILE -i` runs FILE, then the OK prompt has its words (a real pty)."""
    import pty
    import signal

    script = tmp_path / "lib.fs"
    script.write_text(": TRIPLE 3 * ;\n")
    pid, fd = pty.fork()
    if pid == 0:
        os.environ["ASN_HISTORY"] = os.devnull
        os.execv(sys.executable, [sys.executable, "-m", "asn", str(script), "-i"])
    try:
        pty_expect(fd, "OK : TRIPLE 3 * ;")
        os.write(fd, b"14 TRIPLE .\r")
        pty_expect(fd, "42", then=PROMPT_READS)  # the next prompt is up
        status = None
        # Ctrl-D typed while the line still runs is not seen by the prompt
        # (the terminal is cooked): type it again until the shell leaves.
        for _ in range(10):
            os.write(fd, b"\x04")
            try:
                status = exit_status(pid, timeout=3)
                break
            except AssertionError:
                continue
        assert status == 0
    finally:
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        os.close(fd)


def test_ctrl_c_while_a_script_waits_for_input_exits_130():
    import signal
    import time

    env = dict(os.environ, PYTHONUNBUFFERED="1")
    proc = subprocess.Popen(
        [sys.executable, "-m", "asn"],
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
    )
    proc.stdin.write("1 2 + .\n")
    proc.stdin.flush()
    seen = ""
    while not seen.endswith("3 "):  # the line ran; now it waits
        seen += proc.stdout.read(1)
    time.sleep(0.5)
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=30)
    assert proc.returncode == 130
    assert seen + out == "OK 1 2 + .\n3 "
    assert err == "asn: interrupted at line 1 of standard input\n"


@pytest.mark.parametrize("original", [False, True], ids=["words", "--original"])
@pytest.mark.parametrize("value", [0, 100, -32768])
def test_the_toolbar_fits_80_columns_with_its_hint_where_there_is_room(original, value):
    from asn.shell.repl import listing_toolbar
    from asn.words.vocabulary import original_forth

    if original:
        forth = original_forth(io.StringIO())
        for name in ("NSTEPS", "C", "STD", "POS", "POS 2 +", "POS 4 +"):
            forth.interpret(f"{value} {name} !")
        text = listing_toolbar(forth)
        hint = "(FORTH-79; BYE or Ctrl-D)"
    else:
        m = Machine()
        m.nsteps, m.c, m.std, m.last_position = value, value, value, [value] * 3
        text = toolbar_text(m)
        hint = "(HELP, BYE or Ctrl-D)"
    assert len(text) <= 80
    assert text.endswith(hint) == (value != -32768)  # the hint only where it fits
    assert text.split()[:2] == ["STEP", str(value)]


@pytest.mark.parametrize("width, hinted", [(57, True), (58, False)])
def test_the_hint_is_kept_up_to_exactly_80_columns(width, hinted):
    from asn.shell.repl import fitted

    text = fitted("x" * width, "(HELP, BYE or Ctrl-D)")  # 57 + 2 + 21 = 80 columns
    assert text == ("x" * width + "  (HELP, BYE or Ctrl-D)" if hinted else "x" * width)
