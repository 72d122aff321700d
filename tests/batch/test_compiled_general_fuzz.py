"""The compiled general step against the numpy lanes on configurations hypothesis draws."""

import pytest

from support.compiled_general import assert_equal, batch_maker, built

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

OPTIONS = st.fixed_dictionaries(
    {
        "joints": st.integers(1, 8),
        "goal_inputs": st.booleans(),
        "actuator": st.sampled_from(["increment", "variable", "velocity", "acceleration"]),
        "max_step": st.integers(1, 100),
        "speed_limit": st.integers(1, 100),
        "arithmetic": st.sampled_from(["fixed", "float"]),
        "evaluation": st.sampled_from(["every-step", "every", "goal"]),
        "eval_every": st.integers(2, 12),
        "goal_radius": st.integers(0, 100),
        "step_cost": st.integers(0, 100),
    }
)


@built
@settings(max_examples=40, deadline=None)
@given(
    options=OPTIONS,
    n=st.integers(1, 300),
    chunk=st.integers(1, 400),
    steps=st.integers(-1, 20),
    every=st.integers(0, 6),
    spread=st.sampled_from([30, 120, 2000, 32767]),
    nsteps=st.integers(-32768, 32767),
    seed=st.integers(0, 2**32 - 1),
)
def test_hypothesis_configurations(options, n, chunk, steps, every, spread, nsteps, seed):
    make = batch_maker(options, n, seed, chunk=chunk, spread=spread, nsteps=nsteps)
    assert_equal(make, steps, every=every, calls=2)
