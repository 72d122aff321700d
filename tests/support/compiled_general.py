"""The compiled general step and the numpy lanes, run side by side and compared, bit for bit
(support.compiled_lanes' helpers, with the general step's engine, instruction sets and arrays)."""

import importlib
import importlib.util

import numpy as np
import pytest

from asn.batch import Batch
from asn.batch import compiled as batch_compiled
from support import compiled_lanes as lanes
from support.compiled_lanes import RECORD, same  # noqa: F401  (same: the tests' comparison)

BUILT = importlib.util.find_spec("asn.batch._general") is not None
# what the build and this CPU have, whatever ASN_ENGINE says
ISAS = list(importlib.import_module("asn.batch._general").isas()) if BUILT else []
built = pytest.mark.skipif(not BUILT, reason="the compiled general step is not built here")
ARRAYS = (
    *("w", "x", "s", "y", "pos", "vel", "p", "pold", "r"),
    *("hw", "hx", "hs", "hy", "critic_v", "critic_xbar", "trace_e", "trace_he", "delay_queue"),
)
"""The batch's own arrays (Batch.array), the hidden layer's and the learning ones too."""
STATE = (
    *("position", "velocity", "goal", "weights", "x", "s", "y", "rnd"),
    *("payoff", "old_payoff", "reinforcement", "c", "std", "stepsize"),
)


def run(engine, isa, make, steps, every=0, record=RECORD, calls=1):
    """A batch made by make(), stepped `calls` times on `engine` (and `isa`)."""
    return lanes.run(engine, isa, make, steps, every, record, calls, batch_compiled.engine)


def assert_equal(make, steps, every=0, record=RECORD, calls=1) -> Batch:
    """Every ISA's batch, its arrays and recordings equal the numpy lane's, bit for bit,
    on a configuration the compiled step covers."""
    want = lanes.assert_equal(
        make,
        steps,
        every,
        record,
        calls,
        isas=ISAS,
        named=batch_compiled.engine,
        state=STATE,
        arrays=ARRAYS,
    )
    assert batch_compiled.covers(want.config)
    return want


def batch_maker(options, n, seed, chunk=4096, spread=120, nsteps=0):
    """make() for a batch of `options`: n machines, random RND, start, goal, C, STD, STEPSIZE."""
    joints = options.get("joints", 3)

    def make():
        rng = np.random.default_rng(seed)
        b = Batch(
            rng.integers(0, 65536, n),
            rng.integers(-spread, spread + 1, (n, joints)),
            rng.integers(-spread, spread + 1, (n, joints)),
            rng.choice(np.array([100, 50, 1000, 0, 3, -100, 9999]), n),
            rng.choice(np.array([200, 0, 1000, 30, -200, 4000]), n),
            rng.choice(np.array([1, 2, 5, -1, 0, 10]), n),
            r=rng.integers(-50, 50, n),
            chunk=chunk,
            **options,
        )
        b.nsteps = nsteps
        return b

    return make
