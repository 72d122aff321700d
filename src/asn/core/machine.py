"""The whole FORTH system state and its top-level words.

Ports block 300's variables (C STD P POLD DEBUG NSTEPS R LONGV), SENSE's
encoding of the joints into X with CLAMP (block 313), ACT's and EVAL's use
of the plant (block 313), !POS (block 313), TRACES (block 308), MOVE-TO and
!GOAL (block 314), ZERO-NET (block 316), STEPS, INIT, LONG, SHORT and
VERY-SHORT (block 317) and TEST (block 318). The machine wires the network
to the plant, owns the random source, and prints through
:mod:`asn.core.printing` to the stream it is given; with none it is silent.

The plant contract: one step senses once (SENSE); ACT's and SHOW-STATE's
positions are that reading moved by ACT's own arithmetic, as the listing's
ACT computes and stores them, kept in :attr:`Machine.last_position`. Any
exception in a step, a driver's :class:`~asn.core.plant.PlantError` above all,
leaves the machine as it was after the last completed step and propagates.

`Machine.steps` runs a fused step (:mod:`asn.core.fastpath`) whenever nothing is
printed per step but SHORT's lines, DEBUG is off, the exponents are the
listing's, the configuration is the 1982 one and the plant is the simulated
arm; it is bit-exact with the general path.

The general core: keyword options (:class:`asn.core.config.Config`, validated
there; every one defaults to 1982) choose the joints, the encoder
(:mod:`asn.core.encoders`), goal inputs, the actuator (:mod:`asn.core.actuators`)
and the arithmetic, and the learning: ``evaluation``, ``trace`` and
``critic`` (:mod:`asn.core.evaluation`: REINF, UPDATE-WS and the step's TRACES
go through its :class:`~asn.core.evaluation.Learning`). The network has ``config.cells`` cells and
``config.inputs`` inputs; SENSE encodes the reading, the goal and (with the
velocity actuators) the velocity ACT left; ACT works out the position and
velocity its own arithmetic gives from the moves u = y/1.00 per joint (or
with "variable" the activations S + GAUSS), once, and moves the simulated
arm there, or sends a driver's plant the moves. With ``arithmetic="float"``
the network is a :class:`~asn.core.network.FloatNetwork`, the arm a
:class:`~asn.core.plant.FloatArm`, and P, POLD and R are floats: the
machine picks its arithmetic once (:mod:`asn.core.arithmetic`) and asks it.
Its random source is the ``noise`` option's (:data:`asn.cells.noise.NOISE_SOURCES`):
block 303's RND, or with ``noise="independent"`` a stream keyed by the RND
the machine is made with.

This module holds the step and the words; the Python API's views are
:mod:`asn.core.views` (a base class of :class:`Machine`), SAVE, RESTORE and
reconfiguring :mod:`asn.core.persistence`.

>>> m = Machine(joints=2, encoder="boxes", actuator="velocity")
>>> m.network.cells, m.network.inputs, m.config.is_1982
(2, 14, False)

>>> m = Machine()
>>> m.move_to(10, 10, 10); m.init(); m.steps(10)
>>> m.position, m.payoff, m.reinforcement
((8, 14, 6), 296, -21)
"""

from __future__ import annotations

import copy
import inspect
from collections.abc import Callable, Sequence
from numbers import Integral, Real
from typing import TextIO

from asn.cells import cell
from asn.cells.noise import NOISE_SOURCES
from asn.core import arithmetic, fastpath, layers, persistence, printing
from asn.core.actuators import actuator_of, block
from asn.core.config import Config
from asn.core.evaluation import VEXP, Learning, reads
from asn.core.network import Exponents, Tracer
from asn.core.persistence import VARIABLES
from asn.core.plant import CartesianManipulator, Plant, PlantError
from asn.core.views import MachineViews, integer

APPENDIX_A_RND = 45974  # the one RND state that replays Appendix A

LONG, SHORT, VERY_SHORT = 1, 0, -1  # LONGV's values (block 317)


class _TextTracer(Tracer):
    """DEBUG traces written as TYPES and D1 print them."""

    def __init__(self, write: Callable[[str], object]):
        self._write = write

    def types(self, a, b, ea, eb, er):
        self._write(printing.types(a, b, ea, eb, er))

    def d1(self, value):
        self._write(printing.d1(value))


class Machine(MachineViews):
    """One FORTH system: network, plant, RND, P, POLD, R, NSTEPS, display mode.

    Methods are the listing's words (MOVE-TO is :meth:`move_to`, SHOW-NET
    is :meth:`show_net`); attributes hold the variables as raw cells, so
    ``m.c = 10`` is ``10 C !`` and ``m.c = 40000`` stores -25536.
    The network has one cell per joint and ``config.inputs`` inputs. With
    a plant and no ``joints`` option the joints are as many as the plant
    senses; a plant of the wrong count, or a driver without the
    configuration's actuator, is refused (ValueError).
    """

    def __init__(
        self,
        rnd: int = APPENDIX_A_RND,
        *,
        out: TextIO | None = None,
        plant: Plant | None = None,
        c: int = 100,
        std: int = 200,
        **options,
    ):
        rnd, c, std = (integer("Machine", k, v) for k, v in (("rnd", rnd), ("c", c), ("std", std)))
        config = Config.from_options(**options)
        if plant is not None:
            _check_protocol(plant)
        if plant is not None and "joints" not in options:
            config = config.replace(joints=_sensed_joints(plant))
        elif plant is not None and _sensed_joints(plant) != config.joints:
            raise ValueError(
                f"joints must be the plant's {_sensed_joints(plant)}, not {config.joints}"
            )
        self.config = config
        self.arith = arithmetic.for_config(config)
        self.random = NOISE_SOURCES[config.noise](rnd)
        self.exps = Exponents()
        self.plant = plant if plant is not None else _arm(config)
        _check_plant(self.plant, config)
        self.velocity = _rest(config)
        self.last_position = self._reading()
        self.network = self.arith.network(config.cells, config.output_inputs, self.exps)
        self.hidden = layers.hidden_network(config, self.exps)  # None in 1982
        self.learning = Learning(config) if config.learns_otherwise else None
        self.out = out
        self.c = c
        self.std = std
        self.p = 0
        self.pold = 0
        self.r = 0
        self.nsteps = 0
        self.longv = LONG
        self.debug = 0

    # -- cells: every variable is wrapped to 16 bits on store -------------
    def __setattr__(self, name, value):
        if name in _CELL_VARIABLES:
            value = _variable(self.__dict__["arith"], name, value)
        super().__setattr__(name, value)

    @property
    def is_float(self) -> bool:
        """``arithmetic="float"``: P, POLD, R, X, W, S, Y and positions are floats."""
        return self.arith.is_float

    # -- output ------------------------------------------------------------
    def _write(self, text: str) -> None:
        if self.out is not None:
            self.out.write(text)

    @property
    def _long(self) -> bool:
        """@LONG (block 301): LONGV @ 0>, and something to print to."""
        return self.longv > 0 and self.out is not None

    def _tracer(self) -> Tracer | None:
        if self.debug and self.out is not None:
            return _TextTracer(self.out.write)
        return None

    # -- block 313: the machine-dependent words ----------------------------
    def _reading(self) -> tuple[int, ...]:
        """The plant's joints, checked: a driver's nonsense is a PlantError."""
        position = tuple(self.plant.sense())
        if self.arith.bad_reading(position):
            raise PlantError(f"the plant sensed {position!r}, not a cell per joint")
        known = getattr(self, "last_position", position)
        if len(position) != len(known):
            raise PlantError(f"the plant sensed {len(position)} joints, not {len(known)}")
        return position

    def sense(self) -> None:
        """SENSE: read the joints once and encode them into X."""
        position = self._reading()
        self.last_position = position
        self._input_layer().x = self._encode(position)
        if self._long:
            self._write(printing.sense_line(self._shown(position)))

    def cellnc(self, j: int) -> None:
        """CELLNC ( j -- ): one cell's S and Y (block 305)."""
        j = integer("cellnc", "j", j)
        self.network.cellnc(j, self.random, self.std, self._tracer())

    def _input_layer(self):
        """The layer SENSE encodes X into: the hidden one if there is one."""
        return self.network if self.hidden is None else self.hidden

    def calc_act(self) -> None:
        """CALC-ACT (block 305): S and Y from X, W and GAUSS noise.

        With a hidden layer (:mod:`asn.core.layers`) its elements first, and
        their Y is the output layer's X.
        """
        if self.hidden is not None:
            self.hidden.calc_act(self.random, self.std, self._tracer())
            layers.feed(self.hidden, self.network)
        self.network.calc_act(self.random, self.std, self._tracer())
        if self._long:
            shown = self.arith.shown_row(self.network.y)
            self._write(printing.action_line(shown, self.exps.yexp))

    def _encode(self, position: Sequence) -> list:
        """SENSE's coding of the reading, the goal and the velocity (asn.core.encoders)."""
        config = self.config
        goal = self.plant.goal if config.goal_inputs else None
        return self.arith.encode(config, position, goal, self.velocity)

    def moves(self) -> list:
        """ACT's moves: `I @Y 1 YEXP @ 0 0 *E` for each joint (y itself in float).

        With the "variable" actuator the moves are the activations S + GAUSS.
        """
        if actuator_of(self.config).by_activation:
            return list(self.network.a)
        return self.arith.moves(self.network.y, self.exps.yexp)

    def act(self) -> None:
        """ACT: move each joint by its move times STEPSIZE (per the actuator).

        The position printed and kept is SENSE's reading moved by the
        listing's own arithmetic (`I @POS move STEPSIZE @ * + I !POS`), in
        general :func:`asn.core.actuators.act` on it and the velocity. It is
        worked out once, here: the simulated arm is moved there
        (:meth:`~asn.core.plant.CartesianManipulator.arrive`), a driver's
        plant is sent the moves.
        """
        start = self.last_position
        if self._long:
            self._write(printing.act_from(self._shown(start)))
        moves = self.moves()
        position, velocity = block(self.config.obstacle, start, *self._acted(start, moves))
        if isinstance(self.plant, CartesianManipulator):
            self.plant.arrive(moves, position, velocity)
        else:
            self.plant.act(moves)
        self.last_position, self.velocity = position, velocity
        if self._long:
            self._write(printing.act_to(self._shown(self.last_position)))

    def eval(self) -> None:
        """EVAL: the payoff P from the distance encoder."""
        self.p = self.plant.eval()
        if self._long:
            self._write(printing.eval_line(self.p))

    def store_pos(self, i: int, value: int) -> None:
        """!POS ( n i -- ): place joint i, without EVAL (block 313)."""
        i, value = integer("store_pos", "i", i), integer("store_pos", "value", value)
        position = list(self.last_position)
        if not 0 <= i < len(position):
            raise IndexError(f"joint {i} out of range 0..{len(position) - 1}")
        position[i] = cell(int(value))
        self.plant.move_to(*position)
        self.last_position = self._placed(position)
        self.velocity = _rest(self.config)

    def _acted(self, start: tuple, moves: list) -> tuple[tuple, tuple]:
        """The (position, velocity) ACT's arithmetic gives from `start`."""
        return self.arith.acted(self.config, start, self.velocity, moves, self.plant.stepsize)

    # -- block 306 and 308 -------------------------------------------------
    def reinf(self) -> None:
        """REINF: R = POLD - P (wrapped to a cell; a float in the float variant).

        With another evaluation or the critic, R is theirs (asn.core.evaluation).
        """
        if self.learning is not None:
            return self._learned_reinf()
        self.r = self.arith.reinf(self.pold, self.p)

    def _learned_reinf(self) -> None:
        """R from the evaluation's schedule, then (with the critic) R_hat.

        The critic reads the encoded inputs: X of the hidden layer if there is one.
        """
        learning, inputs = self._learned, self._input_layer()
        r = learning.reinforcement(self.p, self.pold, self.nsteps, self.last_position, self.goal)
        if self.config.critic_kind == "payoff":
            reading = reads(self.config, self.nsteps)
            x_next = self._critic_encode(self.last_position)
            r, self.pold = learning.stand_in(r, self.p, self.pold, reading, x_next)
        elif self.config.critic:
            r = learning.criticize(r, inputs.x, self._encode(self.last_position))
        self.r = r

    def _critic_encode(self, position: Sequence) -> list:
        """The payoff critic's inputs of a position: its own encoder's, or SENSE's."""
        coding = self.config.critic_coding
        if coding is None:
            return self._encode(position)
        return self.arith.encode(coding, position)

    def update_ws(self) -> None:
        """UPDATE-WS: every weight by X, Y, R and C (the hidden layer's first;
        the output layer's by the traces' e with ``trace``)."""
        layer = self.hidden
        if layer is not None and self.config.trace:
            self._learned.update_ws(layer.w, layer.x, layer.y, self.r, self.c, self._learned.he)
        elif layer is not None:
            layer.update_ws(self.r, self.c, self._tracer())
        net = self.network
        if self.config.trace:
            self._learned.update_ws(net.w, net.x, net.y, self.r, self.c)
        else:
            net.update_ws(self.r, self.c, self._tracer())

    @property
    def _learned(self) -> Learning:
        """The evaluation's, traces' and critic's state: there when the configuration learns so."""
        assert self.learning is not None, "the configuration learns by block 306's rule"
        return self.learning

    def learn_net(self) -> None:
        """LEARN-NET: REINF, then UPDATE-WS."""
        self.reinf()
        self.update_ws()
        if self._long:
            self._write(printing.learn_line(self.r))

    def traces(self) -> None:
        """TRACES: POLD = P."""
        self.pold = self.p

    # -- block 314 and 316 -------------------------------------------------
    def move_to(self, *joints: int) -> None:
        """MOVE-TO ( JX JY JZ -- ): place the arm, then EVAL and TRACES.

        Nothing changes unless the plant both moves and evaluates.
        """
        target = tuple(cell(integer("move_to", k + 1, j)) for k, j in enumerate(joints))
        if len(target) != len(self.last_position):
            raise ValueError(f"MOVE-TO needs {len(self.last_position)} joints, got {len(target)}")
        self.plant.move_to(*target)
        payoff = self.plant.eval()
        self.last_position = self._placed(target)
        self.velocity = _rest(self.config)
        self.p = payoff
        if self._long:
            self._write(printing.eval_line(self.p))
        self.traces()

    def _shown(self, position: Sequence) -> tuple:
        """A position as printed: float joints as integers when whole, else to 0.01."""
        return self.arith.shown(position)

    def _placed(self, position: Sequence[int]) -> tuple:
        """A placed position as the machine keeps it (floats in float)."""
        return self.arith.placed(position)

    def set_goal(self, *goal: int) -> None:
        """!GOAL ( GX GY GZ -- )."""
        if len(goal) != self.config.joints:
            raise ValueError(f"!GOAL needs {self.config.joints} joints, got {len(goal)}")
        self.plant.set_goal(*(cell(integer("set_goal", k + 1, g)) for k, g in enumerate(goal)))

    def zero_net(self) -> None:
        """ZERO-NET: W X S Y YOLD and NSTEPS to zero."""
        self.network.zero()
        if self.hidden is not None:
            self.hidden.zero()
        self.nsteps = 0
        if self.learning is not None:
            self.learning.zero()

    # -- block 310-311: display --------------------------------------------
    def show_net(self) -> None:
        """SHOW-NET: inputs, weights, S and Y."""
        e = self.exps
        exps = {"x": e.xexp, "w": e.wexp, "s": e.sexp, "y": e.yexp}
        labels = None
        if self.hidden is not None:  # the hidden layer's table first
            self._write(printing.show_hidden(*self._shown_layer(self.hidden), exps))
            labels = printing.HIDDEN_LABELS
        self._write(printing.show_net(*self._shown_layer(self.network), exps, labels))
        self.show_critic()

    def _shown_layer(self, layer) -> tuple[list, list, list, list]:
        """A layer's X, W, S and Y as SHOW-NET prints them (hundredths in float)."""
        return self.arith.shown_layer(layer)

    def show_critic(self) -> None:
        """SHOW-NET's extension: the critic's weights v (a V row), with the critic on."""
        if self.learning is None or not self.config.critic:
            return
        v = self.learning.v
        self._write(printing.critic_row(self.arith.units(v), VEXP))

    def show_state(self) -> None:
        """SHOW-STATE: nothing in VERY-SHORT; the step line; in LONG all."""
        if self.longv < 0 or self.out is None:
            return
        self._write(printing.step_line(self.nsteps, self._shown(self.last_position)))
        if self.longv > 0:
            self._write(printing.payoff_line(self.p, self.pold, self.r))
            self.show_net()

    def show_prms(self) -> None:
        """SHOW-PRMS: `C= 100 STD= 200`."""
        self._write(printing.show_prms(self.c, self.std))

    # -- block 317: top-level words ----------------------------------------
    def step(self) -> None:
        """One pass of STEPS' loop body; on any exception, none of it."""
        saved = self._snapshot()
        try:
            self.nsteps += 1
            self.sense()
            self.calc_act()
            self.act()
            self.eval()
            self.learn_net()
            self.show_state()
            if reads(self.config, self.nsteps):
                self.traces()
        except BaseException:
            self._restore(saved)
            raise

    def _snapshot(self) -> tuple:
        """Everything a step changes in the machine (not the plant)."""
        net = self.network
        return (
            copy.copy(self.random),  # RND, and a stream's count
            self.p,
            self.pold,
            self.r,
            self.nsteps,
            [row[:] for row in net.w],
            net.x[:],
            net.s[:],
            net.y[:],
            net.yold[:],
            net.a[:],
            self.last_position,
            self.velocity,
            self.learning.snapshot() if self.learning is not None else None,
            None if self.hidden is None else layers.layer_state(self.hidden),
        )

    def _restore(self, saved: tuple) -> None:
        net = self.network
        (
            self.random,
            self.p,
            self.pold,
            self.r,
            self.nsteps,
            net.w,
            net.x,
            net.s,
            net.y,
            net.yold,
            net.a,
            self.last_position,
            self.velocity,
            learned,
            hidden,
        ) = saved
        if learned is not None:
            self._learned.restore(learned)
        if hidden is not None:
            layers.set_layer_state(self.hidden, hidden)

    def steps(
        self,
        n: int,
        *,
        should_stop: Callable[[], bool] | None = None,
        progress: Callable[[int, int], None] | None = None,
    ) -> None:
        """n STEPS: SHOW-PRMS, n steps (FORTH-79: at least one), the end lines.

        n is any int here; the shell's `n STEPS` hands it a 16-bit cell.

        `should_stop` is asked before each step after the first; a run it
        stops ends at that step boundary as a finished run would.
        `progress(done, total)` is told after each step. An exception in a
        step ends the run after the last completed step and propagates.
        """
        total = max(1, integer("steps", "n", n))
        self.show_prms()
        if fastpath.applies(self):
            self._fast_steps(total, should_stop, progress)
        else:
            self._general_steps(total, should_stop, progress)
        self._write("\n")
        if self.longv < 0:
            self._write(printing.very_short_line(self.nsteps, self._shown(self.last_position)))

    def _fast_steps(self, total: int, should_stop, progress) -> None:
        """The loop of STEPS fused (:mod:`asn.core.fastpath`): the machine is
        written once, at the end; on any exception it is brought to the last
        completed step (a silent rerun from the untouched start)."""
        start = self._fast_state()
        write = self.out.write if self.out is not None and self.longv == 0 else None
        done = [0]
        try:
            final = fastpath.run(start, total, write, should_stop, progress, done)
        except BaseException:
            if done[0]:
                self._take_fast_state(fastpath.run(start, done[0]))
            raise
        self._take_fast_state(final)

    def _fast_state(self) -> fastpath.State:
        net, plant = self.network, self._simulated_arm
        return fastpath.State(
            c=self.c,
            std=self.std,
            stepsize=plant.stepsize,
            goal=tuple(plant.goal),
            rnd=self.random.state,
            p=self.p,
            pold=self.pold,
            r=self.r,
            nsteps=self.nsteps,
            w=net.w,
            x=net.x,
            s=net.s,
            y=net.y,
            position=tuple(plant.position),
        )

    def _take_fast_state(self, state: fastpath.State) -> None:
        """The fused loop's variables, into the machine and the arm."""
        net = self.network
        self.random.state = state.rnd
        self.p, self.pold, self.r, self.nsteps = state.p, state.pold, state.r, state.nsteps
        net.w, net.x, net.s, net.y = state.w, state.x, state.s, state.y
        self._simulated_arm.position = self.last_position = state.position

    @property
    def _simulated_arm(self) -> CartesianManipulator:
        """The simulated arm the fused step runs on (:func:`asn.core.fastpath.applies`)."""
        assert isinstance(self.plant, CartesianManipulator)
        return self.plant

    def _general_steps(self, total: int, should_stop, progress) -> None:
        """The loop of STEPS, one word at a time."""
        done = 0
        while done < total:
            if done and should_stop is not None and should_stop():
                break
            self.step()
            done += 1
            if progress is not None:
                progress(done, total)

    def init(self) -> None:
        """INIT: goal 0 0 0, ZERO-NET, EVAL, TRACES, SHOW-PRMS, SHOW-STATE.

        R, P, POLD and RND are left as they were, as in the listing. The
        network is zeroed only once the plant has evaluated.
        """
        self.set_goal(*(0 for _ in self.last_position))
        self._write(printing.GOAL_LINE)
        payoff = self.plant.eval()
        self.zero_net()
        self.p = payoff
        if self._long:
            self._write(printing.eval_line(self.p))
        self.traces()
        self.show_prms()
        self.show_state()

    def long(self) -> None:
        """LONG: show every substep."""
        self.longv = LONG

    def short(self) -> None:
        """SHORT: the step number and position at each step."""
        self.longv = SHORT

    def very_short(self) -> None:
        """VERY-SHORT: only the last step of a run."""
        self.longv = VERY_SHORT

    def test(self) -> list[tuple[int, ...]]:
        """TEST (block 318): 95 silent and 5 shown noise-free moves.

        STD is 0 meanwhile and restored after (also on an error); the
        display is left SHORT. No EVAL and no step count, as in the
        original. Returns the five positions it shows.
        """
        saved_std = self.std
        self.std = 0
        shown = []
        try:
            self.very_short()
            for _ in range(95):
                self.sense()
                self.calc_act()
                self.act()
            self.short()
            for _ in range(5):
                self.sense()
                self.calc_act()
                self.act()
                self.show_state()
                shown.append(self.last_position)
        finally:
            self.std = saved_std
        return shown

    # -- save and restore (asn.core.persistence) ----------------------------
    def to_dict(self) -> dict:
        """Every variable of the machine, as plain JSON values (see asn.core.persistence)."""
        return persistence.to_dict(self)

    @classmethod
    def from_dict(
        cls, data: dict, *, out: TextIO | None = None, plant: Plant | None = None
    ) -> Machine:
        """A machine from :meth:`to_dict`'s form; StateFileError if malformed."""
        return persistence.from_dict(cls, data, out=out, plant=plant)

    def reconfigured(self, **options) -> Machine:
        """A new machine of this configuration with `options` changed (ZERO-NET)."""
        return persistence.reconfigured(self, **options)

    def save(self, path) -> None:
        """Write the whole machine to a JSON file, atomically."""
        persistence.save(self, path)

    @classmethod
    def restore(cls, path, *, out: TextIO | None = None, plant: Plant | None = None) -> Machine:
        """A machine read from a file written by :meth:`save` (on `plant`, if given)."""
        return persistence.restore(cls, path, out=out, plant=plant)


_CELL_VARIABLES = frozenset(VARIABLES)
_FLOAT_VARIABLES = frozenset(("p", "pold", "r"))  # floats in the float variant

PLANT_PROTOCOL = ("stepsize", "goal", "sense", "act", "eval", "move_to", "set_goal")
"""What a plant must have (:class:`asn.core.plant.Plant`): STEPSIZE, the goal, and
SENSE, ACT, EVAL, MOVE-TO and !GOAL as methods."""

_MISSING = object()


def _variable(arith, name: str, value):
    """A block 300 variable as stored (a cell, or a float for P POLD R in float),
    or a TypeError: a bool, a string or (but for those floats) a float is refused."""
    floats = arith.is_float and name in _FLOAT_VARIABLES
    if isinstance(value, bool) or not isinstance(value, Real if floats else Integral):
        wanted = "a number" if floats else "int"
        raise TypeError(f"Machine.{name} must be {wanted}, not {type(value).__name__}")
    return arith.variable(name, value)


def _check_protocol(plant: object) -> None:
    """A plant has every member of :data:`PLANT_PROTOCOL` (the methods callable),
    read without calling a property, or a TypeError names what it lacks."""
    lacking = []
    for name in PLANT_PROTOCOL:
        member = inspect.getattr_static(plant, name, _MISSING)
        is_method = name not in ("stepsize", "goal")
        if member is _MISSING or (is_method and not callable(getattr(plant, name))):
            lacking.append(f"{name}()" if is_method else name)
    if lacking:
        raise TypeError(
            "a plant must have stepsize, goal, sense(), act(moves), eval(), move_to(*joints) "
            f"and set_goal(*goal) (asn.core.plant.Plant); {type(plant).__name__} lacks "
            + ", ".join(lacking)
        )


def _arm(config: Config) -> CartesianManipulator:
    """The simulated arm of a configuration (float64 in the float variant)."""
    return arithmetic.for_config(config).arm(config=config)


def _sensed_joints(plant: Plant) -> int:
    """A driver's joint count, as its first reading says (Config checks 1..8)."""
    try:
        return len(tuple(plant.sense()))
    except TypeError:
        raise PlantError("the plant's sense() did not return a sequence") from None


def _check_plant(plant: Plant, config: Config) -> None:
    """A given plant must move as the configuration's actuator says."""
    actuator = getattr(plant, "actuator", "increment")
    if actuator != config.actuator:
        raise ValueError(
            f"actuator {config.actuator!r} needs a plant that moves that "
            f"way; this plant's actuator is {actuator!r}"
        )
    plant_config = getattr(plant, "config", None)
    if isinstance(plant_config, Config) and plant_config != config:
        raise ValueError("the plant was built for another configuration than the machine's")
    if config.obstacle is not None and not isinstance(plant, CartesianManipulator):
        raise ValueError("obstacle needs the simulated arm: a driver's plant has its own walls")


def _rest(config: Config) -> tuple:
    """A velocity of zero per joint (0.0 in the float variant)."""
    return (arithmetic.for_config(config).zero,) * config.joints
