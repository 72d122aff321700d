"""noise="independent" makes neighbouring states independent runs.

Four hundred states one step (24 draws) apart on RND's cycle: with the
listing's noise, float runs' learned distances are strongly correlated
along the cycle and few are effectively independent; with a stream per
run (asn.cells.noise), nearly all are. (The 1982 program's states at
16,384 are tests/experiments/test_dependence.py's.)
"""

import numpy as np

from asn.census import learn
from asn.census.states import cycle_position, cycle_states
from asn.core.config import Config
from asn.experiments.common import distance, make_batch
from asn.experiments.measures import dependence

COUNT = 400
STEPS = 300


def _one_step_apart(count: int) -> np.ndarray:
    """`count` states 24 draws apart on the cycle (its neighbours of every 24th draw)."""
    every = cycle_states(65536 // 24)  # 24 draws apart, sorted by value
    return every[np.argsort(cycle_position(every))][:count]


def _effective(noise: str, rnds) -> float:
    b = make_batch(rnds, Config(arithmetic="float", noise=noise))
    learn(b, STEPS)
    return dependence(distance(b.position, b.goal), rnds).n_effective


def test_the_states_are_one_step_apart():
    steps = np.diff(cycle_position(_one_step_apart(COUNT)))
    assert set(steps.tolist()) <= {24, 25}


def test_independent_noise_gives_nearly_every_state():
    assert _effective("independent", _one_step_apart(COUNT)) >= 0.7 * COUNT


def test_the_listings_noise_gives_few_of_the_same_states():
    assert _effective("lcg", _one_step_apart(COUNT)) < 0.3 * COUNT
