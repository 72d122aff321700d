"""The Python API refuses a wrong kind of argument as Python's own functions do:
a TypeError naming the argument (bools are not ints here), nothing changed."""

import numpy as np
import pytest

from asn import Machine
from asn.batch import Batch
from asn.core.machine import PLANT_PROTOCOL

# (call on a fresh Machine, the message it raises)
MACHINE_CALLS = [
    (lambda m: m.steps("3"), "steps() argument 'n' must be int, not str"),
    (lambda m: m.steps(1.5), "steps() argument 'n' must be int, not float"),
    (lambda m: m.steps(True), "steps() argument 'n' must be int, not bool"),
    (lambda m: m.steps(None), "steps() argument 'n' must be int, not NoneType"),
    (lambda m: m.move_to(1.5, 0, 0), "move_to() argument 1 must be int, not float"),
    (lambda m: m.move_to(0, 0, "2"), "move_to() argument 3 must be int, not str"),
    (lambda m: m.move_to(0, False, 0), "move_to() argument 2 must be int, not bool"),
    (lambda m: m.set_goal(0, 0.5, 0), "set_goal() argument 2 must be int, not float"),
    (lambda m: m.store_pos(0.0, 5), "store_pos() argument 'i' must be int, not float"),
    (lambda m: m.store_pos(0, "5"), "store_pos() argument 'value' must be int, not str"),
    (lambda m: m.cellnc(True), "cellnc() argument 'j' must be int, not bool"),
    (lambda m: setattr(m, "rnd", 1.5), "rnd() argument 'value' must be int, not float"),
    (lambda m: setattr(m, "stepsize", True), "stepsize() argument 'value' must be int, not bool"),
    (lambda m: setattr(m, "c", 1.5), "Machine.c must be int, not float"),
    (lambda m: setattr(m, "std", "200"), "Machine.std must be int, not str"),
    (lambda m: setattr(m, "p", 2.5), "Machine.p must be int, not float"),
    (lambda m: setattr(m, "nsteps", True), "Machine.nsteps must be int, not bool"),
    (
        lambda m: setattr(m, "weights", np.full((3, 6), 0.5)),
        "weights() argument 'value' must be whole numbers, not float64",
    ),
    (
        lambda m: setattr(m, "weights", np.full((3, 6), True)),
        "weights() argument 'value' must be whole numbers, not bool",
    ),
]


@pytest.mark.parametrize(("call", "message"), MACHINE_CALLS)
def test_a_machine_refuses_a_wrong_kind_and_changes_nothing(call, message):
    m = Machine()
    m.move_to(10, 10, 10)
    before = m.to_dict()
    with pytest.raises(TypeError) as raised:
        call(m)
    assert str(raised.value) == message
    assert m.to_dict() == before


# (keywords of Machine(...), the message)
CONSTRUCTOR_CALLS = [
    ({"rnd": 1.5}, "Machine() argument 'rnd' must be int, not float"),
    ({"rnd": True}, "Machine() argument 'rnd' must be int, not bool"),
    ({"c": "100"}, "Machine() argument 'c' must be int, not str"),
    ({"std": 200.0}, "Machine() argument 'std' must be int, not float"),
]


@pytest.mark.parametrize(("keywords", "message"), CONSTRUCTOR_CALLS)
def test_the_machine_constructor_names_its_argument(keywords, message):
    with pytest.raises(TypeError, match=f"^{message}$".replace("(", r"\(").replace(")", r"\)")):
        Machine(**keywords)


def test_ints_of_every_kind_are_still_taken():
    m = Machine(np.int64(45974), c=np.int16(100), std=200)
    m.move_to(np.int16(10), 10, np.int64(10))
    m.set_goal(0, np.int32(0), 0)
    m.init()
    m.steps(np.int64(10))
    m.weights = np.zeros((3, 6)) + m.weights  # whole floats, as w / 1 gives
    assert (m.position, m.nsteps) == ((8, 14, 6), 10)


def test_the_float_variant_takes_a_float_payoff_but_not_a_float_c():
    m = Machine(arithmetic="float")
    m.p = 2.5
    assert m.p == 2.5
    with pytest.raises(TypeError, match="^Machine.c must be int, not float$"):
        m.c = 2.5
    with pytest.raises(TypeError, match="^Machine.r must be a number, not str$"):
        m.r = "1"


def test_float_hidden_weights_take_fractions_and_fixed_ones_do_not():
    fixed, floating = Machine(hidden=2), Machine(hidden=2, arithmetic="float")
    half = np.full(fixed.hidden_weights.shape, 0.5)
    floating.hidden_weights = half
    assert floating.hidden_weights.tolist() == half.tolist()
    with pytest.raises(TypeError, match="'value' must be whole numbers, not float64"):
        fixed.hidden_weights = half
    with pytest.raises(TypeError, match="'value' must be numbers, not <U1"):
        floating.hidden_weights = np.full(half.shape, "a")
    for scalar, kind in ((True, "bool"), ("a", "str")):
        message = f"^hidden_weights\\(\\) argument 'value' must be a number, not {kind}$"
        with pytest.raises(TypeError, match=message):
            floating.hidden_weights = scalar
    with pytest.raises(ValueError, match="must have shape"):  # a number, of the wrong shape
        floating.hidden_weights = 0.5
    assert floating.hidden_weights.tolist() == half.tolist()


@pytest.mark.parametrize(("n", "steps"), [(0, 1), (-5, 1), (1, 1), (2, 2)])
def test_steps_runs_at_least_one_step(n, steps):
    m = Machine()
    m.steps(n)
    assert m.nsteps == steps


class _Lacking:
    """A plant with all but set_goal, and a stepsize that is a method's name only."""

    stepsize = 1
    goal = (0, 0, 0)
    act = 3  # not callable

    def sense(self):
        return (0, 0, 0)

    def eval(self):
        return 0

    def move_to(self, *joints):
        pass


def test_a_plant_without_the_protocol_is_a_type_error_naming_what_it_lacks():
    with pytest.raises(TypeError) as raised:
        Machine(plant=object())
    message = str(raised.value)
    assert message.startswith("a plant must have stepsize, goal, sense(), act(moves), eval()")
    assert message.endswith(
        "object lacks "
        + ", ".join(
            name if name in ("stepsize", "goal") else f"{name}()" for name in PLANT_PROTOCOL
        )
    )
    with pytest.raises(TypeError, match=r"; _Lacking lacks act\(\), set_goal\(\)$"):
        Machine(plant=_Lacking())


def test_a_plant_with_the_protocol_is_taken_and_its_goal_property_not_read():
    from asn.core.machine import _check_protocol

    calls = []

    class Plant(_Lacking):
        def act(self, moves):
            pass

        def set_goal(self, *goal):
            pass

        @property
        def goal(self):
            calls.append("goal")
            return (0, 0, 0)

    _check_protocol(Plant())
    assert calls == []
    assert Machine(plant=Plant()).position == (0, 0, 0)


# (keywords of Batch(...), the message)
BATCH_CALLS = [
    ({"rnd": "3"}, "Batch() argument 'rnd' must be int, not str"),
    ({"rnd": [1.5, 2]}, "Batch() argument 'rnd' must be whole numbers, not float64"),
    ({"rnd": [True, False]}, "Batch() argument 'rnd' must be whole numbers, not bool"),
    ({"rnd": 1, "c": 1.5}, "Batch() argument 'c' must be int, not float"),
    ({"rnd": 1, "std": True}, "Batch() argument 'std' must be int, not bool"),
    (
        {"rnd": 1, "stepsize": [1, "2"]},
        "Batch() argument 'stepsize' must be whole numbers, not <U21",
    ),
    (
        {"rnd": 1, "start": (1.5, 0, 0)},
        "Batch() argument 'start' must be whole numbers, not float64",
    ),
    (
        {"rnd": 1, "goal": (0, 0, np.nan)},
        "Batch() argument 'goal' must be whole numbers, not float64",
    ),
    ({"rnd": 1, "r": None}, "Batch() argument 'r' must be int, not NoneType"),
    ({"rnd": 1, "chunk": 2.0}, "Batch() argument 'chunk' must be int, not float"),
    ({"rnd": 1, "cells": True}, "Batch() argument 'cells' must be int, not bool"),
    ({"rnd": 1, "inputs": "6"}, "Batch() argument 'inputs' must be int, not str"),
]


@pytest.mark.parametrize(("keywords", "message"), BATCH_CALLS)
def test_the_batch_constructor_names_its_argument(keywords, message):
    with pytest.raises(TypeError) as raised:
        Batch(**keywords)
    assert str(raised.value) == message


def test_a_batch_takes_whole_arrays_and_refuses_a_wrong_steps_count():
    b = Batch(np.array([45974, 1]), start=np.array([10.0, 10.0, 10.0]), c=np.int16(100))
    assert b.position.tolist() == [[10, 10, 10]] * 2
    for n, kind in (("3", "str"), (2.0, "float"), (True, "bool")):
        with pytest.raises(TypeError, match=f"^steps\\(\\) argument 'n' must be int, not {kind}$"):
            b.steps(n)
    assert b.nsteps == 0
