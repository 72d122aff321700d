"""Run a fixed set of outputs under two source trees and diff them byte for byte.

Usage: python3 tools/same_output.py TREE_A TREE_B [--only NAME,...] [--list]

TREE_A and TREE_B are checkouts (each with a src/ folder). Every case runs
in a fresh process with PYTHONPATH=<tree>/src, in a fresh empty folder of
its own, and its stdout, stderr, exit status and the files it wrote are
compared. The cases: ``asn replay``; shell sessions over the 1982 words and
the general options (LONG, SHORT, VERY-SHORT, TEST, DEBUG, SHOW-NET, the
encoders, actuators, evaluations, the critic, traces, a hidden layer, the
obstacle, float arithmetic, SAVE and RESTORE); a small census, plain and
as JSON; a few experiments at small counts; and the Python API's to_dict
after runs in several configurations. A refactoring that claims to change
no figure runs this against the tree before it: every case must be "same".

Exit status 0 when every case is the same, 1 otherwise.
"""

from __future__ import annotations

import argparse
import difflib
import os
import subprocess
import sys
import tempfile
from pathlib import Path

SESSIONS = {
    "1982": """10 10 10 MOVE-TO INIT
LONG 3 STEPS
SHORT 40 STEPS
VERY-SHORT 200 STEPS
SHOW-NET
TEST
1 DEBUG ! LONG 1 STEPS 0 DEBUG ! SHORT
0 C ! 0 STD ! 20 STEPS
""",
    "float-velocity": """FLOAT ARITHMETIC
VELOCITY ACTUATOR
10 10 10 MOVE-TO INIT
LONG 3 STEPS SHORT 60 STEPS SHOW-NET
ACCELERATION ACTUATOR 10 10 10 MOVE-TO INIT 40 STEPS
""",
    "boxes-variable-critic": """BOXES ENCODER 7 NUM-BOXES !
VARIABLE-INCREMENT ACTUATOR
1 CRITIC ! 40 TRACE !
10 10 10 MOVE-TO INIT
LONG 2 STEPS SHORT 80 STEPS SHOW-NET
""",
    "tiles-goal-evaluations": """TILES ENCODER 1 GOAL-INPUTS !
EVERY-K EVALUATION 5 EVAL-EVERY !
10 10 10 MOVE-TO INIT 60 STEPS
AT-GOAL EVALUATION 10 10 10 MOVE-TO INIT 60 STEPS
DELAYED EVALUATION 3 DELAY ! 10 10 10 MOVE-TO INIT 60 STEPS SHOW-NET
""",
    "hidden-obstacle": """4 HIDDEN !
-5 5 -5 5 -50 50 !OBSTACLE
10 10 10 MOVE-TO INIT
LONG 2 STEPS SHORT 80 STEPS SHOW-NET
NO-OBSTACLE 2 JOINTS ! FLOAT ARITHMETIC 10 10 MOVE-TO INIT 50 STEPS SHOW-NET
""",
    "save-restore": """10 10 10 MOVE-TO INIT 50 STEPS
SAVE one
100 STEPS
RESTORE one
100 STEPS SHOW-NET
BOXES ENCODER VELOCITY ACTUATOR 1 CRITIC ! 10 10 10 MOVE-TO INIT 30 STEPS
SAVE two
RESTORE two 30 STEPS SHOW-NET
""",
}

API = """
import json
from asn import Machine
configs = [
    {}, {"arithmetic": "float"}, {"actuator": "velocity", "encoder": "boxes"},
    {"actuator": "variable", "arithmetic": "float", "critic": True},
    {"hidden": 3, "trace": 50}, {"joints": 2, "obstacle": ((-5, 5), (-5, 5))},
    {"evaluation": "every", "goal_inputs": True, "encoder": "tiles"},
]
for rnd, options in enumerate(configs):
    m = Machine(rnd * 4099 + 7, **options)
    m.move_to(*([10] * m.config.joints)); m.init(); m.steps(300)
    m.test()
    data = m.to_dict()
    again = Machine.from_dict(data).to_dict()
    print(json.dumps(data, sort_keys=True) == json.dumps(again, sort_keys=True))
    print(json.dumps(data, sort_keys=True))
    print(m.reconfigured(joints=2).to_dict()["position"])
"""

_EXPERIMENT = ["--workers", "1", "--no-progress"]


def cases() -> dict[str, list[str]]:
    """Each case's command line, after ``python3``."""
    runs: dict[str, list[str]] = {"replay": ["-m", "asn", "replay"]}
    for name in SESSIONS:
        runs[f"shell {name}"] = ["-m", "asn", f"{name}.fs"]
    runs["api to_dict"] = ["-c", API]
    census = ["-m", "asn", "census", "--count", "256", "--workers", "1", "--no-progress"]
    runs["census 256"] = census
    runs["census 256 json"] = census + ["--json", "--runs"]
    for name, count in (("actuator", 32), ("arithmetic", 32), ("critic", 16), ("layers", 16)):
        runs[f"experiment {name}"] = ["-m", "asn", "experiment", name, "--count", str(count)]
        runs[f"experiment {name}"] += _EXPERIMENT
    return runs


def run(tree: Path, argv: list[str]) -> tuple[bytes, dict[str, bytes]]:
    """One case in a fresh process and folder: its output, and the files it wrote."""
    env = {**os.environ, "PYTHONPATH": str(tree / "src"), "COLUMNS": "80"}
    env.pop("ASN_HISTORY", None)
    with tempfile.TemporaryDirectory() as folder:
        for name, text in SESSIONS.items():
            Path(folder, f"{name}.fs").write_text(text)
        before = set(os.listdir(folder))
        done = subprocess.run(
            [sys.executable, *argv],
            cwd=folder,
            env=env,
            stdin=subprocess.DEVNULL,
            capture_output=True,
            timeout=1800,
        )
        files = {
            name: Path(folder, name).read_bytes()
            for name in sorted(set(os.listdir(folder)) - before)
        }
    status = f"\n-- exit {done.returncode}\n".encode()
    return done.stdout + b"\n-- stderr\n" + done.stderr + status, files


def _diff(a: bytes, b: bytes, what: str) -> str:
    lines = difflib.unified_diff(
        a.decode(errors="replace").splitlines(),
        b.decode(errors="replace").splitlines(),
        f"A {what}",
        f"B {what}",
        lineterm="",
        n=1,
    )
    return "\n".join(list(lines)[:40])


def compare(a: Path, b: Path, name: str, argv: list[str]) -> bool:
    """Run one case under both trees; print its verdict (and a diff if they differ)."""
    out_a, files_a = run(a, argv)
    out_b, files_b = run(b, argv)
    same = out_a == out_b and files_a == files_b
    verdict = "same     " if same else "DIFFERENT"
    print(f"{verdict} {name}  ({len(out_a)} bytes, {len(files_a)} files)")
    if not same:
        if out_a != out_b:
            print(_diff(out_a, out_b, "output"))
        for file in sorted(set(files_a) | set(files_b)):
            if files_a.get(file) != files_b.get(file):
                print(_diff(files_a.get(file, b""), files_b.get(file, b""), file))
    sys.stdout.flush()
    return same


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("a", type=Path, help="one checkout (its src/ is put on PYTHONPATH)")
    parser.add_argument("b", type=Path, help="the other checkout")
    parser.add_argument("--only", default="", help="comma-separated case names (default: all)")
    parser.add_argument("--list", action="store_true", help="list the cases and stop")
    args = parser.parse_args(argv)
    chosen = cases()
    if args.list:
        print("\n".join(chosen))
        return 0
    if args.only:
        wanted = {name.strip() for name in args.only.split(",")}
        unknown = wanted - set(chosen)
        if unknown:
            parser.error(f"no such case: {', '.join(sorted(unknown))}")
        chosen = {name: line for name, line in chosen.items() if name in wanted}
    for tree in (args.a, args.b):
        if not (tree / "src" / "asn").is_dir():
            parser.error(f"{tree} has no src/asn")
    results = [compare(args.a, args.b, name, line) for name, line in chosen.items()]
    print(f"{sum(results)} of {len(results)} cases the same")
    return 0 if all(results) else 1


if __name__ == "__main__":
    sys.exit(main())
