"""The figures: built on a non-interactive backend, written as PNG files."""

import sys

import pytest

from asn.batch.lane1982 import Lane1982
from asn.census import Session, census, run_session
from asn.commands.plot import main as plot_main
from asn.plots import (
    INSTALL_HINT,
    census_distance_figure,
    census_learning_figure,
    learning_figure,
    session_trace,
    trajectory_figure,
    weights_figure,
)

SHORT = Session(learn_steps=(30, 60), frozen_steps=10)


@pytest.fixture(scope="module")
def matplotlib():
    mpl = pytest.importorskip("matplotlib")
    mpl.use("Agg")
    return mpl


@pytest.fixture(scope="module")
def trace():
    return session_trace(45974, SHORT)


def test_the_trace_is_the_session(trace):
    assert trace["positions"].shape == (61, 3)
    assert trace["positions"][0].tolist() == [10, 10, 10]
    assert trace["positions"][1].tolist() == [9, 9, 9]  # Appendix A's step 1
    assert trace["payoff"][:2].tolist() == [300, 243]
    assert len(trace["frozen"]) == 5 and trace["frozen"][0].shape == (11, 3)
    assert trace["frozen"][0][0].tolist() == [50, 20, -70]


@pytest.fixture
def no_stepping(monkeypatch):
    """Batch.steps without the steps: the counts each chunk is told, in a list."""
    told = []
    monkeypatch.setattr(Lane1982, "run", lambda lane, total, every, out, lo, hi: told.append(total))
    return told


LONG = Session(learn_steps=(40000,), frozen_steps=10)


def test_a_long_trace_has_every_step(no_stepping):
    """40,000 learning steps (more than a cell holds) give 40,001 positions."""
    long = session_trace(45974, LONG)
    assert long["positions"].shape == (40001, 3) and long["payoff"].shape == (40001,)
    assert sum(no_stepping) == 40000 + 5 * 10


def test_a_long_trajectory_plots_every_step(matplotlib, no_stepping):
    joint_x = trajectory_figure(session_trace(45974, LONG)).axes[0].lines[0]
    assert len(joint_x.get_xdata()) == 40001


def test_the_trace_is_the_census_session(trace):
    """The trace and the census run the same session: same checkpoints, same ends."""
    result = run_session([45974], SHORT)
    for row, steps in enumerate(SHORT.learn_steps):
        assert trace["positions"][steps].tolist() == result["position"][row, 0].tolist()
    assert trace["weights"].tolist() == result["weights"][0].tolist()
    assert [path[-1].tolist() for path in trace["frozen"]] == result["frozen_end"][:, 0].tolist()


def test_run_figures(matplotlib, trace):
    from matplotlib.figure import Figure

    for fig in (trajectory_figure(trace), learning_figure(trace), weights_figure(trace["weights"])):
        assert isinstance(fig, Figure) and fig.axes
    assert len(trajectory_figure(trace).axes) == 2


def test_census_figures(matplotlib):
    result = census([45974, 1, 2, 3], session=SHORT, curve_every=10, workers=1)
    assert result["curve"].shape == (6, 4)
    for fig in (census_learning_figure(result), census_distance_figure(result)):
        assert fig.axes
    with pytest.raises(ValueError, match="curve_every"):
        census_learning_figure(census([1], session=SHORT, workers=1))


@pytest.mark.parametrize(
    "argv, names",
    [
        (["trajectory", "--learn-steps", "20"], ["trajectory-45974.png"]),
        (["learning", "--rnd", "7", "--learn-steps", "60"], ["learning-7.png"]),
        (["weights", "--learn-steps", "20"], ["weights-45974.png"]),
        (
            [
                "census",
                "--rnds",
                "45974,1",
                "--learn-steps",
                "20",
                "--curve-every",
                "5",
                "--workers",
                "1",
            ],
            ["census-distance.png", "census-learning.png"],
        ),
    ],
)
def test_plot_command_writes_pngs(matplotlib, tmp_path, capsys, argv, names):
    assert plot_main(argv + ["--out", str(tmp_path / "figs")]) == 0
    written = sorted(p.name for p in (tmp_path / "figs").iterdir())
    assert written == names
    for name in names:
        assert (tmp_path / "figs" / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert capsys.readouterr().out.count(".png") == len(names)


def test_without_matplotlib_one_clear_line(monkeypatch, tmp_path, capsys):
    for name in list(sys.modules):
        if name == "matplotlib" or name.startswith("matplotlib."):
            monkeypatch.delitem(sys.modules, name)
    monkeypatch.setitem(sys.modules, "matplotlib", None)
    assert plot_main(["weights", "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert err == f"asn plot: {INSTALL_HINT}\n"
    assert INSTALL_HINT == "matplotlib is not installed: pip install 'asn[plot]'"
    assert not list(tmp_path.iterdir())


def test_help(capsys):
    with pytest.raises(SystemExit) as exit_info:
        plot_main(["--help"])
    assert exit_info.value.code == 0
    assert "trajectory" in capsys.readouterr().out


def _frozen_document(medians):
    rows = [
        {"actuator": f"mode {i}", "arithmetic": "fixed", "frozen_distance": _spread(m)}
        for i, m in enumerate(medians)
    ]
    return {"states": 4, "rows": rows}


def _spread(median):
    return {"median": median, "q25": median * 0.9, "q75": median * 1.1}


@pytest.mark.parametrize(
    "medians, scale",
    [
        ((1.6, 3.0, 491.0), "symlog"),  # the wrapped fixed-point acceleration beside the rest
        ((1.6, 3.0, 7.0), "linear"),
        ((0.0, 0.0, 0.0), "linear"),
        ((0.5, 27.0), "linear"),  # under 30 times the unit below which the axis is linear
        ((0.5, 30.0), "symlog"),
    ],
)
def test_frozen_bars_spanning_thirty_times_get_a_log_axis(matplotlib, medians, scale):
    from asn.plots import frozen_figure

    ax = frozen_figure(_frozen_document(medians), "actuator", "actuator modes").axes[0]
    assert ax.get_xscale() == scale
    assert ("log axis past 1" in ax.get_xlabel()) == (scale == "symlog")
