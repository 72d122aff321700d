"""Tables over the 65,536 RND states and the 65,536 cells, built once.

Ports block 303's DIST (eight `100 CHOOSE`) and GAUSS (`DIST 400 - 122 100
*/ STD @ 100 */`) as tables by RND state, and block 313's SENSE ramps
(`p -100 75 */ 25 + CLAMP`, `p 100 75 */ 25 + CLAMP`) as tables by the
joint's cell: the one definition of each, which the fused scalar step
(:mod:`asn.core.fastpath`), the batch lanes (:mod:`asn.batch.arrays`) and
the fixed-point pole read. Each is read-only and cached per process.

>>> dist, after = dist_table()
>>> r = Random(45974); bool(r.dist() == dist[45974]), bool(r.state == after[45974])
(True, True)
"""

from __future__ import annotations

import functools

import numpy as np

from asn.cells.arrays import cell_array, ramp_pair, star_slash
from asn.cells.scalar import N_STATES, Random, cell

__all__ = [
    "DRAWS",
    "cell_gauss_table",
    "dist_table",
    "gauss_by_state",
    "gauss_table",
    "ramp_tables",
    "spread_packed",
    "spread_table",
]

_I16, _I32 = np.int16, np.int32

DRAWS = 8  # RANDOMs per DIST (block 303: `8 0 DO`)


def _frozen(*arrays: np.ndarray) -> None:
    for array in arrays:
        array.setflags(write=False)


@functools.cache
def dist_table() -> tuple[np.ndarray, np.ndarray]:
    """DIST (eight `100 CHOOSE`) from each RND state, and the state after it."""
    states = np.arange(N_STATES, dtype=np.int64)
    dist = np.zeros(N_STATES, dtype=np.int64)
    for _ in range(DRAWS):
        states = (states * Random.MULTIPLIER + Random.INCREMENT) & (N_STATES - 1)
        dist += (states * 100) >> 16  # `100 CHOOSE`
    _frozen(dist, states)
    return dist, states


@functools.lru_cache(maxsize=16)
def gauss_by_state(std: int | None) -> np.ndarray:
    """GAUSS with this STD (int16), by the RND state before it; std None: the spread.

    The spread is `DIST 400 - 122 100 */`, GAUSS that `STD @ 100 */`.

    >>> int(gauss_by_state(200)[45974]) == Random(45974).gauss(200)
    True
    """
    dist, _ = dist_table()
    value = star_slash(dist - 400, 122, 100)
    if std is not None:
        value = star_slash(value, cell(std), 100)
    _frozen(value)
    return value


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
    _, after_one = dist_table()
    one = gauss_by_state(None)
    states = np.arange(N_STATES, dtype=np.int64)
    spread = np.empty((3, N_STATES), dtype=_I16)
    for j in range(3):
        spread[j] = one[states]
        states = after_one[states]
    after = states.astype(np.uint16)
    _frozen(spread, after)
    return spread, after


def _packed(fields: np.ndarray, after: np.ndarray) -> np.ndarray:
    """Three int16 fields per state and the state after them, in an int64 each."""
    packed = np.empty((N_STATES, 4), dtype=_I16)
    packed[:, :3] = fields.T
    packed[:, 3] = after.view(_I16)
    table = packed.view(np.int64).reshape(N_STATES)
    _frozen(table)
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

    Entry s is (g << 16) | after: g = :func:`gauss_by_state` (with std None,
    the spread alone, for any STD) and after the state once its eight draws
    are made.

    >>> t = cell_gauss_table(200); r = Random(45974)
    >>> int(t[45974]) >> 16 == r.gauss(200), int(t[45974]) & 0xFFFF == r.state
    (True, True)
    """
    _, after = dist_table()
    value = gauss_by_state(std).astype(np.int64)
    table = ((value << 16) | after).astype(_I32)
    _frozen(table)
    return table


@functools.cache
def ramp_tables() -> tuple[np.ndarray, np.ndarray]:
    """SENSE's `p -100 75 */ 25 + CLAMP` and `p 100 75 */ 25 + CLAMP`, by p's cell.

    Entry u of each is the ramp of the joint at cell(u) (u = p & 0xFFFF).

    >>> minus, plus = ramp_tables()
    >>> int(minus[10]), int(plus[10]), int(minus[-110 & 0xFFFF]), int(plus[-110 & 0xFFFF])
    (12, 38, 100, 0)
    """
    p = cell_array(np.arange(N_STATES))  # entry u: the joint at cell(u)
    q = star_slash(p, 100, 75)
    pair = ramp_pair(q[None], 25, np.empty((2, N_STATES), _I16))
    _frozen(pair)
    return pair[0], pair[1]
