"""The session every machine of a census runs: Appendix A's, by default.

Not a word of the listing: the parameters of the session that Appendix A
types (`13 R !` left from earlier work, `10 10 10 MOVE-TO`, INIT, learning
STEPS with C 100 and STD 200, then `0 C ! 0 STD !` and five frozen runs of
100 STEPS from the starts of the results table), gathered in one frozen
value that the census, sweeps and plots share.

>>> APPENDIX_A.learn_steps, APPENDIX_A.steps_per_run()
((1000, 2000), 2500)
>>> APPENDIX_A.replace(c=10).c
10
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any

from asn.core.config import Config

FROZEN_STARTS = ((50, 20, -70), (-80, 5, -65), (10, 70, -55), (60, 60, 60), (70, -2, -55))
APPENDIX_A_ENDS = ((0, 2, -3), (0, 3, -3), (0, 2, -3), (0, 2, -3), (0, 3, -3))
TAIL = 8  # positions kept at the end of a frozen run
CELL_RANGE = (-32768, 32767)  # C and STD are 16-bit cells


@dataclass(frozen=True)
class Session:
    """The parameters of the session each machine runs (Appendix A's by default).

    `learn_steps` are the learning checkpoints, strictly increasing (learning
    runs to the last); `c` and `std` the learning phase's C and STD, cells;
    each frozen run is `frozen_steps` STEPS (at least :data:`TAIL`) from one
    of `frozen_starts`; `r` is R before INIT; with `curve_every` > 0 the
    census records the payoff every `curve_every` learning steps; `config`
    is the machines' configuration (the 1982 program's by default; its
    starts are three joints).
    """

    start: tuple[int, ...] = (10, 10, 10)
    learn_steps: tuple[int, ...] = (1000, 2000)
    c: int = 100
    std: int = 200
    frozen_starts: tuple[tuple[int, ...], ...] = FROZEN_STARTS
    frozen_steps: int = 100
    r: int = 13
    curve_every: int = 0
    config: Config = Config()

    def __post_init__(self) -> None:
        learn_steps = tuple(int(n) for n in self.learn_steps)
        _check_checkpoints(learn_steps)
        frozen_steps = int(self.frozen_steps)
        if frozen_steps < TAIL:
            raise ValueError(f"frozen runs need at least {TAIL} steps")
        values = {
            "start": tuple(int(v) for v in self.start),
            "learn_steps": learn_steps,
            "c": _cell_parameter(self.c, "C"),
            "std": _cell_parameter(self.std, "STD"),
            "frozen_starts": tuple(tuple(int(v) for v in s) for s in self.frozen_starts),
            "frozen_steps": frozen_steps,
            "r": int(self.r),
            "curve_every": int(self.curve_every),
        }
        for name, value in values.items():
            object.__setattr__(self, name, value)  # frozen: set once, here

    def as_dict(self) -> dict[str, Any]:
        """The session as plain JSON (curve_every, a recording choice, left out;
        the configuration only when it is not the 1982 program's).

        >>> "config" in APPENDIX_A.as_dict(), APPENDIX_A.replace(
        ...     config=Config(encoder="boxes")).as_dict()["config"]["encoder"]
        (False, 'boxes')
        """
        out = {
            "start": list(self.start),
            "learn_steps": list(self.learn_steps),
            "c": self.c,
            "std": self.std,
            "frozen_starts": [list(s) for s in self.frozen_starts],
            "frozen_steps": self.frozen_steps,
            "r": self.r,
        }
        if self.config != Config():
            out["config"] = self.config.to_dict()
        return out

    def steps_per_run(self) -> int:
        """Steps one machine runs: learning to the last checkpoint, then the frozen runs."""
        return self.learn_steps[-1] + self.frozen_steps * len(self.frozen_starts)

    def replace(self, **changes: Any) -> Session:
        """This session with some parameters changed (checked as a new one)."""
        return dataclasses.replace(self, **changes)


def _check_checkpoints(learn_steps: tuple[int, ...]) -> None:
    """Positive and strictly increasing: a checkpoint out of order is refused."""
    if not learn_steps or learn_steps[0] < 1:
        raise ValueError("learning checkpoints must be positive step counts")
    for before, after in zip(learn_steps, learn_steps[1:], strict=False):
        if after <= before:
            raise ValueError(f"learning checkpoints must increase, got {before} then {after}")


def _cell_parameter(value: int, name: str) -> int:
    """C or STD as given; a value outside a cell would be run wrapped, so refuse it."""
    value = int(value)
    low, high = CELL_RANGE
    if not low <= value <= high:
        raise ValueError(f"{name} must be a cell, {low}..{high}, got {value}")
    return value


APPENDIX_A = Session()
