"""asn: the 1982 UMass Associative Search Network manipulator program.

A bit-exact port of the FORTH listing (Appendix B of the 1982 report):

>>> from asn import Machine
>>> m = Machine()                     # RND 45974, C 100, STD 200
>>> m.move_to(10, 10, 10); m.init(); m.steps(100)
>>> m.position
(10, 4, 6)
"""

from importlib import metadata as _metadata

from asn.appendix.recover import recover_rnd
from asn.cells import Random
from asn.core.machine import APPENDIX_A_RND, Machine
from asn.core.network import Exponents, Network
from asn.core.plant import CartesianManipulator, Plant, PlantError
from asn.core.state import StateFileError

__all__ = [
    "Machine",
    "Random",
    "Network",
    "Exponents",
    "Plant",
    "PlantError",
    "CartesianManipulator",
    "recover_rnd",
    "StateFileError",
    "APPENDIX_A_RND",
]
try:
    __version__ = _metadata.version("asn")
except _metadata.PackageNotFoundError:  # a source tree that was never installed
    __version__ = "0+unknown"
