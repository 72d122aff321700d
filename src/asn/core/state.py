"""Save and restore a whole machine as JSON: the file format, checked.

Not in the listing: a FORTH system of 1982 kept its state in core and its
blocks on disk. A machine file holds every variable of blocks 300, 303, 313
and 317 (W X S Y YOLD, C STD P POLD R NSTEPS LONGV DEBUG, RND, the
exponents, the arm's position, goal and STEPSIZE) so that a restored machine
continues bit-identically.

A machine of another configuration than 1982's (:class:`asn.core.config.Config`)
also writes "config" (every option by name), "velocity" (the joint
velocities ACT left) and "a" (each cell's S + GAUSS); with a hidden layer
(``hidden=H``) "hidden" holds its w (H rows of NUM-INPUTS), x, s, y, yold
and a, and "w", "x" and "inputs" are the output layer's (H inputs); a file without
"config" is a 1982 machine, so files written before the options existed
load as they did. A machine with another evaluation, traces or the critic
(:mod:`asn.core.evaluation`) also writes "learning": "e" (the traces, cells x
inputs), "v" and "xbar" (the critic's weights and input traces), "queue"
(the delayed R's, oldest first), each empty when unused. With
``arithmetic="float"`` the algorithm's values (W X S Y YOLD a, P POLD R,
the position and velocity, and "learning"'s) are JSON numbers of at most
REAL_MAX in magnitude (NaN and the infinities are refused). With
``noise="independent"`` "stream" holds the noise stream's "key" and
"count" (:mod:`asn.cells.noise`), so a restored machine draws on where it
left off.

A machine on a driver's plant (:mod:`asn.remote`) writes the same file: its
network, variables and RND, and the position, goal and STEPSIZE the plant
reported; the plant's own state stays the plant's.

This module knows the format, not the machine: :meth:`asn.Machine.to_dict`
hands it plain values and :meth:`asn.Machine.from_dict` builds a machine
from the fields it has checked, so nothing here imports :mod:`asn.core.machine`.
Files are written atomically through :mod:`asn.files`, and only after the
text to be written has passed the same checks as a file read back (a save
RESTORE would refuse is refused instead). They are read defensively: only a
regular file (a FIFO or a device is refused without waiting on it), only
JSON, every field checked for type and range, anything else refused with a
one-line :class:`StateFileError`.
"""

from __future__ import annotations

import errno
import json
import os
import stat
from collections.abc import Sequence
from typing import Any

from asn.core.config import CELL_MAX, Config
from asn.files import atomic_write_text

FORMAT = "asn-machine"
VERSION = 1
MAX_BYTES = 1 << 20  # a saved 3x6 machine is well under 1 KiB
MAX_UNITS = 64  # sanity bound on cells and inputs
REAL_MAX = float(2**53)
"""The largest magnitude of a float machine's value: every integer up to it is a float."""

PathLike = str | os.PathLike


class StateFileError(ValueError):
    """A machine file that cannot be read back; the message is one line.

    `reason` is the message without the file's name (for words that name it).
    """

    def __init__(self, message: str, reason: str | None = None):
        super().__init__(message)
        self.reason = message if reason is None else reason


def machine_to_dict(
    *,
    rnd: int,
    variables: dict,
    exponents: dict,
    position: list,
    goal: list,
    stepsize: int,
    w: list,
    x: list,
    s: list,
    y: list,
    yold: list,
    config: dict | None = None,
    velocity: list | None = None,
    a: list | None = None,
    learning: dict | None = None,
    hidden: dict | None = None,
    stream: dict | None = None,
) -> dict:
    """The file's JSON object for a machine's plain values.

    `config` (with `velocity` and `a`) is written only when given: a 1982
    machine's file is the same as before the options existed.
    """
    data: dict[str, Any] = {
        "format": FORMAT,
        "version": VERSION,
        "rnd": rnd,
        "cells": len(w),
        "inputs": len(x),
    }
    data.update(variables)
    data["exponents"] = dict(exponents)
    data.update(position=position, goal=goal, stepsize=stepsize, w=w, x=x, s=s, y=y, yold=yold)
    if config is not None:
        data.update(config=dict(config), velocity=velocity, a=a)
    if learning is not None:
        data["learning"] = {name: learning[name] for name in LEARNING if name in learning}
    if hidden is not None:
        data["hidden"] = dict(hidden)
    if stream is not None:
        data["stream"] = dict(stream)
    return data


def write_state(
    path: PathLike, data: dict, variables: Sequence[str], exponents: Sequence[str]
) -> None:
    """Write `data` to `path` atomically: a crash leaves the old file or the new.

    The text is first read back as RESTORE reads it (:func:`machine_from_dict`
    with `variables` and `exponents`): a machine too large (over MAX_BYTES)
    or with a value a file may not hold is refused, and nothing is written.
    """
    text = json.dumps(data, indent=1)
    if len(text.encode("utf-8")) > MAX_BYTES:
        raise StateFileError(f"cannot save: this machine's file would exceed {MAX_BYTES} bytes")
    try:
        machine_from_dict(json.loads(text), variables, exponents)
    except StateFileError as e:
        raise StateFileError(f"cannot save: {e}") from None
    if _in_device_folder(path):
        folder = os.path.dirname(os.path.realpath(path))
        raise StateFileError(f"cannot save into {folder}: it holds devices, not files")
    atomic_write_text(path, text)


def _in_device_folder(path: PathLike) -> bool:
    """Whether `path` resolves into the devices' folder (/dev, where the null
    device is), on a file system of its own: a machine file is never put there."""
    folder = os.path.dirname(os.path.realpath(path))
    devices = os.path.dirname(os.path.realpath(os.devnull))
    try:
        where, there, root = os.stat(folder), os.stat(devices), os.stat(os.sep)
    except OSError:
        return False
    return where.st_dev == there.st_dev and there.st_dev != root.st_dev


def read_state(path: PathLike) -> Any:
    """The JSON value in `path` (at most MAX_BYTES); StateFileError otherwise."""
    raw = _read_bytes(path)
    try:
        return json.loads(raw.decode("utf-8"))
    except (UnicodeDecodeError, ValueError, RecursionError) as e:
        reason = "not a JSON machine file"
        raise StateFileError(f"cannot read {path}: {reason} ({_first_line(e)})", reason) from None


def _read_bytes(path: PathLike) -> bytes:
    """At most MAX_BYTES + 1 bytes of the regular file `path`, never waiting on a FIFO."""
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK)
    except (OSError, ValueError) as e:
        raise _unreadable(path, getattr(e, "strerror", None) or str(e)) from None
    mode = os.fstat(fd).st_mode
    if not stat.S_ISREG(mode):
        os.close(fd)
        reason = os.strerror(errno.EISDIR) if stat.S_ISDIR(mode) else "not a regular file"
        raise _unreadable(path, reason)
    with os.fdopen(fd, "rb") as f:
        try:
            raw = f.read(MAX_BYTES + 1)
        except OSError as e:
            raise _unreadable(path, e.strerror or str(e)) from None
    if len(raw) > MAX_BYTES:
        raise _unreadable(path, "too large to be a saved machine")
    return raw


def _unreadable(path: PathLike, reason: str) -> StateFileError:
    return StateFileError(f"cannot read {path}: {reason}", reason)


def machine_from_dict(
    data: Any,
    variables: Sequence[str],
    exponents: Sequence[str],
    *,
    joints: int | None = None,
    reals: Sequence[str] = ("p", "pold", "r"),
) -> dict:
    """Every field of a machine file, checked: cells where cells belong.

    `variables` and `exponents` name the scalar fields and the exponents the
    machine has; the sizes follow the file's configuration (1982's when it
    has none: one cell per joint, two inputs per joint). `joints`, when
    given, must be that configuration's joint count. `reals` are the
    variables that are floats in the float variant. The checked
    configuration is fields["config"].
    """
    _check(isinstance(data, dict), "the file does not hold a JSON object")
    _check(data.get("format") == FORMAT, "not an asn machine file")
    version = data.get("version")
    _check(type(version) is int and version == VERSION, f"unsupported version {version!r}")
    config = _config(data)
    joints = config.joints if joints is None else joints
    _check(config.joints == joints, f"the machine has {joints} joints, not {config.joints}")
    cells = _int(data, "cells", 1, MAX_UNITS)
    inputs = _int(data, "inputs", 1, CELL_MAX if "config" in data else MAX_UNITS)
    _check(
        (cells, inputs) == (config.cells, config.output_inputs),
        f"the simulated arm's network has {config.cells} cells and {config.output_inputs} inputs",
    )
    real = config.arithmetic == "float"
    value = _real if real else _cell
    values = _reals if real else _cells
    fields: dict[str, Any] = {"rnd": _int(data, "rnd", 0, 0xFFFF), "config": config}
    fields.update(
        {name: (value if name in reals else _cell)(data, name) for name in (*variables, "stepsize")}
    )
    exps = data.get("exponents")
    _check(
        isinstance(exps, dict) and set(exps) == set(exponents),
        "field 'exponents' must name " + ", ".join(exponents),
    )
    fields["exponents"] = {name: _cell(exps, name) for name in exponents}
    fields["position"] = values(data, "position", joints)
    fields["goal"] = _cells(data, "goal", joints)
    w = data.get("w")
    _check(isinstance(w, list) and len(w) == cells, f"field 'w' must hold {cells} rows")
    fields["w"] = [values({"w": row}, "w", inputs) for row in w]
    fields["x"] = values(data, "x", inputs)
    for name in ("s", "y", "yold"):
        fields[name] = values(data, name, cells)
    zero = [0.0 if real else 0] * joints
    has = "config" in data
    fields["velocity"] = values(data, "velocity", joints) if has else zero
    fields["a"] = values(data, "a", cells) if has else zero[:cells]
    if config.learns_otherwise:
        fields["learning"] = _learning(data, config, values)
    else:
        _check("learning" not in data, "field 'learning' belongs to another configuration")
    fields["hidden"] = _hidden(data, config, values)
    fields["stream"] = _stream(data, config)
    return fields


def _stream(data: dict, config: Config) -> dict | None:
    """The noise stream's key and count ("stream"), checked; None with the listing's RND."""
    if config.noise == "lcg":
        _check("stream" not in data, "field 'stream' needs noise='independent'")
        return None
    stream: Any = data.get("stream")
    _check(isinstance(stream, dict), "field 'stream' must hold the noise stream's key and count")
    _check(set(stream) == {"key", "count"}, "field 'stream' must name key, count")
    return {"key": _int(stream, "key", 0, 2**64 - 1), "count": _int(stream, "count", 0, 2**63 - 1)}


def _hidden(data: dict, config: Config, values) -> dict | None:
    """The hidden layer's fields ("hidden": w x s y yold a), checked; None without one."""
    if not config.hidden:
        _check("hidden" not in data, "field 'hidden' needs a configuration with hidden=1..32")
        return None
    layer: Any = data.get("hidden")
    _check(isinstance(layer, dict), "field 'hidden' must hold the hidden layer")
    count, inputs = config.hidden, config.inputs
    w = layer.get("w")
    _check(isinstance(w, list) and len(w) == count, f"field 'w' must hold {count} rows")
    fields = {"w": [values({"w": row}, "w", inputs) for row in w], "x": values(layer, "x", inputs)}
    for name in ("s", "y", "yold", "a"):
        fields[name] = values(layer, name, count)
    return fields


LEARNING = ("e", "v", "xbar", "queue", "he")
"""The "learning" fields; "he" (the hidden layer's traces) only with a hidden layer and traces."""


def _learning(data: dict, config: Config, values) -> dict:
    """The "learning" fields: the sizes the configuration's options give."""
    learning: Any = data.get("learning")
    names = LEARNING if config.hidden and config.trace else LEARNING[:-1]
    _check(
        isinstance(learning, dict) and set(learning) == set(names),
        "field 'learning' must name " + ", ".join(names),
    )
    inputs = config.critic_inputs  # the critic's v and xbar
    delay = config.delay if config.evaluation == "delayed" else 0
    fields = {
        "e": _trace_rows(learning, "e", config.cells, config.output_inputs, config, values),
        "v": values(learning, "v", inputs),
        "xbar": values(learning, "xbar", inputs),
        "queue": values(learning, "queue", delay),
    }
    if "he" in names:
        fields["he"] = _trace_rows(learning, "he", config.hidden, config.inputs, config, values)
    return fields


def _trace_rows(learning: dict, name: str, rows: int, columns: int, config: Config, values):
    """A layer's traces: `rows` rows of `columns` values (no rows without traces)."""
    rows = rows if config.trace else 0
    e = learning[name]
    _check(isinstance(e, list) and len(e) == rows, f"field '{name}' must hold {rows} rows")
    return [values({name: row}, name, columns) for row in e]


def _config(data: dict) -> Config:
    """The file's configuration: 1982's when it names none."""
    if "config" not in data:
        return Config()
    try:
        return Config.from_dict(data["config"])
    except (ValueError, TypeError) as e:
        raise StateFileError(f"field 'config': {_first_line(e)}") from None


def _check(ok: bool, message: str) -> None:
    if not ok:
        raise StateFileError(message)


def _int(data: dict, name: str, low: int, high: int) -> int:
    value: Any = data.get(name)
    _check(
        type(value) is int and low <= value <= high,
        f"field {name!r} must be an integer in {low}..{high}",
    )
    return value


def _cell(data: dict, name: str) -> int:
    return _int(data, name, -0x8000, 0x7FFF)


def _cells(data: dict, name: str, length: int) -> list[int]:
    values: Any = data.get(name)
    _check(
        isinstance(values, list) and len(values) == length,
        f"field {name!r} must be a list of {length} integers",
    )
    return [_cell({name: v}, name) for v in values]


def _real(data: dict, name: str) -> float:
    """A float machine's number: finite and at most REAL_MAX (NaN compares false)."""
    value: Any = data.get(name)
    _check(
        type(value) in (int, float) and abs(value) <= REAL_MAX,
        f"field {name!r} must be a finite number, at most 2**53 in magnitude",
    )
    return float(value)


def _reals(data: dict, name: str, length: int) -> list[float]:
    values: Any = data.get(name)
    _check(
        isinstance(values, list) and len(values) == length,
        f"field {name!r} must be a list of {length} numbers",
    )
    return [_real({name: v}, name) for v in values]


def _first_line(e: Exception) -> str:
    return str(e).splitlines()[0] if str(e) else type(e).__name__
