"""The fused step: STEPS' loop for the listing's configuration, in one function.

Ports block 317's STEPS loop body (NSTEPS 1+!, SENSE, CALC-ACT, ACT, EVAL,
LEARN-NET, SHOW-STATE, TRACES) with the words under it written out for the
listing's exponents (WEXP XEXP SEXP YEXP -2, CEXP -4, PEXP 0) and the
simulated arm: RANDOM, DIST and GAUSS of block 303, CELLNC and CALC-ACT of
block 305, REINF and UPDATE-WS of block 306, SENSE with CLAMP, ACT and EVAL
of block 313. Bit-exact with :class:`asn.core.machine.Machine`'s word-by-word
step (tests/core/test_fastpath.py holds them equal); the machine uses it when
:func:`applies` says so, handing :func:`run` a :class:`State` and taking
back the state after.

What makes it fast, each exact:
- SENSE's two ramps of a joint are two 65,536-entry tables, by the joint's
  cell;
- GAUSS is a table by RND state (DIST's eight draws, then the two `*/`
  with this STD), and the state after DIST another table: built once per
  process with numpy, the GAUSS one once per STD;
- with y = +-1.00 or 0, `X Y *E` is +-x or 0, so UPDATE-WS divides once
  per input, not once per weight;
- sums and squares are wrapped once: `+` and `*` modulo 2**16 commute with
  the wrapping of their operands.

A silent run (no `write`) goes to the compiled step instead where it is
built (:func:`asn.cells.compiled.step_one`, the batch's C step at one
machine): :func:`run` packs the state into 42 cells, steps them in C a
chunk of :data:`CHUNK` steps a call, and unpacks them. The callbacks are
asked for a chunk's steps before the chunk runs, in the same order and with
the same arguments, so what they see and the state after are the same.
Without the extension, with ``ASN_ENGINE=numpy`` (or an ``ASN_ISA`` not
available), or with a value outside a cell, the Python loop runs.
"""

from __future__ import annotations

from array import array
from collections.abc import Callable
from functools import lru_cache
from typing import NamedTuple

from asn.cells import compiled
from asn.cells.scalar import star_slash_signed, star_slash_sum
from asn.cells.tables import dist_table, gauss_by_state, ramp_tables
from asn.core import printing
from asn.core.network import Exponents
from asn.core.plant import CartesianManipulator

_LISTING_EXPONENTS = Exponents()
_MASK = 0xFFFF
CHUNK = 4096  # steps a call of the compiled step, when callbacks are asked between


class State(NamedTuple):
    """What a run of STEPS reads (C, STD, STEPSIZE, the goal) and changes.

    Every value a cell (RND unsigned); W a list of three rows of six, X, S
    and Y lists, the position a tuple of three.
    """

    c: int
    std: int
    stepsize: int
    goal: tuple[int, ...]
    rnd: int
    p: int
    pold: int
    r: int
    nsteps: int
    w: list[list[int]]
    x: list[int]
    s: list[int]
    y: list[int]
    position: tuple[int, ...]


def applies(m) -> bool:
    """True when a run of `m` prints nothing per step but SHORT's lines.

    That is: DEBUG off, LONG not shown, the listing's exponents, the
    1982 configuration, the simulated arm.
    """
    return (
        m.config.is_1982
        and type(m.plant) is CartesianManipulator
        and not m.debug
        and (m.longv <= 0 or m.out is None)
        and m.exps == _LISTING_EXPONENTS
    )


@lru_cache(maxsize=1)
def _dist_after() -> list[int]:
    """The RND state after DIST, for each of the 65,536 states."""
    return dist_table()[1].tolist()


@lru_cache(maxsize=8)
def _gauss(std: int) -> list[int]:
    """GAUSS with this STD, by the RND state before it."""
    return gauss_by_state(std).tolist()


@lru_cache(maxsize=1)
def _ramps() -> tuple[list[int], list[int]]:
    """SENSE's two ramps, by the joint's cell (:func:`asn.cells.tables.ramp_tables`)."""
    minus, plus = ramp_tables()
    return minus.tolist(), plus.tolist()


def run(
    start: State,
    total: int,
    write: Callable[[str], object] | None = None,
    should_stop: Callable[[], bool] | None = None,
    progress: Callable[[int, int], None] | None = None,
    done: list[int] | None = None,
) -> State:
    """`total` passes of STEPS' loop from `start`, as Machine.step would; the state after.

    `write` (None: silent) takes SHORT's step lines; `should_stop` is asked
    before each step after the first, `progress` told after each;
    ``done[0]`` counts the completed steps, so that a caller can rerun that
    many silently from `start` when an exception propagates.
    """
    done = [0] if done is None else done
    if write is None and total > 0 and _compiled_here():
        cells = _packed(start)
        if cells is not None:
            return _compiled_run(start, cells, total, should_stop, progress, done)
    dist_after = _dist_after()
    gauss = _gauss(start.std)
    xneg, xpos = _ramps()
    c, stepsize = start.c, start.stepsize
    net, signed, sign, add = star_slash_sum, star_slash_signed, _sign, _add  # local names: faster
    gx, gy, gz = start.goal
    px, py, pz = start.position
    rnd, p, pold, r, nsteps = start.rnd, start.p, start.pold, start.r, start.nsteps
    w0, w1, w2 = (list(row) for row in start.w)
    x: tuple[int, ...] = tuple(start.x)
    s: tuple[int, ...] = tuple(start.s)
    y: tuple[int, ...] = tuple(start.y)
    for step in range(total):
        if step and should_stop is not None and should_stop():
            break
        nsteps = nsteps + 1 if nsteps != 0x7FFF else -0x8000  # NSTEPS 1+!
        ux, uy, uz = px & _MASK, py & _MASK, pz & _MASK  # SENSE
        x = (xneg[ux], xpos[ux], xneg[uy], xpos[uy], xneg[uz], xpos[uz])
        s = (  # CALC-ACT: S_j is the wrapped sum of `W X 100 */`
            net(w0, x, 100),
            net(w1, x, 100),
            net(w2, x, 100),
        )
        noise0 = gauss[rnd]
        rnd = dist_after[rnd]
        noise1 = gauss[rnd]
        rnd = dist_after[rnd]
        noise2 = gauss[rnd]
        rnd = dist_after[rnd]
        m0 = sign(s[0] + noise0)
        m1 = sign(s[1] + noise1)
        m2 = sign(s[2] + noise2)
        y = (m0 * 100, m1 * 100, m2 * 100)
        px = ((px + m0 * stepsize + 0x8000) & _MASK) - 0x8000  # ACT
        py = ((py + m1 * stepsize + 0x8000) & _MASK) - 0x8000
        pz = ((pz + m2 * stepsize + 0x8000) & _MASK) - 0x8000
        ex, ey, ez = px - gx, py - gy, pz - gz  # EVAL
        p = ((ex * ex + ey * ey + ez * ez + 0x8000) & _MASK) - 0x8000
        r = ((pold - p + 0x8000) & _MASK) - 0x8000  # REINF
        if r and c and (m0 or m1 or m2):  # UPDATE-WS
            up, down = signed(x, r, c, 10000)  # each input's change, y = +-1.00
            if m0:
                w0 = add(w0, up if m0 > 0 else down)
            if m1:
                w1 = add(w1, up if m1 > 0 else down)
            if m2:
                w2 = add(w2, up if m2 > 0 else down)
        if write is not None:  # SHOW-STATE
            write(printing.step_line(nsteps, (px, py, pz)))
        pold = p  # TRACES
        done[0] = step + 1
        if progress is not None:
            progress(step + 1, total)
    return start._replace(
        rnd=rnd,
        p=p,
        pold=pold,
        r=r,
        nsteps=nsteps,
        w=[w0, w1, w2],
        x=list(x),
        s=list(s),
        y=list(y),
        position=(px, py, pz),
    )


def _compiled_here() -> bool:
    """Whether the compiled step runs here (an ``ASN_ISA`` this CPU lacks: the Python loop)."""
    try:
        return compiled.engine() != "numpy"
    except ValueError:
        return False


def _packed(start: State) -> array | None:
    """What the compiled step reads of `start`, as :data:`asn.cells.compiled.ONE_ROWS`'
    cells (X, S, Y, P and R it only writes: zeros), or None where a value is not a
    cell (RND not 0..65535, NSTEPS not a signed cell), for the Python loop."""
    if not (0 <= start.rnd <= _MASK and -0x8000 <= start.nsteps <= 0x7FFF):
        return None
    try:
        return array(
            "h",
            [*start.position, *start.goal, *start.w[0], *start.w[1], *start.w[2]]
            + [0] * 13
            + [start.pold, 0, start.c, start.std, start.stepsize],
        )
    except (OverflowError, TypeError):
        return None


def _compiled_run(
    start: State,
    cells: array,
    total: int,
    should_stop: Callable[[], bool] | None,
    progress: Callable[[int, int], None] | None,
    done: list[int],
) -> State:
    """:func:`run` without `write`, compiled: a chunk's callbacks, then its steps."""
    rnd = array("q", [start.rnd])
    asked = should_stop is not None or progress is not None
    while done[0] < total:
        chunk = min(CHUNK, total - done[0]) if asked else total
        count, raised = _ask(done[0], chunk, total, should_stop, progress)
        if count:
            compiled.step_one(cells, rnd, count)
            done[0] += count
        if raised is not None:
            raise raised
        if count < chunk:
            break
    return _unpacked(start, cells, rnd[0], done[0])


def _ask(
    first: int,
    chunk: int,
    total: int,
    should_stop: Callable[[], bool] | None,
    progress: Callable[[int, int], None] | None,
) -> tuple[int, BaseException | None]:
    """The callbacks for steps first+1..first+chunk, as the Python loop asks them:
    how many of the steps run, and what `progress` raised after the last (or None)."""
    for step in range(first, first + chunk):
        if step and should_stop is not None and should_stop():
            return step - first, None
        if progress is not None:
            try:
                progress(step + 1, total)
            except BaseException as error:  # the step it was told of stands
                return step + 1 - first, error
    return chunk, None


def _unpacked(start: State, cells: array, rnd: int, count: int) -> State:
    """`start` after `count` compiled steps, from the stepped cells."""
    v = cells.tolist()
    return start._replace(
        rnd=rnd,
        p=v[36],
        pold=v[37],
        r=v[38],
        nsteps=((start.nsteps + count + 0x8000) & _MASK) - 0x8000,
        w=[v[6:12], v[12:18], v[18:24]],
        x=v[24:30],
        s=v[30:33],
        y=[sign * 100 for sign in v[33:36]],
        position=tuple(v[0:3]),
    )


def _sign(total: int) -> int:
    """The move, +1, 0 or -1, from the wrapped S + GAUSS (Y is 100 times it)."""
    total = ((total + 0x8000) & _MASK) - 0x8000
    return 1 if total > 0 else -1 if total < 0 else 0


def _add(w: list[int], deltas: list[int]) -> list[int]:
    return [((wi + d + 0x8000) & _MASK) - 0x8000 for wi, d in zip(w, deltas, strict=False)]
