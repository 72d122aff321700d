"""The goal table's shares with their exact intervals (asn.experiments.goal)."""

from asn.experiments import goal

ROW = {
    "network": "goal inputs",
    "arithmetic": "fixed",
    "distance": {"median": 19.9, "q25": 15.0, "q75": 25.0},
    "within_5": 0.03,
    "within_5_interval": [0.02, 0.045],
    "closer": 1.0,
    "closer_interval": [0.99, 1.0],
    "frozen": {"stopped": 0.0},
}


def test_each_network_s_shares_and_their_intervals_per_arithmetic():
    rows = [ROW, {**ROW, "arithmetic": "float", "within_5": 0.0, "within_5_interval": [0, 0.01]}]
    assert goal._share_lines(rows) == (
        "shares in fixed, exact 95% intervals at n_eff: goal inputs d<=5 3.0% [2.0%,\n"
        "4.5%], closer 100% [99%, 100%]\n"
        "shares in float, exact 95% intervals at n_eff: goal inputs d<=5 0% [0%, 1.0%],\n"
        "closer 100% [99%, 100%]\n"
    )


def test_rows_of_earlier_documents_without_intervals_print_no_shares_line():
    old = {k: v for k, v in ROW.items() if not k.endswith("_interval")}
    assert goal._share_lines([old]) == ""
    assert goal._share_lines([old, ROW]).startswith("shares in fixed")
    document = {
        "states": 16,
        "train_steps": 10,
        "every": 5,
        "tests": 1,
        "start_distance": {"median": 50.0},
        "rows": [old],
    }
    table = goal.format_table(document)
    assert "shares in" not in table and "goal inputs" in table
