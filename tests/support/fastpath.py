"""The fused step's tests' common ground: random machines, the word-by-word path, whole states.

tests/core/test_fastpath.py (the Python fused step) and
tests/core/test_fastpath_compiled.py (the step in C) both hold a fast path
against `Machine` word by word on random configurations built here.
"""

import contextlib

from asn import Machine
from asn.core import fastpath

CELL = (-32768, 32767)


@contextlib.contextmanager
def general_path():
    """Machine.steps with the fused step switched off: word by word."""
    applies = fastpath.applies
    fastpath.applies = lambda m: False
    try:
        yield
    finally:
        fastpath.applies = applies


def whole_state(m, out):
    """Everything a step can change, and the text printed to `out`."""
    net = m.network
    return dict(
        rnd=m.rnd,
        p=m.p,
        pold=m.pold,
        r=m.r,
        nsteps=m.nsteps,
        c=m.c,
        std=m.std,
        w=net.w,
        x=net.x,
        s=net.s,
        y=net.y,
        yold=net.yold,
        exps=m.exps,
        position=m.position,
        last=m.last_position,
        goal=m.goal,
        stepsize=m.stepsize,
        longv=m.longv,
        text=out.getvalue(),
    )


def _cell_or(rng, near):
    return rng.randint(*CELL) if rng.random() < 0.25 else rng.randint(-near, near)


def random_machine(rng):
    """A random machine's settings (random.Random `rng`): any RND, C, STD,
    STEPSIZE, goal, R and NSTEPS; starts far out (where the payoff wraps)
    three times in ten, weights set three times in ten."""
    far = rng.random() < 0.3
    return dict(
        rnd=rng.randrange(65536),
        c=_cell_or(rng, 300),
        std=_cell_or(rng, 400),
        stepsize=rng.choice([1, 1, 2, -1, 7, rng.randint(*CELL)]),
        goal=[_cell_or(rng, 100) for _ in range(3)],
        start=[rng.randint(*CELL) if far else rng.randint(-120, 120) for _ in range(3)],
        weights=[[_cell_or(rng, 200) for _ in range(6)] for _ in range(3)]
        if rng.random() < 0.3
        else None,
        r=rng.randint(*CELL),
        nsteps=rng.choice([0, 32760, rng.randint(*CELL)]),
    )


def machine_of(cfg, out):
    """The Machine :func:`random_machine`'s settings `cfg` describe, printing to `out`."""
    m = Machine(cfg["rnd"], c=cfg["c"], std=cfg["std"], out=out)
    m.stepsize = cfg["stepsize"]
    m.set_goal(*cfg["goal"])
    m.move_to(*cfg["start"])
    m.r, m.nsteps = cfg["r"], cfg["nsteps"]
    if cfg["weights"] is not None:
        m.weights = cfg["weights"]
    return m


def appendix_session(starts):
    """Appendix A's session, silent: 2,000 learning steps from (10, 10, 10),
    then 100 frozen steps (C = STD = 0) from each of `starts`."""
    m = Machine(45974)
    m.r = 13
    m.move_to(10, 10, 10)
    m.init()
    m.steps(2000)
    m.c = m.std = 0
    for start in starts:
        m.move_to(*start)
        m.steps(100)
    return m
