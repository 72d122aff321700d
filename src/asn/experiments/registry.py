"""Every experiment of "Beyond 1982", in one tuple: :data:`EXPERIMENTS`.

Each library module NAME of :mod:`asn.experiments` exports its record,
``EXPERIMENT`` (:class:`asn.experiments.Experiment`); this tuple lists
them in the order `asn report` runs them and `asn experiment` names them.
Adding an experiment is a module with its record, its command module
(:mod:`asn.commands.experiments`) and one line here. Ports no FORTH word.
"""

from __future__ import annotations

from asn.experiments import (
    Experiment,
    actuator,
    arithmetic,
    critic,
    gantry,
    goal,
    layers,
    pole,
    representation,
)

__all__ = ["EXPERIMENTS", "Experiment", "named"]

EXPERIMENTS: tuple[Experiment, ...] = (
    goal.EXPERIMENT,
    representation.EXPERIMENT,
    critic.EXPERIMENT,
    actuator.EXPERIMENT,
    arithmetic.EXPERIMENT,
    layers.EXPERIMENT,
    pole.EXPERIMENT,
    gantry.EXPERIMENT,
)


def named(name: str) -> Experiment | None:
    """The experiment called `name`, or None."""
    return next((e for e in EXPERIMENTS if e.name == name), None)
