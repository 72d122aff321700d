"""Seconds for BSA83's pole experiment: R runs x T trials, cap 500,000 steps.

Run: python benchmarks/bench_pole.py [--runs 10] [--trials 100] [--numpy-cap 5000]
                                     [--arithmetic float|fixed]

Times the runs of `asn experiment pole` (every learner; the compiled
extension asn.pole._kernel when the package's build made it, the numpy
lanes otherwise), wall-clock and CPU seconds with the load beside them
(the machine is shared), and the numpy lanes on a smaller cap, saying
whether the two paths agree there.  The target: the default 30 x 100, both
arithmetics, in under two minutes on a two-core machine.
"""

from __future__ import annotations

import argparse
import os
import time

from asn.experiments import pole as ex
from asn.pole import kernel as pole_kernel
from asn.pole import runs


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--runs", type=int, default=10)
    parser.add_argument("--trials", type=int, default=100)
    parser.add_argument("--numpy-cap", type=int, default=5000)
    parser.add_argument("--arithmetic", choices=ex.ARITHMETICS, default="float")
    args = parser.parse_args()
    print(
        f"cores {os.cpu_count()}, load {os.getloadavg()[0]:.1f}, "
        f"compiled path {'yes' if pole_kernel.load() is not None else 'no'}"
    )
    seeds = list(range(args.runs))
    total = cpu = 0.0
    for learner in ex.LEARNERS:
        start, used = time.perf_counter(), time.process_time()
        lengths = runs.run(learner, seeds, args.trials, arithmetic=args.arithmetic)
        seconds = time.perf_counter() - start
        total += seconds
        cpu += time.process_time() - used
        print(f"{learner:<8} {seconds:8.2f} s  {int(lengths.sum()):>12,} steps counted")
    print(
        f"all      {total:8.2f} s ({cpu:.2f} s of CPU) for {args.runs} x {args.trials}, "
        f"load {os.getloadavg()[0]:.1f}"
    )
    start = time.perf_counter()
    lanes = runs.run_batch("ase-ace", seeds, args.trials, args.numpy_cap, args.arithmetic)
    numpy_seconds = time.perf_counter() - start
    line = f"numpy lanes, ase-ace, cap {args.numpy_cap}: {numpy_seconds:.2f} s"
    if pole_kernel.load() is not None:
        compiled = pole_kernel.run_compiled("ase-ace", seeds, args.trials, args.numpy_cap, args.arithmetic)
        same = (compiled == lanes).all()
        line += f", equal to the compiled path: {bool(same)}"
    print(line)


if __name__ == "__main__":
    main()
