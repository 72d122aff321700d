"""16-bit FORTH-79 cell arithmetic and the random source of the listing.

Ports block 302 (`10^`, `*E`), block 303 (`RANDOM`, `CHOOSE`, `DIST`,
`GAUSS`), block 313's `CLAMP`, and the cell rules of the PDP-11/23 FORTH-79
system underneath them: every cell is a signed 16-bit integer, `+ - *` wrap
modulo 2**16, and `*/` and `*/MOD` form a 32-bit product and divide it
rounding toward zero (PDP-11 DIV). :func:`star_slash` and
:func:`star_slash_mod` are the project's one integer `*/` (the interpreter's
words use them too, and :func:`star_slash_sum` and :func:`star_slash_signed`
are its loops over a row, for the fused step); :func:`clamp` its one CLAMP.

Cells are plain Python ints, wrapped by :func:`cell` at every store. The
array forms of these rules are :mod:`asn.cells.arrays`, the tables over
RND's states :mod:`asn.cells.tables`.

>>> cell(32767 + 1)
-32768
>>> star_slash(-684, 100, 10000)    # -6.84 truncates to -6, not -7
-6
>>> star_e(12, -100, -2, -2, -2)    # 0.12 * -1.00 = -0.12
-12
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from functools import lru_cache

__all__ = [
    "CELL_BITS",
    "N_STATES",
    "cell",
    "ucell",
    "add",
    "sub",
    "mul",
    "star_slash",
    "star_slash_mod",
    "star_slash_sum",
    "star_slash_signed",
    "clamp",
    "ten_pow",
    "star_e",
    "star_e_by",
    "scaling",
    "Random",
    "do_count",
]

CELL_BITS = 16
N_STATES = 1 << CELL_BITS  # RND's states: every run of a session is one of these
_MOD = 1 << CELL_BITS
_HALF = 1 << (CELL_BITS - 1)


def cell(n: int) -> int:
    """Wrap n to a signed 16-bit cell.

    >>> cell(36300), cell(-32769), cell(65535)
    (-29236, 32767, -1)
    """
    return ((n + _HALF) & (_MOD - 1)) - _HALF


def ucell(n: int) -> int:
    """The cell n read as unsigned, 0..65535.

    >>> ucell(-19562)
    45974
    """
    return n & (_MOD - 1)


def add(a: int, b: int) -> int:
    """FORTH `+` ( a b -- a+b ), wrapped."""
    return cell(a + b)


def sub(a: int, b: int) -> int:
    """FORTH `-` ( a b -- a-b ), wrapped."""
    return cell(a - b)


def mul(a: int, b: int) -> int:
    """FORTH `*` ( a b -- a*b ), the low 16 bits of the product.

    >>> mul(300, 300)
    24464
    """
    return cell(a * b)


def star_slash(a: int, b: int, c: int) -> int:
    """FORTH `*/` ( a b c -- a*b/c ): 32-bit product, quotient toward zero.

    The one integer `*/` of the project: the interpreter's `*/` and `/`,
    `*E`, SENSE, EVAL and GAUSS all divide here. A quotient that does not
    fit in 16 bits wraps like any other cell. Division by zero raises
    ZeroDivisionError.

    >>> star_slash(10, -100, 75), star_slash(-7, 1, 2), star_slash(300, 300, 1)
    (-13, -3, 24464)
    >>> star_slash(7, 1, -2), star_slash(-7, 1, -2), star_slash(-32768, -1, 1)
    (-3, 3, -32768)
    """
    if c == 0:
        raise ZeroDivisionError("division by zero")
    product = a * b
    quotient = abs(product) // abs(c)
    return cell(quotient if (product < 0) == (c < 0) else -quotient)


def star_slash_sum(a: Sequence[int], b: Sequence[int], d: int) -> int:
    """The wrapped sum over i of `a_i b_i d */`, for a positive d (CELLNC's row).

    Each term is `*/`'s quotient toward zero; the sum wraps once, since
    `+` modulo 2**16 commutes with the wrapping of its terms.

    >>> star_slash_sum([-7, 7, 300], [1, 1, 300], 2)       # -3 + 3 + 45000, wrapped
    -20536
    >>> star_slash_sum([32767, 32767], [100, 100], 100)
    -2
    """
    total = 0
    for ai, bi in zip(a, b, strict=False):
        t = ai * bi
        total += t // d if t >= 0 else -(-t // d)
    return ((total + 0x8000) & 0xFFFF) - 0x8000


def star_slash_signed(x: Sequence[int], r: int, c: int, d: int) -> tuple[list[int], list[int]]:
    """`x_i r * c d */` and `x_i NEGATE r * c d */` for each x_i, for a positive d.

    The products `x_i r *` wrap to cells; the quotients are not yet wrapped
    (the caller wraps when it stores). The negated product is the negation
    of the first, except where that is -32768, its own negative. UPDATE-WS
    with Y = +-1.00 (block 306) in one pass.

    >>> star_slash_signed([3, -5, 2], 100, 7, 10), star_slash_signed([-1], 32768, 1, 1)
    (([210, -350, 140], [-210, 350, -140]), ([-32768], [-32768]))
    """
    up, down = [], []
    for xi in x:
        u = ((xi * r + 0x8000) & 0xFFFF) - 0x8000
        t = u * c
        q = t // d if t >= 0 else -(-t // d)
        up.append(q)
        down.append(q if u == -0x8000 else -q)
    return up, down


def star_slash_mod(a: int, b: int, c: int) -> tuple[int, int]:
    """FORTH-79 `*/MOD` ( a b c -- rem quot ): `*/` and its remainder.

    The quotient is :func:`star_slash`'s; the remainder has the sign of the
    product (PDP-11 DIV), so rem + c*quot is the 32-bit product a*b.

    >>> star_slash_mod(7, 1, 2), star_slash_mod(-7, 1, 2), star_slash_mod(7, 1, -2)
    ((1, 3), (-1, -3), (1, -3))
    """
    if c == 0:
        raise ZeroDivisionError("division by zero")
    product = a * b
    quotient = abs(product) // abs(c)
    if (product < 0) != (c < 0):
        quotient = -quotient
    return cell(product - c * quotient), cell(quotient)


def clamp(n: int) -> int:
    """Block 313's CLAMP ( n -- 0..100 ): `DUP 0< IF DROP 0 ELSE DUP 100 > IF DROP 100`.

    >>> clamp(-1), clamp(0), clamp(55), clamp(100), clamp(101)
    (0, 0, 55, 100, 100)
    """
    return 0 if n < 0 else 100 if n > 100 else n


def do_count(limit: int, index: int = 0) -> int:
    """How many times a FORTH-79 `limit index DO ... LOOP` runs its body.

    FORTH-79 runs the body once, then leaves when the new index is equal to
    or greater than the limit: so at least once, even for `0 0 DO`.

    >>> do_count(5), do_count(0), do_count(-3)
    (5, 1, 1)
    """
    return max(1, limit - index)


def ten_pow(d: int) -> int:
    """Block 302's `10^` ( d -- 10**d ): `1 SWAP 0 DO 10 * LOOP`, wrapped.

    Its DO loop runs at least once, so `0 10^` is 10, as in the original.

    >>> ten_pow(2), ten_pow(4), ten_pow(5), ten_pow(0)
    (100, 10000, -31072, 10)
    """
    return cell(pow(10, do_count(d), _MOD))


def star_e(a: int, b: int, ea: int, eb: int, er: int) -> int:
    """Block 302's `*E` ( a b ea eb er -- c ): a*b from exponent ea+eb to er.

    With d = er - (ea + eb): d > 0 is `a b 10^d */`, d = 0 is `a b *`, and
    d < 0 is `a b 10^|d| * *` (b times the power first, then a).

    >>> star_e(38, 57, -2, 0, -2), star_e(-2166, 100, -2, -4, -2)
    (2166, -21)
    >>> star_e(-100, 1, -2, 0, 0), star_e(3, 4, 0, 0, -1)
    (-1, 120)
    """
    return star_e_by(ea, eb, er)(a, b)


@lru_cache(maxsize=256)
def star_e_by(ea: int, eb: int, er: int) -> Callable[[int, int], int]:
    """`*E` with its exponents fixed: a function of a and b alone.

    The hot loops of CALC-ACT and UPDATE-WS call this once per exponent
    triple; the result computes exactly what :func:`star_e` does.

    >>> star_e_by(-2, -4, -2)(-684, 100)
    -6
    """
    kind, power = scaling(ea, eb, er)
    if kind > 0:  # `a b 10^d */`

        def scaled(a: int, b: int) -> int:
            return star_slash(a, b, power)
    elif kind == 0:  # `a b *`

        def scaled(a: int, b: int) -> int:
            return ((a * b + _HALF) & (_MOD - 1)) - _HALF
    else:  # `a b 10^|d| * *`

        def scaled(a: int, b: int) -> int:
            return ((a * cell(b * power) + _HALF) & (_MOD - 1)) - _HALF

    return scaled


@lru_cache(maxsize=256)
def scaling(ea: int, eb: int, er: int) -> tuple[int, int]:
    """`*E`'s case for these exponents: (sign of d, 10**|d|), d = er-(ea+eb).

    >>> scaling(-2, -2, -2), scaling(-2, 0, -2), scaling(0, 0, -1)
    ((1, 100), (0, 0), (-1, 10))
    """
    d = sub(er, add(ea, eb))
    if d > 0:
        return 1, ten_pow(d)
    if d == 0:
        return 0, 0
    return -1, ten_pow(cell(abs(d)))


class Random:
    """Block 303's random source: the 16-bit LCG RND and the words on it.

    `state` is the unsigned 16-bit RND (0..65535). Appendix A's run starts
    from 45974.

    >>> r = Random(45974)
    >>> r.random(), r.state
    (11469, 11469)
    >>> Random(45974).gauss(200)
    -186
    """

    MULTIPLIER = 31421
    INCREMENT = 6927

    __slots__ = ("state",)

    def __init__(self, state: int = 45974):
        self.state = ucell(state)

    def random(self) -> int:
        """RANDOM ( -- rnd ): `RND @ 31421 * 6927 + DUP RND !`."""
        self.state = (self.state * self.MULTIPLIER + self.INCREMENT) & (_MOD - 1)
        return cell(self.state)

    def choose(self, n: int) -> int:
        """n CHOOSE ( n -- 0..n-1 ): high cell of the unsigned product RND*n.

        >>> r = Random(0); [r.choose(100) for _ in range(4)]
        [10, 23, 96, 11]
        """
        self.random()
        return cell((self.state * ucell(n)) >> CELL_BITS)

    def dist(self) -> int:
        """DIST ( -- n ): the sum of eight `100 CHOOSE`, 0..792.

        `8 0 DO 100 CHOOSE + LOOP`, with RANDOM and CHOOSE written out.
        """
        state, total = self.state, 0
        for _ in range(8):
            state = (state * self.MULTIPLIER + self.INCREMENT) & (_MOD - 1)
            total += (state * 100) >> CELL_BITS
        self.state = state
        return total

    def gauss(self, std: int) -> int:
        """GAUSS ( -- n ): `DIST 400 - 122 100 */ STD @ 100 */`.

        The draw averages 49.5, so the mean is slightly below zero: kept.
        """
        spread = star_slash(sub(self.dist(), 400), 122, 100)
        return star_slash(spread, std, 100)
