"""The cells floor's tables and row forms, each against the scalar word it tabulates."""

import pytest

from asn.cells import Random, cell, star_slash, star_slash_signed, star_slash_sum
from asn.cells.tables import (
    cell_gauss_table,
    dist_table,
    gauss_by_state,
    ramp_tables,
    spread_table,
)


def test_ramp_tables_equal_sense_everywhere():
    from asn.core.encoders import ramps

    minus, plus = (t.tolist() for t in ramp_tables())
    for p in range(-32768, 32768):
        assert [minus[p & 0xFFFF], plus[p & 0xFFFF]] == ramps((p,)), p


@pytest.mark.parametrize("std", [0, 200, -200, 32767, -32768, 1, None])
def test_gauss_by_state_equals_gauss(std):
    table, after = gauss_by_state(std).tolist(), dist_table()[1].tolist()
    packed = cell_gauss_table(std).tolist()
    for state in range(0, 65536, 97):
        r = Random(state)
        want = r.gauss(100 if std is None else std)
        if std is None:  # the spread: GAUSS of STD 100 is the spread itself
            assert star_slash(table[state], 100, 100) == want, state
        else:
            assert table[state] == want, state
        assert after[state] == r.state, state
        assert (packed[state] >> 16, packed[state] & 0xFFFF) == (table[state], r.state)


def test_spread_table_draws_three_cells_in_turn():
    spread, after = spread_table()
    for state in (0, 1, 45974, 65535):
        r = Random(state)
        assert spread[:, state].tolist() == [r.gauss(100) for _ in range(3)]
        assert int(after[state]) == r.state


def test_tables_are_read_only():
    for table in (*dist_table(), gauss_by_state(200), *ramp_tables(), cell_gauss_table(200)):
        with pytest.raises(ValueError):
            table[0] = 1


ROWS = [
    ([-7, 7, 300, 0], [1, 1, 300, 5], 2),
    ([32767, -32768, -1, 1], [100, 100, 100, -100], 100),
    ([-32768, -32768], [-32768, 32767], 7),
    ([123, -456, 789], [-100, 100, 3], 10000),
    ([-1, 1, -3, 0], [1, -1, 1, -9], 2),  # products of -1: toward zero is 0, not -1
]


@pytest.mark.parametrize("a, b, d", ROWS)
def test_star_slash_sum_is_the_wrapped_sum_of_star_slash(a, b, d):
    want = cell(sum(star_slash(x, y, d) for x, y in zip(a, b, strict=True)))
    assert star_slash_sum(a, b, d) == want


@pytest.mark.parametrize("a, b, d", ROWS)
def test_star_slash_signed_is_star_slash_of_the_wrapped_products(a, b, d):
    for r in (*b, 32767, -32768, 328, -328, 1, -1):
        for c in (7, 1, -1):
            up, down = star_slash_signed(a, r, c, d)
            assert [cell(v) for v in up] == [star_slash(cell(x * r), c, d) for x in a]
            assert [cell(v) for v in down] == [star_slash(cell(-x * r), c, d) for x in a]
