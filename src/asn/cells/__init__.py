"""The cells floor: the 16-bit cell rules every other room calls.

Ports the arithmetic under the whole listing: block 302 (`10^`, `*E`),
block 303 (RANDOM, CHOOSE, DIST, GAUSS), block 313's CLAMP and SENSE
ramps, and the FORTH-79 cell rules (wrap, `+ - *`, `*/`, `*/MOD`). Three
modules, each rule written once: :mod:`~asn.cells.scalar` (one machine,
plain ints), :mod:`~asn.cells.arrays` (numpy arrays of cells) and
:mod:`~asn.cells.tables` (DIST, GAUSS and the ramps as tables over the
65,536 RND states or cells); beside them, the 1982 step compiled
(:mod:`~asn.cells.compiled`, optional). This package imports nothing else of asn.

The names here are the scalar rules (``from asn.cells import cell``).
"""

from asn.cells.scalar import (
    CELL_BITS,
    N_STATES,
    Random,
    add,
    cell,
    clamp,
    do_count,
    mul,
    scaling,
    star_e,
    star_e_by,
    star_slash,
    star_slash_mod,
    star_slash_signed,
    star_slash_sum,
    sub,
    ten_pow,
    ucell,
)

__all__ = [
    "CELL_BITS",
    "N_STATES",
    "Random",
    "add",
    "cell",
    "clamp",
    "do_count",
    "mul",
    "scaling",
    "star_e",
    "star_e_by",
    "star_slash",
    "star_slash_signed",
    "star_slash_mod",
    "star_slash_sum",
    "sub",
    "ten_pow",
    "ucell",
]
