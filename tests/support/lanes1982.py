"""The 1982 lane's configurations and the scalar machines they are checked against."""

import numpy as np

from asn import Machine
from asn.batch import Batch

STEPS = 25


BLOCK = 8  # machines per block; each block is its own chunk


BLOCKS = 128  # 1,024 configurations


UNIFORM_C = [100, 10, 0, 1, 3, 512, 999, 9999, -100, -10000, 32767, -32768]


UNIFORM_STD = [200, 20, 0, 1, 4000, 32767, -200]


UNIFORM_STEP = [1, 0, -1, 2, 7, 300, -32768]


def scalar_machine(rnd, start, goal, c, std, stepsize, r=0) -> Machine:
    """What Batch(rnd, start, goal, c, std, stepsize, r=r) holds, one machine."""
    m = Machine(int(rnd), c=int(c), std=int(std))
    m.stepsize = int(stepsize)
    m.set_goal(*(int(v) for v in goal))
    m.move_to(*(int(v) for v in start))
    m.r = int(r)
    return m


def configured_batch(cfg: dict, chunk: int = BLOCK) -> Batch:
    """The Batch of :func:`configurations`' machines `cfg`, `chunk` machines a chunk."""
    names = ("rnd", "start", "goal", "c", "std", "stepsize")
    return Batch(*(cfg[k] for k in names), r=cfg["r"], chunk=chunk)


def scalar_twin(cfg: dict, i: int) -> Machine:
    """Machine `i` of :func:`configurations`' `cfg`, as the scalar machine."""
    return scalar_machine(
        *(cfg[k][i] for k in ("rnd", "start", "goal", "c", "std", "stepsize", "r"))
    )


def scalar_state(m: Machine) -> dict:
    return {
        "position": list(m.position),
        "weights": m.weights.tolist(),
        "x": m.x.tolist(),
        "s": m.s.tolist(),
        "y": m.y.tolist(),
        "rnd": m.rnd,
        "payoff": m.p,
        "old_payoff": m.pold,
        "reinforcement": m.r,
    }


def batch_states(b: Batch) -> list[dict]:
    arrays = {
        "position": b.position,
        "weights": b.weights,
        "x": b.x,
        "s": b.s,
        "y": b.y,
        "rnd": b.rnd,
        "payoff": b.payoff,
        "old_payoff": b.old_payoff,
        "reinforcement": b.reinforcement,
    }
    return [{k: v[i].tolist() for k, v in arrays.items()} for i in range(len(b))]


def configurations(seed: int, blocks: int = BLOCKS) -> dict:
    """Random machines in blocks of BLOCK that share, or not, C, STD, STEPSIZE, goal.

    A shared value sends the block down the engine's table paths, a varied
    one down the general paths. A quarter of the blocks start far out, so
    that payoffs (and, with big steps, positions) wrap.
    """
    rng = np.random.default_rng(seed)
    n = blocks * BLOCK
    cfg = {"rnd": rng.integers(0, 1 << 16, n), "r": rng.integers(-32768, 32768, n)}
    for name in ("start", "goal"):
        cfg[name] = np.zeros((n, 3), dtype=np.int64)
    for name in ("c", "std", "stepsize"):
        cfg[name] = np.zeros(n, dtype=np.int64)
    for blk in range(blocks):
        rows = slice(blk * BLOCK, (blk + 1) * BLOCK)
        far = rng.random() < 0.25
        span = 32768 if far else 150
        cfg["start"][rows] = rng.integers(-span, span, (BLOCK, 3))
        if rng.random() < 0.5:
            cfg["goal"][rows] = rng.integers(-span, span, (BLOCK, 3))
        cfg["c"][rows] = (
            rng.choice(UNIFORM_C) if rng.random() < 0.6 else rng.integers(-32768, 32768, BLOCK)
        )
        cfg["std"][rows] = (
            rng.choice(UNIFORM_STD) if rng.random() < 0.6 else rng.integers(-32768, 32768, BLOCK)
        )
        cfg["stepsize"][rows] = (
            rng.choice(UNIFORM_STEP) if rng.random() < 0.6 else rng.integers(-400, 400, BLOCK)
        )
    return cfg
