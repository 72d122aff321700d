"""LEARN-NET's `x R *` wrapping to -32768, general batch against Machine.

`x R *` is -32768 when x R is an odd multiple of 32768: x 4 (25 tilings)
with R +-8192, x 1 (100 tilings) with R -32768, x 100 (boxes) with R
8192. The cell's `Y *` then leaves -32768 as it is (its own negative), so
a cell with Y -1 moves its weight the way a cell with Y +1 does. Cells
with Y -1, +1 and 0 (STD 0, weights of -1.00, +1.00 and 0) and
STEPSIZE 0 (the arm stays, so R is POLD - P as set) take one step.
"""

import numpy as np
import pytest

from asn import Machine
from asn.batch import Batch

START = (10, -20, 30)
SIGNS = np.array([-100, 100, 0])  # each cell's weights: Y -1, +1, 0

CASES = [
    ({"encoder": "tiles", "tilings": 25}, 8192),
    ({"encoder": "tiles", "tilings": 25}, -8192),
    ({"encoder": "tiles", "tilings": 100}, -32768),
    ({"encoder": "boxes", "boxes": 4}, 8192),
    ({"encoder": "tiles", "tilings": 25}, 8191),  # one short: no wrap
]


def machine_weights(options, r, c):
    m = Machine(0, c=c, std=0, **options)
    m.stepsize = 0
    m.move_to(*START)
    m.weights = np.repeat(SIGNS[:, None], m.weights.shape[1], axis=1)
    m.pold = m.p + r
    m.steps(1)
    return m.weights, m.y


@pytest.mark.parametrize("c", [100, 3])
@pytest.mark.parametrize(("options", "r"), CASES)
def test_a_wrapped_product_updates_as_machine(options, r, c):
    expected, y = machine_weights(options, r, c)
    assert list(y) == [-100, 100, 0]  # every sign is there
    b = Batch([0, 1], START, c=c, std=0, stepsize=0, **options)
    b.weights = np.repeat(SIGNS[:, None], b.weights.shape[2], axis=1)
    b.old_payoff = b.payoff + r
    b.steps(1)
    assert (b.weights[0] == expected).all()
    assert (b.weights[1] == expected).all()


def test_the_wrap_is_what_moves_the_minus_cell_up():
    """The Y -1 cell's weights move as the +1 cell's, by -327 (-32768 C 10000 */)."""
    w, _ = machine_weights({"encoder": "tiles", "tilings": 25}, 8192, 100)
    on = w[1] != 100
    assert on.sum() == 3 * 25  # one tile per tiling and joint
    assert (w[0][on] == -100 - 327).all() and (w[1][on] == 100 - 327).all()
    assert (w[2] == 0).all()


@pytest.mark.parametrize("r", [8192, -8192])
def test_lanes_with_and_without_a_wrap_in_one_chunk(r):
    """Machines in one chunk, one R wrapping and one not, each as its Machine."""
    options = {"encoder": "tiles", "tilings": 25}
    b = Batch([0, 1, 2], START, c=100, std=0, stepsize=0, **options)
    b.weights = np.repeat(SIGNS[:, None], b.weights.shape[2], axis=1)
    rs = np.array([r, 5, -300])
    b.old_payoff = b.payoff + rs
    b.steps(1)
    for k, each in enumerate(rs):
        assert (b.weights[k] == machine_weights(options, int(each), 100)[0]).all()


@pytest.mark.parametrize(("options", "r"), CASES[:2])
def test_a_wrap_with_a_c_for_each_machine(options, r):
    """C differing across the chunk (no shared fraction): `C 10000 */` per machine."""
    cs = [100, 3, -7000]
    b = Batch([0, 1, 2], START, c=cs, std=0, stepsize=0, **options)
    b.weights = np.repeat(SIGNS[:, None], b.weights.shape[2], axis=1)
    b.old_payoff = b.payoff + r
    b.steps(1)
    for k, c in enumerate(cs):
        assert (b.weights[k] == machine_weights(options, r, c)[0]).all()
