"""The ASN's variables are bound cells: two bytes of memory, as the system's are.

C STEPSIZE ... live in the machine; `C@ C! CMOVE FILL` reach their bytes
through the getter and setter, low byte first (tests/forth/test_bound_cells.py
holds the same for FORTH's own bound cells).
"""

import io

import pytest

from asn.words.vocabulary import AsnForth


@pytest.mark.parametrize(
    "session, printed",
    [
        ("C ? 5 C C! C ?", "100 5 "),
        ("STEPSIZE C@ . 3 STEPSIZE 1+ C! STEPSIZE ?", "1 769 "),
        ("C PAD 2 CMOVE PAD ?", "100 "),
        ("C 1 0 FILL C ?", "0 "),
    ],
)
def test_the_asn_variables_bytes(session, printed):
    f = AsnForth(out=io.StringIO())
    f.interpret(session)
    assert f.out.getvalue() == printed
