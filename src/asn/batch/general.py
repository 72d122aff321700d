"""The batch of N machines, and the general lanes that step every configuration but 1982's.

Ports the words a batch holds for every option of
:class:`asn.core.config.Config`: MOVE-TO and !GOAL (block 314), EVAL (block
313), ZERO-NET (block 316), TRACES (block 308), INIT and STEPS (block 317);
and STEPS' loop body in the general lanes: SENSE's coding (block 313;
ramps, boxes, tiles, goal and velocity inputs), CALC-ACT and CELLNC (block
305) with GAUSS (block 303), ACT (block 313) in the four actuator modes
and the obstacle, EVAL, REINF, UPDATE-WS and LEARN-NET (block 306), each
a call of its array word in :mod:`asn.batch.arrays`. :class:`Batch` runs
its configuration on the lane :func:`engine` names: the 1982 lane
(:mod:`asn.batch.lane1982`) for the listing's configuration, a general
lane here for every other.

Machine k of ``Batch(rnd, start, goal, c, std, stepsize, **options)`` is,
cell for cell, a fresh ``Machine(rnd[k], c=c, std=std, **options)`` with
that STEPSIZE after ``set_goal(*goal[k])`` and ``move_to(*start[k])``.

>>> b = Batch([45974, 1], start=(10, 10), joints=2, encoder="boxes")
>>> b.init(); b.steps(5)
>>> b.engine.__name__, b.position.shape, b.weights.shape
('FixedLane', (2, 2), (2, 2, 10))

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
RND (so RND moves as in fixed arithmetic); sums over inputs in index order.

Another ``evaluation``, ``trace`` or the ``critic`` (:mod:`asn.core.evaluation`)
run in :mod:`asn.batch.evaluation`, on the arrays ``_trace_e`` (cells, inputs,
N), ``_critic_v`` and ``_critic_xbar`` (inputs, N) and ``_delay_queue`` (delay, N, oldest
first), each of length 0 on its first axis when unused.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from asn.batch import arrays
from asn.batch import evaluation as batch_evaluation
from asn.batch.lane1982 import CHUNK, Lane1982
from asn.core import encoders
from asn.core.config import Config
from asn.core.evaluation import reads
from asn.core.fixedpoint import N_STATES, cell, do_count

__all__ = [
    "Batch",
    "GeneralBatch",
    "engine",
    "FixedLane",
    "FloatLane",
    "HiddenLane",
    "FloatHiddenLane",
]

_I16, _I32, _F32, _F64 = np.int16, np.int32, np.float32, np.float64


# -- the engine ---------------------------------------------------------------------


def _number_view(name: str) -> property:
    """A public view of the array `name`: int64 cells, or float64 in float."""

    def get(self):
        return getattr(self, name).astype(_F64 if self.float else np.int64)

    def put(self, value):
        array = getattr(self, name)
        if self.float:
            array[...] = np.broadcast_to(np.asarray(value, dtype=_F64), (self.n,))
        else:
            array[...] = arrays.cells(value, self.n)

    return property(get, put)


def _cell_view(name: str) -> property:
    """A public int64 view of the int16 array `name`, stored back as cells."""

    def get(self):
        return getattr(self, name).astype(np.int64)

    def put(self, value):
        getattr(self, name)[...] = arrays.cells(value, self.n)

    return property(get, put)


def _matrix_view(name: str, shape: Callable[[Config], tuple[int, int]], doc: str) -> property:
    """A public (N, rows, columns) view of the weights array `name` (machines last);
    a store broadcasts to every machine and wraps to cells in fixed arithmetic."""

    def get(self):
        return np.moveaxis(getattr(self, name), 2, 0).astype(_F64 if self.float else np.int64)

    def put(self, value):
        value = np.broadcast_to(np.asarray(value), (self.n, *shape(self.config)))
        getattr(self, name)[...] = np.moveaxis(value if self.float else arrays.wrap(value), 0, 2)

    return property(get, put, doc=doc)


def engine(config: Config) -> type:
    """The lane that steps machines of `config`: the 1982 lane for the listing's
    configuration, else a general lane (fixed or float, with a hidden layer or
    without)."""
    if config.is_1982:
        return Lane1982
    if config.hidden:
        return FloatHiddenLane if config.arithmetic == "float" else HiddenLane
    return FloatLane if config.arithmetic == "float" else FixedLane


class Batch:
    """N independent machines of one configuration, each with its own RND,
    start, goal, C, STD and STEPSIZE, stepped together.

    Machine k of ``Batch(rnd, start, goal, c, std, stepsize, **options)`` is,
    cell for cell, a fresh ``Machine(rnd[k], c=c, std=std, **options)`` with
    that STEPSIZE after ``set_goal(*goal[k])`` and ``move_to(*start[k])``:
    zero network, NSTEPS 0, P and POLD the payoff at the start, R as given
    (default 0). Each argument is a scalar or one value per machine
    (``start`` and ``goal`` of shape (N, joints) or (joints,)); values are
    wrapped to cells as the scalar machine wraps them. Keyword ``options``
    are :class:`asn.core.config.Config`'s (or ``config=`` one); ``cells``
    and ``inputs``, if given, must be the configuration's network.

    The configuration chooses the engine, :attr:`engine` (see
    :func:`engine`): the 1982 lane (:mod:`asn.batch.lane1982`) or a general
    lane. Arrays read from the batch (``position``, ``weights``, ...) are
    int64 copies with the machines on the first axis (float64 in float):
    ``position``, ``goal`` and ``velocity`` (N, joints), ``weights`` (N,
    cells, inputs), ``x`` (N, inputs), ``s`` and ``y`` (N, cells).
    """

    def __init__(
        self,
        rnd,
        start=None,
        goal=None,
        c=100,
        std=200,
        stepsize=1,
        *,
        r=0,
        chunk: int = CHUNK,
        cells: int | None = None,
        inputs: int | None = None,
        config: Config | None = None,
        **options,
    ):
        config = config if config is not None else Config.from_options(**options)
        if (cells or config.cells, inputs or config.output_inputs) != (
            config.cells,
            config.output_inputs,
        ):
            raise NotImplementedError(
                f"this configuration's network is {config.cells}x{config.output_inputs}"
            )
        if chunk < 1:
            raise ValueError("chunk must be at least 1")
        self.config = config
        self.engine = engine(config)
        joints = config.joints
        start = self._joint_array(np.zeros(joints, np.int64) if start is None else start, "start")
        goal = self._joint_array(np.zeros(joints, np.int64) if goal is None else goal, "goal")
        n = arrays.batch_size(
            np.shape(rnd),
            start.shape[:-1],
            goal.shape[:-1],
            np.shape(c),
            np.shape(std),
            np.shape(stepsize),
            np.shape(r),
        )
        self.n, self.chunk = n, chunk
        self.float = config.arithmetic == "float"
        kind = _F64 if self.float else _I16
        self._rnd = (np.broadcast_to(np.asarray(rnd, dtype=np.int64), (n,)) & (N_STATES - 1)).copy()
        self._c, self._std, self._stepsize = (arrays.cells(v, n) for v in (c, std, stepsize))
        self._goal = np.broadcast_to(goal, (n, joints)).T.astype(_I16)
        self._pos = np.zeros((joints, n), kind)
        self._vel = np.zeros((joints, n), kind)
        self._w = np.zeros((config.cells, config.output_inputs, n), kind)
        self._x = np.zeros((config.output_inputs, n), kind)
        self._init_hidden(kind, n)
        self._s = np.zeros((config.cells, n), kind)
        self._y = np.zeros((config.cells, n), kind)
        self._p = np.zeros(n, kind)
        self._pold = np.zeros(n, kind)
        self._r = arrays.cells(r, n).astype(kind)
        self._learning_arrays(config, n, kind)
        self.nsteps = 0
        self.move_to(start)

    def __len__(self) -> int:
        return self.n

    def _learning_arrays(self, config: Config, n: int, kind) -> None:
        """Both layers' traces, the critic's v and xbar and the delay's queue, zero."""
        traced = 1 if config.trace else 0
        self._trace_e = np.zeros((config.cells * traced, config.output_inputs, n), kind)
        self._trace_he = np.zeros((config.hidden * traced, config.inputs, n), kind)
        critic_inputs = config.critic_inputs
        self._critic_v = np.zeros((critic_inputs, n), kind)
        self._critic_xbar = np.zeros((critic_inputs, n), kind)
        self._delay_queue = np.zeros(
            (config.delay if config.evaluation == "delayed" else 0, n), kind
        )

    def _joint_array(self, values, what: str, n: int | None = None) -> np.ndarray:
        """Shape (joints,) or (n, joints), wrapped to cells as Machine wraps them."""
        return arrays.wrap(arrays.joint_rows(values, what, self.config.joints, n))

    def _init_hidden(self, kind, n: int) -> None:
        """The hidden layer's W X S Y (:mod:`asn.core.layers`), machines last; empty without one."""
        hidden, inputs = self.config.hidden, self.config.inputs
        self._hw = np.zeros((hidden, inputs, n), kind)
        self._hx = np.zeros((inputs if hidden else 0, n), kind)
        self._hs = np.zeros((hidden, n), kind)
        self._hy = np.zeros((hidden, n), kind)

    # -- the words ---------------------------------------------------------
    def zero_net(self) -> None:
        """ZERO-NET: both layers' W X S Y and NSTEPS to zero, and the traces,
        the critic and the queue.

        The listing's YOLD is only ever zeroed here, never read, so the
        batch keeps no YOLD.
        """
        learned = (
            self._trace_e,
            self._trace_he,
            self._critic_v,
            self._critic_xbar,
            self._delay_queue,
        )
        for array in (self._w, self._x, self._s, self._y, *learned):
            array.fill(0)
        for array in (self._hw, self._hx, self._hs, self._hy):
            array.fill(0)
        self.nsteps = 0

    def init(self) -> None:
        """INIT: goal at the origin, ZERO-NET, EVAL, TRACES; R, P, POLD, RND kept."""
        self._goal.fill(0)
        self.zero_net()
        self.eval()
        self.traces()

    def move_to(self, positions) -> None:
        """MOVE-TO: place every arm at rest, then EVAL and TRACES."""
        positions = self._joint_array(positions, "positions", self.n)
        self._pos[...] = np.broadcast_to(positions, (self.n, self.config.joints)).T
        self._vel.fill(0)
        self.eval()
        self.traces()

    def set_goal(self, goals) -> None:
        """!GOAL: no EVAL, as in the listing."""
        goals = self._joint_array(goals, "goals", self.n)
        self._goal[...] = np.broadcast_to(goals, (self.n, self.config.joints)).T

    def eval(self) -> None:
        """EVAL: P = the sum of each joint's squared error (wrapped cells in fixed)."""
        arrays.eval_payoff(self._pos, self._goal, self._p)

    def traces(self) -> None:
        """TRACES: POLD = P."""
        self._pold[...] = self._p

    def step(self) -> None:
        """One pass of STEPS' loop body, for every machine."""
        self.steps(1)

    def steps(
        self,
        n: int,
        *,
        every: int = 0,
        record: Sequence[str] = ("payoff",),
        progress: Callable[[int, int], None] | None = None,
    ):
        """n STEPS without the display: n steps for any int n > 0, one for
        n <= 0 (FORTH-79's DO runs its body at least once). A number typed
        at the shell is wrapped to a cell by its reader, not here.

        With ``every > 0``, returns a dict of what ``record`` names, taken
        after each step whose number (counted in this call, from 1) is a
        multiple of ``every``: "position" (steps, N, joints), "payoff",
        "reinforcement" (the program's P and R, int16, float64 in float)
        and "distance2" (the exact, unwrapped sum of squared joint errors,
        float64). Otherwise returns None. ``progress(done, total)`` is told
        machine-steps done after each chunk.
        """
        total = do_count(int(n))
        out = arrays.recording(record, every, total, self.n, self.config.joints, self.float)
        for lo in range(0, self.n, self.chunk):
            hi = min(lo + self.chunk, self.n)
            lane = self.engine(self, lo, hi)
            lane.run(total, every, out, lo, hi)
            lane.store(self, lo, hi)
            if progress is not None:
                progress(hi * total, self.n * total)
        self.nsteps = cell(self.nsteps + total)
        return out

    # -- selecting machines ------------------------------------------------
    def subset(self, index) -> Batch:
        """A new batch of the machines picked by ``index`` (mask or indices)."""
        other = object.__new__(type(self))
        other.__dict__.update(self.__dict__)
        for name, value in self.__dict__.items():
            if isinstance(value, np.ndarray):
                other.__dict__[name] = np.ascontiguousarray(value[..., index])
        other.n = other._rnd.shape[0]
        return other

    # -- views ---------------------------------------------------------------
    def _view(self, array: np.ndarray) -> np.ndarray:
        return array.T.astype(_F64 if self.float else np.int64)

    position = property(lambda self: self._view(self._pos))
    velocity = property(lambda self: self._view(self._vel))
    goal = property(lambda self: self._goal.T.astype(np.int64))
    x = property(lambda self: self._view(self._x))
    s = property(lambda self: self._view(self._s))
    y = property(lambda self: self._view(self._y))

    weights = _matrix_view(
        "_w",
        lambda config: (config.cells, config.output_inputs),
        "w_ji (hundredths in fixed), shape (N, cells, inputs).",
    )

    eligibility = property(
        lambda self: np.moveaxis(self._trace_e, 2, 0).astype(_F64 if self.float else np.int64)
    )
    hidden_eligibility = property(
        lambda self: np.moveaxis(self._trace_he, 2, 0).astype(_F64 if self.float else np.int64),
        doc="The hidden layer's traces, shape (N, hidden, inputs) (empty without both).",
    )
    critic_weights = property(lambda self: self._view(self._critic_v))
    critic_traces = property(lambda self: self._view(self._critic_xbar))
    queue = property(lambda self: self._view(self._delay_queue), doc="delayed R's, oldest first")

    hidden_weights = _matrix_view(
        "_hw",
        lambda config: (config.hidden, config.inputs),
        "The hidden layer's w_hi, shape (N, hidden, inputs) (empty without one).",
    )

    hidden_x = property(lambda self: self._view(self._hx))
    hidden_s = property(lambda self: self._view(self._hs))
    hidden_y = property(lambda self: self._view(self._hy))

    payoff = _number_view("_p")
    old_payoff = _number_view("_pold")
    reinforcement = _number_view("_r")
    c = _cell_view("_c")
    std = _cell_view("_std")
    stepsize = _cell_view("_stepsize")

    @property
    def rnd(self) -> np.ndarray:
        """RND as unsigned 16-bit states."""
        return self._rnd.copy()

    @rnd.setter
    def rnd(self, value) -> None:
        self._rnd[...] = np.broadcast_to(np.asarray(value, dtype=np.int64), (self.n,)) & (
            N_STATES - 1
        )


GeneralBatch = Batch
"""The name :class:`Batch` had when only the general configurations were its own."""


# -- fixed arithmetic: one chunk of machines -----------------------------------------


class FixedLane(arrays.LaneArrays):
    """Up to CHUNK machines of a fixed-arithmetic batch, contiguous, with scratch."""

    def __init__(self, b: Batch, lo: int, hi: int):
        self.config = config = b.config
        _take(self, b, (*_LANE_ARRAYS, *_LEARNED), lo, hi)
        self.float, self.head, self.start = False, 0, b.nsteps
        self.sgn = (self.y // arrays.ON).astype(_I16)  # Y / 1.00
        self.k = k = hi - lo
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
            getattr(b, "_" + name)[..., lo:hi] = getattr(self, name)
        b._y[:, lo:hi] = self.sgn * arrays.ON
        b._delay_queue[:, lo:hi] = np.roll(self.delay_queue, -self.head, axis=0)  # oldest first

    # -- STEPS' loop body (block 317) ----------------------------------------
    def run(self, n: int, every: int, out, lo: int, hi: int) -> None:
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

    def __init__(self, b: Batch, lo: int, hi: int):
        self.config = b.config
        _take(self, b, (*_LANE_ARRAYS, *_LEARNED), lo, hi)
        self.rate = self.c / 1e4  # CEXP -4
        self.float, self.head, self.start = True, 0, b.nsteps

    def store(self, b: Batch, lo: int, hi: int) -> None:
        for name in ("pos", "vel", "w", "x", "s", "y", "rnd", "p", "pold", "r", *_LEARNED):
            getattr(b, "_" + name)[..., lo:hi] = getattr(self, name)
        b._delay_queue[:, lo:hi] = np.roll(self.delay_queue, -self.head, axis=0)  # oldest first

    def run(self, n: int, every: int, out, lo: int, hi: int) -> None:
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
            noise[j] = (dist[self.rnd] - 400) * 1.22 * self.std / 1e4
            self.rnd = after[self.rnd]
        return total, total + noise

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

_LEARNED = ("trace_e", "trace_he", "critic_v", "critic_xbar", "delay_queue")
"""asn.batch.evaluation's arrays."""
_LANE_ARRAYS = (
    *("pos", "vel", "goal", "w", "x", "s", "y", "rnd", "p", "pold", "r"),
    *("c", "std", "stepsize"),
)
"""The batch arrays every lane copies in (its machines' columns lo:hi)."""


def _take(lane, b: Batch, names, lo: int, hi: int) -> None:
    """Copy the batch's arrays `names` (its `_name`s, machines last) into the lane."""
    for name in names:
        setattr(lane, name, getattr(b, "_" + name)[..., lo:hi].copy())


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

    def __init__(self, b: Batch, lo: int, hi: int):
        self.config = b.config
        _take(self, b, (*_LANE_ARRAYS, *_HIDDEN_NAMES, *_LEARNED), lo, hi)
        self.float, self.head, self.start = False, 0, b.nsteps  # FixedLane.run's step count
        self.sgn = (self.y // arrays.ON).astype(_I16)
        self.q = np.zeros(self.s.shape, _I16)
        self.gaussian = arrays.Gauss(self.std)
        self.update_hidden = arrays.UpdateWS(self.c, self.hw.shape)
        self.update = arrays.UpdateWS(self.c, self.w.shape)

    def store(self, b: Batch, lo: int, hi: int) -> None:
        cells = ("pos", "vel", "w", "x", "s", "rnd", "p", "pold", "r")
        for name in (*cells, *_HIDDEN_NAMES, *_LEARNED):
            getattr(b, "_" + name)[..., lo:hi] = getattr(self, name)
        b._y[:, lo:hi] = self.sgn * 100
        b._delay_queue[:, lo:hi] = np.roll(self.delay_queue, -self.head, axis=0)  # oldest first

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
            getattr(b, "_" + name)[..., lo:hi] = getattr(self, name)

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
