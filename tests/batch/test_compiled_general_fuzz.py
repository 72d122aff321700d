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


def _learned_config(draw) -> dict:
    """The layers', critics' and coarse codes' options, as Config accepts them together."""
    options = draw(OPTIONS)
    joints = options["joints"] = draw(st.integers(1, 4))
    options["encoder"] = draw(st.sampled_from(["ramps", "boxes", "tiles"]))
    options["boxes"] = draw(st.sampled_from([1, 2, 5, 12, 150, 200]))  # 150 up: listed rows
    options["tilings"] = draw(st.integers(1, 4))
    options["tiles"] = draw(st.sampled_from([1, 3, 6, 200]))
    options["hidden"] = draw(st.sampled_from([0, 0, 1, 3, 8]))
    options["trace"] = draw(st.sampled_from([0, 0, 1, 50, 99]))
    if draw(st.booleans()):
        lo = draw(st.lists(st.integers(-60, 60), min_size=joints, max_size=joints))
        options["obstacle"] = [(a, a + draw(st.integers(0, 40))) for a in lo]
    kind = draw(st.sampled_from([None, "ace", "payoff"]))
    if kind is not None:
        options.update(critic=True, critic_kind=kind, beta=draw(st.integers(0, 100)))
        options.update(gamma=draw(st.integers(0, 100)), critic_trace=draw(st.integers(0, 99)))
    if kind == "payoff":
        options["evaluation"] = draw(st.sampled_from(["every-step", "every"]))
        codings = ["inputs", "boxes", "tiles", "quadratic"]
        options["critic_encoder"] = draw(st.sampled_from(codings))
    return options


@built
@settings(max_examples=40, deadline=None)
@given(
    data=st.data(),
    n=st.integers(1, 300),
    chunk=st.integers(1, 400),
    steps=st.integers(-1, 16),
    every=st.integers(0, 5),
    spread=st.sampled_from([30, 120, 32767]),
    seed=st.integers(0, 2**32 - 1),
)
def test_hypothesis_learned_configurations(data, n, chunk, steps, every, spread, seed):
    """The obstacle, the hidden layer, the traces, both critics and the coarse codes
    together, as hypothesis draws them; the compiled step covers every one."""
    options = data.draw(st.composite(lambda draw: _learned_config(draw))())
    make = batch_maker(options, n, seed, chunk=chunk, spread=spread)
    assert_equal(make, steps, every=every, calls=2)
