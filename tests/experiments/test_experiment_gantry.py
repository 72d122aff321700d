"""`asn experiment gantry`: the gantry against the crude arm, on a tiny sample.

The tests that run the gantry need MuJoCo and skip without it; the
arguments' checks and the table run everywhere.
"""

import importlib.util
import json
import math
import os
import sys

import numpy as np
import pytest

from asn.census import APPENDIX_A, spread_states
from asn.census import run_session as census_session
from asn.commands.experiment import main
from asn.core.plant import CartesianManipulator
from asn.experiments import gantry as lab

if not os.environ.get("DISPLAY"):
    os.environ.setdefault("MUJOCO_GL", "egl")
needs_mujoco = pytest.mark.skipif(
    importlib.util.find_spec("mujoco") is None, reason="the gantry needs mujoco"
)

SMALL = APPENDIX_A.replace(learn_steps=(100, 200))
RNDS = [45974, 29590]  # 29590's frozen runs oscillate after 200 steps
SETTLES = (0.1, 0.02, 0.005)  # tracks; lags; lags and runs beyond the travel


@pytest.fixture(scope="module")
def result():
    runs, told = {}, []
    document = lab.experiment(
        RNDS,
        SETTLES,
        session=SMALL,
        keep=runs,
        progress=lambda done, total: told.append((done, total)),
    )
    assert told == [(2, 8), (4, 8), (6, 8), (8, 8)]  # runs: 2 states a task on 4 plants
    return document, runs


# -- the runs compared ---------------------------------------------------------------
@pytest.mark.parametrize(
    "a, b, step",
    [
        ([(1, 1, 1), (2, 2, 2)], [(1, 1, 1), (2, 2, 2)], None),
        ([(1, 1, 1), (2, 2, 2)], [(1, 1, 1), (2, 2, 3)], 2),
        ([(0, 1, 1), (2, 2, 2)], [(1, 1, 1), (2, 2, 2)], 1),
    ],
)
def test_the_first_divergence(a, b, step):
    assert lab.Run(0, learning=a).divergence(lab.Run(0, learning=b)) == step


@pytest.mark.parametrize(
    "changes, same",
    [
        ({}, True),
        ({"learning": [(9, 9, 9)]}, False),
        ({"frozen": [[(0, 0, 1)]]}, False),
        ({"weights": [[1]]}, False),
        ({"refused": "step 3: beyond"}, False),
    ],
)
def test_a_run_equals_another_only_in_everything(changes, same):
    base = dict(rnd=7, learning=[(1, 2, 3)], frozen=[[(0, 0, 0)]], weights=[[0]])
    assert lab.Run(**base).same_as(lab.Run(**{**base, **changes})) is same
    assert lab.Run(**{**base, **changes}).same_as(lab.Run(**base)) is same


def test_between_learning_and_the_frozen_runs():
    seen = []
    session = SMALL.replace(learn_steps=(30,), frozen_steps=8)
    arm = CartesianManipulator()
    run = lab.run_session(45974, arm, session, between=lambda: seen.append(arm.sense()))
    assert seen == [run.learning[-1]]  # once: after learning, before MOVE-TO
    assert run.learning[-1] != session.frozen_starts[0]
    assert run.refused is None and len(run.frozen) == 5


def test_the_sample_is_the_census_spread_with_45974():
    assert lab.sample(4) == spread_states(4).tolist() == [13206, 29590, 45974, 62358]
    assert 45974 in lab.sample(lab.COUNT) and len(lab.sample(lab.COUNT)) == lab.COUNT


# -- the experiment -----------------------------------------------------------------------
@needs_mujoco
def test_the_shape_of_the_result(result):
    document, runs = result
    assert document["rnds"] == RNDS and document["runs"] == 2
    assert [e["settle"] for e in document["gantry"]] == list(SETTLES)
    for figures in [document["crude"]] + document["gantry"][:2]:
        assert [e["steps"] for e in figures["learn"]] == [100, 200]
        assert [f["start"] for f in figures["frozen"]] == [list(s) for s in SMALL.frozen_starts]
        assert all(len(f["ends"]) == 2 and len(f["periods"]) == 2 for f in figures["frozen"])
    assert set(runs) == {"crude", *SETTLES}
    assert [len(r.learning) for r in runs["crude"]] == [200, 200]
    assert [len(path) for path in runs[0.1][0].frozen] == [100] * 5
    assert json.loads(json.dumps(document)) == document


@needs_mujoco
def test_the_crude_arm_learns_as_the_census_says(result):
    census = census_session(RNDS, SMALL)  # the batch engine, not Machine
    crude = result[0]["crude"]
    for row, entry in enumerate(crude["learn"]):
        distances = np.sqrt(census["payoff"][row])
        assert entry["median"] == pytest.approx(float(np.median(distances)))
        assert entry["max"] == pytest.approx(float(distances.max()))
    for f, entry in enumerate(crude["frozen"]):
        assert entry["ends"] == census["frozen_end"][f].tolist()
        assert entry["periods"] == census["frozen_period"][f].tolist()
        assert entry["stopped"] == int((census["frozen_period"][f] == 1).sum())
    assert sum(f["periods"].count(2) for f in crude["frozen"]) == 5  # 29590 oscillates
    assert [r.weights for r in result[1]["crude"]] == census["weights"].tolist()


@needs_mujoco
def test_with_the_default_settling_the_gantry_runs_as_the_crude_arm(result):
    document, runs = result
    slow = document["gantry"][0]
    assert slow["equal"] == 2 and slow["lag_steps"] == slow["lagging_runs"] == 0
    assert slow["diverged"] == 0 and slow["first_divergence"] is None
    assert slow["median_divergence"] is None and slow["frozen_ends_equal"] == 10
    assert slow["learn"] == document["crude"]["learn"] and slow["refused"] == []
    assert runs[0.1][1].learning == runs["crude"][1].learning


@needs_mujoco
def test_a_short_settling_time_lags_and_diverges(result):
    document, runs = result
    fast = document["gantry"][1]
    lags = [r.lag for r in runs[0.02]]
    assert fast["refused"] == [] and fast["equal"] == 0
    assert fast["lag_steps"] == sum(lags) > 0
    assert fast["lagging_runs"] == sum(lag > 0 for lag in lags) == 2
    steps = [g.divergence(c) for g, c in zip(runs[0.02], runs["crude"])]
    assert fast["diverged"] == 2 and fast["first_divergence"] == min(steps)
    assert fast["median_divergence"] == sum(steps) / 2
    same = sum(
        g.frozen[f][-1] == c.frozen[f][-1]
        for g, c in zip(runs[0.02], runs["crude"])
        for f in range(5)
    )
    assert fast["frozen_ends_equal"] == same < 10


@needs_mujoco
def test_the_gantry_lags_only_where_the_encoders_leave_the_set_points():
    from asn.plants.gantry import Gantry

    g = Gantry(settle=0.004)
    run = lab.run_session(45974, g, SMALL.replace(learn_steps=(20,), frozen_steps=8))
    assert run.refused is None and 0 < run.lag <= 20 + 5 * 8
    assert lab.Run(0).lag == 0 and lab._lagging(g) == (list(g.sense()) != g.setpoint)
    assert not lab._lagging(CartesianManipulator())


@needs_mujoco
def test_the_experiment_is_deterministic(result):
    from asn.plants.gantry import Gantry

    again = lab.run_session(RNDS[0], Gantry(settle=0.02), SMALL)
    assert again == result[1][0.02][0]


@needs_mujoco
def test_a_set_point_beyond_the_travel_ends_the_run_and_counts_nowhere(result):
    document, runs = result
    entry = document["gantry"][2]
    assert [r["rnd"] for r in entry["refused"]] == RNDS
    for refused, run in zip(entry["refused"], runs[0.005]):
        assert refused["why"] == run.refused
        step, word = refused["why"].split(": ")[:2]
        assert refused["why"].endswith("is beyond the travel of +-150 counts; refused")
        done = len(run.learning) + sum(len(path) for path in run.frozen)
        assert word == "gantry" and step == f"step {done + 1}"
    assert entry["equal"] == entry["diverged"] == entry["lag_steps"] == 0
    assert entry["learn"][0]["median"] is None and entry["learn"][0]["max"] is None
    assert entry["frozen"][0]["ends"] == [] and document["crude"]["frozen"][0]["ends"]


@pytest.mark.parametrize(
    "rnds, settles, message",
    [
        ([], (0.1,), "no RND states"),
        ([1], (), "settling times must be positive"),
        ([1], (0.1, 0.0), "settling times must be positive"),
        ([1], (float("nan"),), "settling times must be positive"),
    ],
)
def test_bad_experiments_are_refused(rnds, settles, message):
    with pytest.raises(ValueError, match=message):
        lab.experiment(rnds, settles)


# -- the table -------------------------------------------------------------------------------
def _figures(median, stopped):
    return {
        "learn": [{"steps": 1000, "median": median, "max": 9.0}],
        "frozen": [
            {
                "start": [1, 2, 3],
                "median": 1.0,
                "stopped": stopped,
                "periods": [2],
                "ends": [[3, 4, 0]],
            }
        ],
    }


def test_the_table():
    document = {
        "runs": 1,
        "crude": _figures(2.25, 1),
        "gantry": [
            {
                "settle": 0.005,
                **_figures(None, 0),
                "equal": 3,
                "lag_steps": 1234,
                "diverged": 2,
                "first_divergence": 17,
                "refused": [{"rnd": 1, "why": "x"}],
            },
            {
                "settle": 0.1,
                **_figures(7.0, 1),
                "equal": 1,
                "lag_steps": 0,
                "diverged": 0,
                "first_divergence": None,
                "refused": [],
            },
        ],
    }
    lines = lab.format_experiment(document).splitlines()
    assert lines[0].startswith("The 1982 session from 1 RND states:")
    assert lines[-4:] == [
        "plant           d@1000  frozen  stop  equal    lag  div  first  refused",
        "crude arm          2.2     5.0     1      -      -    -      -        -",
        "gantry 0.005 s       -     5.0     0      3   1234    2     17        1",
        "gantry 0.1 s       7.0     5.0     1      1      0    0      -        0",
    ]


# -- the command ---------------------------------------------------------------------------------
@pytest.mark.parametrize(
    "argv, message",
    [
        (["--count", "0"], "argument --count: must be 1..65536, got '0'"),
        (["--count", "many"], "argument --count: not an integer: 'many'"),
        (["--settle", "0.1,0"], "argument --settle: settling times are seconds in (0, 10]"),
        (["--settle", "soon"], "argument --settle: not seconds: 'soon'"),
        (["--settle", "0.1,,1"], "argument --settle: not seconds"),
        (["--speed"], "unrecognized arguments: --speed"),
        (["--learn-steps", "20,10"], "argument --learn-steps: must increase, got 20 then 10"),
        (["--frozen-steps", "7"], "argument --frozen-steps: must be at least 8, got '7'"),
    ],
)
def test_bad_arguments_are_one_line(argv, message, capsys):
    with pytest.raises(SystemExit) as caught:
        main(["gantry", *argv])
    assert caught.value.code == 2
    err = capsys.readouterr().err
    assert err.startswith("asn experiment gantry: ") and message in err
    assert err.count("\n") == 1


@pytest.mark.parametrize(
    "argv, message",
    [
        (["--plot", "/dev/null/folder"], "cannot make the folder /dev/null/folder: Not a directory"),
        (["--json", "/dev/null/folder/x.json"], "cannot make the folder /dev/null/folder"),
    ],
)
def test_bad_targets_are_one_line_before_anything_runs(argv, message, capsys):
    assert main(["gantry", "--count", "1", *argv]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"asn experiment gantry: {message}") and err.count("\n") == 1


def test_without_mujoco_one_line(monkeypatch, capsys):
    monkeypatch.setitem(sys.modules, "mujoco", None)  # as if not installed
    assert main(["gantry", "--count", "1"]) == 2
    assert capsys.readouterr().err == (
        "asn experiment gantry: the gantry needs MuJoCo: pip install 'asn[gantry]'\n"
    )


@needs_mujoco
def test_the_command_writes_json_and_pictures(tmp_path, capsys):
    target = tmp_path / "gantry.json"
    status = main(
        [
            "gantry",
            "--count",
            "1",
            "--settle",
            "0.1",
            "--no-progress",
            "--learn-steps",
            "50,100",
            "--frozen-steps",
            "20",
            "--json",
            str(target),
            "--plot",
            str(tmp_path),
        ]
    )
    out, err = capsys.readouterr()
    if status == 1 and "cannot render" in err:
        pytest.skip(err.strip())
    assert status == 0 and err == ""
    document = json.loads(target.read_text())
    assert document["rnds"] == [45974] and document["gantry"][0]["equal"] == 1
    assert document["session"] == SMALL.replace(learn_steps=(50, 100), frozen_steps=20).as_dict()
    assert out == lab.format_experiment(document) + f"wrote {target}\n" + (
        f"wrote {tmp_path / 'gantry.png'}\nwrote {tmp_path / 'gantry-trajectory.png'}\n"
    )
    distance = math.sqrt(sum(v * v for v in document["crude"]["frozen"][0]["ends"][0]))
    assert document["crude"]["frozen"][0]["median"] == pytest.approx(distance)
    for name in ("gantry.png", "gantry-trajectory.png"):
        data = (tmp_path / name).read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 5000


@needs_mujoco
def test_json_to_stdout(capsys):
    assert (
        main(["gantry", "--count", "1", "--settle", "0.005", "--json", "--learn-steps", "30"]) == 0
    )
    document = json.loads(capsys.readouterr().out)
    assert document["format"] == "asn-experiment-gantry" and document["runs"] == 1
    assert document["gantry"][0]["settle"] == 0.005 and document["gantry"][0]["equal"] == 0
