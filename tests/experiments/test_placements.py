"""Claims over placements bootstrapped over the placements; unpaired runs
compared unpaired (asn.experiments.measures)."""

import numpy as np
import pytest

from asn.experiments.measures import (
    cluster_difference,
    cluster_interval,
    mann_whitney,
    unpaired_difference,
)


def test_a_cluster_resample_takes_whole_placements():
    # two placements, means 1 and 5: a resample is (1, 1), (1, 5) or (5, 5)
    found = cluster_interval([1, 1, 5, 5], [7, 7, 9, 9], np.mean, resamples=400, seed=3)
    assert found["estimate"] == 3.0 and found["clusters"] == 2
    assert found["interval"] == [1.0, 5.0]


def test_by_hand_three_placements_give_the_means_of_their_draws():
    # placement means 0, 3, 6; every resample's mean is a mean of three of them
    values, labels = [0, 0, 3, 3, 6, 6], [0, 0, 1, 1, 2, 2]
    found = cluster_interval(values, labels, np.mean, resamples=2000, seed=1)
    low, high = found["interval"]
    assert 0.0 <= low <= 1.0 and 5.0 <= high <= 6.0
    assert (low * 3) % 3 == 0 and (high * 3) % 3 == 0  # each a sum of three of 0, 3, 6 over 3


def test_a_cluster_interval_is_wider_than_the_states_when_placements_differ():
    rng = np.random.default_rng(0)
    labels = np.repeat(np.arange(16), 64)
    values = rng.normal(0, 1, 16)[labels] + rng.normal(0, 0.1, labels.size)
    low, high = cluster_interval(values, labels, np.mean)["interval"]
    assert high - low > 0.6  # the placements' spread, 1 / sqrt(16) a side
    assert low < values.mean() < high


def test_the_cluster_interval_covers_the_mean_of_placements():
    # 16 placements drawn from N(0, 1), 32 values each: the 95% interval of the mean covers 0
    rng = np.random.default_rng(2026)
    labels = np.repeat(np.arange(16), 32)
    covered = 0
    for repeat in range(200):
        values = rng.normal(0, 1, 16)[labels] + rng.normal(0, 1, labels.size)
        low, high = cluster_interval(values, labels, np.mean, resamples=400, seed=repeat)[
            "interval"
        ]
        covered += low <= 0.0 <= high
    assert 0.88 <= covered / 200 <= 0.98  # the percentile bootstrap of 16 runs a little narrow


def test_the_placements_are_counted_where_one_condition_is_lower():
    first = [1, 2, 3, 4, 0, 0]
    second = [2, 3, 3, 3, 1, 1]
    found = cluster_difference(first, second, [0, 0, 1, 1, 2, 2], resamples=100)
    assert (found["lower_in"], found["clusters"]) == (2, 3)
    assert found["difference"] == pytest.approx(np.mean(first) - np.mean(second))
    assert found["sign_test_p"] == 1.0


def test_a_difference_in_every_placement_differs():
    labels = np.repeat(np.arange(12), 5)
    base = np.random.default_rng(1).normal(0, 1, labels.size)
    found = cluster_difference(base - 1.0, base, labels)
    assert found["differ"] and found["lower_in"] == 12
    assert found["interval"] == pytest.approx([-1.0, -1.0])
    assert found["sign_test_p"] == pytest.approx(2 / 2**12)


@pytest.mark.parametrize(
    "call",
    [
        lambda: cluster_interval([1, 2], [0]),
        lambda: cluster_interval([], []),
        lambda: cluster_interval([1, 2], [0, 1], resamples=0),
        lambda: cluster_difference([1, 2], [1], [0, 1]),
        lambda: unpaired_difference([], [1]),
    ],
)
def test_bad_samples_are_refused(call):
    with pytest.raises(ValueError):
        call()


# -- unpaired ----------------------------------------------------------------------


@pytest.mark.parametrize(
    "first, second, p",
    [
        ([1, 2, 3, 4, 5], [6, 7, 8, 9, 10], 0.012185780355344813),  # scipy's asymptotic
        ([1, 2, 2, 3, 9], [2, 3, 5, 5, 8, 9], 0.22778862401838207),  # with ties
        ([6, 7, 8, 9, 10], [1, 2, 3, 4, 5], 0.012185780355344813),
        ([1, 1], [1, 1], 1.0),
        ([3.0], [3.0], 1.0),
        ([1.0], [], 1.0),  # one value in all: nothing to rank
        ([1, 2], [3], 0.5402913746074199),  # a variance under 1
    ],
)
def test_mann_whitney_against_scipy(first, second, p):
    assert mann_whitney(first, second) == pytest.approx(p, rel=1e-9)


def test_an_unpaired_difference_resamples_each_side_on_its_own():
    a, b = [10.0, 12, 14, 16], [1.0, 2, 3]
    found = unpaired_difference(a, b, resamples=500)
    assert found["difference"] == 11.0 and found["n"] == [4, 3]
    low, high = found["interval"]
    assert 10.0 - 3.0 + 1 <= low <= 11.0 <= high <= 16.0 - 1.0 and found["differ"]
    assert found["mann_whitney_p"] < 0.06


def test_samples_of_one_distribution_do_not_differ():
    rng = np.random.default_rng(5)
    found = unpaired_difference(rng.normal(0, 1, 30), rng.normal(0, 1, 30))
    assert not found["differ"] and found["mann_whitney_p"] > 0.05


def test_the_unpaired_interval_covers_at_unequal_sizes():
    rng = np.random.default_rng(11)
    covered = sum(
        (lambda f: f["interval"][0] <= 1.0 <= f["interval"][1])(
            unpaired_difference(rng.exponential(2, 30), rng.exponential(1, 40), resamples=400)
        )
        for _ in range(200)
    )
    assert 0.88 <= covered / 200 <= 0.98


def test_the_resamples_are_the_seeded_draws_of_placements():
    values = np.array([0.0, 1, 10, 11, 100, 101, 1000])
    labels = np.array([0, 0, 1, 1, 2, 2, 3])
    members = [np.flatnonzero(labels == k) for k in range(4)]
    picks = np.random.default_rng(1982).integers(0, 4, size=(50, 4))
    means = [values[np.concatenate([members[k] for k in row])].mean() for row in picks]
    want = list(np.quantile(means, [0.025, 0.975]))
    got = cluster_interval(values, labels, np.mean, resamples=50)
    assert got["interval"] == pytest.approx(want) and got["estimate"] == values.mean()
    assert cluster_interval(values, labels) == cluster_interval(values, labels, seed=1982)
    again = cluster_difference(values, values[::-1], labels, resamples=50)
    chosen = [np.concatenate([members[k] for k in row]) for row in picks]
    diffs = [values[c].mean() - values[::-1][c].mean() for c in chosen]
    assert again["interval"] == pytest.approx(list(np.quantile(diffs, [0.025, 0.975])))


def test_one_value_and_one_resample_are_enough():
    assert cluster_interval([3.0], [0], resamples=1) == {
        "estimate": 3.0,
        "interval": [3.0, 3.0],
        "clusters": 1,
    }
    assert cluster_difference([3.0], [1.0], [0], resamples=1)["interval"] == [2.0, 2.0]
    assert unpaired_difference([3.0], [1.0], resamples=1)["interval"] == [2.0, 2.0]


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: cluster_interval([], []), "one cluster label per value"),
        (lambda: cluster_interval([1, 2], [0]), "1 labels, 2 values"),
        (lambda: cluster_interval([1], [0], resamples=0), "resamples must be at least 1"),
        (lambda: cluster_difference([1, 2], [1], [0, 1]), "equal shapes"),
        (lambda: cluster_difference([1], [1], [0], resamples=0), "resamples must be"),
        (lambda: unpaired_difference([1], [1], resamples=0), "resamples must be"),
        (lambda: unpaired_difference([1], []), "values on both sides"),
    ],
)
def test_the_refusals_say_why(call, message):
    with pytest.raises(ValueError, match=message):
        call()


def test_the_unpaired_resamples_are_seeded_by_1982():
    a, b = [1.0, 5, 2, 8, 3], [2.0, 9, 4, 4]
    assert unpaired_difference(a, b) == unpaired_difference(a, b, seed=1982)
    assert unpaired_difference(a, b)["interval"] != unpaired_difference(a, b, seed=7)["interval"]


@pytest.mark.parametrize(
    "first, second, differ",
    [([1.0], [1.0], False), ([1.5], [1.0], True), ([1.0], [1.5], True), ([3.0], [1.0], True)],
)
def test_unpaired_differ_is_an_interval_that_excludes_zero(first, second, differ):
    assert unpaired_difference(first, second, resamples=1)["differ"] is differ


@pytest.mark.parametrize(
    "first, second, differ",
    [([1.0], [1.0], False), ([1.5], [1.0], True), ([1.0], [1.5], True), ([0.5], [1.5], True)],
)
def test_cluster_differ_is_an_interval_that_excludes_zero(first, second, differ):
    assert cluster_difference(first, second, [0], resamples=1)["differ"] is differ


def test_a_tied_placement_is_not_lower():
    found = cluster_difference([1.0, 2, 3, 3], [1.0, 2, 4, 4], [0, 0, 1, 1], resamples=5)
    assert found["lower_in"] == 1


def test_the_unpaired_resamples_are_the_seeded_generator_s_rows():
    a, b = np.array([1.0, 5, 2, 8, 3]), np.array([2.0, 9, 4, 4])
    rng = np.random.default_rng(1982)
    rows_a = rng.integers(0, a.size, size=(40, a.size))
    rows_b = rng.integers(0, b.size, size=(40, b.size))
    diffs = [a[x].mean() - b[y].mean() for x, y in zip(rows_a, rows_b, strict=True)]
    got = unpaired_difference(a, b, resamples=40)["interval"]
    assert got == pytest.approx(list(np.quantile(diffs, [0.025, 0.975])))
