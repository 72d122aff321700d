"""Save, restore and continue; corrupt and hostile files refused cleanly."""

import json
import math
import os
import signal
import subprocess
import sys

import pytest

from asn import CartesianManipulator, Machine, StateFileError
from asn.core.state import REAL_MAX
from asn.files import FileWriteError
from asn.plants.remote import PlantServer, connect


def _session_start():
    m = Machine(45974)
    m.move_to(10, 10, 10)
    m.init()
    return m


def _state(m):
    return (
        m.position,
        m.weights.tolist(),
        m.rnd,
        m.payoff,
        m.old_payoff,
        m.reinforcement,
        m.nsteps,
        m.x.tolist(),
        m.s.tolist(),
        m.y.tolist(),
    )


def test_save_restore_continue_equals_straight_run(tmp_path):
    straight = _session_start()
    straight.steps(2500)

    first = _session_start()
    first.steps(1234)
    path = tmp_path / "half.json"
    first.save(path)
    second = Machine.restore(path)
    second.steps(2500 - 1234)
    assert _state(second) == _state(straight)
    assert second.nsteps == 2500


def test_everything_round_trips(tmp_path):
    m = Machine(999, c=37, std=11)
    m.move_to(-40, 7, 120)
    m.set_goal(5, -5, 3)
    m.stepsize = 3
    m.exps.cexp = -3
    m.debug = 1
    m.very_short()
    m.steps(17)
    m.save(tmp_path / "m.json")
    r = Machine.restore(tmp_path / "m.json")
    for name in ("c", "std", "goal", "stepsize", "longv", "debug", "rnd"):
        assert getattr(r, name) == getattr(m, name), name
    assert r.exps == m.exps
    assert _state(r) == _state(m)


def test_save_is_atomic_and_leaves_no_temporary_files(tmp_path, monkeypatch):
    path = tmp_path / "m.json"
    Machine(1).save(path)
    before = path.read_text()

    def crash(*args, **kwargs):
        raise OSError("disk full")

    monkeypatch.setattr(os, "replace", crash)
    with pytest.raises(OSError):
        Machine(2).save(path)
    assert path.read_text() == before  # the old file survives whole
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m.json"]


def _valid(tmp_path):
    path = tmp_path / "ok.json"
    _session_start().save(path)
    return json.loads(path.read_text())


CORRUPTIONS = [
    ("not json", lambda d: "{this is not json"),
    ("truncated", lambda d: json.dumps(d)[:100]),
    ("a list", lambda d: "[1, 2, 3]"),
    ("wrong format", lambda d: json.dumps(dict(d, format="pickle"))),
    ("wrong version", lambda d: json.dumps(dict(d, version=99))),
    ("a bool for the version", lambda d: json.dumps(dict(d, version=True))),
    ("a float for the version", lambda d: json.dumps(dict(d, version=1.0))),
    ("rnd too big", lambda d: json.dumps(dict(d, rnd=70000))),
    ("cell out of range", lambda d: json.dumps(dict(d, c=40000))),
    ("float", lambda d: json.dumps(dict(d, std=2.5))),
    ("bool", lambda d: json.dumps(dict(d, p=True))),
    ("string", lambda d: json.dumps(dict(d, nsteps="__import__('os')"))),
    ("short weights", lambda d: json.dumps(dict(d, w=d["w"][:2]))),
    ("ragged weights", lambda d: json.dumps(dict(d, w=[[1, 2]] * 3))),
    ("missing position", lambda d: json.dumps({k: v for k, v in d.items() if k != "position"})),
    ("huge cells", lambda d: json.dumps(dict(d, cells=10**9))),
    (
        "a 1x1 network",
        lambda d: json.dumps(dict(d, cells=1, inputs=1, w=[[0]], x=[0], s=[0], y=[0], yold=[0])),
    ),
    ("deep nesting", lambda d: "[" * 100000 + "]" * 100000),
    ("binary", lambda d: b"\x00\xff\xfe garbage".decode("latin-1")),
]


@pytest.mark.parametrize("name, corrupt", CORRUPTIONS, ids=[c[0] for c in CORRUPTIONS])
def test_corrupt_files_are_refused_with_one_line(tmp_path, name, corrupt):
    path = tmp_path / "bad.json"
    path.write_text(corrupt(_valid(tmp_path)), encoding="latin-1")
    with pytest.raises(StateFileError) as info:
        Machine.restore(path)
    message = str(info.value)
    assert message and "\n" not in message


def test_a_bool_is_not_a_version(tmp_path):
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(dict(_valid(tmp_path), version=True)))
    with pytest.raises(StateFileError, match="unsupported version True"):
        Machine.restore(path)


@pytest.mark.skipif(
    os.stat(os.path.dirname(os.path.realpath(os.devnull))).st_dev == os.stat(os.sep).st_dev,
    reason="no devices' folder of its own here",
)
@pytest.mark.parametrize("name", ["full.json", "asn-test-machine.json"])
def test_a_save_into_the_devices_folder_is_refused_and_makes_nothing(name):
    devices = os.path.dirname(os.path.realpath(os.devnull))
    path = os.path.join(devices, name)
    before = set(os.listdir(devices))
    with pytest.raises(StateFileError, match=f"cannot save into {devices}: it holds devices"):
        Machine(2).save(path)
    assert set(os.listdir(devices)) == before


def test_a_save_through_a_link_into_the_devices_folder_is_refused(tmp_path):
    devices = os.path.dirname(os.path.realpath(os.devnull))
    if os.stat(devices).st_dev == os.stat(os.sep).st_dev:
        pytest.skip("no devices' folder of its own here")
    (tmp_path / "dev").symlink_to(devices)
    with pytest.raises(StateFileError, match="holds devices"):
        Machine(2).save(tmp_path / "dev" / "m.json")
    assert not os.path.exists(os.path.join(devices, "m.json"))


def test_missing_and_oversized_files(tmp_path):
    with pytest.raises(StateFileError, match="cannot read"):
        Machine.restore(tmp_path / "nowhere.json")
    big = tmp_path / "big.json"
    big.write_text(" " * (2 << 20))
    with pytest.raises(StateFileError, match="too large"):
        Machine.restore(big)


def test_a_nul_in_the_name_is_a_clean_error(tmp_path):
    with pytest.raises(StateFileError, match="cannot read"):
        Machine.restore(str(tmp_path / "a\x00b"))


def test_files_get_the_usual_mode_and_keep_their_own(tmp_path):
    path = tmp_path / "m.json"
    umask = os.umask(0o022)
    try:
        Machine().save(path)
        assert path.stat().st_mode & 0o777 == 0o644
        path.chmod(0o600)
        Machine().save(path)
        assert path.stat().st_mode & 0o777 == 0o600
    finally:
        os.umask(umask)


# -- the boundaries of the format ------------------------------------------
def _write(tmp_path, data_or_text):
    path = tmp_path / "edge.json"
    text = data_or_text if isinstance(data_or_text, str) else json.dumps(data_or_text)
    path.write_text(text, encoding="utf-8")
    return path


def test_a_file_of_exactly_one_mebibyte_is_read(tmp_path):
    from asn.core.state import MAX_BYTES

    text = json.dumps(_valid(tmp_path))
    assert MAX_BYTES == 1 << 20
    padded = text + " " * (MAX_BYTES - len(text))
    assert len(padded.encode()) == 1 << 20
    assert Machine.restore(_write(tmp_path, padded)).rnd == 45974
    with pytest.raises(StateFileError, match="too large"):
        Machine.restore(_write(tmp_path, padded + " "))


@pytest.mark.parametrize(
    "field, value",
    [
        ("rnd", 0),
        ("rnd", 65535),
        ("c", -32768),
        ("p", 32767),
        ("nsteps", -32768),
        ("stepsize", -32768),
    ],
)
def test_edge_values_round_trip(tmp_path, field, value):
    data = dict(_valid(tmp_path), **{field: value})
    m = Machine.restore(_write(tmp_path, data))
    assert getattr(m, field) == value


@pytest.mark.parametrize(
    "field, value", [("rnd", 65536), ("rnd", -1), ("c", 32768), ("r", -32769), ("stepsize", 32768)]
)
def test_values_past_the_edge_are_refused(tmp_path, field, value):
    data = dict(_valid(tmp_path), **{field: value})
    with pytest.raises(StateFileError, match=f"field '{field}'"):
        Machine.restore(_write(tmp_path, data))


@pytest.mark.parametrize(
    "field, fix",
    [
        ("w", lambda d: [[-32768] * 6] * 3),
        ("x", lambda d: [-32768] * 6),
        ("position", lambda d: [-32768, 32767, 0]),
        ("goal", lambda d: [-32768, 0, 32767]),
    ],
)
def test_lists_at_the_edge_round_trip(tmp_path, field, fix):
    data = _valid(tmp_path)
    data[field] = fix(data)
    m = Machine.restore(_write(tmp_path, data))
    again = tmp_path / "again.json"
    m.save(again)
    assert json.loads(again.read_text())[field] == data[field]
    if field == "position":
        assert m.last_position == tuple(data[field])


@pytest.mark.parametrize("field", ["yold", "exponents", "rnd", "goal", "stepsize", "longv"])
def test_a_missing_field_is_refused_by_name(tmp_path, field):
    data = {k: v for k, v in _valid(tmp_path).items() if k != field}
    with pytest.raises(StateFileError, match=field):
        Machine.restore(_write(tmp_path, data))


@pytest.mark.parametrize(
    "change, message",
    [
        ({"x": [0] * 5}, "'x' must be a list of 6"),
        ({"s": [0] * 4}, "'s' must be a list of 3"),
        ({"yold": [0, 0, 32768]}, "'yold' must be an integer"),
        ({"exponents": {"wexp": -2}}, "must name"),
        ({"cells": 4}, "3 cells and 6 inputs"),
        ({"inputs": 8}, "3 cells and 6 inputs"),
        ({"cells": 64}, "3 cells and 6 inputs"),
        ({"cells": 65}, "'cells' must be an integer in 1..64"),
        ({"inputs": 0}, "'inputs' must be an integer in 1..64"),
    ],
)
def test_wrong_sizes_are_refused(tmp_path, change, message):
    with pytest.raises(StateFileError, match=message):
        Machine.restore(_write(tmp_path, dict(_valid(tmp_path), **change)))


def test_the_file_names_every_field():
    m = Machine(3)
    data = m.to_dict()
    assert set(data) == {
        "format",
        "version",
        "rnd",
        "cells",
        "inputs",
        "c",
        "std",
        "p",
        "pold",
        "r",
        "nsteps",
        "longv",
        "debug",
        "exponents",
        "position",
        "goal",
        "stepsize",
        "w",
        "x",
        "s",
        "y",
        "yold",
    }
    assert (data["format"], data["version"], data["cells"], data["inputs"]) == (
        "asn-machine",
        1,
        3,
        6,
    )


# -- write failures: one wording, the user's path ----------------------------
@pytest.mark.parametrize(
    "where, reason",
    [
        ("/nonexistent/x.json", "No such file or directory"),
        ("/proc/x.json", None),
    ],
)
def test_a_write_failure_names_the_users_path(where, reason):
    from asn.files import FileWriteError

    with pytest.raises(FileWriteError) as info:
        Machine().save(where)
    message = str(info.value)
    assert message.startswith(f"cannot write {where}: ")
    assert ".tmp" not in message and "\n" not in message
    assert info.value.filename == where and isinstance(info.value, OSError)
    if reason:
        assert message == f"cannot write {where}: {reason}"


def test_writing_over_a_folder_is_refused(tmp_path):
    from asn.files import FileWriteError

    with pytest.raises(FileWriteError, match=f"cannot write {tmp_path}: it is a folder"):
        Machine().save(tmp_path)


def test_a_failure_after_the_temporary_file_names_only_the_target(tmp_path, monkeypatch):
    from asn.files import FileWriteError

    def full(*args, **kwargs):
        raise OSError(28, "No space left on device", str(tmp_path / ".m.json.abc.tmp"))

    monkeypatch.setattr(os, "fsync", full)
    with pytest.raises(FileWriteError) as info:
        Machine().save(tmp_path / "m.json")
    assert str(info.value) == f"cannot write {tmp_path / 'm.json'}: No space left on device"
    assert info.value.errno == 28
    assert list(tmp_path.iterdir()) == []


def test_a_read_failure_is_worded_like_a_write_failure(tmp_path):
    path = tmp_path / "nowhere.json"
    with pytest.raises(StateFileError) as info:
        Machine.restore(path)
    assert str(info.value) == f"cannot read {path}: No such file or directory"
    with pytest.raises(StateFileError) as info:
        Machine.restore(tmp_path)
    assert str(info.value) == f"cannot read {tmp_path}: Is a directory"


# -- untrusted numbers in a float machine file ---------------------------------
def _float_file(tmp_path, **change):
    m = Machine(arithmetic="float")
    m.move_to(10, 10, 10)
    m.init()
    m.steps(3)
    data = json.loads(json.dumps(m.to_dict()))
    for name, value in change.items():
        data[name] = value
    path = tmp_path / "f.json"
    path.write_text(json.dumps(data), encoding="utf-8")  # NaN, Infinity as Python writes them
    return path, data


UNTRUSTED = [
    # (field, value, where the value goes)
    ("p", float("nan"), None),
    ("pold", float("inf"), None),
    ("r", float("-inf"), None),
    ("p", 10**400, None),
    ("p", -(10**400), None),
    ("p", 1e308, None),
    ("w", 1e308, 0),
    ("x", float("nan"), 1),
    ("position", 2.0**53 * 2, 2),
    ("velocity", float("inf"), 0),
]


@pytest.mark.parametrize("field, value, index", UNTRUSTED)
def test_a_float_file_with_a_number_out_of_range_is_refused_in_one_line(
    tmp_path, field, value, index
):
    path, data = _float_file(tmp_path)
    if index is None:
        data[field] = value
    elif field == "w":
        data["w"][1][index] = value
    else:
        data[field][index] = value
    path.write_text(json.dumps(data), encoding="utf-8")
    with pytest.raises(StateFileError) as info:
        Machine.restore(path)
    assert str(info.value) == f"field {field!r} must be a finite number, at most 2**53 in magnitude"


@pytest.mark.parametrize("value", [REAL_MAX, -REAL_MAX, 2**53, -(2**53), 0, -0.5])
def test_a_float_file_at_the_edge_of_the_range_is_read(tmp_path, value):
    path, data = _float_file(tmp_path, p=value)
    assert Machine.restore(path).p == value
    assert type(Machine.restore(path).p) is float


@pytest.mark.parametrize("value", [math.nextafter(REAL_MAX, math.inf), 2**53 + 1])
def test_a_float_file_just_past_the_edge_is_refused(tmp_path, value):
    path, _ = _float_file(tmp_path, p=value)
    with pytest.raises(StateFileError, match="^field 'p' must be a finite number"):
        Machine.restore(path)


@pytest.mark.parametrize(
    "spoil, field",
    [
        (lambda m: setattr(m, "p", float("nan")), "p"),
        (lambda m: m.network.w[0].__setitem__(2, 1e308), "w"),
        (lambda m: m.network.x.__setitem__(0, float("inf")), "x"),
    ],
)
def test_a_machine_restore_would_refuse_is_not_saved(tmp_path, spoil, field):
    m = Machine(arithmetic="float")
    path = tmp_path / "m.json"
    m.save(path)
    before = path.read_bytes()
    spoil(m)
    with pytest.raises(StateFileError) as info:
        m.save(path)
    assert str(info.value) == (
        f"cannot save: field {field!r} must be a finite number, at most 2**53 in magnitude"
    )
    assert path.read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m.json"]


def test_the_shell_refuses_a_huge_number_in_one_line_and_keeps_its_machine(tmp_path):
    path, _ = _float_file(tmp_path, p=10**400)
    lines = f"RESTORE {path}\nNSTEPS ?\nSAVE {tmp_path / 'after'}\n"
    done = _asn([], lines)
    assert done.stdout.splitlines()[1] == (
        f"RESTORE {path}: field 'p' must be a finite number, at most 2**53 in magnitude"
    )
    assert "INTERNAL ERROR" not in done.stdout and done.stderr == ""
    assert json.loads((tmp_path / "after.json").read_text())["nsteps"] == 0


# -- what RESTORE reads: regular files, without waiting -------------------------------
@pytest.mark.parametrize(
    "make, reason",
    [
        (os.mkfifo, "not a regular file"),
        (lambda p: p.symlink_to("/dev/zero"), "not a regular file"),
        (lambda p: p.symlink_to("/dev/null"), "not a regular file"),
        (os.mkdir, "Is a directory"),
    ],
)
def test_restore_refuses_what_is_not_a_regular_file_without_waiting(tmp_path, make, reason):
    path = tmp_path / "odd.json"
    make(path)

    def waited(signum, frame):
        raise AssertionError("RESTORE waited on the file")

    previous = signal.signal(signal.SIGALRM, waited)
    signal.alarm(10)  # a FIFO with no writer would block a plain open() here
    try:
        with pytest.raises(StateFileError) as info:
            Machine.restore(path)
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)
    assert str(info.value) == f"cannot read {path}: {reason}"


def test_the_restore_word_refuses_a_fifo_in_one_line(tmp_path):
    fifo = tmp_path / "fifo.json"
    os.mkfifo(fifo)
    done = _asn([], f"RESTORE {fifo}\n1 .\n", timeout=60)
    assert done.stdout.splitlines()[1:3] == [f"RESTORE {fifo}: not a regular file", "OK 1 ."]


# -- SAVE through links, never over a read-only file -------------------------------------
def test_save_writes_through_a_symlink(tmp_path):
    (tmp_path / "runs").mkdir()
    link = tmp_path / "current.json"
    link.symlink_to(tmp_path / "runs" / "run7.json")
    m = Machine(7)
    m.save(link)
    assert link.is_symlink()
    assert Machine.restore(tmp_path / "runs" / "run7.json").rnd == 7


def test_save_refuses_a_read_only_file_in_one_line(tmp_path):
    path = tmp_path / "kept.json"
    Machine(1).save(path)
    path.chmod(0o444)
    before = path.read_bytes()
    with pytest.raises(FileWriteError) as info:
        Machine(2).save(path)
    assert str(info.value) == f"cannot write {path}: it is read-only"
    assert path.read_bytes() == before
    done = _asn([], f"SAVE {path}\n")
    assert done.stdout.splitlines()[1] == f"SAVE {path}: it is read-only"
    assert path.read_bytes() == before


def test_save_removes_the_temporaries_a_killed_save_left(tmp_path):
    dead = subprocess.run(
        [sys.executable, "-c", "import os; print(os.getpid())"],
        capture_output=True,
        text=True,
        check=True,
    )
    stale = tmp_path / f".m.json.{int(dead.stdout)}.k1ll3d00.tmp"
    stale.write_text("{half")
    _asn([], f"SAVE {tmp_path / 'm'}\n")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m.json"]


# -- a machine on a driver's plant: SAVE it, RESTORE onto the plant --------------------
def _asn(args, text, timeout=300):
    return subprocess.run(
        [sys.executable, "-m", "asn", *args],
        input=text,
        capture_output=True,
        text=True,
        timeout=timeout,
        env=dict(os.environ),
    )


def _trained(plant=None, steps=20):
    m = Machine(plant=plant)
    m.move_to(10, 10, 10)
    m.init()
    m.very_short()
    m.steps(steps)
    return m


def test_a_remote_run_saved_and_restored_onto_the_plant_continues_as_a_straight_run(tmp_path):
    straight = _trained(steps=50)
    arm = CartesianManipulator()
    with PlantServer(arm) as server:
        with connect(server.url) as driver:
            remote = _trained(driver, steps=20)
            remote.save(tmp_path / "remote.json")
            remote.move_to(1, 2, 3)
            remote.steps(7)  # the plant wanders on
            restored = Machine.restore(tmp_path / "remote.json", plant=driver)
            assert restored.plant is driver and arm.sense() == _trained(steps=20).position
            restored.steps(30)
            assert _state(restored) == _state(straight)
            assert arm.sense() == straight.position
    assert json.loads((tmp_path / "remote.json").read_text()) == _trained(steps=20).to_dict()


def test_a_file_the_plant_cannot_take_is_refused_before_the_plant_moves(tmp_path):
    Machine(joints=2).save(tmp_path / "two.json")
    _, data = _float_file(tmp_path)
    data["position"][0] = 7.5  # a float arm's position between joint units
    (tmp_path / "float.json").write_text(json.dumps(data))
    arm = CartesianManipulator()
    with PlantServer(arm) as server, connect(server.url) as driver:
        Machine(plant=driver).move_to(4, 5, 6)
        for name, message in [
            ("two", "the plant cannot take this machine: joints must be the plant's 3, not 2"),
            ("float", "a driver's plant takes whole joint positions, not a float arm's"),
        ]:
            with pytest.raises(StateFileError) as info:
                Machine.restore(tmp_path / f"{name}.json", plant=driver)
            assert str(info.value) == message
            assert arm.sense() == (4, 5, 6)


def test_the_shell_saves_a_remote_run_and_restores_onto_the_served_arm(tmp_path):
    plain, remote = tmp_path / "plainrun", tmp_path / "remoterun"
    local = _asn([], f"10 10 10 MOVE-TO INIT VERY-SHORT 20 STEPS\nSAVE {plain}\n")
    assert f"SAVED {plain}.json" in local.stdout
    arm = CartesianManipulator()
    with PlantServer(arm) as server:
        session = [
            "1 2 3 MOVE-TO",
            f"SAVE {remote}",
            f"RESTORE {plain}",
            "SHORT 2 STEPS",
            f"RESTORE {remote}",
            "NSTEPS ?",
        ]
        done = _asn(["--plant", server.url], "\n".join(session) + "\n")
        served = arm.sense()
    straight = _trained(steps=22)
    out = done.stdout
    assert done.returncode == 0 and done.stderr == ""
    assert f"SAVED {remote}.json" in out and f"RESTORED {plain}.json" in out
    shown = " ".join(str(v) for v in straight.position)
    assert f"STEP NUMBER 22 POSITION = {shown} " in out
    assert f"RESTORED {remote}.json" in out and out.endswith("OK NSTEPS ?\n0 OK \n")
    assert served == (1, 2, 3)  # the last RESTORE moved the served arm back


def test_the_shell_refuses_a_file_the_served_arm_cannot_take_and_stays_on_it(tmp_path):
    two = tmp_path / "two"
    _asn([], f"2 JOINTS !\nSAVE {two}\n")
    arm = CartesianManipulator()
    with PlantServer(arm) as server:
        done = _asn(["--plant", server.url], f"5 6 7 MOVE-TO\nRESTORE {two}\n1 1 1 MOVE-TO\n")
        served = arm.sense()
    lines = done.stdout.splitlines()
    assert lines[3] == (
        f"RESTORE {two}.json: the plant cannot take this machine: joints must be the plant's 3, not 2"
    )
    assert served == (1, 1, 1)


def test_a_refused_file_leaves_no_descriptor_open(tmp_path):
    fifo = tmp_path / "fifo.json"
    os.mkfifo(fifo)
    before = len(os.listdir("/proc/self/fd"))
    for _ in range(20):
        with pytest.raises(StateFileError):
            Machine.restore(fifo)
    assert len(os.listdir("/proc/self/fd")) == before


@pytest.mark.parametrize(
    "path, message, reason",
    [
        ("/proc/self/mem", "cannot read /proc/self/mem: Input/output error", None),
        (
            "{tmp}/text.json",
            "cannot read {tmp}/text.json: not a JSON machine file (",
            "not a JSON machine file",
        ),
    ],
)
def test_a_file_that_cannot_be_read_as_json_is_one_line_with_its_reason(
    tmp_path, path, message, reason
):
    (tmp_path / "text.json").write_text("SAVE is not JSON")
    path, message = path.format(tmp=tmp_path), message.format(tmp=tmp_path)
    with pytest.raises(StateFileError) as info:
        Machine.restore(path)  # /proc/self/mem is a regular file whose first page cannot be read
    assert str(info.value).startswith(message) and "\n" not in str(info.value)
    assert info.value.reason == (reason or message.split(": ", 1)[1])


class VelocityDriver:
    """A driver's plant (not the simulated arm) that moves as the velocity actuator."""

    actuator = "velocity"

    def __init__(self):
        from asn.core.config import Config

        self.arm = CartesianManipulator(config=Config(actuator="velocity"))

    goal = property(lambda self: self.arm.goal)
    stepsize = property(
        lambda self: self.arm.stepsize, lambda self, v: setattr(self.arm, "stepsize", v)
    )

    def sense(self):
        return self.arm.sense()

    def act(self, moves):
        self.arm.act(moves)

    def eval(self):
        return self.arm.eval()

    def move_to(self, *joints):
        self.arm.move_to(*joints)

    def set_goal(self, *goal):
        self.arm.set_goal(*goal)


def _moving(steps):
    m = Machine(actuator="velocity")
    m.move_to(10, 10, 10)
    m.init()
    m.very_short()
    m.steps(steps)
    return m


def test_a_moving_machine_round_trips_with_its_velocity(tmp_path):
    straight = _moving(30)
    half = _moving(12)
    assert any(half.velocity)
    half.save(tmp_path / "moving.json")
    restored = Machine.restore(tmp_path / "moving.json")
    assert restored.velocity == half.velocity == restored.plant.velocity
    restored.steps(18)
    assert _state(restored) == _state(straight) and restored.velocity == straight.velocity


def test_a_moving_machine_is_refused_by_a_driver_and_one_at_rest_taken(tmp_path):
    _moving(12).save(tmp_path / "moving.json")
    at_rest = _moving(12)
    at_rest.move_to(*at_rest.position)
    at_rest.save(tmp_path / "rest.json")
    driver = VelocityDriver()
    driver.move_to(4, 5, 6)
    with pytest.raises(StateFileError) as info:
        Machine.restore(tmp_path / "moving.json", plant=driver)
    assert str(info.value) == "the machine was saved moving, and MOVE-TO leaves a plant at rest"
    assert driver.sense() == (4, 5, 6)
    restored = Machine.restore(tmp_path / "rest.json", plant=driver)
    assert restored.plant is driver and driver.sense() == at_rest.position
    restored.steps(5)
    at_rest.steps(5)
    assert _state(restored) == _state(at_rest)
