"""Words where the port once differed from the original program, as tables.

Each row is (line, what it prints), the printed text taken from the 1982
listing run in gforth (tests/original/runner.py, `run_original([line])`), so
that the difference cannot come back without gforth being installed.
tests/original/test_differential.py runs the same rows through both sides.

- `U<` and `*/MOD`, FORTH-79 required words that the shim gives the
  original and the port lacked (`U< ?`); the listing itself uses neither.
"""

import io

import pytest

from asn import Machine
from asn.forth.errors import ForthError
from asn.words.vocabulary import AsnForth as Forth

FIXED_WORDS = [
    # U< compares the cells as unsigned 0..65535
    ("1 2 U< . -1 2 U< . 2 -1 U< . -1 -1 U< . 0 -32768 U< .", "1 0 1 0 1 "),
    # */MOD: 32-bit product, quotient toward zero, remainder with its sign
    ("7 3 5 */MOD . .", "4 1 "),
    ("-7 3 5 */MOD . .", "-4 -1 "),
    ("7 -3 5 */MOD . .", "-4 -1 "),
    ("-7 -3 -5 */MOD . .", "-4 1 "),
    ("300 300 7 */MOD . .", "12857 1 "),  # the product needs 32 bits
    ("30000 30000 2 */MOD . .", "29824 0 "),  # a quotient beyond 16 bits wraps
    ("-32768 -1 1 */MOD . .", "-32768 0 "),
]


def printed(line: str) -> str:
    out = io.StringIO()
    Forth(Machine(), out=out).interpret(line)
    return out.getvalue()


@pytest.mark.parametrize("line, text", FIXED_WORDS)
def test_word_prints_as_the_original(line, text):
    assert printed(line) == text


def test_star_slash_mod_by_zero_is_a_line_error():
    with pytest.raises(ForthError, match="DIVISION BY ZERO"):
        printed("1 2 0 */MOD")


def test_random_words_draw_from_the_machines_source():
    """RANDOM CHOOSE DIST GAUSS (block 303) advance the machine's RND as its own draws do."""
    from asn.core.fixedpoint import Random

    f = Forth(Machine(), out=io.StringIO())
    f.interpret("RANDOM 10 CHOOSE DIST GAUSS RND @")
    r = Random(45974)
    expected = [r.random(), r.choose(10), r.dist(), r.gauss(200)]
    assert f.stack == expected + [r.state - 65536 * (r.state > 32767)]
    assert f.stack[0] != f.stack[2]  # four draws, not one


def test_constants_of_the_listing():
    f = Forth(Machine(), out=io.StringIO())
    f.interpret("COLUMNS RANGE ALL NUM-CELLS NUM-INPUTS")
    assert f.stack == [7, 100, 0, 3, 6]
