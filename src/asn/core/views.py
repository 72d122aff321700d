"""The machine's Python API: block 300's variables and the network as views.

Ports nothing new: RND, STEPSIZE, the position (SENSE, block 313), the
goal (@GOAL), W, X, S, Y and P, POLD, R of blocks 300-306 read and set as
Python values, for :class:`asn.core.machine.Machine` (which this mixin
is part of). Every store is wrapped to a cell, as `!` does.
"""

from __future__ import annotations

from numbers import Integral, Real
from typing import Any

import numpy as np

from asn.cells import cell, ucell
from asn.core.plant import CartesianManipulator, Plant


def integer(function: str, name: str | int, value: Any) -> int:
    """`value` as an int, or the TypeError Python's own functions raise, naming
    the argument (by its name, or its position from 1); a bool is not an int.

    >>> integer("steps", "n", "3")
    Traceback (most recent call last):
    TypeError: steps() argument 'n' must be int, not str
    """
    if isinstance(value, bool) or not isinstance(value, Integral):
        raise TypeError(f"{function}() argument {_named(name)} must be int, not {_kind(value)}")
    return int(value)


def real(function: str, name: str | int, value: Any) -> None:
    """A TypeError naming the argument unless `value` is a number (int or float; no bool)."""
    if isinstance(value, bool) or not isinstance(value, Real):
        raise TypeError(
            f"{function}() argument {_named(name)} must be a number, not {_kind(value)}"
        )


def integers(function: str, name: str, values: Any, *, floats: bool = False) -> np.ndarray:
    """`values` as an array of whole numbers (any numbers, with `floats`), or a
    TypeError naming the argument. A scalar is held to :func:`integer` (or
    :func:`real`); an array may hold whole floats (``w / 1``), never a
    fraction, a bool or a string."""
    if np.ndim(values) == 0 and not isinstance(values, np.ndarray):
        (real if floats else integer)(function, name, values)
    array = np.asarray(values)
    kind = array.dtype.kind
    whole = kind != "f" or (np.isfinite(array).all() and np.array_equal(array, np.trunc(array)))
    fraction = not floats and not whole
    if array.size and (kind not in "iuf" or fraction):
        wanted = "numbers" if floats else "whole numbers"
        raise TypeError(f"{function}() argument {_named(name)} must be {wanted}, not {array.dtype}")
    return array


def _named(name: str | int) -> str:
    return f"'{name}'" if isinstance(name, str) else str(name)


def _kind(value: Any) -> str:
    return type(value).__name__


class MachineViews:
    """The views of :class:`~asn.core.machine.Machine` (its plant, network and RND)."""

    random: Any
    plant: Plant
    network: Any
    hidden: Any
    arith: Any
    p: Any
    pold: Any
    r: Any

    @property
    def rnd(self) -> int:
        """RND as an unsigned 16-bit state."""
        return self.random.state

    @rnd.setter
    def rnd(self, value: int) -> None:
        self.random.state = ucell(integer("rnd", "value", value))

    @property
    def stepsize(self) -> int:
        return self.plant.stepsize

    @stepsize.setter
    def stepsize(self, value: int) -> None:
        self.plant.stepsize = cell(integer("stepsize", "value", value))

    @property
    def position(self) -> tuple[int, ...]:
        """The joints as the plant reports them now (one round trip).

        Read only: MOVE-TO (:meth:`move_to`) places the arm.
        """
        return tuple(self.plant.sense())

    @property
    def goal(self) -> tuple[int, ...]:
        return tuple(self.plant.goal)

    @property
    def weights(self) -> np.ndarray:
        """w_ji in hundredths, shape (cells, inputs); a copy."""
        return np.array(self.network.w, dtype=np.int64)

    @weights.setter
    def weights(self, value) -> None:
        array = integers("weights", "value", value)
        net = self.network
        if array.shape != (net.cells, net.inputs):
            raise ValueError(f"weights must have shape {(net.cells, net.inputs)}")
        net.w = [[cell(int(v)) for v in row] for row in array]

    @property
    def hidden_weights(self) -> np.ndarray | None:
        """The hidden layer's w_hi, shape (hidden, inputs); a copy; None without one."""
        if self.hidden is None:
            return None
        return np.array(self.hidden.w, dtype=self.arith.weight_dtype)

    @hidden_weights.setter
    def hidden_weights(self, value) -> None:
        if self.hidden is None:
            raise ValueError("hidden_weights needs a hidden layer (hidden=1..32)")
        array = integers("hidden_weights", "value", value, floats=self.arith.is_float)
        layer = self.hidden
        if array.shape != (layer.cells, layer.inputs):
            raise ValueError(f"hidden_weights must have shape {(layer.cells, layer.inputs)}")
        layer.w = [[self.arith.weight(v) for v in row] for row in array]

    @property
    def x(self) -> np.ndarray:
        return np.array(self.network.x, dtype=np.int64)

    @property
    def s(self) -> np.ndarray:
        return np.array(self.network.s, dtype=np.int64)

    @property
    def y(self) -> np.ndarray:
        return np.array(self.network.y, dtype=np.int64)

    payoff = property(lambda self: self.p, lambda self, v: setattr(self, "p", v))
    old_payoff = property(lambda self: self.pold, lambda self, v: setattr(self, "pold", v))
    reinforcement = property(lambda self: self.r, lambda self, v: setattr(self, "r", v))

    @property
    def driver(self) -> Plant | None:
        """The driver's plant this machine runs on; None on the simulated arm."""
        return None if isinstance(self.plant, CartesianManipulator) else self.plant
