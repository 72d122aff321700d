"""The goal-only evaluation's rewarded share (asn.experiments.rewarded): which
states' arms end a learning step in the +100 region, and the figures of it."""

import numpy as np
import pytest

from asn.batch import Batch
from asn.census import APPENDIX_A
from asn.core.evaluation import GOAL_PAYOFF
from asn.experiments import critic, goal, rewarded
from asn.experiments.common import make_batch, options_of, states
from asn.experiments.measures import share_interval

# -- the region, by hand -------------------------------------------------------------

REGION = [
    # (position, goal, radius, in the region)
    ((5, -5, 0), (0, 0, 0), 5, True),  # on the edge, both signs
    ((6, 0, 0), (0, 0, 0), 5, False),
    ((0, 0, -6), (0, 0, 0), 5, False),
    ((45, -25, 15), (40, -30, 20), 5, True),  # about a goal not at 0
    ((0.5, 0, 0), (0, 0, 0), 0, False),  # float positions: exact, not rounded
    ((0, 0, 0), (0, 0, 0), 0, True),
    ((105, 0, 0), (100, 0, 0), 5, True),  # unwrapped, outside the workspace too
]


@pytest.mark.parametrize("position, goal, radius, want", REGION)
def test_the_region_is_every_joint_within_the_radius(position, goal, radius, want):
    assert bool(rewarded.in_region(position, goal, radius)) is want


# four machines over five steps: machine 0 in the region at steps 2 and 3, machine 1
# never (one joint 6 out), machine 2 at step 5 alone, machine 3 at every step
NEAR, OUT, FAR = (1, 2, 3), (6, 0, 0), (50, 50, 50)
PATHS = np.array(
    [
        [FAR, OUT, FAR, NEAR],
        [NEAR, OUT, FAR, NEAR],
        [NEAR, OUT, FAR, NEAR],
        [FAR, OUT, FAR, NEAR],
        [FAR, OUT, NEAR, NEAR],
    ]
)


def test_hand_built_paths_count_their_rewarded_steps_and_the_first():
    assert rewarded.rewarded_steps(PATHS, (0, 0, 0)).tolist() == [2, 0, 1, 5]
    assert rewarded.first_rewarded(PATHS, (0, 0, 0)).tolist() == [2, 0, 5, 1]
    assert rewarded.rewarded_steps(PATHS, (0, 0, 0), radius=6).tolist() == [2, 5, 1, 5]


SUMMARIES = [
    # (rewarded counts, first steps, share, reached, median rewarded, median first)
    ([2, 0, 1, 5], [2, 0, 5, 1], 0.75, 3, 2.0, 2.0),
    ([0, 0], [0, 0], 0.0, 0, None, None),
    ([4, 7], [9, 3], 1.0, 2, 5.5, 6.0),
    ([0, 10, 0, 10, 0, 0], [0, 1, 0, 1999, 0, 0], 1 / 3, 2, 10.0, 1000.0),
]


@pytest.mark.parametrize("counts, first, share, reached, median, first_median", SUMMARIES)
def test_the_summary_of_hand_built_counts(counts, first, share, reached, median, first_median):
    s = rewarded.rewarded_summary(counts, first=first, arithmetic="float")
    assert (s["arithmetic"], s["n"], s["reached"]) == ("float", len(counts), reached)
    assert s["share"] == pytest.approx(share)
    assert s["median_rewarded"] == median and s["median_first"] == first_median
    assert s["mean_rewarded_all"] == pytest.approx(np.mean(counts))
    n = s["n_effective"]
    assert s["interval"] == pytest.approx(list(share_interval(share * n, n)))


@pytest.mark.parametrize(
    "counts, want",
    [([3, 1], [0.1581, 1.0]), ([0, 0], [0.0, 0.8419])],  # 2 of 2, 0 of 2: exact, not [1, 1]
)
def test_exact_intervals_at_two_states(counts, want):
    s = rewarded.rewarded_summary(counts)
    assert s["n_effective"] == 2.0
    assert s["interval"] == pytest.approx(want, abs=1e-4)


def test_no_first_steps_no_median_of_them():
    assert "median_first" not in rewarded.rewarded_summary([1, 0])


# -- a real batch ---------------------------------------------------------------------


def test_an_arm_started_on_the_goal_is_rewarded_from_its_first_step():
    # from 0 0 0 the arm is at most 3 away after 3 steps: in the region at each
    session = APPENDIX_A.replace(start=(0, 0, 0), learn_steps=(3,))
    got = rewarded.run_rewarded([7, 45974], session=session)
    assert got["rnd"].tolist() == [7, 45974]
    assert got["rewarded"].tolist() == [3, 3] and got["first"].tolist() == [1, 1]


def test_an_arm_too_far_to_get_there_is_never_rewarded():
    # from 50 50 50, 40 steps of at most one unit a joint stop 5 units short
    session = APPENDIX_A.replace(start=(50, 50, 50), learn_steps=(40,))
    got = rewarded.run_rewarded([7, 45974, 100], session=session, arithmetic="float")
    assert got["rewarded"].tolist() == [0, 0, 0] and got["first"].tolist() == [0, 0, 0]


@pytest.mark.parametrize("arithmetic", ["fixed", "float"])
def test_the_rewarded_steps_are_the_steps_whose_r_is_plus_100(arithmetic, monkeypatch):
    # the same learning phase recorded by the engine's own R: +100 exactly where counted
    monkeypatch.setattr(rewarded, "PIECE", 70)  # pieces that do not divide the steps
    rnds = states(32)
    session = APPENDIX_A.replace(learn_steps=(400,))
    got = rewarded.run_rewarded(rnds, arithmetic, session)
    config = rewarded.GOAL_ONLY.replace(arithmetic=arithmetic)
    b = make_batch(rnds, config)
    r = b.steps(400, every=1, record=("reinforcement",))["reinforcement"]
    plus = r == GOAL_PAYOFF
    assert got["rewarded"].tolist() == plus.sum(axis=0).tolist()
    first = np.where(plus.any(axis=0), plus.argmax(axis=0) + 1, 0)
    assert got["first"].tolist() == first.tolist()
    assert 0 < (got["rewarded"] > 0).sum() < len(rnds)  # some states reach it, some do not


def test_the_schedule_is_the_critic_experiments_goal_only_row():
    assert rewarded.GOAL_ONLY == critic.CONDITIONS["goal only"]
    assert rewarded.RADIUS == critic.RADIUS
    assert options_of(rewarded.GOAL_ONLY) == {"evaluation": "goal"}  # radius 5, the default
    assert rewarded.GOAL_ONLY.goal_radius == 5
    assert isinstance(make_batch([1], rewarded.GOAL_ONLY), Batch)


# -- the document and its lines -------------------------------------------------------


def test_the_share_over_states_in_both_arithmetics_and_the_chunks_do_not_matter():
    session = APPENDIX_A.replace(learn_steps=(300,))
    whole = rewarded.rewarded_share(16, session=session, workers=1)
    cut = rewarded.rewarded_share(16, session=session, workers=1, chunk=5)
    assert whole == cut
    assert (whole["learn_steps"], whole["radius"], whole["start"]) == (300, 5, [10, 10, 10])
    assert [row["arithmetic"] for row in whole["rows"]] == ["fixed", "float"]
    fixed = rewarded.run_rewarded(states(16), "fixed", session)
    assert whole["rows"][0] == rewarded.rewarded_summary(
        fixed["rewarded"], fixed["rnd"], "fixed", fixed["first"]
    )


def test_a_list_of_states_and_one_arithmetic():
    session = APPENDIX_A.replace(start=(0, 0, 0), learn_steps=(2,))
    found = rewarded.rewarded_share([3, 9], arithmetic="float", session=session, workers=1)
    [row] = found["rows"]
    assert (row["arithmetic"], row["share"], row["reached"], row["n"]) == ("float", 1.0, 2, 2)
    assert row["median_rewarded"] == 2.0 and row["median_first"] == 1.0


LINE = (
    'goal-only evaluation (the critic\'s "goal only" row), rewarded share: the states '
    "whose arm ends a learning step within 5 of the goal on every joint (R = +100) in the "
    "2,000 steps: fixed 54% [33%, 75%] of 4,096 states (24 effective), a median 9 rewarded "
    "steps among them, the first a median 133 steps in; float 0% [0%, 16%] of 20 states "
    "(20 effective), no step rewarded"
)


def test_the_lines_say_each_arithmetic():
    document = {
        "learn_steps": 2000,
        "radius": 5,
        "rows": [
            {
                "arithmetic": "fixed",
                "share": 0.5437,
                "interval": [0.3288, 0.7473],
                "n": 4096,
                "n_effective": 23.7,
                "median_rewarded": 9.0,
                "median_first": 133.0,
            },
            {
                "arithmetic": "float",
                "share": 0.0,
                "interval": [0.0, 0.1611],
                "n": 20,
                "n_effective": 20.0,
                "median_rewarded": None,
                "median_first": None,
            },
        ],
    }
    assert rewarded.format_lines(document) == [LINE]


def test_the_goal_experiment_carries_the_rewarded_share():
    document = goal.run(2, train_steps=1, every=1, tests=1, workers=1, arithmetic="float")
    found = document["goal_only"]
    assert [row["arithmetic"] for row in found["rows"]] == ["float"]
    assert found["rows"][0]["n"] == 2 and found["learn_steps"] == APPENDIX_A.learn_steps[-1]
    want = rewarded.rewarded_share(2, arithmetic="float", workers=1)
    assert found == want
    table = goal.format_table(document)
    assert "goal-only evaluation" in table and "float" in table.split("goal-only")[1]
    assert all(len(line) <= 80 for line in table.splitlines())
    del document["goal_only"]
    assert "goal-only" not in goal.format_table(document)  # earlier JSON files still print


def test_every_learning_step_is_counted_to_the_last_checkpoint(monkeypatch):
    # pieces of 3 over 5 steps (3, then 2), to the last of two checkpoints; from the
    # goal with radius 10 every step is in the region, so each state counts all 5
    monkeypatch.setattr(rewarded, "PIECE", 3)
    session = APPENDIX_A.replace(start=(0, 0, 0), learn_steps=(2, 5))
    got = rewarded.run_rewarded([7, 45974], session=session, radius=10)
    assert got["rewarded"].tolist() == [5, 5] and got["first"].tolist() == [1, 1]
    told = []
    found = rewarded.rewarded_share(
        [7, 45974], session=session, radius=10, workers=1, progress=lambda *a: told.append(a)
    )
    assert told[-1] == (20, 20)  # 2 states x 5 steps x 2 arithmetics, machine-steps
    assert (found["learn_steps"], found["radius"]) == (5, 10)
    assert [row["median_rewarded"] for row in found["rows"]] == [5.0, 5.0]
