"""An independent noise source per run: DIST's shape from a counter-based generator.

Not in the listing. Block 303's DIST is the sum of eight `100 CHOOSE` from
RND, and every one of the 65,536 RND states lies on the one cycle of the
listing's LCG, so two runs whose states are a few draws apart on it draw
the same noise a few steps shifted. ``noise="independent"``
(:class:`asn.core.config.Config`) gives each run a stream of its own:

- the stream's key is splitmix64's first output from the RND the run
  starts with (:func:`stream_key`);
- its j-th uniform is splitmix64's finaliser of key + (j + 1) * GAMMA
  (:func:`mix64`), a 64-bit word u; `100 CHOOSE` becomes the high part of
  (u >> 32) * 100 (0..99, as CHOOSE's high cell of RND * 100);
- DIST number n of the run (n = 0, 1, ...) is the sum of its uniforms
  8n .. 8n+7 (:func:`stream_dist`): the same 0..792 sum of eight, drawn
  from the run's key and its count of DISTs alone.

A draw depends on (key, count) only, so one machine and a batch of any
size and chunking draw the same numbers (:func:`stream_dists` is the array
form, equal to the scalar one). The streams of two keys are two windows of
splitmix64's one 2**64 Weyl sequence; a run draws 8 words per cell a step,
so windows of a session overlap with a chance of order 10**-5 over all
65,536 pairs of keys.

>>> s = Stream(45974); [s.dist() for _ in range(3)], s.state, s.count
([455, 339, 541], 9870, 3)
>>> stream_dists(np.array([stream_key(45974)], np.uint64), np.array([1])).tolist()
[339]
"""

from __future__ import annotations

import numpy as np

from asn.cells.scalar import Random

__all__ = [
    "GAMMA",
    "Stream",
    "NOISE_SOURCES",
    "mix64",
    "stream_key",
    "stream_keys",
    "stream_dist",
    "stream_dists",
]

GAMMA = 0x9E3779B97F4A7C15  # splitmix64's increment, 2**64 / the golden ratio
_M1, _M2 = 0xBF58476D1CE4E5B9, 0x94D049BB133111EB  # its finaliser's multipliers
_MASK = (1 << 64) - 1
_DRAWS = 8  # uniforms per DIST, as block 303's `8 0 DO`
_CHOICES = 100  # `100 CHOOSE`


def mix64(z: int) -> int:
    """splitmix64's finaliser of a 64-bit word.

    >>> hex(mix64(GAMMA))
    '0xe220a8397b1dcdaf'
    """
    z = ((z ^ (z >> 30)) * _M1) & _MASK
    z = ((z ^ (z >> 27)) * _M2) & _MASK
    return z ^ (z >> 31)


def stream_key(rnd: int) -> int:
    """The key of the run that starts from RND `rnd`: splitmix64's first output from it."""
    return mix64((rnd + GAMMA) & _MASK)


def _choose(u: int) -> int:
    """`100 CHOOSE` of a 64-bit word: the high part of its top 32 bits times 100."""
    return ((u >> 32) * _CHOICES) >> 32


def stream_dist(key: int, count: int) -> int:
    """DIST number `count` of the stream `key`: the sum of its eight uniforms."""
    first = _DRAWS * count + 1
    return sum(_choose(mix64((key + j * GAMMA) & _MASK)) for j in range(first, first + _DRAWS))


def _mix64_array(z: np.ndarray) -> np.ndarray:
    """:func:`mix64` over uint64 words (numpy's uint64 arithmetic wraps)."""
    z = (z ^ (z >> np.uint64(30))) * np.uint64(_M1)
    z = (z ^ (z >> np.uint64(27))) * np.uint64(_M2)
    return z ^ (z >> np.uint64(31))


def stream_keys(rnd) -> np.ndarray:
    """:func:`stream_key` of each RND state, as uint64."""
    return _mix64_array(np.asarray(rnd, dtype=np.uint64) + np.uint64(GAMMA))


def stream_dists(keys: np.ndarray, counts: np.ndarray) -> np.ndarray:
    """:func:`stream_dist` for each (key, count), as int64: the batch's draw."""
    offsets = np.arange(1, _DRAWS + 1, dtype=np.uint64)[:, None]
    steps = np.asarray(counts, dtype=np.uint64)[None, :] * np.uint64(_DRAWS) + offsets
    words = _mix64_array(np.asarray(keys, dtype=np.uint64)[None, :] + steps * np.uint64(GAMMA))
    chosen = ((words >> np.uint64(32)) * np.uint64(_CHOICES)) >> np.uint64(32)
    return chosen.sum(axis=0, dtype=np.uint64).astype(np.int64)


class Stream(Random):
    """A run's own noise: DIST from its stream, RND moved as the listing's.

    ``state`` is the listing's RND and moves as block 303's (eight RANDOMs
    a DIST), so RND reads alike under either noise; :meth:`dist` returns
    the stream's next DIST instead of RND's, and :meth:`gauss` (GAUSS on
    it) follows. The key is fixed when the stream is made: storing RND
    later moves RND only.
    """

    __slots__ = ("key", "count")

    def __init__(self, state: int = 45974):
        super().__init__(state)
        self.key = stream_key(self.state)
        self.count = 0

    def dist(self) -> int:
        """DIST ( -- n ): the stream's next sum of eight `100 CHOOSE` (RND moved too)."""
        super().dist()
        drawn = stream_dist(self.key, self.count)
        self.count += 1
        return drawn


NOISE_SOURCES: dict[str, type[Random]] = {"lcg": Random, "independent": Stream}
"""Each ``noise`` option's source: the listing's RND, or a stream per run."""
