"""Every headline figure of the experiments carries its n, its n_effective
and the interval computed with it: a table over the registry's records
(layers and gantry aside: their rows are another module's)."""

import pytest

from asn.census import Session
from asn.experiments import actuator, arithmetic, critic, representation
from asn.experiments.registry import named

SHORT = Session(learn_steps=(10, 20), frozen_steps=8)

SIZES = {
    "goal": {"count": 4, "train_steps": 20, "every": 10, "tests": 2, "test_steps": 20},
    "representation": {"count": 4},
    "critic": {"count": 4},
    "actuator": {"count": 4},
    "arithmetic": {"count": 4},
    "pole": {"runs": 3, "trials": 6, "cap": 100},
}


def _figures(name: str, document: dict) -> list[dict]:
    """The headline figures of one experiment's JSON, each a dict that must
    hold n_effective (and n, and an interval)."""
    rows = document["rows"] if "rows" in document else []
    if name == "goal":
        return [r["distance"] for r in rows] + document["compared"]
    if name == "representation":
        return [r["frozen_distance"] for r in rows] + [r["distance"]["20"] for r in rows]
    if name == "critic":
        return [r["distance"]["20"] for r in rows] + [
            r["vs_baseline"] for r in rows if r["condition"] != critic.BASELINE
        ]
    if name == "actuator":
        return [r["frozen_distance"] for r in rows] + list(document["differences"].values())
    if name == "arithmetic":
        paired = document["paired"]
        return [r["frozen_distance"] for r in rows] + [paired["learned"], paired["frozen"]]
    if name == "pole":
        conditions = document["tasks"]["bsa83"]["conditions"]
        return [
            {**c["independence"], "interval": c["run_cap"]["peak_bin"]["interval"]}
            for c in conditions
        ]
    raise AssertionError(name)


@pytest.fixture
def short(monkeypatch):
    for module in (actuator, arithmetic, critic, representation):
        monkeypatch.setattr(module, "SESSION", SHORT)
        monkeypatch.setattr(module, "CURVE_EVERY", 10)


@pytest.mark.parametrize("name", list(SIZES))
def test_every_headline_figure_gives_n_n_effective_and_its_interval(name, short):
    record = named(name)
    sizes = SIZES[name]
    document = record.run(**sizes) if name == "pole" else record.run(**sizes, workers=1)
    figures = _figures(name, document)
    assert figures
    n = sizes.get("count", sizes.get("runs"))
    for figure in figures:
        assert figure["n"] == n
        assert 1 <= figure["n_effective"] <= n
        low, high = figure["interval"]
        assert low <= high
    table = record.table(document)
    assert "n_eff" in table or "effective" in table


@pytest.mark.parametrize(
    "name, shares",
    [
        ("goal", lambda d: [(r["within_5"], r["within_5_interval"]) for r in d["rows"]]),
        (
            "arithmetic",
            lambda d: [(d["paired"]["float_closer"], d["paired"]["float_closer_interval"])],
        ),
    ],
)
def test_the_shares_have_exact_intervals_that_never_collapse(name, shares, short):
    sizes = SIZES[name]
    document = named(name).run(**sizes, workers=1)
    for value, (low, high) in shares(document):
        assert low <= value <= high and high - low > 0.1  # 4 states: never [p, p]
