"""`asn experiment layers`: the fair comparison with its control.

One success measure for every row (the rewarded region: every joint within
GOAL_RADIUS of the goal, the detour objective's +100), on hand-made
positions; the control's budget against the ASN's, computed; and the rows
beside the control (the ASN at its budget, the ASN on its box table) and
the detour without the wall, each run and rerun equal at the smallest sizes.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from asn import Machine
from asn.core.evaluation import Learning
from asn.experiments import layers

# -- the success measure ------------------------------------------------------------


@pytest.mark.parametrize(
    "position, inside",
    [
        ((0, 0, 0), True),
        ((5, 5, 5), True),  # the cube's corner: 8.7 from the goal, outside the ball
        ((-5, -5, -5), True),
        ((5, -5, 0), True),
        ((6, 0, 0), False),  # one past on one joint
        ((0, -6, 0), False),
        ((0, 0, 6), False),
        ((5, 5, 6), False),
        ((5.0, 0.0, 0.0), True),
        ((5.001, 0.0, 0.0), False),
        ((-5.001, 0.0, 0.0), False),
        ((3, 4, 0), True),
        ((100, 0, 0), False),
        ((-32768, 0, 0), False),
    ],
)
def test_the_region_is_every_joint_within_the_goal_radius(position, inside):
    assert bool(layers.rewarded(position)) is inside
    assert (layers.detour_payoff(position) == 100) is inside
    if all(float(p).is_integer() for p in position):
        config = layers.network_config("detour, one layer")
        r = Learning(config).reinforcement(0, 0, 1, tuple(map(int, position)), layers.GOAL)
        assert (r == 100) is inside  # the objective's own +100


def test_the_region_reads_the_last_axis_and_the_goal():
    positions = np.array([[[5, 5, 5], [6, 0, 0]], [[0, 0, 0], [-5, 5, -5]]])
    assert layers.rewarded(positions).tolist() == [[True, False], [True, True]]
    assert layers.rewarded([(16, 10, 10)], goal=(10, 10, 10)).tolist() == [False]
    assert layers.rewarded([(15, 5, 15)], goal=(10, 10, 10)).tolist() == [True]


def test_the_corner_is_in_the_region_and_not_in_the_ball():
    corner = (5, 5, 5)
    assert layers.rewarded(corner) and math.dist(corner, layers.GOAL) > layers.RADIUS


@pytest.mark.parametrize("kind", [layers.QControl, layers.FastQControl])
def test_the_control_scores_by_the_region_and_keeps_the_ball_apart(kind, monkeypatch):
    """Held to the move -1 0 0 from (7, 5, 5): in the region at step 2, never within 5."""
    monkeypatch.setattr(kind, "choose", lambda self, state, epsilon: layers.MOVES.index((-1, 0, 0)))
    control = kind(1)
    control.position = (7, 5, 5)
    reached, first, end, near = control.episode(2, learn=False)
    assert (reached, first, near) == (True, 2, False)
    assert end == pytest.approx(math.dist((5, 5, 5), layers.GOAL))
    control.position = (7, 0, 0)
    assert control.episode(3, learn=False) == (True, 2, 4.0, True)
    control.position = (9, 9, 9)
    assert control.episode(2, learn=False)[:2] == (False, 0)


# -- the budget -----------------------------------------------------------------------


@pytest.mark.parametrize(
    "episodes, steps, control, ratio",
    [(20, 500, 2000, 100.0), (4, 500, 40, 10.0), (2, 40, 3, 1.5), (10, 7, 10, 1.0)],
)
def test_the_budget_ratio_is_the_controls_learning_steps_over_the_asns(
    episodes, steps, control, ratio
):
    assert layers.budget(episodes, steps, control) == {
        "steps": episodes * steps,
        "control_steps": control * steps,
        "ratio": ratio,
    }


def test_the_defaults_give_the_control_100_times_the_asns_steps():
    spent = layers.budget(layers.EPISODES, layers.EPISODE_STEPS, layers.CONTROL_EPISODES)
    assert spent["ratio"] == 100.0 and spent["control_steps"] == 1_000_000
    assert "(100 at the defaults)" in " ".join(layers.__doc__.split())


# -- the rows beside the control, and the detour without a wall -------------------------


def test_the_new_rows_are_configured_as_said():
    no_wall = layers.network_config("detour, one layer, no wall")
    assert no_wall.obstacle is None and no_wall.evaluation == "goal" and no_wall.hidden == 0
    assert no_wall.replace(obstacle=layers.OBSTACLE) == layers.network_config("detour, one layer")
    for row, network in layers.BUDGET_ROWS.items():
        assert layers.network_config(row) == layers.network_config(network)
    table = layers.network_config("Q's table, one layer")
    assert table.encoder == "box-table" and table.inputs == 10650
    assert table.replace(encoder="ramps") == layers.network_config("detour, one layer")
    ace = layers.network_config("Q's table, one layer, ACE", "float")
    assert ace.critic and ace.gamma == 99 and ace.arithmetic == "float"
    assert ace.replace(encoder="ramps") == layers.network_config("detour, one layer, ACE", "float")
    assert layers.CONTROL_ROWS == (*layers.BUDGET_ROWS, *layers.TABLE_ROWS)
    with pytest.raises(ValueError, match="Q's table, one layer, ACE"):
        layers.network_config("Q's table, two layers")


def test_the_table_row_reads_the_controls_box(monkeypatch):
    """The box-table network's X is one input on, the control's q_box of the position."""
    b_config = layers.network_config("Q's table, one layer")
    m = Machine(45974, c=100, std=200, **b_config.to_dict())
    for start in ((60, 0, 0), (26, 41, 0), (3, -4, 5)):
        m.move_to(*start)
        m.step()
        assert [i for i, x in enumerate(m.network.x) if x] == [layers.q_box(start)]


@pytest.fixture(scope="module")
def tiny_runs():
    """The experiment at its smallest with the control and its rows, twice;
    and the two rows beside it run alone."""
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(layers, "FROZEN_STEPS", 2)
        options = {"episodes": 1, "episode_steps": 6, "control_episodes": 2, "workers": 1}
        first = layers.run(3, arithmetic="both", **options)
        again = layers.run(3, arithmetic="both", **options)
        runs = layers.states(3)[: layers.CONTROL_RUNS]
        budget = layers.run_network(runs, "detour, one layer", episodes=2, episode_steps=6)
        table = layers.run_network(runs, "Q's table, one layer", episodes=1, episode_steps=6)
    return first, again, budget, table


def test_the_new_rows_run_and_rerun_equal(tiny_runs):
    first, again, _, _ = tiny_runs
    assert json.dumps(first, sort_keys=True) == json.dumps(again, sort_keys=True)
    names = [(row["network"], row["arithmetic"]) for row in first["control_rows"]]
    assert names == [
        ("Q's budget, one layer", "fixed"),
        ("Q's budget, H=8, ACE", "fixed"),
        ("Q's table, one layer", "fixed"),
        ("Q's table, one layer, ACE", "fixed"),
        ("Q's budget, one layer", "float"),
        ("Q's budget, H=8, ACE", "float"),
    ]
    assert [row["episodes"] for row in first["control_rows"]] == [2, 2, 1, 1, 2, 2]
    assert [row["states"] for row in first["control_rows"]] == [2] * 6
    assert first["control"]["episodes"] == 2 and first["control"]["states"] == 2
    assert [row["network"] for row in first["rows"]][-1] == "detour, one layer, no wall"
    assert first["budget"] == {"steps": 6, "control_steps": 12, "ratio": 2.0}
    assert [row["encoder"] for row in first["control_rows"]][:4] == [
        "ramps",
        "ramps",
        "box-table",
        "box-table",
    ]


def test_the_rows_beside_the_control_are_their_networks_on_its_states(tiny_runs):
    first, _, budget, table = tiny_runs
    beside = {(row["network"], row["arithmetic"]): row for row in first["control_rows"]}
    for name, alone in (("Q's budget, one layer", budget), ("Q's table, one layer", table)):
        row = beside[(name, "fixed")]
        assert row["reached_by_episode"] == alone["reached"].mean(axis=1).tolist()
        assert row["end_last"]["median"] == float(np.median(alone["end"][-1]))
        assert row["distance"]["median"] == float(np.median(alone["frozen_distance"]))
    assert first["control"]["runs"] == layers.states(3)[:2].tolist()


def test_the_table_prints_the_new_rows_in_80_columns(tiny_runs):
    first, _, _, _ = tiny_runs
    text = layers.format_table(first)
    lines = text.splitlines()
    assert max(map(len, lines)) <= 80
    for name in (*layers.CONTROL_ROWS, "detour, one layer, no wall"):
        assert any(line.startswith(name) for line in lines), name
    assert "2 times the ASN's learning" in text and "(12 against 6)" in text
    assert "chosen" in text and "tuning" in text
    assert text.count("Q's table, one layer ") == 1  # fixed only
    row = next(line for line in lines if line.startswith("Q's table, one layer "))
    assert row[layers.NAME :].split()[:2] == ["2", "2"]  # n and n_eff


def test_the_control_and_its_rows_are_left_out_together(monkeypatch):
    monkeypatch.setattr(layers, "FROZEN_STEPS", 1)
    document = layers.run(2, episodes=1, episode_steps=2, control=False, workers=1)
    assert "control" not in document and "control_rows" not in document
    assert "budget" not in document
    text = layers.format_table(document)
    assert "Q's" not in text and "Control:" not in text


def test_the_quick_reports_control_is_small():
    assert layers.EXPERIMENT.quick["control_episodes"] == layers.QUICK_CONTROL_EPISODES == 40


# -- the table's pieces --------------------------------------------------------------


@pytest.mark.parametrize(
    "low, high, text",
    [
        (0.0, 0.034, "[0,3]"),
        (0.158, 1.0, "[16,100]"),
        (0.005, 0.995, "[0,100]"),
        (0.5, 0.5, "[50,50]"),
    ],
)
def test_a_shares_interval_is_in_whole_percent(low, high, text):
    assert layers.percents(low, high) == text


@pytest.mark.parametrize(
    "d, text",
    [(26.25, "26.2"), (999.94, "999.9"), (999.96, "1000.0"), (1000.0, "1000"), (1234.5, "1234")],
)
def test_a_distance_has_one_decimal_below_1000(d, text):
    assert layers.distance_text(d) == text


def test_the_counts_wrap_at_80_columns():
    items = [f"item {k:02d} " + "x" * 20 for k in range(8)]
    lines = layers._wrapped_list(items)
    assert " ".join(lines).replace("; ", ";").replace(" ", "") == (
        ";".join(items).replace(" ", "") + "."
    )
    assert all(len(line) <= 80 for line in lines) and len(lines) == 4  # two items a line
    assert [line[-1] for line in lines] == [";", ";", ";", "."]
    assert layers._wrapped_list(["a" * 38, "b" * 39]) == ["a" * 38 + "; " + "b" * 39 + "."]
    assert layers._wrapped_list(["a" * 38, "b" * 40]) == ["a" * 38 + ";", "b" * 40 + "."]
    assert layers._wrapped_list(["one"]) == ["one."]
    assert layers._wrapped_list(["a" * 90, "b"]) == ["a" * 90 + ";", "b."]


def test_the_rows_beside_the_control_per_arithmetic():
    assert layers._beside(("fixed", "float"), 20, 2000) == [
        ("Q's budget, one layer", "fixed", 2000),
        ("Q's budget, H=8, ACE", "fixed", 2000),
        ("Q's table, one layer", "fixed", 20),
        ("Q's table, one layer, ACE", "fixed", 20),
        ("Q's budget, one layer", "float", 2000),
        ("Q's budget, H=8, ACE", "float", 2000),
    ]
    assert layers._beside(("float",), 3, 7) == [
        ("Q's budget, one layer", "float", 7),
        ("Q's budget, H=8, ACE", "float", 7),
    ]
    task = layers._task("Q's table, one layer", "fixed", 3, 10, np.array([1, 2]))
    assert task.steps == 3 * 10 + 4 * layers.FROZEN_STEPS and task.rnds.tolist() == [1, 2]


def test_the_header_is_80_columns_and_every_name_fits():
    assert len(layers._header(False)) == 80
    names = [*layers.NETWORKS, *layers.CONTROL_ROWS, layers.CONTROL, "perfect controller (bound)"]
    assert max(map(len, names)) == layers.NAME == 28
    assert layers._header(False).index(" n") == layers.NAME + 3  # n right-aligned in 5
