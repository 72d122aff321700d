"""RND states and integer lists as the command line spells them.

Not in the listing. "0-1023,45974" names states (numbers and inclusive
ranges); "10,100" a list of integers. An empty item ("10,,100") is refused,
not skipped.
"""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np

from asn.cells import N_STATES
from asn.core.machine import APPENDIX_A_RND


def _items(text: str, what: str) -> list[str]:
    """The comma-separated items of `text`, stripped; none of them empty."""
    if not text.strip():
        raise ValueError(f"no {what} given")
    items = [part.strip() for part in text.split(",")]
    if not all(items):
        raise ValueError(f"an empty item in {text!r}")
    return items


def parse_states(text: str) -> np.ndarray:
    """RND states from "0-1023,45974": numbers and inclusive ranges, sorted, unique.

    >>> parse_states("3,0-2,3").tolist()
    [0, 1, 2, 3]
    """
    states: list[int] = []
    for part in _items(text, "RND states"):
        lo, sep, hi = part.partition("-")
        try:
            first = int(lo)
            last = int(hi) if sep else first
        except ValueError:
            raise ValueError(f"not a state or range: {part!r}") from None
        if not 0 <= first <= last < N_STATES:
            raise ValueError(f"states are 0..65535, ranges low-high: {part!r}")
        states.extend(range(first, last + 1))
    return np.unique(np.array(states, dtype=np.int64))


def format_states(rnds: Iterable[int]) -> str:
    """The inverse of :func:`parse_states`: sorted states as ranges.

    >>> format_states([5, 0, 1, 2, 45974])
    '0-2,5,45974'
    """
    states = sorted({int(s) for s in rnds})
    parts, k = [], 0
    while k < len(states):
        end = k
        while end + 1 < len(states) and states[end + 1] == states[end] + 1:
            end += 1
        first, last = states[k], states[end]
        parts.append(str(first) if first == last else f"{first}-{last}")
        k = end + 1
    return ",".join(parts)


def spread_states(count: int, reference: int = APPENDIX_A_RND) -> np.ndarray:
    """`count` states evenly spread over 0..65535, always holding `reference`.

    >>> spread_states(4).tolist()
    [13206, 29590, 45974, 62358]
    """
    if not 1 <= count <= N_STATES:
        raise ValueError("count must be 1..65536")
    offsets = (np.arange(count, dtype=np.int64) * N_STATES) // count
    return np.unique((reference + offsets) % N_STATES)


def parse_ints(text: str) -> list[int]:
    """Integers from "10,100", in the order given.

    >>> parse_ints("10, 100")
    [10, 100]
    """
    items = _items(text, "integers")
    try:
        return [int(item) for item in items]
    except ValueError:
        raise ValueError(f"expected comma-separated integers, got {text!r}") from None
