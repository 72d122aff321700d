"""Small multiples (plots.panels_figure), read from the Figure's axes: the grid
a number of panels takes, the axes the panels share, each panel's log axis,
title, legend and outer labels, the hidden cells of the last row, the rows'
colours and line styles, the figure's y label and title."""

import pytest

from asn import plots

matplotlib = pytest.importorskip("matplotlib")
matplotlib.use("Agg")


def _curve(scale):
    return {
        "every": 25,
        "q25": [scale, scale],
        "median": [2 * scale, 3 * scale],
        "q75": [9 * scale] * 2,
    }


def _document(panels, names_per_panel=1, kinds=("fixed", "float"), states=1234):
    """Rows `kind` x panel x name; the row named as its panel where one name a panel."""
    rows = []
    for kind in kinds:
        for p in range(panels):
            for n in range(names_per_panel):
                name = f"P{p}" if names_per_panel == 1 else f"{p}.{n}"
                rows.append({"panel": f"P{p}", "name": name, "arithmetic": kind})
    curves = {f"{r['name']}, {r['arithmetic']}": _curve(1.0 + k) for k, r in enumerate(rows)}
    return {"states": states, "rows": rows, "curves": curves}


def _figure(document, share=True):
    return plots.panels_figure(document, "T", lambda row: row["panel"], "name", share=share)


def _visible(fig):
    return [ax for ax in fig.axes if ax.get_visible()]


def _step_labels_shown(ax):
    """Whether the step axis draws its tick labels (every major tick's, alike)."""
    shown = {tick.label1.get_visible() for tick in ax.xaxis.get_major_ticks()}
    assert len(shown) == 1
    return shown.pop()


GRIDS = [  # panels -> (lines, columns) and the figure's size in inches
    (1, (1, 1), (5.4, 3.4)),
    (3, (1, 3), (11.8, 3.4)),
    (4, (1, 4), (15.0, 3.4)),
    (5, (2, 4), (15.0, 6.0)),
    (8, (2, 4), (15.0, 6.0)),
    (9, (3, 4), (15.0, 8.6)),
]


@pytest.mark.parametrize(("panels", "geometry", "size"), GRIDS)
def test_panels_fill_rows_of_at_most_four_and_the_rest_is_hidden(panels, geometry, size):
    fig = _figure(_document(panels))
    lines, columns = geometry
    assert len(fig.axes) == lines * columns
    assert fig.axes[0].get_subplotspec().get_gridspec().get_geometry() == geometry
    assert [ax.get_visible() for ax in fig.axes] == [True] * panels + [False] * (
        lines * columns - panels
    )
    assert [ax.get_title() for ax in _visible(fig)] == [f"P{p}" for p in range(panels)]
    assert tuple(fig.get_size_inches().round(6)) == size


@pytest.mark.parametrize("share", [True, False])
def test_every_panel_shares_the_step_axis_and_the_distance_axis_only_when_shared(share):
    fig = _figure(_document(6), share=share)
    first, others = fig.axes[0], fig.axes[1:]
    assert all(first.get_shared_x_axes().joined(first, ax) for ax in others)
    assert all(first.get_shared_y_axes().joined(first, ax) == share for ax in others)


def test_panels_share_both_axes_unless_told():
    fig = plots.panels_figure(_document(3), "T", lambda row: row["panel"], "name")
    first = fig.axes[0]
    assert all(first.get_shared_y_axes().joined(first, ax) for ax in fig.axes[1:])


def test_every_panel_has_the_symlog_distance_axis_and_integer_steps():
    fig = _figure(_document(5))
    for ax in _visible(fig):
        assert ax.get_yscale() == "symlog"
        assert ax.xaxis.get_major_locator().__class__.__name__ == "MaxNLocator"


def test_only_the_outer_panels_keep_their_labels():
    fig = _figure(_document(8))  # 2 x 4: the bottom row is labelled, the top row not
    for ax in fig.axes:
        bottom = ax.get_subplotspec().is_last_row()
        assert ax.get_xlabel() == ("learning step" if bottom else "")
        assert _step_labels_shown(ax) == bottom


@pytest.mark.parametrize("panels", [5, 6, 7, 9])
def test_a_panel_with_no_panel_under_it_keeps_its_step_labels(panels):
    fig = _figure(_document(panels))
    columns = 4
    for k, ax in enumerate(fig.axes[:panels]):
        lowest = k + columns >= panels  # nothing visible below it in its column
        assert ax.get_xlabel() == ("learning step" if lowest else ""), k
        assert _step_labels_shown(ax) == lowest, k


def test_the_rows_of_a_panel_are_its_own_with_a_colour_per_name_and_a_style_per_arithmetic():
    fig = _figure(_document(2, names_per_panel=2))
    for p, ax in enumerate(_visible(fig)):
        lines = ax.get_lines()
        assert [line.get_label() for line in lines] == [
            f"{p}.0, fixed",
            f"{p}.1, fixed",
            f"{p}.0, float",
            f"{p}.1, float",
        ]
        assert [line.get_linestyle() for line in lines] == ["-", "-", "--", "--"]
        assert [line.get_color() for line in lines] == [f"C{2 * p}", f"C{2 * p + 1}"] * 2
        assert [list(line.get_xdata()) for line in lines] == [[25, 50]] * 4
        assert len(ax.collections) == 4  # the quartiles shaded, one band a curve
    medians = [list(line.get_ydata()) for ax in _visible(fig) for line in ax.get_lines()]
    assert medians == [[2.0 * s, 3.0 * s] for s in (1, 2, 5, 6, 3, 4, 7, 8)]


def test_a_legend_only_where_a_panel_has_labelled_lines():
    named = _figure(_document(2, names_per_panel=2))
    for ax in _visible(named):
        legend = ax.get_legend()
        assert [t.get_text() for t in legend.get_texts()] == [
            line.get_label() for line in ax.get_lines()
        ]
        assert len(legend.get_texts()) == 4
        assert legend._loc == 1  # upper right
    alone = _figure(_document(3, kinds=(None,)))  # a row named as its panel, no arithmetic
    for ax in _visible(alone):
        assert [line.get_label()[0] for line in ax.get_lines()] == ["_"]  # no label
        assert [line.get_linestyle() for line in ax.get_lines()] == ["-"]
        assert ax.get_legend() is None


def test_one_arithmetic_finds_a_curve_by_its_name():
    document = _document(2, kinds=("fixed",))
    document["curves"] = {"P0": _curve(1.0), "P1": _curve(5.0)}
    fig = _figure(document)
    assert [list(ax.get_lines()[0].get_ydata()) for ax in _visible(fig)] == [[2, 3], [10, 15]]
    assert [ax.get_lines()[0].get_label() for ax in _visible(fig)] == ["fixed", "fixed"]


def test_the_figure_names_its_y_axis_and_its_states():
    fig = _figure(_document(2, states=65536))
    assert fig.get_supylabel() == "distance to the goal (median, quartiles)"
    assert fig.get_suptitle() == "T, 65,536 RND states"
    assert all(ax.get_ylabel() == "" for ax in fig.axes)
