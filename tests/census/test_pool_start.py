"""A local pool's workers start warm: the warm-up runs once, here, and forked
workers inherit it; where they do not fork, each runs it as it starts. The
census is the same on one worker and on two, warm or not."""

import os
import sys
import threading

import numpy as np
import pytest

from asn.census import APPENDIX_A, runners
from asn.census.session import TAIL
from asn.core.config import Config

WARMED = []  # what the warm-up did in this process


def _warm():
    WARMED.append(os.getpid())


def _what_the_worker_saw(task):
    return {"pid": os.getpid(), "warmed": list(WARMED), "task": task}


@pytest.fixture(autouse=True)
def _clean():
    WARMED.clear()
    yield
    WARMED.clear()


def test_forked_workers_inherit_the_warm_up_done_here_once(monkeypatch):
    monkeypatch.setattr(runners.threading, "active_count", lambda: 1)  # whatever else ran
    assert runners.pool_context() is not None  # on Linux
    results = runners.execute(_what_the_worker_saw, [1, 2, 3], [1, 1, 1], workers=2, warm=_warm)
    assert WARMED == [os.getpid()]  # once, here
    assert [r["task"] for r in results] == [1, 2, 3]
    assert all(r["warmed"] == [os.getpid()] for r in results)  # inherited, not run again
    assert all(r["pid"] != os.getpid() for r in results)


def test_workers_not_forked_each_warm_up_as_they_start(monkeypatch):
    monkeypatch.setattr(runners, "pool_context", lambda: None)
    results = runners.execute(_what_the_worker_saw, [1, 2, 3], [1, 1, 1], workers=2, warm=_warm)
    assert WARMED == []  # not here
    assert all(r["warmed"] == [r["pid"]] for r in results)  # in each worker, once


def test_one_worker_runs_here_without_a_warm_up():
    results = runners.execute(_what_the_worker_saw, [1, 2], [1, 1], workers=1, warm=_warm)
    assert WARMED == [] and [r["pid"] for r in results] == [os.getpid()] * 2


def test_forking_only_where_safe(monkeypatch):
    stop = threading.Event()
    thread = threading.Thread(target=stop.wait)
    thread.start()
    try:
        assert runners.pool_context() is None  # another thread: no fork
    finally:
        stop.set()
        thread.join()
    monkeypatch.setattr(runners.threading, "active_count", lambda: 1)
    assert runners.pool_context().get_start_method() == "fork"
    monkeypatch.setattr(sys, "platform", "darwin")
    assert runners.pool_context() is None


@pytest.mark.parametrize(
    "engine, config, function, compiled",
    [
        ("", Config(), "session", True),
        ("numpy", Config(), "session", False),
        ("", Config(encoder="boxes"), "session", False),
        ("", Config(), "other", False),
    ],
)
def test_only_numpy_chunks_are_warmed(engine, config, function, compiled, monkeypatch):
    from asn.cells import compiled as compiled_step

    if compiled and compiled_step.load() is None:
        pytest.skip("the compiled step is not built here")
    monkeypatch.setenv("ASN_ENGINE", engine)
    session = APPENDIX_A.replace(config=config)
    task = runners._session_task(session, np.arange(3))
    if function == "other":
        task = runners.Task(_what_the_worker_saw, (), np.arange(3), 1)
    assert runners._all_compiled([task, task]) is compiled


def test_the_short_session_keeps_what_the_tables_are_made_for():
    session = APPENDIX_A.replace(c=77, std=33, config=Config(encoder="boxes"))
    short = runners.short_session(session.replace(curve_every=500))
    assert (short.c, short.std, short.config, short.start) == (77, 33, session.config, (10, 10, 10))
    assert short.learn_steps == (1,) and short.frozen_steps == TAIL
    assert short.frozen_starts == session.frozen_starts[:1] and short.curve_every == 0


def test_the_warm_up_runs_the_first_state_of_a_short_session(monkeypatch):
    seen = []
    monkeypatch.setattr(runners, "run_session", lambda rnds, session: seen.append((rnds, session)))
    task = runners.Task(runners.run_session, (("session", APPENDIX_A),), np.arange(5, 9), 1)
    runners.warm_task(task)
    assert [(r.tolist(), s) for r, s in seen] == [([5], runners.short_session(APPENDIX_A))]
    other = runners.Task(
        lambda rnds, by: seen.append((rnds.tolist(), by)), (("by", 2),), np.arange(3), 1
    )
    runners.warm_task(other)
    assert seen[-1] == ([0], 2)


@pytest.mark.parametrize("engine", ["", "numpy"])
def test_the_census_is_the_same_on_one_worker_and_two(engine, monkeypatch):
    monkeypatch.setenv("ASN_ENGINE", engine)
    session = APPENDIX_A.replace(learn_steps=(30,), frozen_steps=TAIL)
    rnds = [45974, 1, 2, 3, 65535]
    one = runners.census(rnds, session=session, workers=1)
    two = runners.census(rnds, session=session, workers=2, chunk=2)
    assert one.keys() == two.keys()
    for name in one:
        assert np.array_equal(one[name], two[name]), name


@pytest.mark.parametrize("engine", ["", "numpy"])
def test_the_census_warms_with_its_first_task_where_a_chunk_is_numpy(engine, monkeypatch):
    from asn.cells import compiled as compiled_step

    if not engine and compiled_step.load() is None:
        pytest.skip("the compiled step is not built here")
    monkeypatch.setenv("ASN_ENGINE", engine)
    seen = {}

    def execute(function, tasks, costs, executor, workers, progress, *, here, warm):
        seen["warm"] = warm
        return [{"rnd": task.rnds} for task in tasks]

    monkeypatch.setattr(runners, "execute", execute)
    monkeypatch.setattr(runners, "merge", lambda results: results)
    runners.census([7, 8, 9], chunk=2)
    if not engine:
        assert seen["warm"] is None  # the compiled 1982 step: nothing to warm
        return
    assert seen["warm"].func is runners.warm_task
    (task,) = seen["warm"].args
    assert task.rnds.tolist() == [7, 8]
