"""summarize() on a census written by hand: what each count counts."""

import numpy as np
import pytest

from asn.census.session import APPENDIX_A
from asn.census.summary import summarize

SESSION = APPENDIX_A.replace(learn_steps=(10,), frozen_starts=((1, 2, 3),), frozen_steps=8)


def census(payoffs, periods):
    """A census of len(payoffs) runs, one learning row and one frozen start."""
    n = len(payoffs)
    return {
        "rnd": np.arange(n),
        "learn_steps": np.array([10]),
        "payoff": np.array([payoffs]),
        "position": np.zeros((1, n, 3), dtype=int),
        "frozen_period": np.array([periods]),
        "frozen_end": np.zeros((1, n, 3), dtype=int),
        "frozen_payoff": np.array([payoffs]),
    }


def test_at_the_goal_counts_payoff_0_only():
    summary = summarize(census([0, 1, 0, 2, 4], [1] * 5), SESSION, reference=0)
    assert summary["learn"][0]["at_goal"] == 2


@pytest.mark.parametrize(
    "periods, counts",
    [
        ([1, 2, 3, 0, 1, 4, 8], (2, 1, 3, 1)),  # period 3 is a cycle, as 4 and 8 are
        ([3, 3, 3], (0, 0, 3, 0)),
        ([0, 2, 2], (0, 2, 0, 1)),
    ],
)
def test_each_frozen_run_counted_by_its_period(periods, counts):
    summary = summarize(census([5] * len(periods), periods), SESSION, reference=0)
    frozen = summary["frozen"][0]
    assert (
        frozen["stopped"],
        frozen["oscillating"],
        frozen["cycle"],
        frozen["unsettled"],
    ) == counts
