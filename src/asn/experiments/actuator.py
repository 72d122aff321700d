"""The four actuator modes on Appendix A's task (report section 2.1).

Not a word of the listing, whose ACT (block 313) is the first mode:
"increment" (dp = STEPSIZE * y). Section 2.1 names the others the authors
meant to try: "variable increments, velocities, or increments in
velocities" (:mod:`asn.core.actuators` defines each exactly). Every mode runs
Appendix A's session from the same RND states: `13 R !`, `10 10 10
MOVE-TO`, INIT, learning with C 100 and STD 200, the distance to the goal
after 1,000 and 2,000 steps, then `0 C ! 0 STD !` and the five frozen runs
of 100 steps from the results table's starts, each ending stopped,
oscillating, in a longer cycle or unsettled (:func:`asn.census.period`, on
positions: with a velocity a repeated position need not be a repeated
state, so "stopped" there means the position no longer changes).

Each mode is compared with the increment (:data:`REFERENCE`) state by
state in each arithmetic: the mean frozen distance's paired difference,
mode less increment, with its moving-block interval along RND's cycle and
n_effective; and each mode's share of frozen runs within 1 with its exact
(Clopper-Pearson) interval at the n_effective states.
"""

from __future__ import annotations

import numpy as np

from asn.census import APPENDIX_A
from asn.core.config import ACTUATORS, Config
from asn.experiments import Experiment
from asn.experiments.common import (
    arithmetic_difference,
    arithmetics,
    curve_summary,
    effect_text,
    figure_table,
    in_arithmetics,
    noise_line,
    session_summary,
    sessions,
    states,
    wrapped,
)
from asn.experiments.controls import greedy_distance
from asn.experiments.measures import paired_difference, paired_sign_test

__all__ = [
    "run",
    "format_table",
    "control",
    "CURVE_EVERY",
    "SESSION",
    "LABELS",
    "ARITHMETIC",
    "REFERENCE",
]

CURVE_EVERY = 50
SESSION = APPENDIX_A
"""Appendix A's session: learning checkpoints 1,000 and 2,000, five frozen runs."""

ARITHMETIC = "both"
"""Both arithmetics by default: the general path runs float in about the
time of fixed point for these modes."""

LABELS = {
    "increment": "increment",
    "variable": "variable (sign)",
    "velocity": "velocity (=inc)",
    "acceleration": "accel (1-step)",
}
"""What each mode is, as run: with STEPSIZE 1 "variable" moves by the
activation S + noise in joint units (`a s 100 */`, truncated toward zero
in fixed point, so under 1.00 it moves nothing), its sign always y's; the
1982 rule updates on y alone, so the step grows with the learned weights
but its size is never credited apart from its sign ("sign"); "velocity"
sets v = y*STEPSIZE, the increment actuator plus six inputs holding the
last move; "acceleration" is a double integrator whose R = POLD - P credits
one step only, so damping is never credited. The rows say so, and the
conclusions are about these modes only."""

REFERENCE = "increment"
"""The mode every other is compared with, state by state: block 313's ACT."""


def run(count=None, *, arithmetic: str = ARITHMETIC, noise: str = "lcg", **job) -> dict:
    """The experiment over `count` states (all 65,536 if None; or a list of
    states) in each arithmetic of `arithmetic`, the float runs drawing `noise`
    (:mod:`asn.cells.noise`); `job` is :func:`asn.experiments.common.sessions`'
    executor, workers, chunk, progress."""
    rnds = states(count)
    modes = [Config(actuator=mode) for mode in ACTUATORS]
    pairs = in_arithmetics(modes, arithmetic, noise)
    results = sessions([c for _, c in pairs], rnds, session=SESSION, curve_every=CURVE_EVERY, **job)
    both = len(arithmetics(arithmetic)) > 1
    rows = [
        {"actuator": LABELS[c.actuator], "mode": c.actuator, "arithmetic": a}
        | session_summary(result, SESSION)
        for (a, c), result in zip(pairs, results, strict=True)
    ]
    names = [f"{row['actuator']}, {row['arithmetic']}" if both else row["actuator"] for row in rows]
    return {
        "experiment": "actuator",
        "states": int(len(rnds)),
        "session": SESSION.as_dict(),
        "arithmetic": arithmetic,
        "noise": noise,
        "rows": rows,
        "differences": _differences(results) if both else {},
        "against_increment": _against_increment(pairs, results),
        "control": control(SESSION),
        "curves": curve_summary(names, results, CURVE_EVERY),
    }


def control(session=SESSION) -> dict:
    """The positive control per mode: the median distance the greedy
    controller that knows the goal ends at from the frozen starts, in the
    frozen runs' steps (:func:`asn.experiments.controls.greedy_distance`)."""
    return {
        mode: float(
            np.median(
                greedy_distance(
                    Config(actuator=mode), session.frozen_starts, (0, 0, 0), session.frozen_steps
                )
            )
        )
        for mode in ACTUATORS
    }


def _differences(results) -> dict:
    """Per mode, fixed point against float (results: the fixed ones, then the float)."""
    n = len(ACTUATORS)
    return {
        mode: arithmetic_difference(results[k], results[n + k]) for k, mode in enumerate(ACTUATORS)
    }


def _against_increment(pairs, results) -> list[dict]:
    """In each arithmetic, each mode against :data:`REFERENCE` on the same
    states, by each state's mean frozen distance (mode - increment): the
    paired block-bootstrap effect (:func:`asn.experiments.measures.paired_difference`)
    and the sign test's p (which counts the states as independent)."""
    by = {(a, c.actuator): r for (a, c), r in zip(pairs, results, strict=True)}
    out = []
    for (a, mode), result in by.items():
        if mode == REFERENCE:
            continue
        mine = np.asarray(result["frozen_distance"]).mean(axis=0)
        theirs = np.asarray(by[(a, REFERENCE)]["frozen_distance"]).mean(axis=0)
        out.append(
            {
                "arithmetic": a,
                "mode": mode,
                "actuator": LABELS[mode],
                **paired_difference(mine, theirs, result.get("rnd")),
                "sign_test_p": paired_sign_test(mine, theirs),
            }
        )
    return out


def format_table(document: dict, wide: bool = False) -> str:
    """The printed table: one line per mode (per arithmetic), 80 columns
    unless `wide`; then where fixed point and float differ."""
    title = (
        f"actuator modes on Appendix A's task, {document['states']:,} RND states\n"
        "(medians; frozen: 5 runs of 100 steps per state; bound: a perfect controller's)"
    )
    table = figure_table(document, title, "mode", "actuator", 16, wide)
    return (
        table
        + within_lines(document["rows"])
        + control_line(document.get("control", {}))
        + against_lines(document.get("against_increment", []))
        + differences_line(document.get("differences", {}))
        + noise_line(document)
    )


def against_lines(against: list[dict]) -> str:
    """Each mode less the increment, state by state, per arithmetic: the
    mean frozen distance's paired difference and its interval."""
    lines = ""
    for a in dict.fromkeys(c["arithmetic"] for c in against):
        told = [f"{c['actuator']} {effect_text(c)}" for c in against if c["arithmetic"] == a]
        lines += wrapped(
            f"{a}, each mode less {REFERENCE} (mean frozen d per state, paired): " + "; ".join(told)
        )
    return lines


def within_lines(rows: list[dict]) -> str:
    """The share of frozen runs within 1 per mode, with its exact interval
    (Clopper-Pearson at the n_effective states), a paragraph per arithmetic."""
    rows = [row for row in rows if "frozen_within_1_interval" in row]
    lines = ""
    for a in dict.fromkeys(row["arithmetic"] for row in rows):
        told = [f"{row['actuator']} {within_text(row)}" for row in rows if row["arithmetic"] == a]
        lines += wrapped(f"d<=1 in {a}, exact 95% interval at n_eff: " + "; ".join(told))
    return lines


def within_text(row: dict) -> str:
    """A session row's share of frozen runs within 1 and its interval."""
    return share_text(row["frozen_within_1"], row["frozen_within_1_interval"])


def share_text(share: float, interval) -> str:
    """A share and its interval in percent, to a tenth under 10%, and a
    share above 0 but under a tenth of a percent as "<0.1%".

    >>> share_text(0.0, [0.0, 0.0021]), share_text(0.15, [0.12, 0.19])
    ('0% [0%, 0.2%]', '15% [12%, 19%]')
    >>> share_text(0.0001, [0.00002, 0.0004])
    '<0.1% [<0.1%, <0.1%]'
    """
    return f"{_percent(share)} [{_percent(interval[0])}, {_percent(interval[1])}]"


def _percent(value: float) -> str:
    if value == 0 or value >= 0.095:
        return f"{value:.0%}"
    return "<0.1%" if value < 0.0005 else f"{value:.1%}"


def control_line(figures: dict) -> str:
    """The control's frozen distance per mode, in one wrapped line."""
    if not figures:
        return ""
    told = ", ".join(f"{mode} {d:.2f}" for mode, d in figures.items())
    return wrapped(f"control (greedy on P, knows the goal), frozen d: {told}")


def differences_line(differences: dict) -> str:
    """Fixed point against float per mode: the paired difference of each
    state's mean frozen distance (fixed - float) with its block-bootstrap
    interval, and which modes differ (the interval excludes 0)."""
    if not differences:
        return ""
    apart = [name for name, d in differences.items() if d["differ"]]
    level = [name for name, d in differences.items() if not d["differ"]]
    told = f"fixed against float, frozen d: differ for {', '.join(apart) or 'none'}"
    told += f"; no difference measured for {', '.join(level)}" if level else ""
    effects = [f"{name} {effect_text(d)}" for name, d in differences.items() if "difference" in d]
    if effects:
        told += "; fixed - float, mean frozen d per state: " + "; ".join(effects)
    return wrapped(told)


COUNT = 16384  # a sample: all 65,536 take well over a minute on two cores

EXPERIMENT = Experiment(
    "actuator",
    "the four actuator modes",
    "the four actuator modes on Appendix A's task",
    run,
    format_table,
    "actuator_figures",
    defaults={"count": COUNT},
    quick={"count": 32},
)
