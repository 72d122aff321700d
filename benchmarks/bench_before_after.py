"""The batch engine of another checkout and of this one, side by side in one run.

Run: python benchmarks/bench_before_after.py BEFORE_SRC [--n 16384] [--steps 200] [--rounds 5]

BEFORE_SRC is the ``src`` folder of the other checkout, e.g. of the commit
before a change: ``git worktree add --detach /tmp/before COMMIT``, then
``python benchmarks/bench_before_after.py /tmp/before/src``. "after" is the
``src`` beside this file.

Three paths, each a fresh process per measurement, so that neither side
shares the other's tables or imports:

- 1982 steps: ``Batch(range(N), (10, 10, 10))``, `--steps` learning steps
  (the 1982 lane);
- census: ``asn.census.census(range(N), workers=1)``, Appendix A's whole
  2,500-step session with its recordings, on one process;
- general steps: the same as 1982 steps with ``goal_inputs=True`` (the
  general fixed lane);
- scalar steps: one :class:`asn.Machine`, `--steps` times 50 steps of the
  fused 1982 step (:mod:`asn.core.fastpath`);
- scalar general: one Machine with the velocity actuator, `--steps` times 5
  steps word by word (the general path).

The rounds alternate before and after, path by path, so that a change in
the machine's load falls on both sides alike; each side's figure is its
best CPU time (this process's CPU, nearer to an idle core than wall time
on a shared machine), in agent-steps per second, and after / before is
their ratio.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
from pathlib import Path

AFTER = Path(__file__).resolve().parents[1] / "src"

PATHS = {
    "1982 steps": (
        "from asn.batch import Batch; import numpy as np\n"
        "b = Batch(np.arange({n}), (10, 10, 10)); b.steps(1)\n"
        "t = time.process_time(); b.steps({steps}); t = time.process_time() - t\n"
        "print({n} * {steps} / t)"
    ),
    "census": (
        "from asn.census import census\n"
        "census(range(64), workers=1)\n"
        "t = time.process_time(); census(range({n}), workers=1); t = time.process_time() - t\n"
        "print({n} * 2500 / t)"
    ),
    "general steps": (
        "from asn.batch import Batch; import numpy as np\n"
        "b = Batch(np.arange({n}), (10, 10, 10), goal_inputs=True); b.steps(1)\n"
        "t = time.process_time(); b.steps({steps}); t = time.process_time() - t\n"
        "print({n} * {steps} / t)"
    ),
    "scalar steps": (
        "from asn import Machine\n"
        "m = Machine(); m.move_to(10, 10, 10); m.init(); m.steps(10)\n"
        "t = time.process_time(); m.steps({steps} * 50); t = time.process_time() - t\n"
        "print({steps} * 50 / t)"
    ),
    "scalar general": (
        "from asn import Machine\n"
        "m = Machine(actuator='velocity'); m.move_to(10, 10, 10); m.init(); m.steps(10)\n"
        "t = time.process_time(); m.steps({steps} * 5); t = time.process_time() - t\n"
        "print({steps} * 5 / t)"
    ),
}


def measure(src: Path, script: str) -> float:
    """Agent-steps per second that `script` prints, run with `src` first on the path."""
    env = {**os.environ, "PYTHONPATH": str(src)}
    done = subprocess.run(
        [sys.executable, "-c", "import time\n" + script],
        env=env,
        capture_output=True,
        text=True,
        check=True,
    )
    return float(done.stdout.split()[-1])


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("before", type=Path, help="the other checkout's src folder")
    parser.add_argument("--n", type=int, default=16384, help="machines (16384)")
    parser.add_argument("--steps", type=int, default=200, help="learning steps timed (200)")
    parser.add_argument("--rounds", type=int, default=5, help="rounds, best kept (5)")
    parser.add_argument("--paths", default=",".join(PATHS), help="comma-separated paths")
    args = parser.parse_args(argv)
    if not (args.before / "asn" / "__init__.py").is_file():
        parser.error(f"{args.before} holds no asn package")
    names = [name.strip() for name in args.paths.split(",")]
    best = {(name, side): 0.0 for name in names for side in ("before", "after")}
    for _ in range(args.rounds):
        for name in names:
            script = PATHS[name].format(n=args.n, steps=args.steps)
            for side, src in (("before", args.before), ("after", AFTER)):
                best[name, side] = max(best[name, side], measure(src, script))
    print(f"N = {args.n}, {args.steps} steps, best CPU of {args.rounds} rounds, agent-steps/s")
    print(f"{'path':<16}{'before':>16}{'after':>16}{'after/before':>14}")
    for name in names:
        before, after = best[name, "before"], best[name, "after"]
        print(f"{name:<16}{before:16,.0f}{after:16,.0f}{after / before:14.3f}")


if __name__ == "__main__":
    main()
