"""The compiled 1982 step against its references, as ratios measured side by side.

Run: python benchmarks/bench_compiled.py [--rounds 3] [--work 4000000] [--no-census]

Every measurement runs in a fresh process, the kinds in turn within a round
(their order rotated round by round, so that a change in the machine's load
falls on each alike), and is CPU time of the steps alone, which load
inflates less than wall time. For N = 1,024, 16,384 and 65,536 machines
(RND 0..N-1 from 10 10 10, C 100, STD 200), about --work machine-steps each:

- compiled: the 1982 lane as the package builds it (asn.cells._step1982,
  the widest instruction set this CPU has, as ``asn.batch.step_engine()``
  says), through Batch.steps;
- baseline: the same with ``ASN_ISA=baseline`` (dispatch forced off);
- numpy: today's numpy lane (``ASN_ENGINE=numpy``);
- soa: benchmarks/soa_step.c, an independent bit-exact structure-of-arrays
  loop built here with ``-O3 -march=native``;
- plain: benchmarks/c_step.c, the plain C reading, one machine at a time (-O2).

Each run writes its final state; all must be equal. The table gives each
kind's rate (M machine-steps/s, min/median/max over the rounds) and each
ratio per round (min/median/max): compiled / soa, / plain, / numpy and
baseline / numpy. Then the census of all 65,536 states on one process:
CPU seconds, compiled against numpy, in fresh processes alternating.
"""

from __future__ import annotations

import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
SIZES = (1024, 16384, 65536)
KINDS = ("compiled", "baseline", "numpy", "soa", "plain")
PYTHON_ENV = {"compiled": {}, "baseline": {"ASN_ISA": "baseline"}, "numpy": {"ASN_ENGINE": "numpy"}}
RATIOS = (  # (kind, against, label, target, the sizes the target is set at)
    ("compiled", "soa", "compiled / soa -march=native", 0.9, (16384, 65536)),
    ("compiled", "plain", "compiled / plain C reading", 15.0, (16384, 65536)),
    ("compiled", "numpy", "compiled / numpy", 8.0, (1024,)),
    ("baseline", "numpy", "baseline / numpy", 1.0, SIZES),
)


# -- one measurement, in its own process -------------------------------------------


def worker_steps(n: int, steps: int, out: str) -> None:
    """Time `steps` Batch steps of n machines; print CPU seconds and the engine."""
    from asn.batch import Batch, step_engine

    warm = Batch(np.arange(8), (10, 10, 10))
    warm.init()
    warm.steps(2)  # tables and first-use checks, outside the timing
    b = Batch(np.arange(n), (10, 10, 10))
    b.init()
    start = time.process_time()
    b.steps(steps)
    seconds = time.process_time() - start
    state_rows(b).tofile(out)
    print(seconds, step_engine())


def state_rows(b) -> np.ndarray:
    """The final state in c_step.c's rows: pos, w, RND, P, POLD, R as int16."""
    n = len(b)
    return np.hstack(
        [
            b.position,
            b.weights.reshape(n, 18),
            b.rnd[:, None],
            b.payoff[:, None],
            b.old_payoff[:, None],
            b.reinforcement[:, None],
        ]
    ).astype(np.uint16)


def worker_census() -> None:
    """CPU seconds of the whole census on this one process."""
    from asn.batch import step_engine
    from asn.census import census

    start = time.process_time()
    result = census(workers=1)
    seconds = time.process_time() - start
    assert len(result["rnd"]) == 65536
    print(seconds, step_engine())


# -- the runs ----------------------------------------------------------------------------


def build(tmp: Path) -> dict[str, Path]:
    """soa_step -O3 -march=native and c_step -O2, built into tmp."""
    compiler = shutil.which("cc") or shutil.which("gcc")
    if compiler is None:
        raise SystemExit("bench_compiled needs a C compiler for its references")
    exes = {}
    for kind, source, flags in (
        ("soa", "soa_step.c", ["-O3", "-march=native"]),
        ("plain", "c_step.c", ["-O2"]),
    ):
        exes[kind] = tmp / kind
        subprocess.run([compiler, *flags, "-o", str(exes[kind]), str(HERE / source)], check=True)
    return exes


def python_env(kind: str) -> dict[str, str]:
    """This process's environment, with only `kind`'s engine switches."""
    env = {k: v for k, v in os.environ.items() if k not in ("ASN_ENGINE", "ASN_ISA")}
    env.update(PYTHON_ENV[kind])
    return env


def measure(kind: str, n: int, steps: int, tmp: Path, exes: dict) -> tuple[float, str, bytes]:
    """One fresh process: (machine-steps per second, engine, final state)."""
    out = tmp / f"{kind}-{n}.bin"
    if kind in exes:
        command = [str(exes[kind]), str(n), str(steps), str(out)]
        env = os.environ
    else:
        command = [sys.executable, __file__, "--worker", str(n), str(steps), str(out)]
        env = python_env(kind)
    done = subprocess.run(command, env=env, capture_output=True, text=True, check=True)
    fields = done.stdout.split()
    engine = fields[1] if len(fields) > 1 else kind
    return n * steps / float(fields[0]), engine, out.read_bytes()


def spread(values: list[float]) -> str:
    return f"{min(values):8.2f} {statistics.median(values):8.2f} {max(values):8.2f}"


def bench_sizes(rounds: int, work: int, exes: dict, tmp: Path) -> None:
    print(f"load average at the start: {os.getloadavg()[0]:.2f} ({os.cpu_count()} cores)")
    print(f"{'N':>6} {'kind':<10} {'engine':<12} M steps/s: min   median      max")
    for n in SIZES:
        steps = max(1, work // n)
        rates: dict[str, list[float]] = {kind: [] for kind in KINDS}
        engines, states = {}, {}
        for r in range(rounds):
            order = KINDS[r % len(KINDS) :] + KINDS[: r % len(KINDS)]
            for kind in order:
                rate, engines[kind], states[kind] = measure(kind, n, steps, tmp, exes)
                rates[kind].append(rate / 1e6)
            if len(set(states.values())) != 1:
                raise SystemExit(f"N={n}: the final states differ: {sorted(states)}")
        for kind in KINDS:
            print(f"{n:>6} {kind:<10} {engines[kind]:<12} {spread(rates[kind])}")
        for a, b, label, target, sizes in RATIOS:
            ratios = [x / y for x, y in zip(rates[a], rates[b], strict=True)]
            met = "met" if statistics.median(ratios) >= target else "NOT met"
            aim = f"   target >= {target} ({met})" if n in sizes else ""
            print(f"{n:>6} {label:<32} {spread(ratios)}{aim}")
        print(f"{n:>6} all {len(KINDS)} kinds end in the same state ({steps} steps)")
    print(f"load average at the end: {os.getloadavg()[0]:.2f}")


def bench_census(rounds: int) -> None:
    times: dict[str, list[float]] = {"compiled": [], "numpy": []}
    engines = {}
    for r in range(rounds):
        for kind in ("compiled", "numpy") if r % 2 == 0 else ("numpy", "compiled"):
            done = subprocess.run(
                [sys.executable, __file__, "--census-worker"],
                env=python_env(kind),
                capture_output=True,
                text=True,
                check=True,
            )
            seconds, engines[kind] = done.stdout.split()
            times[kind].append(float(seconds))
    for kind, values in times.items():
        print(f"census, 65,536 states, {engines[kind]:<10} CPU s: {spread(values)}")
    ratios = [c / n for c, n in zip(times["compiled"], times["numpy"], strict=True)]
    met = "met" if statistics.median(ratios) <= 0.35 else "NOT met"
    print(f"census CPU compiled / numpy:          {spread(ratios)}   target <= 0.35 ({met})")
    print(f"load average at the end: {os.getloadavg()[0]:.2f}")


def main() -> None:
    if sys.argv[1:2] == ["--worker"]:
        worker_steps(int(sys.argv[2]), int(sys.argv[3]), sys.argv[4])
        return
    if sys.argv[1:2] == ["--census-worker"]:
        worker_census()
        return
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--work", type=int, default=8_000_000, help="machine-steps a run")
    parser.add_argument("--no-census", action="store_true")
    parser.add_argument("--no-sizes", action="store_true")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        exes = build(Path(tmp))
        if not args.no_sizes:
            bench_sizes(args.rounds, args.work, exes, Path(tmp))
    if not args.no_census:
        bench_census(args.rounds)


if __name__ == "__main__":
    main()
