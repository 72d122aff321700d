"""The box table encoder: the obstacle task's control's state as the ASN's inputs.

``encoder="box-table"`` (asn.core.encoders) has one input per conjunctive
box of 10 joint units per joint, the box of 0 being -5..4: the boxes
asn.experiments.layers.q_box reads the tabular control's state from. Its
scalar, array and float forms give the same inputs, and Batch steps as
Machine does with it, machine by machine, in fixed point and in float.
"""

from __future__ import annotations

import numpy as np
import pytest

from asn import Machine
from asn.batch import arrays
from asn.core.config import Config
from asn.core.encoders import ENCODER_FORMS, encode, encode_float
from asn.experiments import layers
from support.general_lanes import assert_same, batch, machines, run_both

FORM = ENCODER_FORMS["box-table"]


def on(inputs) -> list[int]:
    return [i for i, x in enumerate(inputs) if x]


@pytest.mark.parametrize(
    "position, box",
    [
        ((0, 0, 0), (10, 10, 10)),
        ((-5, 4, -5), (10, 10, 10)),  # the goal's box's edges
        ((-6, 5, 0), (9, 11, 10)),  # just past them
        ((-95, -96, 94), (1, 0, 19)),
        ((95, 104, 105), (20, 20, 21)),  # the last box holds everything from 105
        ((-32768, 32767, -105), (0, 21, 0)),  # saturate
        ((60, 0, 0), (16, 10, 10)),
    ],
)
def test_one_input_is_on_the_controls_box(position, box):
    config = Config(encoder="box-table")
    xs = FORM.scalar(config, position)
    want = (box[0] * 22 + box[1]) * 22 + box[2]
    assert on(xs) == [want] and xs[want] == 100
    assert on(FORM.scalar(Config(joints=1, encoder="box-table"), position)) == [want]  # any joints
    assert want == layers.q_box(position)
    assert len(xs) == config.inputs == 3 * 3550 and 22**3 == 10648  # two pad inputs, always 0


def test_every_box_of_the_controls_table_is_one_input():
    config = Config(joints=3, encoder="box-table")
    grid = np.arange(-120, 130, 3)
    points = np.stack(np.meshgrid(grid, grid[::7], grid[::11], indexing="ij")).reshape(3, -1)
    inputs = FORM.array(config, points)
    assert inputs.dtype == np.int16 and inputs.shape == (10650, points.shape[1])
    assert (inputs.sum(axis=0) == 100).all()
    got = inputs.argmax(axis=0).tolist()
    assert got == [layers.q_box(tuple(p)) for p in points.T.tolist()]
    assert len(set(got)) > 300


@pytest.mark.parametrize("joints, per_joint", [(1, 22), (2, 242), (3, 3550)])
def test_its_size_is_the_table_padded_to_whole_joints(joints, per_joint):
    config = Config(joints=joints, encoder="box-table")
    assert FORM.size(config) == config.inputs_per_joint == per_joint
    assert config.inputs == joints * per_joint >= 22**joints
    assert FORM.reads == () and FORM.sizes(config) == {}


def test_four_joints_do_not_fit_in_a_cell():
    with pytest.raises(ValueError, match="^box-table of this size needs 234256 inputs"):
        Config(joints=4, encoder="box-table")


def test_the_forms_agree_and_the_goal_follows_the_position():
    config = Config(joints=2, encoder="box-table", goal_inputs=True)
    rng = np.random.default_rng(5)
    positions = rng.integers(-300, 300, size=(2, 40))
    goals = rng.integers(-100, 100, size=(2, 40))
    scalar = [encode(config, list(p), list(g)) for p, g in zip(positions.T, goals.T, strict=True)]
    assert arrays.encode(config, positions, goals).T.tolist() == scalar
    floats = encode_float(config, positions.astype(float), goals.astype(float))
    assert (floats * 100).T.tolist() == scalar
    for x, g in zip(scalar, goals.T.tolist(), strict=True):
        assert on(x)[1] - 484 == on(encode(config, g, g))[0]  # the goal's table after


def test_the_float_form_floors_fractional_positions():
    config = Config(joints=1, encoder="box-table", arithmetic="float")
    got = FORM.floats(config, np.array([[4.5, 4.999, -5.0, -5.001, 104.99, 105.0]]))
    assert got.argmax(axis=0).tolist() == [10, 10, 10, 9, 20, 21]
    assert got.dtype == np.float64 and (got.sum(axis=0) == 1.0).all()


RUN = {"rnd": [45974, 777], "start": [[26, 41, 0], [3, -4, 5]]}
"""Two machines: one at the wall's corner, one in the goal's box (rewarded
under the detour objective). The Machine sums 10,650 inputs in Python: a
few steps each."""


@pytest.mark.parametrize("arithmetic", ["fixed", "float"])
@pytest.mark.parametrize("extra", [{}, {"critic": True, "gamma": 99, **layers.DETOUR}])
def test_batch_steps_as_machine_with_the_box_table(arithmetic, extra):
    n = len(RUN["rnd"])
    full = {
        **RUN,
        "goal": [[0, 0, 0]] * n,
        "c": [100] * n,
        "std": [200] * n,
        "stepsize": [1] * n,
    }
    options = {
        "encoder": "box-table",
        "obstacle": layers.OBSTACLE,
        "arithmetic": arithmetic,
        **extra,
    }
    b, ms = batch(full, options, chunk=1), machines(full, options)
    assert_same(b, ms)
    run_both(b, ms, 6)
    assert_same(b, ms)
    assert any(any(row) for m in ms for row in m.network.w)  # something was learned


def test_the_machine_reads_its_box():
    m = Machine(1, encoder="box-table")
    m.move_to(60, 0, 0)
    m.step()
    assert on(m.network.x) == [layers.q_box((60, 0, 0))]  # SENSE before the move
    m.move_to(-3, 4, -5)
    m.step()
    assert on(m.network.x) == [layers.q_box((0, 0, 0))]
