"""The obstacle with the evaluation schedules, traces and the critic: Batch equal
to Machine, machine by machine; a hidden layer with them refused in one line."""

import random

import pytest

from asn import Machine
from asn.batch import Batch
from support.general_lanes import batch, machines, random_options, random_run
from support.learning_lanes import assert_same_learning, learning_options, run_both


def obstacle_learning_options(rng: random.Random, arithmetic: str) -> dict:
    options = learning_options(rng, random_options(rng, arithmetic))
    options["obstacle"] = [
        sorted([rng.randint(-60, 60), rng.randint(-60, 60)]) for _ in range(options["joints"])
    ]
    return options


@pytest.mark.parametrize("seed", range(40))
def test_obstacle_with_learning(seed):
    rng = random.Random(41_000 + seed)
    options = obstacle_learning_options(rng, "float" if seed % 4 == 3 else "fixed")
    run = random_run(rng, options, rng.randint(1, 4))
    b = batch(run, options, chunk=rng.choice([1, 2, 4096]))
    ms = machines(run, options)
    for n in (rng.randint(1, 30), rng.randint(1, 10)):
        run_both(b, ms, n)
        assert_same_learning(b, ms)


@pytest.mark.parametrize(
    "learning", [{"critic": True, "trace": 1}, {"trace": 50}, {"evaluation": "every", "trace": 9}]
)
def test_a_hidden_layer_with_traces_and_the_wall(learning):
    """Both layers' traces with the obstacle: Batch as Machine."""
    options = {"hidden": 3, "obstacle": [[15, 25], [-40, 40], [-40, 40]], **learning}
    run = random_run(random.Random(7), options, 3)
    b, ms = batch(run, options, chunk=2), machines(run, options)
    run_both(b, ms, 60)
    assert_same_learning(b, ms)
    for k, m in enumerate(ms):
        assert b.hidden_eligibility[k].tolist() == m.learning.he
        assert b.hidden_weights[k].tolist() == [list(row) for row in m.hidden.w]
    assert b.hidden_eligibility.any()


def test_the_float_goal_region_sees_fractional_positions():
    """Variable increments leave float joints between integers; the goal region's
    test takes them as they are (|p - g| <= radius), in the batch as in Machine."""
    options = {
        "arithmetic": "float",
        "actuator": "variable",
        "evaluation": "goal",
        "goal_radius": 5,
    }
    rnds = list(range(1, 257))
    b = Batch(rnds, (5, -5, 5), stepsize=1, **options)
    b.init()
    ms = []
    for rnd in rnds:
        m = Machine(rnd, **options)
        m.move_to(5, -5, 5)
        m.init()
        ms.append(m)
    for _ in range(3):
        b.steps(1)
        for m in ms:
            m.steps(1)
        assert b.reinforcement.tolist() == [m.r for m in ms]
    fractional = [p for m in ms for p in m.position if not float(p).is_integer()]
    assert fractional and any(m.r == 100 for m in ms) and any(m.r == 0 for m in ms)
