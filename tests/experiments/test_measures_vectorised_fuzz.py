"""Random data, placements, resamples and block sizes: the resampled statistics a block
at once give the floats of one resample at a time (support/measures_reference)."""

from unittest import mock

import numpy as np
import pytest

from asn.experiments import measures
from support.measures_reference import (
    reference_each_row,
    reference_estimates,
    reference_over_placements,
)

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

pytestmark = pytest.mark.filterwarnings("ignore::RuntimeWarning")  # inf - inf, 1e308 + 1e308

FLOATS = st.one_of(
    st.integers(-3, 3).map(float),  # ties
    st.sampled_from([0.0, -0.0, np.inf, -np.inf, np.nan, 1e308, -1e308, 5e-324]),
    st.floats(allow_nan=True, allow_infinity=True, width=64),
)


@st.composite
def cases(draw):
    runs, width = draw(st.integers(1, 4)), draw(st.integers(1, 12))
    values = draw(st.lists(FLOATS, min_size=runs * width, max_size=runs * width))
    data = np.array(values, dtype=float).reshape(runs, width)
    resamples = draw(st.integers(1, 40))
    cells = draw(st.integers(1, 4 * runs * width + 2))
    seed = draw(st.integers(0, 2**32 - 1))
    return data, resamples, cells, seed


STATISTICS = st.sampled_from([np.median, np.mean, np.min])


def same(found, expected) -> bool:
    return np.array_equal(found, expected, equal_nan=True)


@settings(max_examples=150, deadline=None)
@given(cases(), STATISTICS, st.booleans())
def test_the_state_resamples_equal_todays(case, statistic, in_blocks):
    data, resamples, cells, seed = case
    width = data.shape[-1]
    if in_blocks:
        rows = measures.block_rows(width, seed % width + 1, resamples, seed)
    else:
        rows = measures._draws(np.random.default_rng(seed), width, resamples)
    with mock.patch.object(measures, "CELLS", cells):
        found = measures._estimates(data, rows, statistic)
    assert same(found, reference_estimates(data, rows, statistic))


@settings(max_examples=150, deadline=None)
@given(cases(), STATISTICS, st.data())
def test_the_placement_resamples_equal_todays(case, statistic, data_strategy):
    data, resamples, cells, seed = case
    labels = np.array(
        data_strategy.draw(st.lists(st.integers(0, 5), min_size=data.size, max_size=data.size))
    )
    flat, members = measures._clusters(data, labels)
    rows = measures._placement_rows(members, resamples, seed)
    with mock.patch.object(measures, "CELLS", cells):
        found = measures._over_placements(flat, members, rows, statistic)
    assert same(found, reference_over_placements(flat, members, rows, statistic))


@settings(max_examples=100, deadline=None)
@given(cases(), STATISTICS, st.integers(1, 6))
def test_placements_of_one_size_equal_todays(case, statistic, size):
    data, resamples, cells, seed = case
    labels = np.arange(data.size) // size
    keep = labels.size - labels.size % size or labels.size
    flat, members = measures._clusters(data.reshape(-1)[:keep], labels[:keep])
    rows = measures._placement_rows(members, resamples, seed)
    with mock.patch.object(measures, "CELLS", cells):
        found = measures._over_placements(flat, members, rows, statistic)
    assert same(found, reference_over_placements(flat, members, rows, statistic))


@settings(max_examples=100, deadline=None)
@given(cases(), STATISTICS)
def test_the_unpaired_resamples_equal_todays(case, statistic):
    data, resamples, cells, seed = case
    values = data.reshape(-1)
    rows = measures._draws(np.random.default_rng(seed), values.size, resamples)
    with mock.patch.object(measures, "CELLS", cells):
        found = measures._each_row(values, rows, statistic)
    assert same(found, reference_each_row(values, rows, statistic))
