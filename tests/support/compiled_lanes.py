"""The compiled 1982 step and the numpy lane, run side by side and compared, array for array."""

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


def run(engine, isa, make, steps, every=0, record=RECORD, calls=1):
    """A batch made by make(), stepped `calls` times on `engine` (and `isa`)."""
    saved = {k: os.environ.get(k) for k in ("ASN_ENGINE", "ASN_ISA")}
    os.environ["ASN_ENGINE"] = engine
    os.environ["ASN_ISA"] = isa or ""
    try:
        assert compiled.engine() == ("numpy" if engine == "numpy" else "c/" + isa)
        b = make()
        outs = [b.steps(steps, every=every, record=record) for _ in range(calls)]
    finally:
        for k, v in saved.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v
    return b, outs


def assert_equal(make, steps, every=0, record=RECORD, calls=1):
    """Every ISA's batch and recordings equal the numpy lane's."""
    assert ISAS, "the extension is built but not loaded"
    want, want_out = run("numpy", None, make, steps, every, record, calls)
    for isa in ISAS:
        got, got_out = run("c", isa, make, steps, every, record, calls)
        for name in STATE:
            assert np.array_equal(getattr(got, name), getattr(want, name)), (isa, name)
        assert got.nsteps == want.nsteps
        for w, g in zip(want_out, got_out, strict=True):
            assert (w is None) == (g is None)
            if w is not None:
                assert w.keys() == g.keys()
                for name in w:
                    assert w[name].dtype == g[name].dtype, (isa, name)
                    assert np.array_equal(w[name], g[name]), (isa, name)
    return want
