"""Ramps against boxes against tiles, at several sizes (report section 4).

Not a word of the listing, whose SENSE (block 313) is the "ramps"
encoder. Section 4 contrasts it with Michie and Chambers' BOXES and Albus'
CMAC (:mod:`asn.core.encoders` defines both) and names "a tradeoff between the
amount of generalization and the complexity of the possible control
surfaces". Measured here: each encoder and size runs Appendix A's session
(learning checkpoints 250, 1,000 and 2,000 steps) from the same RND states.

Fair placement. Where a box's or a tile's edge falls on the goal decides
how precisely a coarse code can stop there (odd box counts put goal 0 in
the middle of a box, even counts an edge), so the sizes are even and odd
and the goal is not one point: each state gets one of :data:`PLACES`
(16) goals drawn at random in -40..40, off any grid (seeded, each state's
goal depending on the state alone), where P stays in a cell from every
frozen start. Learning speed is the distance after 250 and 1,000 steps
(and the whole curve); precision the distance after 2,000 and at the end
of the frozen runs, with its 95% interval over the states and the bound.

Evidence over placements. A claim that one code is more precise than
another is a claim over goals, so beside each row's interval over the
states (the block bootstrap along RND's cycle, with its n_effective) the
d@2000 and the frozen medians have their cluster bootstrap over the 16
goals (:func:`asn.experiments.measures.cluster_interval`), and the order by
precision, both at d@2000 and frozen, calls neighbours apart only where
the paired cluster bootstrap of the difference of their mean distances
excludes 0 (:func:`asn.experiments.measures.cluster_difference`), with how
many of the goals agree and the sign test's p over them.

Fair scale (inputs of different size). Boxes put one input of 1.00 on per
joint, tiles T of 1/T, ramps two between 0 and 1.00: the same C moves the
weights by different amounts. Each encoder runs with C as given (100) and
with C scaled by one rule applied to all: C x S(ramps) / S(encoder), S the
mean sum of x^2 of the encoded inputs over the workspace (every position
-100..100 of a joint, times three joints; :func:`input_energy`), so the
ramps' row is the 1982 C in both.
"""

from __future__ import annotations

import numpy as np

from asn.batch.arrays import encode as encode_array
from asn.cells import N_STATES
from asn.census import APPENDIX_A, Session
from asn.core.config import RANGE, Config
from asn.core.encoders import ENCODER_FORMS
from asn.experiments import Experiment
from asn.experiments.actuator import within_text
from asn.experiments.common import (
    Task,
    arithmetic_difference,
    arithmetics,
    chunks,
    curve_summary,
    figure_table,
    frozen_summary,
    interval_text,
    learning_summary,
    make_batch,
    merge,
    move_goal,
    noise_line,
    run_tasks,
    session_summary,
    states,
    with_noise,
    wrapped,
)
from asn.experiments.measures import cluster_difference, cluster_interval

__all__ = [
    "run",
    "format_table",
    "ENCODINGS",
    "PLACES",
    "SESSION",
    "CURVE_EVERY",
    "ARITHMETIC",
    "goals_of",
    "places_of",
    "input_energy",
    "scaled_c",
    "run_placed",
]

SEED = 1982
PLACES = 16
"""Goals a run spreads its states over."""

GOAL_RANGE = 40

ARITHMETIC = "fixed"
"""Fixed point by default: float64 tiles run at about a third of fixed
point's speed, so both would cost more than twice the time."""

ENCODINGS: tuple[tuple[str, dict[str, int]], ...] = (
    ("ramps", {}),
    ("boxes", {"boxes": 4}),
    ("boxes", {"boxes": 5}),
    ("boxes", {"boxes": 9}),
    ("boxes", {"boxes": 10}),
    ("tiles", {"tilings": 2, "tiles": 5}),
    ("tiles", {"tilings": 4, "tiles": 4}),
    ("tiles", {"tilings": 4, "tiles": 5}),
)
"""(encoder, its sizes): coarse to fine, even and odd, one input on per
joint (boxes) or several overlapping (tiles). The batch engine's time grows
with the inputs (60 inputs run at about a tenth of the 1982 speed), so the
census stops at 60 inputs."""

SESSION = APPENDIX_A.replace(learn_steps=(250, 1000, 2000))
CURVE_EVERY = 50


def label(encoder: str, sizes: dict) -> str:
    """A short name: "ramps", "boxes 5", "tiles 4x5" (the sizes its encoder reads).

    >>> label("tiles", {"tilings": 4, "tiles": 5}), label("boxes", {"boxes": 3})
    ('tiles 4x5', 'boxes 3')
    >>> label("ramps", {})
    'ramps'
    """
    shown = "x".join(str(sizes[name]) for name in ENCODER_FORMS[encoder].reads)
    return f"{encoder} {shown}" if shown else encoder


def goals_of(rnds) -> np.ndarray:
    """Each state's goal, (M, 3): one of :data:`PLACES` points drawn in
    -40..40, which one drawn per state (seeded; the state's alone).

    >>> a = goals_of([5, 7]); b = goals_of([7])
    >>> bool((a[1] == b[0]).all()), bool((abs(a) <= 40).all())
    (True, True)
    """
    rng = np.random.default_rng([SEED, 2])
    places = rng.integers(-GOAL_RANGE, GOAL_RANGE + 1, size=(PLACES, 3))
    return places[places_of(rnds)]


def places_of(rnds) -> np.ndarray:
    """Which of the :data:`PLACES` goals each state runs to, (M,) in 0..15.

    >>> places_of([5, 7]).tolist() == places_of([5, 7, 9])[:2].tolist()
    True
    """
    rng = np.random.default_rng([SEED, 2])
    rng.integers(-GOAL_RANGE, GOAL_RANGE + 1, size=(PLACES, 3))
    which = rng.integers(0, PLACES, size=N_STATES)
    return which[np.asarray(rnds, dtype=np.int64)]


def input_energy(config: Config) -> float:
    """S: the mean sum of x^2 of the encoded inputs (x in units of 1.00),
    over every position -RANGE..RANGE of a joint, for three joints."""
    line = np.arange(-RANGE, RANGE + 1)
    positions = np.stack([line, line, line])
    x = encode_array(config, positions).astype(float) / 100
    return float((x * x).sum(axis=0).mean())


def scaled_c(config: Config, c: int = APPENDIX_A.c) -> int:
    """C x S(ramps) / S(config), rounded: the rule of fair scale."""
    return int(round(c * input_energy(Config()) / input_energy(config)))


def run_placed(rnds, config: Config, session: Session, curve_every: int = 0) -> dict:
    """Appendix A's session for `config`, each state's goal its own
    (:func:`goals_of`), moved there after INIT."""
    rnds = np.asarray(rnds, dtype=np.int64).reshape(-1)
    b = make_batch(rnds, config, start=session.start, c=session.c, std=session.std, r=session.r)
    move_goal(b, goals_of(rnds))
    out: dict = {"rnd": rnds.copy()}
    out.update(learning_summary(b, session, curve_every))
    out.update(frozen_summary(b, session))
    return out


def _cases(arithmetic: str, noise: str = "lcg") -> list[tuple[str, Config, str, int]]:
    """(arithmetic, configuration, scale, C) of every row, the float ones drawing `noise`."""
    cases = []
    for a in arithmetics(arithmetic):
        for encoder, sizes in ENCODINGS:
            config = Config.from_options(encoder=encoder, arithmetic=a, **sizes)
            config = with_noise(config, noise)
            cases.append((a, config, "as given", SESSION.c))
            if encoder != Config().encoder:  # scaled to the 1982 ramps: not the ramps
                cases.append((a, config, "scaled", scaled_c(config)))
    return cases


def run(
    count=None,
    *,
    arithmetic: str = ARITHMETIC,
    noise: str = "lcg",
    chunk=None,
    executor=None,
    workers=None,
    progress=None,
) -> dict:
    """The experiment over `count` states (all 65,536 if None; or a list of
    states), the float runs drawing `noise` (:mod:`asn.cells.noise`)."""
    rnds = states(count)
    cases = _cases(arithmetic, noise)
    pieces = chunks(rnds, chunk)
    tasks = [
        Task(
            run_placed,
            (("config", config), ("session", SESSION.replace(c=c)), ("curve_every", CURVE_EVERY)),
            piece,
            SESSION.steps_per_run(),
        )
        for _, config, _, c in cases
        for piece in pieces
    ]
    results = run_tasks(tasks, executor, workers, progress)
    n = len(pieces)
    merged = [merge(results[k * n : (k + 1) * n]) for k in range(len(cases))]
    goals, places = goals_of(rnds), places_of(rnds)
    rows = [
        {
            "encoder": label(config.encoder, _sizes(config)),
            "scale": scale,
            "c": c,
            "inputs": config.inputs,
            "arithmetic": a,
            **session_summary(result, SESSION, goals),
            "frozen_over_goals": _over_goals(result["frozen_distance"], places),
            "learned_over_goals": _over_goals(_values(result, "learned"), places),
        }
        for (a, config, scale, c), result in zip(cases, merged, strict=True)
    ]
    names = [f"{row['encoder']}, C {row['c']}, {row['arithmetic']}" for row in rows]
    return {
        "experiment": "representation",
        "states": int(len(rnds)),
        "session": SESSION.as_dict(),
        "places": PLACES,
        "goals": np.unique(goals, axis=0).tolist(),
        "arithmetic": arithmetic,
        "noise": noise,
        "rows": rows,
        "order": _order(rows, merged, places, "frozen"),
        "order_learned": _order(rows, merged, places, "learned"),
        "differences": _differences(cases, merged),
        "curves": curve_summary(names, merged, CURVE_EVERY),
    }


def _sizes(config: Config) -> dict:
    return ENCODER_FORMS[config.encoder].sizes(config)


def _over_goals(distances, places) -> dict:
    """A median's cluster bootstrap over the goals: `distances` (..., M),
    the frozen runs' (F, M) or the last checkpoint's (M,), each labelled by
    its state's goal."""
    labels = np.broadcast_to(places, np.shape(distances))
    return cluster_interval(distances, labels, np.median)


def _values(result: dict, which: str) -> np.ndarray:
    """The distances the order ranks by: "frozen" (every frozen run's end,
    (F, M)) or "learned" (at the last learning checkpoint, (M,))."""
    if which == "frozen":
        return np.asarray(result["frozen_distance"])
    return np.asarray(result["distance"])[-1]


def _labels(result: dict, which: str, places) -> np.ndarray:
    """Each of :func:`_values`' distances labelled by its state's goal."""
    return np.broadcast_to(places, _values(result, which).shape)


def _median_of(row: dict, which: str) -> float:
    if which == "frozen":
        return row["frozen_distance"]["median"]
    return row["distance"][str(SESSION.learn_steps[-1])]["median"]


def _order(rows: list[dict], merged: list[dict], places, which: str) -> list[dict]:
    """Per arithmetic and scale, the rows from the most precise (lowest
    median, `which` of "frozen" and "learned") on, each against the next:
    "apart_from_next" where the paired cluster bootstrap over the goals of
    the difference of the medians excludes 0, "lower_in" the goals where
    its median is the lower, of "goals", and the sign test's p over them."""
    out = []
    for key in dict.fromkeys((r["arithmetic"], r["scale"]) for r in rows):
        group = [
            (r, m)
            for r, m in zip(rows, merged, strict=True)
            if (r["arithmetic"], r["scale"]) == key
            or (r["arithmetic"] == key[0] and r["encoder"] == "ramps")
        ]
        group.sort(key=lambda pair: _median_of(pair[0], which))
        for (here, mine), after in zip(group, group[1:] + [None], strict=True):
            told = {"arithmetic": key[0], "scale": key[1], "encoder": here["encoder"]}
            told["median"] = _median_of(here, which)
            if after is None:
                out.append({**told, "apart_from_next": False})
                continue
            found = cluster_difference(
                _values(mine, which),
                _values(after[1], which),
                _labels(mine, which, places),
                np.median,
            )
            out.append(
                {
                    **told,
                    "apart_from_next": found["differ"],
                    "difference": found["difference"],
                    "interval": found["interval"],
                    "lower_in": found["lower_in"],
                    "goals": found["clusters"],
                    "sign_test_p": found["sign_test_p"],
                }
            )
    return out


def _differences(cases, merged) -> dict:
    """Fixed point against float for each row, where both ran."""
    keyed = {
        (label(c.encoder, _sizes(c)), scale): r
        for (a, c, scale, _), r in zip(cases, merged, strict=True)
        if a == "fixed"
    }
    out = {}
    for (a, c, scale, _), r in zip(cases, merged, strict=True):
        name = (label(c.encoder, _sizes(c)), scale)
        if a == "float" and name in keyed:
            out[f"{name[0]} ({name[1]})"] = arithmetic_difference(keyed[name], r)
    return out


def format_table(document: dict, wide: bool = False) -> str:
    """The printed table: one line per encoder, size and C (per
    arithmetic), 80 columns unless `wide`; then the order by precision."""
    title = (
        f"ramps, boxes and tiles on Appendix A's task, {document['states']:,} RND states,\n"
        f"each at one of {document.get('places', PLACES)} goals drawn in -40..40\n"
        "(medians; C as given, and scaled to the inputs' mean sum of x^2)"
    )
    for row in document["rows"]:
        row["name"] = f"{row['encoder']:<10}{row['c']:>4}{row['inputs']:>4}"
    table = figure_table(document, title, "encoder      C  in", "name", 18, wide)
    for row in document["rows"]:
        del row["name"]
    return (
        table
        + _within_lines(document["rows"])
        + _goal_lines(document)
        + _order_lines(document.get("order", []), "frozen")
        + _order_lines(document.get("order_learned", []), "d@" + str(_last(document)))
        + noise_line(document)
    )


def _within_lines(rows: list[dict]) -> str:
    """Each row's share of frozen runs within 1 with its exact interval
    (Clopper-Pearson at the n_effective states), a paragraph per arithmetic."""
    rows = [row for row in rows if "frozen_within_1_interval" in row]
    lines = ""
    for a in dict.fromkeys(row["arithmetic"] for row in rows):
        told = [
            f"{row['encoder']} C {row['c']} {within_text(row)}"
            for row in rows
            if row["arithmetic"] == a
        ]
        lines += wrapped(f"d<=1 in {a}, exact 95% interval at n_eff: " + "; ".join(told))
    return lines


def _last(document: dict) -> int:
    return document["session"]["learn_steps"][-1]


def _goal_lines(document: dict) -> str:
    """The medians' intervals over the goals, d@last and frozen, where the
    rows have them."""
    last = "d@" + str(_last(document))
    return _over_goal_lines(document, "learned_over_goals", last) + _over_goal_lines(
        document, "frozen_over_goals", "frozen d"
    )


def _over_goal_lines(document: dict, key: str, measure: str) -> str:
    """One paragraph per arithmetic: each row's `key` interval over the goals."""
    rows = [row for row in document["rows"] if key in row]
    lines = ""
    for a in dict.fromkeys(row["arithmetic"] for row in rows):
        told = [
            f"{row['encoder']} C {row['c']} " + interval_text(*row[key]["interval"])
            for row in rows
            if row["arithmetic"] == a
        ]
        goals = rows[0][key]["clusters"]
        lines += wrapped(
            f"{measure} in {a}, 95% interval over the {goals} goals (cluster bootstrap): "
            + "; ".join(told)
        )
    return lines


def _order_lines(order: list[dict], measure: str) -> str:
    lines = ""
    for key in dict.fromkeys((o["arithmetic"], o["scale"]) for o in order):
        told = [_ranked(o) for o in order if (o["arithmetic"], o["scale"]) == key]
        text = " ".join(told).rstrip(" <~")
        lines += wrapped(
            f"most precise first by {measure} ({key[0]}, C {key[1]}; < the paired difference "
            f"over the goals excludes 0, ~ not; lower in k/n goals): {text}"
        )
    return lines


def _ranked(o: dict) -> str:
    """One place of the order: the encoder, and its mark against the next."""
    mark = " <" if o["apart_from_next"] else " ~"
    if "lower_in" in o:
        mark += f" ({o['lower_in']}/{o['goals']})"
    return o["encoder"] + mark


COUNT = 1024  # a sample: all 65,536 take well over a minute on two cores

EXPERIMENT = Experiment(
    "representation",
    "ramps, boxes and tiles",
    "ramps against boxes against tiles",
    run,
    format_table,
    "representation_figures",
    defaults={"count": COUNT},
    quick={"count": 16},
)
