"""The compiled 1982 step (asn.cells.compiled) against the numpy lane, array for array."""

import os
import shutil
import subprocess
import sys
import venv
from pathlib import Path

import numpy as np
import pytest

import asn.batch
from asn.batch import Batch
from asn.batch.lane1982 import Lane1982
from asn.cells import compiled
from asn.census import APPENDIX_A, Session, run_session
from support.compiled_lanes import ISAS, RECORD, assert_equal, built
from support.lanes1982 import BLOCK, configurations, configured_batch

ROOT = Path(__file__).resolve().parents[2]


def batch_of(cfg, chunk=BLOCK):
    return lambda: configured_batch(cfg, chunk)


# -- equality on random configurations ---------------------------------------------


@built
@pytest.mark.parametrize("seed", [1, 2, 3])
def test_random_configurations_equal_the_numpy_lane(seed):
    cfg = configurations(seed=seed, blocks=64)
    want = assert_equal(batch_of(cfg), 30, every=3)
    assert (want.weights != 0).any() and (want.position != batch_of(cfg)().position).any()


@built
@pytest.mark.parametrize(
    "n, chunk",
    [(n, chunk) for n in (1, 3, 511, 512, 513, 1025) for chunk in (7, 512, 4096)]
    + [(1, 1), (3, 1), (40, 1), (1025, 1000)],
)
def test_sizes_and_chunk_edges(n, chunk):
    """N=1, odd N, the C block's edge (512) and chunks that cut it."""
    cfg = configurations(seed=n + chunk, blocks=(n + BLOCK - 1) // BLOCK)
    cfg = {k: v[:n] for k, v in cfg.items()}
    assert_equal(batch_of(cfg, chunk), 11, every=2)


@built
def test_the_frozen_runs_c_0_std_0():
    def make():
        b = Batch(np.arange(700) * 93, (10, 10, 10), c=100, std=200)
        b.init()
        b.steps(60)
        b.c, b.std = 0, 0
        b.move_to((-20, 17, 5))
        return b

    want = assert_equal(make, 40, every=1, record=("position",))
    assert len(set(map(tuple, want.position.tolist()))) > 1


@built
@pytest.mark.parametrize(
    "every, record, steps",
    [
        (0, RECORD, 9),
        (1, ("position",), 9),
        (4, ("payoff", "distance2"), 9),  # 9 steps, 2 rows: a step past the last row
        (9, ("reinforcement",), 9),
        (10, RECORD, 9),  # no row at all
    ],
)
def test_recordings(every, record, steps):
    cfg = configurations(seed=every, blocks=40)
    assert_equal(batch_of(cfg, 100), steps, every=every, record=record, calls=2)


@built
def test_wraps_of_every_cell():
    """Far starts and goals, big steps and C, STD at the cell's ends: P, R, W and X wrap."""
    n = 2000
    ends = np.array([-32768, 32767, -32767, 32766, 0, 1, -1])

    def make():
        rng = np.random.default_rng(7)
        return Batch(
            rng.integers(0, 65536, n),
            rng.choice(ends, (n, 3)),
            rng.choice(ends, (n, 3)),
            rng.choice(ends, n),
            rng.choice(ends, n),
            rng.choice(np.array([-32768, 32767, 300, -1, 0]), n),
            r=rng.choice(ends, n),
        )

    want = assert_equal(make, 20, every=5)
    assert (want.payoff < 0).any() and (np.abs(want.weights) > 20000).any()


# -- the census ------------------------------------------------------------------


CENSUS = Session(learn_steps=(100, 400), frozen_steps=60, curve_every=25)


def census_equal(rnds, session):
    runs = {}
    for engine, isa in [("numpy", None)] + [("c", isa) for isa in ISAS]:
        os.environ["ASN_ENGINE"], os.environ["ASN_ISA"] = engine, isa or ""
        try:
            runs[engine, isa] = run_session(rnds, session)
        finally:
            os.environ.pop("ASN_ENGINE"), os.environ.pop("ASN_ISA")
    want = runs.pop(("numpy", None))
    for key, got in runs.items():
        assert got.keys() == want.keys()
        for name in want:
            assert np.array_equal(got[name], want[name]), (key, name)


@built
def test_the_census_of_a_subset_equals_the_numpy_lane():
    census_equal(np.arange(0, 65536, 61), CENSUS)


@built
@pytest.mark.slow
def test_the_whole_census_equals_the_numpy_lane():
    census_equal(np.arange(65536), APPENDIX_A)


# -- the engine report and its switches ----------------------------------------------


@built
def test_a_built_extension_is_loaded_and_runs(monkeypatch):
    monkeypatch.delenv("ASN_ENGINE", raising=False)
    monkeypatch.delenv("ASN_ISA", raising=False)
    assert ISAS and compiled.load() is not None and compiled.isa() == ISAS[-1]
    assert Lane1982(Batch(np.arange(3)), 0, 3).compiled


@built
def test_the_engine_report(monkeypatch):
    monkeypatch.delenv("ASN_ENGINE", raising=False)
    monkeypatch.delenv("ASN_ISA", raising=False)
    assert ISAS[0] == "baseline" and set(ISAS) <= {"baseline", "avx2", "avx512"}
    assert compiled.engine() == asn.batch.step_engine() == "c/" + ISAS[-1]
    monkeypatch.setenv("ASN_ISA", "baseline")
    assert asn.batch.step_engine() == "c/baseline"
    monkeypatch.setenv("ASN_ENGINE", "numpy")
    assert asn.batch.step_engine() == "numpy" and compiled.available() == []


@built
def test_an_isa_this_cpu_lacks_is_refused(monkeypatch):
    monkeypatch.setenv("ASN_ISA", "sse9")
    with pytest.raises(ValueError, match="ASN_ISA=sse9 is not available here; choose from base"):
        compiled.engine()
    with pytest.raises(ValueError, match="instruction set sse9 is not available"):
        compiled.load().run("sse9", 0, 1, 0, 0, 0, *[0] * 17)


@built
def test_the_lane_runs_the_engine_reported(monkeypatch):
    monkeypatch.setenv("ASN_ENGINE", "numpy")
    b = Batch(np.arange(5))
    lane = Lane1982(b, 0, 5)
    assert not lane.compiled
    monkeypatch.delenv("ASN_ENGINE")
    lane = Lane1982(b, 0, 5)
    assert lane.compiled
    lane.run(3, 0, None, 0, 5)
    assert "gaussian" not in vars(lane)  # the numpy scratch is never made


@built
@pytest.mark.parametrize(
    "change, message",
    [
        (lambda lane: setattr(lane, "p", lane.p.astype(np.int32)), "contiguous int16"),
        (lambda lane: setattr(lane, "w", lane.w[:2].copy()), "contiguous int16"),
        (lambda lane: setattr(lane, "rnd", lane.rnd.astype(np.uint16)), "int64"),
        (lambda lane: setattr(lane, "x", np.asfortranarray(lane.x)), "contiguous"),
        (
            lambda lane: setattr(lane, "w", np.asfortranarray(lane.w)),
            r"\(18, 6\), got int16 \(3, 6, 6\)",
        ),
        (
            lambda lane: setattr(lane, "p", np.zeros(12, np.int16)[::2]),
            r"\(1, 6\), got int16 \(1, 6\)",
        ),
    ],
)
def test_the_call_refuses_arrays_of_the_wrong_kind(change, message):
    lane = Lane1982(Batch(np.arange(6)), 0, 6)
    change(lane)
    with pytest.raises(ValueError, match=message):
        compiled.step(lane, 2)


@built
def test_the_call_refuses_read_only_arrays_and_a_recording_too_small():
    lane = Lane1982(Batch(np.arange(6)), 0, 6)
    lane.goal.setflags(write=False)
    with pytest.raises(ValueError, match="writeable"):
        compiled.step(lane, 2)
    lane = Lane1982(Batch(np.arange(6)), 0, 6)
    out = {"payoff": np.zeros((2, 4), np.int16)}
    with pytest.raises(ValueError, match="machines 0..6 are not in a recording of 4"):
        compiled.step(lane, 2, 1, out, 0)
    out = {"payoff": np.zeros((1, 6), np.int16)}
    with pytest.raises(ValueError, match=r"\(2, 6\)"):
        compiled.step(lane, 2, 1, out, 0)
    out = {"payoff": np.zeros((2, 6), np.int16)}
    with pytest.raises(ValueError, match=r"machines -1..5 are not in a recording of 6"):
        compiled.step(lane, 2, 1, out, -1)
    assert not out["payoff"].any()


@built
def test_a_lane_of_no_machines_steps_and_records_nothing():
    b = Batch(np.arange(3))
    out = {"payoff": np.full((2, 3), 7, np.int16)}
    compiled.step(Lane1982(b, 3, 3), 2, 1, out, 3)
    assert (out["payoff"] == 7).all()


@built
@pytest.mark.parametrize(
    "every, out", [(None, None), (0, None), (1, None), (2, {}), (0, {"payoff": None})]
)
def test_a_call_without_a_recording_records_nothing(every, out):
    """No `every`, or nothing to record in: the steps alone, as the numpy lane takes them."""
    lanes = [Lane1982(Batch(np.arange(9) * 7), 0, 9) for _ in range(2)]
    lanes[0].run_numpy(5, 0, None, 0, 9)
    if every is None:
        compiled.step(lanes[1], 5)  # the defaults: no recording
    else:
        compiled.step(lanes[1], 5, every, out)
    for name in ("pos", "w", "x", "s", "sgn", "rnd", "p", "pold", "r"):
        assert np.array_equal(getattr(lanes[0], name), getattr(lanes[1], name)), name


def test_without_the_extension_the_numpy_lane_runs(monkeypatch):
    monkeypatch.setenv("ASN_ENGINE", "numpy")
    assert compiled.load() is None and compiled.isa() is None
    assert asn.batch.step_engine() == "numpy"
    with pytest.raises(RuntimeError, match="not built"):
        compiled.step(Lane1982(Batch(np.arange(2)), 0, 2), 1)
    b = Batch([45974, 0], start=(10, 10, 10))
    b.init()
    b.steps(10)
    assert b.position.tolist() == [[8, 14, 6], [10, 6, 12]]


# -- the package without a compiler ---------------------------------------------------


@pytest.mark.slow
def test_the_package_installs_without_a_compiler_and_runs_numpy(tmp_path):
    """`CC=/bin/false pip install .`: the build goes on without the extensions."""
    env_dir = tmp_path / "venv"
    venv.create(env_dir, system_site_packages=True, with_pip=True)
    python = env_dir / "bin" / "python"
    source = tmp_path / "src"
    skipped = shutil.ignore_patterns("*.so", "build", ".git", "*.egg-info", ".hypothesis")
    shutil.copytree(ROOT, source, ignore=skipped)
    env = dict(os.environ, CC="/bin/false", PYTHONPATH="")
    env.pop("ASN_ENGINE", None)
    install = subprocess.run(
        [str(python), "-m", "pip", "install", "-q", "--no-deps", str(source)],
        env=env,
        capture_output=True,
        text=True,
        cwd=tmp_path,
    )
    assert install.returncode == 0, install.stderr[-2000:]
    probe = (
        "import asn, asn.batch, numpy as np\n"
        "from asn.batch import Batch\n"
        "b = Batch([45974, 0], start=(10, 10, 10)); b.init(); b.steps(10)\n"
        "print(asn.__file__, asn.batch.step_engine(), b.position.tolist())\n"
    )
    ran = subprocess.run(
        [str(python), "-c", probe], env=env, capture_output=True, text=True, cwd=tmp_path
    )
    assert ran.returncode == 0, ran.stderr[-2000:]
    where, engine, positions = ran.stdout.split(" ", 2)
    assert str(env_dir) in where and engine == "numpy"
    assert positions.strip() == "[[8, 14, 6], [10, 6, 12]]"
    built_there = [p for p in Path(where).parent.glob("cells/_step1982*") if p.suffix != ".c"]
    assert not built_there


if __name__ == "__main__":  # pragma: no cover
    sys.exit(pytest.main([__file__, "-q"]))
