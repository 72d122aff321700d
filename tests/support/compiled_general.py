"""The compiled general step and the numpy lanes, run side by side and compared, bit for bit."""

import importlib
import importlib.util
import os

import numpy as np
import pytest

from asn.batch import Batch
from asn.batch import compiled as batch_compiled

BUILT = importlib.util.find_spec("asn.batch._general") is not None
# what the build and this CPU have, whatever ASN_ENGINE says
ISAS = list(importlib.import_module("asn.batch._general").isas()) if BUILT else []
built = pytest.mark.skipif(not BUILT, reason="the compiled general step is not built here")
RECORD = ("position", "payoff", "reinforcement", "distance2")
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
    saved = {k: os.environ.get(k) for k in ("ASN_ENGINE", "ASN_ISA")}
    os.environ["ASN_ENGINE"] = engine
    os.environ["ASN_ISA"] = isa or ""
    try:
        assert batch_compiled.engine() == ("numpy" if engine == "numpy" else "c/" + isa)
        b = make()
        outs = [b.steps(steps, every=every, record=record) for _ in range(calls)]
    finally:
        for k, v in saved.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v
    return b, outs


def same(a: np.ndarray, b: np.ndarray) -> bool:
    """Equal dtype, shape and bytes: float64 bit for bit (a -0.0 is not a 0.0)."""
    return a.dtype == b.dtype and a.shape == b.shape and a.tobytes() == b.tobytes()


def assert_equal(make, steps, every=0, record=RECORD, calls=1) -> Batch:
    """Every ISA's batch and recordings equal the numpy lane's, bit for bit."""
    assert ISAS, "the extension is built but not loaded"
    want, want_out = run("numpy", None, make, steps, every, record, calls)
    assert batch_compiled.covers(want.config)
    for isa in ISAS:
        got, got_out = run("c", isa, make, steps, every, record, calls)
        for name in STATE:
            assert same(getattr(got, name), getattr(want, name)), (isa, name)
        for name in ARRAYS:
            assert same(got.array(name), want.array(name)), (isa, name)
        assert got.nsteps == want.nsteps
        for w, g in zip(want_out, got_out, strict=True):
            assert (w is None) == (g is None)
            if w is not None:
                assert w.keys() == g.keys()
                for name in w:
                    assert same(w[name], g[name]), (isa, name)
    return want


def batch_maker(options, n, seed, chunk=4096, spread=120, nsteps=0, wide=False):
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
