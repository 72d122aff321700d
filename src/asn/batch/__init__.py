"""N machines at once: the step of :mod:`asn.core.machine` over numpy arrays.

Ports no block of its own: its modules do. :mod:`~asn.batch.arrays` holds
each listing word over arrays once (on the cells floor's `*/`, `*E` and
GAUSS and DIST tables, :mod:`asn.cells`: SENSE, CELLNC, ACT with the obstacle, EVAL, REINF,
UPDATE-WS, the recording); :class:`Batch` (:mod:`~asn.batch.batch`)
holds N machines' state and steps them on the lane its configuration
names: the 1982 lane (:mod:`~asn.batch.lane1982`, the census's fast path)
or the general lanes (:mod:`~asn.batch.general`,
:mod:`~asn.batch.evaluation`). Tests hold every lane equal to Machine,
machine by machine.

The 1982 lane runs compiled (:mod:`asn.cells.compiled`) where the package
was built with a C compiler; :func:`step_engine` says what steps it:
``"c/avx512"``, ``"c/avx2"``, ``"c/baseline"`` or ``"numpy"`` (the
environment's ``ASN_ENGINE=numpy`` forces numpy, ``ASN_ISA=baseline`` the
plainest instruction set). The general lanes run compiled too for the
configurations :func:`asn.batch.compiled.covers` accepts (every encoder,
actuator and goal input, the evaluation every step, every K or at the goal,
the obstacle, the hidden layer, the traces and both critics, fixed or float;
not the delayed R, independent noise or the box table in float);
:func:`general_engine` says what steps those, under the same two variables;
every other configuration runs in numpy.

>>> from asn.batch import Batch
>>> Batch([45974]).rnd.tolist(), Batch([1], joints=2).engine.__name__
([45974], 'FixedLane')
>>> step_engine() in ("numpy", "c/baseline", "c/avx2", "c/avx512")
True
>>> general_engine() in ("numpy", "c/baseline", "c/avx2", "c/avx512")
True
"""

from asn.batch.batch import Batch, engine
from asn.batch.compiled import engine as general_engine
from asn.cells.compiled import engine as step_engine

__all__ = ["Batch", "engine", "general_engine", "step_engine"]

# The names the flat module asn.batch exported before the rooms, and their homes now.
_MOVED = {
    "CHUNK": "asn.batch.lane1982",
    "N_STATES": "asn.cells",
    "RECORDABLE": "asn.batch.arrays",
    "gauss_table": "asn.cells.tables",
    "spread_table": "asn.cells.tables",
    "exactness": "asn.batch.arrays",
    "c_float_exact": "asn.batch.arrays",
    "star_slash": "asn.cells.arrays",
}


def __getattr__(name: str):
    """An old name of asn.batch, from its new home (which the module's docstring names)."""
    home = _MOVED.get(name)
    if home is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    import importlib

    return getattr(importlib.import_module(home), name)
