"""The runners of the census, the sweep and the experiments: chunks of RND states on an executor.

Not in the listing. The work is split into chunks of states
(:func:`chunk_states`, :data:`DEFAULT_CHUNK` a chunk), each a :class:`Task`
(a function, its parameters and its states) run on a
:mod:`concurrent.futures` executor (:func:`execute`): a local process pool
by default, or whatever executor the caller made (a Dask cluster's
``client.get_executor()``, say; making the client is the command line's
job). Chunks are merged in order (:mod:`asn.census.merge`), so the result
is the same whichever executor ran it. :func:`states` is what every runner
takes as its states: all, a count spread over 0..65535, or the states named.

A local pool's workers start warm: :func:`execute` runs the job's warm-up
(for the sessions, :func:`warm_task`: the first task on one of its states,
which makes the batch's float-shortcut checks and GAUSS tables) here once,
then forks the workers, which inherit it and the imports
(:func:`pool_context`); where forking is not safe they start by the
platform's default and each runs the warm-up once, at its start. A small
job left to choose its workers (under :data:`POOL_THRESHOLD` machine-steps)
starts here and sends only what is left after :data:`POOL_SECONDS` to a pool.
"""

from __future__ import annotations

import contextlib
import functools
import multiprocessing
import os
import sys
import threading
import time
from collections.abc import Callable, Sequence
from concurrent.futures import Executor, ProcessPoolExecutor, as_completed
from dataclasses import dataclass
from typing import Any

import numpy as np

from asn.cells import N_STATES, compiled
from asn.census.merge import merge
from asn.census.phases import run_session
from asn.census.session import APPENDIX_A, TAIL, Session
from asn.census.states import cycle_states

DEFAULT_CHUNK = 4096  # RND states per task

POOL_THRESHOLD = 500_000
"""Machine-steps below which a job left to choose its workers starts here, not on a
fresh pool (and stays here while it is quick, :data:`POOL_SECONDS`). Measured at
the experiments' quick sizes, one worker against two on two loaded cores (fresh
processes, 3 rounds): goal (352,000 machine-steps) and arithmetic (320,000) took
0.1-0.2 s more wall and 0.07 s more CPU on the pool (forking, the workers' exits),
actuator (640,000) 0.1 s more; representation (600,000, 0.35 M machine-steps a CPU
second) broke about even and the critic (1,040,000, 0.17 M a CPU second) gained."""

POOL_SECONDS = 0.1
"""Wall seconds a job under :data:`POOL_THRESHOLD` runs here before the tasks left
go to a pool: about what a fresh pool costs (the same measurement). Machine-steps
are not seconds alike in every lane (the layers' tabular control runs about 0.025 M
a CPU second, twenty times below the goal's lanes), so a slow job's tasks still
share the cores, at most this and one task late."""

ProgressFunction = Callable[[int, int], None]
"""Told (machine-steps done, machine-steps in all) as a job goes."""


@dataclass(frozen=True)
class Task:
    """One unit of work: function(rnds, **params) on a chunk of states.

    `steps` is the machine-steps one state costs (for progress); `function`
    must be a module-level function, so that a process pool or a Dask
    worker can run it.
    """

    function: Callable[..., dict]
    params: tuple[tuple[str, Any], ...]
    rnds: np.ndarray
    steps: int

    def run(self) -> dict:
        return self.function(self.rnds, **dict(self.params))


def census(
    rnds=None,
    *,
    session: Session | None = None,
    learn_steps: Sequence[int] | None = None,
    c: int | None = None,
    std: int | None = None,
    curve_every: int = 0,
    executor: Executor | None = None,
    workers: int | None = None,
    chunk: int | None = None,
    progress: ProgressFunction | None = None,
) -> dict:
    """The session for every state in `rnds` (default: all 65,536).

    Returns :func:`run_session`'s arrays for all the states, in the order
    given. `session` defaults to Appendix A's; `learn_steps`, `c`, `std` and
    `curve_every` change it. Chunks of `chunk` states go to `executor`, or
    to a process pool of `workers` processes (default: every core); with
    one worker, or a single chunk, they run here. `progress(done, total)`
    counts machine-steps.
    """
    session = _session(session, learn_steps, c, std, curve_every)
    tasks = [_session_task(session, piece) for piece in chunk_states(states(rnds), chunk)]
    return merge(_run_tasks(tasks, executor, workers, progress))


def sweep(
    cs: Sequence[int],
    stds: Sequence[int],
    rnds=None,
    *,
    session: Session | None = None,
    learn_steps: Sequence[int] | None = None,
    executor: Executor | None = None,
    workers: int | None = None,
    chunk: int | None = None,
    progress: ProgressFunction | None = None,
) -> list[dict]:
    """The census for each C in `cs` and STD in `stds` (the learning phase's).

    Returns one dict per grid point, C varying slowest: {"c", "std",
    "result"} with the census arrays. Every (C, STD, chunk of states) is one
    task on the executor.
    """
    base = _session(session, learn_steps, None, None, 0)
    grid = [(int(c), int(s)) for c in cs for s in stds]
    if not grid:
        raise ValueError("the grid is empty")
    pieces = chunk_states(states(rnds), chunk)
    tasks = [_session_task(base.replace(c=c, std=s), piece) for c, s in grid for piece in pieces]
    results = _run_tasks(tasks, executor, workers, progress)
    n = len(pieces)
    return [
        {"c": c, "std": s, "result": merge(results[g * n : (g + 1) * n])}
        for g, (c, s) in enumerate(grid)
    ]


def _session(session, learn_steps, c, std, curve_every) -> Session:
    session = session or APPENDIX_A
    changes = {"learn_steps": learn_steps, "c": c, "std": std, "curve_every": curve_every or None}
    changes = {k: v for k, v in changes.items() if v is not None}
    return session.replace(**changes) if changes else session


def states(rnds=None) -> np.ndarray:
    """The RND states to run: all 65,536 for None, a count of them evenly
    along RND's cycle (45974 among them, :func:`asn.census.states.cycle_states`:
    neighbours 65,536/count draws apart, so their noise is as far apart as
    the cycle allows), or a
    sequence of states (census's --rnds), checked (none, or one outside
    0..65535, is refused).

    >>> states(3).tolist(), states([7, 9]).tolist(), len(states())
    ([11888, 18817, 45974], [7, 9], 65536)
    """
    if rnds is None:
        return np.arange(N_STATES, dtype=np.int64)
    if np.ndim(rnds) == 0:
        return cycle_states(int(rnds))
    chosen = np.asarray(rnds, dtype=np.int64).reshape(-1)
    if chosen.size == 0:
        raise ValueError("no RND states to run")
    if chosen.min() < 0 or chosen.max() >= N_STATES:
        raise ValueError("RND states are 0..65535")
    return chosen


def chunk_states(states: np.ndarray, chunk: int | None) -> list[np.ndarray]:
    """The states cut into tasks of `chunk` (default :data:`DEFAULT_CHUNK`)."""
    if chunk is None:
        chunk = DEFAULT_CHUNK
    if chunk < 1:
        raise ValueError("chunk must be at least 1")
    return [states[i : i + chunk] for i in range(0, len(states), chunk)]


def _session_task(session: Session, rnds: np.ndarray) -> Task:
    return Task(run_session, (("session", session),), rnds, session.steps_per_run())


def _run_tasks(
    tasks: list[Task],
    executor: Executor | None,
    workers: int | None,
    progress: ProgressFunction | None,
) -> list[dict]:
    """Run the sessions' tasks; results in the order of the tasks."""
    costs = [len(task.rnds) * task.steps for task in tasks]
    warm = None if not tasks or _all_compiled(tasks) else functools.partial(warm_task, tasks[0])
    return execute(
        run_task, tasks, costs, executor, workers, progress, here=_run_task_telling, warm=warm
    )


def warm_task(task: Task) -> None:
    """The task on its first state, the result dropped, so that what a process makes
    once before its first numpy chunk (the float32 shortcuts of SENSE and CELLNC
    checked, the GAUSS tables of the STDs) is made; a session shortened to a
    step of learning and one frozen run (:func:`short_session`)."""
    params = dict(task.params)
    if task.function is run_session:
        params["session"] = short_session(params["session"])
    task.function(task.rnds[:1], **params)


def short_session(session: Session) -> Session:
    """The session cut to one learning step and one shortest frozen run: the same
    C, STD and configuration, so the same tables, at little cost."""
    return session.replace(
        learn_steps=(1,),
        frozen_starts=session.frozen_starts[:1],
        frozen_steps=TAIL,
        curve_every=0,
    )


def _all_compiled(tasks: Sequence[Task]) -> bool:
    """Whether every task is a 1982 session the compiled step runs (no numpy chunk,
    so nothing to warm)."""
    if compiled.engine() == "numpy":
        return False
    return all(
        task.function is run_session and dict(task.params)["session"].config.is_1982
        for task in tasks
    )


def run_task(task: Task) -> dict:
    """The task's result (module-level, for a process pool)."""
    return task.run()


def _run_task_telling(task: Task, tell: Callable[[int], None]) -> dict:
    return task.function(task.rnds, **dict(task.params), progress=tell)


def execute(
    function: Callable[[Any], dict],
    tasks: Sequence,
    costs: Sequence[int],
    executor: Executor | None = None,
    workers: int | None = None,
    progress: ProgressFunction | None = None,
    *,
    here: Callable[[Any, Callable[[int], None]], dict] | None = None,
    warm: Callable[[], None] | None = None,
) -> list[dict]:
    """`function(task)` for each task, results in the order of `tasks`.

    On `executor` if given; else on a process pool of `workers` processes
    (default: every core), or in this process with one worker or one task,
    through `here(task, tell)` where given (it tells its own progress). With
    `workers` left None, a job of less than :data:`POOL_THRESHOLD`
    machine-steps runs here while it takes under :data:`POOL_SECONDS`, and only
    the tasks left go to a pool (:func:`starts_here`).
    `progress(done, total)` counts the tasks' `costs` as they end.
    `warm()`, where given, readies a process for the tasks: on a local
    pool it runs here before the workers fork (or in each worker as it
    starts, where they do not fork, see :func:`pool_context`).
    """
    total, done = sum(costs), 0

    def tell(steps: int) -> None:
        nonlocal done
        done += steps
        if progress is not None:
            progress(done, total)

    if executor is None and (worker_count(workers) == 1 or len(tasks) <= 1):
        return _all_here(function, here, tasks, costs, tell)
    if executor is not None:
        return _on(executor, function, tasks, costs, tell)
    first = _while_quick(function, here, tasks, costs, tell) if starts_here(workers, total) else []
    tasks, costs = tasks[len(first) :], costs[len(first) :]
    if len(tasks) <= 1:
        return first + _all_here(function, here, tasks, costs, tell)
    pool = _pool(min(worker_count(workers), len(tasks)), warm)
    try:
        return first + _on(pool, function, tasks, costs, tell)
    except KeyboardInterrupt:  # Ctrl-C: the tasks running are dropped, not waited for
        _terminate(pool)
        raise
    finally:
        pool.shutdown(cancel_futures=True)


def starts_here(workers: int | None, cost: int) -> bool:
    """Whether a job of `cost` machine-steps starts in this process rather than on a
    fresh pool: `workers` left None and less than :data:`POOL_THRESHOLD`. Tasks are
    deterministic: the results are the same wherever they run.

    >>> starts_here(None, 499_999), starts_here(None, 500_000), starts_here(2, 10)
    (True, False, False)
    """
    return workers is None and cost < POOL_THRESHOLD


def _while_quick(function, here, tasks: Sequence, costs: Sequence[int], tell) -> list[dict]:
    """The first tasks' results, run here in order until :data:`POOL_SECONDS` have gone."""
    start, out = time.perf_counter(), []
    for task, cost in zip(tasks, costs, strict=True):
        if time.perf_counter() - start >= POOL_SECONDS:
            break
        out.append(_here(function, here, task, cost, tell))
    return out


def pool_context():
    """The local pool's start method: fork, where the platform has it and it is safe
    (not macOS, one thread in this process), so the workers inherit the imports and
    what the warm-up made; else None, the platform's default."""
    safe = sys.platform != "darwin" and threading.active_count() == 1
    if safe and "fork" in multiprocessing.get_all_start_methods():
        return multiprocessing.get_context("fork")
    return None


def _pool(workers: int, warm: Callable[[], None] | None) -> ProcessPoolExecutor:
    """A local pool of `workers` processes started warm (see :func:`pool_context`)."""
    context = pool_context()
    if context is None:
        return ProcessPoolExecutor(max_workers=workers, initializer=warm)
    if warm is not None:
        warm()
    return ProcessPoolExecutor(max_workers=workers, mp_context=context)


def _terminate(pool: ProcessPoolExecutor) -> None:
    """End the pool's worker processes now (their tasks' results are not wanted)."""
    processes = getattr(pool, "_processes", None) or {}  # concurrent.futures' own table
    for process in list(processes.values()):
        with contextlib.suppress(OSError):
            process.terminate()


def _all_here(function, here, tasks: Sequence, costs: Sequence[int], tell) -> list[dict]:
    return [
        _here(function, here, task, cost, tell) for task, cost in zip(tasks, costs, strict=True)
    ]


def _here(function, here, task, cost: int, tell: Callable[[int], None]) -> dict:
    if here is not None:
        return here(task, tell)
    result = function(task)
    tell(cost)
    return result


def _on(executor: Executor, function, tasks: Sequence, costs: Sequence[int], tell) -> list[dict]:
    """The tasks' results from `executor`, progress told as each task ends."""
    futures = {executor.submit(function, task): i for i, task in enumerate(tasks)}
    results: list = [None] * len(tasks)
    try:
        for future in as_completed(futures):
            i = futures[future]
            results[i] = future.result()
            tell(costs[i])
    except BaseException:  # Ctrl-C, or a task failed: the tasks not begun are cancelled
        for future in futures:
            future.cancel()
        raise
    return results


def worker_count(workers: int | None) -> int:
    """`workers`, or every core this process may use when None; at least 1."""
    if workers is None:
        return max(
            1,
            len(os.sched_getaffinity(0))
            if hasattr(os, "sched_getaffinity")
            else (os.cpu_count() or 1),
        )
    if workers < 1:
        raise ValueError("workers must be at least 1")
    return workers
