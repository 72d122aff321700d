"""The batch: N machines of one configuration, stepped together.

Ports the words a batch holds for every option of
:class:`asn.core.config.Config`: MOVE-TO and !GOAL (block 314), EVAL (block
313), ZERO-NET (block 316), TRACES (block 308), INIT and STEPS (block 317).
:class:`Batch` runs STEPS' loop body on the lane :func:`engine` names: the
1982 lane (:mod:`asn.batch.lane1982`) for the listing's configuration, a
general lane (:mod:`asn.batch.general`) for every other.

Machine k of ``Batch(rnd, start, goal, c, std, stepsize, **options)`` is,
cell for cell, a fresh ``Machine(rnd[k], c=c, std=std, **options)`` with
that STEPSIZE after ``set_goal(*goal[k])`` and ``move_to(*start[k])``.

>>> b = Batch([45974, 1], start=(10, 10), joints=2, encoder="boxes")
>>> b.init(); b.steps(5)
>>> b.engine.__name__, b.position.shape, b.weights.shape
('FixedLane', (2, 2), (2, 2, 10))

A lane copies its machines' columns of the batch's arrays in and out
(:meth:`Batch.array`): ``pos vel goal w x s y rnd p pold r c std stepsize``,
the hidden layer's ``hw hx hs hy`` and the learning arrays ``trace_e
trace_he critic_v critic_xbar delay_queue``, machines on the last axis;
with ``noise="independent"`` the float lanes also read ``noise_key`` and
``noise_count``, each run's stream (:mod:`asn.cells.noise`), keyed by the
RND it was made with as a Machine's is.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from asn.batch import arrays
from asn.batch.general import FixedLane, FloatHiddenLane, FloatLane, HiddenLane
from asn.batch.lane1982 import CHUNK, Lane1982
from asn.cells import N_STATES, cell, do_count
from asn.cells.noise import stream_keys
from asn.core.config import Config
from asn.core.views import integer, integers

__all__ = ["Batch", "engine"]

_I16, _F64 = np.int16, np.float64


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


def _check_numbers(**arguments) -> None:
    """Each of the constructor's numbers a whole number or an array of them, or a
    TypeError naming the argument (a bool, a string or a fraction is refused)."""
    for name, value in arguments.items():
        if value is not None or name not in ("start", "goal"):  # None: at the origin
            integers("Batch", name, value)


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
        _check_numbers(rnd=rnd, start=start, goal=goal, c=c, std=std, stepsize=stepsize, r=r)
        chunk = integer("Batch", "chunk", chunk)
        cells, inputs = (
            None if v is None else integer("Batch", k, v)
            for k, v in (("cells", cells), ("inputs", inputs))
        )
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
        self._noise_key = stream_keys(self._rnd)  # each run's stream (noise="independent")
        self._noise_count = np.zeros(n, np.int64)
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

    def array(self, name: str) -> np.ndarray:
        """The batch's own array `name` (``y``, ``pos``, ``w``, ...), machines on the
        last axis, not a copy: what a lane copies its columns in from and out to."""
        return getattr(self, "_" + name)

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
        total = do_count(integer("steps", "n", n))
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
