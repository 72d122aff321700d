"""Gymnasium's CartPole-v1 and the learners of 1983: :class:`BoxesAgent` and the one driver.

Ports no FORTH block. :class:`BoxesAgent` is one lane of a learner of
:mod:`asn.pole.agents` behind ``act(observation)`` and ``learn(...)``;
:func:`run_gym` runs R runs of T trials on CartPole-v1 through ``env.step``,
one environment a lane, and :func:`cartpole_trials` is one of its runs.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import gymnasium
import numpy as np

from asn.pole import cartpole as pole
from asn.pole.agents import BLOCK, LEARNERS, PoleError, check, generators, make_agent
from asn.pole.scoring import GYM_STEPS

POLE_LEARNERS = LEARNERS
GYM_ID = "CartPole-v1"


class BoxesAgent:
    """A pole learner on the 162 boxes of a cart-pole observation, for Gymnasium.

    ``learner`` is ``"ase-ace"`` (the ASE driven by the ACE's r_hat),
    ``"ase"`` (the ASE alone), ``"q"`` (tabular Q-learning) or ``"random"``:
    the learners of :mod:`asn.pole.agents`, one lane, drawing from
    ``numpy.random.default_rng(seed)`` alone. The observation (x, x_dot,
    theta, theta_dot), Gymnasium's CartPole order and signs, is decoded by
    :func:`asn.pole.cartpole.box`. ``act(observation)`` returns 0 (push left, -1)
    or 1 (push right, +1); ``learn(next_observation, terminated)`` gives the
    learner BSA83's reinforcement: -1 on a failure, 0 otherwise (not
    Gymnasium's +1 a step).
    """

    def __init__(self, learner: str = "ase-ace", *, seed: int | None = None):
        self.agent = make_agent(learner, 1)  # refuses an unknown learner
        self.learner = learner
        self.rng = np.random.default_rng(seed)
        self._block = np.empty((0, 2))
        self._t = 0
        self._last: tuple[np.ndarray, np.ndarray] | None = None

    def _draws(self) -> np.ndarray:
        if self._t % BLOCK == 0:
            self._block = self.agent.draws(self.rng, BLOCK)
        row = self._block[self._t % BLOCK][None, :]
        self._t += 1
        return row

    def box(self, observation: Any) -> int:
        """The box (0..161) of an observation, -1 past the failure limits."""
        state = tuple(np.asarray(observation, np.float64).reshape(-1).tolist())
        if len(state) != 4:
            raise ValueError(f"a cart-pole observation has 4 values, not {len(state)}")
        return pole.box(state)

    def act(self, observation: Any) -> int:
        """The push for this observation: 0 (left) or 1 (right)."""
        box = self.box(observation)
        if box < 0:
            raise ValueError("the observation is past the failure limits: reset the environment")
        boxes = np.array([box])
        push = self.agent.act(boxes, self._draws())
        self._last = (boxes, push)
        return int(push[0] > 0)

    def learn(self, next_observation: Any, terminated: bool) -> None:
        """One transition: reinforcement -1 on a failure, else 0."""
        if self._last is None:
            raise RuntimeError("learn() needs an act() before it (one learn per act)")
        boxes, push = self._last
        terminal = np.array([bool(terminated)])
        next_boxes = np.array([0 if terminated else self.box(next_observation)])
        r = np.where(terminal, -1.0, 0.0)
        self.agent.learn(boxes, push, r, next_boxes, terminal)
        self._last = None


def cartpole_trials(
    learner: str, seed: int, trials: int, *, max_steps: int = GYM_STEPS
) -> list[int]:
    """Steps of each of `trials` trials of `learner` on Gymnasium's CartPole-v1.

    One run of :func:`run_gym`: the environment is reset with `seed` once
    (its own generator then draws every start), the agent draws from
    default_rng(seed); a trial ends at a failure (terminated) or at
    `max_steps` (CartPole-v1's truncation, 500 by default); the learner
    keeps its weights across trials.

    >>> cartpole_trials("random", 0, 3, max_steps=50)
    [22, 10, 36]
    """
    return run_gym(learner, [seed], trials, max_steps=max_steps)[0].tolist()


def run_gym(
    learner: str,
    seeds: Sequence[int],
    trials: int,
    arithmetic: str = "float",
    *,
    max_steps: int = GYM_STEPS,
) -> np.ndarray:
    """Steps of each trial on Gymnasium's CartPole-v1, (runs, trials) int64, runs as lanes.

    Lane k is one ``gymnasium.make("CartPole-v1")``, reset with seeds[k]
    once (its own generator then draws every start) and stepped through
    ``env.step``; its learner draws from ``default_rng(seeds[k])`` a block
    at a time.  The observation goes through the 162-box decoder; the
    reinforcement is BSA83's (-1 when the environment terminates, else 0,
    not its +1 a step); a trial ends when the environment terminates or
    truncates (`max_steps`, 500), the learner keeps its weights (and its
    traces across a truncation, which is not a failure), and a run is its
    ``trials`` trials.
    """
    check(learner, len(seeds), trials, 1)
    lanes = len(seeds)
    envs = [gymnasium.make(GYM_ID, max_episode_steps=max_steps) for _ in seeds]
    starts = [env.reset(seed=int(seed))[0] for env, seed in zip(envs, seeds, strict=True)]
    observations = np.array(starts, dtype=np.float64)
    agent = make_agent(learner, lanes, arithmetic)
    rngs = generators(agent, seeds)
    lengths = np.zeros((lanes, trials), dtype=np.int64)
    trial = np.zeros(lanes, dtype=np.int64)
    steps = np.zeros(lanes, dtype=np.int64)
    active = np.ones(lanes, dtype=bool)
    boxes = _boxes(observations, active)
    t = 0
    while active.any():
        if t % BLOCK == 0:
            block = np.stack([agent.draws(rng, BLOCK) for rng in rngs])
        actions = agent.act(boxes, block[:, t % BLOCK])
        terminal, ended = _step(envs, actions, observations, active)
        next_boxes = np.where(terminal, 0, _boxes(observations, active & ~terminal))
        agent.learn(boxes, actions, np.where(terminal, -1.0, 0.0), next_boxes, terminal)
        steps += active
        for lane in np.flatnonzero(ended):
            lengths[lane, trial[lane]] = steps[lane]
            trial[lane] += 1
            steps[lane] = 0
            active[lane] = trial[lane] < trials
            if active[lane]:
                observations[lane] = envs[lane].reset()[0]
        boxes = _boxes(observations, active)
        t += 1
    for env in envs:
        env.close()
    return lengths


def _step(envs, actions, observations, active) -> tuple[np.ndarray, np.ndarray]:
    """env.step for every active lane (push right is 1); (terminated, ended) per lane."""
    terminal = np.zeros(len(envs), dtype=bool)
    ended = np.zeros(len(envs), dtype=bool)
    for lane in np.flatnonzero(active):
        observation, _, terminated, truncated, _ = envs[lane].step(int(actions[lane] > 0))
        observations[lane] = observation
        terminal[lane] = terminated
        ended[lane] = terminated or truncated
    return terminal, ended


def _boxes(observations: np.ndarray, live: np.ndarray) -> np.ndarray:
    """The boxes of the live lanes' observations (0 elsewhere); PoleError past a limit."""
    boxes = pole.box_batch(observations)
    if (boxes[live] < 0).any():
        raise PoleError(
            "CartPole-v1 gave an observation past the failure limits without terminating"
        )
    return np.where(live, boxes, 0)
