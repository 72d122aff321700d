"""Microseconds per step of the scalar engine on the silent 2,500-step session.

Four engines run Appendix A's session (2,000 learning steps, then five
frozen runs of 100):

- plain:    a plain reading of blocks 300-318 in Python, one function per
            word, written below (the yardstick);
- general:  asn.Machine word by word (asn.core.fastpath switched off);
- fused:    asn.Machine.steps on the fused Python loop of asn.core.fastpath
            (ASN_ENGINE=numpy: the compiled step not used);
- compiled: asn.Machine.steps as shipped: the silent steps in the compiled
            1982 step (asn.cells.compiled.step_one), where it is built.

Each round runs every engine in a fresh process, in turn (the order turned
a round), each process timing the best of --repeat sessions after one
untimed; the ratios to plain are taken within a round, and min / median /
max over --rounds are printed. Each run must end at Appendix A's (0, 3, -3).
Run:
    PYTHONPATH=src python3 benchmarks/bench_scalar.py [--rounds N] [--repeat N]
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import time

from asn import Machine
from asn.core import fastpath

FROZEN_STARTS = [(50, 20, -70), (-80, 5, -65), (10, 70, -55), (60, 60, 60), (70, -2, -55)]
FINAL_POSITION = (0, 3, -3)
STEPS = 2500


# == a plain reading of the listing (blocks 300-318), one function per word ==
def wrap(n):
    return ((n + 32768) & 65535) - 32768


def star_slash(a, b, c):  # */ : 32-bit product, toward zero
    q = abs(a * b) // abs(c)
    return wrap(q if (a * b < 0) == (c < 0) else -q)


class Listing:
    """Blocks 300-318 read word by word, variables as attributes."""

    def __init__(self, rnd):
        self.W = [0] * 18  # block 300: W X S Y, NUM-CELLS 3, NUM-INPUTS 6
        self.X, self.S, self.Y = [0] * 6, [0] * 3, [0] * 3
        self.WEXP = self.XEXP = self.SEXP = self.YEXP = -2
        self.CEXP, self.PEXP = -4, 0
        self.C, self.STD, self.P, self.POLD, self.R, self.NSTEPS = 100, 200, 0, 0, 0, 0
        self.RND, self.STEPSIZE = rnd, 1
        self.POS, self.GOAL = [0, 0, 0], [0, 0, 0]

    def ten_pow(self, n):  # block 302: 10^ (its DO runs at least once)
        return wrap(10 ** max(1, n))

    def star_e(self, a, b, ea, eb, er):  # block 302: *E
        d = wrap(er - wrap(ea + eb))
        if d > 0:
            return star_slash(a, b, self.ten_pow(d))
        if d == 0:
            return wrap(a * b)
        return wrap(a * wrap(b * self.ten_pow(abs(d))))

    def random(self):  # block 303: RANDOM
        self.RND = (self.RND * 31421 + 6927) & 65535
        return wrap(self.RND)

    def choose(self, n):  # CHOOSE
        self.random()
        return (self.RND * n) >> 16

    def dist(self):  # DIST
        total = 0
        for _ in range(8):
            total += self.choose(100)
        return total

    def gauss(self):  # GAUSS
        return star_slash(star_slash(self.dist() - 400, 122, 100), self.STD, 100)

    def cellnc(self, j):  # block 305: CELLNC
        self.S[j] = 0
        total = 0
        for i in range(6):
            total = wrap(
                total + self.star_e(self.W[j * 6 + i], self.X[i], self.WEXP, self.XEXP, self.SEXP)
            )
        self.S[j] = total
        total = wrap(total + self.gauss())
        one = self.ten_pow(abs(self.YEXP))
        self.Y[j] = one if total > 0 else 0 if total == 0 else wrap(-one)

    def calc_act(self):  # CALC-ACT
        for j in range(3):
            self.cellnc(j)

    def reinf(self):  # block 306: REINF
        self.R = wrap(self.POLD - self.P)

    def update_ws(self):  # UPDATE-WS
        for j in range(3):
            for i in range(6):
                v = self.star_e(self.X[i], self.Y[j], self.XEXP, self.YEXP, self.WEXP)
                v = self.star_e(v, self.R, self.WEXP, self.PEXP, self.WEXP)
                v = self.star_e(v, self.C, self.WEXP, self.CEXP, self.WEXP)
                self.W[j * 6 + i] = wrap(self.W[j * 6 + i] + v)

    def learn_net(self):  # LEARN-NET
        self.reinf()
        self.update_ws()

    def traces(self):  # block 308: TRACES
        self.POLD = self.P

    def clamp(self, n):  # block 313: CLAMP
        return 0 if n < 0 else 100 if n > 100 else n

    def sense(self):  # SENSE
        for i in range(3):
            p = self.POS[i]
            self.X[2 * i] = self.clamp(wrap(star_slash(p, -100, 75) + 25))
            self.X[2 * i + 1] = self.clamp(wrap(star_slash(p, 100, 75) + 25))

    def act(self):  # ACT
        for i in range(3):
            move = self.star_e(self.Y[i], 1, self.YEXP, 0, 0)
            self.POS[i] = wrap(self.POS[i] + wrap(move * self.STEPSIZE))

    def eval(self):  # EVAL
        total = 0
        for i in range(3):
            e = wrap(self.POS[i] - self.GOAL[i])
            total = wrap(total + star_slash(e, e, 1))
        self.P = total

    def move_to(self, x, y, z):  # block 314: MOVE-TO
        self.POS = [x, y, z]
        self.eval()
        self.traces()

    def zero_net(self):  # block 316: ZERO-NET
        self.W, self.X, self.S, self.Y = [0] * 18, [0] * 6, [0] * 3, [0] * 3
        self.NSTEPS = 0

    def steps(self, n):  # block 317: STEPS (silent)
        for _ in range(n):
            self.NSTEPS = wrap(self.NSTEPS + 1)
            self.sense()
            self.calc_act()
            self.act()
            self.eval()
            self.learn_net()
            self.traces()

    def init(self):  # INIT
        self.GOAL = [0, 0, 0]
        self.zero_net()
        self.eval()
        self.traces()


# == the three sessions =======================================================
def plain_session() -> tuple:
    m = Listing(45974)
    m.R = 13
    m.move_to(10, 10, 10)
    m.init()
    m.steps(2000)
    m.C = m.STD = 0
    for start in FROZEN_STARTS:
        m.move_to(*start)
        m.steps(100)
    return tuple(m.POS)


def machine_session() -> tuple:
    """Appendix A's 2,500 steps through asn.Machine, no output."""
    m = Machine(45974)
    m.r = 13
    m.move_to(10, 10, 10)
    m.init()
    m.steps(2000)
    m.c = m.std = 0
    for start in FROZEN_STARTS:
        m.move_to(*start)
        m.steps(100)
    return m.position


def silent_session() -> Machine:
    """The session on the shipped machine (used by bench_batch.py too)."""
    m = Machine(45974)
    m.r = 13
    m.move_to(10, 10, 10)
    m.init()
    m.steps(2000)
    m.c = m.std = 0
    for start in FROZEN_STARTS:
        m.move_to(*start)
        m.steps(100)
    assert m.position == FINAL_POSITION, m.position
    return m


def general_session() -> tuple:
    applies = fastpath.applies
    fastpath.applies = lambda m: False
    try:
        return machine_session()
    finally:
        fastpath.applies = applies


ENGINES = {
    "plain": plain_session,
    "general": general_session,
    "fused": machine_session,
    "compiled": machine_session,
}
ENVIRONMENT = {"fused": {"ASN_ENGINE": "numpy"}, "compiled": {}}


def time_engine(name: str, repeat: int) -> float:
    """The best of `repeat` sessions of one engine, after one untimed, in seconds."""
    if name == "compiled":
        from asn.cells import compiled

        assert compiled.engine() != "numpy", "the compiled step is not built here"
    session = ENGINES[name]
    assert session() == FINAL_POSITION, name  # tables built, imports done: untimed
    best = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        final = session()
        best = min(best, time.perf_counter() - start)
        assert final == FINAL_POSITION, (name, final)
    return best


def fresh(name: str, repeat: int) -> float:
    """:func:`time_engine` in a fresh process."""
    env = {k: v for k, v in os.environ.items() if k != "ASN_ENGINE"}
    env.update(ENVIRONMENT.get(name, {}))
    done = subprocess.run(
        [sys.executable, __file__, "--engine", name, "--repeat", str(repeat)],
        env=env,
        capture_output=True,
        text=True,
        check=True,
    )
    return float(done.stdout.split()[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--engine", choices=ENGINES, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.engine:  # a child: one engine, one number
        print(time_engine(args.engine, args.repeat))
        return
    names = list(ENGINES)
    seconds: dict[str, list[float]] = {name: [] for name in names}
    ratios: dict[str, list[float]] = {name: [] for name in names}
    for round_ in range(args.rounds):
        order = names if round_ % 2 == 0 else names[::-1]
        this = {name: fresh(name, args.repeat) for name in order}
        for name in names:
            seconds[name].append(this[name])
            ratios[name].append(this["plain"] / this[name])
    print(
        f"silent 2,500-step session: {args.rounds} rounds of fresh processes in turn, "
        f"best of {args.repeat} a process; min / median / max"
    )
    for name in names:
        us = [t / STEPS * 1e6 for t in seconds[name]]
        x = ratios[name]
        print(
            f"  {name:9s} {min(us):7.2f} {statistics.median(us):7.2f} {max(us):7.2f} us/step"
            f"   {min(x):7.2f} {statistics.median(x):7.2f} {max(x):7.2f} x plain"
        )


if __name__ == "__main__":
    main()
