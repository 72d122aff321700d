"""Recovering the RND state from printed positions, by batch and by scalar search."""

import subprocess
import sys

import numpy as np
import pytest

from asn import Machine, recover_rnd
from support.recover import recover_rnd_scalar


def printed_positions(rnd, start, steps, *, c=100, std=200, goal=(0, 0, 0), stepsize=1):
    """What SHORT mode prints for a run: MOVE-TO, INIT, the session's settings."""
    m = Machine(rnd, c=c, std=std)
    m.move_to(*start)
    m.init()
    m.set_goal(*goal)
    m.stepsize = stepsize
    m.eval()
    m.traces()
    positions = []
    for _ in range(steps):
        m.step()
        positions.append(m.position)
    return positions


def test_appendix_a_first_ten_steps_give_45974(appendix):
    positions = [step["position"] for step in appendix["long_steps"]]
    assert len(positions) == 10
    assert recover_rnd((10, 10, 10), positions) == [45974]


@pytest.mark.parametrize(
    "rnd, start, steps", [(1234, (10, 10, 10), 12), (0, (-30, 40, 5), 12), (65535, (3, -3, 50), 14)]
)
def test_runs_from_other_states_are_recovered(rnd, start, steps):
    positions = printed_positions(rnd, start, steps)
    found = recover_rnd(start, positions)
    assert rnd in found
    for other in found:  # any other answer prints the same run
        assert printed_positions(other, start, steps) == positions


def test_recovery_with_other_parameters():
    settings = {"c": 10, "std": 20, "goal": (2, 2, 2), "stepsize": 2}
    positions = printed_positions(4321, (5, 5, 5), 15, **settings)
    assert 4321 in recover_rnd((5, 5, 5), positions, **settings)


@pytest.mark.parametrize(
    "settings",
    [
        {},
        {"c": 10, "std": 20, "goal": (2, 2, 2), "stepsize": 2},
        {"c": 0, "std": 0},
    ],
)
def test_batch_search_equals_scalar_search_on_a_sample(settings):
    rng = np.random.default_rng(11)
    states = sorted(set(rng.integers(0, 1 << 16, 300).tolist()) | {4321})
    positions = printed_positions(4321, (5, 5, 5), 3, **settings)
    batch = recover_rnd((5, 5, 5), positions, states=states, **settings)
    assert batch == recover_rnd_scalar((5, 5, 5), positions, states=states, **settings)
    assert 4321 in batch


def test_impossible_positions_give_nothing():
    assert recover_rnd((10, 10, 10), [(50, 50, 50)]) == []


def test_no_positions_match_every_state():
    assert recover_rnd((0, 0, 0), []) == list(range(1 << 16))


def _imported_after(statement: str) -> set[str]:
    """The modules a fresh interpreter holds after `statement`."""
    code = f"{statement}; import sys; print(' '.join(sorted(sys.modules)))"
    done = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=60, check=True
    )
    return set(done.stdout.split())


def test_import_asn_leaves_the_batch_engine_out():
    """recover_rnd is public in asn, but loads asn.batch only when it runs."""
    loaded = _imported_after("import asn")
    assert "asn" in loaded and "asn.appendix.recover" in loaded
    assert "asn.batch" not in loaded


def test_the_library_imports_no_command_line():
    loaded = _imported_after("import asn.census, asn.plots, asn.batch, asn.appendix.recover")
    assert not {"argparse", "asn.cli", "asn.commands", "asn.shell"} & loaded
