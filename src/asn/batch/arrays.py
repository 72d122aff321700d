"""The listing's words over arrays of machines, each written once.

Ports, over numpy arrays whose last axis runs over the machines (joints,
cells or inputs on the first): the cell rules with block 302's `*/` and
`*E`; block 303's RANDOM, DIST and GAUSS as tables over the 65,536 RND
states; block 313's SENSE (with CLAMP, and the boxes, tiles and velocity
ramps of :mod:`asn.core.encoders`), ACT (the four actuators of
:mod:`asn.core.actuators`, then the obstacle) and EVAL; block 306's REINF
and UPDATE-WS; and what STEPS records. The 1982 lane
(:mod:`asn.batch.lane1982`), the general lanes (:mod:`asn.batch.general`,
:mod:`asn.batch.evaluation`), :class:`asn.gym.ManipulatorVectorEnv` and the
fixed-point pole (:mod:`asn.pole.fixed`) call these; none repeats them.
(Named ``arrays``: :mod:`asn.words` is the listing's vocabulary on FORTH.)

Cells are int16 arrays, whose ``+ - *`` wrap modulo 2**16 as FORTH's do.
A function that takes ``out`` (or scratch arrays) works in place, so that a
lane's hot loop allocates nothing; each keeps the scalar word's order.

>>> pos = np.array([[10, 10], [10, -5], [10, 0]], np.int16)   # 3 joints, 2 arms
>>> vel = np.zeros_like(pos)
>>> act(Config(), pos, vel, np.array([[-1, 1], [0, 1], [1, 1]], np.int16), 1)
>>> pos.tolist(), eval_payoff(pos, np.zeros_like(pos)).tolist()
([[9, 11], [10, -4], [11, 1]], [302, 138])
>>> star_slash(np.array([-684, 684, -7]), 100, 10000).tolist()
[-6, 6, 0]
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable, Sequence

import numpy as np

from asn.core.actuators import actuator_of, float_drive
from asn.core.config import RANGE, Config
from asn.core.encoders import ON, inputs_in_order
from asn.core.fixedpoint import N_STATES, Random, cell, scaling

__all__ = [
    "DRAWS",
    "FOUR_THIRDS",
    "ON",
    "RECORDABLE",
    "X_SCALE",
    "Gauss",
    "LaneArrays",
    "Ramps",
    "UpdateWS",
    "act",
    "batch_size",
    "block",
    "c_float_exact",
    "cellnc",
    "cell_array",
    "cell_gauss_table",
    "cells",
    "clamp",
    "dist_table",
    "encode",
    "eval_payoff",
    "exactness",
    "gauss_table",
    "joint_rows",
    "ramps",
    "ARRAY_ENCODERS",
    "position_coder",
    "record_row",
    "recording",
    "reinf",
    "spread_packed",
    "spread_table",
    "star_e",
    "star_slash",
    "tiles",
    "uniform",
    "velocity_ramps",
    "wrap",
]

_I16, _I32, _F32 = np.int16, np.int32, np.float32

DRAWS = 8  # RANDOMs per DIST (block 303: `8 0 DO`)
RECORDABLE = ("position", "payoff", "reinforcement", "distance2")
_SPAN = 2 * RANGE


# -- cells --------------------------------------------------------------------


def cell_array(values) -> np.ndarray:
    """:func:`asn.core.fixedpoint.cell` over an array: signed 16-bit values, as int64.

    >>> cell_array([32768, -32769, 65535]).tolist()
    [-32768, 32767, -1]
    """
    values = np.asarray(values, dtype=np.int64)
    return ((values + 32768) & 65535) - 32768


def wrap(values) -> np.ndarray:
    """Cells as int16: every value wrapped to signed 16 bits."""
    return cell_array(values).astype(_I16)


def cells(values, n: int) -> np.ndarray:
    """A scalar or one value per machine, as (n,) int16 cells."""
    array = np.asarray(values, dtype=np.int64)
    if array.ndim > 1:
        raise ValueError(f"expected a scalar or one value per machine, got {array.shape}")
    return wrap(np.broadcast_to(array, (n,))).copy()


def joint_rows(values, what: str, joints: int = 3, n: int | None = None) -> np.ndarray:
    """Shape (joints,) or (N, joints) as int64, N being `n` once the batch has one."""
    array = np.asarray(values, dtype=np.int64)
    shaped = array.ndim in (1, 2) and array.shape[-1] == joints
    if not shaped or (array.ndim == 2 and n is not None and len(array) != n):
        rows = "N" if n is None else n
        raise ValueError(
            f"{what} must have shape ({joints},) or ({rows}, {joints}), got {array.shape}"
        )
    return array


def batch_size(*shapes) -> int:
    """The number of machines the arguments' shapes agree on (1 for scalars alone)."""
    sizes = {shape[0] for shape in shapes if len(shape) == 1}
    if len(sizes) > 1:
        raise ValueError(f"arguments disagree on the number of machines: {sorted(sizes)}")
    if any(len(shape) > 1 for shape in shapes):
        raise ValueError("arguments must be scalars or one value per machine")
    return sizes.pop() if sizes else 1


def uniform(values: np.ndarray) -> int | None:
    """The one value of a non-empty array, or None if it holds several."""
    first = int(values[0])
    return first if (values == first).all() else None


# -- `*/`, `*E` and CLAMP -----------------------------------------------------


def star_slash(
    a,
    b,
    d,
    *,
    out: np.ndarray | None = None,
    product: np.ndarray | None = None,
    scratch: np.ndarray | None = None,
) -> np.ndarray:
    """`*/` ( a b d -- a*b/d ) over arrays: the quotient toward zero, as int16 cells.

    The product is formed in int64, or in place in ``product`` (an int32
    array where a*b + |d| - 1 fits); negative products are moved up by
    |d| - 1 so that floor division truncates. `d` is a constant, or an array
    that broadcasts against the product (a divisor per machine); a 0 raises
    ZeroDivisionError, as the scalar `*/` does.

    >>> star_slash(np.array([300, -25]), 300, 1).tolist()    # wrapped: 90000, -7500
    [24464, -7500]
    >>> star_slash(np.array([7, -7]), 1, -2).tolist()
    [-3, 3]
    >>> star_slash(np.array([[7, -7, 7]]), 1, np.array([2, 2, -3])).tolist()
    [[3, -3, -2]]
    """
    if np.ndim(d):  # a divisor per machine (the payoff critic's sum of x x 100 */)
        divisor = np.asarray(d, dtype=np.int64)
        if not divisor.all():
            raise ZeroDivisionError("division by zero")
        b = np.where(divisor < 0, np.negative(b, dtype=np.int64), b)
        d = np.abs(divisor)
    elif d == 0:
        raise ZeroDivisionError("division by zero")
    elif d < 0:
        b, d = np.negative(b, dtype=np.int64), -d
    if product is None:
        product = np.asarray(np.multiply(np.asarray(a, dtype=np.int64), b, dtype=np.int64))
    else:
        np.multiply(a, b, out=product, dtype=product.dtype)
    if scratch is None:
        scratch = np.empty_like(product)
    np.right_shift(product, 8 * product.dtype.itemsize - 1, out=scratch)  # -1 if < 0
    np.bitwise_and(scratch, d - 1, out=scratch)
    np.add(product, scratch, out=product)
    np.floor_divide(product, d, out=product)
    if out is None:
        out = np.empty(product.shape, _I16)
    np.copyto(out, product, casting="unsafe")  # wraps to a cell
    return out


def star_e(a, b, ea: int, eb: int, er: int) -> np.ndarray:
    """Block 302's `*E` over arrays, exponents fixed (:func:`asn.core.fixedpoint.star_e`).

    >>> star_e([-2166, 38], 100, -2, -4, -2).tolist(), star_e([3], 4, 0, 0, -1).tolist()
    ([-21, 0], [120])
    """
    kind, power = scaling(ea, eb, er)
    if kind > 0:  # `a b 10^d */`
        return star_slash(a, b, power)
    a = np.asarray(a, dtype=np.int64)
    b = np.asarray(b, dtype=np.int64)
    if kind == 0:  # `a b *`
        return wrap(a * b)
    return wrap(a * cell_array(b * power))  # `a b 10^|d| * *`


_LEAST, _MOST = _I16(0), _I16(ON)  # CLAMP's bounds, as cells


def clamp(values: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
    """Block 313's CLAMP over an int16 array: into 0..100."""
    return np.clip(values, _LEAST, _MOST, out=out)


# -- float32 shortcuts, checked against `*/` -----------------------------------

FOUR_THIRDS = _F32(4) / _F32(3)  # 1.3333334: above 4/3, so p*100/75 truncates right
# 0.010000002, two float32 steps above 0.01: x * X_SCALE is x/100 or a hair
# above it, never below (one to three steps work; :func:`exactness` checks).
X_SCALE = np.nextafter(np.nextafter(_F32(0.01), _F32(1)), _F32(1))


@functools.cache
def exactness() -> dict[str, bool]:
    """Check the float32 shortcuts of SENSE and CELLNC against `*/`, exhaustively.

    SENSE: `p 100 75 */` for all 65,536 cells p. CELLNC: `w x 100 */` for all
    65,536 cells w and the 101 values 0..100 an input can take, through
    the same float32 operations and casts as the step. Run once per
    process, when the first chunk is loaded; a False sends that word down
    its integer path.
    """
    p = np.arange(-32768, 32768, dtype=np.int64)
    sense = (p.astype(_F32) * FOUR_THIRDS).astype(_I32)
    sense_ok = bool((wrap(sense) == star_slash(p, 100, 75)).all())
    xf = np.arange(101, dtype=_I16).astype(_F32) * X_SCALE
    w = p.astype(_F32)
    term_ok = all(((w * xf[i]).astype(_I16) == star_slash(p, i, 100)).all() for i in range(101))
    return {"sense": sense_ok, "cellnc": bool(term_ok)}


@functools.lru_cache(maxsize=64)
def c_float_exact(c: int) -> bool:
    """Whether `u C 10000 */` is exact in float32 for every cell u.

    UPDATE-WS's last `*E` for a C shared by a chunk: u * (C/g) / (10000/g)
    in float32, truncated. Exact when u * C/g fits in 24 bits; checked here
    over all 65,536 cells rather than trusted.
    """
    g = math.gcd(c, 10000)
    num, den = c // g, 10000 // g
    u = np.arange(-32768, 32768, dtype=np.int64)
    want = star_slash(u, c, 10000)
    with np.errstate(all="ignore"):
        got = (u.astype(_F32) * _F32(num)) / _F32(den)
        ok = np.abs(got) < 32768
        got = np.where(ok, got, 0).astype(_I32)
    return bool(ok.all() and (got.astype(_I16) == want).all())


# -- tables over the 65,536 RND states (block 303) -----------------------------


@functools.cache
def dist_table() -> tuple[np.ndarray, np.ndarray]:
    """DIST (eight `100 CHOOSE`) from each RND state, and the state after it.

    >>> dist, after = dist_table()
    >>> r = Random(45974); bool(r.dist() == dist[45974]), bool(r.state == after[45974])
    (True, True)
    """
    states = np.arange(N_STATES, dtype=np.int64)
    dist = np.zeros(N_STATES, dtype=np.int64)
    for _ in range(DRAWS):
        states = (states * Random.MULTIPLIER + Random.INCREMENT) & (N_STATES - 1)
        dist += (states * 100) >> 16  # `100 CHOOSE`
    for array in (dist, states):
        array.setflags(write=False)
    return dist, states


@functools.cache
def spread_table() -> tuple[np.ndarray, np.ndarray]:
    """GAUSS's first `*/` for each of three cells, from each starting RND state.

    Returns ``(spread, after)``: spread[j, s] is `DIST 400 - 122 100 */` of
    cell j when CALC-ACT starts from state s (cell j draws RANDOMs 8j+1 to
    8j+8), and after[s] is RND once all 24 draws are made.

    >>> spread, after = spread_table()
    >>> r = Random(45974); [r.gauss(100) for _ in range(3)] == spread[:, 45974].tolist()
    True
    >>> r.state == int(after[45974])
    True
    """
    dist, after_one = dist_table()
    states = np.arange(N_STATES, dtype=np.int64)
    spread = np.empty((3, N_STATES), dtype=_I16)
    for j in range(3):
        spread[j] = star_slash(dist[states] - 400, 122, 100)
        states = after_one[states]
    after = states.astype(np.uint16)
    spread.setflags(write=False)
    after.setflags(write=False)
    return spread, after


def _packed(fields: np.ndarray, after: np.ndarray) -> np.ndarray:
    """Three int16 fields per state and the state after them, in an int64 each."""
    packed = np.empty((N_STATES, 4), dtype=_I16)
    packed[:, :3] = fields.T
    packed[:, 3] = after.view(_I16)
    table = packed.view(np.int64).reshape(N_STATES)
    table.setflags(write=False)
    return table


@functools.lru_cache(maxsize=16)
def gauss_table(std: int) -> np.ndarray:
    """The three GAUSS values and the next RND per state, for one STD.

    An int64 per state packing four 16-bit fields: GAUSS of cells 0, 1, 2
    (`spread STD 100 */`) and the state after CALC-ACT's 24 RANDOMs. One
    gather replaces 24 sequential draws.
    """
    spread, after = spread_table()
    return _packed(star_slash(spread, cell(std), 100), after)


@functools.cache
def spread_packed() -> np.ndarray:
    """As :func:`gauss_table`, but the fields are the spreads (for any STD)."""
    spread, after = spread_table()
    return _packed(spread, after)


@functools.lru_cache(maxsize=16)
def cell_gauss_table(std: int | None) -> np.ndarray:
    """GAUSS of one cell and the next RND, packed in an int32 per RND state.

    Entry s is (g << 16) | after: g = `DIST 400 - 122 100 */ STD @ 100 */`
    (with std None, the spread `DIST 400 - 122 100 */` alone, for any STD)
    and after the state once its eight draws are made.

    >>> t = cell_gauss_table(200); r = Random(45974)
    >>> int(t[45974]) >> 16 == r.gauss(200), int(t[45974]) & 0xFFFF == r.state
    (True, True)
    """
    dist, after = dist_table()
    value = star_slash(dist - 400, 122, 100).astype(np.int64)
    if std is not None:
        value = star_slash(value, cell(std), 100).astype(np.int64)
    table = ((value << 16) | after).astype(_I32)
    table.setflags(write=False)
    return table


class Gauss:
    """GAUSS (block 303) for the cells of a chunk of k machines, each with its STD.

    :meth:`draw` gives each cell's GAUSS in order, moving RND eight draws a
    cell: three cells at a time from :func:`gauss_table` (one gather for
    24 draws), the rest one at a time from :func:`cell_gauss_table`. Where
    the chunk shares one STD the tables hold GAUSS itself; otherwise they
    hold the spread, and `STD @ 100 */` follows.
    """

    def __init__(self, std: np.ndarray):
        self.std = std
        self.one_std = one_std = uniform(std)
        self.table3 = gauss_table(one_std) if one_std is not None else spread_packed()
        self.table1 = cell_gauss_table(one_std)
        k = len(std)
        self.packed = np.empty(k, np.int64)
        self.noise3 = self.packed.view(_I16).reshape(k, 4)[:, :3].T  # (3, k) view
        self.after = self.packed.view(np.uint16).reshape(k, 4)[:, 3]
        self.g32 = np.empty((3, k), _I32)
        self.t32 = np.empty((3, k), _I32)
        self.g = np.empty((3, k), _I16)

    def draw(self, rnd: np.ndarray, count: int) -> np.ndarray:
        """GAUSS of `count` cells in order, (count, k) int16; `rnd` (int64) moved in place."""
        if count == 3:  # CALC-ACT of the 3x6 network: one gather
            np.take(self.table3, rnd, out=self.packed, mode="clip")
            np.copyto(rnd, self.after)
            noise = self.noise3
        else:
            noise = np.empty((count, len(rnd)), _I16)
            whole = count - count % 3
            for j in range(0, whole, 3):
                np.take(self.table3, rnd, out=self.packed, mode="clip")
                noise[j : j + 3] = self.noise3
                np.copyto(rnd, self.after)
            for j in range(whole, count):
                entry = np.take(self.table1, rnd)
                noise[j] = entry >> 16
                np.copyto(rnd, entry & 0xFFFF)
        if self.one_std is not None:
            return noise
        if count == 3:
            return star_slash(noise, self.std, 100, out=self.g, product=self.g32, scratch=self.t32)
        return star_slash(noise, self.std, 100)  # `STD @ 100 */`


# -- SENSE (block 313) and the encoders ------------------------------------------


def _two_ramps(q: np.ndarray, offset: int, out: np.ndarray) -> np.ndarray:
    """`offset - q` and `offset + q`, interleaved joint by joint into `out`, CLAMPed."""
    np.subtract(offset, q, out=out[0::2])
    np.add(q, offset, out=out[1::2])
    return clamp(out, out=out)


class Ramps:
    """SENSE's ramps (block 313) for a chunk of positions (joints, k) int16, in place.

    `p 100 75 */` is p times float32(4/3), truncated (exact for every
    cell: see :func:`exactness`), or :func:`star_slash`; `p -100 75 */` is
    its negation, since `*/` rounds toward zero.
    """

    def __init__(self, joints: int, k: int):
        self.float = exactness()["sense"]
        self.pf = np.empty((joints, k), _F32)
        self.p32 = np.empty((joints, k), _I32)
        self.t32 = np.empty((joints, k), _I32)
        self.q = np.empty((joints, k), _I16)

    def __call__(self, pos: np.ndarray, out: np.ndarray) -> np.ndarray:
        """`p -100 75 */ 25 + CLAMP`, `p 100 75 */ 25 + CLAMP` per joint into out (2*joints, k)."""
        q = self.q
        if self.float:
            np.copyto(self.pf, pos, casting="unsafe")
            np.multiply(self.pf, FOUR_THIRDS, out=self.pf)
            np.copyto(self.p32, self.pf, casting="unsafe")  # toward zero
            np.copyto(q, self.p32, casting="unsafe")  # `*/` wraps to a cell
        else:
            star_slash(pos, 100, 75, out=q, product=self.p32, scratch=self.t32)
        return _two_ramps(q, 25, out)


def ramps(positions) -> np.ndarray:
    """SENSE's two ramps per joint, for int cells of shape (joints, ...): (2*joints, ...).

    >>> ramps([[10], [0], [-110]]).ravel().tolist()
    [12, 38, 25, 25, 100, 0]
    """
    p = wrap(positions)
    out = np.empty((2 * p.shape[0],) + p.shape[1:], _I16)
    return _two_ramps(star_slash(p, 100, 75), 25, out)


def velocity_ramps(velocities, limit: int) -> np.ndarray:
    """Two ramps per joint over -limit..limit: `v -50 L */ 50 + CLAMP`, `v 50 L */ 50 + CLAMP`."""
    v = wrap(velocities)
    out = np.empty((2 * v.shape[0],) + v.shape[1:], _I16)
    return _two_ramps(star_slash(v, 50, limit), 50, out)


def tiles(positions, tilings: int, n: int) -> np.ndarray:
    """CMAC over int cells (joints, ...): (joints*T*n, ...), as :func:`asn.core.encoders.tiles`.

    Tile of tiling t: ((p + 100) n T - 200 t) // (200 T), held in 0..n-1;
    its input is 100 // T. Boxes are one tiling.
    """
    p = np.asarray(positions, dtype=np.int64)
    t = np.arange(tilings, dtype=np.int64).reshape((1, tilings) + (1,) * (p.ndim - 1))
    index = ((p[:, None] + RANGE) * (n * tilings) - _SPAN * t) // (_SPAN * tilings)
    index = np.clip(index, 0, n - 1)
    slots = np.arange(n, dtype=np.int64).reshape((1, 1, n) + (1,) * (p.ndim - 1))
    on = (index[:, :, None] == slots).astype(_I16) * _I16(ON // tilings)
    return on.reshape((p.shape[0] * tilings * n,) + p.shape[1:])


ARRAY_ENCODERS: dict[str, Callable[[Config, np.ndarray], np.ndarray]] = {
    "ramps": lambda config, positions: ramps(positions),
    "boxes": lambda config, positions: tiles(positions, 1, config.boxes),
    "tiles": lambda config, positions: tiles(positions, config.tilings, config.tiles),
}
"""The array form of each encoder of :data:`asn.core.encoders.ENCODER_FORMS`, by its name:
int cells (joints, ...) to int16 inputs (inputs, ...)."""

_IN_PLACE_ENCODERS = {"ramps": lambda config, k: Ramps(config.joints, k)}
"""The encoders with a faster form for a lane of k machines, in place (:class:`Ramps`)."""


def _position_inputs(config: Config, positions) -> np.ndarray:
    return ARRAY_ENCODERS[config.encoder](config, positions)


def position_coder(config: Config, k: int) -> Callable[[np.ndarray, np.ndarray], object]:
    """SENSE's position inputs for a lane of k machines: ``code(pos, out)`` writes
    the inputs of pos (joints, k) into out (position inputs, k)."""
    fast = _IN_PLACE_ENCODERS.get(config.encoder)
    if fast is not None:
        return fast(config, k)
    form = ARRAY_ENCODERS[config.encoder]

    def code(pos: np.ndarray, out: np.ndarray) -> None:
        out[...] = form(config, pos)

    return code


def encode(config: Config, positions, goals=None, velocities=None) -> np.ndarray:
    """SENSE's coding for many machines (:func:`asn.core.encoders.encode` over arrays).

    Int cells (joints, ...) -> int16 inputs (inputs, ...) in the order of
    :func:`asn.core.encoders.inputs_in_order`. `goals` and `velocities`
    broadcast against `positions` (a goal of shape (joints, 1) serves every
    machine).
    """
    return inputs_in_order(
        config, positions, goals, velocities, np.int64, _position_inputs, velocity_ramps
    )


# -- CELLNC (block 305) ------------------------------------------------------------


def cellnc(
    w: np.ndarray, x: np.ndarray, out: np.ndarray | None = None, terms: np.ndarray | None = None
) -> np.ndarray:
    """Each cell's S (block 305's CELLNC): the wrapped sum over inputs of `W X 100 */`.

    `w` (cells, inputs, k) and `x` (inputs, k) cells; S (cells, k) int16.
    """
    terms = star_slash(w, x[None], 100, out=terms)
    return np.asarray(np.sum(terms, axis=1, dtype=_I16, out=out))


# -- ACT (block 313), the obstacle, EVAL and REINF -----------------------------------


def act(
    config: Config,
    pos: np.ndarray,
    vel: np.ndarray,
    moves: np.ndarray,
    stepsize,
    activation: np.ndarray | None = None,
) -> None:
    """ACT in config's actuator mode, then the obstacle, in place (:mod:`asn.core.actuators`).

    `pos` and `vel` are (joints, k), int16 cells or float64; `moves` is
    Y / 1.00 (-1, 0, +1); `stepsize` a number or one per machine (k,);
    `activation` (S + GAUSS, in hundredths) is read only by "variable".
    Increment: p += u*s. Velocity: v = clamp(u*s, -L, L), p += v.
    Acceleration: v = clamp(v + u*s, -L, L), p += v. Variable: p +=
    clamp(`a s 100 */`, -M, M) (the float variant: a*s unrounded).
    """
    start = None if config.obstacle is None else pos.copy()
    mode = actuator_of(config)
    if pos.dtype.kind == "f":
        drive = float_drive(config, moves, activation, stepsize)
    else:
        drive = _cell_drive(config, moves, activation, stepsize, pos.dtype)
    mode.move(config, pos, vel, drive)
    if start is not None:
        block(config.obstacle, start, pos, vel)


def _cell_drive(config: Config, moves, activation, stepsize, kind) -> np.ndarray:
    """Each joint's drive in cells: `Y 1 YEXP 0 0 *E STEPSIZE *` (moves times STEPSIZE,
    wrapped), or by activation `a s SEXP 0 0 *E`, `a s 100 */`."""
    if actuator_of(config).by_activation:
        if activation is None:
            raise ValueError(f"the {config.actuator} actuator needs the activations S + noise")
        return star_slash(activation, stepsize, 100)
    if isinstance(stepsize, int) and stepsize == 1 and moves.dtype == kind:
        return moves
    return np.multiply(moves, stepsize, dtype=kind)


def block(obstacle, start: np.ndarray, pos: np.ndarray, vel: np.ndarray) -> None:
    """The obstacle (:func:`asn.core.actuators.block`), in place: (joints, k) int or float.

    Joint i goes to pos[i] unless the arm, with the joints before it moved
    (or stopped) and those after it still at `start`, would be inside the
    box (bounds included); a joint so stopped stays at start[i] with
    velocity 0.

    >>> pos, vel = np.array([[30], [4]]), np.array([[0], [0]])
    >>> block(((20, 30), (-40, 40)), np.array([[31], [5]]), pos, vel)
    >>> pos.ravel().tolist(), vel.ravel().tolist()
    ([31, 4], [0, 0])
    """
    if obstacle is None:
        return
    now = np.array(start, copy=True)
    for i in range(now.shape[0]):
        inside = np.ones(now.shape[1:], dtype=bool)
        for j, (lo, hi) in enumerate(obstacle):
            value = pos[j] if j == i else now[j]
            inside &= (lo <= value) & (value <= hi)
        now[i] = np.where(inside, now[i], pos[i])
        vel[i] = np.where(inside, 0, vel[i])
    pos[...] = now


def eval_payoff(
    pos: np.ndarray,
    goal: np.ndarray | None,
    out: np.ndarray | None = None,
    scratch: np.ndarray | None = None,
) -> np.ndarray:
    """EVAL: P = the sum over joints, in joint order, of the squared errors.

    Cells wrap at every `*` and `+` (int16); in the float variant the sum
    runs joint by joint as the scalar machine's does. `goal` None is the
    origin. Returns (k,) (``out`` if given).
    """
    error = np.empty_like(pos) if scratch is None else scratch
    if goal is None:
        np.multiply(pos, pos, out=error)
    else:
        np.subtract(pos, goal, out=error, casting="unsafe")
        np.multiply(error, error, out=error)
    if out is None:
        out = np.empty(pos.shape[1:], pos.dtype)
    if len(error) == 1:
        np.copyto(out, error[0])
        return out
    np.add(error[0], error[1], out=out)
    for row in error[2:]:
        np.add(out, row, out=out)
    return out


def reinf(pold: np.ndarray, p: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
    """REINF (block 306): R = POLD - P, wrapped in cells."""
    return np.subtract(pold, p, out=out)


# -- UPDATE-WS (block 306) ---------------------------------------------------------


class UpdateWS:
    """UPDATE-WS of a chunk's output cells: w_ji += ((x_i y_j 100 */) R *) C 10000 */.

    With Y = +-1.00 or 0, `x_i y_j 100 */` is x_i times sign(y_j), so the
    update of cell j is sign(y_j) times V_i = (x_i R *) C 10000 */, the
    same for all cells; except that the cell -32768 is its own negative, so
    where x_i R * is -32768 a negative Y adds V_i too. For a C shared by the
    chunk, `C 10000 */` runs in float32 where :func:`c_float_exact` says so.
    """

    def __init__(self, c: np.ndarray, w_shape: tuple[int, ...]):
        self.c = c
        self.one_c = one_c = uniform(c)
        self.c_float = one_c is not None and c_float_exact(one_c)
        if one_c is not None and self.c_float:
            g = math.gcd(one_c, 10000)
            self.c_num, self.c_den = one_c // g, 10000 // g
        x_shape = (w_shape[1], w_shape[2])
        self.u, self.v = np.empty(x_shape, _I16), np.empty(x_shape, _I16)
        self.u32, self.v32 = np.empty(x_shape, _I32), np.empty(x_shape, _I32)
        self.vf = np.empty(x_shape, _F32)
        self.delta = np.empty(w_shape, _I16)

    def __call__(self, w: np.ndarray, x: np.ndarray, sgn: np.ndarray, r: np.ndarray) -> None:
        """w (cells, inputs, k) += the update from x (inputs, k), sign(y) (cells, k), R (k,)."""
        if self.one_c == 0:
            return  # C 0: no change
        u, v = self.u, self.v
        np.multiply(x, r, out=u)  # `x R *`, wrapped
        if self.c_float:
            vf = self.vf  # `C 10000 */` in float32
            np.copyto(vf, u, casting="unsafe")
            if self.c_num != 1:
                np.multiply(vf, _F32(self.c_num), out=vf)
            np.divide(vf, _F32(self.c_den), out=vf)
            np.copyto(v, vf, casting="unsafe")  # toward zero
        else:
            star_slash(u, self.c, 10000, out=v, product=self.u32, scratch=self.v32)
        np.multiply(sgn[:, None, :], v, out=self.delta)
        np.add(w, self.delta, out=w)
        if r.min() <= -328 or r.max() >= 328:  # else |x R| < 32768: no wrap
            _self_negative(w, sgn, u, v)


def _self_negative(w: np.ndarray, sgn: np.ndarray, u: np.ndarray, v: np.ndarray) -> None:
    """Where `x R *` (u) is -32768 it is its own negative, so `Y *` leaves it
    for a cell with Y -1: add 2 V_i there."""
    hit = u == -32768
    if hit.any():
        fix = (sgn < 0)[:, None, :] & hit[None, :, :]
        w[fix] += (2 * np.broadcast_to(v, w.shape)[fix]).astype(_I16)


class LaneArrays:
    """The arrays a lane copies from its batch (machines last), declared for
    the type checker; each lane (:mod:`asn.batch.lane1982`,
    :mod:`asn.batch.general`) sets those its configuration uses."""

    pos: np.ndarray
    vel: np.ndarray
    goal: np.ndarray
    w: np.ndarray
    x: np.ndarray
    s: np.ndarray
    y: np.ndarray
    rnd: np.ndarray
    p: np.ndarray
    pold: np.ndarray
    r: np.ndarray
    c: np.ndarray
    std: np.ndarray
    stepsize: np.ndarray
    hw: np.ndarray
    hx: np.ndarray
    hs: np.ndarray
    hy: np.ndarray
    trace_e: np.ndarray
    trace_he: np.ndarray
    critic_v: np.ndarray
    critic_xbar: np.ndarray
    delay_queue: np.ndarray
    sgn: np.ndarray
    q: np.ndarray


# -- what STEPS records ----------------------------------------------------------------


def recording(
    record: Sequence[str], every: int, total: int, n: int, joints: int = 3, is_float: bool = False
):
    """The arrays STEPS fills every `every` steps (None without `every`): the
    positions (rows, n, joints), "distance2" in float64, the rest in cells
    (float64 with ``is_float``)."""
    if not every:
        return None
    if every < 0:
        raise ValueError("every must be positive")
    unknown = set(record) - set(RECORDABLE)
    if unknown:
        raise ValueError(f"cannot record {sorted(unknown)}; choose from {RECORDABLE}")
    rows = total // every
    kind = np.float64 if is_float else _I16
    shapes = {"position": (rows, n, joints)}
    return {
        name: np.zeros(shapes.get(name, (rows, n)), np.float64 if name == "distance2" else kind)
        for name in record
    }


def record_row(lane, out, row: int, lo: int, hi: int) -> None:
    """Row `row` of the recording, for a lane's machines lo..hi: its pos, p, r
    and the squared distance (exact in float64: cells square below 2**53)."""
    for name, array in out.items():
        if name == "position":
            array[row, lo:hi] = lane.pos.T
        elif name == "payoff":
            array[row, lo:hi] = lane.p
        elif name == "reinforcement":
            array[row, lo:hi] = lane.r
        else:
            error = lane.pos.astype(np.float64) - lane.goal
            array[row, lo:hi] = (error * error).sum(axis=0)
