"""The general lanes: STEPS' loop body for every configuration but 1982's.

Ports STEPS' loop body (block 317) over a chunk of a
:class:`~asn.batch.batch.Batch`'s machines: SENSE's coding (block 313;
ramps, boxes, tiles, goal and velocity inputs), CALC-ACT and CELLNC (block
305) with GAUSS (block 303), ACT (block 313) in the four actuator modes
and the obstacle, EVAL, REINF, UPDATE-WS and LEARN-NET (block 306), each
a call of its array word in :mod:`asn.batch.arrays`. :func:`asn.batch.batch.engine`
picks the lane: the 1982 lane (:mod:`asn.batch.lane1982`) for the listing's
configuration, one of these for every other.

Where the package was built with a C compiler, every lane hands a chunk
whose configuration :func:`asn.batch.compiled.covers` accepts (the ramps,
boxes, tiles and the box table, goal inputs, the four actuators, the
evaluation every step, every K or at the goal, the obstacle, the hidden
layer, the traces and both critics) to the compiled step
(:mod:`asn.batch.compiled`: the same words fused into one C
loop, k steps a call, held equal to these by tests); every other
configuration, and ``ASN_ENGINE=numpy``, runs the numpy words below (each
lane's ``run_numpy``), which stay the reference;
:func:`asn.batch.general_engine` says which runs.

Fixed arithmetic (the default) is exact: cells are int16 arrays, whose
``+ - *`` wrap as FORTH's do, and the float32 shortcuts of
:mod:`asn.batch.arrays` are used where
:func:`~asn.batch.arrays.exactness` has checked them (SENSE's ramps and
CELLNC's `W X 100 */`; `C 10000 */` for a C shared by a chunk). GAUSS
comes from tables over the 65,536 RND states (:class:`asn.batch.arrays.Gauss`).
The goal's inputs are encoded once per call of :meth:`Batch.steps`, since
the goal stays put during it.

``arithmetic="float"`` follows :mod:`asn.core.config`'s "The float variant":
positions, velocities, X, S, W, P, POLD and R in float64; the noise
g = (DIST - 400) * 1.22 * STD / 10**4 from the same DIST draws of the same
RND (so RND moves as in fixed arithmetic), or with ``noise="independent"``
each run's own stream (:mod:`asn.cells.noise`); sums over inputs in index order.

Another ``evaluation``, ``trace`` or the ``critic`` (:mod:`asn.core.evaluation`)
run in :mod:`asn.batch.evaluation`, on the batch's arrays ``trace_e`` (cells,
inputs, N), ``critic_v`` and ``critic_xbar`` (inputs, N) and ``delay_queue``
(delay, N, oldest first), each of length 0 on its first axis when unused.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from asn.batch import arrays
from asn.batch import compiled as batch_compiled
from asn.batch import evaluation as batch_evaluation
from asn.cells import cell
from asn.cells import noise as noise_source
from asn.core import encoders
from asn.core.evaluation import reads

if TYPE_CHECKING:  # the lanes step a Batch's machines; the Batch picks its lane
    from asn.batch.batch import Batch

__all__ = ["FixedLane", "FloatLane", "HiddenLane", "FloatHiddenLane"]

_I16, _I32, _F32, _F64 = np.int16, np.int32, np.float32, np.float64


def __getattr__(name: str):
    """The batch's old home: `Batch` (once also `GeneralBatch`) is asn.batch.Batch."""
    if name in ("Batch", "GeneralBatch", "engine"):
        new = "engine" if name == "engine" else "Batch"
        raise ImportError(
            f"asn.batch.general.{name} has moved: use asn.batch.{new} (module asn.batch.batch)"
        )
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


# -- fixed arithmetic: one chunk of machines -----------------------------------------


class FixedLane(arrays.LaneArrays):
    """Up to CHUNK machines of a fixed-arithmetic batch, contiguous, with scratch."""

    compiled = False  # stepped by asn.batch.compiled
    prepared = False  # the numpy words' scratch made (a HiddenLane makes its own)

    def __init__(self, b: Batch, lo: int, hi: int):
        self.config = b.config
        _take(self, b, (*_LANE_ARRAYS, *_LEARNED), lo, hi)
        self.float, self.head, self.start = False, 0, b.nsteps
        self.sgn = (self.y // arrays.ON).astype(_I16)  # Y / 1.00
        self.k = hi - lo
        self.compiled = _runs_compiled(self.config)

    def _numpy_scratch(self) -> None:
        """The numpy words' tables, coders and scratch arrays (a compiled chunk needs none)."""
        config, k = self.config, self.k
        self.prepared = True
        self.gaussian = arrays.Gauss(self.std)
        self.update = arrays.UpdateWS(self.c, self.w.shape)
        self.code_positions = arrays.position_coder(config, k)
        self.cellnc_float = arrays.exactness()["cellnc"]
        self.positions_only = config.replace(goal_inputs=False, actuator="increment")
        self.split = config.position_inputs
        self.vel_at = self.split + config.goal_input_count
        if config.goal_inputs:  # constant while the goal is
            self.x[self.split : self.vel_at] = arrays.encode(self.positions_only, self.goal)
        self.terms = np.empty(self.w.shape, _I16)
        self.wf = np.empty(self.w.shape, _F32)
        self.xf = (self.x * arrays.X_SCALE).astype(_F32)  # the goal's part stays
        self.sf = np.empty((config.cells, k), _F32)
        self.s32 = np.empty((config.cells, k), _I32)
        self.q = np.empty((config.cells, k), _I16)

    def store(self, b: Batch, lo: int, hi: int) -> None:
        for name in ("pos", "vel", "w", "x", "s", "rnd", "p", "pold", "r", *_LEARNED):
            b.array(name)[..., lo:hi] = getattr(self, name)
        b.array("y")[:, lo:hi] = self.sgn * arrays.ON
        b.array("delay_queue")[:, lo:hi] = np.roll(
            self.delay_queue, -self.head, axis=0
        )  # oldest first

    # -- STEPS' loop body (block 317) ----------------------------------------
    def run(self, n: int, every: int, out, lo: int, hi: int) -> None:
        """n passes of STEPS' body: compiled where :func:`asn.batch.compiled.covers`
        the configuration and the extension is built, else :meth:`run_numpy`."""
        if self.compiled:
            return batch_compiled.step(self, n, every, out, lo)
        self.run_numpy(n, every, out, lo, hi)

    def run_numpy(self, n: int, every: int, out, lo: int, hi: int) -> None:
        """:meth:`run` word by word in numpy: the reference the compiled step is held to."""
        if not self.prepared:
            self._numpy_scratch()
        for t in range(1, n + 1):
            self.sense()
            self.calc_act()
            arrays.act(self.config, self.pos, self.vel, self.sgn, self.stepsize, self.q)  # ACT
            arrays.eval_payoff(self.pos, self.goal, self.p)  # EVAL
            self.reading = reads(self.config, cell(self.start + t))
            self.learn_net()
            if self.reading:
                np.copyto(self.pold, self.p)  # TRACES
            if every and t % every == 0:
                arrays.record_row(self, out, t // every - 1, lo, hi)

    def sense(self) -> None:
        """SENSE: the position's inputs, then the velocity's (the goal's are set)."""
        config, x = self.config, self.x
        self.code_positions(self.pos, x[: self.split])
        if config.has_velocity:
            x[self.vel_at :] = arrays.velocity_ramps(self.vel, config.speed_limit)

    def calc_act(self) -> None:
        """CALC-ACT: S_j = the wrapped sum of `W X 100 */`, Y_j = sign(S_j + GAUSS).

        In float32 each term W * (X * X_SCALE) is truncated toward zero
        (exact: :func:`asn.batch.arrays.exactness`), and the terms add exactly in
        float32 before the wrap (each is under 2**15 in size, and there
        are at most 2**8 of them per 2**23).
        """
        if self.cellnc_float:
            xf, wf = self.xf, self.wf
            np.copyto(xf[: self.split], self.x[: self.split])
            np.copyto(xf[self.vel_at :], self.x[self.vel_at :])
            np.multiply(xf[: self.split], arrays.X_SCALE, out=xf[: self.split])
            np.multiply(xf[self.vel_at :], arrays.X_SCALE, out=xf[self.vel_at :])
            np.copyto(wf, self.w)
            np.multiply(wf, xf, out=wf)
            np.trunc(wf, out=wf)  # toward zero
            total = wf.sum(axis=1, out=self.sf)
            np.copyto(self.s32, total, casting="unsafe")
            np.copyto(self.s, self.s32, casting="unsafe")  # wrapped to a cell
        else:
            arrays.cellnc(self.w, self.x, out=self.s, terms=self.terms)
        noise = self.gaussian.draw(self.rnd, self.config.cells)
        np.add(self.s, noise, out=self.q)  # `GAUSS +`, wrapped
        np.sign(self.q, out=self.sgn)

    def learn_net(self) -> None:
        """LEARN-NET: REINF (R = POLD - P, or the schedule's), then UPDATE-WS."""
        if self.config.learns_otherwise:  # asn.core.evaluation's R, or the traces
            self.r[...] = batch_evaluation.reinforcement(self, self.reading)
            if self.config.trace:
                return batch_evaluation.update_ws(self)
        else:
            arrays.reinf(self.pold, self.p, self.r)
        self.update(self.w, self.x, self.sgn, self.r)


# -- float arithmetic ---------------------------------------------------------------


class FloatLane(arrays.LaneArrays):
    """Up to CHUNK machines of a float batch: "The float variant" of asn.core.config."""

    noise_key: np.ndarray  # each run's stream (asn.cells.noise), read with noise="independent"
    noise_count: np.ndarray

    def __init__(self, b: Batch, lo: int, hi: int):
        self.config = b.config
        _take(self, b, (*_LANE_ARRAYS, *_LEARNED, *_NOISE), lo, hi)
        self.rate = self.c / 1e4  # CEXP -4
        self.float, self.head, self.start = True, 0, b.nsteps
        self.streams = b.config.noise == "independent"
        self.compiled = _runs_compiled(self.config)

    def store(self, b: Batch, lo: int, hi: int) -> None:
        for name in ("pos", "vel", "w", "x", "s", "y", "rnd", "p", "pold", "r", *_LEARNED, *_NOISE):
            b.array(name)[..., lo:hi] = getattr(self, name)
        b.array("delay_queue")[:, lo:hi] = np.roll(
            self.delay_queue, -self.head, axis=0
        )  # oldest first

    def run(self, n: int, every: int, out, lo: int, hi: int) -> None:
        """n passes of STEPS' body: compiled where :func:`asn.batch.compiled.covers`
        the configuration and the extension is built, else :meth:`run_numpy`."""
        if self.compiled:
            return batch_compiled.step(self, n, every, out, lo)
        self.run_numpy(n, every, out, lo, hi)

    def run_numpy(self, n: int, every: int, out, lo: int, hi: int) -> None:
        """:meth:`run` in numpy: the reference the compiled step is held to."""
        config = self.config
        for t in range(1, n + 1):
            activation = self._calc_act()  # SENSE, CALC-ACT
            arrays.act(config, self.pos, self.vel, self.y, self.stepsize, activation)  # ACT
            self.p = arrays.eval_payoff(self.pos, self.goal)  # EVAL
            reading = reads(config, cell(self.start + t))
            self._learn_net(reading)
            if reading:
                self.pold = self.p  # TRACES
            if every and t % every == 0:
                arrays.record_row(self, out, t // every - 1, lo, hi)

    def _calc_act(self) -> np.ndarray:
        """SENSE and CALC-ACT: X, S and Y; the activation S + noise."""
        self.x = encoders.encode_float(self.config, self.pos, self.goal, self.vel)
        self.s, activation = self._layer(self.w, self.x)
        self.y = np.sign(activation)
        return activation

    def _layer(self, w, x) -> tuple[np.ndarray, np.ndarray]:
        """S = sum_i w_ji x_i in index order, and S + the noise (RND moved)."""
        dist, after = arrays.dist_table()
        total = w[:, 0] * x[0]
        for i in range(1, x.shape[0]):
            total = total + w[:, i] * x[i]
        noise = np.empty_like(total)
        for j in range(w.shape[0]):
            drawn = dist[self.rnd] if not self.streams else self._stream_dist()
            noise[j] = (drawn - 400) * 1.22 * self.std / 1e4
            self.rnd = after[self.rnd]
        return total, total + noise

    def _stream_dist(self) -> np.ndarray:
        """Each run's next DIST from its own stream (``noise="independent"``)."""
        drawn = noise_source.stream_dists(self.noise_key, self.noise_count)
        self.noise_count += 1
        return drawn

    def _reinf(self, reading: bool) -> None:
        """REINF: R = POLD - P, or asn.core.evaluation's R with its options."""
        if self.config.learns_otherwise:
            self.r = batch_evaluation.float_reinforcement(self, reading)
        else:
            self.r = arrays.reinf(self.pold, self.p)

    def _learn_net(self, reading: bool) -> None:
        """LEARN-NET: REINF, then UPDATE-WS (by the traces with ``trace``)."""
        self._reinf(reading)
        if self.config.trace:
            return batch_evaluation.float_update_ws(self)
        self.w = self.w + self.x[None, :, :] * self.y[:, None, :] * self.r * self.rate


# -- helpers ------------------------------------------------------------------------


def _runs_compiled(config) -> bool:
    """Whether a chunk of `config` runs compiled: covered, and the extension there."""
    return batch_compiled.covers(config) and batch_compiled.engine() != "numpy"


_LEARNED = ("trace_e", "trace_he", "critic_v", "critic_xbar", "delay_queue")
"""asn.batch.evaluation's arrays."""
_NOISE = ("noise_key", "noise_count")
"""Each run's stream (asn.cells.noise), which the float lanes draw from with noise="independent"."""
_LANE_ARRAYS = (
    *("pos", "vel", "goal", "w", "x", "s", "y", "rnd", "p", "pold", "r"),
    *("c", "std", "stepsize"),
)
"""The batch arrays every lane copies in (its machines' columns lo:hi)."""


def _take(lane, b: Batch, names, lo: int, hi: int) -> None:
    """Copy the batch's arrays `names` (:meth:`Batch.array`, machines last) into the lane."""
    for name in names:
        setattr(lane, name, b.array(name)[..., lo:hi].copy())


# -- the two-layer ASN (asn.core.layers): a hidden layer under the output cells ---------


_HIDDEN_NAMES = ("hw", "hx", "hs", "hy")


class HiddenLane(FixedLane):
    """A fixed-arithmetic chunk of two-layer machines, step for step as Machine.

    SENSE encodes X into the hidden layer; CALC-ACT draws GAUSS for the
    hidden elements, then the output cells (one table entry, eight
    RANDOMs, each); both layers' sums and UPDATE-WS are block 305's and
    306's `*E` steps over int64 arrays, wrapped as cells (no float
    shortcuts). ACT, EVAL, STEPS' loop (TRACES on the schedule's readings)
    and the schedule's R (:mod:`asn.batch.evaluation`) are :class:`FixedLane`'s.
    """

    prepared = True  # its scratch is made here

    def __init__(self, b: Batch, lo: int, hi: int):
        self.config = b.config
        _take(self, b, (*_LANE_ARRAYS, *_HIDDEN_NAMES, *_LEARNED), lo, hi)
        self.float, self.head, self.start = False, 0, b.nsteps  # FixedLane.run's step count
        self.sgn = (self.y // arrays.ON).astype(_I16)
        self.q = np.zeros(self.s.shape, _I16)
        self.gaussian = arrays.Gauss(self.std)
        self.update_hidden = arrays.UpdateWS(self.c, self.hw.shape)
        self.update = arrays.UpdateWS(self.c, self.w.shape)
        self.compiled = _runs_compiled(self.config)

    def store(self, b: Batch, lo: int, hi: int) -> None:
        cells = ("pos", "vel", "w", "x", "s", "rnd", "p", "pold", "r")
        for name in (*cells, *_HIDDEN_NAMES, *_LEARNED):
            b.array(name)[..., lo:hi] = getattr(self, name)
        b.array("y")[:, lo:hi] = self.sgn * 100
        b.array("delay_queue")[:, lo:hi] = np.roll(
            self.delay_queue, -self.head, axis=0
        )  # oldest first

    def sense(self) -> None:
        """SENSE: X of the hidden layer (asn.batch.arrays.encode)."""
        self.hx[...] = arrays.encode(self.config, self.pos, self.goal, self.vel)

    def calc_act(self) -> None:
        """CALC-ACT: the hidden elements, their Y as the output X, the output cells."""
        hidden = self.config.hidden
        noise = self.gaussian.draw(self.rnd, hidden + self.config.cells)
        self.hs[...], active = _layer_activation(self.hw, self.hx, noise[:hidden])
        self.hy[...] = np.sign(active) * 100
        self.x[...] = self.hy
        self.s[...], self.q[...] = _layer_activation(self.w, self.x, noise[hidden:])
        self.sgn[...] = np.sign(self.q)

    def learn_net(self) -> None:
        """LEARN-NET: REINF (R = POLD - P, or the schedule's R), then UPDATE-WS
        on the hidden layer and the output layer with that one R."""
        if self.config.learns_otherwise:  # asn.core.evaluation's schedule
            self.r[...] = batch_evaluation.reinforcement(self, self.reading)
        else:
            arrays.reinf(self.pold, self.p, self.r)
        if self.config.trace:  # each layer by its own traces
            batch_evaluation.trace_update(self, self.trace_he, self.hw, self.hx, self.hy)
            batch_evaluation.trace_update(self, self.trace_e, self.w, self.x, self.sgn * 100)
            return
        self.update_hidden(self.hw, self.hx, (self.hy // arrays.ON).astype(_I16), self.r)
        self.update(self.w, self.x, self.sgn, self.r)


def _layer_activation(w, x, noise) -> tuple[np.ndarray, np.ndarray]:
    """S_j = the wrapped sum of `W X 100 */` and S_j + GAUSS, as cells.

    `w` (cells, inputs, k), `x` (inputs, k), `noise` (cells, k).
    """
    s = arrays.cellnc(w, x)
    return s, s + noise


class FloatHiddenLane(FloatLane):
    """A float chunk of two-layer machines: both layers in float64, as Machine."""

    def __init__(self, b: Batch, lo: int, hi: int):
        super().__init__(b, lo, hi)
        _take(self, b, _HIDDEN_NAMES, lo, hi)

    def store(self, b: Batch, lo: int, hi: int) -> None:
        super().store(b, lo, hi)
        for name in _HIDDEN_NAMES:
            b.array(name)[..., lo:hi] = getattr(self, name)

    def _calc_act(self) -> np.ndarray:
        """SENSE and CALC-ACT: the hidden elements, their Y as the output X, the output cells."""
        self.hx = encoders.encode_float(self.config, self.pos, self.goal, self.vel)
        self.hs, active = self._layer(self.hw, self.hx)
        self.hy = np.sign(active)
        self.x = self.hy
        self.s, activation = self._layer(self.w, self.x)
        self.y = np.sign(activation)
        return activation

    def _learn_net(self, reading: bool) -> None:
        """REINF, then UPDATE-WS on both layers with the one R (by each layer's traces)."""
        self._reinf(reading)
        if self.config.trace:
            self.trace_he, self.hw = batch_evaluation.float_trace_update(
                self, self.trace_he, self.hw, self.hx, self.hy
            )
            self.trace_e, self.w = batch_evaluation.float_trace_update(
                self, self.trace_e, self.w, self.x, self.y
            )
            return
        self.hw = self.hw + self.hx[None, :, :] * self.hy[:, None, :] * self.r * self.rate
        self.w = self.w + self.x[None, :, :] * self.y[:, None, :] * self.r * self.rate
