"""A job left to choose its workers runs here below POOL_THRESHOLD machine-steps and on
a fresh pool from it; asked for workers, it gets them; the results are the same either way
(asn.census.runners.runs_here, execute)."""

import os

import numpy as np
import pytest

from asn.census import APPENDIX_A, runners
from asn.census.session import TAIL
from asn.core.config import Config
from asn.experiments import common

T = runners.POOL_THRESHOLD

# (workers, tasks, machine-steps, here): on two cores
CHOICES = [
    (None, 8, T - 1, True),
    (None, 8, T, False),
    (None, 8, 0, True),
    (None, 1, 10 * T, True),  # one task: nothing to share
    (None, 2, 10 * T, False),
    (2, 8, 10, False),  # asked for two: two, however small
    (1, 8, 10 * T, True),
    (3, 1, 10, True),
]


@pytest.fixture
def two_cores(monkeypatch):
    real = runners.worker_count
    monkeypatch.setattr(runners, "worker_count", lambda w: 2 if w is None else real(w))


@pytest.mark.parametrize("workers, tasks, cost, here", CHOICES)
def test_the_threshold_picks_as_documented(two_cores, workers, tasks, cost, here):
    assert runners.runs_here(workers, tasks, cost) is here


def _pid(task):
    return {"pid": os.getpid(), "task": task}


@pytest.mark.parametrize("cost, here", [(T // 4 - 1, True), (T // 4, False)])
def test_execute_runs_where_the_threshold_says(two_cores, cost, here):
    results = runners.execute(_pid, [1, 2, 3, 4], [cost] * 4)
    assert [r["task"] for r in results] == [1, 2, 3, 4]
    assert all((r["pid"] == os.getpid()) is here for r in results)


def test_refused_workers_are_refused_whatever_the_cost():
    with pytest.raises(ValueError, match="workers must be at least 1"):
        runners.execute(_pid, [1, 2], [1, 1], workers=0)


@pytest.mark.parametrize("threshold", [0, 10**12])
def test_here_or_on_the_pool_the_results_are_the_same(two_cores, threshold, monkeypatch):
    session = APPENDIX_A.replace(learn_steps=(20, 60), frozen_steps=TAIL)
    configs = [Config(), Config(goal_inputs=True)]
    states = common.states(5)
    want = common.sessions(configs, states, session=session, workers=1, chunk=2, curve_every=20)
    monkeypatch.setattr(runners, "POOL_THRESHOLD", threshold)
    seen = []
    monkeypatch.setattr(runners, "_pool", _spy(runners._pool, seen))
    got = common.sessions(configs, states, session=session, chunk=2, curve_every=20)
    assert bool(seen) is (threshold == 0)  # a pool only below no threshold
    for mine, theirs in zip(got, want, strict=True):
        assert mine.keys() == theirs.keys()
        assert all(np.array_equal(mine[k], theirs[k]) for k in mine)


def _spy(pool, seen):
    def made(*args):
        seen.append(args)
        return pool(*args)

    return made
