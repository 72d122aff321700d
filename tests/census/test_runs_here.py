"""A job left to choose its workers starts here below POOL_THRESHOLD machine-steps, and
sends the tasks left to a fresh pool once POOL_SECONDS have gone; from the threshold it
starts on the pool; asked for workers, it gets them; the results are the same wherever
the tasks run (asn.census.runners.starts_here, execute)."""

import os
import time

import numpy as np
import pytest

from asn.census import APPENDIX_A, runners
from asn.census.session import TAIL
from asn.core.config import Config
from asn.experiments import common

T = runners.POOL_THRESHOLD

# (workers, machine-steps, starts here)
CHOICES = [
    (None, T - 1, True),
    (None, T, False),
    (None, 0, True),
    (2, 10, False),  # asked for two: two, however small
    (1, 10, False),  # one worker runs here anyway, before the threshold is asked
]


@pytest.fixture
def two_cores(monkeypatch):
    real = runners.worker_count
    monkeypatch.setattr(runners, "worker_count", lambda w: 2 if w is None else real(w))


@pytest.mark.parametrize("workers, cost, here", CHOICES)
def test_the_threshold_picks_as_documented(workers, cost, here):
    assert runners.starts_here(workers, cost) is here


def _pid(task):
    time.sleep(task)
    return {"pid": os.getpid(), "task": task}


# (each task's machine-steps, its seconds, POOL_SECONDS, which of four run here)
PLACES = [
    (T // 4 - 1, 0.0, 60.0, [True] * 4),  # small and quick: all here
    (T // 4, 0.0, 60.0, [False] * 4),  # at the threshold: all on the pool
    (T // 4 - 1, 0.05, 0.0, [False] * 4),  # no time to spend here: the pool
    (T // 4 - 1, 0.2, 0.3, [True, True, False, False]),  # here until 0.3 s have gone
    (T // 4 - 1, 0.2, 0.5, [True] * 4),  # three here, and the last is one task
]


@pytest.mark.parametrize("cost, seconds, quick, here", PLACES)
def test_execute_runs_where_the_threshold_and_the_clock_say(
    two_cores, monkeypatch, cost, seconds, quick, here
):
    monkeypatch.setattr(runners, "POOL_SECONDS", quick)
    told = []
    results = runners.execute(_pid, [seconds] * 4, [cost] * 4, progress=lambda d, t: told.append(d))
    assert [r["task"] for r in results] == [seconds] * 4
    assert [r["pid"] == os.getpid() for r in results] == here
    assert told[-1] == 4 * cost and len(told) == 4


def test_refused_workers_are_refused_whatever_the_cost():
    with pytest.raises(ValueError, match="workers must be at least 1"):
        runners.execute(_pid, [1, 2], [1, 1], workers=0)


@pytest.mark.parametrize("threshold, quick", [(0, 60.0), (10**12, 60.0), (10**12, 0.001)])
def test_here_or_on_the_pool_the_results_are_the_same(two_cores, threshold, quick, monkeypatch):
    session = APPENDIX_A.replace(learn_steps=(20, 60), frozen_steps=TAIL)
    configs = [Config(), Config(goal_inputs=True)]
    states = common.states(5)
    want = common.sessions(configs, states, session=session, workers=1, chunk=2, curve_every=20)
    monkeypatch.setattr(runners, "POOL_THRESHOLD", threshold)
    monkeypatch.setattr(runners, "POOL_SECONDS", quick)
    seen = []
    monkeypatch.setattr(runners, "_pool", _spy(runners._pool, seen))
    got = common.sessions(configs, states, session=session, chunk=2, curve_every=20)
    assert bool(seen) is (threshold == 0 or quick < 1)  # a pool unless all ran here
    for mine, theirs in zip(got, want, strict=True):
        assert mine.keys() == theirs.keys()
        assert all(np.array_equal(mine[k], theirs[k]) for k in mine)


def _spy(pool, seen):
    def made(*args):
        seen.append(args)
        return pool(*args)

    return made


@pytest.mark.parametrize("tasks, here", [(1, True), (2, False)])
def test_one_task_runs_here_whatever_it_costs_and_two_share_the_pool(tasks, here):
    results = runners.execute(_pid, [0.0] * tasks, [10 * T] * tasks, workers=2)
    assert [r["pid"] == os.getpid() for r in results] == [here] * tasks
