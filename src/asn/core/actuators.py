"""How the ASN's outputs move the plant: the four actuator modes.

Ports ACT and STEPSIZE (block 313): ``"increment"`` is block 313's ACT,
`I @POS I @Y 1 YEXP @ 0 0 *E STEPSIZE @ * + I !POS`, each joint moved by
y/1.00 (-1, 0 or +1) times STEPSIZE, wrapped to a cell, nothing clamped.
The other three are section 2.1's alternatives to fixed increments:
"variable increments, velocities, or increments in velocities".

Per joint, with y the cell's output (YEXP -2: -100, 0 or 100),
u = `y 1 YEXP 0 0 *E` (-1, 0 or 1), a the cell's activation S + GAUSS as
CELLNC forms it before the threshold (SEXP -2, hundredths), s STEPSIZE,
M = ``max_step`` and L = ``speed_limit`` (joint units), every sum wrapped
to a cell and clamp(n, lo, hi) holding n in lo..hi:

=============  =========================================  ===============
mode           velocity v'                                position p'
=============  =========================================  ===============
increment      v (no velocity)                            p + u*s
variable       v (no velocity)                            p + clamp(`a s SEXP 0 0 *E`, -M, M)
velocity       clamp(u*s, -L, L)                          p + v'
acceleration   clamp(v + u*s, -L, L)                      p + v'
=============  =========================================  ===============

`a s SEXP 0 0 *E` is `a s 100 */`: the activation in joint units, truncated
toward zero, so an activation under 1.00 (with s = 1) moves nothing though
y is not 0; its sign is always y's. The plant integrates velocity first
and position with the new velocity (semi-implicit Euler, one step a unit of
time). With the velocity modes the encoder sees v' at the next SENSE
(:func:`asn.core.encoders.velocity_ramps`).

Each mode is one entry of :data:`ACTUATOR_FORMS`: whether the plant
carries a velocity, whether the activation (not y) drives it, its scalar
form on int cells (:func:`act`, one machine) and its array form (``move``),
which moves positions and velocities in place over numpy arrays, int16
cells (wrapping as cells do) or float64 (the float variant: no truncation,
no wrap; :func:`act_float`). The batch engine (:func:`asn.batch.arrays.act`)
calls the same ``move`` and :func:`float_drive`; no caller asks which mode
it has.

>>> from asn.core.config import Config
>>> act(Config(), (10, 10, 10), None, (-100, 0, 100))
((9, 10, 11), (0, 0, 0))
>>> act(Config(joints=1, actuator="acceleration"), (5,), (3,), (100,))
((9,), (4,))
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from asn.cells import add, mul, star_e

if TYPE_CHECKING:  # the configuration names its actuator from this module's table
    from asn.core.config import Config

__all__ = ["Actuator", "ACTUATOR_FORMS", "actuator_of", "act", "act_float", "float_drive", "block"]

Joints = tuple[int, ...]


def _hold(n: int, limit: int) -> int:
    """n held in -limit..limit."""
    return max(-limit, min(limit, n))


# -- the four modes, each in its scalar and array forms ------------------------------


def _increment(config: Config, p: Joints, v: Joints, d: Sequence[int]) -> tuple[Joints, Joints]:
    return tuple(add(pi, di) for pi, di in zip(p, d, strict=False)), v


def _variable(config: Config, p: Joints, v: Joints, d: Sequence[int]) -> tuple[Joints, Joints]:
    steps = [_hold(di, config.max_step) for di in d]
    return tuple(add(pi, si) for pi, si in zip(p, steps, strict=False)), v


def _velocity(config: Config, p: Joints, v: Joints, d: Sequence[int]) -> tuple[Joints, Joints]:
    speed = tuple(_hold(di, config.speed_limit) for di in d)
    return tuple(add(pi, vi) for pi, vi in zip(p, speed, strict=False)), speed


def _acceleration(config: Config, p: Joints, v: Joints, d: Sequence[int]) -> tuple[Joints, Joints]:
    limit = config.speed_limit
    speed = tuple(_hold(add(vi, di), limit) for vi, di in zip(v, d, strict=False))
    return tuple(add(pi, vi) for pi, vi in zip(p, speed, strict=False)), speed


def _move_increment(config: Config, pos: np.ndarray, vel: np.ndarray, d: np.ndarray) -> None:
    np.add(pos, d, out=pos, casting="unsafe")


def _move_variable(config: Config, pos: np.ndarray, vel: np.ndarray, d: np.ndarray) -> None:
    np.add(pos, np.clip(d, -config.max_step, config.max_step), out=pos, casting="unsafe")


def _move_velocity(config: Config, pos: np.ndarray, vel: np.ndarray, d: np.ndarray) -> None:
    np.clip(d, -config.speed_limit, config.speed_limit, out=vel, casting="unsafe")
    np.add(pos, vel, out=pos)


def _move_acceleration(config: Config, pos: np.ndarray, vel: np.ndarray, d: np.ndarray) -> None:
    np.add(vel, d, out=vel, casting="unsafe")
    np.clip(vel, -config.speed_limit, config.speed_limit, out=vel)
    np.add(pos, vel, out=pos)


Move = Callable[["Config", np.ndarray, np.ndarray, np.ndarray], None]


@dataclass(frozen=True)
class Actuator:
    """One actuator mode: what it carries and reads, and its two forms.

    ``reads`` names the options that bound it; ``velocity``: the plant
    carries a velocity per joint (and the encoder sees it);
    ``by_activation``: the drive d of a joint is the activation `a s SEXP 0
    0 *E` (S + GAUSS), not `y 1 YEXP 0 0 *E STEPSIZE *`;
    ``scalar(config, p, v, d)`` is the new (p, v) as cells; ``move(config,
    pos, vel, d)`` moves the arrays (joints, ...) in place, cells or floats.
    """

    reads: tuple[str, ...]
    velocity: bool
    by_activation: bool
    scalar: Callable[[Config, Joints, Joints, Sequence[int]], tuple[Joints, Joints]]
    move: Move


ACTUATOR_FORMS: dict[str, Actuator] = {
    "increment": Actuator((), False, False, _increment, _move_increment),
    "variable": Actuator(("max_step",), False, True, _variable, _move_variable),
    "velocity": Actuator(("speed_limit",), True, False, _velocity, _move_velocity),
    "acceleration": Actuator(("speed_limit",), True, False, _acceleration, _move_acceleration),
}
"""Every actuator mode by name, block 313's increment first (the configuration's choices)."""


def actuator_of(config: Config) -> Actuator:
    """The forms of config's actuator mode."""
    return ACTUATOR_FORMS[config.actuator]


def _needs_activation(config: Config, activation) -> None:
    if activation is None:
        raise ValueError(f"the {config.actuator} actuator needs the activations S + noise")


# -- one machine, int cells ----------------------------------------------------


def act(
    config: Config,
    position: Sequence[int],
    velocity: Sequence[int] | None,
    y: Sequence[int],
    activation: Sequence[int] | None = None,
    stepsize: int = 1,
    *,
    yexp: int = -2,
    sexp: int = -2,
) -> tuple[Joints, Joints]:
    """The new (position, velocity) after ACT in config's actuator mode.

    `velocity` None is at rest; `activation` (S + GAUSS per cell) is read
    only by a mode driven by it ("variable"). Every value is a cell.
    """
    joints = config.joints
    if len(position) != joints or len(y) != joints:
        raise ValueError(
            f"position and y must have {joints} joints, not {len(position)} and {len(y)}"
        )
    at = tuple(velocity) if velocity is not None else (0,) * joints
    mode = actuator_of(config)
    if mode.by_activation:
        _needs_activation(config, activation)
        assert activation is not None
        drive = [star_e(a, stepsize, sexp, 0, 0) for a in activation]
    else:
        drive = [mul(star_e(yi, 1, yexp, 0, 0), stepsize) for yi in y]
    return mode.scalar(config, tuple(position), at, drive)


# -- the float variant -----------------------------------------------------------


def float_drive(config: Config, y, activations, stepsize) -> np.ndarray:
    """Each joint's drive in float64: y * STEPSIZE, or (by activation) (S + noise) * STEPSIZE."""
    if actuator_of(config).by_activation:
        _needs_activation(config, activations)
        y = activations
    return np.asarray(y, dtype=np.float64) * np.asarray(stepsize, dtype=np.float64)


def act_float(
    config: Config, positions, velocities, y, activations=None, stepsize=1
) -> tuple[np.ndarray, np.ndarray]:
    """The float variant of :func:`act` over arrays (joints first): y is -1.0, 0.0 or 1.0 and the
    activation S + noise is in real units; nothing truncated or wrapped.

    >>> from asn.core.config import Config
    >>> p, v = act_float(Config(joints=1, actuator="variable"), [0.0], None, [1.0], [2.5])
    >>> p.tolist(), v.tolist()
    ([2.5], [0.0])
    """
    d = float_drive(config, y, activations, stepsize)
    p = np.asarray(positions, dtype=np.float64)
    shape = np.broadcast_shapes(p.shape, d.shape)
    p = np.broadcast_to(p, shape).copy()
    v = (
        np.zeros(shape)
        if velocities is None
        else np.broadcast_to(velocities, shape).astype(np.float64)
    )
    actuator_of(config).move(config, p, v, d)
    return p, v


# -- the obstacle: a box ACT cannot enter ------------------------------------------


def block(obstacle, start: Sequence, position: Sequence, velocity: Sequence) -> tuple:
    """The (position, velocity) an ACT from `start` reaches with the box in the way.

    The actuator's own motion gives `position` and `velocity`; then the
    joints move one at a time, in order 0, 1, ...: joint i goes to
    position[i] unless the arm, with the joints before it already moved
    (or stopped) and the joints after it still at `start`, would be inside
    the box (lo_j <= p_j <= hi_j for every joint j, bounds included).
    A joint so stopped stays at start[i] and its velocity becomes 0 (it
    hit the wall); a joint that moves keeps the actuator's velocity. With
    `obstacle` None nothing is stopped. An arm placed inside the box by
    MOVE-TO may only move a joint that takes it out.

    >>> box = ((20, 30), (-40, 40))
    >>> block(box, (31, 5), (30, 4), (0, 0))    # x blocked, y slides along the wall
    ((31, 4), (0, 0))
    >>> block(box, (31, 41), (30, 40), (-1, -1))  # x moves first, then y is blocked
    ((30, 41), (-1, 0))
    """
    if obstacle is None:
        return tuple(position), tuple(velocity)
    now, speed = list(start), list(velocity)
    for i, target in enumerate(position):
        trial = now[:i] + [target] + now[i + 1 :]
        if all(lo <= p <= hi for p, (lo, hi) in zip(trial, obstacle, strict=True)):
            speed[i] = velocity[i] * 0  # 0 or 0.0
        else:
            now[i] = target
    return tuple(now), tuple(speed)
