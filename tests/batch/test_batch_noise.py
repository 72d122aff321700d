"""noise="independent": one Machine and a Batch draw each run's stream alike.

Step by step, for N = 1 and odd N, under two chunkings and two batch
compositions, every variable of every machine equal (asn.cells.noise's
streams depend on a run's key and count alone); the default is the
listing's RND, unchanged.
"""

import numpy as np
import pytest

from asn import Machine
from asn.batch import Batch
from support.general_lanes import assert_same, batch, machines

STATES = [45974, 0, 1, 45975, 65535, 12345, 31421]

CONFIGS = [
    {"arithmetic": "float", "noise": "independent"},
    {"arithmetic": "float", "noise": "independent", "actuator": "variable", "joints": 2},
    {"arithmetic": "float", "noise": "independent", "hidden": 3, "encoder": "boxes"},
    {"arithmetic": "float", "noise": "independent", "critic": True, "trace": 50},
]


def run_of(rnds, joints):
    n = len(rnds)
    return {
        "rnd": list(rnds),
        "start": [[10 - 3 * k] * joints for k in range(n)],
        "goal": [[k % 5] * joints for k in range(n)],
        "c": [100] * n,
        "std": [200, 150][: min(n, 2)] + [200] * max(0, n - 2),
        "stepsize": [1] * n,
    }


@pytest.mark.parametrize(
    "options", CONFIGS, ids=lambda o: ",".join(f"{k}={v}" for k, v in o.items())
)
@pytest.mark.parametrize("n, chunk", [(1, 1), (1, 4096), (7, 2), (7, 3), (7, 4096)])
def test_machine_and_batch_draw_the_same_streams_step_by_step(options, n, chunk):
    run = run_of(STATES[:n], options.get("joints", 3))
    b, ms = batch(run, options, chunk=chunk), machines(run, options)
    for _ in range(12):
        b.steps(1)
        for m in ms:
            m.steps(1)
        assert_same(b, ms)
    b.steps(25)
    for m in ms:
        m.steps(25)
    assert_same(b, ms)


def test_a_run_is_the_same_whatever_batch_it_runs_in():
    options = CONFIGS[0]
    alone = Batch([45974], (10, 10, 10), **options)
    among = Batch([7, 45974, 45975], (10, 10, 10), chunk=2, **options)
    for b in (alone, among):
        b.init()
        b.steps(200)
    assert among.position[1].tolist() == alone.position[0].tolist()
    assert among.weights[1].tolist() == alone.weights[0].tolist()


def test_the_stream_is_not_the_listings_and_rnd_moves_alike():
    runs = {}
    for noise in ("lcg", "independent"):
        m = Machine(45974, arithmetic="float", noise=noise)
        m.move_to(10, 10, 10)
        m.init()
        m.steps(100)
        runs[noise] = m
    assert runs["lcg"].rnd == runs["independent"].rnd  # RND moved 24 times a step alike
    assert runs["lcg"].network.w != runs["independent"].network.w


def test_the_default_is_the_listings_noise():
    a = Batch(STATES, (10, 10, 10), arithmetic="float")
    b = Batch(STATES, (10, 10, 10), arithmetic="float", noise="lcg")
    for x in (a, b):
        x.init()
        x.steps(30)
    assert np.array_equal(a.weights, b.weights)


def test_a_step_that_fails_leaves_the_streams_count_as_it_was():
    m = Machine(45974, arithmetic="float", noise="independent")
    m.steps(3)
    count = m.random.count
    m.plant.eval = lambda: 1 / 0
    with pytest.raises(ZeroDivisionError):
        m.step()
    assert m.random.count == count
