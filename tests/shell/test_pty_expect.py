"""The terminal tests' reader (tests/support/pty.py), on a pty pair: a text,
then a text after it, across reads; it answers the cursor request, and fails
in its time when what it waits for never shows."""

import os
import pty
import tty

import pytest

from support.pty import PROMPT_LEFT, PROMPT_READS, pty_expect

CASES = [
    # what the child wrote (a write each), the text, the one after it, seen whole
    ([b"OK"], "OK", None, True),
    ([b"42\x1b[6n"], "42", PROMPT_READS, True),  # right after the text
    ([b"42 \r\n", b"\x1b[?2004h\x1b[6n"], "42", PROMPT_READS, True),  # a later read
    ([b"\x1b[?2004l3 \r\n"], PROMPT_LEFT, None, True),
    ([b"\x1b[6n42 "], "42", PROMPT_READS, False),  # only before the text
    ([b"4"], "42", None, False),
    ([b"x4", b"2y"], "42", None, True),  # the text across reads
    ([b"42 42"], "42", " 4", True),  # after the first of two
]


@pytest.mark.parametrize("writes, text, then, found", CASES)
def test_pty_expect(writes, text, then, found):
    parent, child = pty.openpty()
    tty.setraw(child)  # no echo, no lines: the answer reads back as sent
    try:
        for data in writes:
            os.write(child, data)
        if not found:
            with pytest.raises(AssertionError):
                pty_expect(parent, text, timeout=0.2, then=then)
            return
        seen = pty_expect(parent, text, timeout=5, then=then)
        assert text.encode() in seen and seen.startswith(writes[0])
        if PROMPT_READS.encode() in seen:  # the cursor request is answered
            assert os.read(child, 100) == b"\x1b[1;1R"
    finally:
        os.close(parent)
        os.close(child)
