"""Each actuator mode against the increment, state by state, and the shares'
exact intervals in the table (asn.experiments.actuator)."""

import numpy as np
import pytest

from asn.core.config import ACTUATORS, Config
from asn.experiments import actuator
from asn.experiments.common import in_arithmetics
from asn.experiments.measures import share_interval


def hand_results(shift: dict[str, float]) -> tuple[list, list]:
    """Both arithmetics' pairs and results: every mode's frozen distances the
    increment's plus `shift[mode]` (two runs of eight states)."""
    pairs = in_arithmetics([Config(actuator=mode) for mode in ACTUATORS], "both")
    base = np.random.default_rng(5).uniform(1, 9, size=(2, 8))
    rnd = np.arange(8) * 8192
    results = [{"frozen_distance": base + shift[c.actuator], "rnd": rnd} for _, c in pairs]
    return pairs, results


def test_each_mode_less_the_increment_in_each_arithmetic():
    shift = {"increment": 0.0, "variable": -1.25, "velocity": 2.0, "acceleration": 0.0}
    found = actuator._against_increment(*hand_results(shift))
    assert [(c["arithmetic"], c["mode"]) for c in found] == [
        (a, m) for a in ("fixed", "float") for m in ("variable", "velocity", "acceleration")
    ]
    for c in found:
        assert c["actuator"] == actuator.LABELS[c["mode"]]
        assert c["difference"] == pytest.approx(shift[c["mode"]])
        assert c["interval"] == pytest.approx([shift[c["mode"]]] * 2)
        assert c["differ"] is (shift[c["mode"]] != 0) and c["n"] == 8
    variable = found[0]
    assert variable["sign_test_p"] == pytest.approx(2 / 2**8)  # lower in all eight states


def test_the_effect_is_the_mode_minus_the_increment_not_the_reverse():
    pairs, results = hand_results({m: 0.0 for m in ACTUATORS})
    results[1] = {**results[1], "frozen_distance": results[1]["frozen_distance"] * 0 + 1.0}
    results[0] = {**results[0], "frozen_distance": results[0]["frozen_distance"] * 0 + 3.0}
    variable = actuator._against_increment(pairs, results)[0]
    assert (variable["arithmetic"], variable["mode"]) == ("fixed", "variable")
    assert variable["difference"] == -2.0


AGAINST = [
    {
        "arithmetic": "float",
        "actuator": "variable (sign)",
        "difference": -1.34,
        "interval": [-1.57, -1.1],
        "n": 4096,
        "n_effective": 136.0,
    },
    {
        "arithmetic": "float",
        "actuator": "velocity (=inc)",
        "difference": 3.84,
        "interval": [3.54, 4.13],
        "n": 4096,
        "n_effective": 421.0,
    },
]


def test_the_lines_lead_with_each_effect_and_its_interval():
    assert actuator.against_lines(AGAINST) == (
        "float, each mode less increment (mean frozen d per state, paired): variable\n"
        "(sign) -1.34 [-1.57, -1.10] (4,096 states, 136 effective); velocity (=inc) +3.84\n"
        "[3.54, 4.13] (4,096 states, 421 effective)\n"
    )
    assert actuator.against_lines([]) == ""


@pytest.mark.parametrize(
    "share, interval, text",
    [
        (0.15, [0.12, 0.19], "15% [12%, 19%]"),
        (0.0, [0.0, 0.0021], "0% [0%, 0.2%]"),
        (0.07, [0.045, 0.1], "7.0% [4.5%, 10%]"),
        (1.0, [0.794, 1.0], "100% [79%, 100%]"),
        (0.094, [0.0949, 0.095], "9.4% [9.5%, 10%]"),
        (0.0004, [0.0005, 0.0006], "<0.1% [0.1%, 0.1%]"),
        (0.00049, [0.0, 0.001], "<0.1% [0%, 0.1%]"),
    ],
)
def test_share_text(share, interval, text):
    assert actuator.share_text(share, interval) == text


def test_the_within_1_lines_give_each_modes_exact_interval():
    rows = [
        {
            "actuator": "increment",
            "arithmetic": "fixed",
            "frozen_within_1": 0.5,
            "frozen_within_1_interval": list(share_interval(1, 2)),
        },
        {
            "actuator": "increment",
            "arithmetic": "float",
            "frozen_within_1": 1.0,
            "frozen_within_1_interval": list(share_interval(2, 2)),
        },
        {"actuator": "old row", "arithmetic": "float", "frozen_within_1": 1.0},
    ]
    assert actuator.within_lines(rows) == (
        "d<=1 in fixed, exact 95% interval at n_eff: increment 50% [1.3%, 99%]\n"
        "d<=1 in float, exact 95% interval at n_eff: increment 100% [16%, 100%]\n"
    )


def test_a_small_run_carries_the_comparison_and_prints_it():
    document = actuator.run(4, workers=1)
    found = document["against_increment"]
    assert [(c["arithmetic"], c["mode"]) for c in found] == [
        (a, m) for a in ("fixed", "float") for m in ("variable", "velocity", "acceleration")
    ]
    assert all(c["n"] == 4 and len(c["interval"]) == 2 for c in found)
    table = actuator.format_table(document)
    for a in ("fixed", "float"):
        assert f"{a}, each mode less increment (mean frozen d per state, paired): variable" in table
        assert f"d<=1 in {a}, exact 95% interval at n_eff: increment" in table
    assert all(len(line) <= 80 for line in table.splitlines())
    one = actuator.run(4, workers=1, arithmetic="float")
    assert [c["arithmetic"] for c in one["against_increment"]] == ["float"] * 3
    assert one["against_increment"] == found[3:]
