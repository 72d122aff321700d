"""`asn.plant`: the old name of :mod:`asn.core.plant`, kept importable.

The plant interface and the simulated arm live in the core
(:mod:`asn.core.plant`); ``from asn import Plant, PlantError,
CartesianManipulator`` is the import to write now.
"""

from asn.core.plant import (
    CartesianManipulator,
    FloatArm,
    Joints,
    Plant,
    PlantError,
    axis_cells,
)

__all__ = ["CartesianManipulator", "FloatArm", "Joints", "Plant", "PlantError", "axis_cells"]
