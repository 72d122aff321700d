"""The critic experiment's declared resolution sweep (`--sweep`), small and short.

The payoff critic on 20, 50, 100 and 200 boxes per joint: the document's
"sweep" rows carry n, n_effective, the intervals and the paired difference
from "every 10", as the main rows do; "boxes 20" is the main table's row;
the table prints one sweep table per arithmetic; without --sweep nothing
of it runs.
"""

import json

import pytest

from asn.census import Session
from asn.commands.experiment import main as experiment_main
from asn.core.config import Config
from asn.experiments import critic

SHORT = Session(learn_steps=(20, 40), frozen_steps=10)
PAYOFF = dict(evaluation="every", eval_every=10, critic=True, critic_kind="payoff")


@pytest.fixture(autouse=True)
def short_session(monkeypatch):
    monkeypatch.setattr(critic, "SESSION", SHORT)
    monkeypatch.setattr(critic, "CURVE_EVERY", 10)


def test_the_sweep_is_declared():
    assert critic.SWEEP == (20, 50, 100, 200)
    assert critic.SWEEP_CONDITIONS == {
        f"every 10 + payoff, boxes {k}": Config(**PAYOFF, critic_encoder="boxes", boxes=k)
        for k in (20, 50, 100, 200)
    }
    first = next(iter(critic.SWEEP_CONDITIONS))
    assert critic.CONDITIONS[first] == critic.SWEEP_CONDITIONS[first]
    assert "--sweep" in (critic.__doc__ or "")


@pytest.fixture(scope="module")
def swept():
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(critic, "SESSION", SHORT)
        patch.setattr(critic, "CURVE_EVERY", 10)
        return critic.run(3, arithmetic="both", sweep=True, workers=1)


def test_the_sweep_rows_carry_what_the_main_rows_do(swept):
    sweep = swept["sweep"]
    names = list(critic.SWEEP_CONDITIONS)
    assert sweep["boxes"] == [20, 50, 100, 200]
    assert [row["condition"] for row in sweep["rows"]] == names + names
    assert [row["arithmetic"] for row in sweep["rows"]] == ["fixed"] * 4 + ["float"] * 4
    for row in sweep["rows"]:
        assert row["built"] and row["distance"]["40"]["n"] == 3
        assert 1 <= row["distance"]["40"]["n_effective"] <= 3
        low, high = row["interval"]["distance"]
        assert low <= row["distance"]["40"]["median"] <= high
        assert set(row["vs_baseline"]) >= {"difference", "interval"}
        assert set(row["vs_control"]) >= {"difference", "interval", "n_effective"}
    main = {(r["condition"], r["arithmetic"]): r for r in swept["rows"]}
    for row in sweep["rows"][:1] + sweep["rows"][4:5]:  # boxes 20: the main table's row
        assert row == main[(row["condition"], row["arithmetic"])]
    assert len(swept["rows"]) == 2 * len(critic.CONDITIONS)
    assert set(swept["curves"]) == {
        f"{n}, {k}" for n in critic.CONDITIONS for k in ("fixed", "float")
    }


def test_each_row_but_the_control_is_paired_with_the_control(swept):
    for row in swept["rows"]:
        assert ("vs_control" in row) == (row["condition"] != critic.CONTROL)
    control = {r["arithmetic"]: r for r in swept["rows"] if r["condition"] == critic.CONTROL}
    baseline = {r["arithmetic"]: r for r in swept["rows"] if r["condition"] == critic.BASELINE}
    for kind in ("fixed", "float"):
        against = baseline[kind]["vs_control"]["difference"]
        assert against == pytest.approx(-control[kind]["vs_baseline"]["difference"])


def test_finer_boxes_are_other_runs(swept):
    """The sweep's rows differ from one another: each ran its own critic."""
    rows = [r for r in swept["sweep"]["rows"] if r["arithmetic"] == "float"]
    outcomes = [json.dumps([r["distance"], r["frozen_distance"]]) for r in rows]
    assert len(set(outcomes)) > 1


def test_the_table_prints_a_sweep_table_per_arithmetic(swept):
    text = critic.format_table(swept)
    titles = [line for line in text.splitlines() if line.startswith("the payoff critic's")]
    assert titles == [
        "the payoff critic's resolution (boxes per joint 20 50 100 200, declared), " + kind
        for kind in ("fixed", "float")
    ]
    lines = text.splitlines()
    start = lines.index(titles[1])
    rows = lines[start + 2 : start + 6]
    assert [line[: critic.NAME].rstrip() for line in rows] == list(critic.SWEEP_CONDITIONS)
    assert max(map(len, lines)) <= 80
    for kind in ("fixed", "float"):  # boxes 20: the main table's line, in its arithmetic
        main = lines.index(
            f"infrequent evaluation and the critic on Appendix A's task, 3 RND states, {kind}"
        )
        sweep = lines.index(titles[0 if kind == "fixed" else 1])
        name = "every 10 + payoff, boxes 20"
        want = next(line for line in lines[main:] if line.startswith(name))
        assert lines[sweep + 2] == want
    plain = {key: value for key, value in swept.items() if key != "sweep"}
    assert "resolution" not in critic.format_table(plain)


def test_the_command_runs_the_sweep_only_when_asked(tmp_path, capsys):
    path = tmp_path / "critic.json"
    argv = ["critic", "--count", "2", "--workers", "1", "--no-progress", "--arithmetic", "float"]
    assert experiment_main([*argv, "--sweep", "--json", str(path)]) == 0
    document = json.loads(path.read_text())
    assert [row["arithmetic"] for row in document["sweep"]["rows"]] == ["float"] * 4
    out = capsys.readouterr().out
    assert "resolution (boxes per joint 20 50 100 200, declared), float" in out
    assert experiment_main(argv) == 0
    assert "resolution" not in capsys.readouterr().out


def test_without_the_sweep_its_conditions_are_not_run(monkeypatch):
    ran = []

    def sessions(configs, rnds, **options):
        ran.append(len(configs))
        return [None] * len(configs)

    monkeypatch.setattr(critic, "sessions", sessions)
    monkeypatch.setattr(critic, "curve_summary", lambda *a: {})
    monkeypatch.setattr(critic, "_row", lambda name, kind, by_name: {"condition": name})
    assert "sweep" not in critic.run(2, arithmetic="float")
    document = critic.run(2, arithmetic="both", sweep=True)
    assert ran == [len(critic.CONDITIONS), 2 * (len(critic.CONDITIONS) + len(critic.SWEEP) - 1)]
    assert len(document["sweep"]["rows"]) == 2 * len(critic.SWEEP)
