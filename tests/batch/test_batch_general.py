"""The general batch path against the scalar Machine, machine by machine.

Machine k of ``Batch(rnd, start, goal, c, std, stepsize, **options)`` must
hold, cell for cell, what a fresh ``Machine(rnd[k], c=c, std=std,
**options)`` holds after the same STEPSIZE, ``set_goal``, ``move_to`` and
calls. The scalar machine is the definition; nothing here is computed by
the code under test. Float arithmetic is held equal with ``==`` too: the
batch performs the same float64 operations in the same order (the sums
over inputs in index order, the noise from the same DIST), so no
tolerance is needed; the tolerance stated for the float variant,
``FLOAT_TOLERANCE``, is only used where the operations differ (never, yet).
"""

from __future__ import annotations

import random

import numpy as np
import pytest

from asn import Machine
from asn.batch import Batch
from asn.batch.arrays import cell_gauss_table, dist_table
from asn.batch.lane1982 import Lane1982
from asn.core.fixedpoint import Random
from support.compiled_general import batch_maker
from support.general_lanes import (
    assert_same,
    batch,
    machines,
    random_options,
    random_run,
    run_both,
)


@pytest.mark.parametrize("seed", range(240))
def test_random_configurations_fixed(seed):
    rng = random.Random(seed)
    options = random_options(rng)
    run = random_run(rng, options, rng.randint(1, 5))
    b = batch(run, options, chunk=rng.choice([1, 2, 4096]))
    assert (b.engine is not Lane1982) == (
        options["joints"] != 3
        or options["encoder"] != "ramps"
        or options["goal_inputs"]
        or options["actuator"] != "increment"
    )
    ms = machines(run, options)
    assert_same(b, ms)
    run_both(b, ms, rng.randint(1, 40))
    assert_same(b, ms)
    run_both(b, ms, rng.randint(1, 10))  # the state carries over
    assert_same(b, ms)


@pytest.mark.parametrize("seed", range(80))
def test_random_configurations_float(seed):
    rng = random.Random(10_000 + seed)
    options = random_options(rng, "float")
    run = random_run(rng, options, rng.randint(1, 4))
    b = batch(run, options, chunk=rng.choice([1, 3, 4096]))
    ms = machines(run, options)
    assert_same(b, ms)
    run_both(b, ms, rng.randint(1, 40))
    assert_same(b, ms)
    assert b.position.dtype == np.float64 and b.weights.dtype == np.float64


@pytest.mark.parametrize("seed", range(6))
def test_longer_runs(seed):
    rng = random.Random(20_000 + seed)
    options = random_options(rng, "float" if seed == 5 else "fixed")
    options["joints"] = min(options["joints"], 4)
    run = random_run(rng, options, 3)
    b, ms = batch(run, options), machines(run, options)
    run_both(b, ms, 400)
    assert_same(b, ms)


def test_the_speed_network_over_many_machines():
    """The benchmark's 3-joint, 12-input goal network, 120 machines, 200 steps."""
    options = {"goal_inputs": True}
    rng = random.Random(7)
    run = random_run(rng, options, 120)
    b, ms = batch(run, options, chunk=32), machines(run, options)
    assert b.weights.shape == (120, 3, 12)
    b.steps(200)
    for m in ms[::10]:
        m.steps(200)
    assert_same(b.subset(slice(None, None, 10)), ms[::10])


# -- the words between runs ---------------------------------------------------------


@pytest.mark.parametrize(
    "options",
    [
        {"goal_inputs": True},
        {"joints": 2, "encoder": "tiles", "goal_inputs": True, "actuator": "acceleration"},
        {"joints": 1, "encoder": "boxes", "boxes": 7, "actuator": "velocity"},
        {"joints": 4, "actuator": "variable", "arithmetic": "float", "goal_inputs": True},
    ],
)
def test_init_move_to_and_set_goal_between_runs(options):
    rng = random.Random(3)
    run = random_run(rng, options, 3)
    b, ms = batch(run, options), machines(run, options)
    joints = options.get("joints", 3)
    run_both(b, ms, 15)
    goal = [rng.randint(-100, 100) for _ in range(joints)]
    b.set_goal(goal)  # the goal inputs follow
    for m in ms:
        m.set_goal(*goal)
    run_both(b, ms, 15)
    assert_same(b, ms)
    start = [rng.randint(-50, 50) for _ in range(joints)]
    b.move_to(start)  # at rest again
    for m in ms:
        m.move_to(*start)
    assert_same(b, ms)
    run_both(b, ms, 5)
    b.init()
    for m in ms:
        m.init()
    assert_same(b, ms)
    run_both(b, ms, 12)
    assert_same(b, ms)


def test_setting_the_variables_as_on_a_machine():
    options = {"joints": 2, "encoder": "boxes", "boxes": 3}
    run = random_run(random.Random(4), options, 2)
    b, ms = batch(run, options), machines(run, options)
    b.weights = [[[5, -7, 30, 0, 0, 1], [40000, 0, 0, -2, 3, 0]]] * 2
    b.old_payoff, b.c, b.std, b.stepsize, b.rnd = 9, 250, 90, 3, [12, 70000]
    for m, rnd in zip(ms, [12, 70000]):
        m.weights = [[5, -7, 30, 0, 0, 1], [40000, 0, 0, -2, 3, 0]]
        m.pold, m.c, m.std, m.stepsize, m.rnd = 9, 250, 90, 3, rnd
    assert_same(b, ms)
    run_both(b, ms, 20)
    assert_same(b, ms)


def test_a_wrapped_product_of_minus_32768():
    """x R * wraps to -32768, its own negative: a negative Y adds V too.

    One joint, one box (x = 100), STD 0, a negative weight: the arm steps
    from 0 to -1, so P = 1, and POLD is chosen so that 100 * R = -32768
    modulo 2**16 (R = -8520 + 16384 k; -8520 * 100 = -852000 = -13 * 65536
    - 32032... found below, by search, not by formula).
    """
    r = next(r for r in range(-32768, 32768) if ((100 * r + 32768) & 65535) - 32768 == -32768)
    options = {"joints": 1, "encoder": "boxes", "boxes": 1}
    m = Machine(0, c=100, std=0, **options)
    m.weights = [[-50]]
    m.pold = r + 1
    b = Batch([0], (0,), (0,), 100, 0, **options)
    b.weights = [[[-50]]]
    b.old_payoff = r + 1
    run_both(b, [m], 1)
    assert m.r == r and m.y.tolist() == [-100]
    assert_same(b, [m])


# -- recording, progress, subsets ---------------------------------------------------------


def test_recording_matches_the_machines_step_by_step():
    options = {"joints": 2, "actuator": "acceleration", "goal_inputs": True}
    run = random_run(random.Random(5), options, 3)
    b, ms = batch(run, options, chunk=2), machines(run, options)
    out = b.steps(12, every=3, record=("position", "payoff", "reinforcement", "distance2"))
    assert out["position"].shape == (4, 3, 2)
    for row in range(4):
        for m in ms:
            m.steps(3)
        for k, m in enumerate(ms):
            assert out["position"][row, k].tolist() == list(m.last_position)
            assert out["payoff"][row, k] == m.p and out["reinforcement"][row, k] == m.r
            error = np.array(m.last_position) - np.array(m.goal)
            assert out["distance2"][row, k] == float((error * error).sum())


@pytest.mark.parametrize("n", [1, 2, 5])
def test_the_float_distance_is_recorded_joint_by_joint_at_any_number_of_machines(n):
    """8 float joints: distance2 = e0^2 + e1^2 + ... left to right, to the bit, for a
    machine alone in its chunk as for one among others (numpy's sum over a lone
    machine's 8 joints pairs them, and differs in the last bit here)."""
    options = {"joints": 8, "arithmetic": "float", "actuator": "variable", "max_step": 1}
    b = batch_maker(options, n, 1, chunk=1, spread=30)()
    goal = b.array("goal").T.astype(float)
    out = b.steps(3, every=1, record=("position", "distance2"))
    for row in range(3):
        for k in range(n):
            total = 0.0
            for p, g in zip(out["position"][row, k].tolist(), goal[k].tolist(), strict=True):
                total += (p - g) * (p - g)
            assert out["distance2"][row, k] == total, (row, k)


def test_recording_refuses_unknown_names_and_negative_every():
    b = Batch([1], (0, 0), joints=2)
    with pytest.raises(ValueError, match="cannot record"):
        b.steps(2, every=1, record=("speed",))
    with pytest.raises(ValueError, match="every must be positive"):
        b.steps(2, every=-1)
    assert b.steps(3) is None


def test_progress_is_told_machine_steps_after_each_chunk():
    told = []
    b = Batch(np.arange(5), (0,), joints=1, chunk=2)
    b.steps(4, progress=lambda done, total: told.append((done, total)))
    assert told == [(8, 20), (16, 20), (20, 20)]


def test_a_do_loop_runs_at_least_once():
    b = Batch([9], (0, 0, 0, 0), joints=4)
    m = Machine(9, joints=4)
    b.steps(0)
    m.steps(0)
    assert_same(b, [m])


# -- dispatch and the 1982 path -------------------------------------------------------------


@pytest.mark.parametrize(
    "options",
    [
        {},
        {"joints": 3},
        {"boxes": 9, "speed_limit": 7},
        {"encoder": "ramps", "arithmetic": "fixed"},
    ],
)
def test_the_1982_configuration_keeps_the_fast_path(options):
    b = Batch([45974, 0], start=(10, 10, 10), **options)
    assert type(b) is Batch and b.config.is_1982
    b.init()
    b.steps(10)
    assert b.position.tolist() == [[8, 14, 6], [10, 6, 12]]  # asn.batch's doctest


def test_every_other_configuration_is_general():
    b = Batch([1], goal_inputs=True)
    assert type(b) is Batch and isinstance(b, Batch) and len(b) == 1
    assert b.config.inputs == 12


def test_shapes_follow_joints_and_inputs():
    b = Batch(
        np.arange(4),
        (1, 2, 3, 4, 5),
        joints=5,
        encoder="tiles",
        tilings=2,
        tiles=3,
        actuator="velocity",
    )
    assert b.position.shape == b.velocity.shape == b.goal.shape == (4, 5)
    assert b.weights.shape == (4, 5, 5 * 6 + 10)
    assert b.x.shape == (4, 40) and b.s.shape == b.y.shape == (4, 5)
    assert b.rnd.shape == b.payoff.shape == b.reinforcement.shape == (4,)


def test_starts_and_goals_wrap_to_cells_as_the_machine_wraps_them():
    b = Batch([3], (40000, -40000), (32768, 5), joints=2)
    m = Machine(3, joints=2)
    m.set_goal(32768, 5)
    m.move_to(40000, -40000)
    assert_same(b, [m])


# -- refusals: the same one line as Machine's ---------------------------------------------


@pytest.mark.parametrize(
    "options",
    [
        {"joints": 0},
        {"joints": 9},
        {"joints": 2.5},
        {"encoder": "cmac"},
        {"actuator": "torque"},
        {"arithmetic": "double"},
        {"tilings": 101},
        {"encoder": "tiles", "tilings": 100, "tiles": 200},
        {"goal_inputs": 1},
        {"boxes": 0},
        {"max_step": 101},
        {"speed_limit": 0},
        {"colour": "red"},
    ],
)
def test_refusals_are_machines_one_line(options):
    with pytest.raises(ValueError) as scalar:
        Machine(1, **options)
    with pytest.raises(ValueError) as batched:
        Batch([1, 2], **options)
    assert str(batched.value) == str(scalar.value)
    assert "\n" not in str(batched.value)


@pytest.mark.parametrize(
    "start, message",
    [
        ((1, 2, 3), r"start must have shape \(2,\) or \(N, 2\), got \(3,\)"),
        ([[[1, 2]]], r"start must have shape"),
    ],
)
def test_a_start_of_the_wrong_shape_is_refused(start, message):
    with pytest.raises(ValueError, match=message):
        Batch([1], start, joints=2)


def test_other_refusals():
    with pytest.raises(ValueError, match="chunk must be at least 1"):
        Batch([1], joints=2, chunk=0)
    with pytest.raises(ValueError, match="disagree on the number of machines"):
        Batch([1, 2], (0, 0), c=[1, 2, 3], joints=2)
    with pytest.raises(ValueError, match="scalars or one value per machine"):
        Batch([[1, 2]], (0, 0), joints=2)
    b = Batch([1, 2], (0, 0), joints=2)
    with pytest.raises(ValueError, match="goals must have shape"):
        b.set_goal((1, 2, 3))


# -- the tables ------------------------------------------------------------------------


@pytest.mark.parametrize("state", [0, 1, 45974, 65535, 12345])
@pytest.mark.parametrize("std", [0, 200, 150, -70, 32767])
def test_the_gauss_table_is_gauss_and_the_state_after(state, std):
    r = Random(state)
    entry = int(cell_gauss_table(std)[state])
    assert entry >> 16 == r.gauss(std)
    assert entry & 0xFFFF == r.state
    r = Random(state)
    dist, after = dist_table()
    assert dist[state] == r.dist() and after[state] == r.state


def test_the_float_eval_sums_the_joints_in_order():
    """8 float joints: P = e0^2 + e1^2 + ... left to right, as Machine's sum, to the bit."""
    options = {"joints": 8, "arithmetic": "float", "actuator": "variable", "max_step": 30}
    start = [[17, -23, 5, 40, -8, 11, -35, 2]]
    run = {"rnd": [45974], "start": start, "goal": [[0] * 8], "c": [100], "std": [200]}
    run["stepsize"] = [1]
    b, ms = batch(run, options), machines(run, options)
    for _ in range(40):
        run_both(b, ms, 1)
        assert b.payoff[0] == ms[0].p and b.reinforcement[0] == ms[0].r
    assert_same(b, ms)
