"""`asn experiment pole` as a user meets it: the shared options, the tables, the figure,
and the compiled kernel's fallback."""

import json

import numpy as np
import pytest

from asn.commands import experiment as experiment_command
from asn.experiments import pole as ex
from asn.experiments.measures import share_interval
from asn.pole import kernel as pole_kernel
from asn.pole import runs as pole_runs

TINY = ["pole", "--trials", "6", "--cap", "300"]


def _json(capsys, argv):
    assert experiment_command.main(argv + ["--json"]) == 0
    return json.loads(capsys.readouterr().out)


def test_count_is_the_runs_and_runs_is_its_other_name(capsys):
    by_count = _json(capsys, TINY + ["--count", "3"])
    assert by_count == _json(capsys, TINY + ["--runs", "3"])
    assert by_count["runs"] == 3 and by_count["seeds"] == [0, 1, 2]


def test_defaults_are_thirty_runs_of_a_hundred_trials_in_both_arithmetics():
    from asn.commands.experiments import pole as command
    from asn.commands.parser import Parser

    parser = Parser(prog="asn experiment pole")
    command.add_arguments(parser)
    args = parser.parse_args([])
    assert (args.count, args.trials, args.cap, args.arithmetic) == (30, 100, 500_000, "both")
    assert args.workers is None and args.no_progress is False


def test_workers_and_no_progress_change_nothing_in_the_results(capsys):
    first = _json(capsys, TINY + ["--count", "3", "--arithmetic", "float"])
    again = _json(capsys, TINY + ["--count", "3", "--arithmetic", "float", "--workers", "1"])
    quiet = _json(capsys, TINY + ["--count", "3", "--arithmetic", "float", "--no-progress"])
    assert first == again == quiet


def test_progress_counts_every_run_of_every_condition():
    calls = []
    ex.experiment(["ase", "q"], 2, 3, 0, 100, progress=lambda d, t: calls.append((d, t)))
    assert calls == [(d, 6) for d in range(1, 7)]  # ase float, ase fixed, q: 2 runs each


def test_progress_counts_the_runs_of_every_task():
    pytest.importorskip("gymnasium")
    calls = []
    tasks = ["bsa83", "gym"]
    ex.experiment(["random"], 2, 2, 0, 100, tasks, progress=lambda d, t: calls.append((d, t)))
    assert calls == [(1, 4), (2, 4), (4, 4)]  # the gym task's lanes end together


@pytest.mark.parametrize(
    "argv",
    [["--count", "0"], ["--runs", "0"], ["--workers", "0"], ["--arithmetic", "double"]],
)
def test_bad_shared_options_say_so_in_one_line(argv, capsys):
    with pytest.raises(SystemExit) as stop:
        experiment_command.main(TINY + argv)
    assert stop.value.code == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err


def test_the_tables_fit_80_columns_and_quote_the_paper(capsys):
    assert experiment_command.main(TINY + ["--count", "3"]) == 0
    out = capsys.readouterr().out
    assert max(len(line) for line in out.splitlines()) <= 80
    flat = " ".join(out.split())
    assert "p. 843: \"Runs consisted of 100 trials unless the run's duration exceeded" in flat
    assert "500 000 time steps" in flat
    assert 'p. 844, the text (not in Fig. 4): "We simulated the control problem' in flat
    assert 'p. 843: "Almost all runs of the ASE/ACE system' in flat
    # 3 runs of 6 trials under a 300-step cap: the paper's statements, no figures beside
    assert "beside ours: not comparable, 3 runs of 6 trials, run cap 300;" in flat
    assert "; here " not in flat
    # the figure's readings are ours, not the paper's words: never in quotes
    assert "p. 843, Fig. 4, as we read it: the ASE/ACE mean of 10 runs" in flat
    assert "as we read it: the boxes system's mean ends near the 7,000 tick" in flat
    assert "scored as BSA83 score: a run ends after 300 steps in all" in flat
    assert "perfect" in out and "trial of 300" in out
    head = "float against fixed unpaired (they share no noise):\n"
    first = out.split(head)[1].splitlines()[0]
    assert first.startswith("  ase-ace float vs ase float: longer in ")
    assert "of 3 runs (p = " in first
    unpaired = " ".join(out.split(head)[1].split())
    assert "ase-ace float less ase-ace fixed: " in unpaired and "Mann-Whitney p = " in unpaired


@pytest.mark.parametrize(
    "runs, trials, cap, shown",
    [
        (10, 100, 500_000, True),
        (30, 100, 500_000, True),
        (2, 100, 500_000, False),
        (10, 20, 500_000, False),
        (10, 100, 10_000, False),
    ],
)
def test_only_figures_at_the_paper_s_sizes_stand_beside_it(capsys, runs, trials, cap, shown):
    document = _json(capsys, TINY + ["--count", "3"])
    document["runs"], document["trials"] = runs, trials
    document["tasks"]["bsa83"]["cap"] = cap
    assert ex.comparable(document, document["tasks"]["bsa83"]) is shown
    flat = " ".join(ex.format_table(document).split())
    assert ("not comparable" in flat) is not shown
    if shown:
        alone = flat.split('shown by the boxes system."; here ')[1]
        assert alone.startswith("float peak bin ") and " fixed peak bin " in alone


def test_the_table_s_figures_are_the_json_s(capsys):
    document = _json(capsys, TINY + ["--count", "3", "--arithmetic", "float"])
    text = ex.format_table(document)
    row = document["tasks"]["bsa83"]["conditions"][0]
    line = next(s for s in text.splitlines() if s.startswith("ase-ace float") and "(" in s)
    peak = row["run_cap"]["peak_bin"]
    assert f"{peak['value']:,.0f} ({peak['interval'][0]:,.0f}-" in line
    cut = row["run_cap"]["cut_by_cap"]
    low, high = cut["interval"]
    assert f"{round(cut['value'] * 3)}/3 [{low:.2f}, {high:.2f}]" in line
    # the share's interval is exact: Clopper-Pearson at the 3 runs
    assert [low, high] == pytest.approx(list(share_interval(round(cut["value"] * 3), 3)))
    assert row["independence"] == {"n": 3, "n_effective": 3.0, "noise": "a generator per run"}


def test_the_bsa83_panel_is_on_a_log_axis_with_whole_trials(capsys):
    pytest.importorskip("matplotlib")
    from asn import plots

    document = _json(capsys, ["pole", "--trials", "23", "--cap", "300", "--count", "2"])
    fig = plots.pole_figure(document)
    (ax,) = fig.axes
    assert ax.get_yscale() == "log"
    fig.canvas.draw()
    ticks = [t for t in ax.get_xticks() if ax.get_xlim()[0] <= t <= ax.get_xlim()[1]]
    assert ticks and all(float(t).is_integer() for t in ticks)
    lines = [line for line in ax.get_lines() if not line.get_label().startswith("perfect")]
    colours = [line.get_color() for line in lines]
    assert len(set(colours)) == len(colours) == 6
    assert lines[0].get_xdata().tolist() == [5, 10, 15, 20, 23]


def test_an_impossible_experiment_is_refused_before_any_run():
    calls = []
    with pytest.raises(ex.ExperimentError, match="unknown learner 'nope'"):
        ex.experiment(["ase", "nope"], 2, 3, 0, 100, progress=lambda d, t: calls.append(d))
    with pytest.raises(ex.ExperimentError, match="unknown task 'mujoco'"):
        ex.experiment(["ase"], 2, 3, 0, 100, ["bsa83", "mujoco"], progress=calls.append)
    assert calls == []


@pytest.mark.parametrize("runs, trials, cap", [(0, 3, 10), (1, 0, 10), (1, 3, 0)])
def test_the_compiled_path_refuses_an_impossible_run(runs, trials, cap):
    with pytest.raises(ex.ExperimentError, match="at least 1"):
        pole_kernel.run_compiled("ase", list(range(runs)), trials, cap)


def test_without_the_kernel_the_numpy_lanes_run(monkeypatch):
    expected = pole_runs.run_batch("ase-ace", [0, 1], 8, 400)
    monkeypatch.setattr(pole_kernel, "load", lambda: None)
    finished = []
    assert (
        pole_runs.run("ase-ace", [0, 1], 8, 400, done=lambda: finished.append(1)) == expected
    ).all()
    assert finished == [1, 1]
    with pytest.raises(ex.ExperimentError, match="compiled pole kernel is not built"):
        pole_kernel.run_compiled("ase-ace", [0], 8, 400)


@pytest.mark.skipif(pole_kernel.load() is None, reason="the extension is not built")
def test_with_the_kernel_run_takes_the_compiled_path(monkeypatch):
    compiled = pole_kernel._compiled_run
    seen = []

    def counted(lib, code, learner, seed, trials, cap):
        seen.append(seed)
        return compiled(lib, code, learner, seed, trials, cap)

    monkeypatch.setattr(pole_kernel, "_compiled_run", counted)
    lengths = pole_runs.run("ase-ace", [3, 1], 5, 300, workers=1)
    assert seen == [3, 1]
    assert (lengths == pole_runs.run_batch("ase-ace", [3, 1], 5, 300)).all()


@pytest.mark.skipif(pole_kernel.load() is None, reason="the extension is not built")
@pytest.mark.parametrize("workers", [1, 3])
def test_the_kernel_s_runs_land_in_their_own_rows_whatever_the_threads(workers):
    seeds = [4, 0, 9, 2]
    together = pole_kernel.run_compiled("ase-ace", seeds, 12, 3000, workers=workers)
    alone = np.stack([pole_kernel.run_compiled("ase-ace", [s], 12, 3000)[0] for s in seeds])
    assert (together == alone).all()
    assert (together == pole_runs.run_batch("ase-ace", seeds, 12, 3000)).all()


@pytest.mark.parametrize(
    "bins, marks",
    [
        (20, [0, 4, 8, 12, 16, 19]),
        (10, [0, 2, 4, 6, 8, 9]),
        (7, [0, 1, 2, 4, 5, 6]),
        (2, [0, 1]),
        (1, [0]),
    ],
)
def test_the_curve_table_prints_six_bins_first_and_last_among_them(bins, marks):
    assert ex._marks(bins) == marks


def test_the_gym_table_says_how_its_trials_end(capsys):
    pytest.importorskip("gymnasium")
    argv = ["pole", "--count", "2", "--trials", "3", "--task", "gym", "--arithmetic", "float"]
    assert experiment_command.main(argv) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[:2] == [
        "pole, Gymnasium's CartPole-v1: 2 runs x 3 trials, seeds 0-1",
        "each trial truncated at 500 steps, as the environment does",
    ]
    head = lines.index("perfect              500") + 2
    assert lines[head].endswith("runs with a trial of 500 (95%)")
    assert lines[head + 1].startswith("ase-ace float") and lines[head + 1].endswith("]")
