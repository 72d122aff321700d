"""NOISE at the OK prompt: a stream per run for the float machine, refused in fixed point."""

import io

import pytest

from asn.forth.errors import ForthError
from asn.words.vocabulary import AsnForth


def shell(line: str) -> AsnForth:
    f = AsnForth(out=io.StringIO())
    f.interpret(line)
    return f


def test_independent_noise_seeds_a_stream_from_rnd():
    f = shell("FLOAT ARITHMETIC ! 1234 RND ! INDEPENDENT NOISE !")
    m = f.machine
    assert m.config.noise == "independent" and m.rnd == 1234
    assert type(m.random).__name__ == "Stream" and m.random.count == 0


@pytest.mark.parametrize(
    "line, refused",
    [
        ("INDEPENDENT NOISE !", "NOISE 1 REFUSED: noise 'independent' needs arithmetic 'float'"),
        (
            "FLOAT ARITHMETIC ! INDEPENDENT NOISE ! FIXED ARITHMETIC !",
            "ARITHMETIC 0 REFUSED: noise 'independent' needs arithmetic 'float'",
        ),
    ],
)
def test_a_stream_in_fixed_point_is_refused_in_one_line(line, refused):
    with pytest.raises(ForthError) as told:
        shell(line)
    assert str(told.value) == refused
