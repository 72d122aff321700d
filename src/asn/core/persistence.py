"""SAVE and RESTORE of a whole machine, and a machine reconfigured.

Ports nothing of the listing (its state lived in the FORTH dictionary):
:class:`asn.core.machine.Machine`'s variables (block 300), exponents,
network, plant position, goal and STEPSIZE as JSON values, written and
read by :mod:`asn.core.state`, which checks the fields and does the file.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, TextIO

from asn.cells import cell
from asn.cells.noise import Stream
from asn.core import layers
from asn.core.config import Config
from asn.core.network import Exponents
from asn.core.plant import CartesianManipulator, Plant
from asn.core.state import (
    StateFileError,
    machine_from_dict,
    machine_to_dict,
    read_state,
    write_state,
)

if TYPE_CHECKING:
    from asn.core.machine import Machine

VARIABLES = ("c", "std", "p", "pold", "r", "nsteps", "longv", "debug")
"""Block 300's variables, as the machine's attribute names (POLD is pold)."""


def to_dict(m: Machine) -> dict:
    """Every variable of the machine, as plain JSON values.

    On a driver's plant: the network, the variables and RND, and the
    position (one SENSE), goal and STEPSIZE the plant reports.
    """
    net, e = m.network, m.exps
    variables = {name: getattr(m, name) for name in VARIABLES}
    general = m.config != Config()  # a 1982 file stays as it was
    return machine_to_dict(
        rnd=m.rnd,
        variables=variables,
        exponents=vars(e).copy(),
        position=list(m.position),
        goal=list(m.goal),
        stepsize=m.stepsize,
        w=[list(row) for row in net.w],
        x=list(net.x),
        s=list(net.s),
        y=list(net.y),
        yold=list(net.yold),
        config=m.config.to_dict() if general else None,
        velocity=list(m.velocity),
        a=list(net.a),
        learning=m.learning.to_dict() if m.learning is not None else None,
        hidden=None if m.hidden is None else layers.layer_state(m.hidden),
        stream=_stream(m.random),
    )


def _stream(random) -> dict | None:
    """A noise stream's key and count (asn.cells.noise), or None: the listing's RND."""
    if not isinstance(random, Stream):
        return None
    return {"key": random.key, "count": random.count}


def from_dict(
    cls: type[Machine], data: dict, *, out: TextIO | None = None, plant: Plant | None = None
) -> Machine:
    """A machine from :meth:`to_dict`'s form; StateFileError if malformed.

    The file's configuration (1982's when it names none) is the machine's.
    Its plant is a new simulated arm, or `plant` (a driver's) placed at the
    file's position by MOVE-TO, with the file's goal and STEPSIZE; a plant
    that cannot take the file (other joints, another actuator, a position
    that is not whole joint units) is a StateFileError before it is moved.
    """
    fields = machine_from_dict(data, VARIABLES, Exponents().names())
    try:
        m = cls(fields["rnd"], out=out, plant=plant, **fields["config"].to_dict())
    except ValueError as e:
        raise StateFileError(f"the plant cannot take this machine: {e}") from None
    if plant is not None:
        _check_placeable(fields)
    for name in VARIABLES:
        setattr(m, name, fields[name])
    for name, value in fields["exponents"].items():
        setattr(m.exps, name, value)
    m.plant.move_to(*fields["position"])
    m.plant.set_goal(*fields["goal"])
    m.last_position = tuple(fields["position"])
    m.stepsize = fields["stepsize"]
    m.velocity = tuple(fields["velocity"])
    if isinstance(m.plant, CartesianManipulator):  # a new machine's own arm
        m.plant.velocity = m.velocity
    net = m.network
    net.w = fields["w"]
    net.x, net.s, net.y, net.yold, net.a = (fields[k] for k in ("x", "s", "y", "yold", "a"))
    if m.learning is not None:
        m.learning.load(fields["learning"])
    if m.hidden is not None:
        layers.set_layer_state(m.hidden, fields["hidden"])
    if fields["stream"] is not None:
        m.random.key, m.random.count = fields["stream"]["key"], fields["stream"]["count"]
    return m


def reconfigured(old: Machine, **options) -> Machine:
    """A new machine of this configuration with `options` changed.

    The network is new and zero (ZERO-NET: its shape may differ, and
    weights learned under other inputs or actions mean nothing there);
    NSTEPS is 0 and the velocity at rest. Kept: RND, C, STD, STEPSIZE,
    P, POLD, R, LONGV, DEBUG, the exponents, the output stream, and the
    position and goal joint by joint (a new joint at 0; a driver's plant
    is kept and must have the joints). ValueError, and nothing built,
    for an impossible configuration.
    """
    config = old.config.replace(**options)
    plant = old.driver
    m = type(old)(old.rnd, out=old.out, plant=plant, c=old.c, std=old.std, **config.to_dict())
    for name in ("p", "pold", "r", "longv", "debug"):
        setattr(m, name, getattr(old, name))
    for name, value in vars(old.exps).items():
        setattr(m.exps, name, value)
    m.stepsize = old.stepsize
    if plant is None:
        m.plant.set_goal(*_resized(old.goal, config.joints))
        m.plant.move_to(*_resized(old.last_position, config.joints))
        m.last_position = m._placed(m._reading())
    return m


def save(m: Machine, path) -> None:
    """Write the whole machine to a JSON file, atomically.

    A machine whose file RESTORE would refuse is a StateFileError, and
    nothing is written.
    """
    write_state(path, to_dict(m), VARIABLES, Exponents().names())


def restore(
    cls: type[Machine], path, *, out: TextIO | None = None, plant: Plant | None = None
) -> Machine:
    """A machine read from a file written by :meth:`save` (on `plant`, if given)."""
    return from_dict(cls, read_state(path), out=out, plant=plant)


def _check_placeable(fields: dict) -> None:
    """A driver's plant is placed by MOVE-TO: whole joint units, and at rest."""
    if any(float(v) != int(v) for v in fields["position"]):
        raise StateFileError("a driver's plant takes whole joint positions, not a float arm's")
    if any(fields["velocity"]):
        raise StateFileError("the machine was saved moving, and MOVE-TO leaves a plant at rest")


def _resized(joints: Sequence, count: int) -> tuple[int, ...]:
    """The first `count` joints (as cells), new ones at 0."""
    cells = [cell(round(v)) for v in joints[:count]]
    return tuple(cells + [0] * (count - len(cells)))
