"""Intervals, paired tests and the perfect controller's bound, on hand-made arrays."""

import math

import numpy as np
import pytest

from asn.experiments import measures
from asn.experiments.measures import (
    bootstrap_interval,
    paired_sign_test,
    perfect_bound,
    separated,
    share,
)

# (first, second, p): the exact two-sided sign test, worked by hand
SIGN_TESTS = [
    ([3, 4, 5, 6], [1, 1, 1, 1], 2 / 16),  # 4 of 4 above: 2 * (1/16)
    ([1, 2, 3], [1, 1, 1], 2 / 4),  # the tie drops: 2 of 2 above
    ([2, 2, 2, 0], [1, 1, 1, 1], 10 / 16),  # 3 above, 1 below: 2 * (1 + 4) / 16
    ([1, 1], [1, 1], 1.0),  # no signed pair
    ([0, 0, 0, 0, 0, 0], [1, 1, 1, 1, 1, 1], 2 / 64),  # 6 below
    ([5] * 10, [0] * 10, 2 / 1024),
]


@pytest.mark.parametrize("first, second, p", SIGN_TESTS)
def test_the_sign_test_by_hand(first, second, p):
    assert paired_sign_test(first, second) == pytest.approx(p)
    assert paired_sign_test(second, first) == pytest.approx(p)


def test_the_sign_test_refuses_unpaired_values():
    with pytest.raises(ValueError, match="equal shapes"):
        paired_sign_test([1, 2], [1, 2, 3])


def test_a_constant_has_a_zero_width_interval():
    assert bootstrap_interval([7, 7, 7]) == (7.0, 7.0)
    assert bootstrap_interval([4.5]) == (4.5, 4.5)


def test_two_values_resample_to_three_means():
    # means of 2 draws from {0, 10}: 0 (1/4), 5 (1/2), 10 (1/4)
    assert bootstrap_interval([0, 10], np.mean, resamples=4000) == (0.0, 10.0)
    assert bootstrap_interval([0, 10], np.mean, resamples=4000, level=0.4) == (5.0, 5.0)


def test_the_interval_is_seeded_and_inside_the_data():
    data = np.random.default_rng(5).normal(size=101)
    first = bootstrap_interval(data)
    assert first == bootstrap_interval(data)
    assert bootstrap_interval(data, np.mean) != bootstrap_interval(data, np.mean, seed=7)
    low, high = first
    assert data.min() <= low <= np.median(data) <= high <= data.max()
    assert low < high


def test_more_states_narrow_the_interval():
    rng = np.random.default_rng(3)
    wide = bootstrap_interval(rng.normal(size=20))
    narrow = bootstrap_interval(rng.normal(size=2000))
    assert narrow[1] - narrow[0] < (wide[1] - wide[0]) / 3


def test_the_interval_refuses_nothing_to_resample():
    with pytest.raises(ValueError, match="at least one value"):
        bootstrap_interval([])
    with pytest.raises(ValueError, match="resamples"):
        bootstrap_interval([1, 2], resamples=0)


@pytest.mark.parametrize(
    "first, second, apart",
    [
        ((1, 2), (3, 4), True),
        ((3, 4), (1, 2), True),
        ((1, 3), (2, 4), False),
        ((2, 4), (1, 3), False),
        ((1, 2), (2, 3), False),  # touching is overlapping
        ((2, 3), (1, 2), False),
        ((1, 4), (2, 3), False),  # one inside the other
    ],
)
def test_separated(first, second, apart):
    assert separated(first, second) is apart


# (starts, goal, steps, stepsize, bound): per joint max(0, |gap| - steps * stepsize)
BOUNDS = [
    ([[10, -3, 0]], [0, 0, 0], 4, 1, [6.0]),
    ([[10, -3, 0]], [0, 0, 0], 4, 2, [2.0]),
    ([[10, 10, 10]], [0, 0, 0], 0, 1, [np.sqrt(300)]),
    ([[1, 2, 3], [-5, 5, 9]], [1, 2, 3], 3, 1, [0.0, np.sqrt(9 + 0 + 9)]),
    ([[0, 0, 0]], [30, -40, 0], 10, 1, [np.sqrt(400 + 900)]),
    ([[4, 0, 0]], [0, 0, 0], 1, -3, [1.0]),  # a negative STEPSIZE moves as far
]


@pytest.mark.parametrize("starts, goal, steps, stepsize, bound", BOUNDS)
def test_the_perfect_bound_by_hand(starts, goal, steps, stepsize, bound):
    assert perfect_bound(starts, goal, steps, stepsize).tolist() == pytest.approx(bound)


def test_the_bound_takes_a_goal_per_start_and_refuses_negative_steps():
    got = perfect_bound([[5, 0, 0], [5, 0, 0]], [[0, 0, 0], [5, 0, 3]], steps=2)
    assert got.tolist() == pytest.approx([3.0, 1.0])
    with pytest.raises(ValueError, match="steps"):
        perfect_bound([[0, 0, 0]], [0, 0, 0], steps=-1)


def test_share():
    assert share([True, False, True, True]) == 0.75
    assert share([]) == 0.0


# (values, statistic): the fast median and mean against the statistic applied
# to each resample in turn (a lambda takes the plain path)
FAST_PATHS = [
    ([[1, 5, 2], [9, 0, 4]], "median"),  # 6 values a resample: the two middle ones
    ([[1, 5, 2], [9, 0, 4], [3, 3, 8]], "median"),  # 9: the middle one
    ([2, 9, 4, 4, 7, 1, 0, 3], "median"),
    ([[1, 5, 2, 8], [9, 0, 4, 6]], "mean"),
    ([True, False, False, True, True], "mean"),
    ([[3.5]], "median"),
]


@pytest.mark.parametrize("values, name", FAST_PATHS)
def test_the_fast_paths_give_each_resample_s_statistic(values, name):
    statistic = getattr(np, name)
    fast = bootstrap_interval(values, statistic, resamples=300, seed=5)
    plain = bootstrap_interval(values, lambda v: statistic(v), resamples=300, seed=5)
    assert fast == pytest.approx(plain, abs=1e-12)


def test_runs_of_a_state_are_resampled_together():
    # two states: one whose runs are all 0, one whose runs are all 10; a
    # resample draws whole states, so its mean is 0, 5 or 10, never 2.5
    values = np.array([[0.0, 10.0], [0.0, 10.0]])
    seen = {float(np.mean(values[:, row])) for row in ([0, 0], [0, 1], [1, 1])}
    assert seen == {0.0, 5.0, 10.0}
    low, high = bootstrap_interval(values, np.mean, resamples=400)
    assert (low, high) == (0.0, 10.0)
    assert bootstrap_interval(values, np.median, resamples=400) == (0.0, 10.0)


def test_a_wide_interval_narrows_with_more_states():
    rng = np.random.default_rng(3)
    few = bootstrap_interval(rng.normal(size=(2, 20)))
    many = bootstrap_interval(rng.normal(size=(2, 2000)))
    assert many[1] - many[0] < (few[1] - few[0]) / 3
    assert many[0] < 0 < many[1]


def test_the_default_seed_is_1982():
    values = np.random.default_rng(8).normal(size=40)
    mean = bootstrap_interval(values, np.mean)  # a mean moves with every resample
    assert mean == bootstrap_interval(values, np.mean, seed=1982)
    assert mean != bootstrap_interval(values, np.mean, seed=1983)
    assert mean != bootstrap_interval(values, np.mean, seed=1981)


def test_one_resample_is_enough_and_none_is_refused():
    low, high = bootstrap_interval([1.0, 2.0, 3.0], resamples=1)
    assert low == high and low in (1.0, 2.0, 3.0)  # one resampled median
    low, high = bootstrap_interval([[0.0, 3.0]], np.mean, resamples=1)
    assert low == high and low in (0.0, 1.5, 3.0)  # one resampled mean
    for count in (255, 256, 257, 513):  # every resample of every block is counted
        values = np.arange(5.0)
        fast = bootstrap_interval(values, np.mean, resamples=count, level=1.0)
        plain = bootstrap_interval(values, lambda v: np.mean(v), resamples=count, level=1.0)
        assert fast == pytest.approx(plain)
    with pytest.raises(ValueError, match="resamples must be at least 1, not 0"):
        bootstrap_interval([1.0], resamples=0)


# -- the experiments' shared figures (asn.experiments.common) ---------------------
def test_the_session_bound_from_a_start_a_few_steps_out():
    from asn.census import APPENDIX_A
    from asn.experiments.common import session_bound

    session = APPENDIX_A.replace(learn_steps=(1, 3), frozen_steps=8)
    bound = session_bound(session)
    # from 10 10 10 to the goal 0 0 0: each joint closes one unit a step
    assert bound["distance"] == {
        "1": pytest.approx(np.sqrt(3 * 81)),
        "3": pytest.approx(np.sqrt(3 * 49)),
    }
    starts = np.asarray(session.frozen_starts, dtype=float)
    want = np.median(np.sqrt((np.maximum(0, np.abs(starts) - 8) ** 2).sum(axis=1)))
    assert bound["frozen_distance"] == pytest.approx(want)
    assert session_bound(session, goal=(1, 0, 0))["distance"]["1"] == pytest.approx(
        np.sqrt(64 + 81 + 81)
    )


def test_the_frozen_share_within_1_and_its_interval():
    from asn.census import APPENDIX_A
    from asn.experiments.common import session_bound, session_summary

    # 100 states: 20 at 0.5, 20 at 1.0, 20 at 1.5, 40 at 3.0: 40% within 1,
    # in a shuffled order (independent neighbours) and sorted (runs of equals)
    sorted_ = np.array([[0.5] * 20 + [1.0] * 20 + [1.5] * 20 + [3.0] * 40])
    shuffled = sorted_[:, np.random.default_rng(3).permutation(100)]
    session = APPENDIX_A.replace(learn_steps=(1,), frozen_steps=8)
    found = {}
    for name, frozen in (("shuffled", shuffled), ("sorted", sorted_)):
        result = {
            "distance": [np.linspace(1.0, 4.0, 100)],
            "frozen_distance": frozen,
            "frozen_period": np.zeros((1, 100), dtype=np.int64),
        }
        found[name] = session_summary(result, session)
    figures = found["shuffled"]
    assert figures["built"] is True
    assert figures["frozen_within_1"] == found["sorted"]["frozen_within_1"] == 0.4
    low, high = figures["frozen_within_1_interval"]
    assert 0.25 < low < 0.4 < high < 0.55
    assert figures["frozen_within_1_n_effective"] > 60
    assert found["sorted"]["frozen_within_1_n_effective"] < 20
    low_sorted, high_sorted = found["sorted"]["frozen_within_1_interval"]
    assert low_sorted < low and high < high_sorted
    assert figures["frozen_distance"]["n"] == 100
    assert figures["bound"] == session_bound(session)  # the goal 0 0 0 by default


NOISE = np.random.default_rng(5).standard_normal((2, 200))


@pytest.mark.parametrize(
    "fixed, floating, differ",
    [
        ([[1.0] * 20], [[1.0] * 20], False),  # the same: no difference at all
        ([[1.0 + k / 100 for k in range(20)]], [[9.0 + k / 100 for k in range(20)]], True),
        # every state 0.5 closer in fixed point: a difference of -0.5, no spread
        ([[1.0, 2.0, 3.0, 4.0]], [[1.5, 2.5, 3.5, 4.5]], True),
        ([[float(k) for k in range(20)]], [[k + 0.01 for k in range(20)]], True),
        # the paired differences noise about 0: no effect, whatever p says
        ([NOISE[0]], [NOISE[0] + NOISE[1]], False),
    ],
)
def test_fixed_against_float_differs_by_the_paired_difference_s_interval(fixed, floating, differ):
    from asn.experiments.common import arithmetic_difference

    got = arithmetic_difference(
        {"frozen_distance": np.array(fixed)}, {"frozen_distance": np.array(floating)}
    )
    assert got["differ"] is differ
    low, high = got["interval"]
    assert got["differ"] == (high < 0 or low > 0)
    assert got["difference"] == pytest.approx(np.mean(fixed) - np.mean(floating))
    assert low <= got["difference"] <= high
    assert got["n"] == len(fixed[0]) and 0 < got["n_effective"] <= got["n"]


def test_p_text_at_its_edge():
    from asn.experiments.common import p_text

    assert p_text(1e-300) == "p = 1e-300" and p_text(9e-301) == "p < 1e-300"


def test_states_takes_a_count_all_or_a_list():
    from asn.experiments.common import states

    assert states([7, 9, 45974]).tolist() == [7, 9, 45974]
    assert len(states(None)) == 65536 and 45974 in states(5).tolist()


def test_an_interval_is_two_thousand_resamples_unless_told():
    """The printed intervals are 2000 resamples; one fewer or more moves them."""
    data = np.random.default_rng(11).normal(size=40)
    assert bootstrap_interval(data, np.mean) == bootstrap_interval(data, np.mean, resamples=2000)
    for other in (1999, 2001):
        assert bootstrap_interval(data, np.mean) != bootstrap_interval(
            data, np.mean, resamples=other
        )


@pytest.mark.parametrize(
    "n, k", [(1, 0), (1, 1), (2, 1), (7, 3), (40, 13), (1001, 500), (4096, 2047)]
)
def test_the_binomial_tail_is_the_sum_of_the_binomial_coefficients(n, k):
    assert measures._binomial_tail(n, k) == sum(math.comb(n, i) for i in range(k + 1))
