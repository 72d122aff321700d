"""The line runner (asn.words.lines) as transcripts: what a script prints and
the errors it counts, which --strict turns into the exit status."""

import io
import subprocess
import sys

import pytest

from asn.forth.interpreter import Forth
from asn.words.lines import Output, run_line, run_lines


def session():
    stream = io.StringIO()
    out = Output(stream)
    return Forth(out=out), out, stream


@pytest.mark.parametrize(
    "lines, errors, transcript",
    [
        # an error after output on the line starts a line of its own
        (["1 2 . . FOO"], 1, "OK 1 2 . . FOO\n2 1 \nFOO ?\nOK \n"),
        (["FOO"], 1, "OK FOO\nFOO ?\nOK \n"),
        # BYE after a failed line: the failure still counts
        (["FOO", "BYE", "1 ."], 1, "OK FOO\nFOO ?\nOK BYE\n"),
        (["1 .", "BYE"], 0, "OK 1 .\n1 OK BYE\n"),
        # a definition left open at the end of the input is an error
        ([": X 1"], 1, "OK : X 1\nCOMPILED \nX : UNTERMINATED DEFINITION\n"),
        (["FOO", ": X 1"], 2, "OK FOO\nFOO ?\nOK : X 1\nCOMPILED \nX : UNTERMINATED DEFINITION\n"),
        ([": X 1 ;", "X ."], 0, "OK : X 1 ;\nOK X .\n1 OK \n"),
    ],
)
def test_a_scripts_transcript_and_its_errors(lines, errors, transcript):
    forth, out, stream = session()
    assert run_lines(forth, lines, out) == errors
    assert stream.getvalue() == transcript


def test_an_internal_error_is_one_line_and_resets_the_interpreter():
    forth, out, stream = session()

    def broken(f):
        raise RuntimeError("a bug")

    forth.define("BROKEN", broken, immediate=True)  # runs while compiling too
    assert run_line(forth, "1 2 3 4 . : HALF 5 BROKEN", out) is False
    assert stream.getvalue() == "4 \nINTERNAL ERROR RuntimeError: a bug\n"
    assert (forth.stack, forth.compiling, forth.state) == ([], None, 0)
    assert run_line(forth, "7 .", out) and stream.getvalue().endswith("\n7 ")


@pytest.mark.parametrize(
    "script, status",
    [("FOO\nBYE\n", 1), ("1 .\nBYE\n", 0), (": X 1\n", 1), ("1 .\n", 0)],
)
def test_strict_exit_status(script, status):
    done = subprocess.run(
        [sys.executable, "-m", "asn", "--strict"],
        input=script,
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert done.returncode == status
