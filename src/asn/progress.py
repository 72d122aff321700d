"""Progress on a terminal, silence elsewhere: the one bar of the project.

STEPS in the shell, the census, sweeps and plots all report progress through
:class:`Progress`. It draws with prompt_toolkit's ``ProgressBar``: the shell
already depends on prompt_toolkit, which keeps the terminal handling (width,
redraw, clearing the bar when it ends) in a well-kept library instead of
hand-drawn escape codes, and adds no dependency. Nothing is drawn unless the
stream is a terminal, and nothing before the job has run for ``delay``
seconds (one by default), so short jobs and piped output stay clean: the
README's ``20000 STEPS`` ends in under a second and shows none, while
``asn census --count 4096`` (about two seconds on one core) shows, on stderr,

    census   40.0% [=====>        ] 4,096,000/10,240,000 machine-steps  eta [00:00]

The count is in the unit the command speaks (`unit`), with thousands
separators. The bar's line is erased when the bar ends, finished or stopped
(Ctrl-C raises KeyboardInterrupt through the ``with`` block), so no
half-drawn line is left behind.

>>> import io
>>> with Progress("census", stream=io.StringIO()) as p:
...     p(5, 10); p(10, 10)
>>> p.shown
False
"""

from __future__ import annotations

import contextlib
import datetime
import signal
import sys
import time
from collections.abc import Iterator
from typing import Any, TextIO


class Progress:
    """Call with (done, total) as a job goes; :meth:`close` (or leaving the
    ``with`` block) takes the bar away."""

    def __init__(
        self, label: str, stream: TextIO | None = None, delay: float = 1.0, unit: str = ""
    ):
        self.label = label
        self.unit = unit
        self.stream = stream if stream is not None else sys.stderr
        self.delay = delay
        self.started = time.monotonic()
        self.enabled = isatty(self.stream)
        self._bar: Any = None
        self._stack = contextlib.ExitStack()
        self._counter: Any = None

    @property
    def shown(self) -> bool:
        """Whether a bar is on the terminal now."""
        return self._bar is not None

    def __call__(self, done: int, total: int) -> None:
        if not self.enabled or total <= 0:
            return
        if self._bar is None:
            if done >= total or time.monotonic() - self.started < self.delay:
                return
            self._open(total)
        bar, counter = self._bar, self._counter  # a Ctrl-C may close the bar meanwhile
        if bar is None:
            return
        counter.total = total
        counter.items_completed = min(done, total)
        bar.invalidate()

    def _open(self, total: int) -> None:
        from prompt_toolkit.input import create_pipe_input
        from prompt_toolkit.output import create_output
        from prompt_toolkit.shortcuts import ProgressBar

        # An input of its own that never speaks: the bar reads no keys from
        # stdin, which may be a file (`asn census < /dev/null`) or the shell's;
        # and no cursor-position request, whose answer no one would read.
        output = create_output(stdout=self.stream)
        output.enable_cpr = False  # type: ignore[attr-defined]
        self._stack = contextlib.ExitStack()
        quiet = self._stack.enter_context(create_pipe_input())
        bar = ProgressBar(output=output, input=quiet, formatters=formatters(self.unit))
        self._stack.enter_context(bar)
        bar.app.erase_when_done = True  # finished or interrupted, no line is left
        self._bar = bar
        self._counter = bar(label=self.label + " ", total=total)
        # The ETA from the rate measured since the job began, not since the bar
        # appeared (a bar opening at 12.5% would otherwise say 00:00 left).
        ran = datetime.timedelta(seconds=time.monotonic() - self.started)
        self._counter.start_time = datetime.datetime.now() - ran
        self._stack.enter_context(_closed_on_sigint(self))

    def close(self) -> None:
        """Take the bar off the terminal (safe to call twice)."""
        stack, self._stack = self._stack, contextlib.ExitStack()
        self._bar, self._counter = None, None
        stack.close()

    def __enter__(self) -> Progress:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


@contextlib.contextmanager
def _closed_on_sigint(progress: Progress) -> Iterator[None]:
    """While the bar is up, Ctrl-C takes it away at once, then interrupts as
    before: no redraw after `^C` while the job winds down."""

    def interrupted(signum: int, frame: Any) -> None:
        if previous is signal.SIG_IGN:
            return
        progress.close()
        if callable(previous):
            previous(signum, frame)
        else:
            raise KeyboardInterrupt

    try:
        previous = signal.signal(signal.SIGINT, interrupted)
    except ValueError:  # not the main thread: Ctrl-C is the main thread's
        yield
        return
    try:
        yield
    finally:
        if signal.getsignal(signal.SIGINT) is interrupted:
            signal.signal(signal.SIGINT, previous)


def formatters(unit: str) -> list:
    """prompt_toolkit's default bar, its count as "6,149/20,000 unit"."""
    from prompt_toolkit.shortcuts.progress_bar import formatters as f

    class Count(f.Formatter):
        def format(self, progress_bar, progress, width):
            return count_text(progress.items_completed, progress.total, unit)

        def get_width(self, progress_bar):
            widths = [len(count_text(c.total, c.total, unit)) for c in progress_bar.counters]
            return max(widths, default=0)

    default = f.create_default_formatters()
    return [Count() if isinstance(item, f.Progress) else item for item in default]


def count_text(done: int, total: int | None, unit: str = "") -> str:
    """A bar's count: "6,149/20,000 machine-steps".

    >>> count_text(20480000, 25600000, "machine-steps")
    '20,480,000/25,600,000 machine-steps'
    >>> count_text(3, None)
    '3/?'
    """
    text = f"{done:,}/{total:,}" if total is not None else f"{done:,}/?"
    return f"{text} {unit}" if unit else text


def isatty(stream: object) -> bool:
    """Whether `stream` is a terminal (False for anything without isatty)."""
    try:
        return bool(stream.isatty())  # type: ignore[attr-defined]
    except (AttributeError, ValueError):
        return False
