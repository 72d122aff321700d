"""The compiled 1982 step against the numpy lane on configurations hypothesis draws."""

import numpy as np
import pytest

from asn.batch import Batch
from support.compiled_lanes import assert_equal, built

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402


@built
@settings(max_examples=25, deadline=None)
@given(
    n=st.integers(1, 70),
    chunk=st.integers(1, 80),
    steps=st.integers(-1, 25),
    every=st.integers(0, 6),
    c=st.one_of(st.integers(-32768, 32767), st.sampled_from([0, 100])),
    std=st.one_of(st.integers(-32768, 32767), st.sampled_from([0, 200])),
    stepsize=st.integers(-400, 400),
    seed=st.integers(0, 2**32 - 1),
)
def test_hypothesis_configurations(n, chunk, steps, every, c, std, stepsize, seed):
    rng = np.random.default_rng(seed)
    start, goal = rng.integers(-400, 400, (n, 3)), rng.integers(-400, 400, (n, 3))
    rnd = rng.integers(0, 65536, n)

    def make():
        return Batch(rnd, start, goal, c, std, stepsize, chunk=chunk)

    assert_equal(make, steps, every=every)
