"""The resampled statistics as asn.experiments.measures computed them one resample at a
time, before they were taken a block of resamples at once: the reference the vectorised
ones are held equal to, float for float. Each takes what the module's function of the
same name without `reference_` takes and returns what it returned (the estimates, one
per resample; block_rows' indices)."""

import numpy as np

BLOCK = 256


def _counts(rows, count):
    for first in range(0, len(rows), BLOCK):
        block = rows[first : first + BLOCK]
        offsets = (np.arange(len(block))[:, None] * count + block).reshape(-1)
        yield first, np.bincount(offsets, minlength=len(block) * count).reshape(len(block), count)


def _medians(data, rows):
    count = data.shape[-1]
    flat = data.reshape(-1)
    order = np.argsort(flat, kind="stable")
    values, state = flat[order], order % count
    total = flat.size
    ranks = [total // 2, total // 2] if total % 2 else [total // 2 - 1, total // 2]
    out = np.empty(len(rows))
    for first, counts in _counts(rows, count):
        for k, draws in enumerate(counts):
            passed = np.cumsum(draws[state])
            low, high = np.searchsorted(passed, np.array(ranks) + 1)
            out[first + k] = (values[low] + values[high]) / 2
    return out


def _means(data, rows):
    sums = data.reshape(-1, data.shape[-1]).sum(axis=0)
    out = np.empty(len(rows))
    for first in range(0, len(rows), BLOCK):
        out[first : first + BLOCK] = sums[rows[first : first + BLOCK]].sum(axis=1) / data.size
    return out


def reference_estimates(data, rows, statistic):
    """bootstrap_interval's, block_interval's and paired_difference's resamples."""
    if statistic is np.median:
        return _medians(data, rows)
    if statistic is np.mean:
        return _means(data, rows)
    return np.array([statistic(data[..., row].reshape(-1)) for row in rows], dtype=float)


def reference_over_placements(data, members, rows, statistic):
    """cluster_interval's and each side of cluster_difference's resamples."""
    return np.array([statistic(data[np.concatenate([members[k] for k in row])]) for row in rows])


def reference_each_row(values, rows, statistic):
    """Each side of unpaired_difference's resamples."""
    return np.array([statistic(values[row]) for row in rows])


def reference_block_rows(count, block, resamples, seed=1982):
    """block_rows' indices, wrapped by a remainder."""
    block = min(max(1, int(block)), count)
    blocks = (count + block - 1) // block
    starts = np.random.default_rng(seed).integers(0, count, size=(resamples, blocks))
    rows = (starts[:, :, None] + np.arange(block)) % count
    return rows.reshape(resamples, -1)[:, :count]
