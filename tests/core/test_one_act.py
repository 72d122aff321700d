"""ACT's position is worked out once a step, by the machine (block 313's ACT)."""

import pytest

from asn import Machine
from asn.core import plant as plant_module
from asn.core.plant import CartesianManipulator, FloatArm

CONFIGS = [
    {},
    {"actuator": "velocity"},
    {"actuator": "acceleration", "arithmetic": "float"},
    {"actuator": "variable"},
    {"obstacle": ((-50, 50), (-50, 50), (5, 8))},
    {"arithmetic": "float", "obstacle": ((-50, 50), (-50, 50), (5, 8))},
]


def _run(options):
    m = Machine(1234, **options)
    m.move_to(10, 10, 10)
    m.init()
    m.longv = 1  # the word-by-word step, not the fused one
    for _ in range(60):
        m.step()
    return m


@pytest.mark.parametrize("options", CONFIGS)
def test_the_simulated_arm_does_not_compute_act_again(options, monkeypatch):
    want = _run(options)

    def refuse(*args, **kwargs):
        raise AssertionError("the arm recomputed ACT")

    monkeypatch.setattr(plant_module, "actuate", refuse)
    monkeypatch.setattr(plant_module, "act_float", refuse)
    monkeypatch.setattr(plant_module, "block", refuse)
    got = _run(options)
    assert got.to_dict() == want.to_dict()
    assert got.plant.sense() == got.last_position and got.plant.velocity == got.velocity


@pytest.mark.parametrize("arm", [CartesianManipulator, FloatArm])
def test_the_arm_alone_still_computes_act(arm):
    a = arm(config=Machine(actuator="acceleration").config)
    a.move_to(1, 2, 3)
    a.act((1, -1, 0))
    a.act((1, -1, 0))
    assert a.sense() == (4, -1, 3) and a.velocity == (2, -2, 0)


def test_arrive_runs_a_subclass_act_and_leaves_no_arrival_behind():
    class Counting(CartesianManipulator):
        calls = 0

        def act(self, moves):
            Counting.calls += 1
            super().act(moves)

    arm = Counting()
    arm.arrive((1, 1, 1), (7, 8, 9), (0, 0, 0))
    assert Counting.calls == 1 and arm.sense() == (7, 8, 9)
    arm.act((1, 0, -1))  # no arrival left: computed
    assert arm.sense() == (8, 8, 8)


def test_arrive_checks_the_moves_as_act_does():
    arm = CartesianManipulator()
    with pytest.raises(ValueError, match="moves"):
        arm.arrive((1, 1), (7, 8, 9), (0, 0, 0))
    assert arm.sense() == (0, 0, 0)
    arm.act((1, 1, 1))
    assert arm.sense() == (1, 1, 1)
