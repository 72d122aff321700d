"""What a referee asks of every experiment: intervals, paired tests, bounds.

Not a word of the listing. Every headline figure of "Beyond 1982" (a median
distance, a share of states that end closer, a share of runs that reach a
cap) is a statistic over RND states or runs; this module gives it

- :func:`bootstrap_interval`: a 95% percentile-bootstrap interval, resampling
  the states (or runs) with replacement, from a seeded generator, so a rerun
  prints the same interval;
- :func:`paired_sign_test`: whether two conditions run on the same states
  differ, by the exact two-sided sign test on the per-state differences
  (ties dropped), the test that assumes nothing of the differences' shape;
- :func:`separated`: whether two intervals do not overlap;
- :func:`perfect_bound`: what a perfect controller of the arm reaches from a
  start in a number of steps (each joint moves at most STEPSIZE a step, so
  per joint ``max(0, |start - goal| - steps * stepsize)``), measured as the
  experiments measure the ASN (the Euclidean distance to the goal).

>>> bootstrap_interval([1, 2, 3, 4, 5], np.median, resamples=200, seed=0)
(1.0, 5.0)
>>> bootstrap_interval([7, 7, 7])
(7.0, 7.0)
>>> paired_sign_test([3, 4, 5, 6], [1, 1, 1, 1])
0.125
>>> perfect_bound([[10, 10, 10]], [[0, 0, 0]], steps=4).tolist()
[10.392304845413264]
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from asn.census.states import cycle_position

__all__ = [
    "LEVEL",
    "RESAMPLES",
    "bootstrap_interval",
    "paired_sign_test",
    "separated",
    "perfect_bound",
    "share",
    "cycle_position",
    "along_cycle",
    "autocorrelation",
    "Dependence",
    "dependence",
    "block_rows",
    "block_interval",
    "evidence",
    "paired_difference",
    "share_interval",
    "share_evidence",
    "cluster_interval",
    "cluster_difference",
    "unpaired_difference",
]

LEVEL = 0.95
"""The intervals' coverage."""

RESAMPLES = 2000
"""Bootstrap resamples per interval."""

Statistic = Callable[[np.ndarray], float]


def share(values) -> float:
    """The share of true values (a mean of booleans), 0 when there are none."""
    values = np.asarray(values, dtype=bool)
    return float(values.mean()) if values.size else 0.0


def bootstrap_interval(
    values,
    statistic: Statistic = np.median,
    *,
    resamples: int = RESAMPLES,
    level: float = LEVEL,
    seed: int = 1982,
) -> tuple[float, float]:
    """The percentile-bootstrap interval of `statistic` over `values`.

    The states (or runs) are the last axis of `values`: a (runs, states)
    array resamples whole states, each keeping its runs. Each resample draws
    as many states with replacement (one row of a seeded generator's
    integers) and takes `statistic` of all their values; the interval is the
    (1 - level) / 2 and (1 + level) / 2 quantiles of the resampled
    statistics. One state gives a zero-width interval; none is refused.
    """
    data = np.asarray(values, dtype=float)
    if data.size == 0:
        raise ValueError("an interval needs at least one value")
    rows = _draws(np.random.default_rng(seed), data.shape[-1], resamples)
    return _percentiles(_estimates(data, rows, statistic), level)


def _draws(rng: np.random.Generator, count: int, resamples: int) -> np.ndarray:
    """(resamples, count) indices below `count` drawn with replacement from `rng`."""
    if resamples < 1:
        raise ValueError(f"resamples must be at least 1, not {resamples}")
    return rng.integers(0, count, size=(resamples, count))


CELLS = 1 << 16
"""Values a vectorised statistic holds at once (resamples times values a resample)."""

MEAN_CELLS = 4
"""How many times :data:`CELLS` the mean's fast path gathers at once (one pass over
the states' sums, faster in larger blocks)."""


def _estimates(data: np.ndarray, rows: np.ndarray, statistic: Statistic) -> np.ndarray:
    """`statistic` of each resample: the values of the states a row names.

    np.median and np.mean take a fast path with the same figures: a resample
    is a count of draws per state, and the median the value where the counts
    of the sorted values pass half the total (the mean of the two middle
    ones for an even total), the mean the counts times each state's sum.
    """
    if statistic is np.median:
        return _medians(data, rows)
    if statistic is np.mean:
        return _means(data, rows)
    return np.array([statistic(_resample(data, row)) for row in rows], dtype=float)


def _resample(data: np.ndarray, row: np.ndarray) -> np.ndarray:
    """The values of the states in `row`, every run of each."""
    return data[..., row].reshape(-1)


def _blocks(resamples: int, width: int):
    """(first, stop) of consecutive resamples, at most :data:`CELLS` values of
    `width` a resample at once (at least one resample)."""
    step = max(1, CELLS // max(1, width))
    for first in range(0, resamples, step):
        yield first, min(first + step, resamples)


def _draw_counts(rows: np.ndarray, count: int) -> np.ndarray:
    """(resamples, count): how often each of `count` units each row draws."""
    offsets = (np.arange(len(rows))[:, None] * count + rows).reshape(-1)
    return np.bincount(offsets, minlength=len(rows) * count).reshape(len(rows), count)


def _middles(rows: np.ndarray, count: int, unit: np.ndarray, totals: np.ndarray):
    """Per resample (a row of `rows`, units below `count` drawn), the indices in
    the sorted values (`unit`: the unit of each) of the two middle values of its
    `totals` draws (equal when odd): each sorted value weighed by its unit's
    draws, the block's rows summed one after another in one running sum, each
    row's middle ranks searched in it past the rows before (as
    np.searchsorted(np.cumsum(weights), rank + 1) does a row at a time)."""
    kind = np.int32 if int(totals.sum()) < 2**31 else np.int64
    weights = np.take(_draw_counts(rows, count).astype(kind), unit, axis=1)
    passed = np.cumsum(weights, axis=None, dtype=kind)
    before = np.cumsum(totals) - totals
    ranks = np.concatenate([before + (totals - 1) // 2, before + totals // 2]) + 1
    found = (
        np.searchsorted(passed, ranks.astype(kind)) - np.tile(np.arange(len(rows)), 2) * unit.size
    )
    return found[: len(rows)], found[len(rows) :]


def _medians(data: np.ndarray, rows: np.ndarray) -> np.ndarray:
    count = data.shape[-1]
    flat = data.reshape(-1)
    order = np.argsort(flat, kind="stable")
    values, unit = flat[order], order % count
    out = np.empty(len(rows))
    for first, stop in _blocks(len(rows), flat.size):
        totals = np.full(stop - first, flat.size, dtype=np.int64)
        low, high = _middles(rows[first:stop], count, unit, totals)
        out[first:stop] = (values[low] + values[high]) / 2
    return out


def _means(data: np.ndarray, rows: np.ndarray) -> np.ndarray:
    sums = data.reshape(-1, data.shape[-1]).sum(axis=0)
    out = np.empty(len(rows))
    for first, stop in _blocks(len(rows), rows.shape[-1] // MEAN_CELLS):
        out[first:stop] = sums[rows[first:stop]].sum(axis=1) / data.size
    return out


def _each_row(
    values: np.ndarray, rows: np.ndarray, statistic: Statistic, members: np.ndarray | None = None
) -> np.ndarray:
    """`statistic(values[row])` for each row of indices (each index standing for
    its row of `members` where given, the rows of indices joined): np.mean and
    np.median along the rows of a block at once (the same floats: numpy reduces
    and partitions each row as it does one array), anything else a row at a time."""
    if members is None:
        members = np.arange(values.size)[:, None]
    if statistic is not np.mean and statistic is not np.median:
        return np.array([statistic(values[members[row].reshape(-1)]) for row in rows])
    out = np.empty(len(rows))
    for first, stop in _blocks(len(rows), rows.shape[-1] * members.shape[-1]):
        chosen = members[rows[first:stop]].reshape(stop - first, -1)
        out[first:stop] = statistic(values[chosen], axis=1)
    return out


def paired_sign_test(first, second) -> float:
    """The exact two-sided sign test's p-value for paired values.

    `first` and `second` are one value per state, in the same order; a
    state where they are equal carries no sign and is dropped. With no
    signed pair left the p-value is 1.
    """
    a = np.asarray(first, dtype=float)
    b = np.asarray(second, dtype=float)
    if a.shape != b.shape:
        raise ValueError(f"paired values need equal shapes, not {a.shape} and {b.shape}")
    difference = a - b
    above = int(np.count_nonzero(difference > 0))
    below = int(np.count_nonzero(difference < 0))
    n = above + below
    if n == 0:
        return 1.0
    tail = _binomial_tail(n, min(above, below)) / 2**n
    return min(1.0, 2.0 * tail)


def _binomial_tail(n: int, k: int) -> int:
    """C(n, 0) + C(n, 1) + ... + C(n, k), exactly: each term from the one before
    (C(n, i + 1) = C(n, i) (n - i) / (i + 1), a whole number), so a tail of
    16,384 states takes milliseconds where a comb per term takes seconds.

    >>> [_binomial_tail(5, k) for k in range(6)]
    [1, 6, 16, 26, 31, 32]
    """
    term = total = 1
    for i in range(k):
        term = term * (n - i) // (i + 1)
        total += term
    return total


def separated(first: Sequence[float], second: Sequence[float]) -> bool:
    """Whether two (low, high) intervals do not overlap."""
    return bool(first[1] < second[0] or second[1] < first[0])


def perfect_bound(starts, goals, steps: int, stepsize: int = 1) -> np.ndarray:
    """The distance to the goal a perfect controller reaches, per start.

    `starts` and `goals` are (runs, joints) positions (a goal may be one
    row for all); each joint closes at most `steps * stepsize` of its gap,
    and the distance is the Euclidean norm of what is left.
    """
    start = np.atleast_2d(np.asarray(starts, dtype=float))
    goal = np.atleast_2d(np.asarray(goals, dtype=float))
    if steps < 0:
        raise ValueError(f"steps must be at least 0, not {steps}")
    reach = float(steps) * abs(float(stepsize))
    left = np.maximum(0.0, np.abs(start - goal) - reach)
    return np.sqrt((left**2).sum(axis=-1))


# -- dependence along RND's cycle -------------------------------------------------


def along_cycle(values, rnds=None) -> np.ndarray:
    """The states (the last axis of `values`) in their order along RND's
    cycle (:func:`asn.census.states.cycle_position`), or as given when
    `rnds` is None (values already in cycle order, or independent runs)."""
    data = np.asarray(values, dtype=float)
    if rnds is None:
        return data
    rnds = np.asarray(rnds, dtype=np.int64).reshape(-1)
    if rnds.size != data.shape[-1]:
        raise ValueError(f"one RND state per value: {rnds.size} states, {data.shape[-1]} values")
    return data[..., np.argsort(cycle_position(rnds), kind="stable")]


def autocorrelation(values, rnds=None, lags: int | None = None) -> np.ndarray:
    """rho_0 .. rho_lags of each state's outcome against its neighbours on the cycle.

    A state's outcome is its mean over the leading axes (its runs); lag k
    pairs each state with the k-th next state of the sample along the
    cycle, wrapping round (the cycle closes): rho_k = c_k / c_0 with
    c_k = sum (x_t - mean)(x_{t+k} - mean). `lags` defaults to n // 2. A
    constant outcome is uncorrelated (rho_k = 0 for k >= 1).

    >>> autocorrelation([1, 2, 1, 2]).tolist()
    [1.0, -1.0, 1.0]
    """
    x = along_cycle(values, rnds)
    if x.size == 0:
        raise ValueError("a correlation needs at least one state")
    x = x.reshape(-1, x.shape[-1]).mean(axis=0)
    n = x.size
    lags = n // 2 if lags is None else int(lags)  # at most n - 1: the slice stops there
    if x.max() == x.min():
        return np.eye(1, min(lags, n - 1) + 1)[0]
    d = x - x.mean()
    power = np.abs(np.fft.rfft(d)) ** 2
    c = np.fft.irfft(power, n)[: lags + 1]
    return c / c[0]


@dataclass(frozen=True)
class Dependence:
    """How independent a sample of states is.

    `lags`: rho_1 .. rho_lags are summed (Geyer's initial positive sequence:
    the pairs rho_2m + rho_2m+1, rho_0 = 1, up to the first that is not
    positive); `tau` = 1 + 2 (rho_1 + ... + rho_lags), at least 1;
    `n_effective` = n / tau, the number of independent states with the
    same variance of the mean; `block` = the block length of the moving-block
    bootstrap, :data:`BLOCK_FACTOR` times `lags` but at most a quarter of
    the states (at least four blocks) and at least 1; `widen` = sqrt(tau /
    tau_block), where tau_block = 1 + 2 sum (1 - k / block) rho_k over the
    same lags is what the circular block bootstrap's variance of a mean
    estimates (the Bartlett weights of Kunsch 1989): the factor, at least 1,
    by which its interval is widened about the estimate to make up the
    correlation the blocks cut.
    """

    n: int
    lags: int
    tau: float
    n_effective: float
    block: int
    widen: float


BLOCK_FACTOR = 3
"""Block length over the lags the correlation is measurably positive."""


def dependence(values, rnds=None) -> Dependence:
    """The :class:`Dependence` of the states' outcomes along the cycle.

    >>> dependence([5.0, 5.0, 5.0, 5.0])
    Dependence(n=4, lags=1, tau=1.0, n_effective=4.0, block=1, widen=1.0)
    """
    rho = autocorrelation(values, rnds)
    n = np.shape(values)[-1]
    pairs = rho[: 2 * (rho.size // 2)].reshape(-1, 2).sum(axis=1)
    stop = int(np.argmax(pairs <= 0)) if np.any(pairs <= 0) else pairs.size
    lags = max(0, 2 * stop - 1)
    tau = max(1.0, 1.0 + 2.0 * float(rho[1 : lags + 1].sum()))
    block = max(1, min(n // 4, BLOCK_FACTOR * lags))
    k = np.arange(1, min(lags + 1, block))
    cut = 1.0 + 2.0 * float(((1.0 - k / block) * rho[k]).sum())
    widen = math.sqrt(tau / cut) if 0 < cut < tau else 1.0
    return Dependence(n, lags, tau, n / tau, block, widen)


def block_rows(count: int, block: int, resamples: int, seed: int = 1982) -> np.ndarray:
    """Moving-block (circular) resamples of `count` states in cycle order:
    (resamples, count) indices, each row ceil(count / block) blocks of
    `block` consecutive states from uniform starts, wrapping round, cut to
    `count`.

    >>> block_rows(4, 4, 1, seed=0).tolist()
    [[3, 0, 1, 2]]
    """
    if resamples < 1:
        raise ValueError(f"resamples must be at least 1, not {resamples}")
    block = min(max(1, int(block)), count)
    blocks = (count + block - 1) // block
    starts = np.random.default_rng(seed).integers(0, count, size=(resamples, blocks))
    rows = (starts[:, :, None] + np.arange(block)).reshape(resamples, -1)[:, :count]
    return np.where(rows < count, rows, rows - count)  # below 2 * count: one wrap at most


def block_interval(
    values,
    rnds=None,
    statistic: Statistic = np.median,
    *,
    block: int | None = None,
    resamples: int = RESAMPLES,
    level: float = LEVEL,
    seed: int = 1982,
) -> tuple[float, float]:
    """The moving-block bootstrap's percentile interval of `statistic`.

    As :func:`bootstrap_interval`, but the states are put in cycle order and
    resampled in blocks of neighbours (:func:`block_rows`), so a resample
    keeps the dependence of nearby states. By default the block is the
    measured one (:func:`dependence`) and the interval is widened by its
    `widen`; a `block` given is used as is (1: the iid bootstrap).
    """
    data = along_cycle(values, rnds)
    if data.size == 0:
        raise ValueError("an interval needs at least one value")
    found = dependence(data)
    widen = found.widen if block is None else 1.0
    rows = block_rows(data.shape[-1], found.block if block is None else block, resamples, seed)
    estimate = float(statistic(data.reshape(-1)))
    return _widened(estimate, _percentiles(_estimates(data, rows, statistic), level), widen)


def _percentiles(estimates: np.ndarray, level: float) -> tuple[float, float]:
    tail = (1.0 - level) / 2.0
    low, high = np.quantile(estimates, [tail, 1.0 - tail])
    return float(low), float(high)


def _widened(estimate: float, interval: tuple[float, float], by: float) -> tuple[float, float]:
    """`interval` stretched about `estimate` by the factor `by`."""
    low, high = interval
    return estimate - (estimate - low) * by, estimate + (high - estimate) * by


def evidence(values, rnds=None, statistic: Statistic = np.median) -> dict:
    """A headline figure's evidence, JSON-ready: "n" (states), "n_effective",
    "block" and the block bootstrap's "interval"."""
    data = along_cycle(values, rnds)
    found = dependence(data)
    low, high = block_interval(data, None, statistic)
    return {
        "n": found.n,
        "n_effective": round(found.n_effective, 1),
        "block": found.block,
        "interval": [low, high],
    }


def paired_difference(
    first,
    second,
    rnds=None,
    statistic: Statistic = np.mean,
    *,
    resamples: int = RESAMPLES,
    level: float = LEVEL,
    seed: int = 1982,
) -> dict:
    """The effect of one condition against another on the same states.

    "difference" = statistic(first) - statistic(second); its "interval" is
    the paired moving-block bootstrap (the same resampled states for both,
    the block measured on the per-state differences); "differ" says the
    interval excludes 0. With "n", "n_effective" and "block".

    >>> paired_difference([3.0, 4, 5, 6], [1.0, 1, 1, 1])["difference"]
    3.5
    """
    a = np.asarray(first, dtype=float)
    b = np.asarray(second, dtype=float)
    if a.shape != b.shape or a.size == 0:
        raise ValueError(f"paired values need equal shapes, not {a.shape} and {b.shape}")
    a, b = along_cycle(a, rnds), along_cycle(b, rnds)
    found = dependence(a - b)
    rows = block_rows(a.shape[-1], found.block, resamples, seed)
    estimates = _estimates(a, rows, statistic) - _estimates(b, rows, statistic)
    difference = float(statistic(a.reshape(-1)) - statistic(b.reshape(-1)))
    return {
        **_contrast(difference, _widened(difference, _percentiles(estimates, level), found.widen)),
        "n": found.n,
        "n_effective": round(found.n_effective, 1),
        "block": found.block,
    }


# -- placements as the unit: the cluster bootstrap ------------------------------


def _clusters(values, clusters) -> tuple[np.ndarray, list[np.ndarray]]:
    """The values, flat, and the indices of each cluster's values (clusters
    in sorted order of their labels); one label per value."""
    data = np.asarray(values, dtype=float).reshape(-1)
    labels = np.asarray(clusters).reshape(-1)
    if labels.size != data.size or data.size == 0:
        raise ValueError(f"one cluster label per value: {labels.size} labels, {data.size} values")
    names, which = np.unique(labels, return_inverse=True)
    return data, [np.flatnonzero(which == k) for k in range(names.size)]


def _placement_rows(members: list[np.ndarray], resamples: int, seed: int) -> np.ndarray:
    """(resamples, placements): the placements each resample draws, as many as
    there are, with replacement from a seeded generator."""
    return _draws(np.random.default_rng(seed), len(members), resamples)


def _over_placements(
    data: np.ndarray, members: list[np.ndarray], rows: np.ndarray, statistic: Statistic
) -> np.ndarray:
    """`statistic` of each resample: every value of each placement its row
    draws, in the row's order. The median of values with an order (no NaN, no
    -0.0 beside 0.0) counts draws (:func:`_placement_medians`); the mean and
    median of placements of one size take whole blocks of rows
    (:func:`_each_row`); anything else one resample at a time."""
    if statistic is np.median and _ordered(data):
        return _placement_medians(data, members, rows)
    if len({m.size for m in members}) == 1:
        return _each_row(data, rows, statistic, np.stack(members))
    return np.array([statistic(data[np.concatenate([members[k] for k in row])]) for row in rows])


def _ordered(data: np.ndarray) -> bool:
    """Whether sorting `data` fixes every order statistic's float: no NaN (np.median's
    answer is then NaN) and no -0.0 (equal to 0.0, so either may be picked)."""
    return not (np.isnan(data).any() or (np.signbit(data) & (data == 0)).any())


def _placement_medians(data: np.ndarray, members: list[np.ndarray], rows: np.ndarray):
    """The median of each resample of placements, as np.median gives it: the
    middle value of its draws (the mean of the two middle ones when even)."""
    unit = np.empty(data.size, dtype=np.int64)
    for k, member in enumerate(members):
        unit[member] = k
    order = np.argsort(data, kind="stable")
    values, unit = data[order], unit[order]
    sizes = np.array([member.size for member in members])
    out = np.empty(len(rows))
    for first, stop in _blocks(len(rows), data.size):
        totals = sizes[rows[first:stop]].sum(axis=1)
        low, high = _middles(rows[first:stop], len(members), unit, totals)
        below, above = values[low], values[high]
        out[first:stop] = np.where(totals % 2 == 1, below, (below + above) / 2)
    return out


def _contrast(difference: float, interval: tuple[float, float]) -> dict:
    """A difference's "difference", "interval" and "differ" (the interval excludes 0)."""
    low, high = interval
    return {"difference": difference, "interval": [low, high], "differ": bool(low > 0 or high < 0)}


def cluster_interval(
    values,
    clusters,
    statistic: Statistic = np.median,
    *,
    resamples: int = RESAMPLES,
    level: float = LEVEL,
    seed: int = 1982,
) -> dict:
    """The cluster bootstrap: a claim over placements resampled by placement.

    `clusters` labels each value with its placement (a goal, a test); a
    resample draws as many placements as there are, with replacement, and
    takes `statistic` of every value of the placements drawn; the interval
    is its percentile interval. JSON-ready: "estimate", "interval",
    "clusters" (how many placements: the n of the claim).

    >>> cluster_interval([1, 1, 5, 5], [0, 0, 1, 1], np.mean, resamples=200, seed=0)
    {'estimate': 3.0, 'interval': [1.0, 5.0], 'clusters': 2}
    """
    data, members = _clusters(values, clusters)
    rows = _placement_rows(members, resamples, seed)
    estimates = _over_placements(data, members, rows, statistic)
    return {
        "estimate": float(statistic(data)),
        "interval": list(_percentiles(estimates, level)),
        "clusters": len(members),
    }


def cluster_difference(
    first,
    second,
    clusters,
    statistic: Statistic = np.mean,
    *,
    resamples: int = RESAMPLES,
    level: float = LEVEL,
    seed: int = 1982,
) -> dict:
    """One condition against another on the same values, by placement.

    "difference" = statistic(first) - statistic(second), its cluster
    bootstrap "interval" (the same placements drawn for both), "differ"
    where it excludes 0; "lower_in" counts the placements where `first`'s
    statistic is below `second`'s, of "clusters", and "sign_test_p" is the
    exact sign test over the placements.

    >>> found = cluster_difference([1, 2, 3, 4], [2, 3, 3, 3], [0, 0, 1, 1], resamples=50)
    >>> found["difference"], found["lower_in"], found["clusters"], found["sign_test_p"]
    (-0.25, 1, 2, 1.0)
    """
    a = np.asarray(first, dtype=float).reshape(-1)
    b = np.asarray(second, dtype=float).reshape(-1)
    if a.shape != b.shape:
        raise ValueError(f"paired values need equal shapes, not {a.shape} and {b.shape}")
    _, members = _clusters(a, clusters)
    rows = _placement_rows(members, resamples, seed)
    estimates = _over_placements(a, members, rows, statistic) - _over_placements(
        b, members, rows, statistic
    )
    each_a = [float(statistic(a[m])) for m in members]
    each_b = [float(statistic(b[m])) for m in members]
    return {
        **_contrast(float(statistic(a) - statistic(b)), _percentiles(estimates, level)),
        "lower_in": int(sum(x < y for x, y in zip(each_a, each_b, strict=True))),
        "clusters": len(members),
        "sign_test_p": paired_sign_test(each_a, each_b),
    }


# -- independent runs, unpaired ---------------------------------------------------


def unpaired_difference(
    first,
    second,
    statistic: Statistic = np.mean,
    *,
    resamples: int = RESAMPLES,
    level: float = LEVEL,
    seed: int = 1982,
) -> dict:
    """Two conditions on runs that share nothing: statistic(first) -
    statistic(second), its bootstrap "interval" (each sample resampled on
    its own), "differ" where it excludes 0, and the two-sided
    Mann-Whitney "mann_whitney_p" (normal approximation with the ties'
    correction; 1 where every value is tied), "n" of each.

    >>> found = unpaired_difference([5.0, 6, 7], [1.0, 2, 3], resamples=200)
    >>> found["difference"], found["differ"], found["n"]
    (4.0, True, [3, 3])
    """
    a = np.asarray(first, dtype=float).reshape(-1)
    b = np.asarray(second, dtype=float).reshape(-1)
    if a.size == 0 or b.size == 0:
        raise ValueError("an unpaired difference needs values on both sides")
    rng = np.random.default_rng(seed)
    rows_a = _draws(rng, a.size, resamples)
    rows_b = _draws(rng, b.size, resamples)
    estimates = _each_row(a, rows_a, statistic) - _each_row(b, rows_b, statistic)
    return {
        **_contrast(float(statistic(a) - statistic(b)), _percentiles(estimates, level)),
        "mann_whitney_p": mann_whitney(a, b),
        "n": [int(a.size), int(b.size)],
    }


def mann_whitney(first, second) -> float:
    """The two-sided Mann-Whitney U test's p-value, by the normal
    approximation with the tie correction (mid-ranks).

    >>> round(mann_whitney([1, 2, 3, 4, 5], [6, 7, 8, 9, 10]), 4)
    0.0122
    >>> mann_whitney([1, 1], [1, 1]), mann_whitney([3], []), mann_whitney([], [])
    (1.0, 1.0, 1.0)
    """
    a = np.asarray(first, dtype=float).reshape(-1)
    b = np.asarray(second, dtype=float).reshape(-1)
    n1, n2 = a.size, b.size
    both = np.concatenate([a, b])
    values, inverse, counts = np.unique(both, return_inverse=True, return_counts=True)
    ends = np.cumsum(counts)
    ranks = (ends - (counts - 1) / 2.0)[inverse]
    u = float(ranks[:n1].sum()) - n1 * (n1 + 1) / 2.0
    n = n1 + n2
    ties = float((counts**3 - counts).sum())
    variance = n1 * n2 / 12.0 * ((n + 1) - ties / (n * (n - 1))) if n > 1 else 0.0
    if variance <= 0:
        return 1.0
    z = (abs(u - n1 * n2 / 2.0) - 0.5) / math.sqrt(variance)
    return min(1.0, math.erfc(max(z, 0.0) / math.sqrt(2.0)))


# -- exact intervals for shares ---------------------------------------------------


def share_interval(successes: float, trials: float, level: float = LEVEL) -> tuple[float, float]:
    """The Clopper-Pearson interval of a share: `successes` of `trials`.

    The bounds are beta quantiles (lower: Beta(x, n - x + 1) at (1 - level)/2,
    upper: Beta(x + 1, n - x) at (1 + level)/2; 0 and 1 at x = 0 and x = n).
    The counts may be fractional (a share of `n_effective` states).

    >>> [round(v, 4) for v in share_interval(2, 2)]
    [0.1581, 1.0]
    """
    x, n = float(successes), float(trials)
    if not (n > 0 and 0 <= x <= n):
        raise ValueError(f"a share needs 0 <= successes <= trials, trials > 0: {x:g} of {n:g}")
    tail = (1.0 - level) / 2.0
    low = 0.0 if x == 0 else _beta_quantile(tail, x, n - x + 1)
    high = 1.0 if x == n else _beta_quantile(1.0 - tail, x + 1, n - x)
    return low, high


def share_evidence(flags, rnds=None) -> dict:
    """A share over states, JSON-ready: "share", "n", "n_effective" and the
    Clopper-Pearson "interval" at n_effective states (the share of them)."""
    data = along_cycle(np.asarray(flags, dtype=bool), rnds)
    found = dependence(data)
    p = share(data)
    return {
        "share": p,
        "n": found.n,
        "n_effective": round(found.n_effective, 1),
        "interval": list(share_interval(p * found.n_effective, found.n_effective)),
    }


def _beta_quantile(q: float, a: float, b: float) -> float:
    """The q quantile of Beta(a, b), by bisection on :func:`_beta_cdf`."""
    low, high = 0.0, 1.0
    for _ in range(100):
        middle = (low + high) / 2
        if _beta_cdf(middle, a, b) < q:
            low = middle
        else:
            high = middle
    return (low + high) / 2


def _beta_cdf(x: float, a: float, b: float) -> float:
    """The regularized incomplete beta function I_x(a, b), by its continued
    fraction (Numerical Recipes' betai), on the side where it converges;
    0 < x < 1 (the bisection never asks for an end)."""
    front = math.exp(
        math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b) + a * math.log(x) + b * math.log1p(-x)
    )
    if x < (a + 1.0) / (a + b + 2.0):
        return front * _beta_fraction(x, a, b) / a
    return 1.0 - front * _beta_fraction(1.0 - x, b, a) / b


def _beta_fraction(x: float, a: float, b: float) -> float:
    """The continued fraction of I_x(a, b), by Lentz's method."""
    tiny = 1e-300
    c, d = 1.0, 1.0 / _nonzero(1.0 - (a + b) * x / (a + 1.0), tiny)
    h = d
    for m in range(1, 100_000):
        for aa in (
            m * (b - m) * x / ((a + 2 * m - 1) * (a + 2 * m)),
            -(a + m) * (a + b + m) * x / ((a + 2 * m) * (a + 2 * m + 1)),
        ):
            d = 1.0 / _nonzero(1.0 + aa * d, tiny)
            c = _nonzero(1.0 + aa / c, tiny)
            h *= d * c
        if abs(d * c - 1.0) < 1e-15:
            break
    return h


def _nonzero(v: float, tiny: float) -> float:
    return tiny if abs(v) < tiny else v
