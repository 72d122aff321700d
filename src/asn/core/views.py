"""The machine's Python API: block 300's variables and the network as views.

Ports nothing new: RND, STEPSIZE, the position (SENSE, block 313), the
goal (@GOAL), W, X, S, Y and P, POLD, R of blocks 300-306 read and set as
Python values, for :class:`asn.core.machine.Machine` (which this mixin
is part of). Every store is wrapped to a cell, as `!` does.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from asn.cells import cell, ucell
from asn.core.plant import CartesianManipulator, Plant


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
        self.random.state = ucell(int(value))

    @property
    def stepsize(self) -> int:
        return self.plant.stepsize

    @stepsize.setter
    def stepsize(self, value: int) -> None:
        self.plant.stepsize = cell(int(value))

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
        array = np.asarray(value)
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
        array = np.asarray(value)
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
