"""Ctrl-C in a job on a process pool: the pool's workers are ended at once,
the tasks they run are not waited for and the pending ones are cancelled."""

import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

import pytest

from asn.census.runners import execute

CHILD = """
import time
from asn.census.runners import execute

def stop(done, total):
    raise KeyboardInterrupt

started = time.monotonic()
try:
    execute(time.sleep, [0.01, 60, 60, 60, 60], [1] * 5, workers=2, progress=stop)
except KeyboardInterrupt:
    print("interrupted")
"""


def test_ctrl_c_ends_the_workers_instead_of_waiting_for_their_tasks():
    # The tasks of 60 s would hold the child past the timeout if they were awaited.
    done = subprocess.run([sys.executable, "-c", CHILD], capture_output=True, text=True, timeout=30)
    assert (done.stdout, done.returncode) == ("interrupted\n", 0)
    assert "Traceback" not in done.stderr


def test_ctrl_c_cancels_the_tasks_not_begun_on_any_executor():
    ran = []

    def task(n):
        ran.append(n)
        time.sleep(0.2 if n else 0)
        return {}

    def stop(done, total):
        raise KeyboardInterrupt

    with ThreadPoolExecutor(1) as pool:
        with pytest.raises(KeyboardInterrupt):
            execute(task, list(range(6)), [1] * 6, executor=pool, progress=stop)
    assert ran == [0, 1] or ran == [0]  # the task under way ends; none after it begins


POOL = """
import time
from asn.census.runners import execute

def told(done, total):
    print("done", done, flush=True)

try:
    execute(time.sleep, [60, 0.01, 0.01], [1] * 3, workers=2, progress=told)
except KeyboardInterrupt:
    print("interrupted", flush=True)
    time.sleep(0.5)  # what the workers would print, printed by now
"""


def test_a_real_ctrl_c_reaches_the_parent_only_and_no_worker_prints_a_traceback():
    import os
    import signal

    child = subprocess.Popen(
        [sys.executable, "-c", POOL],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,  # its own process group, as a terminal's job
    )
    # the short tasks done: the pool started, a worker idle, one on its 60 s task
    assert [child.stdout.readline() for _ in range(2)] == ["done 1\n", "done 2\n"]
    os.killpg(child.pid, signal.SIGINT)  # Ctrl-C: the whole group
    out, err = child.communicate(timeout=30)
    assert out == "interrupted\n"
    assert "Traceback" not in err and "KeyboardInterrupt" not in err
