"""The experiments' figures, worked independently: tables of hand-made
results for the measures and the printed tables, and short sessions of
scalar Machines for every experiment's rows (small counts, short sessions)."""

import math
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

from asn import Machine
from asn.census import FROZEN_STARTS, TAIL, Session
from asn.core.config import Config
from asn.experiments import actuator, arithmetic, common, goal, representation
from asn.experiments.measures import bootstrap_interval, share_interval

SHORT = Session(learn_steps=(20, 40), frozen_steps=10, frozen_starts=FROZEN_STARTS[:2])
STATES = [45974, 7]


# -- the scalar definition ----------------------------------------------------------


def least_period(tail):
    """Least k with tail[-1] == tail[-1-k], 0 if none (worked on tuples)."""
    for k in range(1, len(tail)):
        if tail[-1 - k] == tail[-1]:
            return k
    return 0


def frozen_run(m, start, goal_, steps):
    """MOVE-TO start, `steps` STEPS keeping the last TAIL positions."""
    m.move_to(*start)
    m.steps(steps - TAIL)
    tail = []
    for _ in range(TAIL):
        m.steps(1)
        tail.append(tuple(m.position))
    return tail[-1], least_period(tail), math.dist(tail[-1], goal_)


def scalar_session(rnd, config, goal_=(0, 0, 0), session=SHORT, every=0):
    """Appendix A's session for one machine, as its words are typed."""
    m = Machine(rnd, c=session.c, std=session.std, **common.options_of(config))
    m.r = session.r
    m.move_to(*session.start)
    m.init()
    if any(goal_):
        m.set_goal(*goal_)
        m.eval()
        m.traces()
    done, at, curve = 0, [], []
    for checkpoint in session.learn_steps:
        for _ in range((checkpoint - done) // every if every else 1):
            m.steps(every if every else checkpoint - done)
            if every:
                curve.append(math.dist(m.position, goal_))
        done = checkpoint
        at.append(math.dist(m.position, goal_))
    m.c, m.std = 0, 0
    ends, periods, final = [], [], []
    for start in session.frozen_starts:
        end, p, d = frozen_run(m, start, goal_, session.frozen_steps)
        ends.append(end)
        periods.append(p)
        final.append(d)
    return {
        "distance": at,
        "curve": curve,
        "frozen_end": ends,
        "frozen_period": periods,
        "frozen_distance": final,
    }


def medians(rows):
    """The median of each column of a list of per-state lists."""
    return [float(np.median(column)) for column in zip(*rows, strict=True)]


def shares(periods):
    flat = [p for ps in periods for p in ps]
    n = len(flat)
    return {
        "stopped": flat.count(1) / n,
        "oscillating": flat.count(2) / n,
        "cycle": sum(p >= 3 for p in flat) / n,
        "unsettled": flat.count(0) / n,
    }


# -- run_session against scalar machines ---------------------------------------------

CONFIGS = [
    Config(),
    Config(actuator="velocity"),
    Config(encoder="boxes", boxes=3),
    Config(arithmetic="float"),
    Config(actuator="variable", goal_inputs=True),
]


@pytest.mark.parametrize("config", CONFIGS, ids=str)
@pytest.mark.parametrize("goal_", [(0, 0, 0), (40, -30, 20)])
def test_run_session_is_the_scalar_session(config, goal_):
    got = common.run_session(STATES, config, goal=goal_, session=SHORT, curve_every=10)
    assert got["rnd"].tolist() == STATES
    for k, rnd in enumerate(STATES):
        want = scalar_session(rnd, config, goal_, every=10)
        assert got["distance"][:, k].tolist() == pytest.approx(want["distance"], rel=1e-12)
        assert got["curve"][:, k].tolist() == pytest.approx(want["curve"], abs=1e-9)
        assert [tuple(e) for e in got["frozen_end"][:, k].tolist()] == want["frozen_end"]
        assert got["frozen_period"][:, k].tolist() == want["frozen_period"]
        assert got["frozen_distance"][:, k].tolist() == pytest.approx(
            want["frozen_distance"], rel=1e-12
        )
    assert got["frozen_end"].shape == (2, 2, 3)


def test_run_session_shapes_and_no_curve():
    got = common.run_session([1, 2, 3], Config(), session=SHORT)
    assert sorted(got) == ["distance", "frozen_distance", "frozen_end", "frozen_period", "rnd"]
    assert got["distance"].shape == (2, 3) and got["frozen_period"].shape == (2, 3)


def test_make_batch_is_appendix_a_first_phase():
    b = common.make_batch(
        [45974, 3], Config(joints=3, encoder="tiles"), start=(5, -6, 7), c=37, std=150, r=21
    )
    assert b.position.tolist() == [[5, -6, 7]] * 2
    assert b.goal.tolist() == [[0, 0, 0]] * 2
    assert b.payoff.tolist() == [25 + 36 + 49] * 2 == b.old_payoff.tolist()
    assert b.reinforcement.tolist() == [21, 21]  # INIT leaves R
    assert (b.weights == 0).all()
    assert b.c.tolist() == [37, 37] and b.std.tolist() == [150, 150]


def test_move_goal_evaluates_and_traces():
    b = common.make_batch([1], Config())
    common.move_goal(b, (1, 2, 3))
    assert b.goal.tolist() == [[1, 2, 3]]
    expected = 9 * 9 + 8 * 8 + 7 * 7  # from 10 10 10
    assert b.payoff.tolist() == [expected] == b.old_payoff.tolist()


# -- the measures, on hand-made values ------------------------------------------------


@pytest.mark.parametrize(
    "position, goal_, want",
    [
        ([[3, 4, 0], [0, 0, 0]], [0, 0, 0], [5.0, 0.0]),
        ([[-1, -2, 2]], [0, 0, 0], [3.0]),
        ([[10, 10, 10]], [10, 6, 13], [5.0]),
        ([1, 1], [-2, 5], 5.0),
        ([[32767, 0, 0]], [-32768, 0, 0], [65535.0]),  # never wrapped
    ],
)
def test_distance(position, goal_, want):
    assert np.asarray(common.distance(position, goal_)).tolist() == want


@pytest.mark.parametrize(
    "values, want",
    [
        ([1, 2, 3, 4], {"q25": 1.75, "median": 2.5, "q75": 3.25, "mean": 2.5}),
        ([4, 3, 2, 1, 10], {"q25": 2.0, "median": 3.0, "q75": 4.0, "mean": 4.0}),
        ([[0, 8], [2, 6]], {"q25": 1.5, "median": 4.0, "q75": 6.5, "mean": 4.0}),
        ([-3], {"q25": -3.0, "median": -3.0, "q75": -3.0, "mean": -3.0}),
    ],
)
def test_summary(values, want):
    got = common.summary(values)
    assert got == want and all(type(v) is float for v in got.values())


@pytest.mark.parametrize(
    "periods, want",
    [
        ([1, 2, 3, 0], (0.25, 0.25, 0.25, 0.25)),
        ([[1, 4], [7, 0]], (0.25, 0.0, 0.5, 0.25)),
        ([2, 2], (0.0, 1.0, 0.0, 0.0)),
        ([1], (1.0, 0.0, 0.0, 0.0)),
        ([[5]], (0.0, 0.0, 1.0, 0.0)),
        ([], (0.0, 0.0, 0.0, 0.0)),
    ],
)
def test_outcomes(periods, want):
    got = common.outcomes(periods)
    assert list(got) == ["stopped", "oscillating", "cycle", "unsettled"]
    assert tuple(got.values()) == want


@pytest.mark.parametrize(
    "config, want",
    [
        (Config(), {}),
        (Config(tiles=9, speed_limit=2), {"tiles": 9, "speed_limit": 2}),
        (Config(joints=2, arithmetic="float"), {"joints": 2, "arithmetic": "float"}),
        (Config(goal_inputs=True), {"goal_inputs": True}),
    ],
)
def test_options_of(config, want):
    assert common.options_of(config) == want


def test_merge_joins_machines():
    a = {
        "rnd": np.array([1, 2]),
        "distance": np.array([[1.0, 2.0], [3.0, 4.0]]),
        "frozen_end": np.zeros((2, 2, 3)),
    }
    b = {
        "rnd": np.array([3]),
        "distance": np.array([[5.0], [6.0]]),
        "frozen_end": np.ones((2, 1, 3)),
    }
    got = common.merge([a, b])
    assert got["rnd"].tolist() == [1, 2, 3]
    assert got["distance"].tolist() == [[1.0, 2.0, 5.0], [3.0, 4.0, 6.0]]
    assert got["frozen_end"].shape == (2, 3, 3)
    assert got["frozen_end"][:, 2].tolist() == [[1.0] * 3] * 2
    assert got["frozen_end"][:, :2].sum() == 0


def _result(distances, frozen, periods):
    return {
        "distance": np.array(distances, dtype=float),
        "frozen_distance": np.array(frozen, dtype=float),
        "frozen_period": np.array(periods),
    }


# three states, too few to measure a correlation: each its own block
EVIDENCE_3 = {"n": 3, "n_effective": 3.0, "block": 1}


def test_session_figures_by_hand():
    session = Session(learn_steps=(5, 10), frozen_steps=8)
    frozen = [[0, 1, 2], [3, 0.5, 9]]
    result = _result([[4, 2, 6], [1, 3, 2]], frozen, [[1, 1, 2], [0, 3, 2]])
    got = common.session_summary(result, session)
    assert got == {
        "built": True,
        "distance": {
            "5": {
                "q25": 3.0,
                "median": 4.0,
                "q75": 5.0,
                "mean": 4.0,
                **EVIDENCE_3,
                "interval": [2.0, 6.0],
            },
            "10": {
                "q25": 1.5,
                "median": 2.0,
                "q75": 2.5,
                "mean": 2.0,
                **EVIDENCE_3,
                "interval": [1.0, 3.0],
            },
        },
        "frozen_distance": {
            "q25": 0.625,
            "median": 1.5,
            "q75": 2.75,
            "mean": 15.5 / 6,
            **EVIDENCE_3,
            "interval": list(bootstrap_interval(frozen)),  # block 1: the iid bootstrap
        },
        "frozen_within_1": 0.5,  # 0, 1, 0.5 of six
        # Clopper-Pearson at 3 effective states, 1.5 of them within 1
        "frozen_within_1_interval": list(share_interval(1.5, 3)),
        "frozen_within_1_n_effective": 3.0,
        "frozen": {"stopped": 2 / 6, "oscillating": 2 / 6, "cycle": 1 / 6, "unsettled": 1 / 6},
        # from 10 10 10, 5 steps leave 5 a joint; the frozen starts' 8 steps
        # leave (2, 62, 47) from 10 70 -55, the median of the five
        "bound": {"distance": {"5": math.sqrt(75), "10": 0.0}, "frozen_distance": math.sqrt(6057)},
    }
    assert got["frozen_distance"]["interval"][0] < 1.5 < got["frozen_distance"]["interval"][1]


def test_the_bound_follows_the_goal():
    session = Session(learn_steps=(20,), frozen_steps=8)
    bound = common.session_bound(session, (30, 10, 10))
    assert bound["distance"] == {"20": 0.0}  # 20 steps close a gap of 20 in joint 1
    assert common.session_bound(session.replace(learn_steps=(19,)), (30, 10, 10))["distance"] == {
        "19": 1.0
    }


def test_curve_figures_by_hand():
    results = [
        {"curve": np.array([[1.0, 3.0, 5.0], [2.0, 2.0, 8.0]])},
        {"curve": np.array([[7.0]])},
    ]
    got = common.curve_summary(["a", 3], results, 25)
    assert got == {
        "a": {"every": 25, "q25": [2.0, 2.0], "median": [3.0, 2.0], "q75": [4.0, 5.0]},
        "3": {"every": 25, "q25": [7.0], "median": [7.0], "q75": [7.0]},
    }


HEADER = "  d@1000  d@2000  frozen d   d<=1  stopped  oscill  cycle  unsett"


def test_figure_header():
    assert common.figure_header((1000, 2000)) == HEADER
    assert common.figure_header((5,)) == "     d@5" + HEADER[16:]


def _row():
    return {
        "distance": {"1000": {"median": 5.104}, "2000": {"median": 14.236}},
        "frozen_distance": {"median": 3.1649},
        "frozen_within_1": 0.03,
        "frozen": {"stopped": 0.0, "oscillating": 0.994, "cycle": 0.25, "unsettled": 1.0},
    }


def test_figure_columns():
    got = common.figure_columns(_row(), (1000, 2000))
    assert got == "    5.10   14.24      3.16     3%       0%     99%    25%    100%"
    assert len(got) == len(HEADER)


# -- tasks ------------------------------------------------------------------------------


def double(rnds, *, plus):
    return {"rnd": rnds * 2 + plus}


def _tasks():
    return [
        common.Task(double, (("plus", k),), np.array([k, k + 1]), 10 * (k + 1)) for k in range(3)
    ]


@pytest.mark.parametrize("how", [{"workers": 1}, {"executor": "threads"}, {"workers": 2}])
def test_run_tasks_keeps_order_and_counts(how):
    told = []
    if how.get("executor"):
        with ThreadPoolExecutor(2) as pool:
            got = common.run_tasks(_tasks(), pool, progress=lambda d, t: told.append((d, t)))
    else:
        got = common.run_tasks(_tasks(), progress=lambda d, t: told.append((d, t)), **how)
    assert [g["rnd"].tolist() for g in got] == [[0, 2], [3, 5], [6, 8]]
    total = 2 * 10 + 2 * 20 + 2 * 30
    assert len(told) == 3 and told[-1] == (total, total)
    assert all(t == total for _, t in told)
    done = sorted(d for d, _ in told)
    assert done[0] in (20, 40, 60) and done[1] in (60, 80, 100)


def test_run_tasks_one_task_without_pool_and_none():
    assert common.run_tasks([]) == []
    assert [r["rnd"].tolist() for r in common.run_tasks(_tasks()[:1], workers=4)] == [[0, 2]]
    from asn.census.runners import worker_count

    assert worker_count(3) == 3 and worker_count(None) >= 1
    with pytest.raises(ValueError, match="workers must be at least 1"):
        worker_count(0)


def test_task_run():
    assert common.Task(double, (("plus", 5),), np.array([1]), 1).run()["rnd"].tolist() == [7]


def test_states():
    assert len(common.states()) == 65536 and common.states()[-1] == 65535
    assert common.states(1).tolist() == [45974]


def test_sessions_refuse_a_goal_count_that_differs():
    with pytest.raises(ValueError, match="one goal per configuration"):
        common.sessions([Config(), Config()], [1], goals=[(0, 0, 0)])


def test_sessions_give_each_configuration_its_goal():
    configs = [Config(), Config(encoder="boxes")]
    got = common.sessions(
        configs, STATES, goals=[(0, 0, 0), (5, 5, 5)], session=SHORT, workers=1, chunk=1
    )
    for config, g, result in zip(configs, [(0, 0, 0), (5, 5, 5)], got, strict=True):
        for k, rnd in enumerate(STATES):
            want = scalar_session(rnd, config, g)
            assert result["distance"][:, k].tolist() == pytest.approx(want["distance"], rel=1e-12)
            assert result["frozen_period"][:, k].tolist() == want["frozen_period"]


# -- each experiment's rows against scalar sessions ---------------------------------------


@pytest.fixture
def short(monkeypatch):
    for module in (actuator, arithmetic, representation):
        monkeypatch.setattr(module, "SESSION", SHORT)
        monkeypatch.setattr(module, "CURVE_EVERY", 20)


def expected_row(config, goal_=(0, 0, 0)):
    runs = [scalar_session(rnd, config, goal_, every=20) for rnd in common.states(2).tolist()]
    frozen = [r["frozen_distance"] for r in runs]
    flat = [d for ds in frozen for d in ds]
    return {
        "medians": dict(zip(("20", "40"), medians([r["distance"] for r in runs]), strict=True)),
        "frozen_median": float(np.median(flat)),
        "within_1": sum(d <= 1 for d in flat) / len(flat),
        "frozen": shares([r["frozen_period"] for r in runs]),
        "curve_median": medians([r["curve"] for r in runs]),
        "last": [r["distance"][-1] for r in runs],
        "frozen_mean": [sum(r["frozen_distance"]) / 2 for r in runs],
    }


def check_row(row, want):
    assert {n: row["distance"][n]["median"] for n in ("20", "40")} == pytest.approx(
        want["medians"], rel=1e-12
    )
    assert row["frozen_distance"]["median"] == pytest.approx(want["frozen_median"])
    assert row["frozen_within_1"] == want["within_1"]
    assert row["frozen"] == pytest.approx(want["frozen"])


def test_actuator_rows(short):
    document = actuator.run(2, workers=1)
    assert document["experiment"] == "actuator" and document["states"] == 2
    assert document["session"] == SHORT.as_dict()
    modes = ["increment", "variable", "velocity", "acceleration"]
    assert [row["mode"] for row in document["rows"]] == modes * 2
    assert [row["arithmetic"] for row in document["rows"]] == ["fixed"] * 4 + ["float"] * 4
    assert list(document["differences"]) == modes
    assert list(document["curves"]) == [
        f"{actuator.LABELS[m]}, {a}" for a in ("fixed", "float") for m in modes
    ]
    document = actuator.run(2, workers=1, arithmetic="fixed")
    assert [row["actuator"] for row in document["rows"]] == list(actuator.LABELS.values())
    assert document["differences"] == {}
    for row, mode in zip(document["rows"], modes, strict=True):
        want = expected_row(Config(actuator=mode))
        check_row(row, want)
        assert document["curves"][row["actuator"]]["median"] == pytest.approx(want["curve_median"])
        assert document["curves"][row["actuator"]]["every"] == 20


def test_representation_rows(short):
    document = representation.run(2, workers=1)
    assert document["experiment"] == "representation" and document["states"] == 2
    rows = document["rows"]
    labels = ["ramps"] + [
        name
        for name in (
            "boxes 4",
            "boxes 5",
            "boxes 9",
            "boxes 10",
            "tiles 2x5",
            "tiles 4x4",
            "tiles 4x5",
        )
        for _ in range(2)
    ]
    assert [r["encoder"] for r in rows] == labels
    assert [r["scale"] for r in rows] == ["as given"] + ["as given", "scaled"] * 7
    assert [r["c"] for r in rows[:3]] == [
        100,
        100,
        representation.scaled_c(Config(encoder="boxes", boxes=4)),
    ]
    assert [r["inputs"] for r in rows[1::2]] == [12, 15, 27, 30, 30, 48, 60]
    assert {r["arithmetic"] for r in rows} == {"fixed"}
    rnds = common.states(2).tolist()
    for k in (0, 1, 2, 14):
        row = rows[k]
        encoder, sizes = representation.ENCODINGS[(k + 1) // 2]
        session = SHORT.replace(c=row["c"])
        runs = [
            scalar_session(rnd, Config.from_options(encoder=encoder, **sizes), tuple(g), session)
            for rnd, g in zip(rnds, representation.goals_of(rnds).tolist(), strict=True)
        ]
        flat = [d for r in runs for d in r["frozen_distance"]]
        assert row["frozen_distance"]["median"] == pytest.approx(float(np.median(flat)))
        assert row["distance"]["40"]["median"] == pytest.approx(
            float(np.median([r["distance"][-1] for r in runs]))
        )


def test_representation_goals_depend_on_the_state_alone():
    every = representation.goals_of(np.arange(65536))
    assert len(np.unique(every, axis=0)) == representation.PLACES == 16
    assert every.min() >= -40 and every.max() <= 40
    assert (representation.goals_of([9, 3]) == every[[9, 3]]).all()


def test_fair_scale_by_hand():
    # boxes: one input of 1.00 per joint; tiles 4xT: four of 0.25 per joint
    assert representation.input_energy(Config(encoder="boxes", boxes=5)) == 3.0
    assert representation.input_energy(Config(encoder="tiles", tilings=4, tiles=5)) == 0.75
    ramps = representation.input_energy(Config())
    assert 0.75 < ramps < 3.0
    assert representation.scaled_c(Config(encoder="boxes", boxes=9)) == round(100 * ramps / 3)
    assert representation.scaled_c(Config(encoder="tiles", tilings=4, tiles=4)) == round(
        100 * ramps / 0.75
    )
    assert representation.scaled_c(Config()) == 100


@pytest.mark.parametrize(
    "encoder, sizes, want",
    [
        ("ramps", {}, "ramps"),
        ("boxes", {"boxes": 7}, "boxes 7"),
        ("tiles", {"tilings": 3, "tiles": 8}, "tiles 3x8"),
    ],
)
def test_representation_labels(encoder, sizes, want):
    assert representation.label(encoder, sizes) == want


def test_arithmetic_rows_and_pairs(short):
    document = arithmetic.run(2, workers=1)
    assert document["experiment"] == "arithmetic" and document["states"] == 2
    assert [row["arithmetic"] for row in document["rows"]] == ["fixed", "float"]
    fixed = expected_row(Config())
    floating = expected_row(Config(arithmetic="float"))
    check_row(document["rows"][0], fixed)
    check_row(document["rows"][1], floating)
    d = [b - a for a, b in zip(fixed["last"], floating["last"], strict=True)]
    frozen = [b - a for a, b in zip(fixed["frozen_mean"], floating["frozen_mean"], strict=True)]
    paired = document["paired"]
    assert paired["learned_difference"]["median"] == pytest.approx(float(np.median(d)))
    assert paired["frozen_difference"]["median"] == pytest.approx(float(np.median(frozen)))
    assert paired["float_closer"] == sum(x < 0 for x in d) / 2
    assert paired["float_farther"] == sum(x > 0 for x in d) / 2
    assert paired["level"] == sum(x == 0 for x in d) / 2
    assert list(document["curves"]) == ["fixed", "float"]


def test_paired_by_hand():
    fixed = {
        "distance": np.array([[9.0, 9, 9, 9], [4.0, 5, 6, 7]]),
        "frozen_distance": np.array([[1.0, 2, 3, 4], [3.0, 2, 1, 0]]),
    }
    floating = {
        "distance": np.array([[0.0, 0, 0, 0], [3.0, 5, 8, 6]]),
        "frozen_distance": np.array([[2.0, 2, 3, 4], [3.0, 2, 1, 4]]),
    }
    got = arithmetic.paired(fixed, floating)
    assert got["learned_difference"] == {"q25": -1.0, "median": -0.5, "q75": 0.5, "mean": 0.0}
    assert (got["float_closer"], got["float_farther"], got["level"]) == (0.5, 0.25, 0.25)
    # the frozen differences, averaged over the runs: 0.5, 0, 0, 2
    assert got["frozen_difference"] == {"q25": 0.0, "median": 0.25, "q75": 0.875, "mean": 0.625}


# -- the goal experiment against scalar machines -----------------------------------------


def scalar_goal(rnd, network, train_steps, every, tests):
    m = Machine(rnd, c=100, std=200, goal_inputs=(network == "goal inputs"))
    m.r = 13
    m.move_to(10, 10, 10)
    m.init()
    if network == "1982, one goal":
        m.steps(train_steps)
    else:
        for phase, done in enumerate(range(0, train_steps, every)):
            m.set_goal(*goal.goals_for([rnd], 0, phase)[0].tolist())
            m.eval()
            m.traces()
            m.steps(min(every, train_steps - done))
    m.c, m.std = 0, 0
    out = []
    for j in range(tests):
        g = goal.goals_for([rnd], 1, j)[0].tolist()
        start = FROZEN_STARTS[j % 5]
        m.move_to(*start)
        m.set_goal(*g)
        m.eval()
        m.traces()
        m.steps(goal.TEST_STEPS - TAIL)
        tail = []
        for _ in range(TAIL):
            m.steps(1)
            tail.append(tuple(m.position))
        out.append((math.dist(tail[-1], g), math.dist(start, g), least_period(tail)))
    return out


def test_goal_document_against_scalar_machines():
    document = goal.run(2, train_steps=50, every=20, tests=6, workers=1, arithmetic="fixed")
    assert {
        k: document[k]
        for k in ("experiment", "states", "train_steps", "every", "tests", "test_steps")
    } == {
        "experiment": "goal",
        "states": 2,
        "train_steps": 50,
        "every": 20,
        "tests": 6,
        "test_steps": 200,
    }
    assert document["bound"]["median"] == 0.0 and document["bound"]["within_5"] == 1.0
    rnds = common.states(2).tolist()
    starts = [
        math.dist(FROZEN_STARTS[j % 5], goal.goals_for([rnd], 1, j)[0].tolist())
        for rnd in rnds
        for j in range(6)
    ]
    assert document["start_distance"]["median"] == pytest.approx(float(np.median(starts)))
    assert [row["network"] for row in document["rows"]] == list(goal.NETWORKS)
    for row in document["rows"]:
        runs = [t for rnd in rnds for t in scalar_goal(rnd, row["network"], 50, 20, 6)]
        d = [t[0] for t in runs]
        assert row["distance"]["median"] == pytest.approx(float(np.median(d)))
        assert row["distance"]["mean"] == pytest.approx(sum(d) / len(d))
        assert row["within_5"] == pytest.approx(sum(x <= 5 for x in d) / len(d))
        assert row["closer"] == pytest.approx(sum(t[0] < t[1] for t in runs) / len(d))
        assert row["frozen"] == pytest.approx(shares([[t[2] for t in runs]]))


def test_goal_runs_networks_with_a_last_short_phase():
    got = goal.run_networks([45974], "goal inputs", train_steps=45, every=20, tests=1)
    want = scalar_goal(45974, "goal inputs", 45, 20, 1)
    assert got["distance"][0].tolist() == [want[0][0]]
    assert got["start_distance"][0].tolist() == [want[0][1]]
    assert got["period"][0].tolist() == [want[0][2]]


@pytest.mark.parametrize(
    "kwargs", [{"train_steps": 0}, {"every": 0}, {"tests": 0}, {"train_steps": -5}]
)
def test_goal_run_refuses(kwargs):
    with pytest.raises(ValueError, match="train_steps, every and tests must be positive"):
        goal.run(1, **kwargs)


@pytest.mark.parametrize(
    "network, goal_inputs",
    [("goal inputs", True), ("1982, moving goal", False), ("1982, one goal", False)],
)
def test_network_config(network, goal_inputs):
    assert goal.network_config(network) == Config(goal_inputs=goal_inputs)


def test_goals_for_every_point_of_the_workspace():
    table = goal.goals_for(np.arange(65536), 1, 0)
    assert table.shape == (65536, 3)
    assert set(np.unique(table).tolist()) == set(range(-40, 41))
    wide = goal.goals_for(np.arange(65536), 1, 0, reach=100)
    assert set(np.unique(wide).tolist()) == set(range(-100, 101))


@pytest.mark.parametrize("reach", [0, 101, -5])
def test_goals_outside_the_workspace_are_refused(reach):
    with pytest.raises(ValueError, match="range must be 1..100"):
        goal.goals_for([0], 1, 0, reach)


def test_the_default_goals_keep_the_payoff_in_a_cell_and_the_bound_at_zero():
    # the farthest default goal from any test start: P = d*d stays under 32,768
    corners = [(a, b, c) for a in (-40, 40) for b in (-40, 40) for c in (-40, 40)]
    farthest = max(math.dist(s, g) for s in FROZEN_STARTS for g in corners)
    assert 172 < farthest < 181 and farthest**2 < 32768
    gaps = max(abs(s[i] - g[i]) for s in FROZEN_STARTS for g in corners for i in range(3))
    assert gaps == 120 <= goal.TEST_STEPS


def test_goal_row_by_hand():
    result = {
        "distance": np.array([[1.0, 6.0], [5.0, 12.0]]),
        "start_distance": np.array([[2.0, 5.0], [5.0, 20.0]]),
        "period": np.array([[1, 2], [0, 1]]),
    }
    assert goal._row("x", result) == {
        "network": "x",
        "distance": {
            "q25": 4.0,
            "median": 5.5,
            "q75": 7.5,
            "mean": 6.0,
            "n": 2,
            "n_effective": 2.0,
            "block": 1,
            "interval": [3.0, 9.0],
        },
        # two tests: a resample of them is (0, 0), (0, 1) or (1, 1), medians 3.5, 5.5, 8.5
        "distance_over_tests": {"estimate": 5.5, "interval": [3.5, 8.5], "clusters": 2},
        "within_5": 0.5,
        "within_5_interval": pytest.approx(list(share_interval(1, 2))),  # 2 states, one share
        "within_5_n_effective": 2.0,
        "closer": 0.5,
        "closer_interval": pytest.approx([0.0126, 0.9874], abs=1e-4),  # 1 of 2, exact
        "closer_n_effective": 2.0,
        "frozen": {"stopped": 0.5, "oscillating": 0.25, "cycle": 0.0, "unsettled": 0.25},
    }


# -- the printed tables, from hand-made documents -----------------------------------------


def test_goal_table():
    row = {
        "network": "goal inputs",
        "arithmetic": "fixed",
        "distance": {
            "median": 12.345,
            "q25": 3.04,
            "q75": 100.06,
            "interval": [10.0, 14.5],
            "n_effective": 566.4,
        },
        "within_5": 0.125,
        "within_5_interval": [0.0625, 0.25],
        "closer": 0.875,
        "closer_interval": [0.75, 1.0],
        "frozen": {"stopped": 1.0},
    }
    document = {
        "states": 4096,
        "train_steps": 10000,
        "every": 500,
        "tests": 5,
        "test_steps": 200,
        "start_distance": {"median": 98.76},
        "bound": {"median": 0.0, "within_5": 1.0},
        "rows": [row, {**row, "arithmetic": "float", "network": "1982, one goal"}],
        "compared": [
            {
                "arithmetic": "fixed",
                "against": "1982, one goal",
                "difference": -3.456,
                "interval": [-4.5, -2.25],
                "n": 4096,
                "n_effective": 812.3,
                "over_tests": {"interval": [-5.0, -1.0], "lower_in": 4, "clusters": 5},
                "sign_test_p": 0.0123,
            }
        ],
    }
    assert goal.format_table(document) == (
        "the moving goal: 4,096 RND states, 10,000 learning steps (goal moved every 500),\n"
        "then 5 unseen goals each, 200 steps\n"
        "distance to an unseen goal at the start: median 98.8\n"
        "the control, a perfect controller that knows the goal: median 0.0, d<=5 100%\n"
        "in fixed point (16-bit cells):\n"
        "network              median d     95% interval  n_eff   d<=5  closer  stopped\n"
        "goal inputs              12.3   [10.00, 14.50]    566    12%     88%     100%\n"
        "in float64:\n"
        "network              median d     95% interval  n_eff   d<=5  closer  stopped\n"
        "1982, one goal           12.3   [10.00, 14.50]    566    12%     88%     100%\n"
        "shares in fixed, exact 95% intervals at n_eff: goal inputs d<=5 12% [6.2%, 25%],\n"
        "closer 88% [75%, 100%]\n"
        "shares in float, exact 95% intervals at n_eff: 1982, one goal d<=5 12% [6.2%,\n"
        "25%], closer 88% [75%, 100%]\n"
        "fixed, goal inputs less 1982, one goal (mean d per state): -3.46 [-4.50, -2.25]\n"
        "(4,096 states, 812 effective); over the 5 tests [-5.00, -1.00], lower in 4 of\n"
        "them; sign test p = 0.012\n"
    )
    old = {**document, "compared": [{"arithmetic": "fixed", "against": "x", "sign_test_p": 0.5}]}
    assert goal.format_table(old).endswith("\nfixed: goal inputs against x p = 0.5\n")
    wide = goal.format_table(document, wide=True).splitlines()
    assert (
        wide[5].split()
        == (
            "network median d q25 q75 95% interval n_eff d<=5 closer stopped d<=5 95% closer 95%"
        ).split()
    )
    assert wide[6].endswith("100%    [6%, 25%]  [75%, 100%]")
    assert "    3.0  100.1" in wide[6]


def _short_row():
    return {
        **_row(),
        "frozen_distance": {"median": 3.1649, "interval": [2.8312, 13.6], "n_effective": 565.5},
        "frozen_within_1_interval": [0.0, 0.125],
        "bound": {"frozen_distance": 0.0},
    }


SHORT_HEADER = "  d@2000 frozen d     95% interval  n_eff bound  d<=1  stop"
SHORT_ROW = "   14.24     3.16    [2.83, 13.60]    566   0.0    3%    0%"
WIDE_TAIL = "  frozen 95% interval  n_eff  d<=1 95% interval  bound"
WIDE_ROW_TAIL = "        [2.83, 13.60]    566          [0%, 12%]    0.0"


def test_the_short_and_the_wide_columns():
    assert common.short_header((1000, 2000)) == SHORT_HEADER
    assert common.short_columns(_short_row(), (1000, 2000)) == SHORT_ROW
    assert len(SHORT_ROW) == len(SHORT_HEADER) == 59
    assert common.short_columns(
        {**_short_row(), "frozen_distance": {"median": 3.1649, "interval": [2.8312, 13.6]}},
        (1000, 2000),
    ) == SHORT_ROW.replace("    566", "      -")
    assert common.figure_header((1000, 2000), True) == HEADER + WIDE_TAIL
    got = common.figure_columns(_short_row(), (1000, 2000))
    assert (
        got == "    5.10   14.24      3.16     3%       0%     99%    25%    100%" + WIDE_ROW_TAIL
    )
    assert len(got) == len(HEADER + WIDE_TAIL)


def test_actuator_table():
    document = {
        "states": 16384,
        "session": {"learn_steps": [1000, 2000]},
        "rows": [
            {"actuator": "increment", "arithmetic": "fixed", **_short_row()},
            {"actuator": "velocity (=inc)", "arithmetic": "float", **_short_row()},
        ],
        "differences": {
            "increment": {
                "differ": True,
                "difference": 1.2,
                "interval": [0.8, 1.6],
                "n": 16384,
                "n_effective": 512,
            },
            "velocity": {"differ": False},
        },
    }
    title = (
        "actuator modes on Appendix A's task, 16,384 RND states\n"
        "(medians; frozen: 5 runs of 100 steps per state; bound: a perfect controller's)\n"
    )
    assert actuator.format_table(document) == title + (
        "in fixed point (16-bit cells):\n"
        "mode            " + SHORT_HEADER + "\n"
        "increment       " + SHORT_ROW + "\n"
        "in float64:\n"
        "mode            " + SHORT_HEADER + "\n"
        "velocity (=inc) " + SHORT_ROW + "\n"
        "d<=1 in fixed, exact 95% interval at n_eff: increment 3.0% [0%, 12%]\n"
        "d<=1 in float, exact 95% interval at n_eff: velocity (=inc) 3.0% [0%, 12%]\n"
        "fixed against float, frozen d: differ for increment; no difference measured for\n"
        "velocity; fixed - float, mean frozen d per state: increment +1.20 [0.80, 1.60]\n"
        "(16,384 states, 512 effective)\n"
    )
    wide = actuator.format_table(document, wide=True).splitlines()
    assert wide[3] == "mode            " + HEADER + WIDE_TAIL
    assert wide[4].endswith(WIDE_ROW_TAIL)
    assert max(len(line) for line in actuator.format_table(document).splitlines()) <= 80


def _ranked(encoder: str, apart: bool, **against) -> dict:
    return {
        "arithmetic": "fixed",
        "scale": "scaled",
        "encoder": encoder,
        "apart_from_next": apart,
        **against,
    }


def test_representation_table():
    over_goals = {"estimate": 3.6, "interval": [3.16, 4.12], "clusters": 16}
    document = {
        "states": 1024,
        "places": 16,
        "session": {"learn_steps": [1000, 2000]},
        "rows": [
            {
                "encoder": "tiles 4x5",
                "c": 275,
                "inputs": 60,
                "arithmetic": "fixed",
                **_short_row(),
                "frozen_over_goals": over_goals,
            }
        ],
        "order": [
            _ranked("ramps", True, lower_in=11, goals=16),
            _ranked("tiles 4x5", False),
        ],
        "order_learned": [
            _ranked("tiles 4x5", False, lower_in=9, goals=16),
            _ranked("ramps", False),
        ],
    }
    assert representation.format_table(document) == (
        "ramps, boxes and tiles on Appendix A's task, 1,024 RND states,\n"
        "each at one of 16 goals drawn in -40..40\n"
        "(medians; C as given, and scaled to the inputs' mean sum of x^2)\n"
        "in fixed point (16-bit cells):\n"
        "encoder      C  in" + SHORT_HEADER + "\n"
        "tiles 4x5  275  60" + SHORT_ROW + "\n"
        "d<=1 in fixed, exact 95% interval at n_eff: tiles 4x5 C 275 3.0% [0%, 12%]\n"
        "frozen d in fixed, 95% interval over the 16 goals (cluster bootstrap): tiles 4x5\n"
        "C 275 [3.16, 4.12]\n"
        "most precise first by frozen (fixed, C scaled; < the paired difference over the\n"
        "goals excludes 0, ~ not; lower in k/n goals): ramps < (11/16) tiles 4x5\n"
        "most precise first by d@2000 (fixed, C scaled; < the paired difference over the\n"
        "goals excludes 0, ~ not; lower in k/n goals): tiles 4x5 ~ (9/16) ramps\n"
    )
    assert "name" not in document["rows"][0]


def test_arithmetic_table():
    paired = {
        "float_closer": 0.5,
        "float_farther": 0.25,
        "level": 0.25,
        "learned_difference": {"median": -0.125},
        "learned_sign_test_p": 0.0312,
    }
    document = {
        "states": 16384,
        "session": {"learn_steps": [1000, 2000]},
        "rows": [{"arithmetic": "float", **_short_row()}],
        "paired": paired,
    }
    table = (
        "fixed point against float64 on Appendix A's task, 16,384 RND states (medians)\n"
        "arithmetic  " + SHORT_HEADER + "\n"
        "float       " + SHORT_ROW + "\n"
    )
    assert arithmetic.format_table(document) == table + (
        "state by state after 2,000 steps: float closer 50%, farther 25%, level 25%;\n"
        "median difference -0.12 (paired sign test p = 0.031)\n"
    )
    del paired["learned_sign_test_p"]
    assert arithmetic.format_table(document).endswith("median difference -0.12\n")
    # the paired effect, where measured, leads
    paired["learned"] = {
        "difference": -0.2,
        "interval": [-0.3, -0.1],
        "n": 16384,
        "n_effective": 566,
    }
    assert arithmetic.format_table(document) == table + (
        "float - fixed, mean d@2000: -0.20 [-0.30, -0.10] (16,384 states, 566 effective);\n"
        "state by state after 2,000 steps: float closer 50%, farther 25%, level 25%;\n"
        "median difference -0.12\n"
    )
    # the share closer with its exact interval, the frozen effect after
    paired["float_closer_interval"] = [0.4567, 0.5432]
    paired["frozen"] = {**paired["learned"], "difference": 0.5, "interval": [0.25, 0.75]}
    assert arithmetic.format_table(document) == table + (
        "float - fixed, mean d@2000: -0.20 [-0.30, -0.10] (16,384 states, 566 effective);\n"
        "state by state after 2,000 steps: float closer 50% [46%, 54%], farther 25%,\n"
        "level 25%; median difference -0.12; fixed - float, mean frozen d: +0.50 [0.25,\n"
        "0.75] (16,384 states, 566 effective)\n"
    )


def test_arithmetic_paired_gives_the_share_closer_an_exact_interval():
    fixed = {"distance": np.array([[9.0, 9, 9, 9]]), "frozen_distance": np.ones((1, 4))}
    floating = {"distance": np.array([[1.0, 1, 1, 10]]), "frozen_distance": np.ones((1, 4))}
    got = arithmetic.paired(fixed, floating)
    assert got["float_closer"] == 0.75 and got["float_closer_n_effective"] == 4.0
    assert got["float_closer_interval"] == pytest.approx(list(share_interval(3, 4)))


def test_goal_progress_counts_every_network_s_machine_steps():
    told = []
    goal.run(
        3,
        train_steps=10,
        every=5,
        tests=2,
        workers=1,
        chunk=2,
        progress=lambda done, total: told.append((done, total)),
    )
    per_state = 10 + 2 * goal.TEST_STEPS
    rewarded = 2 * 3 * 2000  # and the goal-only evaluation's 2,000 steps in each arithmetic
    total = 2 * 3 * 3 * per_state + rewarded  # two arithmetics, three networks, three states
    assert told[-1] == (total, total) and len(told) == 2 * 3 * 2 + 2 * 2
    assert told[0] == (2 * per_state, total)


def test_workers_default_to_the_cores_this_process_may_use():
    import os

    from asn.census.runners import worker_count

    assert worker_count(None) == len(os.sched_getaffinity(0))


def test_make_batch_defaults_are_appendix_a():
    b = common.make_batch([45974], Config(encoder="boxes"))
    assert b.position.tolist() == [[10, 10, 10]]
    assert (b.c.tolist(), b.std.tolist(), b.reinforcement.tolist()) == ([100], [200], [13])


def test_a_task_is_frozen():
    import dataclasses

    task = common.Task(double, (("plus", 1),), np.array([1]), 1)
    with pytest.raises(dataclasses.FrozenInstanceError):
        task.steps = 2


def test_run_session_defaults_to_appendix_a_goal():
    got = common.run_session([45974], Config(encoder="tiles"), session=SHORT)
    want = scalar_session(45974, Config(encoder="tiles"))
    assert got["distance"][:, 0].tolist() == pytest.approx(want["distance"], rel=1e-12)
    assert got["frozen_period"][:, 0].tolist() == want["frozen_period"]


def where(rnds):
    import os

    return {"rnd": rnds, "pid": np.array([os.getpid()])}


class Counting(ThreadPoolExecutor):
    def __init__(self):
        super().__init__(1)
        self.submitted = 0

    def submit(self, *args, **kwargs):
        self.submitted += 1
        return super().submit(*args, **kwargs)


@pytest.mark.parametrize(
    "tasks, workers, here",
    [
        (2, 1, True),  # one worker: in this process
        (1, 2, True),  # one task: in this process
        (2, 2, False),  # a pool of two
        (3, 2, False),
    ],
)
def test_where_tasks_run(tasks, workers, here):
    import os

    jobs = [common.Task(where, (), np.array([k]), 1) for k in range(tasks)]
    got = common.run_tasks(jobs, workers=workers)
    assert [int(r["rnd"][0]) for r in got] == list(range(tasks))
    assert all((int(r["pid"][0]) == os.getpid()) == here for r in got)


@pytest.mark.parametrize("tasks, workers", [(1, None), (1, 1), (2, 1), (3, 4)])
def test_an_executor_given_runs_every_task(tasks, workers):
    jobs = [common.Task(where, (), np.array([k]), 1) for k in range(tasks)]
    with Counting() as pool:
        got = common.run_tasks(jobs, pool, workers=workers)
    assert pool.submitted == tasks and len(got) == tasks


@pytest.mark.parametrize(
    "affinity, cpu_count, want",
    [
        ({0: {3}}, 8, 1),  # this process may use one core
        ({0: {0, 1, 2}}, 8, 3),
        (None, 3, 3),  # no affinity: every core
        (None, None, 1),  # cores unknown: one
    ],
)
def test_default_workers(affinity, cpu_count, want, monkeypatch):
    import os

    if affinity is None:
        monkeypatch.delattr(os, "sched_getaffinity", raising=False)
    else:
        monkeypatch.setattr(os, "sched_getaffinity", lambda pid: affinity.get(pid, {0, 1, 2, 3}))
    monkeypatch.setattr(os, "cpu_count", lambda: cpu_count)
    from asn.census.runners import worker_count

    assert worker_count(None) == want


def test_sessions_record_no_curve_unless_asked():
    (got,) = common.sessions([Config(joints=3, encoder="boxes")], [1, 2], session=SHORT, workers=1)
    assert "curve" not in got and got["distance"].shape == (2, 2)


def test_goal_constants_are_the_documented_method():
    # README, "the moving goal": 10,000 learning steps, the goal moved every 500,
    # then 5 unseen goals of 100 steps each, from generators seeded by 1982
    assert (goal.TRAIN_STEPS, goal.EVERY, goal.TESTS, goal.TEST_STEPS) == (10000, 500, 5, 200)
    assert (goal.GOAL_RANGE, goal.ARITHMETIC) == (40, "both")
    assert goal.SEED == 1982


@pytest.mark.parametrize("what, phase", [(0, 0), (0, 7), (1, 2)])
def test_goals_for_are_the_seeded_generator_s(what, phase):
    table = np.random.default_rng([1982, what, phase]).integers(-40, 41, size=(65536, 3))
    rnds = [0, 45974, 65535]
    assert goal.goals_for(rnds, what, phase).tolist() == table[rnds].tolist()


def test_curve_figures_refuse_names_and_results_of_other_lengths():
    with pytest.raises(ValueError):
        common.curve_summary(["a"], [{"curve": np.ones((1, 1))}] * 2, 10)


# (choice, arithmetics run): --arithmetic as the library reads it
ARITHMETIC_CHOICES = [("fixed", ("fixed",)), ("float", ("float",)), ("both", ("fixed", "float"))]


@pytest.mark.parametrize("choice, want", ARITHMETIC_CHOICES)
def test_arithmetics(choice, want):
    assert common.arithmetics(choice) == want
    pairs = common.in_arithmetics([Config(), Config(encoder="boxes")], choice)
    assert [a for a, _ in pairs] == [a for a in want for _ in range(2)]
    assert [c.arithmetic for _, c in pairs] == [a for a, _ in pairs]
    assert [c.encoder for _, c in pairs] == ["ramps", "boxes"] * len(want)


def test_an_unknown_arithmetic_is_refused():
    with pytest.raises(ValueError, match="fixed, float or both, not 'half'"):
        common.arithmetics("half")


def _frozen(rows):
    return {"frozen_distance": np.array(rows, dtype=float)}


# (fixed, float, p, difference, differ): one frozen run per state, six states
DIFFERENCES = [
    ([[1] * 6], [[2] * 6], 2 / 64, -1.0, True),  # all six 1 closer in fixed
    ([[1] * 6], [[1] * 6], 1.0, 0.0, False),  # level
    ([[1, 2, 3, 4, 5, 6]], [[2, 1, 4, 3, 6, 5]], 1.0, 0.0, False),  # 3 up, 3 down
    ([[1, 1, 1, 1, 1, 2]], [[1, 1, 1, 1, 1, 3]], 1.0, -1 / 6, False),  # one signed pair
]


@pytest.mark.parametrize("fixed, floating, p, difference, differ", DIFFERENCES)
def test_arithmetic_difference_by_hand(fixed, floating, p, difference, differ):
    got = common.arithmetic_difference(_frozen(fixed), _frozen(floating))
    assert got["sign_test_p"] == pytest.approx(p)
    assert got["difference"] == pytest.approx(difference)
    assert got["differ"] is differ
    assert (got["n"], got["n_effective"]) == (6, 6.0)


def test_medians_apart_with_no_paired_difference_do_not_differ():
    # six states, two runs each: the per-state means tie (1.5 both ways), so
    # the paired difference is 0 in every state, though the medians' spreads differ
    fixed = [[1, 1, 1, 1, 1, 1], [2, 2, 2, 2, 2, 2]]
    floating = [[0, 0, 0, 0, 0, 0], [3, 3, 3, 3, 3, 3]]
    got = common.arithmetic_difference(_frozen(fixed), _frozen(floating))
    assert got["sign_test_p"] == 1.0 and got["interval"] == [0.0, 0.0]
    assert got["differ"] is False


def test_the_arithmetic_s_paired_effect_of_float_against_fixed():
    from asn.census.states import cycle_states

    rnds = cycle_states(4)
    fixed = {
        "rnd": rnds,
        "distance": np.array([[9.0] * 4, [3.0, 4.0, 5.0, 6.0]]),
        "frozen_distance": np.array([[2.0, 2.0, 2.0, 2.0]]),
    }
    floating = {
        "rnd": rnds,
        "distance": np.array([[9.0] * 4, [1.0, 1.0, 1.0, 1.0]]),
        "frozen_distance": np.array([[1.0, 1.0, 1.0, 1.0]]),
    }
    got = arithmetic.paired(fixed, floating)["learned"]
    assert got["difference"] == -3.5 and got["differ"] is True  # float - fixed after learning
    assert (got["n"], got["n_effective"]) == (4, 4.0)
    assert arithmetic.paired(fixed, floating)["frozen"]["difference"] == 1.0  # fixed - float
