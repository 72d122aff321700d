"""`asn experiment NAME`: the documented defaults, the options reaching the
library, the figures drawn from a hand-made document, and the one-line
refusals of --plot and of the library's errors."""

import dataclasses
import importlib
import json
import os

import pytest

from asn.census import Session
from asn.commands import experiment
from asn.commands.experiments import actuator as actuator_command
from asn.commands.experiments import arithmetic as arithmetic_command
from asn.commands.experiments import common as command_common
from asn.commands.experiments import critic as critic_command
from asn.commands.experiments import goal as goal_command
from asn.commands.experiments import layers as layers_command
from asn.commands.experiments import representation as representation_command
from asn.commands.parser import Parser
from asn.experiments import actuator, arithmetic, common, critic, goal, representation

pytest.importorskip("matplotlib")

from asn import plots  # noqa: E402

# the defaults the README states for each experiment
DEFAULTS = [
    ("goal", goal_command, {"count": 4096, "train_steps": 10000, "every": 500, "tests": 5}),
    ("actuator", actuator_command, {"count": 16384}),
    ("arithmetic", arithmetic_command, {"count": 16384}),
    ("representation", representation_command, {"count": 1024}),
]


@pytest.mark.parametrize("name, module, want", DEFAULTS)
def test_documented_defaults(name, module, want):
    parser = Parser(prog=f"asn experiment {name}")
    module.add_arguments(parser)
    args = parser.parse_args([])
    assert {k: getattr(args, k) for k in want} == want
    assert args.chunk == common.DEFAULT_CHUNK and args.plot is None and args.workers is None
    assert args.json is None


def test_every_default_count_is_told_in_the_help(capsys):
    parser = Parser(prog="asn experiment goal")
    command_common.add_arguments(parser, None)
    assert parser.parse_args([]).count is None
    parser.print_help()
    assert "(default: all 65,536)" in " ".join(capsys.readouterr().out.split())


@pytest.fixture
def short(monkeypatch):
    session = Session(learn_steps=(10, 20), frozen_steps=8)
    for module in (actuator, arithmetic, representation):
        monkeypatch.setattr(module, "SESSION", session)
        monkeypatch.setattr(module, "CURVE_EVERY", 10)


def _patch(monkeypatch, module, field, value):
    """The module's experiment record with one field replaced, for this test."""
    record = dataclasses.replace(module.EXPERIMENT, **{field: value})
    monkeypatch.setattr(module, "EXPERIMENT", record)


def _main(argv, capsys):
    status = experiment.main([*argv, "--workers", "1", "--no-progress"])
    out, err = capsys.readouterr()
    return status, out, err


def test_goal_options_reach_the_library(capsys):
    argv = ["goal", "--count", "2", "--train-steps", "30", "--every", "7", "--tests", "3", "--json"]
    status, out, err = _main(argv, capsys)
    assert status == 0 and err == ""
    document = json.loads(out)
    assert (document["train_steps"], document["every"], document["tests"]) == (30, 7, 3)
    assert document["states"] == 2
    assert document == json.loads(
        json.dumps(goal.run(2, train_steps=30, every=7, tests=3, workers=1))
    )


@pytest.mark.parametrize(
    "name, files",
    [
        ("actuator", ["actuator-curves.png", "actuator-frozen.png"]),
        ("arithmetic", ["arithmetic-curves.png", "arithmetic-frozen.png"]),
        ("representation", ["representation-curves.png", "representation-frozen.png"]),
    ],
)
def test_plot_writes_the_figures(name, files, tmp_path, short, capsys):
    status, out, err = _main([name, "--count", "1", "--plot", str(tmp_path)], capsys)
    assert status == 0 and err == ""
    assert sorted(p.name for p in tmp_path.iterdir()) == files
    assert all(p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" for p in tmp_path.iterdir())


def test_goal_plot(tmp_path, capsys):
    argv = ["goal", "--count", "1", "--train-steps", "5", "--tests", "1", "--plot", str(tmp_path)]
    status, _, err = _main(argv, capsys)
    assert status == 0 and err == ""
    assert [p.name for p in tmp_path.iterdir()] == ["goal-distance.png"]


def test_plot_into_a_file_is_refused_before_the_run(tmp_path, capsys):
    target = tmp_path / "f"
    target.write_text("")
    status, out, err = _main(["actuator", "--count", "1", "--plot", str(target)], capsys)
    assert status == 2 and out == ""
    assert err == f"asn experiment actuator: --plot {target} is a file, not a folder\n"


def test_plot_without_matplotlib_is_one_line(tmp_path, monkeypatch, capsys):
    from asn import plots

    def missing():
        raise plots.MissingExtra("matplotlib is missing: pip install 'asn[plot]'")

    monkeypatch.setattr(plots, "check_matplotlib", missing)
    status, out, err = _main(["arithmetic", "--count", "1", "--plot", str(tmp_path)], capsys)
    assert status == 2 and out == ""
    assert err == "asn experiment arithmetic: matplotlib is missing: pip install 'asn[plot]'\n"


def test_a_figure_that_cannot_be_written_is_one_line(tmp_path, monkeypatch, short, capsys):
    from asn import plots
    from asn.files import FileWriteError

    def refuse(fig, path):
        raise FileWriteError(path, "disk full")

    monkeypatch.setattr(plots, "save_png", refuse)
    status, out, err = _main(["actuator", "--count", "1", "--plot", str(tmp_path)], capsys)
    assert status == 1 and out == ""
    assert err == (
        f"asn experiment actuator: cannot write {tmp_path / 'actuator-curves.png'}: disk full\n"
    )


@pytest.mark.parametrize("error", [ValueError("bad value"), ValueError("no RND states to run")])
def test_library_errors_are_one_line(error, monkeypatch, capsys):
    def fail(*args, **kwargs):
        raise error

    _patch(monkeypatch, actuator, "run", fail)
    status, out, err = _main(["actuator", "--count", "1"], capsys)
    assert status == 1 and out == ""
    assert err == f"asn experiment actuator: {error}\n"


def test_the_job_gets_count_chunk_and_workers(monkeypatch, capsys):
    seen = {}

    def fake(count, **job):
        seen.update(job, count=count)
        return {
            "experiment": "arithmetic",
            "states": count,
            "session": {"learn_steps": [1]},
            "rows": [],
            "paired": {
                "float_closer": 0.5,
                "float_farther": 0.5,
                "level": 0.0,
                "learned_difference": {"median": 0.0},
            },
            "curves": {},
        }

    _patch(monkeypatch, arithmetic, "run", fake)
    status, out, _ = _main(["arithmetic", "--count", "5", "--chunk", "3"], capsys)
    assert status == 0
    assert seen["count"] == 5 and seen["chunk"] == 3 and seen["workers"] == 1
    assert seen["executor"] is None and callable(seen["progress"])
    assert out.startswith("fixed point against float64 on Appendix A's task, 5 RND states")


# -- the figures, from a hand-made document -----------------------------------------------


def _names(name):
    return {
        key: name for key in ("mode", "actuator", "arithmetic", "encoder", "network", "condition")
    }


def _document():
    return {
        "states": 2048,
        "curves": {
            "a": {"every": 50, "q25": [1.0, 2.0], "median": [3.0, 4.0], "q75": [5.0, 6.0]},
            "b": {"every": 10, "q25": [0.5], "median": [7.0], "q75": [9.0]},
        },
        "rows": [
            {
                **_names("a"),
                "frozen_distance": {"q25": 1.0, "median": 2.0, "q75": 4.0},
            },
            {
                **_names("b"),
                "goal": [1, 2, 3],
                "distance": {"q25": 5.0, "median": 6.0, "q75": 9.0},
            },
        ],
    }


def test_curves_figure():
    fig = plots.curves_figure(_document(), "things")
    (ax,) = fig.axes
    lines = ax.get_lines()
    assert [line.get_label() for line in lines] == ["a", "b"]
    assert lines[0].get_xdata().tolist() == [50, 100]
    assert lines[0].get_ydata().tolist() == [3.0, 4.0]
    assert lines[1].get_xdata().tolist() == [10]
    assert [line.get_color() for line in lines] == ["C0", "C1"]
    assert len(ax.collections) == 2  # the quartiles, shaded
    assert ax.get_yscale() == "symlog"
    assert ax.get_title() == "things, 2,048 RND states"
    assert ax.get_xlabel() == "learning step"
    assert ax.get_ylabel() == "distance to the goal (median, quartiles)"
    assert [t.get_text() for t in ax.get_legend().get_texts()] == ["a", "b"]


@pytest.mark.parametrize("count", [2, 10, 11, 15, 20, 24])
def test_every_curve_has_its_own_colour_and_neighbours_differ_in_style(count):
    curves = {
        str(k): {"every": 1, "q25": [0.0], "median": [1.0], "q75": [2.0]} for k in range(count)
    }
    fig = plots.curves_figure({"states": 1, "curves": curves}, "t")
    lines = fig.axes[0].get_lines()
    pairs = [(line.get_color(), line.get_linestyle()) for line in lines]
    assert len(set(pairs)) == count
    if count <= 20:
        assert len({colour for colour, _ in pairs}) == count
    if count > 10:
        assert all(a[1] != b[1] for a, b in zip(pairs, pairs[1:], strict=False))


def test_the_curves_legend_is_outside_the_axes_and_steps_are_integers():
    fig = plots.curves_figure(_document(), "things")
    (ax,) = fig.axes
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    FigureCanvasAgg(fig).draw()
    legend = ax.get_legend().get_window_extent()
    assert legend.x0 >= ax.get_window_extent().x1  # right of the axes: it covers no curve
    assert all(float(t).is_integer() for t in ax.get_xticks())


def test_frozen_figure():
    fig = plots.frozen_figure(_document(), "mode", "things")
    (ax,) = fig.axes
    bars = ax.patches
    assert [b.get_width() for b in bars] == [2.0, 6.0]  # the medians, every row
    # each bar says its arithmetic (here "a" and "b", as _names gives every key)
    assert [t.get_text() for t in ax.get_yticklabels()] == ["a, a", "b @ (1, 2, 3), b"]
    assert ax.yaxis_inverted()
    assert ax.get_title() == "things, 2,048 RND states"
    assert ax.get_xlabel() == (
        "final distance, frozen (median; bars: quartiles); C 100, the listing's, in every row"
    )
    (errors,) = [c for c in ax.containers if hasattr(c, "lines") and c.lines[2]]
    segments = errors.lines[2][0].get_segments()
    assert [(s[0][0], s[1][0]) for s in segments] == [(1.0, 4.0), (5.0, 9.0)]


@pytest.mark.parametrize(
    "module, names",
    [
        (actuator, ["actuator-curves.png", "actuator-frozen.png"]),
        (arithmetic, ["arithmetic-curves.png", "arithmetic-frozen.png"]),
        (representation, ["representation-curves.png", "representation-frozen.png"]),
        (critic, ["critic-curves.png", "critic-frozen.png"]),
        (goal, ["goal-distance.png"]),
    ],
)
def test_figure_names_and_titles(module, names):
    figures = getattr(plots, module.EXPERIMENT.figures)(_document())
    assert list(figures) == names
    titles = {n: _title(f) for n, f in figures.items()}
    assert all(t.endswith(", 2,048 RND states") for t in titles.values())
    assert len(set(titles.values())) == 1


# -- the options every experiment shares -------------------------------------------------

SHARED = [
    "--count",
    "--rnds",
    "--arithmetic",
    "--wide",
    "--json",
    "--plot",
    "--workers",
    "--no-progress",
    "--chunk",
    "--scheduler",
]


@pytest.mark.parametrize(
    "name", ["goal", "actuator", "representation", "arithmetic", "critic", "layers"]
)
def test_every_experiment_takes_the_shared_options(name, capsys):
    with pytest.raises(SystemExit) as exit:
        experiment.main([name, "--help"])
    assert exit.value.code == 0
    told = capsys.readouterr().out
    assert [option for option in SHARED if option not in told] == []


def test_no_experiment_named_is_a_usage_error(capsys):
    assert experiment.main([]) == 2
    out, err = capsys.readouterr()
    assert out == "" and err.startswith("usage: asn experiment NAME")
    assert experiment.main(["--help"]) == 0
    assert capsys.readouterr().out.startswith("usage: asn experiment NAME")


def test_rnds_and_count_exclude_each_other(capsys):
    with pytest.raises(SystemExit) as exit:
        experiment.main(["actuator", "--count", "2", "--rnds", "1-3"])
    assert exit.value.code == 2
    assert "not allowed with argument" in capsys.readouterr().err


def _fake(seen, name="arithmetic"):
    def fake(count, arithmetic="both", **job):
        seen.update(job, count=count, arithmetic=arithmetic)
        return {
            "experiment": name,
            "states": len(common.states(count)),
            "session": {"learn_steps": [1]},
            "rows": [],
            "paired": {
                "float_closer": 0.5,
                "float_farther": 0.5,
                "level": 0.0,
                "learned_difference": {"median": 0.0},
            },
            "curves": {},
        }

    return fake


# (argv, what the library is given): --rnds as the states, --arithmetic only when asked
SHARED_REACH = [
    (["--rnds", "3-5,9"], {"count": [3, 4, 5, 9]}),
    (["--count", "7"], {"count": 7}),
    (["--count", "7", "--arithmetic", "float"], {"count": 7, "arithmetic": "float"}),
]


@pytest.mark.parametrize("argv, want", SHARED_REACH)
def test_the_shared_options_reach_the_library(argv, want, monkeypatch, capsys):
    seen = {}
    _patch(monkeypatch, arithmetic, "run", _fake(seen))
    status, _, err = _main(["arithmetic", *argv], capsys)
    assert status == 0 and err == ""
    count = seen["count"]
    assert (count.tolist() if hasattr(count, "tolist") else count) == want["count"]
    assert seen["arithmetic"] == want.get("arithmetic", "both")  # the library's default


def test_a_float_run_of_a_fixed_point_only_experiment_is_refused(monkeypatch, capsys):
    seen = {}

    def fixed_only(count, *, executor, workers, chunk, progress):
        seen["ran"] = True
        return {}

    _patch(monkeypatch, arithmetic, "run", fixed_only)
    status, out, err = _main(["arithmetic", "--count", "1", "--arithmetic", "float"], capsys)
    assert status == 2 and out == "" and seen == {}
    assert err == (
        "asn experiment arithmetic: --arithmetic float: this experiment runs in fixed point only\n"
    )
    _patch(monkeypatch, arithmetic, "run", lambda count, **job: _fake({})(count, **job))
    assert (
        command_common.shared_options(
            command_common.argparse.Namespace(arithmetic="fixed"), fixed_only
        )
        == {}
    )


def test_wide_reaches_a_table_that_has_a_long_form(monkeypatch, capsys):
    told = []
    _patch(monkeypatch, arithmetic, "run", _fake({}))
    _patch(monkeypatch, arithmetic, "table", lambda d, wide=False: told.append(wide) or "t\n")
    assert _main(["arithmetic", "--count", "1", "--wide"], capsys)[:2] == (0, "t\n")
    assert _main(["arithmetic", "--count", "1"], capsys)[:2] == (0, "t\n")
    assert told == [True, False]
    _patch(monkeypatch, arithmetic, "table", lambda d: "short\n")
    assert _main(["arithmetic", "--count", "1", "--wide"], capsys)[:2] == (0, "short\n")


def test_plot_makes_the_folder_and_tells_each_path(tmp_path, short, capsys):
    folder = tmp_path / "new" / "figures"
    status, out, err = _main(
        ["actuator", "--count", "1", "--arithmetic", "fixed", "--plot", str(folder)], capsys
    )
    assert status == 0 and err == ""
    assert out.endswith(
        f"wrote {folder / 'actuator-curves.png'}\nwrote {folder / 'actuator-frozen.png'}\n"
    )
    status, out, err = _main(
        ["actuator", "--count", "1", "--arithmetic", "fixed", "--plot", str(folder), "--json"],
        capsys,
    )
    assert status == 0 and json.loads(out)["experiment"] == "actuator"
    assert (
        err == f"wrote {folder / 'actuator-curves.png'}\nwrote {folder / 'actuator-frozen.png'}\n"
    )


def test_a_folder_that_cannot_be_made_is_one_line(tmp_path, capsys):
    blocker = tmp_path / "file"
    blocker.write_text("")
    status, out, err = _main(["actuator", "--count", "1", "--plot", str(blocker / "sub")], capsys)
    assert status == 2 and out == ""
    assert (
        err
        == f"asn experiment actuator: cannot make the folder {blocker / 'sub'}: Not a directory\n"
    )


# (done, total machine-steps, states) -> what the bar is told: states of the count
IN_STATES = [
    ((0, 1000), 8, (0, 8)),
    ((500, 1000), 8, (4, 8)),
    ((999, 1000), 8, (7, 8)),
    ((1000, 1000), 8, (8, 8)),
    ((0, 0), 3, (0, 3)),
]


@pytest.mark.parametrize("told, count, want", IN_STATES)
def test_the_bar_counts_states(told, count, want):
    heard = []
    command_common.in_states(lambda *a: heard.append(a), count)(*told)
    assert heard == [want]


# -- what a run does not show: defaults, bounds, folders, figure axes --------------------
# `asn experiment NAME`, the parts a run does not show: the critic's and the
# layers' documented defaults, each bounded option's edges, a folder --plot
# cannot write into, and the figures' size, scale and axes drawn from
# hand-made documents. Parsing and drawing only: nothing here runs an
# experiment.

pytest.importorskip("matplotlib")


def _parse(module, argv):
    parser = Parser(prog="asn experiment x")
    module.add_arguments(parser)
    return parser.parse_args(argv)


# the defaults the docs state ("1,024 RND states by default", "256 RND states by
# default ... --episodes 20 --episode-steps 500 are the defaults")
@pytest.mark.parametrize(
    "module, want",
    [
        (critic_command, {"count": 1024}),
        (layers_command, {"count": 256, "episodes": 20, "episode_steps": 500}),
    ],
)
def test_documented_defaults_of_the_critic_and_layers(module, want):
    args = _parse(module, [])
    assert {k: getattr(args, k) for k in want} == want
    assert args.chunk == common.DEFAULT_CHUNK and args.plot is None and args.json is None


# each bounded option: its two edges accepted, one past each refused
BOUNDS = [
    (goal_command, "--tests", "tests", 1, 100),
    (layers_command, "--episodes", "episodes", 1, 1000),
    (layers_command, "--episode-steps", "episode_steps", 1, 100000),
]


@pytest.mark.parametrize("module, option, dest, low, high", BOUNDS)
def test_the_edges_of_each_bounded_option(module, option, dest, low, high, capsys):
    assert getattr(_parse(module, [option, str(low)]), dest) == low
    assert getattr(_parse(module, [option, str(high)]), dest) == high
    for outside in (low - 1, high + 1):
        with pytest.raises(SystemExit) as exit:
            _parse(module, [option, str(outside)])
        assert exit.value.code == 2
        assert (
            f"argument {option}: must be {low}..{high}, got '{outside}'" in capsys.readouterr().err
        )


# -- a folder --plot cannot write into -------------------------------------------------
# (the tests may run as root, whom os.access never refuses: the check is faked)


@pytest.mark.parametrize("refused", [os.W_OK, os.X_OK])
def test_a_folder_without_write_or_search_permission_is_refused(
    refused, tmp_path, monkeypatch, capsys
):
    asked = []

    def access(path, mode):
        asked.append(mode)
        return not mode & refused

    monkeypatch.setattr(command_common.os, "access", access)
    status = experiment.main(
        ["actuator", "--count", "1", "--workers", "1", "--no-progress", "--plot", str(tmp_path)]
    )
    out, err = capsys.readouterr()
    assert status == 2 and out == ""
    assert err == f"asn experiment actuator: cannot write figures into {tmp_path}: not writable\n"
    assert asked == [os.W_OK | os.X_OK]
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize(
    "name", ["goal", "actuator", "representation", "arithmetic", "critic", "layers"]
)
def test_each_command_returns_the_refusal_status(name, tmp_path, capsys):
    target = tmp_path / "f"
    target.write_text("")
    status = experiment.main(
        [name, "--count", "1", "--workers", "1", "--no-progress", "--plot", str(target)]
    )
    out, err = capsys.readouterr()
    assert status == 2 and out == ""
    assert err == f"asn experiment {name}: --plot {target} is a file, not a folder\n"


# -- the figures' size and scale ----------------------------------------------------------


def _curves():
    return {"states": 3, "curves": {"a": {"every": 5, "q25": [0.0], "median": [1.0], "q75": [2.0]}}}


def _rows():
    return {
        "states": 3,
        "rows": [
            {"network": "a", "built": True, "distance": {"q25": 1.0, "median": 2.0, "q75": 3.0}}
        ],
    }


def test_every_figure_is_8_by_4_5_inches():
    figures = [
        plots.curves_figure(_curves(), "t"),
        plots.frozen_figure(_rows(), "network", "t"),
        plots.reached_figure(_reached()),
    ]
    assert [tuple(f.get_size_inches()) for f in figures] == [(8.0, 4.5)] * 3


def test_the_curves_are_linear_within_one_of_zero():
    ax = plots.curves_figure(_curves(), "t").axes[0]
    assert ax.yaxis.get_transform().linthresh == 1


# -- the layers' reached figure, from a hand-made document --------------------------------


def _reached():
    return {
        "states": 4096,
        "episode_steps": 500,
        "radius": 2.5,
        "rows": [
            {"network": "one layer", "reached_by_episode": [0.25, 0.5, 0.75]},
            {"network": "two layers", "reached_by_episode": [0.0, 1.0, 1.0]},
        ],
    }


def test_the_reached_figure():
    (ax,) = plots.reached_figure(_reached()).axes
    lines = ax.get_lines()
    assert [line.get_label() for line in lines] == ["one layer", "two layers"]
    assert [line.get_xdata().tolist() for line in lines] == [[1, 2, 3], [1, 2, 3]]
    assert [line.get_ydata().tolist() for line in lines] == [[0.25, 0.5, 0.75], [0.0, 1.0, 1.0]]
    assert lines[0].get_color() != lines[1].get_color()
    assert [line.get_marker() for line in lines] == ["o", "o"]
    assert ax.get_ylim() == (0.0, 1.0)
    assert ax.get_xlabel() == "episode (500 learning steps each)"
    assert ax.get_ylabel() == "share within 2.5 of the goal"
    assert ax.get_title() == "the obstacle task, 4,096 RND states"
    assert [t.get_text() for t in ax.get_legend().get_texts()] == ["one layer", "two layers"]


@pytest.mark.parametrize("count", [12, 24])
def test_the_reached_lines_have_each_their_colour_and_integer_ticks(count):
    rows = [
        {
            "network": str(k),
            "arithmetic": "float" if k % 2 else "fixed",
            "reached_by_episode": [0.5, 0.25, 0.75],
        }
        for k in range(count)
    ]
    fig = plots.reached_figure({**_reached(), "rows": rows})
    (ax,) = fig.axes
    colours = [tuple(line.get_color()) for line in ax.get_lines()]
    assert len(set(colours)) == count
    assert [line.get_linestyle() for line in ax.get_lines()][:2] == ["-", "--"]
    assert [line.get_label() for line in ax.get_lines()][:2] == ["0, fixed", "1, float"]
    fig.canvas.draw()
    ticks = [t for t in ax.get_xticks() if 1 <= t <= 3]
    assert ticks and all(float(t).is_integer() for t in ticks)
    legend = ax.get_legend()
    assert legend.get_bbox_to_anchor().x0 > ax.get_window_extent().x1 - 1  # outside the axes


def test_the_layers_figures_are_named_and_titled():
    document = {
        **_reached(),
        "rows": [
            {**row, "built": True, "distance": {"q25": 1.0, "median": 2.0, "q75": 3.0}}
            for row in _reached()["rows"]
        ],
    }
    figures = plots.layers_figures(document)
    assert list(figures) == ["layers-reached.png", "layers-frozen.png"]
    frozen = figures["layers-frozen.png"].axes[0]
    assert frozen.get_title() == "the obstacle task, 4,096 RND states"
    assert [t.get_text() for t in frozen.get_yticklabels()] == ["one layer", "two layers"]


# -- each experiment's figure titles and row names ----------------------------------------


def _title(fig) -> str:
    """A figure's title: its one axes', or over small multiples the figure's own."""
    return fig.get_suptitle() or fig.axes[0].get_title()


def _frozen_document(key):
    return {
        "states": 7,
        "curves": {"x": _curves()["curves"]["a"]},
        "rows": [
            {key: "x", "built": True, "frozen_distance": {"q25": 1.0, "median": 2.0, "q75": 3.0}}
        ],
    }


@pytest.mark.parametrize(
    "name, key, title",
    [
        ("actuator", "actuator", "actuator modes"),
        ("representation", "encoder", "ramps, boxes and tiles"),
        ("arithmetic", "arithmetic", "fixed point against float64"),
        ("critic", "condition", "infrequent evaluation and the critic"),
        ("goal", "network", "distance to unseen goals"),
    ],
)
def test_each_figure_is_titled_and_its_rows_named_by_its_key(name, key, title):
    record = importlib.import_module(f"asn.experiments.{name}").EXPERIMENT
    figures = getattr(plots, record.figures)(_frozen_document(key))
    assert {_title(f) for f in figures.values()} == {f"{title}, 7 RND states"}
    frozen = [f for n, f in figures.items() if n != f"{name}-curves.png"]
    assert [t.get_text() for f in frozen for t in f.axes[0].get_yticklabels()] == ["x"]


def test_the_representation_curves_pair_a_hue_per_encoder():
    rows = [
        {"encoder": "ramps", "scale": "as given", "arithmetic": "fixed"},
        {"encoder": "boxes 4", "scale": "as given", "arithmetic": "fixed"},
        {"encoder": "boxes 4", "scale": "scaled", "arithmetic": "fixed"},
        {"encoder": "ramps", "scale": "as given", "arithmetic": "float"},
    ]
    got = plots.representation_styles({"rows": rows})
    colours = [c for c, _ in got]
    assert [s for _, s in got] == ["-", "-", "--", ":"]
    assert colours[0] == colours[3] and len(set(colours[:3])) == 3
    curves = {str(k): {"every": 1, "q25": [0.0], "median": [1.0], "q75": [2.0]} for k in range(4)}
    fig = plots.curves_figure({"states": 1, "curves": curves}, "t", got)
    assert [(l.get_color(), l.get_linestyle()) for l in fig.axes[0].get_lines()] == got
