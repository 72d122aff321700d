"""RND states and integer lists as the command line spells them.

Not in the listing. "0-1023,45974" names states (numbers and inclusive
ranges); "10,100" a list of integers. An empty item ("10,,100") is refused,
not skipped.
"""

from __future__ import annotations

import functools
from collections.abc import Iterable

import numpy as np

from asn.cells import N_STATES, Random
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


# -- the generator's cycle ------------------------------------------------------


@functools.cache
def _cycle() -> tuple[np.ndarray, np.ndarray]:
    """RND's one cycle from 45974: (the state at each draw, each state's draw).

    31421 s + 6927 mod 2^16 has full period (31421 = 1 mod 4, 6927 odd), so
    the 65,536 draws from 45974 visit every state once.
    """
    order = np.empty(N_STATES, dtype=np.int64)
    rng = Random(APPENDIX_A_RND)
    for draw in range(N_STATES):
        order[draw] = rng.state
        rng.random()
    position = np.empty(N_STATES, dtype=np.int64)
    position[order] = np.arange(N_STATES, dtype=np.int64)
    return order, position


def cycle_position(rnds) -> np.ndarray:
    """Each state's place on RND's cycle: the draws from 45974 to it.

    A state k draws after another runs the same noise k draws later, so
    states near each other on the cycle run nearly the same session.

    >>> cycle_position([45974, 11469]).tolist()
    [0, 1]
    """
    return _cycle()[1][np.asarray(rnds, dtype=np.int64)]


def cycle_states(count: int) -> np.ndarray:
    """`count` states evenly along RND's cycle, sorted: the states
    ``(j * 65536) // count`` draws after 45974, j = 0..count-1, so 45974
    (j = 0) is always one of them and neighbours are 65,536/count draws
    apart.

    >>> cycle_states(2).tolist()
    [13206, 45974]
    """
    if not 1 <= count <= N_STATES:
        raise ValueError("count must be 1..65536")
    draws = (np.arange(count, dtype=np.int64) * N_STATES) // count
    return np.sort(_cycle()[0][draws])
