"""The 1983 learners as batch agents, one lane a run, and what a run may be.

Ports no FORTH block.  :func:`make_agent` is the one table of the learners
(:data:`LEARNERS`): ``ase-ace`` (the ASE driven by the ACE's r_hat,
:mod:`asn.pole.ase`, :mod:`asn.pole.ace`), ``ase`` (the ASE driven by the
plant's reinforcement itself), ``q`` and ``random`` (:mod:`asn.pole.baselines`),
the two ASE learners also in 16-bit cells (:mod:`asn.pole.fixed`, their
noise the listing's GAUSS).  Every agent has ``draws(rng, count)``,
``act(boxes, draws)`` and ``learn(boxes, actions, r, next_boxes, terminal)``;
the batch runner (:mod:`asn.pole.runs`), the C kernel's interface
(:mod:`asn.pole.kernel`) and the Gymnasium driver (:mod:`asn.gym.cartpole`)
all take their agents from here.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from asn.cells import Random
from asn.pole import cartpole as pole
from asn.pole import fixed as ase_fixed
from asn.pole import scoring
from asn.pole.ace import CriticBatch
from asn.pole.ase import ASEBatch
from asn.pole.baselines import QAgent, RandomAgent

CAP = scoring.RUN_CAP
LEARNERS = ("ase-ace", "ase", "q", "random")
FIXED_LEARNERS = ("ase-ace", "ase")  # the learners asn.pole.fixed has in 16-bit cells
ARITHMETICS = ("float", "fixed")
BLOCK = 4096  # steps of random numbers drawn at a time, per lane


class PoleError(ValueError):
    """An impossible run: an unknown learner, task or arithmetic, no runs, no trials,
    a cap below 1, or the gym task without gymnasium."""


class _ASEAgent:
    """The ASE alone (critic False) or with the ACE, N lanes, in the baselines' interface."""

    width = 1
    generator: Callable[[Any], Any] = staticmethod(np.random.default_rng)
    ase: Any  # ASEBatch, or asn.pole.fixed's in cells
    critic: Any  # CriticBatch or its fixed twin, or None

    def __init__(self, lanes: int, n: int, critic: bool):
        self.ase = ASEBatch(lanes, n)
        self.critic = CriticBatch(lanes, n) if critic else None

    @staticmethod
    def draws(rng: Any, count: int) -> np.ndarray:
        return rng.standard_normal((count, 1))

    def act(self, boxes: np.ndarray, draws: np.ndarray) -> np.ndarray:
        return self.ase.act(boxes, draws[:, 0])

    def learn(self, boxes, actions, r, next_boxes, terminal) -> None:
        if self.critic is not None:
            r = self.critic.step(boxes, r, next_boxes, terminal)
        self.ase.learn(r, terminal)


class _FixedASEAgent(_ASEAgent):
    """:class:`_ASEAgent` in 16-bit cells (:mod:`asn.pole.fixed`), GAUSS from each run's RND."""

    generator = Random

    def __init__(self, lanes: int, n: int, critic: bool):
        self.ase = ase_fixed.FixedASEBatch(lanes, n)
        self.critic = ase_fixed.FixedCriticBatch(lanes, n) if critic else None

    @staticmethod
    def draws(rng: Any, count: int) -> np.ndarray:
        return ase_fixed.gauss_block(rng, count)[:, None]

    def learn(self, boxes, actions, r, next_boxes, terminal) -> None:
        cells = np.where(terminal, ase_fixed.FAILURE, 0)  # r = -1.0000 on a failure
        super().learn(boxes, actions, cells, next_boxes, terminal)


def make_agent(learner: str, lanes: int, arithmetic: str = "float"):
    """The batch agent of `learner` for `lanes` runs (the ASE learners in `arithmetic`)."""
    if arithmetic not in ARITHMETICS:
        raise PoleError(f"unknown arithmetic {arithmetic!r} (one of float, fixed)")
    ase_agent = _FixedASEAgent if arithmetic == "fixed" else _ASEAgent
    if learner == "ase-ace":
        return ase_agent(lanes, pole.BOXES, critic=True)
    if learner == "ase":
        return ase_agent(lanes, pole.BOXES, critic=False)
    if learner == "q":
        return QAgent(lanes, pole.BOXES)
    if learner == "random":
        return RandomAgent(lanes, pole.BOXES)
    raise PoleError(f"unknown learner {learner!r} (one of {', '.join(LEARNERS)})")


def generators(agent, seeds: Sequence[int]) -> list:
    """Each run's random source: numpy's default_rng, or the listing's RND (fixed)."""
    make = getattr(agent, "generator", np.random.default_rng)
    return [make(seed) for seed in seeds]


def check(learner: str, runs: int, trials: int, cap: int) -> None:
    """Raise PoleError for an impossible experiment."""
    if learner not in LEARNERS:
        raise PoleError(f"unknown learner {learner!r} (one of {', '.join(LEARNERS)})")
    if runs < 1 or trials < 1 or cap < 1:
        raise PoleError(f"runs, trials and cap are at least 1 (got {runs}, {trials}, {cap})")
