"""The general batch's shortcuts for a C shared by a chunk, against Machine.

`C 10000 */` is done in float32 as c_num/c_den, the fraction C/10000 in
lowest terms; C 0 skips UPDATE-WS. C values whose fraction has a numerator
of 2 (32), or shares a factor with 10001 (73) or 9999 (99), and the least
nonzero Cs (1, -1), each give what Machine gives, weight for weight.
"""

import numpy as np
import pytest

from asn import Machine
from asn.batch import Batch

OPTIONS = {"encoder": "boxes", "boxes": 4}
RNDS = list(range(100, 164))


@pytest.mark.parametrize("c", [1, -1, 32, 73, 99, 0])
def test_a_chunk_wide_c_updates_as_machine(c):
    b = Batch(RNDS, (60, -70, 80), c=c, std=200, **OPTIONS)
    b.init()
    b.steps(40)
    expected = []
    for rnd in RNDS:
        m = Machine(rnd, c=c, std=200, **OPTIONS)
        m.move_to(60, -70, 80)
        m.init()
        m.steps(40)
        expected.append(m.weights)
    assert (b.weights == np.array(expected)).all()
    assert b.weights.any() == (c != 0)
