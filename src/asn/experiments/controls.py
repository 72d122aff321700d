"""Positive controls: reference controllers run on the experiments' starts.

Not a word of the listing. A control says what the task allows under the
same objective: "nothing learns" is only said where the control succeeds.
:func:`greedy_run` is the greedy controller that knows the goal: at every
step, for each joint, it takes the action of {-1, 0, +1} (for the
"variable" actuator, the activation that closes the gap, up to
``max_step``) whose next position lowers the payoff P = sum (p - g)^2 the
most, through the configuration's own actuator (:func:`asn.core.actuators.act_float`,
the float plant: no cell wraps). With the increment actuator it reaches
:func:`asn.experiments.measures.perfect_bound`; with a velocity it is the
greedy policy of the one-step payoff R = POLD - P itself, so where it
succeeds and the ASN does not, the learner, not the objective, falls short
(from the five frozen starts it ends on the goal in 100 steps in every
mode, the double integrator of "acceleration" included).

>>> greedy_run(Config(), [[10, 10, 10]], [0, 0, 0], 4).tolist()
[[6.0, 6.0, 6.0]]
"""

from __future__ import annotations

import numpy as np

from asn.core.actuators import act_float, actuator_of
from asn.core.config import Config

__all__ = ["greedy_run", "greedy_distance"]

CHOICES = (-1.0, 0.0, 1.0)


def greedy_run(config: Config, starts, goal, steps: int, stepsize: int = 1) -> np.ndarray:
    """The greedy controller's positions after `steps` from each start:
    (runs, joints), the arm at rest at each start."""
    p = np.atleast_2d(np.asarray(starts, dtype=np.float64)).T  # joints on axis 0
    g = np.broadcast_to(np.asarray(goal, dtype=np.float64).reshape(-1, 1), p.shape)
    v = np.zeros_like(p)
    for _ in range(steps):
        p, v = _step(config, p, v, g, stepsize)
    return p.T


def _step(config: Config, p, v, g, stepsize: int):
    """One greedy step: per joint, the action whose next position is nearest the goal."""
    if actuator_of(config).by_activation:  # the move is the activation itself
        gap = np.clip(g - p, -config.max_step, config.max_step) / stepsize
        return act_float(config, p, v, np.sign(gap), gap, stepsize)
    tried = [act_float(config, p, v, np.full_like(p, y), None, stepsize) for y in CHOICES]
    errors = np.stack([(moved - g) ** 2 for moved, _ in tried])
    best = errors.argmin(axis=0)  # ties: the first of -1, 0, +1 (0 before +1)
    positions = np.choose(best, [moved for moved, _ in tried])
    velocities = np.choose(best, [speed for _, speed in tried])
    return positions, velocities


def greedy_distance(config: Config, starts, goal, steps: int) -> np.ndarray:
    """The distance to the goal the greedy controller ends at, per start."""
    ends = greedy_run(config, starts, goal, steps)
    error = ends - np.asarray(goal, dtype=np.float64)
    return np.sqrt((error * error).sum(axis=-1))
