"""The 16-bit arithmetic at its edges (blocks 302-303), as tables."""

import pytest

from asn.cells import (
    Random,
    add,
    cell,
    clamp,
    do_count,
    mul,
    star_e,
    star_slash,
    star_slash_mod,
    sub,
    ten_pow,
    ucell,
)


@pytest.mark.parametrize(
    "n, wrapped",
    [
        (0, 0),
        (32767, 32767),
        (32768, -32768),
        (-32768, -32768),
        (-32769, 32767),
        (65535, -1),
        (65536, 0),
        (36300, -29236),
        (100000, -31072),
    ],
)
def test_cell_wraps_to_signed_16_bits(n, wrapped):
    assert cell(n) == wrapped


@pytest.mark.parametrize(
    "op, a, b, result",
    [
        (add, 32767, 1, -32768),
        (add, -32768, -1, 32767),
        (sub, -32768, 1, 32767),
        (mul, 300, 300, 24464),
        (mul, 256, 256, 0),
        (mul, -1, -32768, -32768),
        (mul, 181, 181, 32761),
        (mul, 182, 182, -32412),
    ],
)
def test_add_sub_mul_wrap(op, a, b, result):
    assert op(a, b) == result


@pytest.mark.parametrize(
    "a, b, c, result",
    [
        (-684, 100, 10000, -6),  # -6.84 -> -6: toward zero, not floored (-7)
        (684, 100, 10000, 6),
        (684, -100, -10000, 6),
        (-7, 1, 2, -3),
        (7, 1, -2, -3),
        (-7, 1, -2, 3),
        (10, -100, 75, -13),
        (10, 100, 75, 13),
        (1000, 1000, 1, 16960),  # 32-bit product, quotient wrapped to 16 bits
        (30000, 30000, 30000, 30000),  # the product exceeds 16 bits, the quotient does not
        (-32768, -32768, 1, 0),
    ],
)
def test_star_slash_32_bit_product_truncating_division(a, b, c, result):
    assert star_slash(a, b, c) == result


def test_star_slash_by_zero_raises():
    with pytest.raises(ZeroDivisionError):
        star_slash(1, 2, 0)


@pytest.mark.parametrize("limit, count", [(5, 5), (1, 1), (0, 1), (-3, 1), (-32768, 1)])
def test_forth79_do_runs_at_least_once(limit, count):
    assert do_count(limit) == count


@pytest.mark.parametrize("d, power", [(1, 10), (2, 100), (4, 10000), (5, -31072), (0, 10), (16, 0)])
def test_ten_pow_wraps_and_loops_at_least_once(d, power):
    assert ten_pow(d) == power


@pytest.mark.parametrize(
    "args, result",
    [
        ((12, -100, -2, -2, -2), -12),  # d = 2: a b 100 */
        ((-12, 57, -2, 0, -2), -684),  # d = 0: a b *
        ((-684, 100, -2, -4, -2), -6),  # d = 4: a b 10000 */
        ((-100, 1, -2, 0, 0), -1),  # ACT's y -> -1
        ((3, 4, 0, 0, -1), 120),  # d = -1: a b 10 * *
        (
            (3, 4000, 0, 0, -1),
            -11072,
        ),  # b*10 = 40000 wraps to -25536, then 3* wraps  # d < 0 wraps b*10 first, then a*
        ((-2000, 57, -2, 0, -2), 17072),  # -114000 + 2 * 65536
    ],
)
def test_star_e_cases(args, result):
    assert star_e(*args) == result


def test_random_is_the_listings_lcg():
    r = Random(45974)
    values = [r.random() for _ in range(3)]
    state = 45974
    expected = []
    for _ in range(3):
        state = (state * 31421 + 6927) % 65536
        expected.append(cell(state))
    assert values == expected
    assert r.state == state


def test_random_state_is_unsigned_and_wraps():
    assert Random(-1).state == 65535
    assert Random(65536 + 5).state == 5


@pytest.mark.parametrize("n", [1, 2, 7, 100, 1000, 32767])
def test_choose_range(n):
    r = Random(0)
    draws = [r.choose(n) for _ in range(5000)]
    assert min(draws) >= 0 and max(draws) <= n - 1
    if n <= 100:
        assert set(draws) == set(range(n))


def test_choose_is_the_high_cell_of_the_unsigned_product():
    r = Random(45974)
    r.random()
    after = r.state
    assert Random(45974).choose(100) == (after * 100) >> 16
    assert Random(65535).choose(1) == 0


@pytest.mark.parametrize(
    "state, gauss", [(45974, -186), (0, -106), (1, 460), (65535, -190), (12345, 306)]
)
def test_gauss_exact_values(state, gauss):
    """GAUSS for known RND states, worked by hand from the listing's formula."""
    r = Random(state)
    draws = []
    for _ in range(8):
        r.random()
        draws.append((r.state * 100) >> 16)
    by_hand = star_slash(star_slash(sum(draws) - 400, 122, 100), 200, 100)
    assert by_hand == gauss
    assert Random(state).gauss(200) == gauss


def test_gauss_consumes_eight_randoms_and_scales_by_std():
    r = Random(45974)
    r.gauss(0)
    s = Random(45974)
    for _ in range(8):
        s.random()
    assert r.state == s.state
    assert Random(45974).gauss(0) == 0


def test_gauss_mean_is_slightly_below_zero():
    """A draw averages 49.5, not 50: the mean is about -4 * 1.22 * 2 = -9.8."""
    r = Random(1)
    draws = [r.gauss(200) for _ in range(20000)]
    mean = sum(draws) / len(draws)
    sd = (sum((d - mean) ** 2 for d in draws) / len(draws)) ** 0.5
    assert -13.0 < mean < -7.0
    assert 180 < sd < 220


def test_ucell():
    assert ucell(-19562) == 45974
    assert ucell(45974) == 45974


@pytest.mark.parametrize(
    "a, b, c, rem, quot",
    [
        (7, 1, 2, 1, 3),
        (-7, 1, 2, -1, -3),
        (7, 1, -2, 1, -3),
        (-7, 1, -2, -1, 3),
        (6, 1, 3, 0, 2),
        (-6, 1, 3, 0, -2),
        (0, 5, -3, 0, 0),
        (-684, 100, 10000, -8400, -6),  # the remainder has the product's sign
        (1000, 1000, 1, 0, 16960),  # quotient wraps, remainder is exact
        (30000, 30000, 7, 4, -10204),  # 9e8 = 7 * 128571428 + 4; 128571428 - 1962 * 65536
        (-32768, -32768, 32767, 1, -32767),  # 2**30 = 32767 * 32769 + 1; 32769 wraps
        (32767, 32767, -32768, 1, -32766),  # 32767**2 = 32768 * 32766 + 1
    ],
)
def test_star_slash_mod(a, b, c, rem, quot):
    assert star_slash_mod(a, b, c) == (rem, quot)
    assert star_slash(a, b, c) == quot


def test_star_slash_mod_by_zero_raises():
    with pytest.raises(ZeroDivisionError):
        star_slash_mod(1, 2, 0)


@pytest.mark.parametrize(
    "n, clamped",
    [(-32768, 0), (-1, 0), (0, 0), (1, 1), (99, 99), (100, 100), (101, 100), (32767, 100)],
)
def test_clamp(n, clamped):
    assert clamp(n) == clamped


@pytest.mark.parametrize("limit, index, count", [(5, 2, 3), (5, 5, 1), (2, 5, 1), (-1, -4, 3)])
def test_do_count_from_an_index(limit, index, count):
    assert do_count(limit, index) == count


@pytest.mark.parametrize(
    "args, result",
    [
        ((3, 4, 0, 0, 1), 1),  # d = 1: a b 10 */ (12 / 10)
        ((-3, 4, 0, 0, 1), -1),
        ((99, 1, 0, 0, 2), 0),  # d = 2: 99 / 100 toward zero
    ],
)
def test_star_e_divides_for_every_positive_d(args, result):
    assert star_e(*args) == result


def test_random_starts_at_appendix_a_state():
    assert Random().state == 45974


@pytest.mark.parametrize(
    "ea, eb, er, result",
    [
        (-32768, -32768, 0, 21),  # ea + eb wraps to 0: d = 0, `3 7 *`
        (32767, 1, -32768, 21),  # ea + eb wraps to -32768: d = 0
        (-32768, -32767, 2, 2),  # ea + eb wraps to 1: d = 1, `3 7 10 */`
    ],
)
def test_star_e_sums_its_exponents_as_cells(ea, eb, er, result):
    """`3 7 -32768 -32768 0 *E .` prints 21 in the listing: the exponent sum wraps."""
    from asn.cells import arrays

    assert star_e(3, 7, ea, eb, er) == result
    assert arrays.star_e([3], [7], ea, eb, er).tolist() == [result]
