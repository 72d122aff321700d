"""One runner layer for the census and the experiments: one Task, one
states(), one chunk default."""

import numpy as np
import pytest

from asn.census import runners
from asn.census.states import cycle_states
from asn.experiments import common


def test_the_experiments_run_on_the_census_runners():
    assert common.Task is runners.Task and common.states is runners.states
    assert common.DEFAULT_CHUNK == runners.DEFAULT_CHUNK == 4096
    assert [len(p) for p in common.chunks(np.arange(4100))] == [4096, 4]


@pytest.mark.parametrize(
    "rnds, want",
    [
        (None, np.arange(65536)),
        (3, cycle_states(3)),
        (np.int64(5), cycle_states(5)),
        ([7, 9], [7, 9]),
        (np.array([[1], [2]]), [1, 2]),
    ],
)
def test_states_are_all_a_count_along_the_cycle_or_those_named(rnds, want):
    assert runners.states(rnds).tolist() == np.asarray(want).tolist()


@pytest.mark.parametrize(
    "rnds, message",
    [([], "no RND states to run"), ([65536], "RND states are 0..65535"), ([-1], "0..65535")],
)
def test_states_refused(rnds, message):
    with pytest.raises(ValueError, match=message):
        runners.states(rnds)


def _double(rnds, *, by):
    return {"rnd": np.asarray(rnds) * by}


def test_a_task_is_its_function_on_its_states():
    task = runners.Task(_double, (("by", 3),), np.array([1, 2]), steps=10)
    assert runners.run_task(task)["rnd"].tolist() == [3, 6]
    with pytest.raises(AttributeError):  # frozen: a task is sent to workers as it was made
        task.steps = 1  # type: ignore[misc]


def test_a_census_task_tells_its_steps_as_it_goes():
    from asn.census import APPENDIX_A

    session = APPENDIX_A.replace(learn_steps=(4,), frozen_steps=8)
    told = []
    result = runners.census([45974, 1], session=session, workers=1, progress=lambda *a: told.append(a))
    assert result["rnd"].tolist() == [45974, 1]
    total = 2 * session.steps_per_run()
    assert told[-1] == (total, total) and len(told) > 1
