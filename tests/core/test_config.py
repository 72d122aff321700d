"""The general core's configuration: defaults, sizes, refusals, SAVE dictionaries,
and the learning options' defaults, ranges and refusals."""

import json

import numpy as np
import pytest

from asn.core.config import ACTUATORS, ENCODERS, EVALUATIONS, Config


def test_the_default_is_the_1982_program():
    c = Config()
    assert (c.joints, c.encoder, c.goal_inputs, c.actuator, c.arithmetic) == (
        3,
        "ramps",
        False,
        "increment",
        "fixed",
    )
    assert (c.inputs, c.cells) == (6, 3)  # block 300: NUM-INPUTS, NUM-CELLS
    assert c.is_1982 and not c.has_velocity
    assert (c.boxes, c.tilings, c.tiles, c.max_step, c.speed_limit) == (5, 4, 5, 10, 4)
    assert Config.from_options() == c


@pytest.mark.parametrize(
    "options, inputs, cells",
    [
        ({}, 6, 3),
        ({"joints": 1}, 2, 1),
        ({"joints": 8}, 16, 8),
        ({"goal_inputs": True}, 12, 3),
        ({"encoder": "boxes"}, 15, 3),  # 3 x 5 boxes
        ({"encoder": "boxes", "boxes": 7, "joints": 2, "goal_inputs": True}, 28, 2),
        ({"encoder": "tiles"}, 60, 3),  # 3 x 4 tilings x 5
        (
            {"encoder": "tiles", "tilings": 2, "tiles": 3, "joints": 1, "actuator": "velocity"},
            8,
            1,
        ),  # 6 + 2 velocity
        ({"actuator": "acceleration", "goal_inputs": True}, 18, 3),  # 6 + 6 + 6
        ({"actuator": "variable"}, 6, 3),  # no velocity
        ({"encoder": "tiles", "tilings": 100, "tiles": 163, "joints": 2}, 32600, 2),
        ({"encoder": "tiles", "tilings": 31, "tiles": 151, "joints": 7}, 32767, 7),  # the most
    ],
)
def test_sizes(options, inputs, cells):
    c = Config.from_options(**options)
    assert (c.inputs, c.cells) == (inputs, cells)
    assert c.position_inputs + c.goal_input_count + c.velocity_inputs == inputs


@pytest.mark.parametrize(
    "options, is_1982",
    [
        ({}, True),
        ({"boxes": 9, "tilings": 3, "max_step": 2, "speed_limit": 7}, True),  # unused sizes
        ({"joints": 2}, False),
        ({"encoder": "boxes"}, False),
        ({"goal_inputs": True}, False),
        ({"actuator": "variable"}, False),
        ({"actuator": "velocity"}, False),
        ({"arithmetic": "float"}, False),
    ],
)
def test_is_1982(options, is_1982):
    assert Config.from_options(**options).is_1982 is is_1982


@pytest.mark.parametrize(
    "options, message",
    [
        ({"joints": 0}, "joints must be an integer in 1..8, not 0"),
        ({"joints": 9}, "joints must be an integer in 1..8, not 9"),
        ({"joints": 2.0}, "joints must be an integer in 1..8, not 2.0"),
        ({"joints": "3"}, "joints must be an integer in 1..8, not '3'"),
        ({"joints": True}, "joints must be an integer in 1..8, not True"),
        ({"encoder": "box"}, "encoder must be one of 'ramps', 'boxes', 'tiles', 'box-table', not 'box'"),
        (
            {"actuator": "torque"},
            "actuator must be one of 'increment', 'variable', "
            "'velocity', 'acceleration', not 'torque'",
        ),
        ({"arithmetic": "double"}, "arithmetic must be one of 'fixed', 'float', not 'double'"),
        ({"boxes": 0}, "boxes must be an integer in 1..200, not 0"),
        ({"boxes": 201}, "boxes must be an integer in 1..200, not 201"),
        ({"tiles": 70000}, "tiles must be an integer in 1..200, not 70000"),
        ({"tilings": 101}, "tilings must be an integer in 1..100, not 101"),
        ({"tilings": 0}, "tilings must be an integer in 1..100, not 0"),
        ({"max_step": 0}, "max_step must be an integer in 1..100, not 0"),
        ({"speed_limit": 101}, "speed_limit must be an integer in 1..100, not 101"),
        ({"goal_inputs": 1}, "goal_inputs must be True or False, not 1"),
        (
            {"jionts": 3},
            "unknown option 'jionts': the options are joints, encoder, boxes, "
            "tilings, tiles, goal_inputs, actuator, max_step, speed_limit, "
            "arithmetic, evaluation, eval_every, goal_radius, delay, trace, "
            "critic, beta, gamma, critic_trace, hidden, obstacle, critic_kind, "
            "critic_encoder, step_cost, noise",
        ),
        ({"noise": "independent"}, "noise 'independent' needs arithmetic 'float'"),
        (
            {"noise": "numpy", "arithmetic": "float"},
            "noise must be one of 'lcg', 'independent', not 'numpy'",
        ),
        ({"hidden": 33}, "hidden must be an integer in 0..32, not 33"),
        ({"hidden": -1}, "hidden must be an integer in 0..32, not -1"),
        ({"hidden": 2.0}, "hidden must be an integer in 0..32, not 2.0"),
        (
            {"obstacle": 7},
            "obstacle must be None or 3 pairs (lo, hi) of cells with lo <= hi, not 7",
        ),
        (
            {"obstacle": [[0, 1]] * 2},
            "obstacle must be None or 3 pairs (lo, hi) of cells with lo <= hi, not [[0, 1], [0, 1]]",
        ),
        (
            {"obstacle": [[0, 1], [0, 1], [2, 1]]},
            "obstacle must be None or 3 pairs (lo, hi) of cells with lo <= hi, "
            "not [[0, 1], [0, 1], [2, 1]]",
        ),
        (
            {"obstacle": [[0, 1], [0, 1], [0, 40000]]},
            "obstacle must be None or 3 pairs (lo, hi) of cells with lo <= hi, "
            "not [[0, 1], [0, 1], [0, 40000]]",
        ),
        (
            {"obstacle": [[0, 1], [0, True], [0, 1]]},
            "obstacle must be None or 3 pairs (lo, hi) of cells with lo <= hi, "
            "not [[0, 1], [0, True], [0, 1]]",
        ),
        (
            {"obstacle": [[0, 1], [0, 1], [0, 1, 2]]},
            "obstacle must be None or 3 pairs (lo, hi) of cells with lo <= hi, "
            "not [[0, 1], [0, 1], [0, 1, 2]]",
        ),
        (
            {"joints": 2, "obstacle": [[0, 1], [0, 1], [0, 1]]},
            "obstacle must be None or 2 pairs (lo, hi) of cells with lo <= hi, "
            "not [[0, 1], [0, 1], [0, 1]]",
        ),
        (
            {"encoder": "tiles", "tilings": 100, "tiles": 200, "joints": 2},
            "tiles of this size needs 40000 inputs, which does not fit in a cell (at most 32767)",
        ),
        (
            {"encoder": "tiles", "tilings": 100, "tiles": 163, "joints": 2, "goal_inputs": True},
            "tiles of this size needs 65200 inputs, which does not fit in a cell (at most 32767)",
        ),
    ],
)
def test_an_impossible_configuration_is_one_line(options, message):
    with pytest.raises(ValueError) as caught:
        Config.from_options(**options)
    assert str(caught.value) == message
    assert "\n" not in str(caught.value)


def test_numpy_integers_are_accepted_as_plain_ints():
    c = Config(joints=np.int64(2), boxes=np.int32(4))
    assert type(c.joints) is int and type(c.boxes) is int
    assert json.loads(json.dumps(c.to_dict())) == c.to_dict()


@pytest.mark.parametrize(
    "options",
    [
        {},
        {"joints": 1, "encoder": "boxes", "boxes": 12},
        {"joints": 8, "encoder": "tiles", "tilings": 3, "tiles": 9, "goal_inputs": True},
        {"actuator": "variable", "max_step": 3, "arithmetic": "float"},
        {"actuator": "acceleration", "speed_limit": 6},
        {"hidden": 5, "obstacle": [[20, 30], [-40, 40], [-40, 40]]},
        {"joints": 1, "hidden": 32, "obstacle": ((-32768, 32767),), "arithmetic": "float"},
    ]
    + [{"encoder": e, "actuator": a} for e in ENCODERS for a in ACTUATORS],
)
def test_a_save_dictionary_round_trips_through_json(options):
    c = Config.from_options(**options)
    data = json.loads(json.dumps(c.to_dict()))
    assert Config.from_dict(data) == c
    assert set(data) == {
        "joints",
        "encoder",
        "boxes",
        "tilings",
        "tiles",
        "goal_inputs",
        "actuator",
        "max_step",
        "speed_limit",
        "arithmetic",
        "evaluation",
        "eval_every",
        "goal_radius",
        "delay",
        "trace",
        "critic",
        "beta",
        "gamma",
        "critic_trace",
        "hidden",
        "obstacle",
        "critic_kind",
        "critic_encoder",
        "step_cost",
        "noise",
    }


def test_a_missing_key_takes_its_1982_default():
    assert Config.from_dict({}) == Config()
    assert Config.from_dict({"joints": 2}) == Config(joints=2)


@pytest.mark.parametrize(
    "data, message",
    [
        ({"hidden_layer": 3}, "unknown option 'hidden_layer'"),
        ({"critic": 1}, "critic must be True or False, not 1"),
        (
            {"evaluation": "sometimes"},
            "evaluation must be one of 'every-step', 'every', 'goal', 'delayed', not 'sometimes'",
        ),
        ({"joints": "3"}, "joints must be an integer in 1..8, not '3'"),
        ({"goal_inputs": "true"}, "goal_inputs must be True or False, not 'true'"),
        ({"encoder": None}, "encoder must be one of 'ramps', 'boxes', 'tiles', 'box-table', not None"),
        ([("joints", 3)], "a configuration must be a mapping, not list"),
    ],
)
def test_from_dict_is_strict(data, message):
    with pytest.raises(ValueError, match="^" + message.replace("(", r"\(").replace(")", r"\)")):
        Config.from_dict(data)


def test_replace_validates_again():
    c = Config().replace(encoder="boxes", boxes=3)
    assert (c.encoder, c.boxes, c.inputs) == ("boxes", 3, 9)
    with pytest.raises(ValueError, match="^boxes must be"):
        c.replace(boxes=-1)
    with pytest.raises(ValueError, match="^unknown option 'box'"):
        c.replace(box=3)


def test_a_configuration_is_frozen():
    with pytest.raises(AttributeError):
        Config().joints = 4


@pytest.mark.parametrize(
    "joints, values, result",
    [
        (3, (0, 0, 0), (0, 0, 0)),
        (2, [-32768, 32767], (-32768, 32767)),
        (1, (np.int16(-5),), (-5,)),
    ],
)
def test_joint_values_accepts_cells(joints, values, result):
    got = Config(joints=joints).joint_values("goal", values)
    assert got == result and all(type(v) is int for v in got)


@pytest.mark.parametrize(
    "joints, values",
    [
        (3, (0, 0)),  # too few
        (3, (0, 0, 0, 0)),  # too many
        (3, (0, 0, 32768)),  # outside the cell range
        (3, (-32769, 0, 0)),
        (3, (0, 0.5, 0)),  # not an integer
        (3, (0, True, 0)),
        (3, 7),  # not a sequence
    ],
)
def test_joint_values_refuses_with_one_line(joints, values):
    with pytest.raises(ValueError) as caught:
        Config(joints=joints).joint_values("goal", values)
    assert str(caught.value).startswith(f"goal must be {joints} integers in -32768..32767, not ")


# == the learning options ======================================================
# evaluation, eval_every, goal_radius, delay, trace, critic, beta, gamma and
# critic_trace, as asn.core.config's docstring and the README give them: the
# defaults (eval_every=10, goal_radius=5, delay=1; beta, gamma, critic_trace
# 50, 95, 80 hundredths, BSA83's 0.5, 0.95, 0.8), each range's two ends taken
# and the values just outside refused with one line, and which of them make a
# configuration learn otherwise than 1982.

# option, least, greatest (asn.core.config's docstring: "2..1000", "0..100", ...)
BOUNDS = [
    ("eval_every", 2, 1000),
    ("goal_radius", 0, 100),
    ("delay", 1, 100),
    ("trace", 0, 99),
    ("beta", 0, 100),
    ("gamma", 0, 100),
    ("critic_trace", 0, 99),
]


def test_the_learning_defaults():
    c = Config()
    assert (c.evaluation, c.eval_every, c.goal_radius, c.delay) == ("every-step", 10, 5, 1)
    assert (c.trace, c.critic, c.beta, c.gamma, c.critic_trace) == (0, False, 50, 95, 80)
    assert type(c.critic) is bool
    data = c.to_dict()
    assert {
        k: data[k]
        for k in (
            "evaluation",
            "eval_every",
            "goal_radius",
            "delay",
            "trace",
            "critic",
            "beta",
            "gamma",
            "critic_trace",
        )
    } == {
        "evaluation": "every-step",
        "eval_every": 10,
        "goal_radius": 5,
        "delay": 1,
        "trace": 0,
        "critic": False,
        "beta": 50,
        "gamma": 95,
        "critic_trace": 80,
    }


def test_the_evaluations_are_the_documented_four():
    assert EVALUATIONS == ("every-step", "every", "goal", "delayed")
    for evaluation in EVALUATIONS:
        assert Config(evaluation=evaluation).evaluation == evaluation


@pytest.mark.parametrize("name, least, greatest", BOUNDS)
def test_both_ends_are_taken(name, least, greatest):
    for value in (least, least + 1, greatest - 1, greatest):
        c = Config.from_options(**{name: value})
        assert getattr(c, name) == value
    c = Config.from_options(**{name: np.int16(greatest)})
    assert type(getattr(c, name)) is int and getattr(c, name) == greatest


@pytest.mark.parametrize("name, least, greatest", BOUNDS)
@pytest.mark.parametrize("side", ["below", "above", "float", "bool"])
def test_outside_is_refused_with_one_line(name, least, greatest, side):
    value = {"below": least - 1, "above": greatest + 1, "float": float(least), "bool": True}[side]
    with pytest.raises(ValueError) as caught:
        Config.from_options(**{name: value})
    assert str(caught.value) == f"{name} must be an integer in {least}..{greatest}, not {value!r}"


@pytest.mark.parametrize("value", ["every_step", "EVERY", "", None, 1])
def test_an_unknown_evaluation_is_refused(value):
    with pytest.raises(ValueError) as caught:
        Config(evaluation=value)
    assert str(caught.value) == (
        f"evaluation must be one of 'every-step', 'every', 'goal', 'delayed', not {value!r}"
    )


@pytest.mark.parametrize("value", [1, 0, "True", None, np.bool_(True)])
def test_critic_is_a_bool(value):
    with pytest.raises(ValueError) as caught:
        Config(critic=value)
    assert str(caught.value) == f"critic must be True or False, not {value!r}"


@pytest.mark.parametrize(
    "options, otherwise",
    [
        ({}, False),
        # the sizes of evaluations and a critic not in use change nothing
        (
            {
                "eval_every": 2,
                "goal_radius": 0,
                "delay": 100,
                "beta": 0,
                "gamma": 0,
                "critic_trace": 0,
            },
            False,
        ),
        (
            {"eval_every": 1000, "goal_radius": 100, "beta": 100, "gamma": 100, "critic_trace": 99},
            False,
        ),
        ({"evaluation": "every"}, True),
        ({"evaluation": "goal"}, True),
        ({"evaluation": "delayed"}, True),
        ({"trace": 1}, True),
        ({"trace": 99}, True),
        ({"critic": True}, True),
        ({"evaluation": "goal", "trace": 50, "critic": True}, True),
    ],
)
def test_what_learns_otherwise(options, otherwise):
    c = Config.from_options(**options)
    assert c.learns_otherwise is otherwise
    assert c.is_1982 is (not otherwise)


@pytest.mark.parametrize(
    "options",
    [
        {"evaluation": "every", "eval_every": 1000},
        {"evaluation": "goal", "goal_radius": 0},
        {"evaluation": "delayed", "delay": 100},
        {"trace": 99, "critic": True, "beta": 0, "gamma": 100, "critic_trace": 0},
    ],
)
def test_a_learning_configuration_round_trips(options):
    c = Config.from_options(**options)
    assert Config.from_dict(json.loads(json.dumps(c.to_dict()))) == c
    assert Config.from_dict({k: v for k, v in options.items()}) == c
