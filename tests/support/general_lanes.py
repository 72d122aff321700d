"""Random configurations run on Batch and on Machine side by side, for the general lanes' tests."""

from __future__ import annotations

import random

from asn import Machine
from asn.batch import Batch
from asn.core.actuators import ACTUATOR_FORMS
from asn.core.config import ACTUATORS, ENCODERS
from asn.core.encoders import ENCODER_FORMS

FLOAT_TOLERANCE = 1e-9
SMALL = {"boxes": 12, "tilings": 5, "tiles": 7, "max_step": 30, "speed_limit": 12}
"""The largest size of each option an encoder or actuator reads, small enough to step quickly."""
MOST_JOINTS = {"box-table": 2}
"""The most joints an encoder is tested with where its inputs grow with
them (the box table's are 22 ** joints: 484 at two joints)."""
RANDOM_ENCODERS = tuple(e for e in ENCODERS if e not in MOST_JOINTS)
"""The encoders random configurations of up to 8 joints draw from; the
others are run by the registry's table (tests/batch/test_encoder_actuator_tables.py)."""


def random_options(rng: random.Random, arithmetic: str = "fixed") -> dict:
    """One configuration of every option, sizes small enough to step quickly."""
    options = {
        "joints": rng.randint(1, 8),
        "encoder": rng.choice(RANDOM_ENCODERS),
        "goal_inputs": rng.random() < 0.5,
        "actuator": rng.choice(ACTUATORS),
        "arithmetic": arithmetic,
    }
    reads = ENCODER_FORMS[options["encoder"]].reads + ACTUATOR_FORMS[options["actuator"]].reads
    for name in reads:
        options[name] = rng.randint(1, SMALL[name])
    if rng.random() < 0.3:  # a size its encoder ignores
        options.setdefault("boxes", rng.randint(1, 200))
    return options


def random_run(rng: random.Random, options: dict, n: int) -> dict:
    """Per-machine RND, start, goal, C, STD and STEPSIZE (mixed or shared)."""
    joints = options.get("joints", 3)
    shared = rng.random() < 0.5

    def per_machine(choices):
        value = rng.choice(choices)
        return [value] * n if shared else [rng.choice(choices) for _ in range(n)]

    return {
        "rnd": [rng.randrange(65536) for _ in range(n)],
        "start": [[rng.randint(-150, 150) for _ in range(joints)] for _ in range(n)],
        "goal": [[rng.randint(-100, 100) for _ in range(joints)] for _ in range(n)],
        "c": per_machine([100, 0, 37, 1000, 5000, -100]),
        "std": per_machine([200, 0, 150, 1000]),
        "stepsize": per_machine([1, 2, 5, -3]),
    }


def machines(run: dict, options: dict) -> list:
    out = []
    for k, rnd in enumerate(run["rnd"]):
        m = Machine(rnd, c=run["c"][k], std=run["std"][k], **options)
        m.stepsize = run["stepsize"][k]
        m.set_goal(*run["goal"][k])
        m.move_to(*run["start"][k])
        out.append(m)
    return out


def batch(run: dict, options: dict, **kwargs) -> Batch:
    return Batch(
        run["rnd"],
        run["start"],
        run["goal"],
        run["c"],
        run["std"],
        run["stepsize"],
        **kwargs,
        **options,
    )


def assert_same(b: Batch, ms: list) -> None:
    """Every variable of every machine, exactly."""
    for k, m in enumerate(ms):
        where = f"machine {k}"
        assert b.position[k].tolist() == list(m.last_position), where
        assert b.velocity[k].tolist() == list(m.velocity), where
        assert b.weights[k].tolist() == [list(row) for row in m.network.w], where
        assert b.x[k].tolist() == list(m.network.x), where
        assert b.s[k].tolist() == list(m.network.s), where
        assert b.y[k].tolist() == list(m.network.y), where
        assert int(b.rnd[k]) == m.rnd, where
        assert b.payoff[k] == m.p and b.old_payoff[k] == m.pold, where
        assert b.reinforcement[k] == m.r, where
        assert b.goal[k].tolist() == list(m.goal), where
    assert b.nsteps == ms[0].nsteps


def run_both(b: Batch, ms: list, n: int) -> None:
    b.steps(n)
    for m in ms:
        m.steps(n)
