"""The one progress bar: drawn on a terminal only, reading nothing from stdin."""

import io
import re
import subprocess
import sys
import time

import pytest

from asn.progress import Progress, count_text, formatters

CHILD = """
import io, time
from asn.progress import Progress

class Terminal(io.StringIO):
    def isatty(self):
        return True

tty = Terminal()
with Progress("census", stream=tty, delay=0.0) as bar:
    bar(5, 10)
    time.sleep(0.3)
    bar(10, 10)
    time.sleep(0.3)
    assert bar.shown
assert not bar.shown
text = tty.getvalue()
print("drawn" if "census   50.0%" in text and "5/10" in text else "not drawn")
print("asked for the cursor" if "\\x1b[6n" in text else "asked nothing")
"""


def test_a_bar_on_a_terminal_with_stdin_a_file():
    """`asn census < /dev/null` on a terminal: a bar, no traceback, no terminal query."""
    done = subprocess.run(
        [sys.executable, "-c", CHILD],
        stdin=subprocess.DEVNULL,
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert done.stderr == ""
    assert done.stdout.split("\n")[:2] == ["drawn", "asked nothing"]


def test_nothing_off_a_terminal_or_before_the_delay():
    pipe = io.StringIO()
    with Progress("census", stream=pipe, delay=0.0) as bar:
        bar(1, 2)
        bar(2, 2)
    assert pipe.getvalue() == "" and not bar.shown

    class Terminal(io.StringIO):
        def isatty(self):
            return True

    slow = Terminal()
    with Progress("census", stream=slow, delay=60.0) as bar:
        bar(5, 10)
        bar(10, 10)
    assert slow.getvalue() == "" and not bar.shown


INTERRUPTED = """
import io, sys, time
from asn.progress import Progress

class Terminal(io.StringIO):
    def isatty(self):
        return True

tty = Terminal()
try:
    with Progress("STEPS", stream=tty, delay=0.0, unit="steps") as bar:
        bar(6149, 20000)
        time.sleep(0.4)
        raise KeyboardInterrupt
except KeyboardInterrupt:
    pass
sys.stdout.write(tty.getvalue())
"""

TOKEN = re.compile(r"\x1b\[[0-9;?]*[A-Za-z]|[^\x1b]")  # an escape sequence, or a character


def _child(code):
    """The child's stdout as written: bytes decoded, so that "\\r" stays "\\r"."""
    done = subprocess.run(
        [sys.executable, "-c", code], stdin=subprocess.DEVNULL, capture_output=True, timeout=60
    )
    assert done.stderr == b""
    return done.stdout.decode()


def test_the_bars_line_is_erased_after_ctrl_c():
    """`^CSTEPS 30.7% [...] 6149/20000 eta [00:0]` is not left on the terminal."""
    text = _child(INTERRUPTED)
    assert "6,149/20,000 steps" in text  # the bar was drawn, with its unit and separators
    tokens = TOKEN.findall(text)
    last = max(i for i, token in enumerate(tokens) if token.strip() and len(token) == 1)
    after = tokens[last + 1 :]
    assert "\x1b[J" in after  # the line erased after the last character drawn
    assert "\n" not in after  # on the bar's own line: the cursor never left it


@pytest.mark.parametrize(
    "done, total, unit, text",
    [
        (6149, 20000, "", "6,149/20,000"),
        (20480000, 25600000, "machine-steps", "20,480,000/25,600,000 machine-steps"),
        (0, 7, "states", "0/7 states"),
        (999, 1000, "steps", "999/1,000 steps"),
        (5, None, "", "5/?"),
    ],
)
def test_the_count_in_its_unit_with_separators(done, total, unit, text):
    assert count_text(done, total, unit) == text


def test_the_count_column_is_as_wide_as_the_widest_count():
    class Counter:
        total = 20000

    class Bar:
        counters = [Counter()]

    count = next(f for f in formatters("steps") if type(f).__name__ == "Count")
    assert count.get_width(Bar()) == len("20,000/20,000 steps")


class Terminal(io.StringIO):
    def isatty(self):
        return True


def test_no_bar_opens_for_a_job_already_done():
    tty = Terminal()
    with Progress("census", stream=tty, delay=0.0) as bar:
        bar(10, 10)
        assert not bar.shown
        bar(12, 10)  # past its total: done too
        assert not bar.shown
    assert tty.getvalue() == ""


def test_the_count_never_passes_the_total():
    with Progress("census", stream=Terminal(), delay=0.0, unit="states") as bar:
        bar(3, 10)
        bar(14, 10)
        assert (bar._counter.items_completed, bar._counter.total) == (10, 10)


def test_the_eta_is_the_rate_measured_since_the_job_began():
    """A bar that appears at 12.5% after 2 s of work has 7 x 2 s to go, not 00:00."""
    bar = Progress("experiment arithmetic", stream=Terminal(), delay=1.0, unit="states")
    bar.started -= 2.0  # the job began 2 s ago
    with bar:
        bar(2048, 16384)
        before = time.monotonic() - bar.started
        left = bar._counter.time_left.total_seconds()
        after = time.monotonic() - bar.started
    assert 7 * before - 0.01 <= left <= 7 * after + 0.01


STOPPED = """
import io, os, signal, sys, time
from asn.progress import Progress

class Terminal(io.StringIO):
    def isatty(self):
        return True

tty = Terminal()
try:
    with Progress("census", stream=tty, delay=0.0) as bar:
        bar(5, 10)
        time.sleep(0.5)
        try:
            os.kill(os.getpid(), signal.SIGINT)
            time.sleep(5)
        except KeyboardInterrupt:
            drawn, shown = len(tty.getvalue()), bar.shown
            time.sleep(1.0)  # the job winding down: its bar must not redraw
            redrawn = len(tty.getvalue()) > drawn
            print("shown" if shown else "gone", "redrawn" if redrawn else "still")
            raise
except KeyboardInterrupt:
    print("interrupted")
print("handler kept" if signal.getsignal(signal.SIGINT) is signal.default_int_handler else "lost")
"""


def test_ctrl_c_takes_the_bar_away_at_once_and_it_draws_no_more():
    done = subprocess.run(
        [sys.executable, "-c", STOPPED],
        stdin=subprocess.DEVNULL,
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert done.stderr == ""
    assert done.stdout == "gone still\ninterrupted\nhandler kept\n"


DEFAULT = """
import io, os, signal, time
from asn.progress import Progress

class Terminal(io.StringIO):
    def isatty(self):
        return True

signal.signal(signal.SIGINT, signal.SIG_DFL)
try:
    with Progress("census", stream=Terminal(), delay=0.0) as bar:
        bar(5, 10)
        os.kill(os.getpid(), signal.SIGINT)
        time.sleep(5)
except KeyboardInterrupt:
    print("interrupted", "gone" if not bar.shown else "shown")
print("default" if signal.getsignal(signal.SIGINT) is signal.SIG_DFL else "changed")
"""


def test_ctrl_c_with_no_python_handler_still_interrupts_and_restores_it():
    done = subprocess.run(
        [sys.executable, "-c", DEFAULT],
        stdin=subprocess.DEVNULL,
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert (done.stdout, done.stderr) == ("interrupted gone\ndefault\n", "")


def test_a_bar_drawn_from_another_thread_leaves_ctrl_c_to_the_main_thread():
    import signal
    import threading

    seen = []

    def job():
        with Progress("census", stream=Terminal(), delay=0.0) as bar:
            bar(5, 10)
            seen.append(bar.shown)
        seen.append(bar.shown)

    before = signal.getsignal(signal.SIGINT)
    worker = threading.Thread(target=job)
    worker.start()
    worker.join(timeout=30)
    assert seen == [True, False]
    assert signal.getsignal(signal.SIGINT) is before


def test_a_total_that_grows_is_followed():
    with Progress("report", stream=Terminal(), delay=0.0) as bar:
        bar(3, 10)
        bar(5, 20)
        assert (bar._counter.items_completed, bar._counter.total) == (5, 20)
