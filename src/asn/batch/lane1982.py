"""The 1982 lane: STEPS' loop body of the listing's configuration for a chunk of machines.

Ports STEPS' loop body (block 317) for the 1982 program: SENSE (block
313), CALC-ACT and CELLNC (block 305) with GAUSS (block 303), ACT and EVAL
(block 313), REINF, UPDATE-WS and LEARN-NET (block 306) and TRACES (block
308), each a call of its array word in :mod:`asn.batch.arrays`. It is the
census's fast path: :class:`asn.batch.Batch` runs it for every
configuration whose :attr:`~asn.core.config.Config.is_1982` holds, and the
general lanes (:mod:`asn.batch.general`) for every other.

After any sequence of the same calls, every machine of a Batch holds
exactly what a scalar :class:`~asn.core.machine.Machine` run alone holds:
position, weights, X, S, Y, RND, P, POLD and R, all 16-bit cells.

>>> from asn.batch import Batch
>>> b = Batch([45974, 0], start=(10, 10, 10))
>>> b.init(); b.steps(10)
>>> b.engine.__name__, b.position.tolist(), b.payoff.tolist(), b.reinforcement.tolist()
('Lane1982', [[8, 14, 6], [10, 6, 12]], [296, 280], [-21, 59])

Where the package was built with a C compiler, :meth:`Lane1982.run`
hands the chunk to the compiled step (:mod:`asn.cells.compiled`: the same
words fused into one C loop, k steps a call, held equal to these words by
tests); ``ASN_ENGINE=numpy`` keeps it here, and :func:`asn.batch.step_engine`
says which runs. The numpy words below are the reference.

How the numpy words keep the arithmetic exact (the scalar code is the definition):

- Cells are int16 arrays, whose ``+ - *`` wrap modulo 2**16 as FORTH's do.
- ``*/`` is :func:`asn.batch.arrays.star_slash` (a product in int32 or
  int64, divided toward zero); or, in the hot words, float32 where that is
  exact for every operand: SENSE's `p 100 75 */`, CELLNC's `W X 100 */`
  and, for a C shared by a chunk, UPDATE-WS's `C 10000 */`.
  :func:`~asn.batch.arrays.exactness` and
  :func:`~asn.batch.arrays.c_float_exact` check each against `*/` over all
  65,536 cells, on first use in a process; a shortcut whose check fails is
  not used (the integer path is).
- The 24 RANDOMs of one CALC-ACT are read from tables over the 65,536 RND
  states (:class:`asn.batch.arrays.Gauss`).
- Only the listing's default exponents (WEXP XEXP SEXP YEXP -2, CEXP -4,
  PEXP 0) and the 3x6 network: with them every `*E` of CELLNC and
  UPDATE-WS is one `*/` or one `*`.

Machines are stepped in chunks of :data:`CHUNK` that stay in cache; a
chunk runs all the steps of a call before the next chunk starts, which is
the same arithmetic since the machines share nothing. A chunk's working
set is about 430 bytes a machine: 4,096 machines (1.8 MB) fit a 2 MB L2,
16,384 (7 MB) do not (benchmarks/bench_batch.py --chunks times the sizes).
"""

from __future__ import annotations

import functools

import numpy as np

from asn.batch import arrays
from asn.cells import compiled
from asn.core.network import NUM_CELLS, NUM_INPUTS

__all__ = ["CHUNK", "Lane1982"]

CHUNK = 4096  # machines per chunk: its working set stays in L2
_I16, _F32 = np.int16, np.float32
_COPIED = ("pos", "goal", "w", "x", "s", "rnd", "p", "pold", "r", "c", "std", "stepsize")
_STORED = ("pos", "w", "x", "s", "rnd", "p", "pold", "r")


class Lane1982(arrays.LaneArrays):
    """Up to CHUNK machines of a 1982 batch, contiguous, with the scratch of a step.

    ``Lane1982(batch, lo, hi)`` copies machines lo..hi of the batch in;
    :meth:`run` steps them, :meth:`store` copies them back. Its methods are
    STEPS' loop body, each the array word of the same name; their scratch
    (the GAUSS tables, the float32 arrays) is made on first use, so a
    compiled chunk never makes it.
    """

    def __init__(self, b, lo: int, hi: int):
        self.k = hi - lo
        for name in _COPIED:
            setattr(self, name, getattr(b, "_" + name)[..., lo:hi].copy())
        self.config = b.config
        self.sgn = np.floor_divide(b.array("y")[:, lo:hi], arrays.ON).astype(_I16)  # Y / 1.00
        self.compiled = compiled.engine() != "numpy"
        self.q = np.empty((NUM_CELLS, self.k), _I16)
        self.vel = np.zeros((3, self.k), _I16)  # the 1982 arm is always at rest

    # -- the numpy words' scratch, made on first use ---------------------------
    @functools.cached_property
    def e(self) -> np.ndarray:
        return np.empty((3, self.k), _I16)

    @functools.cached_property
    def wf(self) -> np.ndarray:
        return np.empty((NUM_CELLS, NUM_INPUTS, self.k), _F32)

    @functools.cached_property
    def terms(self) -> np.ndarray:
        return np.empty((NUM_CELLS, NUM_INPUTS, self.k), _I16)

    @functools.cached_property
    def xf(self) -> np.ndarray:
        return np.empty((NUM_INPUTS, self.k), _F32)

    @functools.cached_property
    def gaussian(self) -> arrays.Gauss:
        return arrays.Gauss(self.std)

    @functools.cached_property
    def ramps(self) -> arrays.Ramps:
        return arrays.Ramps(3, self.k)

    @functools.cached_property
    def update(self) -> arrays.UpdateWS:
        return arrays.UpdateWS(self.c, self.w.shape)

    @functools.cached_property
    def step(self):
        one_step = arrays.uniform(self.stepsize)
        return self.stepsize if one_step is None else one_step

    @functools.cached_property
    def goal_or_none(self) -> np.ndarray | None:
        return self.goal if self.goal.any() else None

    @functools.cached_property
    def cellnc_float(self) -> bool:
        return arrays.exactness()["cellnc"]

    def store(self, b, lo: int, hi: int) -> None:
        for name in _STORED:
            np.copyto(getattr(b, "_" + name)[..., lo:hi], getattr(self, name))
        np.multiply(self.sgn, arrays.ON, out=b.array("y")[:, lo:hi])

    # -- STEPS' loop body (block 317) ----------------------------------------
    def run(self, n: int, every: int, out, lo: int, hi: int) -> None:
        """n passes of STEPS' body; NSTEPS+1 is counted by Batch.steps, and
        SHOW-STATE has nothing to show. Compiled where :mod:`asn.cells.compiled`
        is built (and ``ASN_ENGINE`` is not ``numpy``), else :meth:`run_numpy`."""
        if self.compiled:
            compiled.step(self, n, every, out, lo)
        else:
            self.run_numpy(n, every, out, lo, hi)

    def run_numpy(self, n: int, every: int, out, lo: int, hi: int) -> None:
        """:meth:`run` in numpy, word by word: the reference the compiled step is held to."""
        for t in range(1, n + 1):
            self.sense()
            self.calc_act()
            self.act()
            self.eval()
            self.learn_net()
            self.traces()
            if every and t % every == 0:
                arrays.record_row(self, out, t // every - 1, lo, hi)

    def sense(self) -> None:
        """SENSE (block 313): the two ramps of each joint into X."""
        self.ramps(self.pos, self.x)

    def act(self) -> None:
        """ACT (block 313): joint += (Y 1 100 */) * STEPSIZE."""
        arrays.act(self.config, self.pos, self.vel, self.sgn, self.step)

    def eval(self) -> None:
        """EVAL (block 313): P = the sum of the squared errors, all wrapped."""
        arrays.eval_payoff(self.pos, self.goal_or_none, self.p, self.e)

    def learn_net(self) -> None:
        """LEARN-NET (block 306): REINF, then UPDATE-WS."""
        arrays.reinf(self.pold, self.p, self.r)
        self.update(self.w, self.x, self.sgn, self.r)

    def traces(self) -> None:
        """TRACES (block 308): POLD = P."""
        np.copyto(self.pold, self.p)

    def calc_act(self) -> None:
        """CALC-ACT (block 305): each cell's S and its Y = sign(S + GAUSS).

        `W X 100 */` is W times X times :data:`~asn.batch.arrays.X_SCALE` in
        float32, truncated by the cast to int16 (exact for every W and X:
        see :func:`~asn.batch.arrays.exactness`), or `*/`; the six terms
        add as cells in int16.
        """
        if self.cellnc_float:
            xf, wf = self.xf, self.wf
            np.copyto(xf, self.x, casting="unsafe")
            np.multiply(xf, arrays.X_SCALE, out=xf)  # X/100, a hair above
            np.copyto(wf, self.w, casting="unsafe")
            np.multiply(wf, xf, out=wf)
            np.copyto(self.terms, wf, casting="unsafe")  # toward zero
            np.sum(self.terms, axis=1, dtype=_I16, out=self.s)  # S_j, wrapped
        else:
            arrays.cellnc(self.w, self.x, out=self.s, terms=self.terms)
        np.add(self.s, self.gaussian.draw(self.rnd, NUM_CELLS), out=self.q)  # `GAUSS +`
        np.sign(self.q, out=self.sgn)
