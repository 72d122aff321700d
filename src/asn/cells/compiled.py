"""The 1982 program's step compiled: the extension asn.cells._step1982.

Ports STEPS' loop body (block 317) of the 1982 program: SENSE (block 313),
CALC-ACT and CELLNC (block 305) with GAUSS (block 303), ACT and EVAL
(block 313), REINF, UPDATE-WS and LEARN-NET (block 306), TRACES (block 308)
and what STEPS records, k steps of a chunk of machines in one call.
``_step1982.c`` beside this file is the arithmetic of the numpy words of
:mod:`asn.batch.lane1982`, cell for cell (the tests hold the two lanes
equal on every array and recording); the numpy lane stays the reference.

The package's build compiles it (``setup.py``, an optional extension,
-O3, never for the build machine's CPU). The C holds its loop for several
instruction sets and :func:`isa` picks the widest this CPU has, so an
installed package runs on any CPU of its platform and uses its vector
unit. Two environment variables steer it, read at each call:

- ``ASN_ENGINE=numpy``: the numpy lane, as if the extension were not built;
- ``ASN_ISA=baseline`` (or ``avx2``, ``avx512``): that instruction set, if
  this CPU and build have it (else a ValueError says which they have).

:func:`engine` names what runs: ``"c/avx512"``, ``"c/avx2"``,
``"c/baseline"`` or ``"numpy"``. :func:`step` takes a lane (an object whose
arrays are those of :class:`asn.batch.lane1982.Lane1982`: cells as
contiguous int16 rows with the machines last, RND as int64) and runs it;
core/ and batch/ can both call it, it imports neither. :func:`step_one` runs
one machine held as plain arrays of cells (:data:`ONE_ROWS`), for the scalar
machine's silent steps, without a lane's arrays to build.
"""

from __future__ import annotations

import importlib
import os
from array import array
from types import ModuleType

import numpy as np

__all__ = [
    "ONE_CELLS",
    "ONE_ROWS",
    "address",
    "available",
    "chosen_isa",
    "engine",
    "isa",
    "load",
    "step",
    "step_one",
]

_MODULE: ModuleType | None = None
_TRIED = False
_CELLS = ("pos", "goal", "w", "x", "s", "sgn", "p", "pold", "r", "c", "std", "stepsize")
_ROWS = {"pos": 3, "goal": 3, "w": 18, "x": 6, "s": 3, "sgn": 3}
ONE_ROWS = tuple((name, _ROWS.get(name, 1)) for name in _CELLS)
""":func:`step_one`'s cells in order, (name, rows): POS 3, GOAL 3, W 18 (row by row),
X 6, S 3, the signs of Y 3, P, POLD, R, C, STD, STEPSIZE (42 in all)."""
_ONE_OFFSETS = [sum(rows for _, rows in ONE_ROWS[:i]) for i in range(len(ONE_ROWS))]
ONE_CELLS = sum(rows for _, rows in ONE_ROWS)
_RECORDED = {"position": np.int16, "payoff": np.int16, "reinforcement": np.int16}


def load() -> ModuleType | None:
    """The compiled step (``run``, ``isas``), or None where the build had no compiler
    or ``ASN_ENGINE=numpy`` is set."""
    global _MODULE, _TRIED
    if os.environ.get("ASN_ENGINE", "").strip().lower() == "numpy":
        return None
    if not _TRIED:
        _TRIED = True
        try:
            _MODULE = importlib.import_module("asn.cells._step1982")
        except ImportError:
            _MODULE = None
    return _MODULE


def available() -> list[str]:
    """The instruction sets built that this CPU has, narrowest first ([] without the build)."""
    module = load()
    return [] if module is None else list(module.isas())


def isa() -> str | None:
    """The instruction set the step runs with: ``ASN_ISA`` if set, else the widest; None
    where the numpy lane runs."""
    return chosen_isa(available())


def chosen_isa(names: list[str]) -> str | None:
    """Of the instruction sets built and here (narrowest first), ``ASN_ISA``'s if set,
    else the widest; None where there are none (the numpy lanes run)."""
    if not names:
        return None
    wanted = os.environ.get("ASN_ISA", "").strip().lower()
    if not wanted:
        return names[-1]
    if wanted not in names:
        raise ValueError(f"ASN_ISA={wanted} is not available here; choose from {', '.join(names)}")
    return wanted


def engine() -> str:
    """What steps a 1982 chunk: ``"c/<isa>"`` or ``"numpy"``."""
    name = isa()
    return "numpy" if name is None else "c/" + name


def address(array: np.ndarray, dtype, shape: tuple[int, ...]) -> int:
    """The data address of a C-contiguous array of that dtype and shape, checked."""
    if array.dtype != dtype or array.shape != shape or not array.flags.c_contiguous:
        raise ValueError(
            f"expected a contiguous {np.dtype(dtype)} array {shape}, got "
            f"{array.dtype} {array.shape}"
        )
    if not array.flags.writeable:
        raise ValueError("the step's arrays must be writeable")
    return int(array.ctypes.data)


def _rows(lane, name: str, k: int) -> np.ndarray:
    """The lane's array `name` as rows of k cells (the weights' (3, 6, k) as (18, k))."""
    array = getattr(lane, name)
    if name == "w" and array.shape == (3, 6, k) and array.flags.c_contiguous:
        return array.reshape(18, k)  # a view, never a copy
    return array.reshape(1, k) if array.ndim == 1 else array


def _records(out: dict | None, every: int, n: int, lo: int, k: int) -> tuple[int, list[int]]:
    """The batch's size and the recording's four addresses (0 where not recorded)."""
    if not every or not out:
        return 0, [0, 0, 0, 0]
    total = next(iter(out.values())).shape[1]
    if not 0 <= lo <= lo + k <= total:
        raise ValueError(f"machines {lo}..{lo + k} are not in a recording of {total}")
    rows = n // every
    addresses = []
    for name in ("position", "payoff", "reinforcement", "distance2"):
        if name not in out:
            addresses.append(0)
            continue
        shape = (rows, total, 3) if name == "position" else (rows, total)
        dtype = _RECORDED.get(name, np.float64)
        addresses.append(address(out[name], dtype, shape))
    return total, addresses


def step(lane, n: int, every: int = 0, out: dict | None = None, lo: int = 0) -> None:
    """n passes of STEPS' body over the lane's k machines, in place, compiled.

    Records every `every` steps into ``out`` (the arrays of
    :func:`asn.batch.arrays.recording`), at machines lo..lo+k of the batch.
    Raises RuntimeError where the extension is not there (see :func:`load`).
    """
    module = load()
    name = isa()
    if module is None or name is None:
        raise RuntimeError("the compiled step is not built here (or ASN_ENGINE=numpy)")
    k = lane.rnd.shape[0]
    addresses = [address(_rows(lane, f, k), np.int16, (_ROWS.get(f, 1), k)) for f in _CELLS]
    addresses.append(address(lane.rnd, np.int64, (k,)))
    total, recorded = _records(out, every, n, lo, k)
    module.run(name, k, n, every, lo, total, *addresses, *recorded)


def step_one(cells: array, rnd: array, n: int) -> None:
    """n passes of STEPS' body over one machine, in place, compiled.

    `cells` is an ``array("h")`` of :data:`ONE_CELLS` cells laid out as
    :data:`ONE_ROWS`, `rnd` an ``array("q")`` of one RND state. Raises
    RuntimeError where the extension is not there (see :func:`load`).
    """
    module = load()
    name = isa()
    if module is None or name is None:
        raise RuntimeError("the compiled step is not built here (or ASN_ENGINE=numpy)")
    if cells.typecode != "h" or len(cells) != ONE_CELLS:
        raise ValueError(f"expected an array('h') of {ONE_CELLS} cells")
    if rnd.typecode != "q" or len(rnd) != 1:
        raise ValueError("expected an array('q') of one RND state")
    base = cells.buffer_info()[0]
    addresses = [base + 2 * offset for offset in _ONE_OFFSETS]
    module.run(name, 1, n, 0, 0, 0, *addresses, rnd.buffer_info()[0], 0, 0, 0, 0)
