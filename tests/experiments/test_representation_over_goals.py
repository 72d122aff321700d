"""Representation's medians bootstrapped over its goals: d@2000 beside the frozen
runs (asn.experiments.representation, asn.experiments.measures.cluster_interval)."""

import numpy as np
import pytest

from asn.experiments import representation
from asn.experiments.common import states
from asn.experiments.measures import cluster_interval

TWO_CODES = (("ramps", {}), ("tiles", {"tilings": 4, "tiles": 5}))


@pytest.fixture(scope="module")
def document():
    # the ramps and the finest tiles (as given and scaled) at 128 states, 16 goals
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(representation, "ENCODINGS", TWO_CODES)
        return representation.run(128, workers=1)


def test_each_row_has_its_d_at_2000_median_over_the_goals(document):
    places = representation.places_of(states(128))
    assert [(r["encoder"], r["c"]) for r in document["rows"]] == [
        ("ramps", 100),
        ("tiles 4x5", 100),
        ("tiles 4x5", 275),
    ]
    for row in document["rows"]:
        found = row["learned_over_goals"]
        assert found["estimate"] == row["distance"]["2000"]["median"]
        assert found["clusters"] == len(np.unique(places)) == 16
        low, high = found["interval"]
        assert low <= found["estimate"] <= high
        assert "frozen_over_goals" in row


def test_over_the_goals_the_interval_is_wider_than_over_the_states(document):
    for row in document["rows"]:
        low, high = row["learned_over_goals"]["interval"]
        state_low, state_high = row["distance"]["2000"]["interval"]
        assert high - low > state_high - state_low, row["encoder"]


def test_the_table_prints_both_intervals_over_the_goals_and_both_orders(document):
    table = representation.format_table(document)
    assert "d@2000 in fixed, 95% interval over the 16 goals (cluster bootstrap): ramps C" in table
    assert "frozen d in fixed, 95% interval over the 16 goals" in table
    assert "most precise first by d@2000 (fixed, C as given" in table
    assert "most precise first by frozen (fixed, C as given" in table
    assert "d<=1 in fixed, exact 95% interval at n_eff: ramps C 100" in table
    assert all(len(line) <= 80 for line in table.splitlines())
    low, high = document["rows"][0]["learned_over_goals"]["interval"]
    learned = " ".join(table.split("frozen d in")[0].split())  # the paragraph, unwrapped
    assert f"ramps C 100 [{low:.2f}, {high:.2f}]" in learned


def test_a_median_over_goals_labels_each_value_by_its_states_goal():
    # two frozen runs of four states at goals 0, 0, 1, 2: labels repeat down the runs
    distances = np.array([[1.0, 2.0, 9.0, 5.0], [1.0, 3.0, 8.0, 6.0]])
    places = np.array([0, 0, 1, 2])
    got = representation._over_goals(distances, places)
    want = cluster_interval(distances, np.array([places, places]), np.median)
    assert got == want and got["clusters"] == 3
    assert representation._over_goals(distances[0], places) == cluster_interval(
        distances[0], places, np.median
    )


def test_earlier_documents_without_the_intervals_still_print(document):
    rows = [
        {k: v for k, v in row.items() if not k.endswith("_over_goals")} for row in document["rows"]
    ]
    table = representation.format_table({**document, "rows": rows})
    assert "over the 16 goals" not in table and "most precise first" in table


def test_each_place_of_the_order_carries_the_sign_test_over_the_goals(document):
    for order in (document["order"], document["order_learned"]):
        for place in order[:-1]:
            if "lower_in" in place:
                k, n = place["lower_in"], place["goals"]
                assert 0 < place["sign_test_p"] <= 1 and n == 16
                if k == n:  # lower at every goal, no ties
                    assert place["sign_test_p"] == 2 / 2**n


def test_rows_without_the_share_interval_print_no_share_line(document):
    rows = [
        {k: v for k, v in row.items() if k != "frozen_within_1_interval"}
        for row in document["rows"]
    ]
    table = representation.format_table({**document, "rows": rows})
    assert "d<=1 in fixed" not in table and "over the 16 goals" in table
    mixed = representation.format_table({**document, "rows": rows[:1] + document["rows"][1:]})
    assert "d<=1 in fixed, exact 95% interval at n_eff: tiles 4x5 C 100" in mixed
