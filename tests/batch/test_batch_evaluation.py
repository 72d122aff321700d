"""The general batch path with the schedules, traces and critic, against Machine.

As tests/test_batch_general.py: machine k of the batch must hold, cell for
cell (float64 with ``==``), what the scalar Machine holds, now with the
traces e, the critic's v and xbar and the delay's queue too, over random
configurations of every option of asn.core.evaluation in combination with the
general core's. Float configurations keep to at most 7 joints: with 8 and
the "variable" actuator the batch's EVAL sums the squared errors in
another order than the scalar arm (numpy's pairwise sum over 8 terms), a
difference of the general core, not of these options.
"""

from __future__ import annotations

import random

import numpy as np
import pytest

from asn.batch import Batch
from support.general_lanes import batch, machines, random_options, random_run
from support.learning_lanes import assert_same_learning, learning_options, run_both


@pytest.mark.parametrize("seed", range(120))
def test_random_configurations_fixed(seed):
    rng = random.Random(30_000 + seed)
    options = learning_options(rng, random_options(rng))
    run = random_run(rng, options, rng.randint(1, 4))
    b = batch(run, options, chunk=rng.choice([1, 2, 4096]))
    assert isinstance(b, Batch)
    ms = machines(run, options)
    assert_same_learning(b, ms)
    run_both(b, ms, rng.randint(1, 40))
    assert_same_learning(b, ms)
    run_both(b, ms, rng.randint(1, 10))  # the state carries over
    assert_same_learning(b, ms)


@pytest.mark.parametrize("seed", range(60))
def test_random_configurations_float(seed):
    rng = random.Random(40_000 + seed)
    options = learning_options(rng, random_options(rng, "float"))
    options["joints"] = min(options["joints"], 7)
    run = random_run(rng, options, rng.randint(1, 4))
    b = batch(run, options, chunk=rng.choice([1, 3, 4096]))
    ms = machines(run, options)
    run_both(b, ms, rng.randint(1, 40))
    assert_same_learning(b, ms)
    run_both(b, ms, rng.randint(1, 10))
    assert_same_learning(b, ms)
    assert b.critic_weights.dtype == np.float64


@pytest.mark.parametrize(
    "options",
    [
        dict(evaluation="every", eval_every=3, critic=True),
        dict(evaluation="delayed", delay=4, trace=70),
        dict(evaluation="goal", goal_radius=15, critic=True, trace=90),
        dict(evaluation="delayed", delay=2, critic=True, arithmetic="float", joints=2),
        dict(evaluation="every", eval_every=5, trace=50, arithmetic="float"),
    ],
)
def test_init_move_to_and_set_goal_between_runs(options):
    rng = random.Random(8)
    run = random_run(rng, options, 3)
    b, ms = batch(run, options), machines(run, options)
    joints = options.get("joints", 3)
    run_both(b, ms, 13)
    goal = [rng.randint(-100, 100) for _ in range(joints)]
    b.set_goal(goal)
    for m in ms:
        m.set_goal(*goal)
    run_both(b, ms, 11)
    assert_same_learning(b, ms)
    start = [rng.randint(-50, 50) for _ in range(joints)]
    b.move_to(start)
    for m in ms:
        m.move_to(*start)
    run_both(b, ms, 6)
    assert_same_learning(b, ms)
    b.init()  # ZERO-NET empties the learning
    for m in ms:
        m.init()
    assert_same_learning(b, ms)
    assert not b.queue.any() and not b.critic_weights.any() and not b.eligibility.any()
    run_both(b, ms, 12)
    assert_same_learning(b, ms)


def test_every_k_counts_the_batchs_steps_across_calls():
    """Readings follow NSTEPS, whichever calls the steps are cut into."""
    options = dict(evaluation="every", eval_every=4, critic=True)
    rng = random.Random(9)
    run = random_run(rng, options, 2)
    b, ms = batch(run, options), machines(run, options)
    for n in (1, 2, 3, 5, 7):
        b.steps(n)
        for m in ms:
            m.steps(n)
        assert_same_learning(b, ms)


def test_a_subset_keeps_the_learning():
    options = dict(evaluation="delayed", delay=3, critic=True, trace=20)
    rng = random.Random(10)
    run = random_run(rng, options, 6)
    b, ms = batch(run, options, chunk=4), machines(run, options)
    run_both(b, ms, 9)
    picked = b.subset([1, 4])
    picked.steps(5)
    for m in (ms[1], ms[4]):
        m.steps(5)
    assert_same_learning(picked, [ms[1], ms[4]])


@pytest.mark.parametrize("arithmetic", ["fixed", "float"])
@pytest.mark.parametrize(
    "start, radius, r",
    [
        (5, 5, 100),
        (-5, 5, 100),
        (6, 5, 0),
        (0, 0, 100),
        (100, 0, 0),
        (-100, 0, 0),
        (101, 0, -100),
        (-101, 3, -100),
    ],
)
def test_the_goal_schedule_at_its_edges(arithmetic, start, radius, r):
    """STD 0 and zero weights: y = 0, the arm stays at its start (goal 0)."""
    options = dict(joints=1, evaluation="goal", goal_radius=radius, arithmetic=arithmetic)
    b = batch(
        {"rnd": [1], "start": [[start]], "goal": [[0]], "c": [0], "std": [0], "stepsize": [1]},
        options,
    )
    b.steps(1)
    assert b.reinforcement.tolist() == [r]
