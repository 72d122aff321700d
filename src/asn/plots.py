"""Figures of runs and of censuses (matplotlib, the optional extra asn[plot]).

Not in the report, which printed numbers only. Each figure function returns
a :class:`matplotlib.figure.Figure` (built without pyplot, so no window and
no global state); :func:`save_png` writes one as a PNG file, and ``asn plot
...`` (:mod:`asn.commands.plot`) writes them all.

- :func:`trajectory_figure`: one run of Appendix A's session, the three
  joints against steps and the path in the workspace;
- :func:`learning_figure`: the payoff P against steps for one run;
- :func:`weights_figure`: the weights w_ji as a heat map (after learning);
- :func:`census_learning_figure` and :func:`census_distance_figure`: for a
  census, the median and quartiles of the exact payoff against learning
  steps, and the distances at each checkpoint;
- the experiments' figures, drawn from an experiment's JSON document:
  ``NAME_figures(document) -> {file name: Figure}`` for each experiment
  whose record (:mod:`asn.experiments.registry`) names it, over
  :func:`curves_figure` (learning curves), :func:`frozen_figure` (frozen
  runs as bars), :func:`reached_figure` (the obstacle's episodes) and
  :func:`pole_figure` (the cart-pole's Figure 4).

Every figure is checked alike (tests/commands/test_figure_artists.py): each
labelled line has a colour of its own (:func:`colours`), the legend sits
outside the axes so that it covers no curve (:func:`legend_outside`), and
an axis that counts (learning steps) has integer ticks only
(:func:`count_axis`). Ports no FORTH word.
"""

from __future__ import annotations

import io
import math
from collections.abc import Callable
from pathlib import Path

import numpy as np

from asn.census import APPENDIX_A, Session, frozen_runs, learn, session_batch
from asn.core.machine import APPENDIX_A_RND
from asn.files import atomic_write_bytes

__all__ = [
    "MissingExtra",
    "session_trace",
    "trajectory_figure",
    "learning_figure",
    "weights_figure",
    "census_learning_figure",
    "census_distance_figure",
    "curves_figure",
    "frozen_figure",
    "reached_figure",
    "pole_figure",
    "goal_figures",
    "representation_figures",
    "critic_figures",
    "actuator_figures",
    "arithmetic_figures",
    "layers_figures",
    "pole_figures",
    "save_png",
    "check_matplotlib",
]

INSTALL_HINT = "matplotlib is not installed: pip install 'asn[plot]'"
INPUT_LABELS = ("X-", "X+", "Y-", "Y+", "Z-", "Z+")  # SENSE: p*-4/3 and p*4/3 per joint
CELL_LABELS = ("DX", "DY", "DZ")  # SHOW-NET's labels of the cells
JOINTS = ("X", "Y", "Z")


class MissingExtra(ImportError):
    """matplotlib (the asn[plot] extra) is not installed."""


def _figure_class():
    try:
        from matplotlib.figure import Figure
    except ImportError:
        raise MissingExtra(INSTALL_HINT) from None
    return Figure


def check_matplotlib() -> None:
    """Raise :class:`MissingExtra` now, before any work, if matplotlib is missing."""
    _figure_class()


# == the house style ============================================================


def colours(n: int) -> list:
    """`n` distinct colours: matplotlib's ten, or evenly spread over viridis past ten."""
    from matplotlib import colormaps

    if n <= 10:
        return [f"C{k}" for k in range(n)]
    return [colormaps["viridis"](k / (n - 1)) for k in range(n)]


def legend_outside(ax) -> None:
    """The legend right of the axes, where it covers no curve."""
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0, fontsize="small")


def count_axis(axis) -> None:
    """Integer ticks only, for an axis that counts (steps): no tick at step 1.5."""
    from matplotlib.ticker import MaxNLocator

    axis.set_major_locator(MaxNLocator(integer=True))


def log_ticks(axis) -> None:
    """A log (or symlog) axis with labelled minor ticks, all as plain numbers:
    every one of 2..9 in a view under a decade, 2 and 5 of each decade in a
    view of up to three, the decades alone past that (not one lone 10^1)."""
    from matplotlib.ticker import FuncFormatter, LogLocator

    axis.set_minor_locator(LogLocator(base=10, subs=tuple(range(2, 10))))
    axis.set_major_formatter(FuncFormatter(lambda value, _: f"{value:g}"))
    axis.set_minor_formatter(FuncFormatter(lambda value, _: minor_label(value, axis)))


def minor_label(value: float, axis) -> str:
    """The label of a minor tick at `value` on a log `axis`, by the decades it shows.

    Below 1 a symlog axis is linear, so its decades are counted from 1.
    """
    low, high = sorted(axis.get_view_interval())
    decades = math.log10(max(high, 1.0) / max(low, 1.0))
    if value <= 0 or decades > 3:
        return ""
    lead = round(value / 10 ** math.floor(math.log10(value)))
    return f"{value:g}" if decades <= 1 or lead in (2, 5) else ""


# == one run =================================================================


def session_trace(rnd: int = APPENDIX_A_RND, session: Session = APPENDIX_A) -> dict:
    """Every step of the session from one RND state, as arrays.

    "positions" (T+1, 3) and "payoff" (T+1,) of the learning phase, from the
    position after INIT; "frozen" a list of (steps+1, 3) paths of the frozen
    runs, each from its MOVE-TO; "weights" (3, 6) after learning.
    """
    b = session_batch([rnd], session)
    first_pos, first_p = b.position[0], b.payoff[0]
    record = learn(b, session.learn_steps[-1], every=1, record=("position", "payoff"))
    assert record is not None  # every=1 records
    positions = np.vstack([first_pos, record["position"][:, 0].astype(np.int64)])
    payoff = np.concatenate([[first_p], record["payoff"][:, 0].astype(np.int64)])
    weights = b.weights[0]
    paths = frozen_runs(b, session, keep=session.frozen_steps)
    frozen = [
        np.vstack([np.array(start), path[:, 0].astype(np.int64)])
        for start, path in zip(session.frozen_starts, paths, strict=False)
    ]
    return {
        "rnd": rnd,
        "positions": positions,
        "payoff": payoff,
        "weights": weights,
        "frozen": frozen,
        "frozen_starts": session.frozen_starts,
    }


def trajectory_figure(
    trace: dict | None = None, *, rnd: int = APPENDIX_A_RND, session: Session = APPENDIX_A
):
    """The joints against steps, and the path in the workspace with the frozen runs."""
    trace = trace or session_trace(rnd, session)
    Figure = _figure_class()
    fig = Figure(figsize=(12, 5), layout="constrained")
    ax = fig.add_subplot(1, 2, 1)
    positions = trace["positions"]
    steps = np.arange(len(positions))
    for j, name in enumerate(JOINTS):
        ax.plot(steps, positions[:, j], lw=0.8, label=f"joint {name}")
    ax.axhline(0, color="0.5", lw=0.5)
    ax.set(
        xlabel="learning step",
        ylabel="joint position",
        title=f"rnd {trace['rnd']}: the joints while learning",
    )
    count_axis(ax.xaxis)
    legend_outside(ax)
    ax3 = fig.add_subplot(1, 2, 2, projection="3d")
    ax3.plot(*positions.T, lw=0.6, color="C0", label="learning")
    for k, path in enumerate(trace["frozen"]):
        ax3.plot(*path.T, lw=0.9, color="C1", label="frozen runs" if k == 0 else None)
        ax3.scatter(*path[0], color="C1", s=12)
    ax3.scatter(*positions[0], color="C0", s=20, marker="s", label="start")
    ax3.scatter(0, 0, 0, color="k", s=30, marker="*", label="goal")
    ax3.set(xlabel="X", ylabel="Y", zlabel="Z", title="the path in the workspace")
    legend_outside(ax3)
    return fig


def learning_figure(
    trace: dict | None = None,
    *,
    rnd: int = APPENDIX_A_RND,
    session: Session = APPENDIX_A,
    window: int = 50,
):
    """The payoff P (the program's, 16-bit) against steps, with a running mean."""
    trace = trace or session_trace(rnd, session)
    Figure = _figure_class()
    fig = Figure(figsize=(8, 4.5), layout="constrained")
    ax = fig.add_subplot()
    payoff = trace["payoff"]
    steps = np.arange(len(payoff))
    ax.plot(steps, payoff, lw=0.5, color="0.6", label="P at each step")
    if len(payoff) >= window:
        mean = np.convolve(payoff, np.ones(window) / window, mode="valid")
        ax.plot(steps[window - 1 :], mean, color="C0", label=f"mean of {window} steps")
    ax.set_yscale("symlog", linthresh=10)
    log_ticks(ax.yaxis)
    ax.set(
        xlabel="learning step",
        ylabel="payoff P (sum of squared joint errors)",
        title=f"rnd {trace['rnd']}: the learning curve",
    )
    count_axis(ax.xaxis)
    legend_outside(ax)
    return fig


def weights_figure(
    weights=None,
    *,
    rnd: int = APPENDIX_A_RND,
    session: Session = APPENDIX_A,
    title: str | None = None,
):
    """The weights w_ji (hundredths) as a heat map: cells down, inputs across."""
    if weights is None:
        weights = session_trace(rnd, session)["weights"]
        title = title or f"rnd {rnd}: weights after {session.learn_steps[-1]} steps"
    weights = np.asarray(weights, dtype=float) / 100.0
    Figure = _figure_class()
    fig = Figure(figsize=(7, 3.6), layout="constrained")
    ax = fig.add_subplot()
    limit = max(float(np.abs(weights).max()), 0.01)
    image = ax.imshow(weights, cmap="RdBu_r", vmin=-limit, vmax=limit)
    for (j, i), value in np.ndenumerate(weights):
        ax.text(
            i,
            j,
            f"{value:.2f}",
            ha="center",
            va="center",
            fontsize="small",
            color="white" if abs(value) > 0.6 * limit else "black",
        )
    ax.set_xticks(range(weights.shape[1]), INPUT_LABELS[: weights.shape[1]])
    ax.set_yticks(range(weights.shape[0]), CELL_LABELS[: weights.shape[0]])
    ax.set(
        xlabel="input (SENSE's coding of each joint)",
        ylabel="cell (action)",
        title=title or "weights",
    )
    fig.colorbar(image, ax=ax, label="w")
    return fig


# == a census =================================================================


def census_learning_figure(result: dict, reference: int = APPENDIX_A_RND):
    """Median and quartiles of the exact payoff over the census, against steps.

    Needs a census run with ``curve_every`` > 0.
    """
    if "curve" not in result:
        raise ValueError("the census has no learning curve: run it with curve_every > 0")
    Figure = _figure_class()
    fig = Figure(figsize=(8, 4.5), layout="constrained")
    ax = fig.add_subplot()
    steps, curve = result["curve_steps"], result["curve"]
    q = np.percentile(curve, [5, 25, 50, 75, 95], axis=1)
    ax.fill_between(steps, q[0], q[4], color="C0", alpha=0.12, label="5% to 95%")
    ax.fill_between(steps, q[1], q[3], color="C0", alpha=0.3, label="quartiles")
    ax.plot(steps, q[2], color="C0", label="median")
    where = np.flatnonzero(result["rnd"] == reference)
    if len(where):
        ax.plot(steps, curve[:, where[0]], color="C3", lw=0.8, label=f"rnd {reference}")
    ax.set_yscale("symlog", linthresh=10)
    log_ticks(ax.yaxis)
    ax.set(
        xlabel="learning step",
        ylabel="payoff (exact sum of squared errors)",
        title=f"learning curve over {len(result['rnd']):,} RND states",
    )
    count_axis(ax.xaxis)
    legend_outside(ax)
    return fig


def census_distance_figure(result: dict, reference: int = APPENDIX_A_RND):
    """The share of runs within each distance of the goal, at each checkpoint.

    Distances are Euclidean, square roots of the exact payoffs (integers),
    so the curves are drawn as empirical distribution functions, not
    histograms, which would alias those few values.
    """
    Figure = _figure_class()
    fig = Figure(figsize=(8, 4.5), layout="constrained")
    ax = fig.add_subplot()
    distance = np.sqrt(result["payoff"])
    runs = distance.shape[1]
    where = np.flatnonzero(result["rnd"] == reference)
    palette = colours(len(result["learn_steps"]))
    for row, steps in enumerate(result["learn_steps"]):
        values = np.sort(distance[row])
        share = np.arange(1, runs + 1) / runs
        colour = palette[row]
        ax.step(values, share, where="post", color=colour, label=f"after {steps:,} steps")
        if len(where):
            ax.axvline(distance[row, where[0]], color=colour, ls="--", lw=0.8)
    ax.set(
        xlabel="distance to the goal (Euclidean)",
        ylabel="share of runs within",
        ylim=(0, 1.01),
        title=f"distance after learning, {runs:,} RND states"
        + (f" (dashed: rnd {reference})" if len(where) else ""),
    )
    legend_outside(ax)
    return fig


# == the experiments of Beyond 1982 ===========================================
# Each experiment's record (asn.experiments.registry) names its function here:
# NAME_figures(document) -> {file name: Figure}, drawn from its JSON document.


Figures = Callable[[dict], dict]
"""figures(document) -> {file name: matplotlib Figure}."""

STYLES = ("-", "--", "-.", ":")


def line_styles(count: int) -> list[tuple[str, str]]:
    """(colour, line style) for `count` lines, every colour distinct: the
    ten default colours, or for more lines the twenty of "tab20", whose
    neighbours (a dark and a light shade of one hue) also differ in style.

    >>> line_styles(2)
    [('C0', '-'), ('C1', '-')]
    """
    if count <= 10:
        return [(f"C{k}", "-") for k in range(count)]
    from matplotlib import colormaps
    from matplotlib.colors import to_hex

    palette = colormaps["tab20"]
    return [(to_hex(palette(k % 20)), STYLES[(k % 2) + 2 * (k // 20 % 2)]) for k in range(count)]


def curves_figure(document: dict, title: str, styles: list[tuple[str, str]] | None = None):
    """The median distance against learning steps, one line per curve (each
    its own colour, or the (colour, line style) of `styles`), with its
    quartiles shaded; the legend outside the axes."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(8, 4.5), layout="constrained")
    ax = fig.add_subplot()
    curves = document["curves"]
    styles = styles or line_styles(len(curves))
    for (name, curve), (colour, style) in zip(curves.items(), styles, strict=True):
        _curve(ax, curve, colour, style, name)
    _distance_axes(ax)
    ax.set(
        ylabel="distance to the goal (median, quartiles)",
        title=f"{title}, {document['states']:,} RND states",
    )
    ax.legend(fontsize="x-small", loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0)
    return fig


def _curve(ax, curve: dict, colour, style: str, name: str) -> None:
    """One curve: its median as a line, its quartiles shaded."""
    steps = [curve["every"] * (i + 1) for i in range(len(curve["median"]))]
    ax.fill_between(steps, curve["q25"], curve["q75"], color=colour, alpha=0.12)
    ax.plot(steps, curve["median"], color=colour, linestyle=style, label=name)


def _distance_axes(ax) -> None:
    """Distance on a symlog axis (linear within 1 of zero) labelled at 1, 2, 5 of
    each decade; learning steps as integers."""
    from matplotlib.ticker import MaxNLocator

    ax.set_yscale("symlog", linthresh=1)
    log_ticks(ax.yaxis)
    ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    ax.set_xlabel("learning step")


def _label_bottom(ax) -> None:
    """Give back the step axis's labels :meth:`label_outer` took from a panel
    with no panel under it (a hidden cell of a partly filled last row)."""
    ax.xaxis.set_tick_params(which="both", labelbottom=True)
    ax.set_xlabel("learning step")


ARITHMETIC_STYLES = {"fixed": "-", "float": "--"}
"""The line style of each arithmetic where panels or colours name the rest."""


def panels_figure(
    document: dict, title: str, panel_of: Callable[[dict], str], key: str, *, share: bool = True
):
    """Small multiples: a panel per group of rows (``panel_of(row)``), in each a
    curve per row, one colour per ``row[key]`` across the panels and one line
    style per arithmetic (fixed solid, float dashed); panels share their axes
    (their step axis only, without `share`).
    A row's curve is ``curves["KEY, ARITHMETIC"]``, or ``curves[KEY]`` where the
    document ran one arithmetic."""
    from matplotlib.figure import Figure

    rows, curves = document["rows"], document["curves"]
    panels = list(dict.fromkeys(panel_of(row) for row in rows))
    names = list(dict.fromkeys(str(row[key]) for row in rows))
    palette = dict(zip(names, colours(len(names)), strict=True))
    columns = min(4, len(panels))
    lines = (len(panels) + columns - 1) // columns
    fig = Figure(figsize=(3.2 * columns + 2.2, 2.6 * lines + 0.8), layout="constrained")
    grid = fig.subplots(lines, columns, sharex=True, sharey=share, squeeze=False)
    for ax, panel in zip(grid.flat, panels, strict=False):
        for row in (row for row in rows if panel_of(row) == panel):
            name, kind = str(row[key]), row.get("arithmetic")
            curve = curves.get(f"{name}, {kind}") or curves[name]  # one arithmetic: the name
            label = ", ".join(part for part in (name if name != panel else "", kind) if part)
            _curve(ax, curve, palette[name], ARITHMETIC_STYLES.get(kind, "-"), label)
        _distance_axes(ax)
        ax.set_title(panel, fontsize="small")
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize="xx-small", loc="upper right")
        ax.label_outer()
    for k, ax in enumerate(grid.flat[len(panels) :], start=len(panels)):
        ax.set_visible(False)
        _label_bottom(grid.flat[k - columns])  # the lowest panel of its column
    fig.supylabel("distance to the goal (median, quartiles)", fontsize="small")
    fig.suptitle(f"{title}, {document['states']:,} RND states")
    return fig


def curves_and_frozen(name: str, key: str, title: str) -> Figures:
    """The two PNGs --plot writes for an experiment of learning curves and
    frozen rows: NAME-curves.png (curves_figure) and NAME-frozen.png
    (frozen_figure, each row named by its `key`), both titled `title`."""

    def figures(document: dict) -> dict:
        return {
            f"{name}-curves.png": curves_figure(document, title),
            f"{name}-frozen.png": frozen_figure(document, key, title),
        }

    return figures


def frozen_figure(document: dict, key: str, title: str):
    """Each row's frozen-run distance: median with quartiles as bars."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(8, 4.5), layout="constrained")
    ax = fig.add_subplot()
    rows = document["rows"]
    d = [row["frozen_distance"] if "frozen_distance" in row else row["distance"] for row in rows]
    median = [x["median"] for x in d]
    low = [x["median"] - x["q25"] for x in d]
    high = [x["q75"] - x["median"] for x in d]
    kinds = [row.get("arithmetic") for row in rows]
    shade = [BAR_COLOURS.get(kind, "C0") for kind in kinds]
    ax.barh(range(len(rows)), median, xerr=[low, high], color=shade, alpha=0.7)
    ax.set_yticks(range(len(rows)), [bar_label(row, key) for row in rows], fontsize="small")
    ax.invert_yaxis()
    shown = dict.fromkeys(k for k in kinds if k in BAR_COLOURS)
    if shown:
        from matplotlib.patches import Patch

        handles = [Patch(color=BAR_COLOURS[k], alpha=0.7, label=ARITHMETIC_NAMES[k]) for k in shown]
        ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize="small")
    c_said = "" if any("c" in row for row in rows) else "; C 100, the listing's, in every row"
    axis = ""
    if wide_span([m + h for m, h in zip(median, high, strict=True)]):
        ax.set_xscale("symlog", linthresh=1.0)
        axis = "; log axis past 1"
    ax.set(
        xlabel=f"final distance, frozen (median; bars: quartiles){c_said}{axis}",
        title=f"{title}, {document['states']:,} RND states",
    )
    return fig


SPAN = 30.0
"""A bar chart whose longest bar is SPAN times its shortest nonzero one or more
gets a log axis (symmetric, linear up to 1), so the short bars stay readable
beside a wrapped fixed-point figure."""


def wide_span(lengths) -> bool:
    """Whether bars of `lengths` span SPAN times or more (the shortest counted as
    1 at least, so bars of 0 or under 1 do not make a span).

    >>> wide_span([1.6, 3.0, 491.0]), wide_span([1.6, 3.0, 7.0]), wide_span([0.0, 0.0])
    (True, False, False)
    >>> wide_span([1.0, 30.0]), wide_span([1.0, 29.9]), wide_span([2.0, 59.0]), wide_span([])
    (True, False, False, False)
    """
    lengths = list(lengths)
    return bool(lengths) and max(lengths) >= SPAN * max(min(lengths), 1.0)


BAR_COLOURS = {"fixed": "C0", "float": "C1"}
ARITHMETIC_NAMES = {"fixed": "fixed point", "float": "float64"}


def bar_label(row: dict, key: str) -> str:
    """A bar's name: its `key`, its goal, its C and its arithmetic, as the row has them.

    >>> bar_label({"encoder": "boxes 4", "c": 69, "arithmetic": "float"}, "encoder")
    'boxes 4, C 69, float'
    """
    parts = [str(row[key]) + (f" @ {tuple(row['goal'])}" if "goal" in row else "")]
    parts += [f"C {row['c']}"] if "c" in row else []
    parts += [row["arithmetic"]] if row.get("arithmetic") and key != "arithmetic" else []
    return ", ".join(parts)


def goal_figures(document: dict) -> dict:
    """goal-distance.png: the distance to unseen goals, a bar a network."""
    return {"goal-distance.png": frozen_figure(document, "network", "distance to unseen goals")}


def representation_figures(document: dict) -> dict:
    """representation-curves.png and representation-frozen.png."""
    title = "ramps, boxes and tiles"
    return {
        "representation-curves.png": curves_figure(
            document, title, representation_styles(document)
        ),
        "representation-frozen.png": frozen_figure(document, "encoder", title),
    }


def representation_styles(document: dict) -> list[tuple[str, str]]:
    """One hue of "tab20" per encoder and size: its dark shade and a solid
    line for C as given, its light shade and a dashed line for C scaled;
    float64 rows dotted."""
    from matplotlib import colormaps
    from matplotlib.colors import to_hex

    palette = colormaps["tab20"]
    encoders = list(dict.fromkeys(row["encoder"] for row in document["rows"]))
    out = []
    for row in document["rows"]:
        scaled = row.get("scale") == "scaled"
        colour = to_hex(palette((2 * encoders.index(row["encoder"]) + scaled) % 20))
        style = ":" if row.get("arithmetic") == "float" else ("--" if scaled else "-")
        out.append((colour, style))
    return out


def critic_figures(document: dict) -> dict:
    """critic-curves.png, a panel per condition (fixed solid, float dashed), and
    critic-frozen.png, each bar named by its condition and arithmetic."""
    title = "infrequent evaluation and the critic"
    return {
        "critic-curves.png": panels_figure(
            document, title, lambda row: row["condition"], "condition"
        ),
        "critic-frozen.png": frozen_figure(document, "condition", title),
    }


def _condition(row: dict) -> str:
    return row["condition"]


def actuator_figures(document: dict) -> dict:
    """actuator-curves.png, the acceleration in a panel of its own (its fixed-point
    runs wrap and drift thousands away, which would flatten the rest), and
    actuator-frozen.png."""
    title = "actuator modes"
    return {
        "actuator-curves.png": panels_figure(
            document, title, _actuator_panel, "actuator", share=False
        ),
        "actuator-frozen.png": frozen_figure(document, "actuator", title),
    }


def _actuator_panel(row: dict) -> str:
    """The acceleration's panel, or the one of every other actuator."""
    if str(row["actuator"]).startswith("accel"):
        return "acceleration"
    return "increment, variable and velocity"


arithmetic_figures = curves_and_frozen("arithmetic", "arithmetic", "fixed point against float64")
"""arithmetic-curves.png and arithmetic-frozen.png."""


def layers_figures(document: dict) -> dict:
    """layers-reached.png and layers-frozen.png."""
    return {
        "layers-reached.png": reached_figure(document),
        "layers-frozen.png": frozen_figure(document, "network", "the obstacle task"),
    }


def reached_figure(document: dict):
    """The share of states that get round in each episode, one line per row
    (not the control's, of many more episodes), each its own colour, episodes
    as integer ticks, the legend outside the axes."""
    from matplotlib import colormaps
    from matplotlib.figure import Figure
    from matplotlib.ticker import MaxNLocator

    rows = document["rows"]
    fig = Figure(figsize=(8, 4.5), layout="constrained")
    ax = fig.add_subplot()
    palette = colormaps["tab20" if len(rows) <= 20 else "turbo"]
    for k, row in enumerate(rows):
        shares = row["reached_by_episode"]
        colour = palette(k if len(rows) <= 20 else k / max(1, len(rows) - 1))
        ax.plot(
            range(1, len(shares) + 1),
            shares,
            marker="o",
            color=colour,
            linestyle="--" if row.get("arithmetic") == "float" else "-",
            label=_layers_label(row),
        )
    ax.set_ylim(0, 1)
    ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    ax.set(
        xlabel=f"episode ({document['episode_steps']} learning steps each)",
        ylabel=document.get("success", f"share within {document['radius']:g} of the goal"),
        title=f"the obstacle task, {document['states']:,} RND states",
    )
    ax.legend(fontsize="x-small", loc="upper left", bbox_to_anchor=(1.01, 1.0))
    return fig


def _layers_label(row: dict) -> str:
    """A row's name, with its arithmetic where it has one."""
    kind = row.get("arithmetic")
    return f"{row['network']}, {kind}" if kind else row["network"]


def pole_figures(document: dict) -> dict:
    """pole.png."""
    return {"pole.png": pole_figure(document)}


def pole_figure(result: dict):
    """A panel per task: the binned mean curve of each condition against trials.

    BSA83's panel is on a log axis (its curves span 20 to 500,000 steps) and
    shows the perfect controller's line; trials are counted in whole numbers.
    """
    from matplotlib.figure import Figure
    from matplotlib.ticker import MaxNLocator

    from asn.experiments import pole

    tasks = list(result["tasks"])
    fig = Figure(figsize=(7 * len(tasks), 4.8), layout="constrained")
    for i, task in enumerate(tasks):
        block = result["tasks"][task]
        ax = fig.add_subplot(1, len(tasks), i + 1)
        for k, row in enumerate(block["conditions"]):
            curve = pole.curve_of(row)
            ends = [min(5 * (m + 1), result["trials"]) for m in range(len(curve))]
            style = "--" if row["arithmetic"] == "fixed" else "-"
            ax.plot(ends, curve, style, color=f"C{k}", marker=".", label=pole.label(row))
        ax.axhline(block["cap"], color="grey", linewidth=0.8, label="perfect")
        if task == "bsa83":
            ax.set_yscale("log")
            log_ticks(ax.yaxis)
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
        ax.set_xlabel("TRIALS (a point per bin of 5)")
        ax.set_ylabel("TIME STEPS UNTIL FAILURE (mean of runs)")
        ax.set_title(f"{pole.TASK_TITLES[task]}, {result['runs']} runs, {block['scoring']}")
        ax.legend(fontsize="small", loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.suptitle("Cart-pole (after Barto, Sutton and Anderson 1983, Fig. 4)")
    return fig


# == files ===================================================================


def save_png(fig, path) -> Path:
    """Write `fig` to `path` as PNG, atomically."""
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=120)
    atomic_write_bytes(path, buffer.getvalue())
    return Path(path)
