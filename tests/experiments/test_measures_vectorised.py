"""The resampled statistics taken a block of resamples at once give today's floats:
the same draws, the same estimates as one resample at a time (support/measures_reference),
for medians, means and other statistics, placements of one size and of many, ties, NaN,
-0.0 and infinities, and blocks cut anywhere (asn.experiments.measures)."""

from unittest import mock

import numpy as np
import pytest

from asn.experiments import measures
from support.measures_reference import (
    reference_block_rows,
    reference_each_row,
    reference_estimates,
    reference_over_placements,
)

pytestmark = pytest.mark.filterwarnings("ignore::RuntimeWarning")  # inf - inf, 1e308 + 1e308


def sample(kind: str, shape, seed: int) -> np.ndarray:
    """Values of one kind: few distinct integers (ties), normal floats, or with NaN,
    -0.0 beside 0.0, or infinities among them, or near the largest float."""
    rng = np.random.default_rng(seed)
    if kind == "ties":
        return rng.integers(0, 4, size=shape).astype(float)
    if kind == "huge":  # v + v overflows: a median of one value is v, not (v + v) / 2
        return rng.choice([1e308, -1e308, 1.5e308], size=shape)
    data = rng.standard_normal(shape) * 100
    flat = data.reshape(-1)
    if kind == "nan":
        flat[rng.integers(0, flat.size)] = np.nan
    elif kind == "zeros":
        flat[: flat.size // 2] = 0.0
        flat[flat.size // 3 : flat.size // 2 + 1] = -0.0
    elif kind == "inf":
        flat[0], flat[-1] = np.inf, -np.inf
    return data


KINDS = ["ties", "normal", "nan", "zeros", "inf", "huge"]

# (shape of the data: runs, states; resamples; CELLS): blocks of one resample, cut
# mid-way and whole
SHAPES = [
    ((1,), 5, 1),
    ((7,), 300, 1 << 16),
    ((8,), 257, 8),
    ((3, 5), 40, 16),
    ((3, 5), 40, 15),
    ((2, 6), 33, 1000),
    ((4, 11), 100, 45),
    ((1, 2), 9, 3),
]

STATISTICS = [np.median, np.mean, np.max, lambda v: float(np.percentile(v, 30))]


def same(found, expected) -> bool:
    return np.array_equal(found, expected, equal_nan=True)


@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("shape, resamples, cells", SHAPES)
@pytest.mark.parametrize("statistic", STATISTICS[:3])
def test_the_state_resamples_give_todays_estimates(kind, shape, resamples, cells, statistic):
    data = sample(kind, shape, seed=resamples)
    rows = measures._draws(np.random.default_rng(cells), shape[-1], resamples)
    with mock.patch.object(measures, "CELLS", cells):
        found = measures._estimates(data, rows, statistic)
    assert same(found, reference_estimates(data, rows, statistic))


@pytest.mark.parametrize(
    "count, block, resamples",
    [(1, 1, 3), (5, 5, 4), (5, 2, 9), (16, 3, 50), (97, 10, 20), (8, 99, 2)],
)
def test_block_rows_wrap_as_a_remainder_does(count, block, resamples):
    found = measures.block_rows(count, block, resamples, seed=count)
    today = reference_block_rows(count, block, resamples, seed=count)
    assert found.dtype == today.dtype and found.tolist() == today.tolist()


def test_block_rows_give_todays_estimates():
    data = sample("ties", (3, 40), seed=4)
    rows = measures.block_rows(40, 7, 500, seed=9)
    for statistic in STATISTICS[:2]:
        with mock.patch.object(measures, "CELLS", 100):
            found = measures._estimates(data, rows, statistic)
        assert same(found, reference_estimates(data, rows, statistic))


# (the placement of each value, resamples, CELLS): one size, many sizes, one placement
PLACEMENTS = [
    (np.repeat(np.arange(4), 3), 200, 1 << 16),
    (np.repeat(np.arange(4), 3), 200, 5),
    (np.array([0, 1, 1, 2, 2, 2, 5, 5, 5, 5]), 300, 1 << 16),
    (np.array([0, 1, 1, 2, 2, 2, 5, 5, 5, 5]), 300, 10),
    (np.array([3, 3, 3]), 7, 1),
    (np.array([9, 0, 9, 4, 0, 9, 4, 4, 1]), 64, 17),
    (np.arange(13) % 5, 129, 26),
]


@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("labels, resamples, cells", PLACEMENTS)
@pytest.mark.parametrize("statistic", STATISTICS)
def test_the_placement_resamples_give_todays_estimates(kind, labels, resamples, cells, statistic):
    data, members = measures._clusters(sample(kind, labels.shape, seed=resamples), labels)
    rows = measures._placement_rows(members, resamples, seed=cells)
    with mock.patch.object(measures, "CELLS", cells):
        found = measures._over_placements(data, members, rows, statistic)
    assert same(found, reference_over_placements(data, members, rows, statistic))


@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("size, resamples, cells", [(1, 3, 1), (5, 100, 7), (33, 250, 1 << 16)])
@pytest.mark.parametrize("statistic", STATISTICS)
def test_the_unpaired_resamples_give_todays_estimates(kind, size, resamples, cells, statistic):
    values = sample(kind, (size,), seed=size)
    rows = measures._draws(np.random.default_rng(size), size, resamples)
    with mock.patch.object(measures, "CELLS", cells):
        found = measures._each_row(values, rows, statistic)
    assert same(found, reference_each_row(values, rows, statistic))


def percentiles(estimates) -> list[float]:
    return list(measures._percentiles(estimates, measures.LEVEL))


@pytest.mark.parametrize("statistic", STATISTICS[:2])
@pytest.mark.parametrize("seed", [0, 1982])
def test_the_public_intervals_are_todays(statistic, seed):
    """Every interval and difference the experiments print, against today's
    estimates from the same draws."""
    a, b = sample("ties", (3, 24), seed), sample("normal", (3, 24), seed + 1)
    rows = measures._draws(np.random.default_rng(seed), 24, measures.RESAMPLES)
    today = percentiles(reference_estimates(a, rows, statistic))
    assert list(measures.bootstrap_interval(a, statistic, seed=seed)) == today

    found = measures.dependence(a - b)
    rows = measures.block_rows(24, found.block, measures.RESAMPLES, seed)
    today = reference_estimates(a, rows, statistic) - reference_estimates(b, rows, statistic)
    difference = measures.paired_difference(a, b, None, statistic, seed=seed)
    widened = measures._widened(difference["difference"], percentiles(today), found.widen)
    assert difference["interval"] == list(widened)

    labels = np.broadcast_to(np.arange(24) % 5, a.shape)
    data, members = measures._clusters(a, labels)
    rows = measures._placement_rows(members, measures.RESAMPLES, seed)
    today = reference_over_placements(data, members, rows, statistic)
    found = measures.cluster_interval(a, labels, statistic, seed=seed)
    assert found["interval"] == percentiles(today)
    today = today - reference_over_placements(b.reshape(-1), members, rows, statistic)
    found = measures.cluster_difference(a, b, labels, statistic, seed=seed)
    assert found["interval"] == percentiles(today)

    rng = np.random.default_rng(seed)
    rows_a, rows_b = measures._draws(rng, a.size, 2000), measures._draws(rng, b.size, 2000)
    x, y = a.reshape(-1), b.reshape(-1)
    today = reference_each_row(x, rows_a, statistic) - reference_each_row(y, rows_b, statistic)
    found = measures.unpaired_difference(a, b, statistic, seed=seed)
    assert found["interval"] == percentiles(today)


# (values, whether their order fixes every order statistic's float)
ORDERED = [
    ([1.0, 2.0, 2.0], True),
    ([0.0, 0.0], True),
    ([np.inf, -np.inf, 3.0], True),
    ([1.0, np.nan], False),
    ([-0.0, 1.0], False),
    ([-0.0], False),
    ([-1e-300, -5.0], True),
]


@pytest.mark.parametrize("values, ordered", ORDERED)
def test_the_median_counts_draws_only_where_sorting_fixes_it(values, ordered):
    assert measures._ordered(np.array(values)) is ordered


# (resamples, width, CELLS, blocks)
BLOCKS = [
    (5, 2, 4, [(0, 2), (2, 4), (4, 5)]),
    (5, 2, 3, [(0, 1), (1, 2), (2, 3), (3, 4), (4, 5)]),
    (3, 10, 4, [(0, 1), (1, 2), (2, 3)]),
    (4, 0, 2, [(0, 2), (2, 4)]),
    (6, 1, 100, [(0, 6)]),
    (0, 3, 9, []),
]


@pytest.mark.parametrize("resamples, width, cells, blocks", BLOCKS)
def test_a_block_holds_at_most_cells_values_and_one_resample_at_least(
    resamples, width, cells, blocks
):
    with mock.patch.object(measures, "CELLS", cells):
        assert list(measures._blocks(resamples, width)) == blocks
