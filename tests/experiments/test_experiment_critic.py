"""`asn experiment critic` on a small count and a short session.

The figures themselves are measured by the command (docs/EXPERIMENTS.md);
here: the table's rows in 80 columns, the JSON with its intervals, paired
tests and bound, a rerun and another executor agree, the conditions'
configurations, and a bad option is one line.
"""

import json

import pytest

from asn.census import Session
from asn.commands.experiment import main as experiment_main
from asn.core.config import Config
from asn.experiments import critic

SHORT = Session(learn_steps=(20, 40), frozen_steps=10)


@pytest.fixture(autouse=True)
def short_session(monkeypatch):
    monkeypatch.setattr(critic, "SESSION", SHORT)
    monkeypatch.setattr(critic, "CURVE_EVERY", 10)


def _run(extra, capsys):
    status = experiment_main(["critic", "--count", "3", "--workers", "1", "--no-progress", *extra])
    out, err = capsys.readouterr()
    return status, out, err


def test_the_command_prints_one_row_per_condition_and_a_rerun_agrees(capsys):
    status, first, err = _run(["--arithmetic", "fixed"], capsys)
    assert status == 0 and err == ""
    lines = first.splitlines()
    conditions = len(critic.CONDITIONS)
    # title, header, the rows, the bound; the paired table (title, header, a row
    # per condition but the baseline); the legend
    assert len(lines) == 2 + conditions + 1 + 2 + conditions - 1 + 3
    assert "3 RND states, fixed" in lines[0]
    rows = lines[2 : 2 + conditions]
    assert [line[: critic.NAME].rstrip() for line in rows] == list(critic.CONDITIONS)
    assert lines[2 + conditions].startswith("perfect controller (bound)")
    assert lines[1].split()[-4:] == ["CI", "n_eff", "frozen", "d", "95%", "CI"][-4:]
    paired = lines[3 + conditions : 3 + 2 * conditions + 1]
    assert paired[0] == "mean d@40 less 'every 10's on the same states (paired):"
    assert paired[1].split() == ["condition", "effect", "95%", "CI", "n_eff", "sign", "p"]
    named = [line[: critic.NAME].rstrip() for line in paired[2:]]
    assert named == [name for name in critic.CONDITIONS if name != critic.BASELINE]
    assert "(not built" not in first
    _, again, _ = _run(["--arithmetic", "fixed"], capsys)
    assert again == first
    experiment_main(
        [
            "critic",
            "--count",
            "3",
            "--workers",
            "2",
            "--chunk",
            "1",
            "--no-progress",
            "--arithmetic",
            "fixed",
        ]
    )
    assert capsys.readouterr().out == first


@pytest.fixture(scope="module")
def both(tmp_path_factory):
    """The command in both arithmetics once, with --json: its table (then the
    file's line), and the document."""
    import contextlib
    import io

    path = tmp_path_factory.mktemp("critic") / "critic.json"
    argv = ["critic", "--count", "3", "--workers", "1", "--no-progress", "--json", str(path)]
    out, err = io.StringIO(), io.StringIO()
    with pytest.MonkeyPatch.context() as patch, contextlib.redirect_stdout(out):
        patch.setattr(critic, "SESSION", SHORT)
        patch.setattr(critic, "CURVE_EVERY", 10)
        with contextlib.redirect_stderr(err):
            status = experiment_main(argv)
    told = out.getvalue()
    assert told.endswith(f"\nwrote {path}\n") and err.getvalue() == ""
    return status, told.removesuffix(f"wrote {path}\n"), path


def test_both_arithmetics_print_two_tables_in_80_columns(both, capsys):
    status, out, _ = both
    titles = [line for line in out.splitlines() if line.startswith("infrequent")]
    assert status == 0 and [t.rsplit(", ", 1)[1] for t in titles] == ["fixed", "float"]
    assert max(map(len, out.splitlines())) <= 80
    _, wide, _ = _run(["--wide"], capsys)
    assert max(map(len, wide.splitlines())) > 80 and out.splitlines()[-3:] == wide.splitlines()[-3:]
    assert "d@20" in wide and "stopped" in wide


def test_the_json_holds_rows_intervals_tests_and_the_bound(both):
    status, _, path = both
    document = json.loads(path.read_text())
    assert status == 0 and document["experiment"] == "critic" and document["states"] == 3
    names = list(critic.CONDITIONS)
    assert [row["condition"] for row in document["rows"]] == names + names
    assert [row["arithmetic"] for row in document["rows"]] == ["fixed"] * 13 + ["float"] * 13
    assert "sweep" not in document  # only with --sweep
    assert all(row["built"] for row in document["rows"])
    for row in document["rows"]:
        low, high = row["interval"]["distance"]
        assert low <= row["distance"]["40"]["median"] <= high
        low, high = row["interval"]["frozen_distance"]
        assert low <= row["frozen_distance"]["median"] <= high
        assert ("p_vs_baseline" in row) == (row["condition"] != critic.BASELINE)
        assert ("vs_baseline" in row) == (row["condition"] != critic.BASELINE)
        assert row["distance"]["40"]["n"] == 3 and 1 <= row["distance"]["40"]["n_effective"] <= 3
    assert set(document["curves"]) == {f"{n}, {k}" for n in names for k in ("fixed", "float")}
    assert all(len(c["median"]) == 4 for c in document["curves"].values())  # 40 steps / 10
    assert (document["every"], document["goal_radius"], document["trace"]) == (10, 5, 90)
    # 10 10 10 in 20 steps: each joint closes 20; frozen: 10 steps from far starts
    assert document["bound"] == {"distance": {"20": 0.0, "40": 0.0}, "frozen_distance": 75.0}


def test_the_bound_counts_the_steps(monkeypatch):
    monkeypatch.setattr(critic, "SESSION", Session(learn_steps=(4, 8), frozen_steps=10))
    bound = critic.bound()
    assert bound["distance"] == {"4": pytest.approx(108**0.5), "8": pytest.approx(12**0.5)}
    assert bound["frozen_distance"] == pytest.approx(
        sorted(sum(max(0, abs(p) - 10) ** 2 for p in s) ** 0.5 for s in SHORT.frozen_starts)[2]
    )


def test_the_plots_are_written(tmp_path, capsys):
    pytest.importorskip("matplotlib")
    status, _, _ = _run(["--plot", str(tmp_path), "--arithmetic", "float"], capsys)
    assert status == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["critic-curves.png", "critic-frozen.png"]


@pytest.mark.parametrize(
    "argv, word",
    [(["--count", "0"], "--count"), (["--arithmetic", "double"], "--arithmetic")],
)
def test_a_bad_option_is_one_line(argv, word, capsys):
    with pytest.raises(SystemExit) as exit:
        experiment_main(["critic", *argv])
    _, err = capsys.readouterr()
    assert exit.value.code == 2 and len(err.strip().splitlines()) == 1 and word in err


def test_a_bad_arithmetic_is_refused_by_the_library():
    with pytest.raises(ValueError, match="arithmetic must be 'fixed', 'float' or 'both'"):
        critic.run(1, arithmetic="double")


def test_the_conditions():
    c = critic.CONDITIONS
    assert c[critic.CONTROL] == Config()
    assert c["1982 + ACE (BSA83)"] == Config(critic=True)
    assert c["every 10 + ACE + traces"] == Config(
        evaluation="every", eval_every=10, critic=True, trace=90
    )
    assert c["every 10 + payoff, boxes 20"] == Config(
        evaluation="every",
        eval_every=10,
        critic=True,
        critic_kind="payoff",
        critic_encoder="boxes",
        boxes=20,
    )
    assert c["every 10 + payoff, tiles"].critic_coding == Config(encoder="tiles")
    assert c["goal only"] == Config(evaluation="goal", goal_radius=5)
    assert c["every 10 + payoff, quadratic"].critic_coding.encoder == "quadratic"
    assert sum(config.critic for config in c.values()) == 9
    assert sum(config.critic_kind == "payoff" for config in c.values()) == 5
    assert sum(config.trace == 90 for config in c.values()) == 4
    assert all(config.arithmetic == "fixed" for config in c.values())
    assert max(map(len, c)) <= critic.NAME - 1
