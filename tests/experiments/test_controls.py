"""The positive control: the greedy controller that knows the goal, worked
by hand through each actuator, and equal to the perfect controller's bound
with the increment actuator."""

import numpy as np
import pytest

from asn.core.config import Config
from asn.experiments import actuator
from asn.experiments.controls import greedy_distance, greedy_run
from asn.experiments.measures import perfect_bound

# (actuator, start, goal, steps, end): each joint on its own
BY_HAND = [
    ("increment", (10, 10, 10), (0, 0, 0), 4, (6, 6, 6)),
    ("increment", (2, 0, -1), (0, 0, 0), 5, (0, 0, 0)),  # stops on the goal
    ("increment", (0, 0, 0), (3, -2, 0), 2, (2, -2, 0)),
    ("variable", (10, 0, -7), (0, 0, 0), 1, (0, 0, 0)),  # one step closes a gap <= max_step
    ("velocity", (3, 0, 0), (0, 0, 0), 1, (2, 0, 0)),
    ("velocity", (3, 0, 0), (0, 0, 0), 4, (0, 0, 0)),
    # a double integrator: push (p 1, v -1), coast onto the goal (p 0, v -1),
    # then brake (p 0, v 0): each step the move nearest the goal
    ("acceleration", (2, 0, 0), (0, 0, 0), 1, (1, 0, 0)),
    ("acceleration", (2, 0, 0), (0, 0, 0), 2, (0, 0, 0)),
    ("acceleration", (2, 0, 0), (0, 0, 0), 3, (0, 0, 0)),
]


@pytest.mark.parametrize("mode, start, goal, steps, end", BY_HAND)
def test_the_greedy_controller_by_hand(mode, start, goal, steps, end):
    got = greedy_run(Config(actuator=mode), [start], goal, steps)
    assert got.tolist() == [list(map(float, end))]


def test_a_variable_step_is_held_to_max_step():
    config = Config(actuator="variable", max_step=3)
    assert greedy_run(config, [(10, -10, 1)], (0, 0, 0), 1).tolist() == [[7.0, -7.0, 0.0]]


def test_the_acceleration_control_stops_rather_than_circles():
    config = Config(actuator="acceleration")
    path = [greedy_run(config, [(60, -80, 5)], (0, 0, 0), n)[0].tolist() for n in (60, 99, 100)]
    assert path[1] == path[2] == [0.0, 0.0, 0.0]


def test_with_the_increment_actuator_it_reaches_the_bound():
    rng = np.random.default_rng(4)
    starts = rng.integers(-100, 101, size=(50, 3))
    goal = (7, -20, 33)
    for steps in (0, 10, 60, 200):
        got = greedy_distance(Config(), starts, goal, steps)
        assert got.tolist() == perfect_bound(starts, [goal], steps).tolist()


def test_the_actuator_experiment_s_control_line():
    assert actuator.control_line({}) == ""
    line = actuator.control_line({"increment": 0.0, "acceleration": 1.25})
    assert line == (
        "control (greedy on P, knows the goal), frozen d: increment 0.00, acceleration\n1.25\n"
    )
    assert actuator.control() == {mode: 0.0 for mode in actuator.LABELS}


def test_a_larger_stepsize_closes_the_gap_in_its_units():
    config = Config(actuator="variable")
    assert greedy_run(config, [(10, 0, -6)], (0, 0, 0), 1, stepsize=2).tolist() == [[0.0] * 3]
    assert greedy_run(Config(), [(10, 0, -6)], (0, 0, 0), 2, stepsize=2).tolist() == [
        [6.0, 0.0, -2.0]
    ]


def test_a_tie_goes_to_the_first_of_minus_one_zero_plus_one():
    # half a unit from the goal, two moves are equally near: -1 before 0 before +1
    got = greedy_run(Config(), [(0, 0, 0)], (0.5, -0.5, 0), 1)
    assert got.tolist() == [[0.0, -1.0, 0.0]]


def test_greedy_acceleration_carries_its_velocity():
    # from 3: push (p 2, v -1), push onto the goal (p 0, v -2), brake (p -1,
    # v -1), brake (p -1, v 0); a velocity dropped each step would go 2, 1, 0, 0
    config = Config(actuator="acceleration")
    path = [greedy_run(config, [(3, 0, 0)], (0, 0, 0), n)[0][0] for n in (1, 2, 3, 4)]
    assert path == [2.0, 0.0, -1.0, -1.0]
