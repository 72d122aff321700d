"""BSA83's ASE and ACE in the project's fixed point: 16-bit cells with decimal exponents.

Ports no FORTH block of its own: it is :mod:`asn.pole.ase`'s ASE and
:mod:`asn.pole.ace`'s ACE (Barto, Sutton and Anderson 1983) written the way
the 1982 listing writes its network (blocks 300, 302, 305 and 306): every
quantity a signed 16-bit cell carrying a decimal exponent, as block 300's
WEXP, XEXP, SEXP; every product by `*E` (block 302,
:func:`asn.cells.scalar.star_e`: a 32-bit product, scaled by `*/` toward
zero); every sum wrapped as FORTH's `+`; the noise the listing's GAUSS
(block 303) from its own 16-bit RND.

The exponents, chosen for the ranges the float learners reach on the pole
(the float weights reach about 1,600, the predictions about -0.8, the
traces at most 1) and fixed here, not tuned on the results:

=====  ====  =======================================================
cell   exp   holds
=====  ====  =======================================================
W      -1    ASE weights, in 0.1 (-3276.8..3276.7)
E      -3    ASE eligibility traces, in 0.001
V      -4    ACE weights, so the predictions p = v . x, in 0.0001
XB     -3    ACE input traces, in 0.001
R      -4    reinforcement r and the ACE's r_hat, in 0.0001
X      -2    inputs, 1.00 = 100 (XEXP, as the listing's)
G      -4    GAUSS's noise, STD 100 (GAUSS's spread itself): sigma 0.01
=====  ====  =======================================================

Constants: ALPHA 1000 (exponent 0); DELTA 90, BETA 50, GAMMA 95, LAM 80
(exponent -2: 0.90, 0.50, 0.95, 0.80). The steps, in :mod:`asn.pole.ase`'s and
:mod:`asn.pole.ace`'s order::

    ASE  y     = +1 if 10 sum(W X) + G >= 0 else -1     (exponent -4, in 32 bits)
         E     = E + `100-DELTA  y X  *E`               (0.1 y x)
         AR    = `ALPHA R *E` to -1; W = W + `AR E *E`  (alpha r e)
         E     = `E DELTA *E`, or 0 after a failure
    ACE  XB    = XB + `100-LAM X *E`                    (0.2 x)
         p0    = sum `V X *E`; p = 0 after a failure, else sum `V X' *E`
         R^    = R + `GAMMA p *E` - p0
         BR    = `BETA R^ *E`; V = V + `BR XB *E`
         XB    = `XB LAM *E`, or 0 after a failure

The noise is in 0.0001 so that it is not truncated away: GAUSS with STD 1
in the listing's 0.01 would be `spread 1 100 */`, 0 for three draws in
four, and an ASE whose weight is 0 would then push right three times in
four. The one departure from 16 bits: the ASE's activation is summed in a
double cell (32 bits, as FORTH-79's `M*` and `D+` would), because W in
0.1 is W * 1000 in the noise's 0.0001, beyond a cell. On the pole's
one-hot inputs it is the sign of W, GAUSS's where W = 0 (|GAUSS| < 500).
Everything else wraps: a weight driven past 3276.7 turns negative, as the
listing's would.

:class:`FixedASE` and :class:`FixedCritic` take any input vector of cells
(plain ints); :class:`FixedASEBatch` and :class:`FixedCriticBatch` are N
of them on one-hot inputs given as box numbers (int16 arrays), equal lane
by lane. :func:`gauss_block` draws GAUSS values a block at a time from a
:class:`asn.cells.scalar.Random`, as ``Random.gauss(STD)`` would one by one.
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import cache

import numpy as np

from asn.cells import Random, add, arrays, star_e, sub
from asn.cells.tables import cell_gauss_table

WEXP, EEXP, VEXP, XBEXP, REXP, XEXP, GEXP = -1, -3, -4, -3, -4, -2, -4
KEXP = -2  # DELTA, BETA, GAMMA, LAM
ALPHA = 1000  # exponent 0
DELTA = 90
BETA = 50
GAMMA = 95
LAM = 80
STD = 100  # GAUSS's STD: `spread 100 100 */`, in 0.0001: sigma 0.01
ONE = 10**-XEXP  # 1.00 in X's exponent
FAILURE = -(10**-REXP)  # r = -1 in R's exponent
TO_NOISE = 10 ** (WEXP + XEXP - GEXP)  # W X (exponent -3) in the noise's -4

__all__ = [
    "FixedASE",
    "FixedCritic",
    "FixedASEBatch",
    "FixedCriticBatch",
    "gauss_block",
]


@cache
def _gauss_list() -> list[int]:
    return cell_gauss_table(STD).tolist()


def gauss_block(rng: Random, count: int) -> np.ndarray:
    """`count` GAUSS values (STD 1) from `rng`, advancing it: int16 (count,)."""
    table, state = _gauss_list(), rng.state
    out = []
    for _ in range(count):
        entry = table[state]
        out.append(entry >> 16)
        state = entry & 0xFFFF
    rng.state = state
    return np.array(out, dtype=np.int16)


# == one element, any inputs (plain int cells) =================================


class FixedASE:
    """One ASE over `n` inputs in cells: weights `w` (0.1) and traces `e` (0.001)."""

    def __init__(self, n: int):
        if n < 1:
            raise ValueError(f"an ASE needs at least one input, not {n}")
        self.w = [0] * n
        self.e = [0] * n

    def act(self, x: Sequence[int], noise: int) -> int:
        """y = +1 if 10 sum(W X) + GAUSS >= 0 (32 bits), else -1; the traces take y x in."""
        s = TO_NOISE * sum(w * xi for w, xi in zip(self.w, x, strict=True)) + noise
        y = 1 if s >= 0 else -1
        step = sub(ONE, DELTA)
        for i, xi in enumerate(x):
            self.e[i] = add(self.e[i], star_e(step, y * xi, KEXP, XEXP, EEXP))
        return y

    def learn(self, r: int, terminal: bool) -> None:
        """W += `ALPHA R *E` E; the traces decay by DELTA (or start again after a failure)."""
        ar = star_e(ALPHA, r, 0, REXP, WEXP)
        for i, e in enumerate(self.e):
            self.w[i] = add(self.w[i], star_e(ar, e, WEXP, EEXP, WEXP))
            self.e[i] = 0 if terminal else star_e(e, DELTA, EEXP, KEXP, EEXP)


class FixedCritic:
    """One ACE over `n` inputs in cells: weights `v` (0.0001) and input traces `xbar` (0.001)."""

    def __init__(self, n: int):
        if n < 1:
            raise ValueError(f"a critic needs at least one input, not {n}")
        self.v = [0] * n
        self.xbar = [0] * n

    def predict(self, x: Sequence[int]) -> int:
        """p = the wrapped sum of `V X *E` (0.0001)."""
        p = 0
        for v, xi in zip(self.v, x, strict=True):
            p = add(p, star_e(v, xi, VEXP, XEXP, VEXP))
        return p

    def step(self, x: Sequence[int], r: int, x_next: Sequence[int], terminal: bool) -> int:
        """Learn from one transition x -> x_next with reinforcement r (0.0001); return r_hat."""
        step = sub(ONE, LAM)
        for i, xi in enumerate(x):
            self.xbar[i] = add(self.xbar[i], star_e(step, xi, KEXP, XEXP, XBEXP))
        old_p = self.predict(x)
        p = 0 if terminal else self.predict(x_next)
        r_hat = sub(add(r, star_e(GAMMA, p, KEXP, VEXP, VEXP)), old_p)
        br = star_e(BETA, r_hat, KEXP, REXP, VEXP)
        for i, xb in enumerate(self.xbar):
            self.v[i] = add(self.v[i], star_e(br, xb, VEXP, XBEXP, VEXP))
            self.xbar[i] = 0 if terminal else star_e(xb, LAM, XBEXP, KEXP, XBEXP)
        return r_hat


# == N elements on one-hot inputs (int16 arrays) ==================================


def _cells(values) -> np.ndarray:
    return arrays.wrap(values)


class FixedASEBatch:
    """N :class:`FixedASE` over `n` one-hot inputs (box numbers): w and e int16 (N, n)."""

    def __init__(self, lanes: int, n: int):
        self.w = np.zeros((lanes, n), np.int16)
        self.e = np.zeros((lanes, n), np.int16)
        self._lanes = np.arange(lanes)

    def act(self, boxes: np.ndarray, noise: np.ndarray) -> np.ndarray:
        """:meth:`FixedASE.act` for every lane (X = 1.00 at the box): actions (N,) of +1/-1."""
        lanes = self._lanes
        s = self.w[lanes, boxes].astype(np.int32) * (TO_NOISE * ONE) + noise.astype(np.int32)
        y = np.where(s >= 0, 1, -1)
        step = arrays.star_e(sub(ONE, DELTA), y * ONE, KEXP, XEXP, EEXP)
        self.e[lanes, boxes] = _cells(self.e[lanes, boxes] + step)
        return y

    def learn(self, r: np.ndarray, terminal: np.ndarray) -> None:
        """:meth:`FixedASE.learn` for every lane; r (N,) cells in 0.0001."""
        ar = arrays.star_e(ALPHA, r, 0, REXP, WEXP)[:, None]
        self.w[...] = _cells(self.w + arrays.star_e(ar, self.e, WEXP, EEXP, WEXP))
        decayed = arrays.star_e(self.e, DELTA, EEXP, KEXP, EEXP)
        self.e[...] = np.where(terminal[:, None], 0, decayed)


class FixedCriticBatch:
    """N :class:`FixedCritic` over `n` one-hot inputs (box numbers): v and xbar int16 (N, n)."""

    def __init__(self, lanes: int, n: int):
        self.v = np.zeros((lanes, n), np.int16)
        self.xbar = np.zeros((lanes, n), np.int16)
        self._lanes = np.arange(lanes)

    def step(
        self, boxes: np.ndarray, r: np.ndarray, next_boxes: np.ndarray, terminal: np.ndarray
    ) -> np.ndarray:
        """:meth:`FixedCritic.step` for every lane; r and the r_hat returned (N,) in 0.0001."""
        lanes = self._lanes
        step = arrays.star_e(sub(ONE, LAM), ONE, KEXP, XEXP, XBEXP)
        self.xbar[lanes, boxes] = _cells(self.xbar[lanes, boxes] + step)
        old_p = arrays.star_e(self.v[lanes, boxes], ONE, VEXP, XEXP, VEXP)
        ahead = self.v[lanes, np.where(terminal, 0, next_boxes)]
        p = np.where(terminal, 0, arrays.star_e(ahead, ONE, VEXP, XEXP, VEXP))
        r_hat = _cells(r + arrays.star_e(GAMMA, p, KEXP, VEXP, VEXP) - old_p)
        br = arrays.star_e(BETA, r_hat, KEXP, REXP, VEXP)[:, None]
        self.v[...] = _cells(self.v + arrays.star_e(br, self.xbar, VEXP, XBEXP, VEXP))
        decayed = arrays.star_e(self.xbar, LAM, XBEXP, KEXP, XBEXP)
        self.xbar[...] = np.where(terminal[:, None], 0, decayed)
        return r_hat
