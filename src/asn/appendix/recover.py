"""Recovering the RND state a printed session started from.

Not a word of the listing: Appendix A's run began from whatever RND held
(block 303's `HERE VAR RND`), and only its printed positions survive. This
searches all 65,536 states of the LCG for those that, from a freshly
initialised network (INIT after MOVE-TO), reproduce the positions printed
after each step, as SHORT mode shows them.

The search runs every state at once in :class:`asn.batch.Batch`, one step
at a time, keeping only the states that still match.

>>> recover_rnd((10, 10, 10), [(9, 9, 9), (8, 8, 8), (7, 9, 9)])[:3]
[331, 1536, 1834]
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

import numpy as np

from asn.cells import N_STATES


def recover_rnd(
    start: Sequence[int],
    positions: Sequence[Sequence[int]],
    *,
    c: int = 100,
    std: int = 200,
    goal: Sequence[int] = (0, 0, 0),
    stepsize: int = 1,
    states: Iterable[int] | None = None,
) -> list[int]:
    """Every RND state whose run from `start` prints `positions`, ascending.

    On Appendix A's first ten steps from (10, 10, 10) this is [45974].
    `states` limits the search to those states (default: all 65,536).
    """
    wanted = [tuple(int(v) for v in p) for p in positions]
    candidates = (
        np.arange(N_STATES, dtype=np.int64)
        if states is None
        else np.unique(np.asarray(list(states), dtype=np.int64) % N_STATES)
    )
    b = _fresh(candidates, start, c, std, goal, stepsize)
    for expected in wanted:
        if not len(candidates):
            break
        b.step()
        keep = (b.position == np.array(expected)).all(axis=1)
        candidates = candidates[keep]
        b = b.subset(keep)
    return [int(s) for s in candidates]


def _fresh(rnds, start, c, std, goal, stepsize):
    """MOVE-TO, INIT, then the session's C, STD, goal and STEPSIZE."""
    from asn.batch import Batch  # loaded on first use: `import asn` stays scalar

    b = Batch(rnds, start, c=c, std=std)
    b.init()
    b.set_goal(goal)
    b.stepsize = stepsize
    b.eval()
    b.traces()
    return b


def __getattr__(name: str):
    if name == "recover_rnd_scalar":
        raise AttributeError(
            "asn.appendix.recover.recover_rnd_scalar was a test oracle and lives in the "
            "tests now (tests/support/recover.py); asn.recover_rnd is the search"
        )
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
