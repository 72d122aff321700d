"""Every encoder and actuator of the registries, in Machine and in Batch, from the one table.

asn.core.encoders.ENCODER_FORMS and asn.core.actuators.ACTUATOR_FORMS name
each encoder and actuator once; the configuration's choices are their
names, and the batch's array forms (asn.batch.arrays.ARRAY_ENCODERS) have
the same names. For every pair, in both arithmetics, Batch is held equal
to Machine machine by machine, so an entry added to a table is run here
against the scalar machine at once.
"""

from __future__ import annotations

import random

import numpy as np
import pytest

from asn.batch import arrays
from asn.core import actuators, encoders
from asn.core.actuators import ACTUATOR_FORMS
from asn.core.config import ACTUATORS, ENCODERS, Config
from asn.core.encoders import ENCODER_FORMS
from support.general_lanes import (
    MOST_JOINTS,
    SMALL,
    assert_same,
    batch,
    machines,
    random_run,
    run_both,
)

PAIRS = [
    (encoder, actuator, arithmetic)
    for encoder in ENCODERS
    for actuator in ACTUATOR_FORMS
    for arithmetic in ("fixed", "float")
]


def sized(encoder: str, actuator: str, rng: random.Random, **options) -> dict:
    """Options naming the pair, with a random size for each option the pair reads."""
    reads = ENCODER_FORMS[encoder].reads + ACTUATOR_FORMS[actuator].reads
    sizes = {name: rng.randint(1, SMALL[name]) for name in reads}
    return {"encoder": encoder, "actuator": actuator, **sizes, **options}


def test_the_configurations_choices_are_the_registries_names():
    assert ENCODERS == tuple(n for n, f in ENCODER_FORMS.items() if not f.critic_only)
    assert ENCODERS[0] == Config().encoder
    assert ACTUATORS == tuple(ACTUATOR_FORMS) and ACTUATORS[0] == Config().actuator
    assert set(arrays.ARRAY_ENCODERS) == set(ENCODER_FORMS)


@pytest.mark.parametrize("encoder, actuator, arithmetic", PAIRS)
def test_batch_equals_machine_for_every_encoder_and_actuator(encoder, actuator, arithmetic):
    rng = random.Random(f"{encoder} {actuator} {arithmetic}")
    for goal_inputs in (False, True):
        options = sized(encoder, actuator, rng, arithmetic=arithmetic, goal_inputs=goal_inputs)
        options["joints"] = rng.randint(1, MOST_JOINTS.get(encoder, 4))
        run = random_run(rng, options, 3)
        b, ms = batch(run, options, chunk=2), machines(run, options)
        assert_same(b, ms)
        run_both(b, ms, 25)
        assert_same(b, ms)


@pytest.mark.parametrize("encoder", ENCODER_FORMS)
def test_each_encoders_forms_give_the_same_inputs(encoder):
    rng = random.Random(encoder)
    form = ENCODER_FORMS[encoder]
    if form.critic_only:  # the payoff critic's own coding
        options = dict(critic=True, critic_kind="payoff", critic_encoder=encoder)
        config = Config(joints=2, **options).critic_coding
    else:
        config = Config(joints=2, **sized(encoder, "increment", rng))
    positions = np.array([[rng.randint(-300, 300) for _ in range(9)] for _ in range(2)])
    scalar = [form.scalar(config, list(column)) for column in positions.T]
    assert all(len(x) == 2 * form.size(config) for x in scalar)
    assert arrays.ARRAY_ENCODERS[encoder](config, positions).T.tolist() == scalar
    floats = form.floats(config, positions.astype(np.float64))
    assert (np.abs(floats * 100 - np.array(scalar).T) <= 1).all()  # cells round down
    assert config.inputs_per_joint == form.size(config)
    assert encoders.position_inputs(config, list(positions[:, 0])) == scalar[0]


@pytest.mark.parametrize("actuator", ACTUATOR_FORMS)
def test_each_actuators_array_form_moves_as_its_scalar_form(actuator):
    rng = random.Random(actuator)
    config = Config(joints=3, **sized("ramps", actuator, rng))
    mode = ACTUATOR_FORMS[actuator]
    p = np.array([[rng.randint(-32768, 32767) for _ in range(20)] for _ in range(3)], np.int16)
    v = np.array([[rng.randint(-20, 20) for _ in range(20)] for _ in range(3)], np.int16)
    d = np.array([[rng.randint(-300, 300) for _ in range(20)] for _ in range(3)], np.int16)
    want = [
        mode.scalar(config, tuple(p[:, k].tolist()), tuple(v[:, k].tolist()), d[:, k].tolist())
        for k in range(20)
    ]
    pos, vel = p.copy(), v.copy()
    mode.move(config, pos, vel, d)
    assert [(tuple(pos[:, k].tolist()), tuple(vel[:, k].tolist())) for k in range(20)] == want
    assert config.has_velocity == mode.velocity


@pytest.mark.parametrize("actuator", ACTUATOR_FORMS)
def test_the_float_act_is_one_for_the_machine_and_the_batch(actuator):
    rng = random.Random(actuator)
    config = Config(joints=2, arithmetic="float", **sized("ramps", actuator, rng))
    p = np.array([[3.5, -7.0, 20.0], [0.25, 99.0, -40.0]])
    v = np.array([[1.0, -2.0, 0.0], [3.0, 0.0, -1.0]])
    y = np.array([[1.0, -1.0, 0.0], [0.0, 1.0, -1.0]])
    a = np.array([[2.5, -13.75, 0.5], [40.0, -0.25, 7.0]])
    stepsize = np.array([1, 3, -2])
    moved, speed = actuators.act_float(config, p, v, y, a, stepsize)
    pos, vel = p.copy(), v.copy()
    arrays.act(config, pos, vel, y, stepsize, a)
    assert pos.tolist() == moved.tolist() and vel.tolist() == speed.tolist()
    assert p.tolist() == [[3.5, -7.0, 20.0], [0.25, 99.0, -40.0]]  # act_float moves a copy


def test_the_activation_is_needed_where_a_mode_is_driven_by_it():
    for name, mode in ACTUATOR_FORMS.items():
        config = Config(joints=1, actuator=name)
        cells = np.zeros((1, 1), np.int16)
        if mode.by_activation:
            message = f"the {name} actuator needs the activations S \\+ noise"
            with pytest.raises(ValueError, match=message):
                actuators.act(config, (0,), None, (100,))
            with pytest.raises(ValueError, match=message):
                arrays.act(config, cells, cells.copy(), cells.copy(), 1)
            with pytest.raises(ValueError, match=message):
                actuators.act_float(config, [0.0], None, [1.0])
        else:
            assert actuators.act(config, (0,), None, (100,))[0] == (1,)


@pytest.mark.parametrize(
    "actuator, velocity, by_activation, inputs",
    [
        ("increment", False, False, 6),
        ("variable", False, True, 6),
        ("velocity", True, False, 12),
        ("acceleration", True, False, 12),
    ],
)
def test_what_each_mode_carries_and_reads(actuator, velocity, by_activation, inputs):
    # the velocity modes carry a velocity, and two velocity ramps per joint end X
    mode = ACTUATOR_FORMS[actuator]
    assert (mode.velocity, mode.by_activation) == (velocity, by_activation)
    assert Config(actuator=actuator).inputs == inputs
