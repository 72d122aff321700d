"""The compiled general step (asn.batch.compiled) against the numpy lanes, bit for bit."""

import os
import random

import numpy as np
import pytest

import asn.batch
from asn.batch import Batch
from asn.batch import compiled as batch_compiled
from asn.batch.general import FixedLane, FloatHiddenLane, FloatLane, HiddenLane
from asn.core.config import Config
from support.compiled_general import ISAS, RECORD, assert_equal, batch_maker, built
from support.general_lanes import assert_same, batch, machines, random_run, run_both

ARITHMETICS = ("fixed", "float")
ACTUATORS = ("increment", "variable", "velocity", "acceleration")

# -- equality, option by option ---------------------------------------------------


def _name(options: dict) -> str:
    return ",".join(f"{k}={v}" for k, v in options.items())


COVERED = [
    {"joints": 2},
    {"goal_inputs": True},
    {"goal_inputs": True, "joints": 1},
    {"actuator": "variable", "max_step": 3},
    {"actuator": "velocity", "speed_limit": 7},
    {"actuator": "acceleration", "speed_limit": 2, "goal_inputs": True},
    {"evaluation": "every", "eval_every": 3},
    {"evaluation": "every", "eval_every": 25, "actuator": "variable"},
    {"evaluation": "goal", "goal_radius": 20, "step_cost": 3},
    {"evaluation": "goal", "goal_radius": 0, "actuator": "velocity"},
    {"joints": 8, "actuator": "acceleration", "speed_limit": 100},
]


@built
@pytest.mark.parametrize("arithmetic", ARITHMETICS)
@pytest.mark.parametrize("options", COVERED, ids=_name)
def test_each_option_equals_the_numpy_lane(options, arithmetic):
    options = {**options, "arithmetic": arithmetic}
    want = assert_equal(batch_maker(options, 300, seed=len(str(options)), chunk=128), 40, every=3)
    assert (want.weights != 0).any()


@built
@pytest.mark.parametrize("arithmetic", ARITHMETICS)
@pytest.mark.parametrize(
    "n, chunk",
    [(1, 1), (1, 4096), (3, 2), (255, 4096), (256, 256), (257, 4096), (513, 100), (777, 300)],
)
def test_sizes_and_chunk_edges(n, chunk, arithmetic):
    """N=1, odd N, the C block's edge (256) and chunks that cut it."""
    options = {"goal_inputs": True, "actuator": "acceleration", "arithmetic": arithmetic}
    assert_equal(batch_maker(options, n, seed=n + chunk, chunk=chunk), 13, every=2, calls=2)


def _frozen_maker(options, seed: int, learn: int, start):
    """make() for 200 machines of `options` frozen after `learn` steps: C 0 STD 0, at `start`."""

    def make():
        b = batch_maker(options, 200, seed=seed)()
        b.steps(learn)
        b.c, b.std = 0, 0
        b.move_to(start)
        return b

    return make


@built
@pytest.mark.parametrize("arithmetic", ARITHMETICS)
@pytest.mark.parametrize("actuator", ACTUATORS)
def test_the_frozen_runs_c_0_std_0(actuator, arithmetic):
    options = {"actuator": actuator, "arithmetic": arithmetic, "goal_inputs": True}
    make = _frozen_maker(options, seed=9, learn=50, start=(-20, 17, 5))
    want = assert_equal(make, 30, every=1, record=("position", "payoff"))
    assert len({tuple(p) for p in want.position.tolist()}) > 1


@built
@pytest.mark.parametrize(
    "every, record, steps",
    [
        (0, RECORD, 9),
        (1, ("position",), 9),
        (4, ("payoff", "distance2"), 9),  # 2 rows, a step past the last
        (9, ("reinforcement",), 9),
        (10, RECORD, 9),  # no row at all
    ],
)
@pytest.mark.parametrize("arithmetic", ARITHMETICS)
def test_recordings(every, record, steps, arithmetic):
    options = {"joints": 4, "actuator": "velocity", "arithmetic": arithmetic}
    assert_equal(batch_maker(options, 90, seed=every, chunk=40), steps, every=every, record=record)


@built
@pytest.mark.parametrize("arithmetic", ARITHMETICS)
@pytest.mark.parametrize("every", [2, 7, 10])
def test_every_k_reads_nsteps_as_unsigned_across_the_wrap(every, arithmetic):
    """NSTEPS from 32,760 on: the readings follow the wrapped, unsigned count."""
    options = {"evaluation": "every", "eval_every": every, "arithmetic": arithmetic}
    make = batch_maker(options, 50, seed=every, nsteps=32760)
    want = assert_equal(make, 5, every=1, record=("reinforcement",), calls=4)
    assert want.nsteps == -32756


@built
@pytest.mark.parametrize("actuator", ACTUATORS)
def test_wraps_of_every_cell(actuator):
    """Far starts and goals, big steps, C and STD at the cell's ends: P, R, W and X wrap."""
    ends = np.array([-32768, 32767, -32767, 32766, 0, 1, -1])
    n = 600

    def make():
        rng = np.random.default_rng(7)
        return Batch(
            rng.integers(0, 65536, n),
            rng.choice(ends, (n, 3)),
            rng.choice(ends, (n, 3)),
            rng.choice(ends, n),
            rng.choice(ends, n),
            rng.choice(np.array([-32768, 32767, 300, -1, 0]), n),
            r=rng.choice(ends, n),
            actuator=actuator,
            goal_inputs=True,
            max_step=100,
            speed_limit=100,
        )

    want = assert_equal(make, 20, every=5)
    assert (want.payoff < 0).any() and (np.abs(want.weights) > 20000).any()


@built
@pytest.mark.parametrize("evaluation", ["goal", "every"])
def test_float_far_positions_and_schedules(evaluation):
    """Float arms far outside the workspace, big STEPSIZEs: the goal's -100 and the readings."""
    options = {"arithmetic": "float", "evaluation": evaluation, "actuator": "variable"}
    want = assert_equal(batch_maker(options, 120, seed=3, spread=400), 30, every=5)
    assert (want.reinforcement != 0).any()


# -- which path runs -----------------------------------------------------------------

COVERS = [
    ({}, True),
    ({"joints": 5, "goal_inputs": True, "arithmetic": "float"}, True),
    ({"actuator": "acceleration", "speed_limit": 9, "max_step": 3}, True),
    ({"evaluation": "every", "eval_every": 4}, True),
    ({"evaluation": "goal", "goal_radius": 9, "step_cost": 2}, True),
    ({"boxes": 7, "tilings": 2, "tiles": 3, "delay": 4}, True),  # sizes nothing covered reads
    ({"encoder": "boxes"}, True),
    ({"encoder": "tiles", "arithmetic": "float"}, True),
    ({"encoder": "box-table"}, True),
    ({"encoder": "box-table", "arithmetic": "float"}, False),  # its float form stays numpy's
    ({"hidden": 2}, True),
    ({"hidden": 32, "arithmetic": "float", "critic": True}, True),
    ({"obstacle": ((20, 30), (-40, 40), (-5, 5))}, True),
    ({"critic": True, "beta": 7, "gamma": 99, "critic_trace": 0}, True),
    ({"trace": 90}, True),
    ({"trace": 90, "hidden": 2, "arithmetic": "float"}, True),
    ({"evaluation": "every", "critic": True, "critic_kind": "payoff"}, True),
    (
        {
            "evaluation": "every",
            "critic": True,
            "critic_kind": "payoff",
            "critic_encoder": "quadratic",
        },
        True,
    ),
    ({"evaluation": "delayed"}, False),
    ({"evaluation": "delayed", "critic": True}, False),
    ({"evaluation": "delayed", "delay": 3, "trace": 5}, False),
    ({"encoder": "boxes", "noise": "independent", "arithmetic": "float"}, False),
]


@pytest.mark.parametrize("options, covered", COVERS)
def test_the_predicate_that_chooses_the_compiled_step(options, covered):
    assert batch_compiled.covers(Config.from_options(**options)) is covered


def test_an_option_the_predicate_does_not_know_is_not_covered(monkeypatch):
    """An option added later (not in the free list) at another value falls back to numpy."""
    config = Config(joints=2)
    monkeypatch.setattr(Config, "to_dict", lambda self: {"joints": 2, "newcomer": 1})
    assert not batch_compiled.covers(config)


@built
@pytest.mark.parametrize(
    "options, lane, compiled",
    [
        ({"joints": 2}, FixedLane, True),
        ({"arithmetic": "float"}, FloatLane, True),
        ({"encoder": "boxes"}, FixedLane, True),
        ({"arithmetic": "float", "trace": 50}, FloatLane, True),
        ({"arithmetic": "float", "evaluation": "delayed"}, FloatLane, False),
        ({"hidden": 2}, HiddenLane, True),
        ({"hidden": 2, "evaluation": "delayed"}, HiddenLane, False),
        ({"hidden": 2, "arithmetic": "float"}, FloatHiddenLane, True),
        ({"encoder": "box-table", "arithmetic": "float"}, FloatLane, False),
    ],
)
def test_a_chunk_runs_compiled_as_the_predicate_says(options, lane, compiled):
    b = Batch([1, 2, 3], **options)
    chunk = b.engine(b, 0, 3)
    assert type(chunk) is lane and chunk.compiled is compiled


@built
def test_asn_engine_numpy_forces_the_numpy_lanes(monkeypatch):
    monkeypatch.setenv("ASN_ENGINE", "numpy")
    assert asn.batch.general_engine() == "numpy" and batch_compiled.load() is None
    b = Batch([1, 2, 3], (10, 10), joints=2)
    assert b.engine(b, 0, 3).compiled is False
    with pytest.raises(RuntimeError, match="not built here"):
        batch_compiled.step(b.engine(b, 0, 3), 1)


@built
def test_the_engine_names_the_widest_isa_or_the_one_asked_for(monkeypatch):
    monkeypatch.delenv("ASN_ENGINE", raising=False)
    monkeypatch.delenv("ASN_ISA", raising=False)
    assert asn.batch.general_engine() == "c/" + ISAS[-1]
    assert batch_compiled.available() == ISAS and ISAS[0] == "baseline"
    monkeypatch.setenv("ASN_ISA", "baseline")
    assert asn.batch.general_engine() == "c/baseline"
    monkeypatch.setenv("ASN_ISA", "sse9")
    with pytest.raises(ValueError, match="ASN_ISA=sse9 is not available here"):
        batch_compiled.isa()


@built
def test_the_step_refuses_an_uncovered_lane_and_wrong_arrays():
    b = Batch([1, 2, 3], (10, 10, 10), evaluation="delayed")
    with pytest.raises(ValueError, match="does not cover"):
        batch_compiled.step(b.engine(b, 0, 3), 1)
    b = Batch([1, 2, 3], (10, 10), joints=2)
    lane = b.engine(b, 0, 3)
    lane.w = lane.w.astype(np.int32)
    with pytest.raises(ValueError, match="expected a contiguous int16 array"):
        batch_compiled.step(lane, 1)
    lane = b.engine(b, 0, 3)
    lane.p.flags.writeable = False
    with pytest.raises(ValueError, match="writeable"):
        batch_compiled.step(lane, 1)
    lane = b.engine(b, 0, 3)
    out = {"payoff": np.zeros((1, 2), np.int16)}
    with pytest.raises(ValueError, match="machines 0..3 are not in a recording of 2"):
        batch_compiled.step(lane, 1, every=1, out=out)
    out = {"payoff": np.zeros((1, 5), np.int16)}
    with pytest.raises(ValueError, match="machines -1..2 are not in a recording of 5"):
        batch_compiled.step(lane, 1, every=1, out=out, lo=-1)


@built
def test_a_call_with_every_but_nothing_to_record_only_steps():
    b = Batch([1, 2, 3], (10, 10), joints=2)
    lane = b.engine(b, 0, 3)
    before = lane.pos.copy()
    batch_compiled.step(lane, 2)
    batch_compiled.step(lane, 2, every=1, out=None)
    batch_compiled.step(lane, 2, every=1, out={})
    assert (lane.pos != before).any()


def test_without_the_extension_the_engine_is_numpy(monkeypatch):
    monkeypatch.delenv("ASN_ENGINE", raising=False)
    monkeypatch.setattr(batch_compiled, "_TRIED", True)
    monkeypatch.setattr(batch_compiled, "_MODULE", None)
    assert batch_compiled.engine() == "numpy" and batch_compiled.available() == []
    b = Batch([1, 2, 3], (10, 10), joints=2)
    assert b.engine(b, 0, 3).compiled is False
    b.steps(3)  # the numpy lane steps it
    assert os.environ.get("ASN_ENGINE") is None


# -- against the scalar machine, on either path ---------------------------------------


@pytest.mark.parametrize(
    "options",
    [
        {"goal_inputs": True, "actuator": "acceleration"},  # compiled where built
        {"evaluation": "goal", "actuator": "variable", "joints": 2},  # compiled where built
        {"hidden": 2},  # compiled where built
        {"encoder": "boxes", "goal_inputs": True},  # compiled where built
        {"trace": 60, "evaluation": "every", "eval_every": 3},  # compiled where built
        {"encoder": "tiles", "evaluation": "delayed", "delay": 2},  # numpy: scratch on first use
        {"hidden": 3, "critic": True, "obstacle": ((-5, 5), (-40, 40), (-40, 40))},
    ],
    ids=_name,
)
def test_each_path_steps_as_the_scalar_machine(options):
    run = random_run(random.Random(len(str(options))), options, 5)
    b, ms = batch(run, options), machines(run, options)
    for steps in (7, 1, 12):
        run_both(b, ms, steps)
        assert_same(b, ms)


# -- the obstacle, the hidden layer, the ACE and the coarse codes ------------------------

WALL = ((15, 25), (-40, 40), (-40, 40))
LEARNED = [
    {"obstacle": WALL},
    {"obstacle": WALL, "actuator": "velocity", "speed_limit": 6},
    {"obstacle": ((-3, 3),), "joints": 1, "actuator": "acceleration"},
    {"hidden": 1},
    {"hidden": 5, "goal_inputs": True, "actuator": "acceleration"},
    {"hidden": 32, "actuator": "variable"},
    {"critic": True},
    {"critic": True, "evaluation": "every", "eval_every": 4, "beta": 100, "gamma": 0},
    {"critic": True, "critic_trace": 99, "beta": 1, "gamma": 100, "goal_inputs": True},
    {"critic": True, "hidden": 3, "evaluation": "goal", "goal_radius": 30, "obstacle": WALL},
    {"encoder": "boxes", "boxes": 7},
    {"encoder": "boxes", "boxes": 1, "joints": 1},
    {"encoder": "tiles", "tilings": 3, "tiles": 4, "goal_inputs": True, "actuator": "velocity"},
    {"encoder": "tiles", "critic": True, "hidden": 2},
    {"encoder": "box-table", "joints": 2, "critic": True},
    {"encoder": "boxes", "boxes": 200, "critic": True},  # listed rows: 3 of 600
    {"encoder": "tiles", "tilings": 2, "tiles": 200, "goal_inputs": True, "actuator": "velocity"},
    {"encoder": "box-table", "obstacle": WALL, "evaluation": "goal", "goal_radius": 5},
    {"trace": 60},
    {"trace": 1, "hidden": 4, "actuator": "velocity"},
    {"trace": 99, "critic": True, "evaluation": "every", "eval_every": 5},
    {"trace": 40, "encoder": "tiles", "goal_inputs": True},
    {"critic": True, "critic_kind": "payoff", "evaluation": "every", "eval_every": 10},
    {"critic": True, "critic_kind": "payoff", "critic_encoder": "boxes", "boxes": 20},
    {"critic": True, "critic_kind": "payoff", "critic_encoder": "tiles", "trace": 30},
    {"critic": True, "critic_kind": "payoff", "critic_encoder": "quadratic", "beta": 100},
    {"critic": True, "critic_kind": "payoff", "hidden": 3, "encoder": "boxes", "goal_inputs": True},
]


def _covered(options: dict) -> bool:
    return batch_compiled.covers(Config.from_options(**options))


@built
@pytest.mark.parametrize("arithmetic", ARITHMETICS)
@pytest.mark.parametrize("options", LEARNED, ids=_name)
def test_each_learned_option_equals_the_numpy_lane(options, arithmetic):
    options = {**options, "arithmetic": arithmetic}
    if not _covered(options):
        assert options["encoder"] == "box-table" and arithmetic == "float"
        return
    n = 9 if options.get("encoder") == "box-table" else 300
    want = assert_equal(batch_maker(options, n, seed=len(str(options)), chunk=128), 30, every=3)
    assert (want.weights != 0).any()
    if options.get("critic"):
        assert (want.critic_weights != 0).any()
        assert options.get("critic_kind") == "payoff" or (want.critic_traces != 0).any()
    if options.get("trace"):
        assert (want.eligibility != 0).any()
    if options.get("hidden"):
        assert (want.hidden_weights != 0).any()


@built
@pytest.mark.parametrize("arithmetic", ARITHMETICS)
@pytest.mark.parametrize(
    "n, chunk", [(1, 1), (1, 4096), (3, 2), (255, 4096), (256, 256), (257, 4096), (513, 100)]
)
def test_the_learned_options_at_sizes_and_chunk_edges(n, chunk, arithmetic):
    """N=1, odd N, the C block's edge (256) and chunks that cut it: the critic's
    next inputs are a block's."""
    options = {"critic": True, "hidden": 3, "obstacle": WALL, "encoder": "tiles"}
    options = {**options, "arithmetic": arithmetic, "evaluation": "goal", "goal_radius": 25}
    assert_equal(batch_maker(options, n, seed=n + chunk, chunk=chunk), 11, every=2, calls=2)


@built
@pytest.mark.parametrize("arithmetic", ARITHMETICS)
@pytest.mark.parametrize(
    "options",
    [
        {"obstacle": WALL, "critic": True},
        {"hidden": 8, "critic": True, "obstacle": WALL},
        {"encoder": "boxes", "critic": True, "actuator": "velocity"},
    ],
    ids=_name,
)
def test_the_learned_options_frozen_c_0_std_0(options, arithmetic):
    """The layers experiment's frozen runs: C 0 STD 0 after learning, from one start."""
    options = {**options, "arithmetic": arithmetic}
    make = _frozen_maker(options, seed=4, learn=60, start=(60, 0, 0))
    want = assert_equal(make, 40, every=1, record=("position", "distance2"))
    assert len({tuple(p) for p in want.position.tolist()}) > 1


@built
@pytest.mark.parametrize(
    "options",
    [
        {"critic": True, "beta": 100, "gamma": 100, "critic_trace": 0},
        {"hidden": 4, "critic": True, "actuator": "acceleration"},
        {"obstacle": ((-32768, 0), (-5, 32767), (-32768, 32767)), "actuator": "variable"},
        {"encoder": "tiles", "tilings": 5, "tiles": 7, "critic": True},
        {"encoder": "box-table", "joints": 1, "critic": True},
        {"trace": 50, "hidden": 2},
        {"critic": True, "critic_kind": "payoff", "critic_encoder": "quadratic", "trace": 10},
    ],
    ids=_name,
)
def test_the_learned_options_wrap_every_cell(options):
    """Far starts and goals, C and STD at the cell's ends, R far out: v, xbar, the
    hidden layer's W and S, the tiles' and the box table's edges wrap and saturate."""
    ends = np.array([-32768, 32767, -32767, 32766, 0, 1, -1, 99, -101])
    n, joints = 300, options.get("joints", 3)

    def make():
        rng = np.random.default_rng(11)
        return Batch(
            rng.integers(0, 65536, n),
            rng.choice(ends, (n, joints)),
            rng.choice(ends, (n, joints)),
            rng.choice(ends, n),
            rng.choice(ends, n),
            rng.choice(np.array([-32768, 32767, 300, -1, 0]), n),
            r=rng.choice(ends, n),
            max_step=100,
            speed_limit=100,
            **options,
        )

    want = assert_equal(make, 20, every=5)
    assert (np.abs(want.weights) > 20000).any()
    if options.get("critic"):
        far = 1000 if options.get("critic_kind") == "payoff" else 10000  # its steps normed
        assert (np.abs(want.critic_weights) > far).any()


# -- the experiments' configurations run compiled ------------------------------------------


def _experiment_configs():
    from asn.experiments import critic, representation

    rows = [
        (c, f"critic: {n}") for n, c in {**critic.CONDITIONS, **critic.SWEEP_CONDITIONS}.items()
    ]
    for _, c, scale, _ in representation._cases("fixed"):
        rows.append((c, f"representation: {c.encoder} {c.boxes} {c.tilings}x{c.tiles}, {scale}"))
    return [
        (config.replace(arithmetic=kind), f"{name}, {kind}")
        for config, name in rows
        for kind in ARITHMETICS
    ]


@pytest.mark.parametrize(
    "config, name", _experiment_configs(), ids=[n for _, n in _experiment_configs()]
)
def test_every_critic_and_representation_row_is_covered(config, name):
    """Each condition of the critic experiment (its sweep's too) and each encoder of
    the representation experiment, in both arithmetics."""
    assert batch_compiled.covers(config), name


def _layers_rows():
    from asn.experiments import layers

    rows = [(name, kind) for name in layers.NETWORKS for kind in ARITHMETICS]
    rows += [(name, kind) for name in layers.BUDGET_ROWS for kind in ARITHMETICS]
    rows += [(name, kind) for name in layers.TABLE_ROWS for kind in layers.TABLE_ARITHMETICS]
    return [(layers.network_config(name, kind), f"{name}, {kind}") for name, kind in rows]


@pytest.mark.parametrize("config, name", _layers_rows(), ids=[n for _, n in _layers_rows()])
def test_every_layers_row_is_covered(config, name):
    """Each network of the layers experiment, its budget rows and its table rows
    (in the arithmetics they run in) steps compiled where the extension is built."""
    assert batch_compiled.covers(config), name
    if batch_compiled.engine() != "numpy":
        b = Batch([1, 2, 3], config=config)
        assert b.engine(b, 0, 3).compiled
