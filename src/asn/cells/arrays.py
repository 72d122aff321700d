"""The 16-bit cell rules over numpy arrays: wrap, `*/`, `*E`, CLAMP.

The array forms of :mod:`asn.cells.scalar`'s block 302 (`*/`, `*E`) and
block 313's CLAMP, with SENSE's pair of clamped ramps (block 313) that
every ramp table is built from. Cells are int16 arrays, whose ``+ - *``
wrap modulo 2**16 as FORTH's do. A function that takes ``out`` (or
scratch arrays) works in place, so that a lane's hot loop allocates
nothing; each keeps the scalar word's order.

>>> star_slash(np.array([-684, 684, -7]), 100, 10000).tolist()
[-6, 6, 0]
"""

from __future__ import annotations

import numpy as np

from asn.cells.scalar import scaling

__all__ = [
    "CLAMP_MOST",
    "cell_array",
    "cells",
    "clamp",
    "ramp_pair",
    "star_e",
    "star_slash",
    "wrap",
]

_I16 = np.int16

CLAMP_MOST = 100  # CLAMP's upper bound (block 313: `DUP 100 > IF DROP 100`)


def cell_array(values) -> np.ndarray:
    """:func:`asn.cells.scalar.cell` over an array: signed 16-bit values, as int64.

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
    """Block 302's `*E` over arrays, exponents fixed (:func:`asn.cells.scalar.star_e`).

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


_LEAST, _MOST = _I16(0), _I16(CLAMP_MOST)  # CLAMP's bounds, as cells


def clamp(values: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
    """Block 313's CLAMP over an int16 array: into 0..100."""
    return np.clip(values, _LEAST, _MOST, out=out)


def ramp_pair(q: np.ndarray, offset: int, out: np.ndarray) -> np.ndarray:
    """`offset - q` and `offset + q`, interleaved row by row into `out`, CLAMPed.

    SENSE's two ramps of a joint (block 313) from q = `p 100 75 */`, since
    `p -100 75 */` is its negation (`*/` rounds toward zero).

    >>> q = np.array([[13], [-100]], np.int16)
    >>> ramp_pair(q, 25, np.empty((4, 1), np.int16)).ravel().tolist()
    [12, 38, 100, 0]
    """
    np.subtract(offset, q, out=out[0::2])
    np.add(q, offset, out=out[1::2])
    return clamp(out, out=out)
