"""The machine's two arithmetics: 16-bit cells (1982) or float64.

Ports what depends on ``arithmetic`` in blocks 300-317: how block 300's
P, POLD and R are stored, SENSE's check and coding of a reading (block
313), ACT's moves `I @Y 1 YEXP @ 0 0 *E` and its arithmetic (block 313,
:mod:`asn.core.actuators`), REINF's `POLD P -` (block 306), and how
SHOW-NET, SHOW-STATE and the payoff critic's row print values (blocks
310-311). A :class:`~asn.core.machine.Machine` picks one at construction
(:func:`for_config`) and asks it, never testing the arithmetic again.

>>> for_config(Config()).reinf(3, 32767), for_config(Config(arithmetic="float")).reinf(3.0, 32767.0)
(-32764, -32764.0)
"""

from __future__ import annotations

from collections.abc import Sequence

from asn.cells import cell, star_e, sub
from asn.core.actuators import act as actuate
from asn.core.actuators import act_float
from asn.core.config import Config
from asn.core.encoders import encode, encode_float
from asn.core.network import FloatNetwork, Network
from asn.core.plant import CartesianManipulator, FloatArm

__all__ = ["Cells", "Floats", "for_config"]

_FLOAT_VARIABLES = frozenset(("p", "pold", "r"))


def _hundredths(values: Sequence[float]) -> list[int]:
    """Floats as the cells SHOW-NET prints, rounded to hundredths."""
    return [cell(round(v * 100)) for v in values]


class Cells:
    """The listing's arithmetic: every value a signed 16-bit cell."""

    is_float = False
    network: type[Network] | type[FloatNetwork] = Network
    arm: type[CartesianManipulator] = CartesianManipulator
    zero: int | float = 0
    weight_dtype = "int64"

    @staticmethod
    def variable(name: str, value) -> int:
        """A block 300 variable as stored: wrapped to a cell."""
        return cell(int(value))

    @staticmethod
    def weight(value) -> int | float:
        return cell(int(value))

    @staticmethod
    def bad_reading(position: tuple) -> bool:
        """A reading that is not one cell per joint."""
        return not position or any(type(p) is not int or cell(p) != p for p in position)

    @staticmethod
    def encode(config: Config, position: Sequence, goal=None, velocity=None) -> list:
        return encode(config, position, goal, velocity)

    @staticmethod
    def moves(y: Sequence, yexp: int) -> list:
        """ACT's moves: `I @Y 1 YEXP @ 0 0 *E` for each joint."""
        return [star_e(int(v), 1, yexp, 0, 0) for v in y]

    @staticmethod
    def acted(config: Config, start: tuple, velocity: tuple, moves: list, stepsize: int):
        """The (position, velocity) ACT's arithmetic gives from `start`, before the obstacle."""
        return actuate(config, start, velocity, moves, moves, stepsize, yexp=0)

    @staticmethod
    def reinf(pold, p) -> int | float:
        """REINF's `POLD P -`, wrapped."""
        return sub(pold, p)

    @staticmethod
    def shown(position: Sequence) -> tuple:
        return tuple(position)

    @staticmethod
    def placed(position: Sequence) -> tuple:
        return tuple(position)

    @staticmethod
    def shown_row(values: Sequence) -> list:
        """A row (X, S, Y or a weight row) as SHOW-NET prints it."""
        return [int(v) for v in values]

    @classmethod
    def shown_layer(cls, layer) -> tuple[list, list, list, list]:
        """A layer's X, W, S and Y as SHOW-NET prints them."""
        return layer.x, layer.w, layer.s, layer.y

    @staticmethod
    def units(values: Sequence) -> Sequence:
        """A row in payoff units (PEXP 0), as the critic's row prints it."""
        return values


class Floats(Cells):
    """``arithmetic="float"``: P, POLD, R, X, W, S, Y and positions are float64."""

    is_float = True
    network = FloatNetwork
    arm = FloatArm
    zero = 0.0
    weight_dtype = "float64"

    @staticmethod
    def variable(name: str, value):
        return float(value) if name in _FLOAT_VARIABLES else cell(int(value))

    @staticmethod
    def weight(value) -> float:
        return float(value)

    @staticmethod
    def bad_reading(position: tuple) -> bool:
        if all(type(p) is float for p in position):
            return False
        return Cells.bad_reading(position)

    @staticmethod
    def encode(config: Config, position: Sequence, goal=None, velocity=None) -> list:
        return encode_float(config, list(position), goal, velocity).tolist()

    @staticmethod
    def moves(y: Sequence, yexp: int) -> list:
        """y itself: -1.0, 0.0 or 1.0."""
        return list(y)

    @staticmethod
    def acted(config: Config, start: tuple, velocity: tuple, moves: list, stepsize: int):
        position, moved = act_float(config, list(start), list(velocity), moves, moves, stepsize)
        return tuple(position.tolist()), tuple(moved.tolist())

    @staticmethod
    def reinf(pold, p) -> float:
        return pold - p

    @staticmethod
    def shown(position: Sequence) -> tuple:
        """Float joints as integers when whole, else to 0.01."""
        return tuple(int(v) if float(v).is_integer() else round(v, 2) for v in position)

    @staticmethod
    def placed(position: Sequence) -> tuple:
        return tuple(float(p) for p in position)

    @staticmethod
    def shown_row(values: Sequence) -> list:
        """In hundredths, rounded."""
        return _hundredths(values)

    @classmethod
    def shown_layer(cls, layer) -> tuple[list, list, list, list]:
        """In hundredths, rounded."""
        x, s, y = (_hundredths(v) for v in (layer.x, layer.s, layer.y))
        return x, [_hundredths(row) for row in layer.w], s, y

    @staticmethod
    def units(values: Sequence) -> Sequence:
        """Rounded to whole payoff units."""
        return [cell(round(v)) for v in values]


def for_config(config: Config) -> type[Cells]:
    """The arithmetic a configuration names."""
    return Floats if config.arithmetic == "float" else Cells
