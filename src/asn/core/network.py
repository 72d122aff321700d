"""The Associative Search Network: weights, CALC-ACT and LEARN-NET.

Ports block 300 (NUM-CELLS, NUM-INPUTS, W X S Y YOLD, the exponents WEXP
XEXP SEXP YEXP CEXP PEXP), block 305 (CELLNC, CALC-ACT) and block 306
(REINF's use, UPDATE-WS). The network knows nothing of the plant: it sees
an input vector X and a reinforcement R, and produces an action vector Y.

All values are fixed-point cells in hundredths unless the exponents are
changed: weights[j][i] = w_ji, the weight from input i to cell j.

>>> from asn.cells import Random
>>> net = Network()
>>> net.x[:] = [12, 38, 12, 38, 12, 38]
>>> net.calc_act(Random(45974), std=200)
[-100, -100, -100]
>>> net.update_ws(r=57, c=100); net.w[0]
[-6, -21, -6, -21, -6, -21]
"""

from __future__ import annotations

from dataclasses import dataclass, fields

from asn.cells import Random, add, cell, star_e_by, ten_pow

NUM_CELLS = 3
NUM_INPUTS = 6


@dataclass
class Exponents:
    """Block 300's decimal exponents of the fixed-point variables."""

    wexp: int = -2
    xexp: int = -2
    sexp: int = -2
    yexp: int = -2
    cexp: int = -4
    pexp: int = 0

    def names(self) -> list[str]:
        return [f.name for f in fields(self)]


class Tracer:
    """Receives the DEBUG traces of blocks 302 and 305: TYPES and D1."""

    def types(self, a: int, b: int, ea: int, eb: int, er: int) -> None:
        """Called with the five `*E` operands, in the order pushed."""

    def d1(self, value: int) -> None:
        """Called with the value D1 shows."""


class Network:
    """NUM-CELLS threshold cells, each summing NUM-INPUTS weighted inputs."""

    def __init__(
        self, cells: int = NUM_CELLS, inputs: int = NUM_INPUTS, exps: Exponents | None = None
    ):
        if cells < 1 or inputs < 1:
            raise ValueError("a network needs at least one cell and one input")
        self.cells = cells
        self.inputs = inputs
        self.exps = exps if exps is not None else Exponents()
        self.zero()

    def zero(self) -> None:
        """ZERO-NET's share (block 316): W X S Y YOLD all zero."""
        self.w = [[0] * self.inputs for _ in range(self.cells)]
        self.x = [0] * self.inputs
        self.s = [0] * self.cells
        self.y = [0] * self.cells
        self.yold = [0] * self.cells
        self.a = [0] * self.cells  # S + GAUSS, before the threshold

    # -- block 305 -------------------------------------------------------
    def cellnc(self, j: int, rng: Random, std: int, trace: Tracer | None = None) -> None:
        """CELLNC ( j -- ): S_j as the sum of `W X *E`, then Y_j = sign(S_j+noise)."""
        e = self.exps
        times = star_e_by(e.wexp, e.xexp, e.sexp)
        self.s[j] = 0  # `0 @NC !S`
        total = 0
        for wji, xi in zip(self.w[j], self.x, strict=False):
            if trace:
                trace.types(wji, xi, e.wexp, e.xexp, e.sexp)
            term = times(wji, xi)
            if trace:
                trace.d1(term)
            total = add(total, term)
        if trace:
            trace.d1(total)
        self.s[j] = total
        total = add(total, rng.gauss(std))
        self.a[j] = total
        if trace:
            trace.d1(total)
        self.y[j] = _threshold(total, e.yexp)

    def calc_act(self, rng: Random, std: int, trace: Tracer | None = None) -> list[int]:
        """CALC-ACT: every cell in order j = 0, 1, 2 (eight RANDOMs each)."""
        for j in range(self.cells):
            self.cellnc(j, rng, std, trace)
        return self.y

    # -- block 306 -------------------------------------------------------
    def update_ws(self, r: int, c: int, trace: Tracer | None = None) -> None:
        """UPDATE-WS: w_ji += ((x_i*y_j) * R) * C, each step by `*E`."""
        e = self.exps
        steps = (
            (star_e_by(e.xexp, e.yexp, e.wexp), e.xexp, e.yexp),
            (star_e_by(e.wexp, e.pexp, e.wexp), e.wexp, e.pexp),
            (star_e_by(e.wexp, e.cexp, e.wexp), e.wexp, e.cexp),
        )
        if trace:
            self._update_ws_traced(r, c, steps, trace)
            return
        (xy, _, _), (times_r, _, _), (times_c, _, _) = steps
        for wj, yj in zip(self.w, self.y, strict=False):
            for i, xi in enumerate(self.x):
                wj[i] = cell(wj[i] + times_c(times_r(xy(xi, yj), r), c))

    def _update_ws_traced(self, r, c, steps, trace: Tracer) -> None:
        """UPDATE-WS under DEBUG: TYPES before and D1 after every `*E`."""
        wexp = self.exps.wexp
        for wj, yj in zip(self.w, self.y, strict=False):
            for i, xi in enumerate(self.x):
                value, operand = xi, yj
                for (times, ea, eb), operand in zip(steps, (yj, r, c), strict=False):
                    trace.types(value, operand, ea, eb, wexp)
                    value = times(value, operand)
                    trace.d1(value)
                wj[i] = add(wj[i], value)
                trace.d1(wj[i])


class FloatNetwork:
    """The network of ``arithmetic="float"``: the same algorithm in float64.

    See :mod:`asn.core.config`'s "The float variant": S_j = sum w_ji x_i,
    y_j = sign(S_j + g) as 1.0, 0.0 or -1.0, w_ji += x_i y_j r c with
    c = C / 10**4. The noise g takes the same DIST from the same RND as
    GAUSS and forms (DIST - 400) * 1.22 * STD / 10**4 without GAUSS's two
    truncations: the same draws, mean and deviation. The exponents are not
    read (the float variant has none); lists of Python floats, so a
    snapshot is a copy of lists as with :class:`Network`.
    """

    def __init__(
        self, cells: int = NUM_CELLS, inputs: int = NUM_INPUTS, exps: Exponents | None = None
    ):
        if cells < 1 or inputs < 1:
            raise ValueError("a network needs at least one cell and one input")
        self.cells = cells
        self.inputs = inputs
        self.exps = exps if exps is not None else Exponents()
        self.zero()

    def zero(self) -> None:
        """ZERO-NET's share: W X S Y YOLD all 0.0."""
        self.w = [[0.0] * self.inputs for _ in range(self.cells)]
        self.x = [0.0] * self.inputs
        self.s = [0.0] * self.cells
        self.y = [0.0] * self.cells
        self.yold = [0.0] * self.cells
        self.a = [0.0] * self.cells

    def cellnc(self, j: int, rng: Random, std: int, trace: Tracer | None = None) -> None:
        """CELLNC in float64: S_j, then y_j = sign(S_j + noise)."""
        total = sum(wji * xi for wji, xi in zip(self.w[j], self.x, strict=False))
        self.s[j] = total
        self.a[j] = total + float_gauss(rng, std)
        self.y[j] = float((self.a[j] > 0) - (self.a[j] < 0))

    def calc_act(self, rng: Random, std: int, trace: Tracer | None = None) -> list[float]:
        """CALC-ACT: every cell in order, eight RANDOMs each."""
        for j in range(self.cells):
            self.cellnc(j, rng, std)
        return self.y

    def update_ws(self, r: float, c: int, trace: Tracer | None = None) -> None:
        """UPDATE-WS in float64: w_ji += x_i * y_j * r * (C / 10**4)."""
        rate = c / 10**4
        for wj, yj in zip(self.w, self.y, strict=False):
            for i, xi in enumerate(self.x):
                wj[i] += xi * yj * r * rate


def float_gauss(rng: Random, std: int) -> float:
    """GAUSS's draws untruncated: (DIST - 400) * 1.22 * STD / 10**4, in S's units.

    >>> round(float_gauss(Random(45974), 200), 4)
    -1.8788
    """
    return (rng.dist() - 400) * 1.22 * std / 10**4


def _threshold(total: int, yexp: int) -> int:
    """Block 305's output: +1, 0 or -1 in Y's fixed point (`YEXP @ ABS 10^`)."""
    one = ten_pow(cell(abs(yexp)))
    if total > 0:
        return one
    if total == 0:
        return 0
    return cell(-one)
