"""The scalar oracle for :func:`asn.recover_rnd`: one Machine per RND state (slow)."""

from collections.abc import Iterable, Sequence

from asn import Machine
from asn.cells import N_STATES


def recover_rnd_scalar(
    start: Sequence[int],
    positions: Sequence[Sequence[int]],
    *,
    c: int = 100,
    std: int = 200,
    goal: Sequence[int] = (0, 0, 0),
    stepsize: int = 1,
    states: Iterable[int] | None = None,
) -> list[int]:
    """:func:`asn.recover_rnd` one scalar :class:`Machine` at a time (a check)."""
    wanted = [tuple(int(v) for v in p) for p in positions]
    found = []
    for rnd in sorted({int(s) % N_STATES for s in (range(N_STATES) if states is None else states)}):
        m = _fresh_machine(rnd, start, c, std, goal, stepsize)
        if all(_step(m) == expected for expected in wanted):
            found.append(rnd)
    return found


def _fresh_machine(rnd, start, c, std, goal, stepsize) -> Machine:
    m = Machine(rnd, c=c, std=std)
    m.move_to(*start)
    m.init()
    m.set_goal(*goal)
    m.stepsize = stepsize
    m.eval()
    m.traces()
    return m


def _step(m: Machine) -> tuple[int, ...]:
    m.step()
    return m.position
