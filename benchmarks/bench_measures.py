"""The resampled statistics a block of resamples at once against one resample at a time.

"old" is the one-at-a-time reference (tests/support/measures_reference.py, the
estimates as they were computed before), "new" asn.experiments.measures as it
is; both take the same draws of the same data, and the script checks their
estimates equal before timing. Cases, each the shape an experiment uses, 2,000
resamples each:

- states median: the block bootstrap of a median over (runs, states) (every
  experiment's "evidence"), 4 x 16 and 4 x 1,024;
- states mean: the same for a mean (paired_difference's default);
- placements median: the cluster bootstrap over goals of unequal size
  (representation), 4 x 16 and 4 x 256 values;
- placements mean: over tests of one size (goal's cluster_difference);
- unpaired mean: two samples of 100 runs (pole).

Each measurement is a fresh process (CPU seconds of the estimates alone, the
best of --repeat calls), old and new in turn, the order turned each round;
printed: min / median / max over --rounds of each side and of old / new.
Run: PYTHONPATH=src python3 benchmarks/bench_measures.py [--rounds 3] [--repeat 3]
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import time
from pathlib import Path

TESTS = Path(__file__).resolve().parents[1] / "tests"

# name: (kind, runs, states or values, groups)
CASES = {
    "states median 4x16": ("states", "median", 4, 16),
    "states median 4x1024": ("states", "median", 4, 1024),
    "states mean 4x1024": ("states", "mean", 4, 1024),
    "placements median 4x16": ("placements", "median", 4, 16),
    "placements median 4x256": ("placements", "median", 4, 256),
    "placements mean 8x256": ("placements", "mean", 8, 256),
    "unpaired mean 100": ("unpaired", "mean", 1, 100),
}


def prepared(case: str):
    """(old, new): two calls giving the case's estimates, on the same draws."""
    import numpy as np

    sys.path.insert(0, str(TESTS))
    from asn.experiments import measures
    from support import measures_reference as reference

    kind, name, runs, width = CASES[case]
    statistic = getattr(np, name)
    rng = np.random.default_rng(1982)
    data = np.round(rng.gamma(2.0, 20.0, size=(runs, width)), 1)
    if kind == "states":
        rows = measures.block_rows(width, 4, measures.RESAMPLES)
        return (
            lambda: reference.reference_estimates(data, rows, statistic),
            lambda: measures._estimates(data, rows, statistic),
        )
    if kind == "placements":
        goals = (np.arange(width) * 7 // 3) % max(1, width // 4) if name == "median" else None
        labels = np.broadcast_to(
            goals if goals is not None else np.arange(runs)[:, None], data.shape
        )
        flat, members = measures._clusters(data, labels)
        rows = measures._placement_rows(members, measures.RESAMPLES, 1982)
        return (
            lambda: reference.reference_over_placements(flat, members, rows, statistic),
            lambda: measures._over_placements(flat, members, rows, statistic),
        )
    values = data.reshape(-1)
    rows = measures._draws(rng, values.size, measures.RESAMPLES)
    return (
        lambda: reference.reference_each_row(values, rows, statistic),
        lambda: measures._each_row(values, rows, statistic),
    )


def child(case: str, side: str, repeat: int) -> float:
    """The best CPU seconds of `repeat` calls of one side, its estimates checked
    equal to the other side's first."""
    import numpy as np

    old, new = prepared(case)
    if not np.array_equal(old(), new(), equal_nan=True):
        raise SystemExit(f"{case}: the estimates differ")
    call = old if side == "old" else new
    best = float("inf")
    for _ in range(repeat):
        start = time.process_time()
        call()
        best = min(best, time.process_time() - start)
    return best


def fresh(case: str, side: str, repeat: int) -> float:
    command = [sys.executable, __file__, "--case", case, "--side", side, "--repeat", str(repeat)]
    done = subprocess.run(command, capture_output=True, text=True, check=True)
    return float(done.stdout)


def spread(values: list[float], unit: str = "ms", scale: float = 1000.0) -> str:
    low, mid, high = min(values), statistics.median(values), max(values)
    return f"{low * scale:8.2f} {mid * scale:8.2f} {high * scale:8.2f} {unit}"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--case", choices=sorted(CASES), help=argparse.SUPPRESS)
    parser.add_argument("--side", choices=("old", "new"), help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.case:  # a child: one side of one case, one number
        print(child(args.case, args.side, args.repeat))
        return
    print(
        f"CPU of 2,000 resamples' estimates, {args.rounds} rounds of fresh processes in turn, "
        f"best of {args.repeat} calls each; min / median / max"
    )
    for case in CASES:
        times: dict[str, list[float]] = {"old": [], "new": []}
        for round_ in range(args.rounds):
            for side in ("old", "new") if round_ % 2 == 0 else ("new", "old"):
                times[side].append(fresh(case, side, args.repeat))
        ratios = [o / n for o, n in zip(times["old"], times["new"], strict=True)]
        print(
            f"  {case:24s} old {spread(times['old'])}  new {spread(times['new'])}  "
            f"old/new {spread(ratios, 'x', 1.0)}"
        )


if __name__ == "__main__":
    main()
