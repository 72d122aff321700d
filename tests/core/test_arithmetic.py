"""The machine's two arithmetics, rule by rule (asn.core.arithmetic), as tables."""

import pytest

from asn import Machine
from asn.core import arithmetic
from asn.core.arithmetic import Cells, Floats, for_config
from asn.core.config import Config
from asn.core.network import FloatNetwork, Network
from asn.core.plant import CartesianManipulator, FloatArm


@pytest.mark.parametrize(
    "options, kind",
    [({}, Cells), ({"arithmetic": "fixed"}, Cells), ({"arithmetic": "float"}, Floats)],
)
def test_a_configuration_names_its_arithmetic(options, kind):
    assert for_config(Config(**options)) is kind
    m = Machine(**options)
    assert m.arith is kind and m.is_float is (kind is Floats)


def test_what_each_builds():
    assert (Cells.is_float, Cells.network, Cells.arm, Cells.zero) == (
        False,
        Network,
        CartesianManipulator,
        0,
    )
    assert (Floats.is_float, Floats.network, Floats.arm, Floats.zero) == (
        True,
        FloatNetwork,
        FloatArm,
        0.0,
    )
    assert type(Floats.zero) is float and type(Cells.zero) is int
    assert (Cells.weight_dtype, Floats.weight_dtype) == ("int64", "float64")
    assert set(arithmetic.__all__) == {"Cells", "Floats", "for_config"}


STORES = [
    # (kind, variable, value, stored)
    (Cells, "p", 40000, -25536),
    (Cells, "c", 2.9, 2),
    (Floats, "p", 40000, 40000.0),
    (Floats, "r", -1.5, -1.5),
    (Floats, "c", 40000, -25536),
    (Floats, "nsteps", 7.9, 7),
]


@pytest.mark.parametrize("kind, name, value, stored", STORES)
def test_a_variable_is_stored_as_its_arithmetic_says(kind, name, value, stored):
    got = kind.variable(name, value)
    assert got == stored and type(got) is type(stored)


@pytest.mark.parametrize(
    "kind, value, stored", [(Cells, 40000, -25536), (Cells, 3.7, 3), (Floats, 3, 3.0)]
)
def test_a_weight_is_stored_as_its_arithmetic_says(kind, value, stored):
    got = kind.weight(value)
    assert got == stored and type(got) is type(stored)


READINGS = [
    # (kind, reading, refused)
    (Cells, (1, 2, 3), False),
    (Cells, (), True),
    (Cells, (1, 2.0, 3), True),
    (Cells, (1, 32768, 3), True),
    (Cells, (-32768, 32767), False),
    (Cells, (True, 0), True),
    (Floats, (1.0, 2.5), False),
    (Floats, (1, 2, 3), False),  # whole cells pass too
    (Floats, (1.0, 2), True),  # a mix does not
    (Floats, (40000,), True),
]


@pytest.mark.parametrize("kind, reading, refused", READINGS)
def test_a_reading_is_refused_unless_it_is_one_value_per_joint(kind, reading, refused):
    assert kind.bad_reading(reading) is refused


@pytest.mark.parametrize(
    "kind, y, yexp, moves",
    [
        (Cells, [-100, 0, 100], -2, [-1, 0, 1]),
        (Cells, [-150, 99, 250], -2, [-1, 0, 2]),
        (Cells, [3, -4], 0, [3, -4]),
        (Floats, [-1.0, 0.0, 1.0], -2, [-1.0, 0.0, 1.0]),
    ],
)
def test_act_moves_are_y_over_one(kind, y, yexp, moves):
    assert kind.moves(y, yexp) == moves


@pytest.mark.parametrize(
    "kind, start, moves, stepsize, after",
    [
        (Cells, (10, -32768, 5), [1, -1, 0], 1, ((11, 32767, 5), (0, 0, 0))),
        (Cells, (0, 0, 0), [1, -1, 1], 3, ((3, -3, 3), (0, 0, 0))),
        (Floats, (0.0, 1.0, 2.0), [1.0, -1.0, 0.0], 2, ((2.0, -1.0, 2.0), (0.0, 0.0, 0.0))),
    ],
)
def test_act_arithmetic(kind, start, moves, stepsize, after):
    zero = (kind.zero,) * 3
    assert kind.acted(Config(), start, zero, moves, stepsize) == after


@pytest.mark.parametrize(
    "kind, pold, p, r",
    [(Cells, 3, 32767, -32764), (Cells, -32768, 1, 32767), (Floats, 3.0, 32767.0, -32764.0)],
)
def test_reinf(kind, pold, p, r):
    got = kind.reinf(pold, p)
    assert got == r and type(got) is type(r)


SHOWN = [
    # (kind, values, shown, placed, row, units)
    (Cells, (3, -4), (3, -4), (3, -4), [3, -4], (3, -4)),
    (Floats, (3.0, -4.256), (3, -4.26), (3.0, -4.256), [300, -426], [3, -4]),
    (Floats, (0.004, 2.5), (0.0, 2.5), (0.004, 2.5), [0, 250], [0, 2]),
]


@pytest.mark.parametrize("kind, values, shown, placed, row, units", SHOWN)
def test_how_values_are_shown(kind, values, shown, placed, row, units):
    assert kind.shown(values) == shown and type(kind.shown(values)) is tuple
    assert kind.placed(list(values)) == placed and type(kind.placed(list(values))) is tuple
    assert kind.shown_row(values) == row
    assert list(kind.units(values)) == list(units)


def test_encoding_per_arithmetic():
    goals = Config(goal_inputs=True)
    assert Cells.encode(Config(), (10, 0, -110)) == [12, 38, 25, 25, 100, 0]
    assert Cells.encode(goals, (10, 0, -110), (1, 2, 3))[6:] == [24, 26, 23, 27, 21, 29]
    real = Floats.encode(Config(), (10.0, 0.0, -110.0))
    assert type(real) is list and real == pytest.approx(
        [0.25 - 2 / 15, 0.25 + 2 / 15, 0.25, 0.25, 1, 0]
    )
    with_goal = Floats.encode(goals, (10.0, 0.0, -110.0), (1, 2, 3))
    assert with_goal[6:] == pytest.approx(
        [0.25 - 0.01 / 0.75, 0.25 + 0.01 / 0.75, 0.25 - 0.02 / 0.75, 0.25 + 0.02 / 0.75, 0.21, 0.29]
    )


def test_a_layer_is_shown_in_hundredths_in_float():
    class Layer:
        x, w, s, y = [0.25, 1.0], [[0.5, -0.014]], [1.234], [-1.0]

    assert Floats.shown_layer(Layer) == ([25, 100], [[50, -1]], [123], [-100])
    assert Cells.shown_layer(Layer) == (Layer.x, Layer.w, Layer.s, Layer.y)
