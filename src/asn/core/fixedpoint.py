"""The old home of the scalar cell rules, kept importable: see :mod:`asn.cells`.

Every name here is :mod:`asn.cells.scalar`'s (``from asn.cells import cell``
is the import to write now).
"""

from asn.cells.scalar import *  # noqa: F403
from asn.cells.scalar import __all__  # noqa: F401
