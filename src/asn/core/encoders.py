"""Positions become the ASN's inputs: ramps, boxes, tiles and quadratics, in cells.

Ports SENSE's coding and CLAMP (block 313): ``"ramps"`` is block 313's
encoding exactly. ``"boxes"`` and ``"tiles"`` are the two representations
the report's section 4 contrasts with it (Michie and Chambers' BOXES,
Albus' CMAC); ``"quadratic"`` is a coding in which the payoff, a sum of
one-joint squares, is linear (the payoff critic's positive control). The
encoder is the only piece that knows both a position and an input
vector: the network never learns what its inputs mean.

Every encoder comes in three forms that compute the same thing:
a scalar form on plain int cells (one machine, here), an array form on
int16 cells with the joints on the first axis and any machines after it
(``array``, which the batch calls), and a float64 form (``encode_float``, see
:mod:`asn.core.config`'s "The float variant"). :data:`ENCODER_FORMS` names
each encoder once, with its size and its scalar, array (the batch's, on
the cells floor's array `*/`) and float forms; the configuration's choices
are its names, and no caller asks which encoder it has. Adding an encoder
is one entry.

Inputs are in X's fixed point (XEXP -2: 100 is 1.00), and come in this
order: the position's inputs joint by joint, then (``goal_inputs``) the
goal's by the same encoder, then (``velocity``/``acceleration``
actuators) two velocity ramps per joint.

The encodings, per joint p (a cell), with RANGE = 100 (block 313's
`100 CON RANGE ( OF POSITION )`: the workspace is -100..100):

- ramps: `p -100 75 */ 25 + CLAMP` and `p 100 75 */ 25 + CLAMP`, CLAMP
  into 0..100: inputs 2j and 2j+1. Flat outside about -56..56; both 0.25 at
  the centre; they sum to 0.50 in -18..18.
- boxes (k boxes): box b = ((p + 100) * k) // 200, floored, then held in
  0..k-1; input b of the joint is 100 (1.00), the other k-1 are 0.
  So the box edges are at p = -100 + 200*m/k: with k = 5 the boxes are
  -100..-61, -60..-21, -20..19, 20..59, 60..100. A position below -100
  counts in the first box and one above 100 in the last (they saturate,
  as CLAMP does the ramps).
- tiles (T tilings of n tiles): tiling t (0..T-1) is the boxes of n
  intervals with its inner edges moved up by t/T of a tile width:
  tile = ((p + 100) * n * T - 200 * t) // (200 * T), floored, held in
  0..n-1. Its input is 100 // T; so each joint has exactly T inputs on,
  summing to T * (100 // T) (100 when T divides 100) at every position.
  Tiles with one tiling are boxes.
- quadratic (the payoff critic's only, ``critic_encoder``: its inputs
  leave 0..1.00, see :class:`Encoder`): with u = p held in -100..100 (saturating, as CLAMP does the
  ramps), three inputs per joint: `u u 10 */` (u^2/10: 0..1000, 10.00 at
  the workspace's edge), u (-1.00..1.00) and 100 (1.00). The float form is
  the same inputs unscaled and untruncated: u^2/1000, u/100 and 1.0. So P
  = sum (p_i - g_i)^2 = sum u_i^2 - 2 g_i u_i + g_i^2 in the workspace is
  v . x with v = (1000, -200 g_i, g_i^2) per joint (`v x 100 */` gives u^2
  to within 10 payoff units, the truncation of u^2/10), every v a cell for
  goals in the workspace. The scale 10 is the finest power of ten at which
  every cell holds without wrap over the workspace for the arm's three
  joints: an input is at most 1000, a joint's |x|^2 in hundredths (the
  payoff critic's N, :mod:`asn.core.evaluation`) at most 10000 + 100 +
  100, three joints 30600; with more joints N can wrap where several
  joints are near the edge, as any cell of the listing may.
- velocity (speed limit L): `v -50 L */ 50 + CLAMP` and
  `v 50 L */ 50 + CLAMP`: 0.50 each at rest, 0 and 1.00 at full speed;
  whatever the position encoder (the velocity's range is the speed limit,
  not the workspace, and two ramps show its sign and size).

>>> from asn.core.config import Config
>>> encode(Config(), (10, 0, -110))
[12, 38, 25, 25, 100, 0]
>>> encode(Config(joints=1, encoder="boxes", boxes=5), (0,))
[0, 0, 100, 0, 0]
>>> encode(Config(joints=1, encoder="tiles", tilings=2, tiles=3), (0,))
[0, 50, 0, 0, 50, 0]
>>> quadratic((-35, 140))
[122, -35, 100, 1000, 100, 100]
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from asn.cells import cell, clamp, star_slash
from asn.cells.arrays import ramp_pair, wrap
from asn.cells.arrays import star_slash as star_slash_array

if TYPE_CHECKING:  # the configuration names its encoder from this module's table
    from asn.core.config import Config

__all__ = [
    "ON",
    "RANGE",
    "Encoder",
    "ENCODER_FORMS",
    "encoder_of",
    "position_inputs",
    "encode",
    "encode_float",
    "ramps",
    "boxes",
    "tiles",
    "quadratic",
    "QUADRATIC_SCALE",
    "velocity_ramps",
    "ramps_array",
    "tiles_array",
    "quadratic_array",
    "velocity_ramps_array",
    "tile_index",
    "check_parts",
    "inputs_in_order",
]

ON = 100  # 1.00 in X's fixed point (XEXP -2)
RANGE = 100
"""Block 313's `100 CON RANGE ( OF POSITION )`: the workspace is -100..100."""
_SPAN = 2 * RANGE
QUADRATIC_SCALE = 10
"""The quadratic coding's square is `u u 10 */`: 10.00 at the workspace's edge."""


# -- scalar forms: one machine, plain int cells --------------------------------


def ramps(position: Sequence[int]) -> list[int]:
    """SENSE's coding (block 313): two clamped ramps per joint.

    >>> ramps((10, 0, -110))
    [12, 38, 25, 25, 100, 0]
    """
    xs = []
    for p in position:
        xs.append(clamp(cell(star_slash(p, -100, 75) + 25)))
        xs.append(clamp(cell(star_slash(p, 100, 75) + 25)))
    return xs


def tile_index(p: int, n: int, tilings: int, t: int) -> int:
    """The tile of tiling t (of `tilings`, n tiles each) that holds p.

    >>> [tile_index(p, 5, 1, 0) for p in (-101, -61, -60, 19, 20, 100, 101)]
    [0, 0, 1, 2, 3, 4, 4]
    """
    index = ((p + RANGE) * n * tilings - _SPAN * t) // (_SPAN * tilings)
    return min(max(index, 0), n - 1)


def tiles(position: Sequence[int], tilings: int, n: int) -> list[int]:
    """CMAC: per joint, T tilings of n tiles; one tile of each tiling on.

    >>> tiles((0,), 2, 3)
    [0, 50, 0, 0, 50, 0]
    """
    on = ON // tilings
    xs = []
    for p in position:
        for t in range(tilings):
            row = [0] * n
            row[tile_index(p, n, tilings, t)] = on
            xs.extend(row)
    return xs


def boxes(position: Sequence[int], k: int) -> list[int]:
    """BOXES: k non-overlapping intervals per joint, the one holding p on.

    >>> boxes((-100, 100), 2)
    [100, 0, 0, 100]
    """
    return tiles(position, 1, k)


def quadratic(position: Sequence[int]) -> list[int]:
    """Per joint u^2/10, u and 1.00, u the position held in -100..100.

    >>> quadratic((7, -100, 101))
    [4, 7, 100, 1000, -100, 100, 1000, 100, 100]
    """
    xs = []
    for p in position:
        u = min(max(p, -RANGE), RANGE)
        xs += [star_slash(u, u, QUADRATIC_SCALE), u, ON]
    return xs


def velocity_ramps(velocity: Sequence[int], limit: int) -> list[int]:
    """Two ramps per joint over -limit..limit: `v -50 L */ 50 +`, `v 50 L */ 50 +`.

    >>> velocity_ramps((0, 2, -4), 4)
    [50, 50, 25, 75, 100, 0]
    """
    xs = []
    for v in velocity:
        xs.append(clamp(cell(star_slash(v, -50, limit) + 50)))
        xs.append(clamp(cell(star_slash(v, 50, limit) + 50)))
    return xs


def position_inputs(config: Config, position: Sequence[int]) -> list[int]:
    """The inputs of a position (any number of joints) by config's encoder, as cells.

    The agent of :mod:`asn.gym` encodes its observation's cells here.

    >>> from asn.core.config import Config
    >>> position_inputs(Config(encoder="boxes", boxes=2), (-5, 5))
    [100, 0, 0, 100]
    """
    return encoder_of(config).scalar(config, position)


def encode(
    config: Config,
    position: Sequence[int],
    goal: Sequence[int] | None = None,
    velocity: Sequence[int] | None = None,
) -> list[int]:
    """All the inputs X of one machine, as cells, in the documented order.

    `goal` is needed (and only read) with ``goal_inputs``, `velocity` with
    a velocity or acceleration actuator.
    """
    check_parts(config, len(position), goal, velocity, len)
    xs = position_inputs(config, position)
    if config.goal_inputs:
        assert goal is not None  # check_parts refuses None
        xs += position_inputs(config, goal)
    if config.has_velocity:
        assert velocity is not None  # check_parts refuses None
        xs += velocity_ramps(velocity, config.speed_limit)
    return xs


def check_parts(config: Config, joints: int, goal, velocity, size) -> None:
    if joints != config.joints:
        raise ValueError(f"position must have {config.joints} joints, not {joints}")
    if config.goal_inputs and (goal is None or size(goal) != config.joints):
        raise ValueError(f"goal_inputs needs a goal of {config.joints} joints")
    if config.has_velocity and (velocity is None or size(velocity) != config.joints):
        raise ValueError(
            f"the {config.actuator} actuator needs a velocity of {config.joints} joints"
        )


def _rows(values) -> int:
    return np.shape(values)[0] if np.ndim(values) else 0


# -- the float variant (arithmetic="float") -----------------------------------


def _float_ramps(positions: np.ndarray) -> np.ndarray:
    """SENSE's ramps in float64: clip(0.25 -+ p/75, 0, 1), joint by joint."""
    down = np.clip(0.25 - positions / 75, 0.0, 1.0)
    up = np.clip(0.25 + positions / 75, 0.0, 1.0)
    shape = (2 * positions.shape[0],) + positions.shape[1:]
    return np.stack([down, up], axis=1).reshape(shape)


def _float_tiles(positions: np.ndarray, tilings: int, n: int) -> np.ndarray:
    """CMAC in float64: the same tiles as :func:`tiles`, 1/T on."""
    t = np.arange(tilings).reshape((1, tilings) + (1,) * (positions.ndim - 1))
    index = np.floor(((positions[:, None] + RANGE) * (n * tilings) - _SPAN * t) / (_SPAN * tilings))
    index = np.clip(index, 0, n - 1)
    slots = np.arange(n).reshape((1, 1, n) + (1,) * (positions.ndim - 1))
    on = (index[:, :, None] == slots) / tilings
    return on.reshape((positions.shape[0] * tilings * n,) + positions.shape[1:])


def _float_quadratic(positions: np.ndarray) -> np.ndarray:
    """The quadratic coding in float64: u^2/1000, u/100 and 1.0 per joint."""
    u = np.clip(positions, -RANGE, RANGE)
    square = u * u / (QUADRATIC_SCALE * ON)
    parts = np.stack([square, u / ON, np.ones_like(u)], axis=1)
    return parts.reshape((3 * positions.shape[0],) + positions.shape[1:])


def _float_positions(config: Config, positions: np.ndarray) -> np.ndarray:
    return encoder_of(config).floats(config, positions)


def _float_velocity_ramps(v: np.ndarray, limit: int) -> np.ndarray:
    half = v / (2 * limit)
    ramps_v = np.stack([np.clip(0.5 - half, 0.0, 1.0), np.clip(0.5 + half, 0.0, 1.0)], axis=1)
    return ramps_v.reshape((2 * v.shape[0],) + v.shape[1:])


def inputs_in_order(
    config: Config, positions, goals, velocities, kind, position_part, velocity_part
):
    """Many machines' inputs in the documented order, from an encoder's two parts.

    `positions` (joints, ...), `goals` and `velocities` broadcast against
    them, as numbers of `kind`; ``position_part(config, p)`` encodes
    positions, ``velocity_part(v, speed_limit)`` velocities. The array
    (:func:`asn.batch.arrays.encode`) and float (:func:`encode_float`) forms
    both assemble here.
    """
    positions = np.asarray(positions, dtype=kind)
    check_parts(config, positions.shape[0], goals, velocities, _rows)
    parts = [position_part(config, positions)]
    if config.goal_inputs:
        goals = np.broadcast_to(np.asarray(goals, dtype=kind), positions.shape)
        parts.append(position_part(config, goals))
    if config.has_velocity:
        velocities = np.broadcast_to(np.asarray(velocities, dtype=kind), positions.shape)
        parts.append(velocity_part(velocities, config.speed_limit))
    return np.concatenate(parts, axis=0)


def encode_float(config: Config, positions, goals=None, velocities=None) -> np.ndarray:
    """The float64 inputs (1.0 is ON) of positions (joints, ...), unscaled, untruncated.

    Ramps are clip(0.25 -+ p/75, 0, 1); boxes 1.0 on; tiles 1/T on;
    quadratic u^2/1000, u/100, 1.0 (u = clip(p, -100, 100)); velocity
    clip(0.5 -+ v/(2L), 0, 1). Positions may be floats.

    >>> from asn.core.config import Config
    >>> encode_float(Config(joints=1), [3.0]).tolist()
    [0.21, 0.29]
    """
    return inputs_in_order(
        config, positions, goals, velocities, np.float64, _float_positions, _float_velocity_ramps
    )


# -- the registry: every encoder once -------------------------------------------


# -- the array forms: int cells (joints, ...) to int16 inputs (inputs, ...) -----


def ramps_array(positions) -> np.ndarray:
    """SENSE's two ramps per joint, for int cells of shape (joints, ...): (2*joints, ...).

    >>> ramps_array([[10], [0], [-110]]).ravel().tolist()
    [12, 38, 25, 25, 100, 0]
    """
    p = wrap(positions)
    out = np.empty((2 * p.shape[0],) + p.shape[1:], np.int16)
    return ramp_pair(star_slash_array(p, 100, 75), 25, out)


def velocity_ramps_array(velocities, limit: int) -> np.ndarray:
    """Two ramps per joint over -limit..limit: `v -50 L */ 50 + CLAMP`, `v 50 L */ 50 + CLAMP`."""
    v = wrap(velocities)
    out = np.empty((2 * v.shape[0],) + v.shape[1:], np.int16)
    return ramp_pair(star_slash_array(v, 50, limit), 50, out)


def tiles_array(positions, tilings: int, n: int) -> np.ndarray:
    """CMAC over int cells (joints, ...): (joints*T*n, ...), as :func:`tiles`.

    Tile of tiling t: ((p + 100) n T - 200 t) // (200 T), held in 0..n-1;
    its input is 100 // T. Boxes are one tiling.
    """
    p = np.asarray(positions, dtype=np.int64)
    t = np.arange(tilings, dtype=np.int64).reshape((1, tilings) + (1,) * (p.ndim - 1))
    index = ((p[:, None] + RANGE) * (n * tilings) - _SPAN * t) // (_SPAN * tilings)
    index = np.clip(index, 0, n - 1)
    slots = np.arange(n, dtype=np.int64).reshape((1, 1, n) + (1,) * (p.ndim - 1))
    on = (index[:, :, None] == slots).astype(np.int16) * np.int16(ON // tilings)
    return on.reshape((p.shape[0] * tilings * n,) + p.shape[1:])


def quadratic_array(positions) -> np.ndarray:
    """The quadratic coding over int cells (joints, ...): (3*joints, ...), as :func:`quadratic`."""
    u = np.clip(np.asarray(positions, dtype=np.int64), -RANGE, RANGE)
    parts = np.stack([u * u // QUADRATIC_SCALE, u, np.full_like(u, ON)], axis=1)
    return parts.reshape((3 * u.shape[0],) + u.shape[1:]).astype(np.int16)


@dataclass(frozen=True)
class Encoder:
    """One position encoder: the options it reads, its size, its scalar and float forms.

    ``reads`` names the options that size it (in the order a label shows
    them: "tiles 4x5"); ``size(config)`` is its inputs per joint;
    ``scalar(config, position)`` its inputs as cells (:func:`position_inputs`);
    ``array(config, positions)`` its int16 inputs of int cells (joints, ...),
    the batch's form; ``floats(config, positions)`` its float64 inputs.
    ``critic_only``: its inputs leave X's 0..1.00, so only the payoff
    critic reads it (``critic_encoder``): the batch's ASN takes inputs in
    0..100 (its float32 CELLNC is checked for those values, and its
    UPDATE-WS finds no wrap of `x R *` while |R| < 328).
    """

    reads: tuple[str, ...]
    size: Callable[[Config], int]
    scalar: Callable[[Config, Sequence[int]], list[int]]
    array: Callable[[Config, np.ndarray], np.ndarray]
    floats: Callable[[Config, np.ndarray], np.ndarray]
    critic_only: bool = False

    def sizes(self, config: Config) -> dict[str, int]:
        """The options this encoder reads, with config's values.

        >>> from asn.core.config import Config
        >>> ENCODER_FORMS["tiles"].sizes(Config()), ENCODER_FORMS["ramps"].sizes(Config())
        ({'tilings': 4, 'tiles': 5}, {})
        """
        return {name: getattr(config, name) for name in self.reads}


ENCODER_FORMS: dict[str, Encoder] = {
    "ramps": Encoder(
        (),
        lambda config: 2,
        lambda config, position: ramps(position),
        lambda config, positions: ramps_array(positions),
        lambda config, positions: _float_ramps(positions),
    ),
    "boxes": Encoder(
        ("boxes",),
        lambda config: config.boxes,
        lambda config, position: boxes(position, config.boxes),
        lambda config, positions: tiles_array(positions, 1, config.boxes),
        lambda config, positions: _float_tiles(positions, 1, config.boxes),
    ),
    "tiles": Encoder(
        ("tilings", "tiles"),
        lambda config: config.tilings * config.tiles,
        lambda config, position: tiles(position, config.tilings, config.tiles),
        lambda config, positions: tiles_array(positions, config.tilings, config.tiles),
        lambda config, positions: _float_tiles(positions, config.tilings, config.tiles),
    ),
    "quadratic": Encoder(
        (),
        lambda config: 3,
        lambda config, position: quadratic(position),
        lambda config, positions: quadratic_array(positions),
        lambda config, positions: _float_quadratic(positions),
        critic_only=True,
    ),
    "box-table": Encoder(
        (),
        lambda config: _box_table_size(config),
        lambda config, position: _box_table(config, position),
        lambda config, positions: _box_table_array(config, positions, np.int16, ON),
        lambda config, positions: _box_table_array(config, positions, np.float64, 1.0),
    ),
}
"""Every encoder by name, block 313's ramps first (the configuration's choices:
``encoder`` those not ``critic_only``)."""


def encoder_of(config: Config) -> Encoder:
    """The forms of config's encoder."""
    return ENCODER_FORMS[config.encoder]


# -- the box table: one input per conjunctive box of every joint ----------------

TABLE_BOX = 10
"""The box table's width: joint units per box and joint."""
TABLE_SIDE = 2 * (RANGE + TABLE_BOX // 2) // TABLE_BOX + 1
"""Boxes per joint: -100..100 in boxes of TABLE_BOX, one centred on 0, and
one more past 100 (22)."""


def _box_table_size(config: Config) -> int:
    """Inputs per joint: TABLE_SIDE ** joints boxes, padded to a whole number per joint."""
    return _box_table_rows(config.joints) // config.joints


def _box_table_rows(joints: int) -> int:
    """The box table's inputs for a position of `joints` joints (the encoders
    take any number: :func:`position_inputs`)."""
    return joints * ((TABLE_SIDE**joints + joints - 1) // joints)


def _box_table_index(positions):
    """The box of each position (joints first), one number for all its joints:
    per joint b = (p + 100 + TABLE_BOX // 2) // TABLE_BOX, floored, held in
    0..TABLE_SIDE-1 (so the box of 0 is -5..4, and any p below -95 or from 105
    up saturates), the first joint's b the most significant digit in base
    TABLE_SIDE. The obstacle task's tabular control (asn.experiments.layers)
    reads its state so."""
    index = 0
    for p in positions:
        b = np.floor_divide(p + (RANGE + TABLE_BOX // 2), TABLE_BOX)
        index = index * TABLE_SIDE + np.clip(b, 0, TABLE_SIDE - 1)
    return index


def _box_table(config: Config, position: Sequence[int]) -> list[int]:
    """The box table: TABLE_SIDE ** joints inputs, the one of the position's
    box on, the rest (and the few that pad them to a whole number per joint) 0.

    >>> from asn.core.config import Config
    >>> config = Config(joints=1, encoder="box-table")
    >>> [_box_table(config, (p,)).index(100) for p in (-200, -96, -95, -5, 4, 5, 104, 105)]
    [0, 0, 1, 10, 10, 11, 20, 21]
    """
    xs = [0] * _box_table_rows(len(position))
    xs[int(_box_table_index(position))] = ON
    return xs


def _box_table_array(config: Config, positions, kind, on) -> np.ndarray:
    """The box table of positions (joints, ...) as `kind` (inputs, ...), `on` for the box."""
    p = np.asarray(positions)
    index = _box_table_index(p if p.dtype.kind == "f" else p.astype(np.int64)).astype(np.int64)
    out = np.zeros((_box_table_rows(p.shape[0]),) + p.shape[1:], kind)
    np.put_along_axis(out, index[None], kind(on), axis=0)
    return out
