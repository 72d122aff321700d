"""Infrequent evaluation, with and without a critic (report section 4).

Not a word of the listing, whose REINF (block 306) reads the payoff after
every step. Section 4: "an additional element that learns to predict an
evaluation for each state. Thus, for steps in which no external evaluation
is available, this internal 'critic' provides the needed information".

Every condition runs Appendix A's session from the same RND states (`13 R
!`, `10 10 10 MOVE-TO`, INIT, learning with C 100 and STD 200, the distance
to the goal after 1,000 and 2,000 steps, then `0 C ! 0 STD !` and the five
frozen runs of 100 steps from the results table's starts), under one of
:data:`CONDITIONS`, in the listing's 16-bit cells and in float64:

- the positive control: the 1982 program, the payoff read after every step
  (the information a critic is to replace);
- the payoff read every :data:`EVERY` steps (R = the change since the last
  reading there, 0 between), alone and with eligibility traces of decay
  :data:`TRACE` hundredths (BSA83's delta 0.9);
- BSA83's ACE (``critic_kind="ace"``: R_hat = r + gamma p(t) - p(t-1), p =
  v.x on the ASN's ramps; beta 0.5, gamma 0.95, lambda 0.8) on the 1982 R
  and on the every-10 R, labelled "ACE (BSA83)";
- section 4's critic (``critic_kind="payoff"``): it learns to predict P
  at each reading (v += beta (P - v.x) x / |x|^2, beta 0.5, so a reading
  moves the prediction of its state halfway) and its prediction stands in
  for P between readings (R = POLD - P_hat, POLD = P_hat), read from the
  ramps (which cannot hold a value whose minimum is at the goal), from
  :data:`BOXES` boxes per joint or from tiles 4x5 (both able to hold P,
  a sum of one-joint squares, to within a box), and from the quadratic
  coding (u^2/10, u and 1.00 per joint, :mod:`asn.core.encoders`), in which
  P is linear: the critic's own positive control, the one critic whose
  inputs can hold what it is to predict;
- the payoff only at the goal (within :data:`RADIUS`; -100 outside the
  workspace), alone and with the ACE and traces.

:mod:`asn.core.evaluation` defines each exactly. In the frozen runs C is
0, so the weights stay; the critics' own weights still move (beta is not
C), which changes no action. The perfect controller's bound
(:func:`asn.experiments.measures.perfect_bound`) is 0 at every checkpoint
and frozen run: each start is within reach of the goal. No parameter was
tuned: BSA83's values, K = 10, the radius 5, 20 boxes and tiles 4x5 were
set before any run; the quadratic coding's scale (u^2/10, the finest at
which its cells hold over the workspace) was set by its cells, before it ran.

The resolution sweep (``sweep=True``, `asn experiment critic --sweep`): the
payoff critic on :data:`SWEEP` = 20, 50, 100 and 200 boxes per joint,
declared before it ran, in the arithmetics asked, each row with its
interval and its paired difference from "every 10". It is off by default
(at 1,024 states its float rows cost about as much as the rest together):
"boxes 20" is a row of the table either way.
"""

from __future__ import annotations

import numpy as np

from asn.census import APPENDIX_A
from asn.core.config import ARITHMETICS, Config
from asn.experiments import Experiment
from asn.experiments.common import (
    curve_summary,
    effective_text,
    figure_table,
    interval,
    noise_line,
    session_summary,
    sessions,
    states,
    with_noise,
)
from asn.experiments.measures import paired_difference, paired_sign_test, perfect_bound

__all__ = [
    "run",
    "format_table",
    "CONDITIONS",
    "CONTROL",
    "BASELINE",
    "CURVE_EVERY",
    "EVERY",
    "RADIUS",
    "TRACE",
    "BOXES",
    "SWEEP",
    "SWEEP_CONDITIONS",
]

CURVE_EVERY = 50
EVERY = 10
RADIUS = 5
TRACE = 90
BOXES = 20
SWEEP = (20, 50, 100, 200)
"""The resolution sweep's boxes per joint, declared before it ran."""
SESSION = APPENDIX_A

_EVERY = Config(evaluation="every", eval_every=EVERY)
_PAYOFF = _EVERY.replace(critic=True, critic_kind="payoff")
_GOAL = Config(evaluation="goal", goal_radius=RADIUS)

CONDITIONS = {
    "1982, every step (control)": Config(),
    "1982 + ACE (BSA83)": Config(critic=True),
    f"every {EVERY}": _EVERY,
    f"every {EVERY} + traces": _EVERY.replace(trace=TRACE),
    f"every {EVERY} + ACE (BSA83)": _EVERY.replace(critic=True),
    f"every {EVERY} + ACE + traces": _EVERY.replace(critic=True, trace=TRACE),
    f"every {EVERY} + payoff, ramps": _PAYOFF,
    f"every {EVERY} + payoff, boxes {BOXES}": _PAYOFF.replace(critic_encoder="boxes", boxes=BOXES),
    f"every {EVERY} + payoff, tiles": _PAYOFF.replace(critic_encoder="tiles"),
    f"every {EVERY} + payoff, tiles, tr": _PAYOFF.replace(critic_encoder="tiles", trace=TRACE),
    f"every {EVERY} + payoff, quadratic": _PAYOFF.replace(critic_encoder="quadratic"),
    "goal only": _GOAL,
    "goal + ACE + traces": _GOAL.replace(critic=True, trace=TRACE),
}
"""Each condition's name and configuration (fixed; the float rows replace
the arithmetic). "tiles" are 4 tilings of 5 tiles; "tr" the traces."""

SWEEP_CONDITIONS = {
    f"every {EVERY} + payoff, boxes {k}": _PAYOFF.replace(critic_encoder="boxes", boxes=k)
    for k in SWEEP
}
"""The resolution sweep's conditions (its first is the table's "boxes 20")."""

CONTROL = "1982, every step (control)"
BASELINE = f"every {EVERY}"
"""The row every other is tested against (paired, over the same states); each
row's mean d@2000 less the control's, paired, is its JSON's ``vs_control``."""


def arithmetics(arithmetic: str) -> tuple[str, ...]:
    """The arithmetics of `--arithmetic`: fixed, float or both.

    >>> arithmetics("both")
    ('fixed', 'float')
    """
    if arithmetic == "both":
        return ARITHMETICS
    if arithmetic not in ARITHMETICS:
        raise ValueError(f"arithmetic must be 'fixed', 'float' or 'both', not {arithmetic!r}")
    return (arithmetic,)


def run(
    count: int | None = None,
    *,
    arithmetic: str = "both",
    sweep: bool = False,
    noise: str = "lcg",
    **job,
) -> dict:
    """The experiment over `count` states (all 65,536 if None) in each
    arithmetic, with the resolution sweep if `sweep`, the float runs drawing
    `noise` (:mod:`asn.cells.noise`); `job` is
    :func:`asn.experiments.common.sessions`' executor, workers, chunk, progress."""
    rnds = states(count)
    kinds = arithmetics(arithmetic)
    names = [(name, kind) for kind in kinds for name in CONDITIONS]
    swept = [(name, kind) for kind in kinds for name in SWEEP_CONDITIONS] if sweep else []
    extra = [pair for pair in swept if pair[0] not in CONDITIONS]
    every = {**CONDITIONS, **SWEEP_CONDITIONS}
    chosen = names + extra
    configs = [with_noise(every[name].replace(arithmetic=kind), noise) for name, kind in chosen]
    results = sessions(configs, rnds, session=SESSION, curve_every=CURVE_EVERY, **job)
    by_name = dict(zip(names + extra, results, strict=True))
    rows = [_row(name, kind, by_name) for name, kind in names]
    document = {
        "experiment": "critic",
        "states": int(len(rnds)),
        "arithmetic": list(kinds),
        "noise": noise,
        "session": SESSION.as_dict(),
        "every": EVERY,
        "goal_radius": RADIUS,
        "trace": TRACE,
        "boxes": BOXES,
        "control": CONTROL,
        "baseline": BASELINE,
        "bound": bound(),
        "rows": rows,
        "curves": curve_summary(
            [f"{n}, {k}" for n, k in names], results[: len(names)], CURVE_EVERY
        ),
    }
    if sweep:
        rows = [_row(name, kind, by_name) for name, kind in swept]
        document["sweep"] = {"boxes": list(SWEEP), "rows": rows}
    return document


def bound() -> dict:
    """The perfect controller's distance: after the learning steps from the
    session's start, and at the end of each frozen run (the median)."""
    start = [SESSION.start]
    learned = {str(n): float(perfect_bound(start, [(0, 0, 0)], n)[0]) for n in SESSION.learn_steps}
    frozen = perfect_bound(SESSION.frozen_starts, [(0, 0, 0)], SESSION.frozen_steps)
    return {"distance": learned, "frozen_distance": float(np.median(frozen))}


def _row(name: str, kind: str, by_name: dict) -> dict:
    """One condition's session figures, intervals and paired tests: against
    the baseline (printed) and against the control (``vs_control``, the JSON's)."""
    result = by_name[(name, kind)]
    row = {"condition": name, "arithmetic": kind, **session_summary(result, SESSION)}
    if result is None:
        return row
    last = result["distance"][-1]
    frozen = result["frozen_distance"]
    rnds = result.get("rnd")
    row["interval"] = {
        "distance": interval(last, rnds=rnds),
        "frozen_distance": interval(frozen, rnds=rnds),
    }
    baseline = by_name[(BASELINE, kind)]
    if name != BASELINE and baseline is not None:
        row["vs_baseline"] = paired_difference(last, baseline["distance"][-1], rnds)
        row["p_vs_baseline"] = paired_sign_test(last, baseline["distance"][-1])
    control = by_name[(CONTROL, kind)]
    if name != CONTROL and control is not None:
        row["vs_control"] = paired_difference(last, control["distance"][-1], rnds)
    return row


def format_table(document: dict, wide: bool = False) -> str:
    """The printed table: per arithmetic, one line per condition, in 80
    columns (`wide`: the session figures of every checkpoint first)."""
    title = (
        f"infrequent evaluation and the critic on Appendix A's task, "
        f"{document['states']:,} RND states"
    )
    parts = []
    for kind in document["arithmetic"]:
        rows = [row for row in document["rows"] if row["arithmetic"] == kind]
        if wide:
            shown = {**document, "rows": rows}
            parts.append(
                figure_table(
                    shown, f"{title}, {kind} (medians)", "condition", "condition", 34, wide=True
                )
            )
        parts.append(_interval_table(document, rows, f"{title}, {kind}"))
    parts += _sweep_tables(document)
    return "\n".join(parts) + _legend(document) + noise_line(document)


def _sweep_tables(document: dict) -> list[str]:
    """The resolution sweep's table per arithmetic, as the main table's, if it ran."""
    sweep = document.get("sweep")
    if sweep is None:
        return []
    boxes = " ".join(str(k) for k in sweep["boxes"])
    title = f"the payoff critic's resolution (boxes per joint {boxes}, declared)"
    tables = []
    for kind in document["arithmetic"]:
        rows = [row for row in sweep["rows"] if row["arithmetic"] == kind]
        tables.append(_interval_table(document, rows, f"{title}, {kind}"))
    return tables


NAME = 29
HEAD = f"{'condition':<{NAME}}{'d@2000':>7}{'95% CI':>15}{'n_eff':>6}{'frozen d':>9}{'95% CI':>14}"


def _interval_table(document: dict, rows: list[dict], title: str) -> str:
    last = str(document["session"]["learn_steps"][-1])
    lines = [title, HEAD.replace("d@2000", f"d@{last}")]
    for row in rows:
        lines.append(_interval_line(row, last))
    b = document["bound"]
    lines.append(
        f"{'perfect controller (bound)':<{NAME}}{b['distance'][last]:>7.2f}{'':>21}"
        f"{b['frozen_distance']:>9.2f}"
    )
    return "\n".join(lines) + "\n" + _against_lines(document, rows, last)


def _interval_line(row: dict, last: str) -> str:
    name = f"{row['condition']:<{NAME}}"
    if not row.get("built"):
        return name + "(not built in this version)"
    d, frozen = row["distance"][last]["median"], row["frozen_distance"]["median"]
    return (
        f"{name}{_figure(d)}{_interval(row['interval']['distance'])}"
        f"{effective_text(row['distance'][last]):>6}"
        f"{_figure(frozen, 9)}{_interval(row['interval']['frozen_distance'], 14)}"
    )


def _against_lines(document: dict, rows: list[dict], last: str) -> str:
    """Each condition's d@last against the baseline's on the same states:
    the paired difference of the means, its block-bootstrap interval, the
    states that count as independent and the sign test's p."""
    against = [row for row in rows if "vs_baseline" in row]
    if not against:
        return ""
    lines = [
        f"mean d@{last} less '{document['baseline']}'s on the same states (paired):",
        f"{'condition':<{NAME}}{'effect':>8}{'95% CI':>18}{'n_eff':>6}{'sign p':>8}",
    ]
    for row in against:
        effect = row["vs_baseline"]
        low, high = effect["interval"]
        lines.append(
            f"{row['condition']:<{NAME}}{effect['difference']:>+8.2f}"
            f"{f'[{low:.2f}, {high:.2f}]':>18}{effective_text(effect):>6}"
            f"{_p(row['p_vs_baseline']):>8}"
        )
    return "\n".join(lines) + "\n"


def _p(p: float) -> str:
    return f"{p:.2f}" if p >= 0.01 else "<.01"


def _figure(value: float, width: int = 7) -> str:
    """A median in `width` columns: two decimals, or none past 1,000."""
    return f"{value:>{width}.2f}" if value < 1000 else f"{value:>{width}.0f}"


def _interval(pair, width: int = 15) -> str:
    """An interval in `width` columns after at least one space: one decimal,
    or none past 1,000 or where one would leave no space before it.

    >>> [_interval(pair, 14) for pair in ((6.3, 9.7), (166.3, 169.7), (1166.3, 1169.7))]
    ['    [6.3, 9.7]', '    [166, 170]', '  [1166, 1170]']
    >>> [_interval(pair, 16) for pair in ((1.0, 999.4), (999.6, 1000.0))]
    ['    [1.0, 999.4]', '    [1000, 1000]']
    """
    low, high = pair
    text = f"[{low:.1f}, {high:.1f}]"
    if high >= 1000 or len(text) >= width:
        text = f"[{low:.0f}, {high:.0f}]"
    return f"{text:>{width}}"


def _legend(document: dict) -> str:
    session = document["session"]
    return (
        f"medians over the states (frozen: {len(session['frozen_starts'])} runs of "
        f"{session['frozen_steps']} steps each); CI: 95% moving-block\n"
        "bootstrap along RND's cycle; n_eff: the states that count as independent;\n"
        "payoff: section 4's critic; ACE: BSA83's; tr: traces\n"
    )


COUNT = 1024  # a sample: both arithmetics of 13 conditions

EXPERIMENT = Experiment(
    "critic",
    "infrequent evaluation and the critic",
    "infrequent evaluation, with and without the adaptive critic",
    run,
    format_table,
    "critic_figures",
    defaults={"count": COUNT},
    quick={"count": 16},
)
