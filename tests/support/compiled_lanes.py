"""A compiled step and its numpy lane, run side by side and compared, array for array.

The 1982 step's (asn.cells.compiled) by default; :mod:`support.compiled_general`
names the general step's engine, instruction sets and arrays to the same two helpers.
"""

import importlib
import importlib.util
import os

import numpy as np
import pytest

from asn.cells import compiled

BUILT = importlib.util.find_spec("asn.cells._step1982") is not None
# what the build and this CPU have, whatever ASN_ENGINE says
ISAS = list(importlib.import_module("asn.cells._step1982").isas()) if BUILT else []
built = pytest.mark.skipif(not BUILT, reason="the compiled step is not built here")
RECORD = ("position", "payoff", "reinforcement", "distance2")
STATE = ("position", "weights", "x", "s", "y", "rnd", "payoff", "old_payoff", "reinforcement")


def same(a: np.ndarray, b: np.ndarray) -> bool:
    """Equal dtype, shape and bytes: float64 bit for bit (a -0.0 is not a 0.0)."""
    return a.dtype == b.dtype and a.shape == b.shape and a.tobytes() == b.tobytes()


def run(engine, isa, make, steps, every=0, record=RECORD, calls=1, named=compiled.engine):
    """A batch made by make(), stepped `calls` times on `engine` (and `isa`);
    named() must then say that engine ran."""
    saved = {k: os.environ.get(k) for k in ("ASN_ENGINE", "ASN_ISA")}
    os.environ["ASN_ENGINE"] = engine
    os.environ["ASN_ISA"] = isa or ""
    try:
        assert named() == ("numpy" if engine == "numpy" else "c/" + isa)
        b = make()
        outs = [b.steps(steps, every=every, record=record) for _ in range(calls)]
    finally:
        for k, v in saved.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v
    return b, outs


def assert_equal(
    make,
    steps,
    every=0,
    record=RECORD,
    calls=1,
    *,
    isas=None,
    named=compiled.engine,
    state=STATE,
    arrays=(),
):
    """Every ISA's batch (its views `state`, its own `arrays`) and recordings equal the
    numpy lane's, bit for bit."""
    isas = ISAS if isas is None else isas
    assert isas, "the extension is built but not loaded"
    want, want_out = run("numpy", None, make, steps, every, record, calls, named)
    for isa in isas:
        got, got_out = run("c", isa, make, steps, every, record, calls, named)
        for name in state:
            assert same(getattr(got, name), getattr(want, name)), (isa, name)
        for name in arrays:
            assert same(got.array(name), want.array(name)), (isa, name)
        assert got.nsteps == want.nsteps
        for w, g in zip(want_out, got_out, strict=True):
            assert (w is None) == (g is None)
            if w is not None:
                assert w.keys() == g.keys()
                for name in w:
                    assert same(w[name], g[name]), (isa, name)
    return want
