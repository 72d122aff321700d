"""The shell as a user meets it: compile mode, FORGET, Ctrl-C, the log, one-line errors.

Transcripts are (input lines, what piped `asn` prints). Ctrl-C is a real
SIGINT sent to a real `asn`: piped, given a file, and at the REPL on a pty.
"""

import io
import os
import re
import signal
import subprocess
import sys
import time

import pytest

from asn import Machine
from asn.core.plant import CartesianManipulator, PlantError
from asn.shell.repl import Output, run_lines
from asn.words.vocabulary import AsnForth
from support.pty import PROMPT_LEFT, exit_status, pty_expect

DOUBLING = [": A0 1 DROP ;"] + [f": A{k} A{k - 1} A{k - 1} ;" for k in range(1, 28)]


def transcript(lines, machine=None):
    buffer = io.StringIO()
    out = Output(buffer)
    run_lines(AsnForth(machine or Machine(), out=out), lines, out)
    return buffer.getvalue()


# == compile mode and FORGET, as transcripts ========================================
TRANSCRIPTS = [
    # a definition over lines: the prompt says COMPILED until `;`
    (
        [": HALF", "2 /", ";", "10 HALF ."],
        "OK : HALF\nCOMPILED 2 /\nCOMPILED ;\nOK 10 HALF .\n5 OK \n",
    ),
    ([": HALF 2 /", "; 9 HALF ."], "OK : HALF 2 /\nCOMPILED ; 9 HALF .\n4 OK \n"),
    # an error inside a definition drops it and leaves compile mode
    ([": BAD", "FROB ;", "1 ."], "OK : BAD\nCOMPILED FROB ;\nFROB ?\nOK 1 .\n1 OK \n"),
    # redefinition: FORTH-79's warning, the new word wins
    (
        [": HALF 2 / ;", ": HALF 3 / ;", "9 HALF ."],
        "OK : HALF 2 / ;\nOK : HALF 3 / ;\nHALF ISN'T UNIQUE\nOK 9 HALF .\n3 OK \n",
    ),
    # FORGET takes the newest back, and everything after it
    (
        [": HALF 2 / ;", ": HALF 3 / ;", ": T 1 ;", "FORGET HALF", "12 HALF .", "T"],
        "OK : HALF 2 / ;\nOK : HALF 3 / ;\nHALF ISN'T UNIQUE\nOK : T 1 ;\nOK FORGET HALF\n"
        "OK 12 HALF .\n6 OK T\nT ?\nOK \n",
    ),
    (
        ["FORGET STEPS", "FORGET FROB"],
        "OK FORGET STEPS\nFORGET STEPS: IN THE PROTECTED DICTIONARY\nOK FORGET FROB\nFROB ?\nOK \n",
    ),
    # an ASN word redefined, then forgotten: the listing's word is back
    (
        [': SHOW-PRMS ." MINE" ;', "SHOW-PRMS", "FORGET SHOW-PRMS", "SHOW-PRMS"],
        'OK : SHOW-PRMS ." MINE" ;\nSHOW-PRMS ISN\'T UNIQUE\nOK SHOW-PRMS\nMINE'
        "OK FORGET SHOW-PRMS\nOK SHOW-PRMS\nC= 100 STD= 200 \nOK \n",
    ),
    # left open at the end of the input
    ([": HALF 2 /"], "OK : HALF 2 /\nCOMPILED \nHALF : UNTERMINATED DEFINITION\n"),
]


@pytest.mark.parametrize("lines, expected", TRANSCRIPTS)
def test_transcript(lines, expected):
    assert transcript(lines) == expected


# == every error of the shell's words is one line ====================================
class FailingArm(CartesianManipulator):
    """A driver whose act fails on its third call."""

    calls = 0

    def act(self, y):
        self.calls += 1
        if self.calls == 3:
            raise PlantError("arm not responding\nsecond line")
        super().act(y)


def _error_line(lines, machine=None):
    text = transcript(lines, machine)
    return [line for line in text.splitlines() if not line.startswith("OK")]


ERRORS = [
    (["SAVE /tmp"], "SAVE /tmp: is a directory, not a file"),
    (["SAVE /nonexistent/x"], "SAVE /nonexistent/x.json: No such file or directory"),
    (["RESTORE /nonexistent/x"], "RESTORE /nonexistent/x.json: No such file or directory"),
    (["RESTORE /tmp"], "RESTORE /tmp: is a directory, not a file"),
    (["SAVE"], "SAVE NEEDS A NAME"),
    (["RESTORE"], "RESTORE NEEDS A NAME"),
    (["-1 @X"], "INDEX -1 OUT OF RANGE 0..5"),
    (["6 @X"], "INDEX 6 OUT OF RANGE 0..5"),
    (["3 @Y"], "INDEX 3 OUT OF RANGE 0..2"),
    (["1 -1 !S"], "INDEX -1 OUT OF RANGE 0..2"),
    (["0 6 @W"], "INDEX 6 OUT OF RANGE 0..5"),
    (["3 @POS"], "INDEX 3 OUT OF RANGE 0..2"),
    (["3 CELLNC"], "INDEX 3 OUT OF RANGE 0..2"),
    (["1 2 !GOAL"], "!GOAL STACK EMPTY"),
    (["INCLUDE /no/such.fs"], "INCLUDE /no/such.fs: No such file or directory"),
]


@pytest.mark.parametrize("lines, message", ERRORS)
def test_one_line_errors(lines, message):
    assert _error_line(lines) == [message]


def test_save_writes_no_temporary_name_and_refuses_a_directory(tmp_path):
    assert _error_line([f"SAVE {tmp_path}"]) == [f"SAVE {tmp_path}: is a directory, not a file"]
    (tmp_path / "d.json").mkdir()
    assert _error_line([f"SAVE {tmp_path}/d"]) == [
        f"SAVE {tmp_path}/d.json: is a directory, not a file"
    ]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["d.json"]


@pytest.mark.parametrize(
    "content, reason",
    [
        (b"{not json", "not a JSON machine file"),
        (b"[]", "the file does not hold a JSON object"),
        (b"\xff\xfe", "not a JSON machine file"),
        (b" " * ((1 << 20) + 1), "too large to be a saved machine"),
    ],
    ids=["bad-json", "no-object", "not-utf8", "too-large"],
)
def test_restore_of_a_bad_file_is_one_line_naming_it(tmp_path, content, reason):
    path = tmp_path / "bad.json"
    path.write_bytes(content)
    assert _error_line([f"RESTORE {path}", "NSTEPS ?"]) == [f"RESTORE {path}: {reason}", "0 OK "]


def test_a_plant_error_is_one_line_and_the_shell_goes_on():
    lines = _error_line(
        ["SHORT 10 10 10 MOVE-TO INIT", "5 STEPS", "NSTEPS ?"], Machine(plant=FailingArm())
    )
    assert "STEPS PLANT ERROR: arm not responding" in lines
    assert lines[-1] in ("2 OK ", "3 OK ")  # the machine decides where it stops


# == the command line ====================================================================
def asn(*args, stdin="", env=None):
    return subprocess.run(
        [sys.executable, "-m", "asn", *args],
        input=stdin,
        capture_output=True,
        text=True,
        timeout=120,
        env=env,
    )


@pytest.mark.parametrize(
    "args, message",
    [
        (["--rnd", "70000"], "asn: argument --rnd: 70000 is not an RND state 0..65535"),
        (["--rnd", "-1"], "asn: argument --rnd: -1 is not an RND state 0..65535"),
        (["--rnd", "x"], "asn: argument --rnd: not an integer: 'x'"),
    ],
)
def test_bad_arguments_are_one_line(args, message):
    result = asn(*args)
    assert result.returncode == 2 and result.stdout == ""
    assert result.stderr == f"{message} (see asn --help)\n"


def test_rnd_at_both_ends_is_accepted():
    for rnd in ("0", "65535"):
        assert (
            asn("--rnd", rnd, stdin="RND ?\n").stdout
            == f"OK RND ?\n{int(rnd) - 65536 * (rnd == '65535')} OK \n"
        )


def test_version():
    result = asn("--version")
    assert result.returncode == 0 and result.stdout.startswith("asn ")


def test_log_records_the_session_atomically_at_exit(tmp_path):
    log = tmp_path / "session.log"
    result = asn("--log", str(log), stdin="1 2 + .\n: H\n2 / ;\n")
    assert result.returncode == 0
    assert log.read_text() == result.stdout == ("OK 1 2 + .\n3 OK : H\nCOMPILED 2 / ;\nOK \n")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["session.log"]


@pytest.mark.parametrize(
    "target, reason", [("{tmp}", "it is a directory"), ("{tmp}/no/x.log", "no folder {tmp}/no")]
)
def test_log_to_an_impossible_place_is_refused_before_the_session(tmp_path, target, reason):
    target, reason = target.format(tmp=tmp_path), reason.format(tmp=tmp_path)
    result = asn("--log", target, stdin="1 .\n")
    assert result.returncode == 2 and result.stdout == ""
    assert result.stderr == f"asn: cannot write the log {target}: {reason}\n"


def test_include_from_the_shell(tmp_path):
    lib = tmp_path / "lib.fs"
    lib.write_text(": TRAIN 10 STEPS ;\nVERY-SHORT\n")
    out = asn(stdin=f"INCLUDE {lib}\n10 10 10 MOVE-TO INIT TRAIN NSTEPS ?\n").stdout
    assert out.endswith("10 OK \n")


# == Ctrl-C: a real SIGINT ================================================================
def _start(args, stdin):
    return subprocess.Popen(
        [sys.executable, "-m", "asn", *args],
        stdin=stdin,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )


def _wait_for(proc, text, timeout=60):
    """Read stdout until `text` appears; return what was read."""
    seen = ""
    deadline = time.monotonic() + timeout
    while text not in seen:
        assert time.monotonic() < deadline, seen
        char = proc.stdout.read(1)
        assert char, seen
        seen += char
    return seen


SCRIPT = DOUBLING + ["A27", "1 2 + .", "30000 STEPS"]


@pytest.mark.parametrize("mode", ["file", "piped"])
def test_ctrl_c_stops_a_script_and_exits_130(tmp_path, mode):
    if mode == "file":
        path = tmp_path / "script.fs"
        path.write_text("\n".join(SCRIPT) + "\n")
        proc = _start([str(path)], subprocess.DEVNULL)
        where = str(path)
    else:
        proc = _start([], subprocess.PIPE)
        proc.stdin.write("\n".join(SCRIPT) + "\n")
        proc.stdin.flush()
        where = "standard input"
    seen = _wait_for(proc, "OK A27\n")
    time.sleep(0.3)
    start = time.monotonic()
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=30)
    assert time.monotonic() - start < 5
    assert proc.returncode == 130
    assert (seen + out).endswith("OK A27\nINTERRUPTED\n")
    assert err == f"asn: interrupted at line {len(DOUBLING) + 1} of {where}\n"


def test_ctrl_c_at_the_repl_stops_the_word_and_not_the_next_line():
    import pty

    pid, fd = pty.fork()
    if pid == 0:  # the child: asn on a terminal
        os.environ["ASN_HISTORY"] = os.devnull
        os.execv(sys.executable, [sys.executable, "-m", "asn"])
    try:
        pty_expect(fd, "OK")
        for line in DOUBLING:
            os.write(fd, (line + "\r").encode())
        os.write(fd, b"333 3 * .\r")
        pty_expect(fd, "999")
        os.write(fd, b"A27\r")
        pty_expect(fd, PROMPT_LEFT)
        time.sleep(0.2)
        # A Ctrl-C typed before the line has left the prompt only clears the
        # prompt: send it again until one reaches the running word, which must
        # then stop within the window.
        _pty_keys_until(fd, b"\x03", "INTERRUPTED", window=5)
        os.write(fd, b"6 7 * .\r")
        pty_expect(fd, "42 ")
        os.write(fd, b"BYE\r")
        assert exit_status(pid) == 0
    finally:
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        os.close(fd)


def _pty_keys_until(fd, keys, text, *, window, tries=10):
    """Send `keys` until `text` shows within `window` seconds of a sending."""
    for _ in range(tries):
        os.write(fd, keys)
        try:
            return pty_expect(fd, text, timeout=window)
        except AssertionError:
            continue
    raise AssertionError(f"{text!r} never followed {keys!r}")


def test_the_readme_compile_mode_example_is_what_asn_prints():
    from pathlib import Path

    readme = (Path(__file__).resolve().parents[2] / "docs" / "SHELL.md").read_text()
    block = next(b.split("\n```")[0] for b in readme.split("```\n") if b.startswith("OK : HALF"))
    prompted = (re.search(r"(?:^|\s)(?:OK|COMPILED) (.+)$", line) for line in block.splitlines())
    typed = [match.group(1) for match in prompted if match]
    shown = transcript(typed)
    assert [line.rstrip() for line in shown.splitlines()] == block.splitlines()
