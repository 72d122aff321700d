"""A compiled path for the pole experiment: one run in C, the extension asn.pole._kernel.

Ports no FORTH block.  ``_kernel.c`` beside this file is the same arithmetic
as the numpy lanes of :func:`asn.pole.runs.run_batch` (the plant of
:mod:`asn.pole.cartpole`, the elements of :mod:`asn.pole.ase`,
:mod:`asn.pole.ace` and :mod:`asn.pole.baselines`), in the same order, so the
two give equal trial lengths (a test holds them equal); the constants come
from the Python modules, and the random numbers are drawn in Python, from
each run's own generator, a block at a time.  The package's build compiles
it (``setup.py``: an optional extension, floating-point contraction off);
where no C compiler was there the package installs without it,
:func:`load` returns None and the numpy lanes run instead.  The kernel
flushes subnormal numbers to zero (on x86): a trace that has decayed below
1e-308 adds less than 1e-305 to a weight, which the weight absorbs, so the
trial lengths stay those of the numpy lanes (the tests compare them), while
a subnormal operation costs a hundred times a normal one.  Only the boxes
visited since the last failure are summed over (every other box's trace is
zero).  ``run_fixed`` is the same loop for the fixed-point ASE and ACE of
:mod:`asn.pole.fixed`: int16 cells, `*E` as
:func:`asn.cells.scalar.star_e` (C's integer division truncates toward
zero, as `*/` does), sums wrapped, GAUSS's cells drawn in Python; its
constants and `*E` cases come from
:func:`fixed_constants`.  Nothing here is needed for
correctness, only for speed: a run that reaches 500,000 steps a trial takes
minutes in numpy, well under a second here.  The arrays go to C as their
addresses; the loops let go of the GIL, so runs go side by side on threads.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Sequence
from concurrent.futures import ThreadPoolExecutor, as_completed
from types import ModuleType

import numpy as np

from asn.cells import scaling, star_e, sub
from asn.pole import ace as critic_module
from asn.pole import ase as ase_module
from asn.pole import baselines
from asn.pole import cartpole as pole
from asn.pole import fixed as ase_fixed
from asn.pole.agents import BLOCK, CAP, FIXED_LEARNERS, LEARNERS, PoleError, check, make_agent

THREADS = 2  # the compiled runs go two at a time unless told otherwise

Lanes = Callable[[str, Sequence[int], int, int, str], np.ndarray]
"""The numpy lanes' form: (learner, seeds, trials, cap, arithmetic) -> lengths."""

_KERNEL: ModuleType | None = None
_TRIED = False


def load() -> ModuleType | None:
    """The compiled kernel (``run``, ``run_fixed``), or None where the build had no compiler."""
    global _KERNEL, _TRIED
    if not _TRIED:
        _TRIED = True
        try:
            _KERNEL = importlib.import_module("asn.pole._kernel")
        except ImportError:
            _KERNEL = None
    return _KERNEL


def constants() -> np.ndarray:
    """The plant's and the learners' constants, in the kernel's order."""
    values = [
        pole.GRAVITY,
        pole.MASS_POLE,
        pole.TOTAL_MASS,
        pole.HALF_LENGTH,
        pole.POLE_MOMENT,
        pole.FORCE,
        pole.MU_CART,
        pole.MU_POLE,
        pole.TAU,
        pole.FOUR_THIRDS,
        pole.FAIL_X,
        pole.FAIL_ANGLE,
        *pole.X_EDGES,
        *pole.X_DOT_EDGES,
        *pole.THETA_EDGES,
        *pole.THETA_DOT_EDGES,
        ase_module.ALPHA,
        ase_module.DELTA,
        ase_module.SIGMA,
        critic_module.BETA,
        critic_module.GAMMA,
        critic_module.LAM,
        baselines.ALPHA_Q,
        baselines.GAMMA_Q,
        baselines.EPSILON,
    ]
    return np.array(values, dtype=np.float64)


def run_compiled(
    learner: str,
    seeds: Sequence[int],
    trials: int,
    cap: int = CAP,
    arithmetic: str = "float",
    *,
    workers: int | None = None,
    done: Callable[[], None] | None = None,
    lanes: Lanes | None = None,
) -> np.ndarray:
    """:func:`run_batch` through the C kernel, `workers` runs at a time (default
    :data:`THREADS`); `done()` after each run. Without the kernel, the numpy
    `lanes` (:func:`asn.pole.runs.run_batch`) where given, `done()` once a run
    after them; PoleError where not.

    The fixed arithmetic is the ASE learners' only (the baselines are float).
    """
    check(learner, len(seeds), trials, cap)
    lib = load()
    if lib is None and lanes is not None:
        lengths = lanes(learner, seeds, trials, cap, arithmetic)
        for _ in seeds:
            if done is not None:
                done()
        return lengths
    if lib is None:
        raise PoleError("the compiled pole kernel is not built in this installation")
    fixed = arithmetic == "fixed" and learner in FIXED_LEARNERS
    one = _compiled_fixed_run if fixed else _compiled_run
    code = LEARNERS.index(learner)
    lengths = np.zeros((len(seeds), trials), dtype=np.int64)
    with ThreadPoolExecutor(
        max_workers=workers or THREADS
    ) as pool:  # the kernel lets go of the GIL
        futures = {
            pool.submit(one, lib, code, learner, seed, trials, cap): lane
            for lane, seed in enumerate(seeds)
        }
        try:
            for future in as_completed(futures):
                lengths[futures[future]] = future.result()
                if done is not None:
                    done()
        except KeyboardInterrupt:  # the runs not begun are dropped, not waited for
            pool.shutdown(wait=False, cancel_futures=True)
            raise
    return lengths


def _compiled_run(lib, code: int, learner: str, seed: int, trials: int, cap: int) -> np.ndarray:
    """One run through the kernel, a block of random numbers at a time."""
    agent = make_agent(learner, 1)
    k = constants()
    rng = np.random.default_rng(seed)
    arrays = [np.zeros(4)] + [np.zeros(pole.BOXES) for _ in range(4)] + [np.zeros(2 * pole.BOXES)]
    counters = np.array([pole.box(pole.START), 0, 0, 0, 0], dtype=np.int64)
    seen = np.zeros(pole.BOXES, dtype=np.int64)
    flag = np.zeros(pole.BOXES, dtype=np.int64)
    row = np.zeros(trials, dtype=np.int64)
    while not counters[3]:
        block = np.ascontiguousarray(agent.draws(rng, BLOCK), dtype=np.float64)
        lib.run(
            code,
            _ptr(k),
            _ptr(block),
            BLOCK,
            agent.width,
            *[_ptr(a) for a in arrays],
            _ptr(counters),
            _ptr(row),
            trials,
            cap,
            pole.BOXES,
            pole.box(pole.START),
            _ptr(seen),
            _ptr(flag),
        )
    return row


def fixed_constants() -> np.ndarray:
    """:mod:`asn.pole.fixed`'s cells and `*E` cases, in the kernel's order (FIXED in its source)."""
    f = ase_fixed
    steps = [
        star_e(sub(f.ONE, f.DELTA), f.ONE, f.KEXP, f.XEXP, f.EEXP),  # (1 - delta) x
        star_e(sub(f.ONE, f.LAM), f.ONE, f.KEXP, f.XEXP, f.XBEXP),  # (1 - lam) x
    ]
    cases = [
        scaling(0, f.REXP, f.WEXP),  # ALPHA R
        scaling(f.WEXP, f.EEXP, f.WEXP),  # AR E
        scaling(f.EEXP, f.KEXP, f.EEXP),  # E DELTA
        scaling(f.KEXP, f.VEXP, f.VEXP),  # GAMMA p
        scaling(f.KEXP, f.REXP, f.VEXP),  # BETA R^
        scaling(f.VEXP, f.XBEXP, f.VEXP),  # BR XB
        scaling(f.XBEXP, f.KEXP, f.XBEXP),  # XB LAM
    ]
    values = [f.ONE, f.DELTA, f.BETA, f.GAMMA, f.LAM, f.ALPHA, f.FAILURE, *steps, f.TO_NOISE]
    return np.array(values + [v for case in cases for v in case], dtype=np.int64)


def _compiled_fixed_run(lib, code: int, learner: str, seed: int, trials: int, cap: int):
    """One run of a fixed-point ASE learner through the kernel, GAUSS a block at a time."""
    agent = make_agent(learner, 1, "fixed")
    k, fk = constants(), fixed_constants()
    rng = agent.generator(seed)
    state = np.zeros(4)
    cells = [np.zeros(pole.BOXES, dtype=np.int16) for _ in range(4)]  # w e v xbar
    counters = np.array([pole.box(pole.START), 0, 0, 0, 0], dtype=np.int64)
    seen = np.zeros(pole.BOXES, dtype=np.int64)
    flag = np.zeros(pole.BOXES, dtype=np.int64)
    row = np.zeros(trials, dtype=np.int64)
    while not counters[3]:
        block = np.ascontiguousarray(agent.draws(rng, BLOCK)[:, 0], dtype=np.int16)
        lib.run_fixed(
            code,
            _ptr(k),
            _ptr(fk),
            _ptr(block),
            BLOCK,
            _ptr(state),
            *[_ptr(a) for a in cells],
            _ptr(counters),
            _ptr(row),
            trials,
            cap,
            pole.box(pole.START),
            _ptr(seen),
            _ptr(flag),
        )
    return row


def _ptr(array: np.ndarray) -> int:
    """The address the kernel reads the array at (C-contiguous, of the kernel's type)."""
    return int(array.ctypes.data)
