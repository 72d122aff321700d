"""BSA83's scoring of a pole run: the run cap, the paper's padding, bins of five trials,
the trial-cap measure, and the figures and comparisons built on them."""

import numpy as np
import pytest

from asn.experiments import pole as ex
from asn.pole import runs as pole_runs
from asn.pole import scoring

# (trials as simulated, trials scored, run cap, scored, the trial the cap cut)
RUN_CAP = [
    # the brief's example: trial 3 has run 50,000 steps when the run's total
    # reaches 500,000, less than trial 2's 250,000, so 250,000 fills the rest
    ([200_000, 250_000, 100_000], 5, 500_000, [200_000, 250_000] + [250_000] * 3, 3),
    # the interrupted trial ran longer than the one before: its own steps fill
    ([100, 200, 900], 5, 1000, [100, 200, 700, 700, 700], 3),
    # only the trial immediately before counts, not a longer one earlier
    ([500, 100, 900], 4, 700, [500, 100, 100, 100], 3),
    # equal: either rule gives the same
    ([100, 300, 900], 4, 700, [100, 300, 300, 300], 3),
    # interrupted in the first trial: nothing before it, its steps fill
    ([600_000], 3, 500_000, [500_000] * 3, 1),
    ([500_000, 500_000], 3, 500_000, [500_000] * 3, 2),
    # a trial ending on the cap's very step is complete; the next one is cut at 0
    ([400, 600, 50], 4, 1000, [400, 600, 600, 600], 3),
    # total under the cap: every trial as run, none cut
    ([30, 40, 50], 3, 1000, [30, 40, 50], None),
    ([30, 40, 50, 9999], 3, 120, [30, 40, 50], None),
    # only the first `trials` trials count, even when later ones would pass the cap
    ([30, 40, 50, 9999], 3, 121, [30, 40, 50], None),
    ([10, 20], 1, 5, [5], 1),
]


@pytest.mark.parametrize("lengths, trials, cap, expected, cut", RUN_CAP)
def test_run_cap_pads_as_the_paper_pads(lengths, trials, cap, expected, cut):
    assert scoring.run_capped(lengths, trials, cap) == (expected, cut)


def test_run_cap_defaults_are_bsa83_s():
    assert (scoring.RUN_CAP, scoring.TRIALS, scoring.BIN) == (500_000, 100, 5)
    scored, cut = scoring.run_capped([5000] * 150)
    assert len(scored) == 100 and cut is None
    scored, cut = scoring.run_capped([5001] * 150)
    assert cut == 100 and scored == [5001] * 100  # 99 trials = 495,099, the 100th is cut


def test_run_cap_refuses_a_run_too_short_to_score():
    with pytest.raises(ValueError, match="a run of 2 trials under the cap cannot give 3"):
        scoring.run_capped([10, 20], 3, 1000)


# (per-run lengths, width, per-run bin means)
BINS = [
    ([list(range(1, 11))], 5, [[3.0, 8.0]]),
    ([[1, 2, 3, 4, 5, 6, 7]], 5, [[3.0, 6.5]]),  # a last, shorter bin
    ([[2, 4], [6, 8]], 5, [[3.0], [7.0]]),
    ([[1, 2, 3, 4]], 2, [[1.5, 3.5]]),
    ([5, 5, 5, 5, 5, 10], 5, [[5.0, 10.0]]),  # one run, given flat
]


@pytest.mark.parametrize("lengths, width, expected", BINS)
def test_bins_of_five_trials(lengths, width, expected):
    assert scoring.bins(lengths, width).tolist() == expected


@pytest.mark.parametrize(
    "lengths, cap, expected",
    [
        ([10, 20, 30], 30, 3),
        ([10, 31, 30], 30, 2),
        ([10, 20, 29], 30, None),
        ([30], 30, 1),
        ([], 30, None),
    ],
)
def test_the_trial_cap_measure(lengths, cap, expected):
    assert scoring.trial_reaching(lengths, cap) == expected


def test_summary_on_hand_made_runs():
    # run 0 is cut by the run cap of 1000 in trial 3 (it ran 300 < 600); run 1
    # runs all its trials; run 2's second trial lasts the cap by itself.
    lengths = np.array(
        [
            [100, 600, 1000, 1000, 1000, 1000],
            [10, 10, 10, 10, 10, 20],
            [5, 1000, 1000, 1000, 1000, 1000],
        ]
    )
    s = ex.summarise(lengths, 1000)
    capped = s["run_cap"]
    assert capped["lengths"] == [
        [100, 600, 600, 600, 600, 600],
        [10, 10, 10, 10, 10, 20],
        [5, 995, 995, 995, 995, 995],
    ]
    assert capped["interrupted_in_trial"] == [3, None, 2]
    assert capped["bins"] == pytest.approx([(500 + 10 + 797) / 3, (600 + 20 + 995) / 3])
    assert capped["cut_by_cap"]["value"] == pytest.approx(2 / 3)
    assert capped["peak_bin"]["value"] == pytest.approx(1615 / 3)
    assert capped["last_bin"]["value"] == pytest.approx(1615 / 3)
    assert s["mean"] == pytest.approx([115 / 3, 1610 / 3, 2010 / 3, 670, 670, 2020 / 3])
    assert s["total_steps"] == int(lengths.sum())
    assert s["trial_reaching_cap"] == [3, None, 2]
    assert s["reached_cap"]["value"] == pytest.approx(2 / 3)
    low, high = capped["cut_by_cap"]["interval"]
    assert 0 <= low <= 2 / 3 <= high <= 1 and low < high


def test_a_summary_takes_plain_lists():
    s = ex.summarise([[1, 2, 3], [3, 4, 5]], 4)
    assert s["mean"] == [2.0, 3.0, 4.0]
    assert s["run_cap"]["lengths"] == [[1, 2, 2], [3, 3, 3]]


def test_the_peak_is_the_highest_bin_of_the_mean_curve_not_of_one_run():
    # run 0 peaks in bin 1, run 1 in bin 2; the mean curve's highest bin is
    # (10 + 1) / 2 = 5.5 or (1 + 8) / 2 = 4.5: 5.5, not the runs' best 10.
    lengths = np.array([[10] * 5 + [1] * 5, [1] * 5 + [8] * 5])
    s = ex.summarise(lengths, 10**6)
    assert s["run_cap"]["peak_bin"]["value"] == 5.5
    assert s["run_cap"]["last_bin"]["value"] == 4.5


def test_intervals_resample_runs_and_rerun_equal():
    lengths = np.array([[10] * 5, [20] * 5, [30] * 5, [40] * 5])
    first = ex.summarise(lengths, 10**6)["run_cap"]["last_bin"]
    assert first == ex.summarise(lengths, 10**6)["run_cap"]["last_bin"]
    low, high = first["interval"]
    assert 10 <= low < first["value"] == 25 < high <= 40


def test_a_perfect_controller_balances_to_the_cap_in_both_measures():
    result = ex.experiment(["random"], runs=2, trials=10, cap=50, arithmetic="float")
    perfect = result["tasks"]["bsa83"]["perfect"]
    assert perfect["run_cap"]["bins"] == [50.0, 50.0]
    assert perfect["run_cap"]["interrupted_in_trial"] == [2, 2]
    assert perfect["trial_reaching_cap"] == [1, 1]
    assert "interval" not in perfect["run_cap"]["peak_bin"]


def test_the_experiment_scores_its_own_runs_both_ways():
    result = ex.experiment(["ase-ace"], runs=2, trials=20, cap=400, arithmetic="float")
    row = result["tasks"]["bsa83"]["conditions"][0]
    assert row["lengths"] == pole_runs.run("ase-ace", [0, 1], 20, 400).tolist()
    capped_runs = row["run_cap"]
    for raw, capped, cut in zip(
        row["lengths"], capped_runs["lengths"], capped_runs["interrupted_in_trial"], strict=True
    ):
        assert (capped, cut) == scoring.run_capped(raw, 20, 400)
        assert sum(capped[: (cut or 21) - 1]) <= 400


def test_gym_task_is_scored_by_its_truncation_alone():
    pytest.importorskip("gymnasium")
    result = ex.experiment(["random"], runs=2, trials=5, tasks=["gym"], arithmetic="float")
    block = result["tasks"]["gym"]
    assert block["scoring"] == "truncation" and block["cap"] == ex.GYM_STEPS
    row = block["conditions"][0]
    assert "run_cap" not in row
    assert row["bins"] == scoring.bins(row["lengths"]).mean(axis=0).tolist()


@pytest.mark.parametrize(
    "arithmetic, expected",
    [
        ("float", [("ase-ace", "float"), ("ase", "float"), ("q", "float")]),
        ("fixed", [("ase-ace", "fixed"), ("ase", "fixed"), ("q", "float")]),
        (
            "both",
            [
                ("ase-ace", "float"),
                ("ase-ace", "fixed"),
                ("ase", "float"),
                ("ase", "fixed"),
                ("q", "float"),
            ],
        ),
    ],
)
def test_conditions_run_the_baselines_once_in_float(arithmetic, expected):
    assert ex.conditions(["ase-ace", "ase", "q"], ex.arithmetics_of(arithmetic)) == expected


def _row(learner, arithmetic, means):
    lengths = [[m] * 5 for m in means]
    return {"learner": learner, "arithmetic": arithmetic, "lengths": lengths}


def test_comparisons_pair_runs_over_the_same_seeds():
    rows = [
        _row("ase-ace", "float", [50, 60, 70, 80]),
        _row("ase-ace", "fixed", [40, 60, 90, 10]),
        _row("ase", "fixed", [10, 10, 10, 100]),
        _row("q", "float", [1, 1, 1, 1]),
    ]
    found = ex.compare(rows)
    paired = [(c["first"], c["second"], c["first_longer"], c["second_longer"]) for c in found[:2]]
    assert paired == [
        (["ase-ace", "fixed"], ["ase", "fixed"], 3, 1),
        (["ase-ace", "float"], ["q", "float"], 4, 0),
    ]
    assert [c["p"] for c in found[:2]] == [0.625, 0.125]
    assert [c["paired"] for c in found] == [True, True, False]


def test_float_against_fixed_is_unpaired():
    # the same numbers in another order: a paired test would see differences, none is there
    rows = [_row("ase-ace", "float", [50, 60, 70, 80]), _row("ase-ace", "fixed", [80, 50, 70, 60])]
    (c,) = ex.compare(rows)
    assert (c["first"], c["second"], c["paired"]) == (
        ["ase-ace", "float"],
        ["ase-ace", "fixed"],
        False,
    )
    assert c["difference"] == 0.0 and not c["differ"] and c["mann_whitney_p"] == 1.0
    assert "first_longer" not in c and c["n"] == [4, 4]
    far = ex.compare([_row("ase-ace", "float", [500] * 8), _row("ase-ace", "fixed", [5] * 8)])[0]
    assert far["difference"] == 495.0 and far["differ"] and far["mann_whitney_p"] < 0.001


def test_a_baseline_without_its_arithmetic_s_critic_is_set_against_the_other():
    rows = [_row("ase-ace", "fixed", [5, 5]), _row("random", "float", [1, 9])]
    (c,) = ex.compare(rows)
    assert (c["first"], c["second"]) == (["ase-ace", "fixed"], ["random", "float"])
    assert ex.compare([_row("random", "float", [1, 2])]) == []
