"""The manipulator side: the plant interface and the simulated arm.

Ports the machine-dependent words of block 313 (SENSE's reading of the
joints, ACT, EVAL, STEPSIZE) and block 314 (MOVE-TO, !GOAL, with GOAL and
@GOAL of block 313). The report asked the Robotics Group for just these four
words; :class:`Plant` is that contract, and a driver for a real arm, or
another simulator, implements it. SENSE's encoding of joints into the ASN's
inputs is not the plant's business: it lives in :mod:`asn.core.machine`.

The machine's side of the contract: it senses once per step and prints that
reading; a :class:`PlantError` raised by any call leaves the machine at its
last completed step. The simulated arm has three joints by default and
refuses any other count of values (ValueError); given a
:class:`~asn.core.config.Config` it has that configuration's joints (1..8) and
moves by its actuator (:mod:`asn.core.actuators`): with "velocity" and
"acceleration" it carries a velocity per joint, zeroed by MOVE-TO. With
``config.obstacle`` ACT cannot enter the box (:func:`asn.core.actuators.block`);
MOVE-TO can.
:class:`FloatArm` is the same arm in float64 (``arithmetic="float"``). A
driver has as many joints as its `sense` returns.

>>> arm = CartesianManipulator()
>>> arm.move_to(10, 10, 10); arm.eval()
300
>>> arm.act((-1, -1, -1)); arm.sense(), arm.eval()
((9, 9, 9), 243)
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Protocol, runtime_checkable

import numpy as np

from asn.cells import add, cell, star_slash, sub
from asn.core.actuators import act as actuate
from asn.core.actuators import act_float, block
from asn.core.config import Config

Joints = tuple[int, ...]
"""One cell per joint (three for the 1982 arm)."""


class PlantError(Exception):
    """A plant could not sense, act, evaluate or move (a driver's failure).

    The machine lets it through unchanged and stays at its last completed
    step; the shell reports it as one line.
    """


@runtime_checkable
class Plant(Protocol):
    """What the ASN needs from a manipulator (report section 2.3.3).

    Every value is a 16-bit cell in the plant's own units (counter
    increments will do).
    """

    stepsize: int
    """STEPSIZE (block 313): joint units moved per unit of action."""

    @property
    def goal(self) -> Joints:
        """The goal !GOAL set, one cell per joint."""
        ...

    def sense(self) -> Joints:
        """SENSE ( -- JX JY JZ ): the current joint variables."""
        ...

    def act(self, moves: Sequence[int]) -> None:
        """ACT ( JX JY JZ -- ): move each joint by moves[i] * STEPSIZE.

        One move per joint, each a cell: -1, 0 or +1 with the listing's
        exponents (`Y 1 YEXP 0 0 *E`); another YEXP gives other cells, as
        in the listing. A driver may refuse more with a PlantError.
        """
        ...

    def eval(self) -> int:
        """EVAL ( -- distance ): the distance encoder's reading (the payoff)."""
        ...

    def move_to(self, *joints: int) -> None:
        """MOVE-TO ( JX JY JZ -- ): place the end effector, one cell per joint."""
        ...

    def set_goal(self, *goal: int) -> None:
        """!GOAL ( GX GY GZ -- ): where the distance encoder measures from."""
        ...


class CartesianManipulator:
    """The report's crude simulation: linear joints, nothing clamped.

    ACT adds `move * STEPSIZE` to each joint; EVAL returns the sum of the
    squared joint errors, each square by `DUP 1 */`, all in 16-bit cells, so
    far from the goal the payoff wraps as the original's did. Positions,
    goals, moves and STEPSIZE are refused (ValueError) unless they are
    integers; they are wrapped to cells; moves must already be cells.

    With a `config` the arm has ``config.joints`` joints and ACT follows
    ``config.actuator``: the moves are then u = y/1.00 per joint (-1, 0 or
    1), or with "variable" the activations S + noise in hundredths, and
    :func:`asn.core.actuators.act` gives the new position and velocity.
    """

    JOINTS = 3
    _arrival: tuple | None = None  # where :meth:`arrive` says the running ACT ends

    def __init__(
        self,
        position: Sequence[int] | None = None,
        goal: Sequence[int] | None = None,
        stepsize: int = 1,
        *,
        config: Config | None = None,
    ):
        self.config = config if config is not None else Config()
        self.joints = self.config.joints
        zeros = (0,) * self.joints
        # tuples of cells; of floats in FloatArm
        self.position: tuple = self._values(zeros if position is None else position, "position")
        self.goal = self._values(zeros if goal is None else goal, "goal")
        self.velocity: tuple = zeros
        self.stepsize = stepsize

    def _values(self, values: Sequence[int], what: str, *, wrap: bool = True) -> tuple:
        return _joints(values, what, self.joints, wrap=wrap)

    @property
    def actuator(self) -> str:
        """How ACT's moves move the joints (:data:`asn.core.config.ACTUATORS`)."""
        return self.config.actuator

    @property
    def stepsize(self) -> int:
        """STEPSIZE (block 313), a cell: wrapped on store."""
        return self._stepsize

    @stepsize.setter
    def stepsize(self, value: int) -> None:
        self._stepsize = cell(_integer(value, "stepsize"))

    def sense(self) -> Joints:
        return self.position

    def arrive(self, moves: Sequence, position: Sequence, velocity: Sequence) -> None:
        """ACT when the machine has worked out where these moves take the arm.

        The arm takes `position` and `velocity` (ACT's arithmetic, block 313,
        computed once by :class:`asn.core.machine.Machine`) instead of
        computing them again; it goes through :meth:`act`, so that a
        subclass's ACT (one that fails, say) still runs.
        """
        self._arrival = (tuple(position), tuple(velocity))
        try:
            self.act(moves)
        finally:
            self._arrival = None

    def act(self, moves: Sequence[int]) -> None:
        """ACT: `I @POS move STEPSIZE @ * + I !POS` for each joint (increment).

        The other actuators: :func:`asn.core.actuators.act` with these moves.
        """
        moves = self._values(moves, "moves", wrap=False)
        if self._arrival is not None:
            self.position, self.velocity = self._arrival
            return
        moved = actuate(
            self.config, self.position, self.velocity, moves, moves, self.stepsize, yexp=0
        )
        self.position, self.velocity = block(self.config.obstacle, self.position, *moved)

    def eval(self) -> int:
        total = 0
        for p, g in zip(self.position, self.goal, strict=False):
            error = sub(p, g)
            total = add(total, star_slash(error, error, 1))
        return total

    def move_to(self, *joints: int) -> None:
        """MOVE-TO ( j1 .. jn -- ): place the arm, at rest."""
        self.position = self._values(joints, "position")
        self.velocity = (0,) * self.joints

    def set_goal(self, *goal: int) -> None:
        """!GOAL ( g1 .. gn -- )."""
        self.goal = self._values(goal, "goal")


class FloatArm(CartesianManipulator):
    """The arm of ``arithmetic="float"``: float64 joints, nothing wrapped.

    ACT is :func:`asn.core.actuators.act_float`; EVAL is sum (p_i - g_i)**2 as a
    float. Positions stay integral except with the "variable" actuator.
    The goal and STEPSIZE stay cells.
    """

    def __init__(
        self, position=None, goal=None, stepsize: int = 1, *, config: Config | None = None
    ):
        super().__init__(None, goal, stepsize, config=config)
        self.velocity = (0.0,) * self.joints
        self.move_to(*(self.position if position is None else position))

    def act(self, moves: Sequence[float]) -> None:
        moves = tuple(float(m) for m in moves)
        if len(moves) != self.joints:
            raise ValueError(f"moves: expected {self.joints} joint values, got {len(moves)}")
        if self._arrival is not None:
            self.position, self.velocity = self._arrival
            return
        position, velocity = act_float(
            self.config, list(self.position), list(self.velocity), moves, moves, self.stepsize
        )
        self.position, self.velocity = block(
            self.config.obstacle, self.position, position.tolist(), velocity.tolist()
        )

    def eval(self) -> float:  # type: ignore[override]  # the float variant's payoff
        """Each square a product, as the batch's (C's pow may round x**2 otherwise)."""
        errors = [p - g for p, g in zip(self.position, self.goal, strict=False)]
        return float(sum(e * e for e in errors))

    def move_to(self, *joints) -> None:
        """MOVE-TO: the joints as floats (integers wrapped to cells first), at rest."""
        values = tuple(joints)
        if len(values) != self.joints:
            raise ValueError(f"position: expected {self.joints} joint values, got {len(values)}")
        self.position = tuple(
            float(cell(_integer(v, "position"))) if not isinstance(v, float) else _finite(v)
            for v in values
        )
        self.velocity = (0.0,) * self.joints


def axis_cells(values: Sequence[int], axes: int, word: str) -> Joints:
    """A driver's `axes` joints as cells; PlantError naming `word` for another count.

    >>> axis_cells((1, 2, 70000), 3, "MOVE-TO")
    (1, 2, 4464)
    """
    if len(values) != axes:
        raise PlantError(f"{word}: this plant has {axes} axes, not {len(values)}")
    return tuple(cell(int(v)) for v in values)


def _finite(value: float) -> float:
    if value != value or value in (float("inf"), float("-inf")):
        raise ValueError(f"position: expected finite numbers, got {value!r}")
    return value


def _joints(
    values: Sequence[int],
    what: str,
    joints: int = CartesianManipulator.JOINTS,
    *,
    wrap: bool = True,
) -> Joints:
    """One cell per joint: wrapped, or (wrap=False) refused outside a cell."""
    values = tuple(values)
    if len(values) != joints:
        raise ValueError(f"{what}: expected {joints} joint values, got {len(values)}")
    ints = tuple(_integer(v, what) for v in values)
    if not wrap and any(cell(v) != v for v in ints):
        raise ValueError(f"{what}: each must be a cell, -32768..32767, got {list(ints)}")
    return tuple(cell(v) for v in ints)


def _integer(value, what: str) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise ValueError(f"{what}: expected integers, got {value!r}")
    return int(value)
