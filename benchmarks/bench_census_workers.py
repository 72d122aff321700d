"""The census on one worker and on two: wall and CPU seconds, workers started warm or cold.

Each round runs, each in a fresh process and in turn (the order turned a
round): the census of --count states (default all 65,536) with one worker
(run in the process itself), with two workers started warm (as shipped:
the warm-up here, then forked workers, asn.census.runners.pool_context),
and with two workers started cold (the pool as it was: the platform's
default start, no warm-up, each worker checking for itself). CPU is the
process's and its children's. Prints min / median / max over --rounds.
``--engine numpy`` runs the numpy lane (ASN_ENGINE=numpy), where the float
shortcut checks are part of a worker's start. Run:
    PYTHONPATH=src python3 benchmarks/bench_census_workers.py [--rounds N] [--count N] [--engine E]
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
import time

KINDS = ("1 worker", "2 warm", "2 cold")


def one(kind: str, count: int) -> tuple[float, float]:
    """(wall, CPU) seconds of one census in this process."""
    from concurrent.futures import ProcessPoolExecutor

    from asn.census import runners

    if kind == "2 cold":
        runners._pool = lambda workers, warm: ProcessPoolExecutor(max_workers=workers)
    workers = 1 if kind == "1 worker" else 2
    rnds = None if count >= 65536 else count
    start, cpu = time.perf_counter(), time.process_time()
    runners.census(rnds, workers=workers)
    wall = time.perf_counter() - start
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, time.process_time() - cpu + children.ru_utime + children.ru_stime


def fresh(kind: str, count: int, engine: str) -> tuple[float, float]:
    env = {k: v for k, v in os.environ.items() if k != "ASN_ENGINE"}
    if engine == "numpy":
        env["ASN_ENGINE"] = "numpy"
    done = subprocess.run(
        [sys.executable, __file__, "--kind", kind, "--count", str(count)],
        env=env,
        capture_output=True,
        text=True,
        check=True,
    )
    wall, cpu = done.stdout.split()
    return float(wall), float(cpu)


def spread(values: list[float]) -> str:
    return f"{min(values):6.2f} {statistics.median(values):6.2f} {max(values):6.2f}"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--count", type=int, default=65536)
    parser.add_argument("--engine", choices=("compiled", "numpy"), default="compiled")
    parser.add_argument("--kind", choices=KINDS, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.kind:  # a child: one census, two numbers
        print(*one(args.kind, args.count))
        return
    walls: dict[str, list[float]] = {kind: [] for kind in KINDS}
    cpus: dict[str, list[float]] = {kind: [] for kind in KINDS}
    speedup: dict[str, list[float]] = {kind: [] for kind in KINDS}
    for round_ in range(args.rounds):
        order = KINDS if round_ % 2 == 0 else KINDS[::-1]
        this = {kind: fresh(kind, args.count, args.engine) for kind in order}
        for kind in KINDS:
            walls[kind].append(this[kind][0])
            cpus[kind].append(this[kind][1])
            speedup[kind].append(this["1 worker"][0] / this[kind][0])
    print(
        f"census of {args.count:,} states, {args.engine} engine, {args.rounds} rounds of "
        "fresh processes in turn; min / median / max"
    )
    for kind in KINDS:
        print(
            f"  {kind:9s} wall {spread(walls[kind])} s   CPU {spread(cpus[kind])} s   "
            f"{spread(speedup[kind])} x one worker's wall"
        )


if __name__ == "__main__":
    main()
