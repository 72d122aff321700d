"""The compiled general step against the numpy general lanes, as ratios measured side by side.

Run: python benchmarks/bench_compiled_general.py [--rounds 3] [--n 1024] [--steps 400]
         [--options NAME,...] [--experiments actuator,goal,...,layers-quick]
         [--no-options] [--before TREE]

Every measurement runs in a fresh process, the kinds in turn within a round
(their order rotated round by round, so that a change in the machine's load
falls on each alike), and is CPU time, which load inflates less than wall.

Options: for each configuration of :data:`OPTIONS` (each covered by
:func:`asn.batch.compiled.covers`), N machines (RND 0..N-1 from 10 10 10,
C 100, STD 200; :data:`SIZES` where other) stepped --steps times through
Batch.steps, as

- compiled: the package's build (asn.batch._general, the widest instruction
  set this CPU has, as ``asn.batch.general_engine()`` says);
- baseline: the same with ``ASN_ISA=baseline`` (dispatch forced off);
- numpy: the numpy general lanes (``ASN_ENGINE=numpy``).

Each run writes its final state; the kinds must agree. The table gives each
kind's rate (M machine-steps/s, min/median/max) and the ratios compiled /
numpy and baseline / numpy per round (min/median/max).

Experiments: each named experiment's default run (``asn experiment NAME
--workers 1 --no-progress``, one process, so that the CPU time is the whole
run's; ``layers-quick`` is ``asn.experiments.layers.run(8, episodes=4,
control_episodes=40, workers=1)``, its JSON document its page), this tree
against the tree --before names (its src/ on PYTHONPATH:
the source before the general lanes were compiled, with its own build), or
without --before against this tree under ``ASN_ENGINE=numpy`` (which sends
the 1982 lane to numpy too), alternating: CPU seconds min/median/max and
the ratio before / after per round. Their printed pages must be equal.
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
SRC = HERE.parent / "src"
KINDS = ("compiled", "baseline", "numpy")
WALL = ((15, 25), (-40, 40), (-40, 40))
DETOUR = {"obstacle": WALL, "hidden": 8, "evaluation": "goal", "goal_radius": 5, "step_cost": 1}
DETOUR.update(critic=True, gamma=99)
PAYOFF = {"evaluation": "every", "critic": True, "critic_kind": "payoff"}
PAYOFF.update(critic_encoder="quadratic")
PYTHON_ENV = {"compiled": {}, "baseline": {"ASN_ISA": "baseline"}, "numpy": {"ASN_ENGINE": "numpy"}}
OPTIONS = {
    "fixed goal_inputs": {"goal_inputs": True},
    "fixed velocity": {"actuator": "velocity"},
    "fixed acceleration": {"actuator": "acceleration"},
    "fixed variable": {"actuator": "variable"},
    "fixed every 10": {"evaluation": "every"},
    "fixed goal": {"evaluation": "goal"},
    "float": {"arithmetic": "float"},
    "float goal_inputs": {"arithmetic": "float", "goal_inputs": True},
    "float velocity": {"arithmetic": "float", "actuator": "velocity"},
    "float acceleration": {"arithmetic": "float", "actuator": "acceleration"},
    "float variable": {"arithmetic": "float", "actuator": "variable"},
    "float goal": {"arithmetic": "float", "evaluation": "goal"},
    "fixed obstacle": {"obstacle": WALL},
    "fixed hidden 8": {"hidden": 8},
    "fixed ACE": {"critic": True},
    "fixed traces": {"trace": 60, "evaluation": "every"},
    "fixed payoff quadratic": PAYOFF,
    "fixed boxes": {"encoder": "boxes"},
    "fixed tiles": {"encoder": "tiles"},
    "fixed detour H=8 ACE": DETOUR,
    "fixed box-table ACE": {**DETOUR, "hidden": 0, "encoder": "box-table"},
    "float obstacle": {"arithmetic": "float", "obstacle": WALL},
    "float hidden 8": {"arithmetic": "float", "hidden": 8},
    "float ACE": {"arithmetic": "float", "critic": True},
    "float traces": {"arithmetic": "float", "trace": 60, "evaluation": "every"},
    "float payoff quadratic": {**PAYOFF, "arithmetic": "float"},
    "float tiles": {"arithmetic": "float", "encoder": "tiles"},
    "float detour H=8 ACE": {**DETOUR, "arithmetic": "float"},
}
SIZES = {"fixed box-table ACE": (2, 4000)}
"""(machines, steps) where not --n and --steps: the box table runs on the layers
control's two states (10,650 inputs a machine)."""
EXPERIMENTS = ("actuator", "goal", "arithmetic", "critic", "representation", "layers-quick")
COMMANDS = {
    "layers-quick": [
        "-c",
        "import json; from asn.experiments import layers; print(json.dumps(layers.run(8, "
        "episodes=4, control_episodes=40, workers=1), sort_keys=True, default=str))",
    ]
}
"""The runs that are no `asn experiment NAME` (their JSON document is their page)."""


# -- one measurement, in its own process -------------------------------------------


def worker(name: str, n: int, steps: int, out: str) -> None:
    """Time `steps` Batch steps of n machines of OPTIONS[name]; print CPU seconds, engine."""
    from asn.batch import Batch, general_engine

    options = OPTIONS[name]
    Batch(np.arange(8), (10, 10, 10), **options).steps(2)  # tables, first use
    b = Batch(np.arange(n), (10, 10, 10), **options)
    start = time.process_time()
    b.steps(steps)
    seconds = time.process_time() - start
    np.savez(out, position=b.position, weights=b.weights, rnd=b.rnd, payoff=b.payoff)
    print(seconds, general_engine())


def _env(kind: str, src: Path = SRC) -> dict:
    env = {k: v for k, v in os.environ.items() if k not in ("ASN_ENGINE", "ASN_ISA")}
    env.update(PYTHON_ENV[kind])
    env["PYTHONPATH"] = str(src)
    return env


def measure(kind: str, name: str, n: int, steps: int, folder: str) -> tuple[float, str]:
    """(CPU seconds, the state file) of one fresh process."""
    out = os.path.join(folder, f"{kind}-{name.replace(' ', '_')}.npz")
    command = [sys.executable, __file__, "--worker", name, str(n), str(steps), out]
    result = subprocess.run(command, env=_env(kind), capture_output=True, text=True, check=True)
    seconds, engine = result.stdout.split()
    if (kind == "numpy") != (engine == "numpy"):
        raise SystemExit(f"{kind} ran on {engine}")
    return float(seconds), out


def _same_states(files: list[str]) -> bool:
    first = np.load(files[0])
    return all(all(np.array_equal(first[k], np.load(f)[k]) for k in first.files) for f in files)


def spread(values) -> str:
    return f"{min(values):8.2f} {statistics.median(values):8.2f} {max(values):8.2f}"


def bench_options(rounds: int, n: int, steps: int, names) -> None:
    print(f"general lanes, N = {n}, {steps} steps, {rounds} rounds (CPU time, fresh processes)")
    print(f"{'option':22} {'kind':9} {'M/s min':>8} {'median':>8} {'max':>8}   ratio min/med/max")
    with tempfile.TemporaryDirectory() as folder:
        for name in names:
            rates: dict[str, list[float]] = {k: [] for k in KINDS}
            files = []
            machines, count = SIZES.get(name, (n, steps))
            for r in range(rounds):
                order = KINDS[r % len(KINDS) :] + KINDS[: r % len(KINDS)]
                for kind in order:
                    seconds, out = measure(kind, name, machines, count, folder)
                    rates[kind].append(machines * count / seconds / 1e6)
                    files.append(out)
            if not _same_states(files):
                raise SystemExit(f"{name}: the kinds' final states differ")
            if (machines, count) != (n, steps):
                print(f"{name}: N = {machines}, {count} steps")
            for kind in KINDS:
                ratio = ""
                if kind != "numpy":
                    ratios = [a / b for a, b in zip(rates[kind], rates["numpy"], strict=True)]
                    ratio = f"x{spread(ratios)} / numpy"
                print(f"{name:22} {kind:9} {spread(rates[kind])}   {ratio}")


# -- the experiments' default runs ------------------------------------------------------


def run_experiment(env: dict, name: str) -> tuple[float, str]:
    """(CPU seconds of the child, its page) of `asn experiment NAME` on one process."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    command = [sys.executable, "-m", "asn", "experiment", name, "--workers", "1", "--no-progress"]
    if name in COMMANDS:
        command = [sys.executable, *COMMANDS[name]]
    result = subprocess.run(command, env=env, capture_output=True, text=True, check=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return cpu, result.stdout


def bench_experiments(names, rounds: int, before: Path | None) -> None:
    envs = {"after": _env("compiled")}
    envs["before"] = _env("numpy") if before is None else _env("compiled", before / "src")
    what = "ASN_ENGINE=numpy" if before is None else str(before)
    print(f"\nexperiments' default runs, one process each, {rounds} rounds (CPU seconds)")
    print(f"before: {what}; after: this tree, compiled")
    print(f"{'experiment':12} {'after min/med/max':>26} {'before min/med/max':>26}  before/after")
    for name in names:
        seconds: dict[str, list[float]] = {"after": [], "before": []}
        pages = set()
        for r in range(rounds):
            for kind in ("after", "before") if r % 2 == 0 else ("before", "after"):
                cpu, page = run_experiment(envs[kind], name)
                seconds[kind].append(cpu)
                pages.add(page)
        if len(pages) != 1:
            raise SystemExit(f"{name}: the pages before and after differ")
        ratios = [a / b for a, b in zip(seconds["before"], seconds["after"], strict=True)]
        print(
            f"{name:12} {spread(seconds['after']):>26} {spread(seconds['before']):>26}"
            f"  x{spread(ratios)}"
        )


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=3, help="rounds (3)")
    parser.add_argument("--n", type=int, default=1024, help="machines (1024)")
    parser.add_argument("--steps", type=int, default=400, help="steps a run (400)")
    parser.add_argument("--experiments", default=",".join(EXPERIMENTS), help="names, or ''")
    parser.add_argument("--no-options", action="store_true", help="skip the options' table")
    parser.add_argument("--options", default=",".join(OPTIONS), help="the options' names")
    parser.add_argument("--before", type=Path, help="the tree to run the experiments before")
    parser.add_argument("--worker", nargs=4, help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.worker:
        name, n, steps, out = args.worker
        return worker(name, int(n), int(steps), out)
    if not args.no_options:
        bench_options(args.rounds, args.n, args.steps, args.options.split(","))
    names = [name for name in args.experiments.split(",") if name]
    if names:
        bench_experiments(names, args.rounds, args.before)


if __name__ == "__main__":
    main()
