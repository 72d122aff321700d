"""The fused step (asn.core.fastpath) against the word-by-word step, state for state.

Hundreds of random configurations: far starts where P wraps, any C, STD,
STEPSIZE, goal and RND, SHORT's printed lines; exponents changed between
runs fall back to the general path, and the two still agree.
"""

import contextlib
import io
import os
import random

import pytest

from asn import CartesianManipulator, Machine
from asn.cells import star_slash_signed
from asn.core import fastpath
from support.fastpath import general_path, machine_of, random_machine, whole_state


def random_config(rng):
    return dict(
        random_machine(rng),
        mode=rng.choice(["short", "very_short", "very_short", "silent_long"]),
        runs=[rng.randint(1, 60) for _ in range(rng.randint(1, 3))],
        exps=rng.random() < 0.2,
    )


def run(cfg, *, general):
    out = io.StringIO()
    m = machine_of(cfg, out)
    if cfg["mode"] == "silent_long":
        m.out = None  # LONG with nowhere to print
    else:
        getattr(m, cfg["mode"])()
    with general_path() if general else contextlib.nullcontext():
        for k, n in enumerate(cfg["runs"]):
            if cfg["exps"] and k == 1:  # an exponent changed while learning
                m.exps.sexp = -1
            m.steps(n)
    return whole_state(m, out)


SEEDS = int(os.environ.get("ASN_FASTPATH_SEEDS", "300"))  # fewer only for quick looks


@pytest.mark.parametrize("seed", range(SEEDS))
def test_fast_path_equals_general_path(seed):
    cfg = random_config(random.Random(seed))
    assert run(cfg, general=False) == run(cfg, general=True), cfg


def test_the_appendix_session_both_ways():
    def session(general):
        out = io.StringIO()
        m = Machine(out=out)
        m.r = 13
        m.move_to(10, 10, 10)
        m.init()
        m.short()
        with general_path() if general else contextlib.nullcontext():
            m.steps(2000)
            m.c = m.std = 0
            m.very_short()
            for start in [(50, 20, -70), (60, 60, 60)]:
                m.move_to(*start)
                m.steps(100)
        return whole_state(m, out)

    fast, general = session(False), session(True)
    assert fast == general
    assert "STEP NUMBER 2000 POSITION = " in fast["text"]


def _machine(**changes):
    m = Machine(out=io.StringIO())
    for name, value in changes.items():
        if name in {"wexp", "xexp", "sexp", "yexp", "cexp", "pexp"}:
            setattr(m.exps, name, value)
        else:
            setattr(m, name, value)
    return m


class _Arm(CartesianManipulator):
    """Another plant: the fused step inlines the simulated arm, so not this."""


@pytest.mark.parametrize(
    "changes, fast",
    [
        ({}, False),  # LONG, printed
        ({"longv": 0}, True),
        ({"longv": -1}, True),
        ({"out": None}, True),  # LONG with nowhere to print
        ({"longv": 0, "debug": 1}, False),
        ({"longv": -1, "debug": -5}, False),
        ({"longv": 0, "sexp": -1}, False),
        ({"longv": 0, "wexp": -3}, False),
        ({"longv": 0, "xexp": -1}, False),
        ({"longv": 0, "yexp": 0}, False),
        ({"longv": 0, "cexp": -3}, False),
        ({"longv": 0, "pexp": 1}, False),
        ({"longv": 0, "plant": _Arm()}, False),
    ],
)
def test_when_the_fast_path_applies(changes, fast):
    assert fastpath.applies(_machine(**changes)) is fast


def test_stopping_and_progress_agree():
    def session(general):
        m = Machine(7, out=io.StringIO())
        m.short()
        m.move_to(30, -20, 5)
        seen = []

        def progress(done, total):
            seen.append((done, total))

        with general_path() if general else contextlib.nullcontext():
            m.steps(50, should_stop=lambda: len(seen) >= 17, progress=progress)
        return whole_state(m, m.out), seen

    fast, general = session(False), session(True)
    assert fast == general
    assert fast[1][-1] == (17, 50) and fast[0]["nsteps"] == 17


@pytest.mark.parametrize("general", [False, True])
def test_an_exception_mid_run_leaves_the_last_completed_step(general):
    reference = Machine(11)
    reference.very_short()
    reference.move_to(40, 40, -40)
    reference.steps(23)

    m = Machine(11)
    m.very_short()
    m.move_to(40, 40, -40)

    def progress(done, total):
        if done == 23:
            raise KeyboardInterrupt

    with general_path() if general else contextlib.nullcontext():
        with pytest.raises(KeyboardInterrupt):
            m.steps(100, progress=progress)
    assert whole_state(m, io.StringIO()) == whole_state(reference, io.StringIO())


@pytest.mark.parametrize(
    "x, r, c",
    [
        ([25, 25, 25, 25, 25, 25], -32768, 100),  # 25 * -32768 wraps to -32768 itself
        ([64, 0, 100, 1, 99, 50], 512, 100),  # 64 * 512 = 32768 wraps to -32768
        ([100, 100, 0, 0, 37, 63], 32767, 32767),  # C large: the `10000 */` quotient wraps
        ([12, 38, 12, 38, 12, 38], -21, -32768),
        ([3, 97, 50, 50, 0, 100], 1, 1),
    ],
)
def test_update_ws_deltas_equal_the_network_word(x, r, c):
    from asn.core.network import Network

    for y in ([100, -100, 0], [-100, -100, 100], [0, 0, 0]):
        net = Network()
        net.w = [[-32768, 32767, 0, 5, -5, 1000] for _ in range(3)]
        net.x, net.y = list(x), list(y)
        expected = [row[:] for row in net.w]
        net.update_ws(r, c)
        up, down = star_slash_signed(tuple(x), r, c, 10000)
        got = [
            fastpath._add(row, up if yj > 0 else down) if yj else row
            for row, yj in zip(expected, y)
        ]
        assert got == net.w
