"""The payoff critic on the quadratic coding: Batch equals Machine, fixed and float.

Machine k of the batch holds, cell for cell (float64 with ``==``), what the
scalar Machine holds (W, X, P, POLD, R and the critic's v) after learning
steps from a table of RND states, starts and goals, with the payoff read
every step or every K, with traces, a hidden layer, goal inputs and a
velocity actuator (the critic reads the positions only).
"""

from __future__ import annotations

import pytest

from support.general_lanes import batch, machines
from support.learning_lanes import assert_same_learning, run_both

RUN = {
    "rnd": [45974, 1, 31421, 65535],
    "start": [[10, 10, 10], [-80, 5, -65], [150, -150, 0], [0, 0, 0]],
    "goal": [[0, 0, 0], [20, -30, 10], [-100, 100, 50], [3, -3, 0]],
    "c": [100, 100, 1000, 37],
    "std": [200, 200, 150, 0],
    "stepsize": [1, 2, 5, -3],
}
"""Four machines: Appendix A's start and goal, others near and past the workspace's edge."""

PAYOFF = dict(critic=True, critic_kind="payoff", critic_encoder="quadratic")

# options beside PAYOFF (the payoff critic needs "every-step" or "every")
CASES = [
    dict(evaluation="every", eval_every=10),
    dict(evaluation="every", eval_every=3, beta=100),
    dict(evaluation="every-step"),
    dict(evaluation="every", eval_every=4, trace=90),
    dict(evaluation="every", eval_every=5, hidden=3),
    dict(evaluation="every", eval_every=2, encoder="tiles", tilings=2, tiles=3, goal_inputs=True),
    dict(evaluation="every", eval_every=6, encoder="boxes", boxes=7, actuator="velocity"),
]


@pytest.mark.parametrize("arithmetic", ["fixed", "float"])
@pytest.mark.parametrize("case", CASES)
def test_the_quadratic_payoff_critic_in_batch_is_machines(case, arithmetic):
    options = {**PAYOFF, **case, "arithmetic": arithmetic}
    b = batch(RUN, options, chunk=2)
    ms = machines(RUN, options)
    run_both(b, ms, 47)
    assert_same_learning(b, ms)
    run_both(b, ms, 13)  # the state carries over
    assert_same_learning(b, ms)
    assert any(v != 0 for m in ms for v in m.learning.v)
    assert len(ms[0].learning.v) == 9
