"""`asn report` and the layers experiment of another checkout and of this one, side by side.

Run: python benchmarks/bench_report.py BEFORE_SRC [--rounds 3] [--paths quick,layers,control]

BEFORE_SRC is the ``src`` folder of the other checkout (with its compiled
.so files), e.g. ``git archive COMMIT src | tar -x -C /tmp/before`` and the
.so files copied in; "after" is the ``src`` beside this file. The paths:

- quick: ``asn report --quick --out TMP --no-progress`` (wall time: the
  report runs on every core);
- full: ``asn report --out TMP --no-progress`` (minutes a round);
- layers: ``asn experiment layers --no-progress`` at its default sizes
  (256 states, both arithmetics, the control), wall time;
- control: the layers control alone, :func:`asn.experiments.layers.run_control`
  on its two states at its 2,000 episodes, CPU time; "before" is this
  checkout's reference form (``reference=True``), "after" its fast form.

Each measurement is a fresh process; the rounds alternate before and after,
path by path, so that a change in the machine's load falls on both sides
alike. Printed per path and side: min / median / max seconds, the ratio of
the medians (before / after: the speed-up), and the load average (1 min)
before and after the path's rounds.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

AFTER = Path(__file__).resolve().parents[1] / "src"

CONTROL = (
    "import time\n"
    "from asn.experiments import layers\n"
    "from asn.experiments.common import states\n"
    "rnds = states(layers.COUNT)[: layers.CONTROL_RUNS]\n"
    "t = time.process_time()\n"
    "layers.run_control(rnds, layers.CONTROL_EPISODES{extra})\n"
    "print(time.process_time() - t)\n"
)

COMMANDS = {
    "quick": ["report", "--quick", "--no-progress"],
    "full": ["report", "--no-progress"],
    "layers": ["experiment", "layers", "--no-progress"],
}


def wall(src: Path, words: list[str]) -> float:
    """The wall seconds of `python -m asn WORDS` on `src`, its files into a temporary folder."""
    env = {**os.environ, "PYTHONPATH": str(src), "MPLBACKEND": "Agg"}
    with tempfile.TemporaryDirectory() as folder:
        argv = [*words, "--out", folder] if words[0] == "report" else words
        start = time.monotonic()
        subprocess.run(
            [sys.executable, "-m", "asn", *argv],
            env=env,
            check=True,
            stdout=subprocess.DEVNULL,
            cwd=folder,
        )
        return time.monotonic() - start


def control(reference: bool) -> float:
    """The CPU seconds of the layers control in a fresh process of this checkout."""
    code = CONTROL.format(extra=", reference=True" if reference else "")
    env = {**os.environ, "PYTHONPATH": str(AFTER)}
    out = subprocess.run(
        [sys.executable, "-c", code], env=env, check=True, capture_output=True, text=True
    )
    return float(out.stdout)


def measure(path: str, before: Path, side: str) -> float:
    if path == "control":
        return control(reference=side == "before")
    return wall(before if side == "before" else AFTER, COMMANDS[path])


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("before", type=Path, help="the other checkout's src folder")
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--paths", default="quick,layers,control")
    args = p.parse_args()
    print(f"cores: {len(os.sched_getaffinity(0))}; rounds: {args.rounds}")
    for path in args.paths.split(","):
        load = os.getloadavg()[0]
        times: dict[str, list[float]] = {"before": [], "after": []}
        for _ in range(args.rounds):
            for side in times:
                times[side].append(measure(path, args.before, side))
        for side, ts in times.items():
            print(
                f"{path:>8} {side:>6}: min {min(ts):7.1f} s  median {statistics.median(ts):7.1f} s"
                f"  max {max(ts):7.1f} s"
            )
        ratio = statistics.median(times["before"]) / statistics.median(times["after"])
        print(
            f"{path:>8}  ratio before/after (medians): {ratio:.2f}x; "
            f"load {load:.1f} -> {os.getloadavg()[0]:.1f}"
        )


if __name__ == "__main__":
    main()
