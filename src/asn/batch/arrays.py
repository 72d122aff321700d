"""The listing's words over arrays of machines, each written once.

Ports, over numpy arrays whose last axis runs over the machines (joints,
cells or inputs on the first): block 303's GAUSS drawn for a chunk from
the tables of :mod:`asn.cells.tables`; block 313's SENSE (with CLAMP, and
the boxes, tiles and velocity ramps of :mod:`asn.core.encoders`), ACT (the four actuators of
:mod:`asn.core.actuators`, then the obstacle) and EVAL; block 306's REINF
and UPDATE-WS; and what STEPS records. The 1982 lane
(:mod:`asn.batch.lane1982`), the general lanes (:mod:`asn.batch.general`,
:mod:`asn.batch.evaluation`), :class:`asn.gym.ManipulatorVectorEnv` and the
fixed-point pole (:mod:`asn.pole.fixed`) call these; none repeats them.
(Named ``arrays``: :mod:`asn.words` is the listing's vocabulary on FORTH.)

The cell rules (wrap, `*/`, `*E`, CLAMP) are :mod:`asn.cells.arrays`'s and
the RND tables :mod:`asn.cells.tables`'s, re-exported here under their old
names. Cells are int16 arrays, whose ``+ - *`` wrap modulo 2**16 as FORTH's do.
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

from asn.cells.arrays import cell_array, cells, clamp, ramp_pair, star_e, star_slash, wrap
from asn.cells.tables import (
    DRAWS,
    cell_gauss_table,
    dist_table,
    gauss_table,
    spread_packed,
    spread_table,
)
from asn.core.actuators import actuator_of, float_drive
from asn.core.config import Config
from asn.core.encoders import (
    ENCODER_FORMS,
    ON,
    inputs_in_order,
)
from asn.core.encoders import ramps_array as ramps
from asn.core.encoders import tiles_array as tiles
from asn.core.encoders import velocity_ramps_array as velocity_ramps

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

RECORDABLE = ("position", "payoff", "reinforcement", "distance2")


# -- shapes ---------------------------------------------------------------------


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


# -- GAUSS for a chunk (block 303) -------------------------------------------------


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
        return ramp_pair(q, 25, out)


ARRAY_ENCODERS: dict[str, Callable[[Config, np.ndarray], np.ndarray]] = {
    name: form.array for name, form in ENCODER_FORMS.items()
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
    and the squared distance (exact in float64 for cells, which square below
    2**53; for float positions summed joint by joint, left to right, at any
    number of machines: numpy's sum over one machine's joints would pair them)."""
    for name, array in out.items():
        if name == "position":
            array[row, lo:hi] = lane.pos.T
        elif name == "payoff":
            array[row, lo:hi] = lane.p
        elif name == "reinforcement":
            array[row, lo:hi] = lane.r
        else:
            error = lane.pos.astype(np.float64) - lane.goal
            square = error * error
            total = square[0].copy()
            for joint in square[1:]:
                total += joint
            array[row, lo:hi] = total
