"""The arm as a Gymnasium environment: ``asn/Manipulator-v0`` (:class:`ManipulatorEnv`).

The plant's share of block 317's STEPS loop: ACT, EVAL and MOVE-TO of
blocks 313-314, REINF's R = POLD - P of block 306 and TRACES of block 308,
on :class:`asn.core.plant.CartesianManipulator`; see :mod:`asn.gym`.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import gymnasium
import numpy as np
from gymnasium import spaces
from gymnasium.error import InvalidAction, ResetNeeded

from asn.cells import sub
from asn.core.actuators import actuator_of
from asn.core.config import CELL_MAX, CELL_MIN, RANGE, Config
from asn.core.plant import CartesianManipulator

ENV_ID = "asn/Manipulator-v0"
MAX_STEPS = 2000  # Appendix A's learning run: 10 + 90 + 900 + 1000 STEPS
_RESET_KEYS = ("start", "goal")


# -- the environment's configuration, shared by the single and vector forms ---


def _env_config(options: dict[str, Any]) -> Config:
    """The general core's options for the plant: moves -1, 0, +1, in cells."""
    config = Config.from_options(**options)
    if actuator_of(config).by_activation:
        raise ValueError(
            "asn/Manipulator-v0's actions are moves -1, 0, +1: the "
            "'variable' actuator (moves by activation) is not offered"
        )
    if config.arithmetic != "fixed":
        raise ValueError(
            "asn/Manipulator-v0 is the cell arithmetic of the listing: "
            f"arithmetic must be 'fixed', not {config.arithmetic!r}"
        )
    if config.learns_otherwise:
        raise ValueError(
            "asn/Manipulator-v0's reward is block 306's R = POLD - P: "
            "evaluation, trace and critic are not offered"
        )
    return config


def check_int_in(name: str, value: Any, least: int, greatest: int) -> int:
    if (
        isinstance(value, bool)
        or not isinstance(value, (int, np.integer))
        or not least <= value <= greatest
    ):
        raise ValueError(f"{name} must be an integer in {least}..{greatest}, not {value!r}")
    return int(value)


def _spaces(config: Config) -> tuple[spaces.Box, spaces.MultiDiscrete]:
    size = config.joints * (1 + config.goal_inputs + config.has_velocity)
    observation = spaces.Box(CELL_MIN, CELL_MAX, shape=(size,), dtype=np.int16)
    return observation, spaces.MultiDiscrete([3] * config.joints)


def reset_options(options: Any) -> dict:
    """A copy of reset()'s options: None or a dict, nothing else."""
    if options is None:
        return {}
    if not isinstance(options, Mapping):
        raise ValueError(f"reset options must be a dict, not {options!r}")
    return dict(options)


def unknown_reset_keys(options: dict) -> None:
    unknown = sorted(set(options) - set(_RESET_KEYS))
    if unknown:
        raise ValueError(f"unknown reset option {unknown[0]!r}: the options are start, goal")


class ManipulatorEnv(gymnasium.Env):
    """The 1982 manipulator task as a Gymnasium environment (see the module).

    Keywords: ``goal`` (the goal of every episode unless a reset names one;
    the origin by default, as INIT's `0 0 0 !GOAL`), ``stepsize`` (STEPSIZE,
    1), ``max_steps`` (2,000), ``spread`` (random starts in
    -spread..spread, 100), and the general core's options
    (:class:`asn.core.config.Config`: ``joints``, ``goal_inputs``, ``actuator``
    other than "variable" with ``speed_limit``, ``arithmetic`` "fixed"; the
    encoder's belong to the agent and are accepted and unused here).
    """

    metadata = {"render_modes": []}  # pragma: no mutate (gymnasium.Env's default)

    def __init__(
        self,
        *,
        goal: Sequence[int] | None = None,
        stepsize: int = 1,
        max_steps: int = MAX_STEPS,
        spread: int = RANGE,
        render_mode: str | None = None,
        **options: Any,
    ):
        if render_mode is not None:
            raise ValueError(
                f"asn/Manipulator-v0 renders nothing: render_mode must be None, not {render_mode!r}"
            )
        self.config = _env_config(options)
        joints = self.config.joints
        self.goal = self.config.joint_values("goal", goal if goal is not None else (0,) * joints)
        self.max_steps = check_int_in("max_steps", max_steps, 1, 2**31 - 1)
        self.spread = check_int_in("spread", spread, 0, CELL_MAX)
        self.plant = CartesianManipulator(
            (0,) * joints,
            self.goal,  # pragma: no mutate
            check_int_in("stepsize", stepsize, CELL_MIN, CELL_MAX),
            config=self.config,
        )
        self.observation_space, self.action_space = _spaces(self.config)
        self.pold = 0  # pragma: no mutate (reset sets it; step needs a reset)
        self.elapsed = 0  # pragma: no mutate (the same)
        self._ready = False

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict]:
        """MOVE-TO the start (given, or drawn), !GOAL, EVAL and TRACES."""
        super().reset(seed=seed)
        options = reset_options(options)
        unknown_reset_keys(options)
        joints = self.config.joints
        goal = self.config.joint_values("goal", options.get("goal", self.goal))
        if "start" in options:
            start = self.config.joint_values("start", options["start"])
        else:
            start = draw_start(self.np_random, joints, self.spread)
        self.plant.set_goal(*goal)
        self.plant.move_to(*start)
        self.pold = self.plant.eval()
        self.elapsed = 0
        self._ready = True
        return self._observation(), {"payoff": self.pold}

    def step(self, action: Any) -> tuple[np.ndarray, float, bool, bool, dict]:
        """ACT, EVAL, REINF (the reward R = POLD - P) and TRACES."""
        if not self._ready:
            raise ResetNeeded("call reset() before step(): the episode has ended or not begun")
        moves = _moves(self.action_space, action)
        self.plant.act(moves)
        p = self.plant.eval()
        reward = float(sub(self.pold, p))
        self.pold = p
        self.elapsed += 1
        truncated = self.elapsed >= self.max_steps
        self._ready = not truncated
        return self._observation(), reward, False, truncated, {"payoff": p}

    def _observation(self) -> np.ndarray:
        parts = list(self.plant.sense())
        if self.config.goal_inputs:
            parts += list(self.plant.goal)
        if self.config.has_velocity:
            parts += list(self.plant.velocity)
        return np.array(parts, dtype=np.int16)


def draw_start(rng: np.random.Generator, joints: int, spread: int) -> tuple[int, ...]:
    return tuple(int(v) for v in rng.integers(-spread, spread + 1, size=joints))


def _moves(space: Any, action: Any) -> list[int]:
    """Action indices 0, 1, 2 as moves -1, 0, +1; anything else InvalidAction."""
    array = np.asarray(action) if not isinstance(action, (str, bytes)) else None
    if (
        array is None
        or array.shape != space.shape
        or array.dtype.kind not in "iu"
        or not space.contains(array)
    ):
        raise InvalidAction(
            f"the action must be {space.shape[0]} integers each 0, 1 "
            f"or 2 (moves -1, 0, +1), not {action!r}"
        )
    return [int(a) - 1 for a in array]
