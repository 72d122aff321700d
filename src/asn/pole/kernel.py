"""A compiled path for the pole experiment: one run in C, the extension asn.pole._kernel.

Ports no FORTH block.  ``_kernel.c`` beside this file is the same arithmetic
as the numpy lanes of :func:`asn.experiments.pole.run_batch` (the plant of
:mod:`asn.pole.cartpole`, the elements of :mod:`asn.pole.ase`,
:mod:`asn.pole.ace` and :mod:`asn.pole.baselines`), in the same order, so the
two give equal trial lengths (a test holds them equal); the constants come
from the Python modules, and the random numbers are drawn in Python, from
each run's own generator, a block at a time.  The package's build compiles
it (``setup.py``: an optional extension, floating-point contraction off);
where no C compiler was there the package installs without it,
:func:`load` returns None and the numpy lanes run instead.  The kernel
flushes subnormal numbers to zero (on x86): a trace that has decayed below
1e-308 adds less than 1e-305 to a weight, which the weight absorbs, so the
trial lengths stay those of the numpy lanes (the tests compare them), while
a subnormal operation costs a hundred times a normal one.  Only the boxes
visited since the last failure are summed over (every other box's trace is
zero).  ``run_fixed`` is the same loop for the fixed-point ASE and ACE of
:mod:`asn.pole.fixed`: int16 cells, `*E` as
:func:`asn.cells.scalar.star_e` (C's integer division truncates toward
zero, as `*/` does), sums wrapped, GAUSS's cells drawn in Python; its
constants and `*E` cases come from
:func:`asn.experiments.pole.fixed_constants`.  Nothing here is needed for
correctness, only for speed: a run that reaches 500,000 steps a trial takes
minutes in numpy, well under a second here.  The arrays go to C as their
addresses; the loops let go of the GIL, so runs go side by side on threads.
"""

from __future__ import annotations

import importlib
from types import ModuleType

_KERNEL: ModuleType | None = None
_TRIED = False


def load() -> ModuleType | None:
    """The compiled kernel (``run``, ``run_fixed``), or None where the build had no compiler."""
    global _KERNEL, _TRIED
    if not _TRIED:
        _TRIED = True
        try:
            _KERNEL = importlib.import_module("asn.pole._kernel")
        except ImportError:
            _KERNEL = None
    return _KERNEL
