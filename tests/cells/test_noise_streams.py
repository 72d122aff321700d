"""The independent noise source (asn.cells.noise): its draws, scalar and array alike.

A stream's DIST depends on its key and its count alone, and is a sum of
eight 0..99 draws, as block 303's; RND moves under it as the listing's.
"""

import numpy as np
import pytest

from asn.cells import Random, star_slash
from asn.cells.noise import (
    GAMMA,
    NOISE_SOURCES,
    Stream,
    mix64,
    stream_dist,
    stream_dists,
    stream_key,
    stream_keys,
)

# splitmix64's outputs from state 0 (Vigna's reference C, splitmix64.c)
SPLITMIX_FROM_ZERO = [0xE220A8397B1DCDAF, 0x6E789E6AA1B965F4, 0x06C45D188009454F]


def test_mix64_is_splitmix64s_finaliser():
    assert [mix64((j * GAMMA) % 2**64) for j in (1, 2, 3)] == SPLITMIX_FROM_ZERO


@pytest.mark.parametrize(
    "rnd, count",
    [(0, 0), (1, 0), (45974, 0), (45974, 1), (65535, 7), (12345, 10**6), (3, 2**40)],
)
def test_the_array_form_is_the_scalar_form(rnd, count):
    keys = stream_keys(np.array([rnd, rnd]))
    assert int(keys[0]) == stream_key(rnd)
    drawn = stream_dists(keys, np.array([count, count + 1]))
    assert drawn.tolist() == [stream_dist(stream_key(rnd), count + d) for d in (0, 1)]


def test_a_stream_is_a_sum_of_eight_draws_of_0_to_99():
    keys = np.repeat(stream_keys(np.arange(0, 65536, 655)), 1000)
    counts = np.tile(np.arange(1000), 101)
    draws = stream_dists(keys, counts)  # 101,000 DISTs, the mean's error 0.26
    assert draws.min() >= 0 and draws.max() <= 792
    assert abs(draws.mean() - 396) < 1.3  # 8 * 49.5
    assert abs(draws.std() - np.sqrt(8 * (100**2 - 1) / 12)) < 1  # 81.6


def test_the_stream_moves_rnd_as_the_listing_and_counts_its_dists():
    lcg, stream = Random(45974), Stream(45974)
    drawn = [stream.dist() for _ in range(5)]
    [lcg.dist() for _ in range(5)]
    assert stream.state == lcg.state and stream.count == 5
    assert drawn == [stream_dist(stream_key(45974), n) for n in range(5)]


def test_storing_rnd_moves_rnd_only():
    stream = Stream(7)
    stream.state = 45974
    assert stream.dist() == stream_dist(stream_key(7), 0)


def test_gauss_draws_on_the_streams_dist():
    stream = Stream(1)
    spread = star_slash(stream_dist(stream_key(1), 0) - 400, 122, 100)
    assert Stream(1).gauss(100) == star_slash(spread, 100, 100)
    assert stream.gauss(100) == Stream(1).gauss(100)


def test_neighbouring_states_share_no_noise():
    """The listing's state s and the state 8 RANDOMs later draw the same DIST
    one DIST apart; their streams do not."""
    start = 45974
    later = Random(start)
    later.dist()
    a, b = Stream(start), Stream(later.state)
    a.dist()
    lcg_a, lcg_b = Random(start), Random(later.state)
    lcg_a.dist()
    assert lcg_a.dist() == lcg_b.dist()
    ours = np.array([[a.dist(), b.dist()] for _ in range(2000)])
    assert abs(np.corrcoef(ours.T)[0, 1]) < 0.1


def test_the_table_names_both_sources():
    assert NOISE_SOURCES == {"lcg": Random, "independent": Stream}


def test_a_stream_starts_from_appendix_as_rnd_by_default():
    assert Stream().state == Random().state == 45974
    assert Stream().key == stream_key(45974)
