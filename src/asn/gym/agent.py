"""The 1982 ASN as a Gymnasium agent (:class:`ASNAgent`).

The network's share of block 317's STEPS loop: SENSE's encoding of block
313, CALC-ACT and CELLNC of block 305, UPDATE-WS of block 306; see :mod:`asn.gym`.
"""

from __future__ import annotations

import math
from numbers import Real
from typing import Any

import numpy as np
from gymnasium import spaces

from asn.cells import Random, cell
from asn.core.config import CELL_MAX, CELL_MIN, RANGE, Config
from asn.core.encoders import position_inputs
from asn.core.machine import APPENDIX_A_RND
from asn.core.network import Network
from asn.gym.env import check_int_in

_AGENT_ENCODER_OPTIONS = ("encoder", "boxes", "tilings", "tiles")


class ASNAgent:
    """The 1982 ASN, one threshold cell per action dimension.

    ``act(observation)`` encodes the observation as SENSE does (block 313,
    or the boxes and tiles of :mod:`asn.core.encoders`; every observation entry
    is a "joint") into the network's X, runs CALC-ACT with its own
    :class:`asn.cells.Random` (``rnd``), and returns the action of
    each cell's Y: with three choices Y = -1, 0, +1 is index 0, 1, 2; with
    two, index 1 where Y = +1 and 0 otherwise. ``learn(reward)`` is
    UPDATE-WS with R = the reward truncated to a cell (the environment's
    reward is already POLD - P, so REINF is the environment's share).

    Observations: an integer Box is read as cells, as SENSE reads joints;
    a float Box is mapped linearly from its bounds (or ``bounds=(low,
    high)``, one pair of arrays for the whole observation) onto the
    workspace -100..100 and truncated toward zero. Keywords: ``c`` (C, 100)
    and ``std`` (STD, 200), and the encoder options of
    :class:`asn.core.config.Config` (``encoder``, ``boxes``, ``tilings``,
    ``tiles``).
    """

    def __init__(
        self,
        observation_space: spaces.Space,
        action_space: spaces.Space,
        *,
        rnd: int = APPENDIX_A_RND,
        c: int = 100,
        std: int = 200,
        bounds: tuple[Any, Any] | None = None,
        **options: Any,
    ):
        extra = sorted(set(options) - set(_AGENT_ENCODER_OPTIONS))
        if extra:
            raise ValueError(
                f"ASNAgent does not take {extra[0]!r}: its options are rnd, "
                f"c, std, bounds, {', '.join(_AGENT_ENCODER_OPTIONS)}"
            )
        self.config = Config.from_options(**options)
        self.observation_space = _check_observation_space(observation_space)
        self.action_space = action_space
        self._choices, self._starts = _action_layout(action_space)
        self._scale = _observation_scale(self.observation_space, bounds)
        self.random = Random(check_int_in("rnd", rnd, 0, 65535))
        self.c = cell(check_int_in("c", c, CELL_MIN, CELL_MAX))
        self.std = cell(check_int_in("std", std, CELL_MIN, CELL_MAX))
        size = int(np.prod(self.observation_space.shape))
        inputs = len(self._encode([0] * size))
        self.network = Network(len(self._choices), inputs)
        self._acted = False

    def act(self, observation: Any) -> Any:
        """SENSE's encoding and CALC-ACT: the action of the network's Y."""
        try:
            array = np.asarray(observation)
        except ValueError:
            array = None  # ragged
        if array is None or not self.observation_space.contains(array):
            raise ValueError(
                f"observation {observation!r} is outside the observation "
                f"space {self.observation_space}"
            )
        self.network.x[:] = self._encode(self._cells(array))
        ys = self.network.calc_act(self.random, self.std)
        self._acted = True
        return self._action(ys)

    def learn(self, reward: Real) -> None:
        """LEARN-NET's UPDATE-WS with R = reward, for the last act()."""
        if not self._acted:
            raise RuntimeError("learn() needs an act() before it (one learn per act)")
        if isinstance(reward, bool) or not isinstance(reward, Real) or not math.isfinite(reward):
            raise ValueError(f"the reward must be a finite number, not {reward!r}")
        self.network.update_ws(cell(int(math.trunc(reward))), self.c)
        self._acted = False

    # -- parts -------------------------------------------------------------
    def _cells(self, observation: Any) -> list[int]:
        values = np.asarray(observation).reshape(-1)
        if self._scale is None:
            return [int(v) for v in values]
        low, high = self._scale
        scaled = -RANGE + 2 * RANGE * (values.astype(np.float64) - low) / (high - low)
        return [int(v) for v in np.trunc(scaled)]

    def _encode(self, cells: list[int]) -> list[int]:
        return position_inputs(self.config, cells)

    def _action(self, ys: list[int]) -> Any:
        indices = []
        for y, choices, start in zip(ys, self._choices, self._starts, strict=True):
            sign = (y > 0) - (y < 0)
            index = sign + 1 if choices == 3 else int(sign > 0)
            indices.append(start + index)
        if isinstance(self.action_space, spaces.Discrete):
            return np.int64(indices[0])
        return np.array(indices, dtype=self.action_space.dtype)


def _check_observation_space(space: spaces.Space) -> spaces.Box:
    if not isinstance(space, spaces.Box):
        raise ValueError(f"ASNAgent needs a Box observation space, not {space}")
    return space


def _action_layout(space: spaces.Space) -> tuple[list[int], list[int]]:
    """Choices and first index of each cell's action: 2 or 3 choices each."""
    if isinstance(space, spaces.Discrete):
        choices, starts = [int(space.n)], [int(space.start)]
    elif isinstance(space, spaces.MultiDiscrete) and space.nvec.ndim == 1:
        choices = [int(n) for n in space.nvec]
        starts = [int(s) for s in space.start]
    else:
        raise ValueError(
            f"ASNAgent needs a Discrete or MultiDiscrete action space (one dimension), not {space}"
        )
    if any(n not in (2, 3) for n in choices):
        raise ValueError(f"ASNAgent's cells choose among 2 or 3 actions, not {choices}")
    return choices, starts


def _observation_scale(space: spaces.Box, bounds) -> tuple[np.ndarray, np.ndarray] | None:
    """None for cells as they are; else (low, high) mapped onto -100..100."""
    if bounds is None and np.issubdtype(space.dtype, np.integer):
        if space.low.min() < CELL_MIN or space.high.max() > CELL_MAX:
            raise ValueError("an integer observation must be cells, -32768..32767")
        return None
    low, high = (space.low, space.high) if bounds is None else bounds
    low = np.broadcast_to(np.asarray(low, np.float64), space.shape).reshape(-1)
    high = np.broadcast_to(np.asarray(high, np.float64), space.shape).reshape(-1)
    if not (np.isfinite(low).all() and np.isfinite(high).all() and (high > low).all()):
        raise ValueError(
            "ASNAgent maps a float observation from finite bounds low < high: "
            "pass bounds=(low, high)"
        )
    return low, high
