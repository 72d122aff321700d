"""The cart-pole's runs: R runs of T trials, as numpy lanes, compiled, or one at a time.

Ports no FORTH block.  A trial runs from the centre (0, 0, 0, 0) until a
failure (-1 reinforcement, the cart put back, the weights kept) and its
length is the number of steps until failure, counting the failing step as
Sutton and Anderson's ``pole.c`` does.  A run is simulated until its T-th
failure or until one trial lasts the cap (its later trials then count the
cap).  Run k draws from ``numpy.random.default_rng(seed + k)`` alone (the
listing's RND = seed + k in 16-bit cells).

:func:`run_batch` steps every run together as lanes; :func:`run_scalar` is
one run, element by element; :func:`asn.pole.kernel.run_compiled` runs each
run in C.  The three are equal run by run (tests); :func:`run` takes the
compiled path when it can, the numpy lanes otherwise.
"""

from __future__ import annotations

import functools
from collections.abc import Sequence

import numpy as np

from asn.cells import Random
from asn.pole import cartpole as pole
from asn.pole import fixed as ase_fixed
from asn.pole import kernel as pole_kernel
from asn.pole.ace import Critic
from asn.pole.agents import ARITHMETICS, BLOCK, CAP, PoleError, check, generators, make_agent
from asn.pole.ase import ASE


def run_batch(
    learner: str, seeds: Sequence[int], trials: int, cap: int = CAP, arithmetic: str = "float"
) -> np.ndarray:
    """Steps until failure, (runs, trials) int64, one lane per seed, all lanes stepping together."""
    check(learner, len(seeds), trials, cap)
    lanes = len(seeds)
    agent = make_agent(learner, lanes, arithmetic)
    rngs = generators(agent, seeds)
    start = np.array([pole.START] * lanes)
    states = start.copy()
    start_box = pole.box(pole.START)
    boxes = np.full(lanes, start_box)
    lengths = np.zeros((lanes, trials), dtype=np.int64)
    trial = np.zeros(lanes, dtype=np.int64)
    steps = np.zeros(lanes, dtype=np.int64)
    done = np.zeros(lanes, dtype=bool)
    t = 0
    while not done.all():
        if t % BLOCK == 0:
            block = np.stack([agent.draws(rng, BLOCK) for rng in rngs])
        actions = agent.act(boxes, block[:, t % BLOCK])
        states = pole.step_batch(states, actions)
        next_boxes = pole.box_batch(states)
        terminal = next_boxes < 0
        r = np.where(terminal, -1.0, 0.0)
        agent.learn(boxes, actions, r, next_boxes, terminal)
        steps += 1
        _record(lengths, trial, steps, done, terminal, cap)
        states[terminal] = start[terminal]
        boxes = np.where(terminal, start_box, next_boxes)
        t += 1
    return lengths


def _record(lengths, trial, steps, done, terminal, cap) -> None:
    """Write the trials that ended this step; mark the runs that are over."""
    ended = terminal & ~done
    for lane in np.flatnonzero(ended):
        lengths[lane, trial[lane]] = steps[lane]
    trial[ended] += 1
    steps[terminal] = 0
    capped = (steps >= cap) & ~done
    for lane in np.flatnonzero(capped):
        lengths[lane, trial[lane] :] = cap
    done |= capped | (trial >= lengths.shape[1])


run = functools.partial(pole_kernel.run_compiled, lanes=run_batch)
"""Steps until failure (runs, trials): compiled where it can be, numpy lanes otherwise.

Called as :func:`asn.pole.kernel.run_compiled` is (learner, seeds, trials,
cap, arithmetic; workers=, done=). Each run stops at its `trials`-th
failure or when one trial lasts `cap` steps (its later trials then count
`cap`), which is enough for both of :func:`summarise`'s measures.
"""


def run_scalar(
    learner: str, seed: int, trials: int, cap: int = CAP, arithmetic: str = "float"
) -> list[int]:
    """One run, one step at a time: the ASE learners element by element on one-hot inputs."""
    check(learner, 1, trials, cap)
    if learner not in ("ase-ace", "ase"):
        return run_batch(learner, [seed], trials, cap)[0].tolist()
    element = _scalar_elements(learner, seed, arithmetic)
    ase, critic, noise, one_hot, failure = element
    x = one_hot(pole.box(pole.START))
    state = pole.START
    lengths: list[int] = []
    steps = 0
    while len(lengths) < trials:
        y = ase.act(x, noise())
        state = pole.step(state, y)
        steps += 1
        b = pole.box(state)
        terminal = b < 0
        x_next = one_hot(pole.box(pole.START) if terminal else b)
        r = failure if terminal else 0
        if critic is not None:
            r = critic.step(x, r, x_next, terminal)
        ase.learn(r, terminal)
        x = x_next
        if terminal:
            lengths.append(steps)
            steps, state = 0, pole.START
        elif steps >= cap:
            lengths += [cap] * (trials - len(lengths))
    return lengths


def _scalar_elements(learner: str, seed: int, arithmetic: str) -> tuple:
    """(ASE, critic or None, noise(), one_hot(b), r of a failure) in `arithmetic`."""
    if arithmetic not in ARITHMETICS:
        raise PoleError(f"unknown arithmetic {arithmetic!r} (one of float, fixed)")
    with_critic = learner == "ase-ace"
    if arithmetic == "fixed":
        source = Random(seed)
        return (
            ase_fixed.FixedASE(pole.BOXES),
            ase_fixed.FixedCritic(pole.BOXES) if with_critic else None,
            lambda: source.gauss(ase_fixed.STD),
            lambda b: [ase_fixed.ONE if i == b else 0 for i in range(pole.BOXES)],
            ase_fixed.FAILURE,
        )
    rng = np.random.default_rng(seed)
    return (
        ASE(pole.BOXES),
        Critic(pole.BOXES) if with_critic else None,
        lambda: float(rng.standard_normal()),
        _one_hot,
        -1.0,
    )


def _one_hot(b: int) -> np.ndarray:
    x = np.zeros(pole.BOXES)
    x[b] = 1.0
    return x
