"""Dependence along RND's cycle: the autocorrelation, n_effective, the block
bootstrap, paired differences and exact share intervals, by hand and from
the batch engine's runs."""

import math

import numpy as np
import pytest

from asn.census import learn
from asn.census.states import cycle_position, cycle_states, spread_states
from asn.experiments.common import CONFIG_1982, distance, make_batch
from asn.experiments.measures import (
    Dependence,
    along_cycle,
    autocorrelation,
    block_interval,
    block_rows,
    bootstrap_interval,
    dependence,
    evidence,
    paired_difference,
    paired_sign_test,
    share_evidence,
    share_interval,
)


# -- the autocorrelation and n_effective, by hand ---------------------------------
def test_the_autocorrelation_by_hand():
    # x - mean = (-1, 1, -1, 1): c_0 = 4, c_1 = -4, c_2 = 4 round the cycle
    assert autocorrelation([1, 2, 1, 2]).tolist() == [1.0, -1.0, 1.0]
    # x - mean = (-3, -1, 1, 3): c_0 = 20, c_1 = 3 - 1 + 3 - 9 = -4, c_2 = -3 - 3 - 3 - 3
    assert autocorrelation([0, 2, 4, 6]) == pytest.approx([1.0, -0.2, -0.6])
    assert autocorrelation([0, 2, 4, 6], lags=1) == pytest.approx([1.0, -0.2])
    assert autocorrelation([0, 2, 4, 6], lags=10) == pytest.approx([1.0, -0.2, -0.6, -0.2])
    assert len(autocorrelation(np.arange(9.0))) == 5  # lags to n // 2 by default
    for nothing in ([], np.zeros((2, 0))):
        with pytest.raises(ValueError, match="at least one state"):
            dependence(nothing)
    assert autocorrelation([5, 5, 5]).tolist() == [1.0, 0.0]
    assert autocorrelation([5, 5, 5], lags=10).tolist() == [1.0, 0.0, 0.0]
    assert autocorrelation([0.1] * 7).tolist() == [1.0, 0.0, 0.0, 0.0]


def test_a_state_s_outcome_is_its_runs_mean():
    runs = np.array([[0, 2, 4, 6], [2, 4, 6, 8]])
    assert autocorrelation(runs) == pytest.approx(autocorrelation([1, 3, 5, 7]))


def test_the_states_are_ordered_along_the_cycle_not_by_value():
    states = cycle_states(8)
    order = np.argsort(cycle_position(states))
    values = np.arange(8.0)[np.argsort(order)]  # 0..7 along the cycle
    assert along_cycle(values, states).tolist() == list(range(8))
    assert autocorrelation(values, states)[1] == pytest.approx(autocorrelation(np.arange(8.0))[1])
    with pytest.raises(ValueError, match="one RND state per value: 7 states, 8 values"):
        along_cycle(values, states[:7])
    runs = np.stack([values, 2 * values])  # two runs a state, states on the last axis
    assert along_cycle(runs, states.tolist()).tolist() == [list(range(8)), list(range(0, 16, 2))]
    with pytest.raises(ValueError, match="7 states, 8 values"):
        along_cycle(runs, states[:7].tolist())


def test_a_smooth_sample_has_few_effective_states_and_noise_has_all():
    smooth = np.sin(np.linspace(0, 2 * np.pi, 400, endpoint=False))
    found = dependence(smooth)
    assert found.n == 400 and found.n_effective < 40 and found.block > 20
    noise = np.random.default_rng(1).standard_normal(4000)
    found = dependence(noise)
    assert found.n_effective > 0.85 * 4000 and found.block <= 15
    alternating = dependence(np.tile([1.0, -1.0], 50))  # rho_1 = -1: no pair positive
    assert (alternating.lags, alternating.block, alternating.n_effective) == (0, 1, 100)
    # three states: rho = 1, -1/2 (the only pair, 1/2, positive): lag 1 summed
    three = dependence([1.0, 2.0, 4.0])
    assert (three.lags, three.tau, three.block) == (1, 1.0, 1)
    # a constant: pairs 1, 0, ...: the sequence stops at the first zero
    assert dependence([5.0] * 40) == Dependence(40, 1, 1.0, 40.0, 3, 1.0)


def test_the_block_is_at_most_a_quarter_of_the_states():
    wave = np.sin(np.linspace(0, 2 * np.pi, 40, endpoint=False))
    found = dependence(wave)
    assert found.lags >= 5 and found.block == 10


def test_the_widening_by_hand():
    x = np.random.default_rng(12).standard_normal(3000)
    x = np.convolve(x, np.ones(4), mode="same")
    found = dependence(x)
    rho = autocorrelation(x)
    k = np.arange(1, found.lags + 1)
    assert found.block > found.lags
    cut = 1 + 2 * ((1 - k / found.block) * rho[k]).sum()
    assert found.widen == pytest.approx(np.sqrt(found.tau / cut))
    assert found.widen > 1.05


def test_n_effective_is_n_over_tau_with_geyer_s_truncation():
    # rho = 1, 0.5, 0.25, -0.1, -0.2, ...: pairs 1.5, 0.15, then not positive
    x = np.random.default_rng(2).standard_normal(3000)
    x = np.convolve(x, [1, 1, 1], mode="same")  # rho_1 2/3, rho_2 1/3, then 0
    found = dependence(x)
    rho = autocorrelation(x)
    pairs = rho[0::2][: len(rho[1::2])] + rho[1::2]
    stop = int(np.argmax(pairs <= 0))
    assert found.lags == 2 * stop - 1
    assert found.tau == pytest.approx(1 + 2 * rho[1 : found.lags + 1].sum())
    assert found.n_effective == pytest.approx(3000 / found.tau)
    assert 2.6 < found.tau < 3.4  # 1 + 2 (2/3 + 1/3) = 3
    assert found.block == 3 * found.lags


# -- the block bootstrap -------------------------------------------------------------
def test_block_rows_are_runs_of_neighbours_round_the_cycle():
    rows = block_rows(10, 4, 50, seed=3)
    assert rows.shape == (50, 10)
    steps = np.diff(rows, axis=1) % 10
    # within a block each state is the next; blocks start at 0, 4, 8
    assert (steps[:, [0, 1, 2, 4, 5, 6, 8]] == 1).all()
    assert block_rows(4, 4, 1, seed=0).tolist() == [[3, 0, 1, 2]]
    assert block_rows(5, 9, 2).shape == (2, 5)  # a block no longer than the states
    assert block_rows(5, 0, 3).tolist() == block_rows(5, 1, 3).tolist()  # at least one state
    assert block_rows(10, 3, 4).tolist() == block_rows(10, 3, 4, seed=1982).tolist()
    with pytest.raises(ValueError, match="resamples must be at least 1, not 0"):
        block_rows(5, 1, 0)


def test_block_one_is_the_iid_bootstrap():
    values = np.random.default_rng(4).standard_normal(50)
    for statistic in (np.median, np.mean):
        got = block_interval(values, None, statistic, block=1)
        assert got == pytest.approx(bootstrap_interval(values, statistic))


def test_the_block_interval_is_wider_where_neighbours_agree():
    x = np.random.default_rng(5).standard_normal(1000)
    smooth = np.convolve(np.tile(x, 2), np.ones(10) / 10, mode="same")[500:1500]
    iid = bootstrap_interval(smooth, np.mean)
    blocks = block_interval(smooth, None, np.mean)
    assert blocks[0] < iid[0] < iid[1] < blocks[1]
    assert (blocks[1] - blocks[0]) > 2 * (iid[1] - iid[0])
    with pytest.raises(ValueError, match="at least one value"):
        block_interval([])


def test_a_state_s_runs_are_resampled_together_in_blocks():
    x = np.random.default_rng(14).standard_normal((2, 80))
    # the median of all 160 values, each resample 80 states with both their runs
    got = block_interval(x, None, np.median, block=4)
    rows = block_rows(80, 4, 2000)
    medians = [np.median(x[:, row]) for row in rows]
    assert got == pytest.approx(tuple(np.quantile(medians, [0.025, 0.975])))


def test_the_measured_block_widens_about_the_estimate():
    x = np.random.default_rng(6).standard_normal(2000)
    x = np.convolve(x, np.ones(5), mode="same")
    found = dependence(x)
    assert found.widen > 1
    low, high = block_interval(x, None, np.mean, block=found.block)
    wide_low, wide_high = block_interval(x, None, np.mean)
    m = x.mean()
    assert m - wide_low == pytest.approx((m - low) * found.widen)
    assert wide_high - m == pytest.approx((high - m) * found.widen)


def test_evidence_gives_n_n_effective_block_and_interval():
    x = np.convolve(np.random.default_rng(7).standard_normal(600), np.ones(3), mode="same")
    got = evidence(x)
    found = dependence(x)
    assert found.n_effective % 1 and got["n_effective"] != round(found.n_effective)
    assert got == {
        "n": 600,
        "n_effective": round(found.n_effective, 1),
        "block": found.block,
        "interval": list(block_interval(x)),
    }


# -- paired differences ----------------------------------------------------------------
def test_the_paired_difference_by_hand():
    got = paired_difference([3.0, 4, 5, 6], [1.0, 1, 1, 1])
    assert got["difference"] == 3.5 and got["differ"] is True
    assert got["interval"][0] < 3.5 < got["interval"][1]
    level = paired_difference([1.0, 2, 3, 4], [1.0, 2, 3, 4])
    assert level["interval"] == [0.0, 0.0] and level["differ"] is False
    below = paired_difference([1.0, 1, 1, 1], [3.0, 4, 5, 6])
    assert below["difference"] == -3.5 and below["differ"] is True
    medians = paired_difference([1.0, 2, 9], [0.0, 0, 0], statistic=np.median)
    assert medians["difference"] == 2.0


def test_the_paired_difference_resamples_the_same_states_for_both():
    # the conditions vary a lot from state to state, their difference barely:
    # unpaired intervals overlap, the paired one excludes 0
    base = np.random.default_rng(8).standard_normal(400) * 10
    got = paired_difference(base + 0.3, base)
    assert got["difference"] == pytest.approx(0.3) and got["differ"] is True
    assert paired_difference(base, base + 0.3)["differ"] is True  # a small effect below 0
    smooth = np.convolve(base, np.ones(3), mode="same")
    found = paired_difference(smooth, base)
    assert found["n_effective"] == round(dependence(smooth - base).n_effective, 1)
    assert found["n_effective"] % 1 and found["block"] == dependence(smooth - base).block
    assert got["interval"][1] - got["interval"][0] < 1e-9 + 0.0
    noisy = base + np.random.default_rng(9).standard_normal(400)
    assert paired_difference(noisy, base)["differ"] is False


def test_paired_values_must_pair():
    for first, second in (([[1, 2]], [1, 2]), ([1, 2], [1, 2, 3]), ([], [])):
        with pytest.raises(ValueError, match="equal shapes"):
            paired_difference(first, second)


def test_the_sign_test_refuses_a_row_against_a_vector():
    with pytest.raises(ValueError, match=r"equal shapes, not \(1, 2\) and \(2,\)"):
        paired_sign_test([[1, 2]], [1, 2])


# -- exact intervals for shares ------------------------------------------------------------
def _binomial_cdf(k: int, n: int, p: float) -> float:
    return sum(math.comb(n, i) * p**i * (1 - p) ** (n - i) for i in range(k + 1))


def _bisect(f, target: float) -> float:
    """The p in 0..1 where the decreasing f(p) crosses target."""
    low, high = 0.0, 1.0
    for _ in range(80):
        middle = (low + high) / 2
        low, high = (middle, high) if f(middle) > target else (low, middle)
    return (low + high) / 2


def _clopper_pearson_by_hand(x: int, n: int) -> tuple[float, float]:
    """The exact interval from its definition: P(X >= x | low) = 0.025,
    P(X <= x | high) = 0.025, by the binomial sums and bisection."""
    low = 0.0 if x == 0 else _bisect(lambda p: -(1 - _binomial_cdf(x - 1, n, p)), -0.025)
    high = 1.0 if x == n else _bisect(lambda p: _binomial_cdf(x, n, p), 0.025)
    return low, high


# (successes, trials, the bounds in closed form where there is one)
SHARES = [
    (0, 2, (0.0, 1 - 0.025**0.5)),  # [0, 0.842]
    (2, 2, (0.025**0.5, 1.0)),  # [0.158, 1], not [1, 1]
    (19, 30, None),  # [0.439, 0.801]
    (1, 1, (0.025, 1.0)),
    (0, 10, (0.0, 1 - 0.025**0.1)),
]


@pytest.mark.parametrize("x, n, closed", SHARES)
def test_exact_share_intervals(x, n, closed):
    got = share_interval(x, n)
    assert got == pytest.approx(_clopper_pearson_by_hand(x, n), abs=1e-9)
    if closed is not None:
        assert got == pytest.approx(closed, abs=1e-9)


def test_19_of_30_as_published():
    low, high = share_interval(19, 30)
    assert (round(low, 3), round(high, 3)) == (0.439, 0.801)


def test_share_intervals_of_large_and_fractional_counts():
    low, high = share_interval(32768, 65536)
    assert 0.496 < low < 0.5 < high < 0.504
    half = share_interval(1.5, 3)
    assert half[0] < 0.5 < half[1] and half[0] == pytest.approx(1 - half[1])
    assert share_interval(5, 10, level=0.5)[0] > share_interval(5, 10)[0]
    for x, n in ((3, 2), (-1, 2), (0, 0)):
        with pytest.raises(ValueError, match="0 <= successes <= trials"):
            share_interval(x, n)


def test_a_share_over_states_at_n_effective():
    flags = np.random.default_rng(10).random(400) < 0.3
    got = share_evidence(flags)
    found = dependence(flags)
    assert got["share"] == flags.mean() and got["n"] == 400
    assert got["interval"] == list(
        share_interval(flags.mean() * found.n_effective, found.n_effective)
    )
    runs = np.repeat(flags[None], 2, axis=0)  # two runs a state, alike
    smooth = np.convolve(flags, np.ones(3), mode="same") > 1
    found = dependence(smooth)
    assert found.n_effective % 1
    assert share_evidence(smooth)["n_effective"] == round(found.n_effective, 1)
    assert share_evidence(runs)["n"] == 400


# -- from the batch engine's runs ----------------------------------------------------------------
def _learned_distance(rnds, steps):
    b = make_batch(rnds, CONFIG_1982)
    learn(b, steps)
    return distance(b.position, b.goal)


def test_the_listing_s_states_are_few_effective_at_16384():
    rnds = spread_states(16384)
    d = _learned_distance(rnds, 2000)
    found = dependence(d, rnds)
    assert found.n_effective < 0.1 * 16384  # about 566 of 16,384
    shuffled = dependence(np.random.default_rng(11).permutation(d))
    assert shuffled.n_effective > 0.85 * 16384  # the same outcomes, neighbours unrelated


def test_states_far_apart_on_the_cycle_are_nearly_independent():
    rnds = cycle_states(128)  # 512 draws apart: 21 steps of the session
    d = _learned_distance(rnds, 2000)
    assert dependence(d, rnds).n_effective > 0.7 * 128


def test_the_experiments_interval_takes_the_block_bootstrap_with_states():
    from asn.experiments.common import interval

    states = cycle_states(64)
    x = np.random.default_rng(13).standard_normal(64)
    assert interval(x) == list(bootstrap_interval(x))
    assert interval(x, np.mean, states) == evidence(x, states, np.mean)["interval"]
    ordered = along_cycle(x, states)
    assert interval(x, rnds=states) == list(block_interval(ordered))


def test_the_paired_difference_orders_the_states_along_the_cycle():
    states = cycle_states(64)
    order = np.argsort(cycle_position(states))
    rng = np.random.default_rng(15)
    a, b = rng.standard_normal((2, 64)), rng.standard_normal((2, 64))  # two runs a state
    got = paired_difference(a, b, states)
    assert got == paired_difference(a[:, order], b[:, order], seed=1982)
    assert got["n"] == 64 and got["difference"] == pytest.approx(a.mean() - b.mean())
    assert got["interval"] != paired_difference(a, b)["interval"]  # in value order


def test_a_paired_difference_resamples_the_states_of_every_run():
    """(runs, states): the states are the last axis, one run is the states' row."""
    rng = np.random.default_rng(4)
    a, b = rng.normal(size=12), rng.normal(size=12)
    assert paired_difference(a[None, :], b[None, :]) == paired_difference(a, b)
    low, high = paired_difference(a[None, :], b[None, :])["interval"]
    assert low < high  # the states resampled, not the one run
