"""The scalar machine's silent steps in C (asn.core.fastpath on asn.cells.compiled).

Held against `Machine` word by word (the fused step switched off) on random
configurations, silent runs mixed with printed ones; the callbacks asked in
the same order with the same arguments across the compiled chunks; every
instruction set this CPU has; and the Python loop where the step is not
compiled (a value outside a cell, ASN_ENGINE=numpy, an ASN_ISA not here).
"""

import contextlib
import io
import random

import pytest

from asn import Machine
from asn.cells import compiled
from asn.core import fastpath
from support.fastpath import appendix_session, general_path, machine_of, random_machine, whole_state

BUILT = compiled.load() is not None
needs_build = pytest.mark.skipif(not BUILT, reason="the compiled step is not built here")


@pytest.fixture
def calls(monkeypatch):
    """How many steps each call of the compiled step ran."""
    seen = []
    step_one = compiled.step_one

    def counting(cells, rnd, n):
        seen.append(n)
        step_one(cells, rnd, n)

    monkeypatch.setattr(compiled, "step_one", counting)
    return seen


def random_config(rng):
    return dict(
        random_machine(rng),
        # silent runs of 0 (a step), 1, a few, many; a printed run between some
        runs=[
            (
                rng.choice([0, 1, 1, 2, 3, 17, 250, 4200]),
                rng.choice(["very_short", "silent", "short"]),
            )
            for _ in range(rng.randint(1, 4))
        ],
    )


def run(cfg, *, general):
    out = io.StringIO()
    m = machine_of(cfg, out)
    with general_path() if general else contextlib.nullcontext():
        for n, mode in cfg["runs"]:
            if mode == "silent":  # LONG with nowhere to print
                m.long()
                m.out = None
            else:
                m.out = out
                getattr(m, mode)()
            m.steps(min(n, 60) if mode == "short" else n)
    return whole_state(m, out)


@needs_build
@pytest.mark.parametrize("seed", range(120))
def test_compiled_silent_steps_equal_the_word_by_word_machine(seed, calls):
    cfg = random_config(random.Random(seed))
    assert run(cfg, general=False) == run(cfg, general=True), cfg
    silent = [max(1, n) for n, mode in cfg["runs"] if mode != "short"]
    assert calls == silent  # each silent run one call, none for the printed ones


@needs_build
@pytest.mark.parametrize("isa", compiled.available())
def test_every_instruction_set_steps_the_appendix_session(isa, monkeypatch, calls):
    monkeypatch.setenv("ASN_ISA", isa)

    starts = [(50, 20, -70), (-80, 5, -65), (10, 70, -55), (60, 60, 60), (70, -2, -55)]
    m = appendix_session(starts)
    assert (m.position, m.nsteps) == ((0, 3, -3), 2500)
    assert calls == [2000, 100, 100, 100, 100, 100]
    with general_path():
        assert whole_state(m, io.StringIO()) == whole_state(appendix_session(starts), io.StringIO())


def _start(**changes):
    m = Machine(321, c=150, std=250)
    m.very_short()
    m.move_to(40, -30, 70)
    for name, value in changes.items():
        setattr(m, name, value)
    return m._fast_state()


def _python_run(*args, **kwargs):
    """fastpath.run on the Python loop."""
    engine = compiled.engine
    compiled.engine = lambda: "numpy"
    try:
        return fastpath.run(*args, **kwargs)
    finally:
        compiled.engine = engine


def _asked(run, start, total, stop_at=None, raise_at=None):
    """What a run tells its callbacks, the steps it did, and the state it leaves."""
    seen, done = [], [0]

    def should_stop():
        seen.append("asked")
        return stop_at is not None and len(seen) >= stop_at

    def progress(step, of):
        seen.append((step, of))
        if step == raise_at:
            raise KeyboardInterrupt

    try:
        state = run(start, total, None, should_stop, progress, done)
    except KeyboardInterrupt:
        state = None
    return seen, done[0], state


@needs_build
@pytest.mark.parametrize(
    "total, stop_at, raise_at",
    [
        (1, None, None),
        (fastpath.CHUNK, None, None),
        (fastpath.CHUNK + 1, None, None),
        (2 * fastpath.CHUNK + 5, None, None),
        (3 * fastpath.CHUNK, 2 * fastpath.CHUNK + 7, None),  # stopped in the second chunk
        (3 * fastpath.CHUNK, 2 * fastpath.CHUNK, None),  # at the chunk's edge
        (3 * fastpath.CHUNK, 2, None),  # before the second step
        (3 * fastpath.CHUNK, None, fastpath.CHUNK + 3),  # progress raised in the second
        (3 * fastpath.CHUNK, None, fastpath.CHUNK),  # at the first chunk's last step
        (5, None, 1),
    ],
)
def test_the_callbacks_are_asked_as_the_python_loop_asks_them(total, stop_at, raise_at, calls):
    start = _start()
    compiled_run = _asked(fastpath.run, start, total, stop_at, raise_at)
    assert calls and max(calls) <= fastpath.CHUNK
    assert compiled_run == _asked(_python_run, start, total, stop_at, raise_at)


@needs_build
def test_without_callbacks_one_call_runs_them_all(calls):
    start = _start()
    assert fastpath.run(start, 3 * fastpath.CHUNK + 1) == _python_run(start, 3 * fastpath.CHUNK + 1)
    assert calls == [3 * fastpath.CHUNK + 1]


@needs_build
def test_a_printed_run_and_no_steps_stay_in_python(calls):
    start = _start()
    lines = io.StringIO()
    assert fastpath.run(start, 3, lines.write) == _python_run(start, 3, io.StringIO().write)
    assert lines.getvalue().count("STEP NUMBER") == 3
    assert fastpath.run(start, 0) == _python_run(start, 0)
    assert calls == []


@pytest.mark.parametrize(
    "changes",
    [
        {"c": 32768},  # not a cell: the Python loop's arithmetic on it
        {"std": -32769},
        {"stepsize": 40000},
        {"pold": 1 << 20},
        {"nsteps": 32768},
        {"nsteps": -32769},
        {"rnd": -1},
        {"rnd": 65536},
        {"goal": (0, 0, 32768)},
        {"position": (-32769, 0, 0)},
        {"w": [[0] * 6, [0] * 5 + [32768], [0] * 6]},
        {"c": 1.5},
    ],
)
def test_a_value_outside_a_cell_steps_in_python(changes, calls):
    start = _start()._replace(**changes)
    assert fastpath._packed(start) is None
    if "rnd" not in changes and changes.get("c") != 1.5:  # the loop's tables are by RND
        assert fastpath.run(start, 7) == _python_run(start, 7)
    assert calls == []


@pytest.mark.parametrize(
    "changes",
    [
        {"c": -32768, "std": 32767, "stepsize": -32768, "pold": 32767},
        {"nsteps": 32767, "rnd": 65535, "goal": (-32768, 32767, 0)},
        {"nsteps": -32768, "rnd": 0, "position": (32767, -32768, 1)},
    ],
)
def test_the_edges_of_a_cell_are_compiled(changes):
    start = _start()._replace(**changes)
    assert fastpath._packed(start) is not None
    if BUILT:
        assert fastpath.run(start, 9) == _python_run(start, 9)


@pytest.mark.parametrize("setting", [("ASN_ENGINE", "numpy"), ("ASN_ISA", "no-such-isa")])
def test_the_python_loop_when_the_step_is_not_compiled_here(setting, monkeypatch, calls):
    monkeypatch.setenv(*setting)
    m = Machine(99)
    m.very_short()
    m.move_to(5, 5, 5)
    m.steps(300)
    assert calls == []
    reference = Machine(99)
    reference.very_short()
    reference.move_to(5, 5, 5)
    with general_path():
        reference.steps(300)
    assert whole_state(m, io.StringIO()) == whole_state(reference, io.StringIO())


@needs_build
def test_the_packed_cells_are_the_compiled_layout():
    start = _start()
    cells = fastpath._packed(start)
    assert len(cells) == compiled.ONE_CELLS
    names = [name for name, rows in compiled.ONE_ROWS for _ in range(rows)]
    at = {name: [v for n, v in zip(names, cells, strict=True) if n == name] for name in set(names)}
    assert at["pos"] == list(start.position) and at["goal"] == list(start.goal)
    assert at["w"] == [w for row in start.w for w in row]
    assert (at["pold"], at["c"], at["std"], at["stepsize"]) == (
        [start.pold],
        [start.c],
        [start.std],
        [start.stepsize],
    )


@needs_build
@pytest.mark.parametrize(
    "cells, rnd, message",
    [
        (("h", 41), ("q", 1), "42 cells"),
        (("i", 42), ("q", 1), "42 cells"),
        (("h", 42), ("l", 1), "one RND"),
        (("h", 42), ("q", 2), "one RND"),
    ],
)
def test_step_one_refuses_other_arrays(cells, rnd, message):
    from array import array

    with pytest.raises(ValueError, match=message):
        compiled.step_one(array(cells[0], [0] * cells[1]), array(rnd[0], [1] * rnd[1]), 1)


def test_step_one_without_the_build_says_so(monkeypatch):
    from array import array

    monkeypatch.setenv("ASN_ENGINE", "numpy")
    with pytest.raises(RuntimeError, match="not built"):
        compiled.step_one(array("h", [0] * compiled.ONE_CELLS), array("q", [1]), 1)


@needs_build
@pytest.mark.parametrize("which", ["should_stop", "progress"])
def test_one_callback_alone_is_asked_a_chunk_at_a_time(which, calls):
    start, told = _start(), []
    callbacks = {
        "should_stop": lambda: told.append("asked") or False,
        "progress": lambda step, of: told.append(step),
    }
    total = 2 * fastpath.CHUNK + 3
    state = fastpath.run(start, total, None, **{which: callbacks[which]})
    assert calls == [fastpath.CHUNK, fastpath.CHUNK, 3]
    assert len(told) == (total - 1 if which == "should_stop" else total)
    assert state == _python_run(start, total)
