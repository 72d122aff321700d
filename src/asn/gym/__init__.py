"""Gymnasium environments on the simulated arm, and the 1982 ASN as an agent.

An optional extra (``pip install 'asn[gym]'``): importing this module
imports gymnasium and registers ``asn/Manipulator-v0``. The split follows
the STEPS loop of block 317: the environment is the plant's share (ACT,
EVAL and MOVE-TO of blocks 313-314, REINF's R = POLD - P of block 306 and
TRACES of block 308), the agent the network's (SENSE's encoding of block
313, CALC-ACT and CELLNC of block 305, UPDATE-WS of block 306).

- :class:`ManipulatorEnv` (``gymnasium.make("asn/Manipulator-v0")``): the
  manipulator task on :class:`asn.core.plant.CartesianManipulator`. The
  observation is the joint positions as cells (a ``Box`` of int16), then
  the goal when ``goal_inputs`` is set, then the joint velocities with the
  "velocity" and "acceleration" actuators; the action is
  ``MultiDiscrete([3] * joints)``, index 0, 1, 2 meaning a move of -1, 0,
  +1 times STEPSIZE; the reward is the 1982 reinforcement R = POLD - P (a
  cell, as a float). ``reset(options={"start": ..., "goal": ...})`` places
  the arm and the goal (MOVE-TO and !GOAL); without a start the start is
  drawn from the environment's ``np_random``, each joint uniform in
  -``spread``..``spread`` (the workspace, -100..100, by default).
  Termination never: the task has no terminal state (Appendix A's arm
  reaches the goal and keeps searching about it). Truncation after
  ``max_steps`` steps (2,000 by default: Appendix A's learning run); a step
  after that, or before the first reset, raises
  :class:`gymnasium.error.ResetNeeded`. The id is registered with
  ``max_episode_steps=2000``, so ``gymnasium.make`` wraps the environment
  in Gymnasium's ``TimeLimit`` at the same step and ``env.spec`` names the
  limit; to change it through ``make``, give ``max_episode_steps`` and
  ``max_steps`` the same value.
- :class:`ManipulatorVectorEnv` (``gymnasium.make_vec(...,
  vectorization_mode="vector_entry_point")``): N such arms as int16 arrays
  in the batch engine's layout, stepped by the engine's ACT, EVAL and
  REINF with the obstacle (:mod:`asn.batch.arrays`), with Gymnasium's autoreset (next-step by
  default; same-step and disabled as ``autoreset_mode``). Sub-environment
  i is seeded with seed + i, as Gymnasium's SyncVectorEnv seeds its
  copies, so it equals N single environments step for step.
- :class:`ASNAgent`: ``act(observation) -> action`` and ``learn(reward)``
  on any environment with a Box observation and a Discrete or
  MultiDiscrete action of two or three choices per cell.

>>> import gymnasium
>>> env = gymnasium.make("asn/Manipulator-v0")
>>> observation, info = env.reset(options={"start": (10, 10, 10)})
>>> agent = ASNAgent(env.observation_space, env.action_space, rnd=45974)
>>> for _ in range(10):
...     observation, reward, terminated, truncated, info = env.step(agent.act(observation))
...     agent.learn(reward)
>>> observation.tolist(), info["payoff"], reward
([8, 14, 6], 296, -21.0)
"""

from __future__ import annotations

try:
    import gymnasium
except ModuleNotFoundError as missing:  # the optional extra
    if missing.name != "gymnasium":
        raise
    raise ImportError(
        "asn.gym needs gymnasium, an optional extra: pip install 'asn[gym]'",
        name=missing.name,
    ) from missing

from asn.gym.agent import ASNAgent
from asn.gym.cartpole import POLE_LEARNERS, BoxesAgent, cartpole_trials, run_gym
from asn.gym.env import ENV_ID, MAX_STEPS, ManipulatorEnv
from asn.gym.vector import ManipulatorVectorEnv

__all__ = [
    "ENV_ID",
    "MAX_STEPS",
    "ManipulatorEnv",
    "ManipulatorVectorEnv",
    "ASNAgent",
    "BoxesAgent",
    "POLE_LEARNERS",
    "cartpole_trials",
    "run_gym",
]

# -- registration ---------------------------------------------------------------

if ENV_ID not in gymnasium.registry:
    gymnasium.register(
        id=ENV_ID,
        entry_point="asn.gym:ManipulatorEnv",
        vector_entry_point="asn.gym:ManipulatorVectorEnv",
        max_episode_steps=MAX_STEPS,
    )
