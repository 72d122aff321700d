"""N machines at once: the step of :mod:`asn.core.machine` over numpy arrays.

Ports no block of its own: its modules do. :mod:`~asn.batch.arrays` holds
each listing word over arrays once (cells, `*/` and `*E`, the GAUSS and
DIST tables, SENSE, CELLNC, ACT with the obstacle, EVAL, REINF,
UPDATE-WS, the recording); :class:`Batch` (:mod:`~asn.batch.batch`)
holds N machines' state and steps them on the lane its configuration
names: the 1982 lane (:mod:`~asn.batch.lane1982`, the census's fast path)
or the general lanes (:mod:`~asn.batch.general`,
:mod:`~asn.batch.evaluation`). Tests hold every lane equal to Machine,
machine by machine.

>>> from asn.batch import Batch
>>> Batch([45974]).rnd.tolist(), Batch([1], joints=2).engine.__name__
([45974], 'FixedLane')
"""

from asn.batch.batch import Batch, engine

__all__ = ["Batch", "engine"]
