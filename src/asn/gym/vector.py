"""N arms in arrays as one Gymnasium vector environment (:class:`ManipulatorVectorEnv`).

Block 313-314's ACT and EVAL and block 306's REINF for N arms at once, by
the batch engine's arrays (:mod:`asn.batch.arrays`); see :mod:`asn.gym`.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from gymnasium.error import InvalidAction, ResetNeeded
from gymnasium.utils import seeding
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from asn.batch import arrays
from asn.gym.env import ManipulatorEnv, check_int_in, draw_start, reset_options, unknown_reset_keys

# -- N arms in arrays ------------------------------------------------------------

_AUTORESET_MODES = tuple(AutoresetMode)

ENV_BYTES = 2048
"""About what one environment holds (measured: its own random generator, its
columns of the state arrays and of the batched spaces, a step's temporaries)."""

MAX_NUM_ENVS = 2**20
"""The most environments one vector env holds (about 2 GiB at ENV_BYTES each)."""


def check_num_envs(num_envs: Any) -> int:
    """`num_envs` checked: an int in 1..MAX_NUM_ENVS, or one line saying why not."""
    if isinstance(num_envs, (int, np.integer)) and not isinstance(num_envs, bool):
        if num_envs > MAX_NUM_ENVS:
            need = num_envs * ENV_BYTES / 2**30
            raise ValueError(
                f"num_envs must be at most {MAX_NUM_ENVS:,} (about {ENV_BYTES:,} bytes an "
                f"environment: {num_envs:,} would need {need:,.0f} GiB), not {num_envs}"
            )
    return check_int_in("num_envs", num_envs, 1, MAX_NUM_ENVS)


class ManipulatorVectorEnv(VectorEnv):
    """N :class:`ManipulatorEnv` in int16 arrays, stepped by :mod:`asn.batch.arrays`.

    ``ManipulatorVectorEnv(num_envs, *, autoreset_mode=AutoresetMode.NEXT_STEP,
    max_episode_steps=None, **keywords)``, ``num_envs`` at most
    :data:`MAX_NUM_ENVS` (2**20: more would not fit in memory), the keywords those of
    :class:`ManipulatorEnv`; an episode is truncated after the fewer of
    ``max_steps`` and ``max_episode_steps`` (which ``gymnasium.make_vec``
    passes from the registration: 2,000), as ``gymnasium.make``'s TimeLimit
    truncates a single environment. The state
    is held as the batch engine holds it (int16 cells, joints on the first
    axis, arms on the last) and stepped by the engine's ACT, EVAL and REINF
    (:mod:`asn.batch.arrays`, the obstacle included), a few numpy operations for all N arms. The
    autoreset is Gymnasium's (its ``SyncVectorEnv`` over single
    environments is the reference the tests hold this to, step for step):

    - ``NEXT_STEP`` (the default): a step of an environment whose episode
      ended the step before resets it instead (its action is ignored;
      reward 0, neither terminated nor truncated, the reset's info);
    - ``SAME_STEP``: an episode that ends is reset in the same step; the
      observation is the reset's, ``info["final_obs"]`` (an object array)
      and ``info["final_info"]`` hold the last ones, masked by
      ``info["_final_obs"]`` and ``info["_final_info"]``;
    - ``DISABLED``: no reset; an environment whose episode ended must be
      reset with ``reset(options={"reset_mask": mask})`` before it steps
      again (a step raises :class:`gymnasium.error.ResetNeeded`).

    ``reset`` takes the options of :class:`ManipulatorEnv`, each one value
    for all or one per environment, and ``reset_mask`` (a bool array of
    shape (N,)) to reset only those; ``seed`` an int (environment i gets
    seed + i) or a list.
    """

    metadata = {"render_modes": [], "autoreset_mode": AutoresetMode.NEXT_STEP}

    def __init__(
        self,
        num_envs: int = 1,
        *,
        autoreset_mode: AutoresetMode | str = AutoresetMode.NEXT_STEP,
        max_episode_steps: int | None = None,
        **keywords: Any,
    ):
        self.num_envs = check_num_envs(num_envs)
        self.autoreset_mode = _autoreset_mode(autoreset_mode)
        self.metadata = {**self.metadata, "autoreset_mode": self.autoreset_mode}
        self.single = ManipulatorEnv(**keywords)  # validates the keywords
        self.config = self.single.config
        self.max_steps = self.single.max_steps  # and TimeLimit's, as make() would wrap one
        if max_episode_steps is not None:
            limit = check_int_in("max_episode_steps", max_episode_steps, 1, 2**31 - 1)
            self.max_steps = min(self.max_steps, limit)
        self.single_observation_space = self.single.observation_space
        self.single_action_space = self.single.action_space
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self.render_mode = None
        joints, n = self.config.joints, self.num_envs
        self.goal_default = np.array(self.single.goal, dtype=np.int16)
        self.stepsize = np.int16(self.single.plant.stepsize)
        self.pos = np.zeros((joints, n), np.int16)  # the engine's layout
        self.goals = np.zeros((joints, n), np.int16)
        self.vel = np.zeros((joints, n), np.int16)
        self.pold = np.zeros(n, np.int16)
        self.elapsed = np.zeros(n, np.int64)
        self.done = np.zeros(n, bool)
        self._generators = [seeding.np_random(None)[0] for _ in range(n)]
        self._ready = False

    position = property(lambda self: self.pos.T.copy(), doc="(N, joints) int16")
    goal = property(lambda self: self.goals.T.copy(), doc="(N, joints) int16")
    velocity = property(lambda self: self.vel.T.copy(), doc="(N, joints) int16")

    def reset(
        self,
        *,
        seed: int | Sequence[int | None] | None = None,
        options: dict[str, Any] | None = None,
    ) -> tuple[np.ndarray, dict]:
        """MOVE-TO each start (given, or drawn), !GOAL, EVAL, TRACES; all or the masked."""
        options = reset_options(options)
        mask = _reset_mask(options.pop("reset_mask", None), self.num_envs)
        unknown_reset_keys(options)
        if not self._ready and not mask.all():
            raise ValueError("the first reset() resets every environment: no reset_mask")
        generators = self._seeded(seed, mask)
        goal = self._per_env("goal", options.get("goal", self.goal_default))
        start = self._per_env("start", options["start"]) if "start" in options else None
        self._generators = generators
        self._restart(mask, start, goal)
        self._ready = True
        return self._observation(), self._info(self.pold, mask)

    def step(self, actions: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, dict]:
        """ACT, EVAL, REINF and TRACES for every arm at once; autoreset the ended."""
        if not self._ready:
            raise ResetNeeded("call reset() before step()")
        moves = self._moves(actions)
        restart = self.done.copy()
        if restart.any() and self.autoreset_mode == AutoresetMode.DISABLED:
            ended = ", ".join(str(i) for i in np.flatnonzero(restart))
            raise ResetNeeded(
                f"environment {ended} ended: reset it with options={{'reset_mask': mask}}"
            )
        arrays.act(self.config, self.pos, self.vel, moves.T, self.stepsize)  # ACT, the obstacle
        p = arrays.eval_payoff(self.pos, self.goals)
        rewards = arrays.reinf(self.pold, p).astype(np.float64)
        self.pold[...] = p  # TRACES
        self.elapsed += 1
        if restart.any():  # NEXT_STEP: these reset instead of stepping
            self._restart(restart)
            rewards[restart] = 0.0
        truncations = self.elapsed >= self.max_steps
        terminations = np.zeros(self.num_envs, bool)
        self.done[...] = truncations
        if self.autoreset_mode == AutoresetMode.SAME_STEP and truncations.any():
            infos = self._final(truncations)  # resets them: none is left done
            return self._observation(), rewards, terminations, truncations, infos
        return self._observation(), rewards, terminations, truncations, self._info(self.pold)

    # -- parts -------------------------------------------------------------
    def _final(self, ended: np.ndarray) -> dict:
        """SAME_STEP: keep the ended episodes' last observation and info, then reset them."""
        final_obs = np.full(self.num_envs, None, dtype=object)
        last = self._observation()
        for i in np.flatnonzero(ended):
            final_obs[i] = last[i].copy()
        final_info = self._info(self.pold, ended)
        self._restart(ended)
        infos = self._info(self.pold)
        infos.update(
            final_obs=final_obs,
            _final_obs=ended.copy(),
            final_info=final_info,
            _final_info=ended.copy(),
        )
        return infos

    def _restart(self, mask: np.ndarray, start=None, goal=None) -> None:
        """Reset the environments in mask: MOVE-TO (start, or drawn), !GOAL, EVAL, TRACES."""
        lanes = np.flatnonzero(mask)
        if start is None:
            joints, spread = self.config.joints, self.single.spread
            drawn = [draw_start(self._generators[i], joints, spread) for i in lanes]
            self.pos[:, lanes] = np.array(drawn, dtype=np.int16).T
        else:
            self.pos[:, lanes] = start[lanes].T
        self.goals[:, lanes] = self.goal_default[:, None] if goal is None else goal[lanes].T
        self.vel[:, lanes] = 0
        self.pold[lanes] = arrays.eval_payoff(self.pos[:, lanes], self.goals[:, lanes])
        self.elapsed[lanes] = 0
        self.done[lanes] = False

    def _moves(self, actions: Any) -> np.ndarray:
        shape = (self.num_envs, self.config.joints)
        array = np.asarray(actions) if not isinstance(actions, (str, bytes)) else None
        if (
            array is None
            or array.shape != shape
            or array.dtype.kind not in "iu"
            or (array < 0).any()
            or (array > 2).any()
        ):
            raise InvalidAction(
                f"the actions must be an integer array of shape {shape}, "
                f"each 0, 1 or 2 (moves -1, 0, +1)"
            )
        return (array - 1).astype(np.int16)

    def _seeded(self, seed, mask: np.ndarray) -> list:
        """The generators after seeding the masked environments (seed + i, or a list)."""
        generators = list(self._generators)
        if seed is None:
            return generators
        if isinstance(seed, (int, np.integer)) and not isinstance(seed, bool):
            seeds = [int(seed) + i for i in range(self.num_envs)]
        else:
            seeds = list(seed)
            if len(seeds) != self.num_envs:
                raise ValueError(f"seed must be an int or {self.num_envs} seeds, not {len(seeds)}")
        for i in np.flatnonzero(mask):
            generators[i] = seeding.np_random(seeds[i])[0]
        return generators

    def _per_env(self, name: str, values: Any) -> np.ndarray:
        """One joint tuple for all environments, or one per environment: (N, joints)."""
        try:
            array = np.asarray(values)
        except ValueError:
            array = np.empty((0, 0, 0))  # ragged rows
        if array.ndim == 1:
            rows = [self.config.joint_values(name, array.tolist())] * self.num_envs
        elif array.ndim == 2 and len(array) == self.num_envs:
            rows = [self.config.joint_values(name, row.tolist()) for row in array]
        else:
            raise ValueError(
                f"{name} must be {self.config.joints} integers or "
                f"{self.num_envs} rows of them, not shape {array.shape}"
            )
        return np.array(rows, dtype=np.int16)

    def _observation(self) -> np.ndarray:
        parts = [self.pos]
        if self.config.goal_inputs:
            parts.append(self.goals)
        if self.config.has_velocity:
            parts.append(self.vel)
        return np.concatenate(parts, axis=0).T.copy()

    def _info(self, payoff: np.ndarray, mask: np.ndarray | None = None) -> dict:
        """{"payoff": P per environment, "_payoff": which have one}, as _add_info builds it."""
        mask = np.ones(self.num_envs, bool) if mask is None else mask.copy()
        return {"payoff": np.where(mask, payoff, 0).astype(np.int64), "_payoff": mask}


def _autoreset_mode(mode: AutoresetMode | str) -> AutoresetMode:
    for known in _AUTORESET_MODES:
        if mode == known or mode == known.value:
            return known
    names = ", ".join(m.value for m in _AUTORESET_MODES)
    raise ValueError(f"autoreset_mode must be one of {names}, not {mode!r}")


def _reset_mask(mask: Any, n: int) -> np.ndarray:
    if mask is None:
        return np.ones(n, bool)
    if not isinstance(mask, np.ndarray) or mask.dtype != np.bool_ or mask.shape != (n,):
        raise ValueError(f"reset_mask must be a numpy bool array of shape ({n},)")
    if not mask.any():
        raise ValueError("reset_mask must hold at least one True")
    return mask
