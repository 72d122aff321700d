"""The gantry experiment and the layers control of another checkout and of this one, side by side.

Run: python benchmarks/bench_gantry.py BEFORE_SRC [--count 8] [--rounds 3] [--episodes 2000]

BEFORE_SRC is the ``src`` folder of the other checkout, e.g. of the commit
before a change: ``mkdir /tmp/before && git archive COMMIT src | tar -x -C
/tmp/before`` (and copy the built ``.so`` files beside their sources), then
``python benchmarks/bench_gantry.py /tmp/before/src``. "after" is the
``src`` beside this file.

Two paths, each a fresh process per measurement, alternating before and
after round by round, so that a change in the machine's load falls on both
sides alike:

- gantry: ``asn.experiments.gantry.run_sized(count)``, every settling time,
  Appendix A's session, on one process (`--count` of the report's 64
  states: the section costs about 64 / count times this);
- control: ``asn.experiments.layers.run_control`` of one state at
  `--episodes` episodes (the report runs two, one a task).

Each measurement is the process's CPU time and its wall time for the call
(imports and MuJoCo's first model not counted). The gantry's documents of
both sides are compared (sorted JSON) and said equal or not; so are the
control's arrays. Printed per path: min / median / max of CPU and wall on
each side, and before / after of the medians.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
from pathlib import Path

AFTER = Path(__file__).resolve().parents[1] / "src"

PATHS = {
    "gantry": (
        "from asn.experiments import gantry\n"
        "from asn.plants.gantry import Gantry; Gantry()\n"
        "t, w = time.process_time(), time.perf_counter()\n"
        "doc = gantry.run_sized({count})\n"
        "t, w = time.process_time() - t, time.perf_counter() - w\n"
        "digest = hashlib.sha256(json.dumps(doc, sort_keys=True).encode()).hexdigest()\n"
        "print(t, w, digest)"
    ),
    "control": (
        "from asn.experiments import layers\n"
        "t, w = time.process_time(), time.perf_counter()\n"
        "out = layers.run_control([13206], episodes={episodes})\n"
        "t, w = time.process_time() - t, time.perf_counter() - w\n"
        "text = json.dumps({{k: v.tolist() for k, v in out.items()}}, sort_keys=True)\n"
        "print(t, w, hashlib.sha256(text.encode()).hexdigest())"
    ),
}


def measure(src: Path, code: str) -> tuple[float, float, str]:
    """(CPU seconds, wall seconds, digest of the result) from a fresh process on `src`."""
    env = {**os.environ, "PYTHONPATH": str(src)}
    head = "import time, json, hashlib\n"
    out = subprocess.run(
        [sys.executable, "-c", head + code], env=env, capture_output=True, text=True, check=True
    ).stdout.split()
    return float(out[0]), float(out[1]), out[2]


def spread(values: list[float]) -> str:
    return f"{min(values):7.2f} / {statistics.median(values):7.2f} / {max(values):7.2f} s"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("before", type=Path, help="the other checkout's src folder")
    parser.add_argument("--count", type=int, default=8)
    parser.add_argument("--episodes", type=int, default=2000)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--only", choices=sorted(PATHS), help="one path only")
    args = parser.parse_args()
    sides = {"before": args.before.resolve(), "after": AFTER}
    print(
        f"gantry at count {args.count} of 64, control at {args.episodes} episodes, "
        f"{args.rounds} rounds; min / median / max"
    )
    for name, template in PATHS.items():
        if args.only and name != args.only:
            continue
        code = template.format(count=args.count, episodes=args.episodes)
        times: dict[str, list[tuple[float, float, str]]] = {side: [] for side in sides}
        for _ in range(args.rounds):
            for side, src in sides.items():
                times[side].append(measure(src, code))
        digests = {t[2] for side in sides for t in times[side]}
        for side in sides:
            cpu = [t[0] for t in times[side]]
            wall = [t[1] for t in times[side]]
            print(f"{name:8} {side:6}  CPU {spread(cpu)}   wall {spread(wall)}")
        ratio = {
            kind: statistics.median(t[k] for t in times["before"])
            / statistics.median(t[k] for t in times["after"])
            for k, kind in ((0, "CPU"), (1, "wall"))
        }
        same = "equal results" if len(digests) == 1 else "RESULTS DIFFER"
        print(
            f"{name:8} before / after: CPU {ratio['CPU']:.2f}x, wall {ratio['wall']:.2f}x; {same}"
        )


if __name__ == "__main__":
    main()
