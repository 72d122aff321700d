"""`--noise lcg|independent`: the float runs' noise, from the command to the JSON.

Offered exactly where the library's run takes `noise`; the float runs draw
it, fixed point keeps the listing's RND; the JSON records it; the default
is the listing's, every figure as before.
"""

import importlib
import inspect
import json

import pytest

from asn.census import Session
from asn.commands import experiment
from asn.core.config import Config
from asn.experiments import arithmetic
from asn.experiments.common import in_arithmetics, with_noise
from asn.experiments.registry import EXPERIMENTS

COMMANDS = [e.name for e in EXPERIMENTS if e.name not in ("pole", "gantry")]


@pytest.fixture
def short(monkeypatch):
    monkeypatch.setattr(arithmetic, "SESSION", Session(learn_steps=(10, 20), frozen_steps=8))
    monkeypatch.setattr(arithmetic, "CURVE_EVERY", 10)


def _json(argv, capsys):
    status = experiment.main([*argv, "--workers", "1", "--no-progress", "--json"])
    out, err = capsys.readouterr()
    assert (status, err) == (0, ""), err
    return json.loads(out)


@pytest.mark.parametrize("name", COMMANDS)
def test_noise_is_offered_where_the_library_takes_it(name, capsys):
    library = importlib.import_module(f"asn.experiments.{name}")
    with pytest.raises(SystemExit):
        experiment.main([name, "--help"])
    offered = "--noise" in capsys.readouterr().out
    assert offered == ("noise" in inspect.signature(library.run).parameters)


def test_the_arithmetic_experiment_takes_it():
    assert "noise" in inspect.signature(arithmetic.run).parameters


def test_the_json_records_the_noise_and_only_float_draws_it(short, capsys):
    argv = ["arithmetic", "--rnds", "45974,1,2"]
    listing = _json(argv, capsys)
    told = _json([*argv, "--noise", "lcg"], capsys)
    streams = _json([*argv, "--noise", "independent"], capsys)
    assert (listing["noise"], told["noise"], streams["noise"]) == ("lcg", "lcg", "independent")
    assert told["rows"] == listing["rows"]
    fixed, floating = ({row["arithmetic"]: row for row in d["rows"]} for d in (listing, streams))
    assert fixed["fixed"] == floating["fixed"]
    assert fixed["float"] != floating["float"]


def test_the_table_says_the_float_runs_draw_streams(short):
    document = arithmetic.run([45974, 1], noise="independent", workers=1)
    assert "float's noise: a stream per run" in arithmetic.format_table(document)
    assert "stream" not in arithmetic.format_table(arithmetic.run([45974, 1], workers=1))


def test_a_bad_noise_is_one_line(capsys):
    with pytest.raises(SystemExit) as done:
        experiment.main(["arithmetic", "--noise", "numpy", "--no-progress"])
    err = capsys.readouterr().err
    assert done.value.code == 2 and err.count("\n") == 1 and "invalid choice: 'numpy'" in err


@pytest.mark.parametrize(
    "config, noise, drawn",
    [
        (Config(arithmetic="float"), "independent", "independent"),
        (Config(arithmetic="float"), "lcg", "lcg"),
        (Config(), "independent", "lcg"),
        (Config(arithmetic="float", noise="independent"), "lcg", "lcg"),
    ],
)
def test_with_noise(config, noise, drawn):
    assert with_noise(config, noise).noise == drawn


def test_with_noise_refuses_another_name():
    with pytest.raises(ValueError, match="^noise must be lcg or independent, not 'numpy'$"):
        with_noise(Config(arithmetic="float"), "numpy")


def test_in_arithmetics_gives_the_float_ones_the_noise():
    pairs = in_arithmetics([Config(), Config(joints=2)], "both", "independent")
    assert [(a, c.noise) for a, c in pairs] == [
        ("fixed", "lcg"),
        ("fixed", "lcg"),
        ("float", "independent"),
        ("float", "independent"),
    ]
    assert [c for _, c in in_arithmetics([Config()], "both")] == [
        Config(),
        Config(arithmetic="float"),
    ]


SAID = "float's noise: a stream per run (--noise independent)"


@pytest.mark.parametrize(
    "name, rnds, changed",
    [
        ("actuator", "45974,1,2", any),
        ("critic", "45974,1,2", any),
        ("representation", "45974,1,2,3", all),  # every float row: 4 states, 16 goals
    ],
)
def test_the_command_takes_it_and_says_so_under_its_table(name, rnds, changed, monkeypatch, capsys):
    library = importlib.import_module(f"asn.experiments.{name}")
    monkeypatch.setattr(library, "SESSION", Session(learn_steps=(10, 20), frozen_steps=8))
    monkeypatch.setattr(library, "CURVE_EVERY", 10)
    argv = [name, "--rnds", rnds, "--arithmetic", "both"]
    listing = _json(argv, capsys)
    streams = _json([*argv, "--noise", "independent"], capsys)
    assert (listing["noise"], streams["noise"]) == ("lcg", "independent")
    pairs = list(zip(listing["rows"], streams["rows"], strict=True))
    assert all(a == b for a, b in pairs if a["arithmetic"] == "fixed")
    assert changed(a != b for a, b in pairs if a["arithmetic"] == "float")
    table = library.format_table(streams)
    assert table.endswith("\n") and table.splitlines()[-1].startswith(SAID)
    assert SAID not in library.format_table(listing)


def test_the_goal_experiment_takes_it_for_its_networks_and_its_rewarded_share():
    from asn.experiments import goal

    sizes = dict(train_steps=20, every=10, tests=1, test_steps=goal.TAIL, workers=1)
    listing = goal.run([45974, 1, 2], arithmetic="both", **sizes)
    streams = goal.run([45974, 1, 2], arithmetic="both", noise="independent", **sizes)
    assert (listing["noise"], streams["noise"]) == ("lcg", "independent")
    pairs = list(zip(listing["rows"], streams["rows"], strict=True))
    assert all(a == b for a, b in pairs if a["arithmetic"] == "fixed")
    assert any(a != b for a, b in pairs if a["arithmetic"] == "float")
    shares = [{r["arithmetic"]: r for r in d["goal_only"]["rows"]} for d in (listing, streams)]
    assert shares[0]["fixed"] == shares[1]["fixed"]
    assert shares[0]["float"] != shares[1]["float"]
    assert SAID in goal.format_table(streams) and SAID not in goal.format_table(listing)


def test_the_rewarded_share_draws_the_noise_it_is_given():
    from asn.experiments import rewarded

    session = Session(learn_steps=(300,), frozen_steps=8)
    states = [45974, 1, 2, 3, 4, 5, 6, 7]
    runs = [
        rewarded.run_rewarded(states, "float", session, noise=n) for n in ("lcg", "independent")
    ]
    again = rewarded.run_rewarded(states, "float", session, noise="independent")
    assert runs[1]["rewarded"].tolist() == again["rewarded"].tolist()
    assert runs[0]["first"].tolist() != runs[1]["first"].tolist()
    assert (
        rewarded.run_rewarded(states, "float", session)["first"].tolist()
        == runs[0]["first"].tolist()
    )
    with pytest.raises(ValueError, match="noise"):
        rewarded.run_rewarded(states, "float", session, noise="white")
