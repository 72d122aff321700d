"""The 95% interval the experiments use covers the true value about 95% of
the time, on synthetic samples with the dependence RND states have along the
generator's cycle (an AR(1) along the cycle: rho 0.66 at one step, under
0.0003 by 20) and on independent ones; the iid bootstrap does not on the
dependent samples."""

import numpy as np
import pytest

from asn.experiments.measures import block_interval, bootstrap_interval, dependence

REPEATS = 200
STATES = 2048
RESAMPLES = 200
PHI = 0.66


def ar1(phi: float, seed: int) -> np.ndarray:
    """REPEATS stationary AR(1) samples of STATES values (mean 0), one a row."""
    noise = np.random.default_rng(seed).standard_normal((REPEATS, STATES))
    x = np.empty_like(noise)
    x[:, 0] = noise[:, 0] / np.sqrt(1 - phi * phi)
    for t in range(1, STATES):
        x[:, t] = phi * x[:, t - 1] + noise[:, t]
    return x


def coverage(samples: np.ndarray, interval) -> float:
    """The share of samples whose interval holds the true mean and median, 0."""
    hits = [low <= 0 <= high for low, high in (interval(row, k) for k, row in enumerate(samples))]
    return float(np.mean(hits))


def blocks(row, seed):
    return block_interval(row, None, np.mean, resamples=RESAMPLES, seed=seed)


def iid(row, seed):
    return bootstrap_interval(row, np.mean, resamples=RESAMPLES, seed=seed)


@pytest.fixture(scope="module")
def dependent():
    return ar1(PHI, seed=7)


def test_the_synthetic_samples_have_the_cycle_s_dependence(dependent):
    rho = np.corrcoef(dependent[:, :-1].ravel(), dependent[:, 1:].ravel())[0, 1]
    assert 0.63 < rho < 0.69
    assert abs(np.corrcoef(dependent[:, :-20].ravel(), dependent[:, 20:].ravel())[0, 1]) < 0.01


def test_the_block_bootstrap_covers_on_dependent_states(dependent):
    assert 0.92 <= coverage(dependent, blocks) <= 0.98


def test_the_iid_bootstrap_does_not(dependent):
    assert coverage(dependent, iid) < 0.75


def test_the_block_bootstrap_covers_on_independent_states():
    independent = ar1(0.0, seed=8)
    assert 0.92 <= coverage(independent, blocks) <= 0.98
    found = [dependence(row).n_effective / STATES for row in independent[:50]]
    assert np.median(found) > 0.9 and min(found) > 0.5


def test_the_median_s_interval_covers_on_dependent_states(dependent):
    def medians(row, seed):
        return block_interval(row, None, np.median, resamples=RESAMPLES, seed=seed)

    assert 0.92 <= coverage(dependent[:100], medians) <= 0.98
