"""States evenly along RND's cycle (31421 s + 6927 mod 2^16, from 45974)."""

import numpy as np
import pytest

from asn.census.states import cycle_position, cycle_states, spread_states
from asn.core.fixedpoint import N_STATES, Random


def _draws(count: int) -> list[int]:
    """The listing's RANDOM `count` times from 45974: the states after each."""
    r = Random(45974)
    out = []
    for _ in range(count):
        r.random()
        out.append(r.state)
    return out


def test_the_position_counts_the_listing_s_draws_from_45974():
    states = [45974] + _draws(1000)
    assert cycle_position(states).tolist() == list(range(1001))
    assert cycle_position([_draws(N_STATES)[-1]]).tolist() == [0]  # the cycle closes
    assert sorted(cycle_position(np.arange(N_STATES)).tolist()) == list(range(N_STATES))


@pytest.mark.parametrize("count", [1, 2, 3, 7, 100, 136, 1000, 16384, 65536])
def test_cycle_states_are_evenly_apart_on_the_cycle_with_45974(count):
    states = cycle_states(count)
    assert len(states) == count and 45974 in states.tolist()
    assert states.tolist() == sorted(states.tolist())
    gaps = np.diff(np.sort(cycle_position(states)), append=N_STATES)
    assert set(gaps.tolist()) <= {N_STATES // count, -(-N_STATES // count)}


def test_every_step_of_draws_by_hand():
    after = [45974] + _draws(N_STATES // 3 * 2 + 1)
    assert cycle_states(3).tolist() == sorted([after[0], after[21845], after[43690]])


def test_at_a_power_of_two_the_cycle_and_the_values_give_the_same_states():
    # the generator keeps s mod 2^k on a cycle of 2^k, so every 2^k-th draw
    # is one residue class mod 2^k: the states spread evenly in value
    for count in (4, 256, 16384):
        assert cycle_states(count).tolist() == spread_states(count).tolist()

    # other counts spread in value put some states next to each other on the cycle
    def nearest(states):
        return int(np.diff(np.sort(cycle_position(states))).min())

    assert (nearest(spread_states(1000)), nearest(cycle_states(1000))) == (1, 65)
    assert (nearest(spread_states(100)), nearest(cycle_states(100))) == (16, 655)


def test_small_counts_are_far_apart_on_the_cycle():
    positions = np.sort(cycle_position(cycle_states(136)))
    assert np.diff(positions).min() >= 480


def test_a_count_out_of_range_is_refused():
    for count in (0, 65537):
        with pytest.raises(ValueError, match="count must be 1..65536"):
            cycle_states(count)
