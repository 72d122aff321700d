"""The report page's figures, read from their artists: every bar says which
arithmetic and which C it is, log axes label their minor ticks, the critic's
curves are small multiples and the acceleration has a panel of its own."""

import pytest

from asn import plots

matplotlib = pytest.importorskip("matplotlib")
matplotlib.use("Agg")

CURVE = {"every": 50, "q25": [2.0, 3.0], "median": [4.0, 6.0], "q75": [8.0, 30.0]}
FAR = {"every": 50, "q25": [100.0, 900.0], "median": [200.0, 2000.0], "q75": [300.0, 4000.0]}
FROZEN = {"q25": 1.0, "median": 2.0, "q75": 3.0}


def _document(key, names, kinds=("fixed", "float"), extra=None, far=()):
    rows = [
        {key: name, "arithmetic": kind, "frozen_distance": FROZEN, **(extra or {}).get(name, {})}
        for kind in kinds
        for name in names
    ]
    curves = {f"{r[key]}, {r['arithmetic']}": FAR if r[key] in far else CURVE for r in rows}
    return {"states": 5, "rows": rows, "curves": curves}


def _labels(fig):
    return [t.get_text() for t in fig.axes[0].get_yticklabels()]


GOAL = _document("network", ["goal inputs", "1982, one goal"])
ACTUATOR = _document("actuator", ["increment", "accel (1-step)"], far=["accel (1-step)"])
REPRESENTATION = _document(
    "encoder",
    ["boxes 4", "tiles 4x4"],
    kinds=("fixed",),
    extra={"boxes 4": {"c": 69}, "tiles 4x4": {"c": 275}},
)
REPRESENTATION["rows"] += [{**row, "c": 100} for row in REPRESENTATION["rows"]]
REPRESENTATION["curves"] = {
    f"{row['encoder']}, C {row['c']}, fixed": CURVE for row in REPRESENTATION["rows"]
}
CONDITIONS = [f"condition {k}" for k in range(12)]
CRITIC = _document("condition", CONDITIONS)


@pytest.mark.parametrize(
    ("figures", "name", "labels"),
    [
        (
            plots.goal_figures,
            "goal-distance.png",
            [
                "goal inputs, fixed",
                "1982, one goal, fixed",
                "goal inputs, float",
                "1982, one goal, float",
            ],
        ),
        (
            plots.actuator_figures,
            "actuator-frozen.png",
            [
                "increment, fixed",
                "accel (1-step), fixed",
                "increment, float",
                "accel (1-step), float",
            ],
        ),
    ],
)
def test_bars_of_one_c_say_their_arithmetic_and_the_axis_says_the_c(figures, name, labels):
    document = GOAL if figures is plots.goal_figures else ACTUATOR
    fig = figures(document)[name]
    assert _labels(fig) == labels
    assert len(set(_labels(fig))) == len(labels)
    assert fig.axes[0].get_xlabel().endswith("; C 100, the listing's, in every row")
    legend = fig.axes[0].get_legend()
    assert [t.get_text() for t in legend.get_texts()] == ["fixed point", "float64"]
    colours = [bar.get_facecolor() for bar in fig.axes[0].patches]
    assert colours[0] == colours[1] != colours[2] == colours[3]  # a colour per arithmetic


def test_representation_bars_say_their_c_each():
    fig = plots.representation_figures(REPRESENTATION)["representation-frozen.png"]
    assert _labels(fig) == [
        "boxes 4, C 69, fixed",
        "tiles 4x4, C 275, fixed",
        "boxes 4, C 100, fixed",
        "tiles 4x4, C 100, fixed",
    ]
    assert "C 100, the listing's" not in fig.axes[0].get_xlabel()


def test_the_arithmetic_experiment_names_its_bars_once():
    row = {"frozen_distance": FROZEN}
    document = {"states": 1, "rows": [{**row, "arithmetic": k} for k in ("fixed", "float")]}
    fig = plots.frozen_figure(document, "arithmetic", "t")
    assert _labels(fig) == ["fixed", "float"]


def _minor_labels(ax):
    ax.figure.draw_without_rendering()
    return [t.get_text() for t in ax.yaxis.get_minorticklabels() if t.get_text()]


def _in_view(ax, labels):
    low, high = sorted(ax.get_ylim())
    return [label for label in labels if low <= float(label) <= high]


@pytest.mark.parametrize("name", ["arithmetic-curves.png", "representation-curves.png"])
def test_log_axes_label_minor_ticks(name):
    rows = [{"arithmetic": kind, "frozen_distance": FROZEN} for kind in ("fixed", "float")]
    document = {"states": 5, "rows": rows, "curves": {"fixed": CURVE, "float": CURVE}}
    if name.startswith("representation"):
        document = REPRESENTATION
    figures = getattr(plots, name.split("-")[0] + "_figures")(document)
    ax = figures[name].axes[0]
    assert ax.get_yscale() == "symlog"
    labels = _in_view(ax, _minor_labels(ax))
    assert labels and set(labels) <= {"2", "3", "4", "5", "6", "7", "8", "9", "20", "30"}


# (view limits, the minor ticks labelled among 2, 3, 20, 50 and 500)
MINOR_LABELS = [
    ((2.5, 25.0), ["3", "20"]),  # a decade or less: every one of 2..9
    ((1.0, 800.0), ["2", "20", "50", "500"]),  # up to three decades: 2 and 5
    ((1.0, 30.0), ["2", "20"]),  # a decade and a half: 2 and 5, not 3
    ((1.0, 1000.0), ["2", "20", "50", "500"]),  # three decades, still 2 and 5
    ((1.0, 5000.0), []),  # past three decades: the decades alone
]


def test_the_ticks_are_every_unit_of_a_decade_and_plain_numbers():
    from matplotlib.figure import Figure

    ax = Figure().add_subplot()
    ax.set_yscale("log")
    plots.log_ticks(ax.yaxis)
    ax.set_ylim(1.0, 800.0)
    minor = set(ax.yaxis.get_minorticklocs().round(6))
    assert {2.0, 9.0, 20.0, 90.0, 200.0} <= minor and not {1.0, 10.0, 100.0} & minor
    ax.figure.draw_without_rendering()
    assert [t.get_text() for t in ax.yaxis.get_majorticklabels()][1:4] == ["1", "10", "100"]
    ax.set_ylim(0.1, 8.0)
    assert plots.minor_label(0.5, ax.yaxis) == "0.5"


@pytest.mark.parametrize(("limits", "labelled"), MINOR_LABELS)
def test_minor_ticks_are_labelled_by_the_decades_in_view(limits, labelled):
    from matplotlib.figure import Figure

    ax = Figure().add_subplot()
    ax.set_yscale("log")
    plots.log_ticks(ax.yaxis)
    ax.set_ylim(*limits)
    values = [v for v in (2.0, 3.0, 20.0, 50.0, 500.0) if limits[0] <= v <= limits[1]]
    got = [plots.minor_label(v, ax.yaxis) for v in values]
    assert [g for g in got if g] == labelled
    assert plots.minor_label(0.0, ax.yaxis) == ""


def test_the_pole_log_axis_labels_its_minor_ticks():
    from matplotlib.figure import Figure

    ax = Figure().add_subplot()
    ax.plot([1, 2], [30, 400])
    ax.set_yscale("log")
    plots.log_ticks(ax.yaxis)
    assert _in_view(ax, _minor_labels(ax))


def test_the_critic_curves_are_a_panel_per_condition():
    fig = plots.critic_figures(CRITIC)["critic-curves.png"]
    visible = [ax for ax in fig.axes if ax.get_visible()]
    assert len(visible) == 12
    assert visible[0].get_subplotspec().get_gridspec().get_geometry() == (3, 4)
    assert [ax.get_title() for ax in visible] == CONDITIONS
    assert fig.get_suptitle() == "infrequent evaluation and the critic, 5 RND states"
    for ax in visible:
        lines = ax.get_lines()
        assert [line.get_label() for line in lines] == ["fixed", "float"]
        assert [line.get_linestyle() for line in lines] == ["-", "--"]
    shared = visible[0].get_shared_y_axes()
    assert all(shared.joined(visible[0], ax) for ax in visible)


def test_the_critic_bars_name_condition_and_arithmetic():
    labels = _labels(plots.critic_figures(CRITIC)["critic-frozen.png"])
    assert labels[0] == "condition 0, fixed" and labels[12] == "condition 0, float"
    assert len(set(labels)) == 24


def test_the_acceleration_has_a_panel_and_a_scale_of_its_own():
    fig = plots.actuator_figures(ACTUATOR)["actuator-curves.png"]
    left, right = fig.axes
    assert [left.get_title(), right.get_title()] == [
        "increment, variable and velocity",
        "acceleration",
    ]
    assert [line.get_label() for line in right.get_lines()] == [
        "accel (1-step), fixed",
        "accel (1-step), float",
    ]
    fig.draw_without_rendering()
    assert left.get_ylim()[1] < 100 < right.get_ylim()[1]  # not flattened by the far lines


def test_one_arithmetic_finds_its_curves_by_name():
    document = _document("actuator", ["increment", "accel (1-step)"], kinds=("fixed",))
    document["curves"] = {"increment": CURVE, "accel (1-step)": FAR}
    fig = plots.actuator_figures(document)["actuator-curves.png"]
    assert [len(ax.get_lines()) for ax in fig.axes] == [1, 1]
