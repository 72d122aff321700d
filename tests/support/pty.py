"""Driving a child process on a pseudo-terminal: its output, its exit status."""

import os
import time

PROMPT_READS = "\x1b[6n"
"""What prompt_toolkit writes once its prompt reads the terminal raw (it asks
where the cursor is): keys typed after it reach the prompt."""

PROMPT_LEFT = "\x1b[?2004l"
"""What prompt_toolkit writes as its prompt gives up a line (bracketed paste
off): the line runs next, and the terminal is cooked again."""


def exit_status(pid, timeout=30):
    """The child's exit status; fails (never hangs) if it has not exited."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        done, status = os.waitpid(pid, os.WNOHANG)
        if done:
            return os.waitstatus_to_exitcode(status)  # -N for a child killed by signal N
        time.sleep(0.05)
    raise AssertionError("the shell did not exit")


def pty_expect(fd, text, timeout=30, *, then=None):
    """Read until `text` shows (and then `then`, after it, where given): what was read."""
    import select

    seen = b""
    deadline = time.monotonic() + timeout
    while not _shown(seen, text, then):
        remaining = deadline - time.monotonic()
        assert remaining > 0, seen[-500:]
        ready, _, _ = select.select([fd], [], [], remaining)
        if ready:
            chunk = os.read(fd, 4096)
            assert chunk, seen[-500:]
            seen += chunk
            if b"\x1b[6n" in chunk:  # prompt_toolkit asks where the cursor is
                os.write(fd, b"\x1b[1;1R")
    return seen


def _shown(seen: bytes, text: str, then: str | None) -> bool:
    at = seen.find(text.encode())
    return at >= 0 and (then is None or then.encode() in seen[at + len(text) :])
