"""The general lanes' step compiled: the extension asn.batch._general.

Ports STEPS' loop body (block 317) of :mod:`asn.batch.general`'s fixed and
float lanes for the configurations :func:`covers` accepts: SENSE (block
313) by the ramps, boxes, tiles or (fixed) the box table, with goal inputs
and the velocity's ramps; CALC-ACT and CELLNC (block 305) with GAUSS (block
303), of the hidden layer too (:mod:`asn.core.layers`); ACT in the four
actuator modes, the obstacle and EVAL (block 313); REINF with the evaluation
every step, every K or at the goal and either critic (BSA83's ACE, the
payoff critic on X or its own coding), UPDATE-WS (block 306) or its traces
(:mod:`asn.batch.evaluation`); TRACES (block 308) and what STEPS records,
k steps of a chunk of machines in one call. ``_general.c`` beside this file
is the numpy lanes' arithmetic, cell for cell in fixed point and operation
for operation in float64 (the tests hold the two equal on every array and
recording); the numpy lanes stay the reference, and run every other
configuration (the delayed R, independent noise streams, the box table in
float).

Built as :mod:`asn.cells.compiled`'s step is (``setup.py``, optional, -O3,
never for the build machine's CPU), with its loop for several instruction
sets, the widest this CPU has picked at run time. The same environment
variables steer it: ``ASN_ENGINE=numpy`` (the numpy lanes) and ``ASN_ISA``
(``baseline``, ``avx2`` or ``avx512``). :func:`engine` names what steps a
general chunk it covers: ``"c/<isa>"`` or ``"numpy"``
(:func:`asn.batch.general_engine`).
"""

from __future__ import annotations

import importlib
import os
from types import ModuleType

import numpy as np

from asn.cells import compiled as cells_compiled
from asn.core.config import MAX_JOINTS, Config

__all__ = ["available", "covers", "engine", "isa", "load", "step"]

_MODULE: ModuleType | None = None
_TRIED = False
_DEFAULT = Config().to_dict()
_FREE = frozenset(
    ("joints", "goal_inputs", "actuator", "max_step", "speed_limit", "arithmetic")
    + ("evaluation", "eval_every", "goal_radius", "step_cost", "encoder")
    + ("boxes", "tilings", "tiles", "delay", "beta", "gamma", "critic_trace")
    + ("hidden", "obstacle", "critic", "critic_kind", "critic_encoder", "trace")
)
"""The options the compiled step reads (or that no covered configuration reads)."""
_ACTUATORS = {"increment": 0, "variable": 1, "velocity": 2, "acceleration": 3}
_EVALUATIONS = {"every-step": 0, "every": 1, "goal": 2}
_ENCODERS = {"ramps": 0, "boxes": 1, "tiles": 1, "box-table": 2}
_FLOAT_ENCODERS = frozenset(("ramps", "boxes", "tiles"))
"""The encoders of the float step (the box table's float form is numpy's)."""
_CODINGS = {"inputs": -1, "boxes": 1, "tiles": 1, "quadratic": 3}
"""The payoff critic's codings: the ASN's X, or its own of the positions."""
_CRITICS = {"ace": 1, "payoff": 2}
_ARRAYS = ("pos", "vel", "w", "x", "s", "y", "p", "pold", "r", "goal", "c", "std", "stepsize")
_LEARNED = ("hw", "hx", "hs", "hy", "critic_v", "critic_xbar", "trace_e", "trace_he")
_RECORDED = ("position", "payoff", "reinforcement", "distance2")


def covers(config: Config) -> bool:
    """Whether the compiled step runs `config` (else the numpy lane does): the ramps,
    boxes, tiles or (fixed) the box table, with or without goal inputs, any actuator,
    any number of joints, fixed or float, evaluated every step, every K or at the goal,
    with or without the hidden layer, the obstacle, the traces and either critic (BSA83's
    ACE, or the payoff critic on X or its own coding); every other option at its 1982
    value (no delay, no independent noise)."""
    chosen = config.to_dict()
    encoders = _FLOAT_ENCODERS if config.arithmetic == "float" else _ENCODERS
    return (
        config.evaluation in _EVALUATIONS
        and config.encoder in encoders
        and all(value == _DEFAULT.get(name) for name, value in chosen.items() if name not in _FREE)
    )


def load() -> ModuleType | None:
    """The compiled step (``run``, ``isas``), or None where the build had no compiler
    or ``ASN_ENGINE=numpy`` is set."""
    global _MODULE, _TRIED
    if os.environ.get("ASN_ENGINE", "").strip().lower() == "numpy":
        return None
    if not _TRIED:
        _TRIED = True
        try:
            _MODULE = importlib.import_module("asn.batch._general")
        except ImportError:
            _MODULE = None
    return _MODULE


def available() -> list[str]:
    """The instruction sets built that this CPU has, narrowest first ([] without the build)."""
    module = load()
    return [] if module is None else list(module.isas())


def isa() -> str | None:
    """``ASN_ISA`` if set, else the widest instruction set; None where numpy runs."""
    return cells_compiled.chosen_isa(available())


def engine() -> str:
    """What steps a covered general chunk: ``"c/<isa>"`` or ``"numpy"``."""
    name = isa()
    return "numpy" if name is None else "c/" + name


def _shapes(config: Config, k: int) -> dict[str, tuple[int, ...]]:
    joints, inputs, hidden = config.joints, config.inputs, config.hidden
    outputs = config.output_inputs
    rows = {"w": (joints, outputs, k), "x": (outputs, k), "hw": (hidden, inputs, k)}
    rows.update({name: (joints, k) for name in ("pos", "vel", "s", "y", "goal")})
    rows.update({name: (hidden, k) for name in ("hs", "hy")})
    rows.update({name: (config.critic_inputs, k) for name in ("critic_v", "critic_xbar")})
    rows["hx"] = (inputs, k)
    rows["trace_e"] = (joints, outputs, k)
    rows["trace_he"] = (hidden, inputs, k)
    return rows


def _lane_addresses(lane, k: int) -> list[int]:
    """The lane's arrays' addresses in the C's order; Y is the signs in fixed point;
    the hidden layer's and the critic's 0 where the configuration has none."""
    config = lane.config
    shapes = _shapes(config, k)
    kind = np.float64 if lane.float else np.int16
    found = []
    for name in _ARRAYS:
        array = lane.sgn if name == "y" and not lane.float else getattr(lane, name)
        cells = name in ("goal", "c", "std", "stepsize")
        found.append(
            cells_compiled.address(array, np.int16 if cells else kind, shapes.get(name, (k,)))
        )
    found.append(cells_compiled.address(lane.rnd, np.int64, (k,)))
    used = _used(config)
    for name in _LEARNED:
        found.append(
            cells_compiled.address(getattr(lane, name), kind, shapes[name]) if used[name] else 0
        )
    return found


def _used(config: Config) -> dict[str, bool]:
    """Which of the hidden layer's, the critic's and the traces' arrays `config` has."""
    hidden, traced = bool(config.hidden), bool(config.trace)
    used = {name: hidden for name in ("hw", "hx", "hs", "hy")}
    used.update(critic_v=config.critic, critic_xbar=config.critic)
    used.update(trace_e=traced, trace_he=traced and hidden)
    return used


_SIZES = {
    "boxes": lambda config: (1, config.boxes),
    "tiles": lambda config: (config.tilings, config.tiles),
}
"""A coarse code's tilings and tiles per tiling (boxes are one tiling)."""


def _options(config: Config) -> tuple[int, ...]:
    """The encoder's, the hidden layer's, the obstacle's and the critic's parameters."""
    tilings, tiles = _SIZES.get(config.encoder, lambda c: (1, 1))(config)
    coding_tilings, coding_tiles = _SIZES.get(config.critic_encoder, lambda c: (1, 1))(config)
    box = [bound for pair in config.obstacle or () for bound in pair]
    critic = _CRITICS[config.critic_kind] if config.critic else 0
    return (
        *(_ENCODERS[config.encoder], config.position_inputs, tilings, tiles, config.hidden),
        *(int(config.obstacle is not None), critic, config.beta, config.gamma),
        *(config.critic_trace, _CODINGS[config.critic_encoder], coding_tilings, coding_tiles),
        *(config.critic_inputs, config.trace),
        *box,
        *[0] * (2 * MAX_JOINTS - len(box)),
    )


def _records(out: dict | None, every: int, n: int, lo: int, k: int, lane) -> tuple[int, list[int]]:
    """The batch's size and the recording's four addresses (0 where not recorded)."""
    if not every or not out:
        return 0, [0, 0, 0, 0]
    total = next(iter(out.values())).shape[1]
    if not 0 <= lo <= lo + k <= total:
        raise ValueError(f"machines {lo}..{lo + k} are not in a recording of {total}")
    rows, joints = n // every, lane.config.joints
    kind = np.float64 if lane.float else np.int16
    addresses = []
    for name in _RECORDED:
        if name not in out:
            addresses.append(0)
            continue
        shape = (rows, total, joints) if name == "position" else (rows, total)
        addresses.append(
            cells_compiled.address(out[name], np.float64 if name == "distance2" else kind, shape)
        )
    return total, addresses


def step(lane, n: int, every: int = 0, out: dict | None = None, lo: int = 0) -> None:
    """n passes of STEPS' body over a covered general lane's k machines, in place.

    `lane` is a :class:`asn.batch.general.FixedLane` or ``FloatLane`` (its
    arrays machines last, contiguous; ``start`` the batch's NSTEPS before the
    call). Records every `every` steps into ``out`` at machines lo..lo+k.
    Raises RuntimeError where the extension is not there (see :func:`load`).
    """
    module, name = load(), isa()
    if module is None or name is None:
        raise RuntimeError("the compiled general step is not built here (or ASN_ENGINE=numpy)")
    config: Config = lane.config
    if not covers(config):
        raise ValueError("the compiled general step does not cover this configuration")
    k = lane.rnd.shape[0]
    addresses = _lane_addresses(lane, k)
    total, recorded = _records(out, every, n, lo, k, lane)
    params = (
        *(config.joints, config.inputs, k, n, every, lo, total, lane.start),
        *(_ACTUATORS[config.actuator], config.max_step, config.speed_limit),
        *(int(config.goal_inputs), _EVALUATIONS[config.evaluation], config.eval_every),
        *(config.goal_radius, config.step_cost),
        *_options(config),
    )
    module.run(name, lane.float, params, [*addresses, *recorded])
