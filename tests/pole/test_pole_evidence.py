"""What the pole experiment says of its evidence: which runs are
independent, how much of a bin is padding, exact shares, and Ctrl-C."""

import time

import numpy as np
import pytest

from asn.census.states import cycle_position
from asn.experiments import pole as ex
from asn.experiments.measures import share_interval
from asn.pole import kernel as pole_kernel
from asn.pole import scoring


@pytest.mark.parametrize(
    "lengths, trials, cap, ran",
    [
        ([[3, 4, 5]], 4, 9, [[3, 4, 2, 0]]),  # cut in trial 3, trial 4 never run
        ([[3, 4, 5]], 3, 100, [[3, 4, 5]]),  # under the cap: every step run
        ([[9, 1]], 2, 9, [[9, 0]]),  # the cap reached at the end of trial 1
        ([[2, 2, 2, 2]], 2, 3, [[2, 1]]),
        ([[12]], 1, 10, [[10]]),  # a first trial longer than the cap runs the cap
        ([[5, 10, 3]], 3, 8, [[5, 3, 0]]),  # after the cut, nothing
    ],
)
def test_the_steps_a_trial_ran(lengths, trials, cap, ran):
    assert ex.ran(lengths, trials, cap).tolist() == ran


def test_the_padded_share_of_a_bin_is_its_steps_never_run():
    # one run cut in trial 3 of 10 under a cap of 9: scored 3, 4, then 4 eight times
    lengths = [[3, 4, 5]]
    capped, cut = scoring.run_capped(lengths[0], 10, 9)
    assert cut == 3 and capped == [3, 4] + [4] * 8
    shares = ex.padded_share(lengths, [capped], 9).tolist()
    # bin 1: 3 + 4 + 4 + 4 + 4 = 19 scored, 3 + 4 + 2 run; bin 2: 20 scored, none run
    assert shares == pytest.approx([1 - 9 / 19, 1.0])
    uncut = ex.padded_share([[5] * 10], [[5] * 10], 1000).tolist()
    assert uncut == [0.0, 0.0]


def test_the_summary_gives_each_bin_its_padded_share():
    lengths = np.array([[3, 4, 5, 5, 5], [1, 1, 1, 1, 1]])
    got = ex.summarise(lengths, 9)["run_cap"]
    assert got["padded_share"] == pytest.approx(
        ex.padded_share(lengths, got["lengths"], 9).tolist()
    )
    assert 0 < got["padded_share"][0] < 1


def test_shares_of_runs_have_exact_intervals():
    got = ex.summarise(np.array([[9, 9], [1, 1], [9, 1]]), 9)
    assert got["reached_cap"]["value"] == pytest.approx(2 / 3)
    assert got["reached_cap"]["interval"] == pytest.approx(list(share_interval(2, 3)))
    assert got["run_cap"]["cut_by_cap"]["interval"] == pytest.approx(list(share_interval(2, 3)))
    none = ex.summarise(np.array([[1, 1], [1, 1]]), 9)["reached_cap"]
    assert none["interval"] == pytest.approx([0.0, 0.8419], abs=1e-4)  # 0/2 is not [0, 0]


def test_float_runs_are_independent_and_fixed_runs_phases_of_one_cycle():
    summary = ex.summarise(np.arange(40).reshape(8, 5) % 7 + 1, 1000)
    seeds = list(range(8))
    floating = ex.independence(summary, seeds, "ase-ace", "float")
    assert floating == {"n": 8, "n_effective": 8.0, "noise": "a generator per run"}
    assert ex.independence(summary, seeds, "q", "fixed")["noise"] == "a generator per run"
    fixed = ex.independence(summary, seeds, "ase-ace", "fixed")
    phases = np.sort(cycle_position(seeds))
    gap = min(np.diff(np.append(phases, phases[0] + 65536)))
    assert fixed["closest_steps"] == gap // 8 and fixed["noise"].startswith("phases of one 8,192")
    assert 1 <= fixed["n_effective"] <= 8


def test_the_fixed_table_says_its_runs_share_one_noise_cycle():
    row = {
        "learner": "ase",
        "arithmetic": "fixed",
        "run_cap": {"peak_bin": {"value": 40, "interval": [30, 60]}},
        "independence": {"n": 4, "n_effective": 3.2, "closest_steps": 316},
    }
    share = {"value": 0.0, "interval": [0.0, 0.6]}
    row["run_cap"]["cut_by_cap"] = row["reached_cap"] = share
    lines = ex._headline({"runs": 4}, {"scoring": "run cap", "cap": 300, "conditions": [row]})
    text = " ".join(" ".join(lines).split())
    assert lines[4].endswith("   0/4 [0.00, 0.60]   0/4 [0.00, 0.60]")
    assert "phases of the listing's one 8,192-step noise cycle" in text
    assert "ase fixed closest 316 steps apart, n_effective 3 of 4" in text


def test_ctrl_c_drops_the_runs_not_begun(monkeypatch):
    if pole_kernel.load() is None:
        pytest.skip("the compiled pole kernel is not built")
    began = []
    real = pole_kernel._compiled_run

    def counted(*args):  # a run long enough that the pool has runs still queued
        began.append(args[3])
        time.sleep(0.05)
        return real(*args)

    def interrupt():
        raise KeyboardInterrupt

    monkeypatch.setattr(pole_kernel, "_compiled_run", counted)
    with pytest.raises(KeyboardInterrupt):
        pole_kernel.run_compiled("random", list(range(40)), 3, 300, workers=1, done=interrupt)
    assert len(began) <= 2  # the first, and at most one the worker had taken


def test_a_seed_past_the_cells_is_its_rnd_mod_65536():
    summary = ex.summarise(np.arange(15).reshape(3, 5) % 4 + 1, 1000)
    wrapped = ex.independence(summary, [65535, 65536, 65537], "ase", "fixed")
    assert wrapped == ex.independence(summary, [65535, 0, 1], "ase", "fixed")


@pytest.mark.parametrize("wrap, steps", [(16, 2), (23, 2), (24, 3), (15, 1)])
def test_the_closest_phases_are_measured_round_the_cycle(wrap, steps):
    from asn.census.states import _cycle

    order = _cycle()[0]
    seeds = [int(order[5]), int(order[(5 - wrap) % 65536])]  # `wrap` draws apart across 0
    summary = ex.summarise(np.array([[3] * 5, [4] * 5]), 1000)
    assert ex.independence(summary, seeds, "ase", "fixed")["closest_steps"] == steps


def test_n_effective_of_the_fixed_runs_is_dependence_s_to_a_tenth():
    from asn.experiments.measures import dependence

    # runs whose outcomes follow their place on the cycle: far fewer than 16 independent
    seeds = np.arange(16)
    rank = np.argsort(np.argsort(cycle_position(seeds)))
    means = (100 + 50 * np.sin(2 * np.pi * rank / 16)).astype(int)
    summary = ex.summarise(np.repeat(means[:, None], 5, axis=1), 10**6)
    want = dependence(ex.scored(summary).mean(axis=1), seeds).n_effective
    got = ex.independence(summary, seeds.tolist(), "ase", "fixed")["n_effective"]
    assert got == round(want, 1) and 2 < got < 5


def test_one_run_s_share_is_one_of_one():
    got = ex.summarise(np.array([[9, 9]]), 9)
    assert got["reached_cap"]["interval"] == pytest.approx(list(share_interval(1, 1)))


def test_padding_is_printed_only_for_conditions_with_cut_runs():
    gym = {"learner": "q", "arithmetic": "float", "bins": [1.0]}
    uncut = {"learner": "ase", "arithmetic": "float", "run_cap": {"padded_share": [0.0, 0.0]}}
    cut = {"learner": "ase-ace", "arithmetic": "fixed", "run_cap": {"padded_share": [0.0, 0.92]}}
    assert ex._padding({"conditions": [gym, uncut]}, [0, 1]) == []
    assert ex._padding({"conditions": [gym, uncut, cut]}, [0, 1]) == [
        "share of each bin that is padding (steps the run cap left unrun):",
        "ase-ace fixed         0%      92%",
    ]
