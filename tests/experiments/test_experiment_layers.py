"""`asn experiment layers`: its figures against scalar machines, its command.

The experiment's method run on one scalar Machine per state is the
definition; the batch's figures must equal it. Then the command: its table,
a rerun, its JSON, its figures and its refusals, on a short schedule.
"""

import json
import math

import numpy as np
import pytest

from asn import Machine
from asn.commands.experiment import main as experiment_main
from asn.experiments import layers

STATES = [45974, 0, 12345, 65535]


def in_region(position):
    return all(abs(p - g) <= layers.GOAL_RADIUS for p, g in zip(position, layers.GOAL, strict=True))


def scalar_run(rnd, network, episodes, episode_steps):
    """The method on one Machine: per episode (reached, first step, end
    distance, within RADIUS), and per start the frozen run's (reached, distance, near)."""
    m = Machine(rnd, c=100, std=200, **layers.network_config(network).to_dict())
    m.r = 13
    m.move_to(*layers.STARTS[0])
    m.init()
    out = []
    for e in range(episodes):
        m.move_to(*layers.STARTS[e % len(layers.STARTS)])
        first, close = 0, False
        for t in range(1, episode_steps + 1):
            m.step()
            if not first and in_region(m.position):
                first = t
            close = close or math.dist(m.position, layers.GOAL) <= layers.RADIUS
        out.append((first > 0, first, math.dist(m.position, layers.GOAL), close))
    m.c, m.std = 0, 0
    frozen = []
    for start in layers.STARTS:
        m.move_to(*start)
        near, inside = False, False
        for _ in range(layers.FROZEN_STEPS):
            m.step()
            near = near or math.dist(m.position, layers.GOAL) <= layers.RADIUS
            inside = inside or in_region(m.position)
        frozen.append((inside, math.dist(m.position, layers.GOAL), near))
    return out, frozen


@pytest.fixture
def short(monkeypatch):
    monkeypatch.setattr(layers, "FROZEN_STEPS", 15)
    monkeypatch.setattr(layers, "CONTROL_EPISODES", 3)


@pytest.mark.parametrize(
    "network",
    [
        "one layer",
        "two layers, H=4",
        "two layers, H=8, critic",
        "one layer, no obstacle",
        "detour, one layer, no wall",
    ],
)
def test_the_figures_are_the_scalar_machines(network, short):
    got = layers.run_network(STATES, network, episodes=3, episode_steps=300)
    if network == "one layer, no obstacle":
        assert got["reached"].any() and (got["steps"] > 1).any()  # something to count
        assert (got["reached"] != got["near"]).any()  # the region is not the ball
    for k, rnd in enumerate(STATES):
        episodes, frozen = scalar_run(rnd, network, 3, 300)
        assert got["reached"][:, k].tolist() == [e[0] for e in episodes]
        assert got["steps"][:, k].tolist() == [e[1] for e in episodes]
        assert got["end"][:, k].tolist() == pytest.approx([e[2] for e in episodes], abs=1e-12)
        assert got["near"][:, k].tolist() == [e[3] for e in episodes]
        assert got["frozen_reached"][:, k].tolist() == [f[0] for f in frozen]
        assert got["frozen_distance"][:, k].tolist() == pytest.approx([f[1] for f in frozen])
        assert got["frozen_near"][:, k].tolist() == [f[2] for f in frozen]


def test_the_task_is_the_documented_one():
    """The README's task: its wall, starts, schedule and radius."""
    assert layers.TASK == "obstacle" and layers.GOAL == (0, 0, 0)
    assert layers.OBSTACLE == ((15, 25), (-40, 40), (-40, 40))
    assert layers.STARTS == ((60, 0, 0), (50, 20, -20), (70, -25, 15), (45, 10, 30))
    assert (layers.EPISODES, layers.EPISODE_STEPS, layers.FROZEN_STEPS) == (20, 500, 200)
    assert layers.RADIUS == 5.0
    assert {name: layers.network_config(name).hidden for name in layers.NETWORKS} == {
        "one layer": 0,
        "two layers, H=4": 4,
        "two layers, H=8": 8,
        "two layers, H=16": 16,
        "one layer, critic": 0,
        "two layers, H=8, critic": 8,
        "one layer, no obstacle": 0,
        "detour, one layer": 0,
        "detour, one layer, ACE": 0,
        "detour, two layers, H=8, ACE": 8,
        "detour, one layer, no wall": 0,
    }
    assert layers.network_config("one layer, no obstacle").obstacle is None
    assert layers.network_config("detour, one layer, no wall").obstacle is None
    critics = [name for name in layers.NETWORKS if layers.network_config(name).critic]
    assert critics[:2] == ["one layer, critic", "two layers, H=8, critic"]
    for name in critics[2:]:  # the detour's: BSA83's ACE with gamma 0.99
        config = layers.network_config(name)
        assert (config.beta, config.gamma, config.critic_trace) == (50, 99, 80)
    detours = [name for name in layers.NETWORKS if name.startswith("detour")]
    for name in detours:  # +100 within 5 of the goal, -1 a step
        config = layers.network_config(name)
        assert (config.evaluation, config.goal_radius, config.step_cost) == ("goal", 5, 1)
        assert config.trace == 0
        assert (config.obstacle == layers.OBSTACLE) == (not name.endswith("no wall"))
    for name in critics[:2]:  # BSA83's critic, every step evaluated, no traces
        config = layers.network_config(name)
        assert (config.beta, config.gamma, config.critic_trace) == (50, 95, 80)
        assert config.evaluation == "every-step" and config.trace == 0
        assert config.obstacle == layers.OBSTACLE


def test_the_task_blocks_every_straight_way():
    """Each start's straight line to the goal meets the wall (checked at 1000 points)."""
    for start in layers.STARTS:
        points = np.outer(np.linspace(0, 1, 1001), start)
        inside = np.all(
            [
                (lo <= points[:, j]) & (points[:, j] <= hi)
                for j, (lo, hi) in enumerate(layers.OBSTACLE)
            ],
            axis=0,
        )
        assert inside.any(), start
        assert not all(lo <= p <= hi for p, (lo, hi) in zip(start, layers.OBSTACLE, strict=True))
        assert start[0] > layers.OBSTACLE[0][1]  # behind the wall


def test_a_row_counts_what_it_says():
    from asn.experiments.measures import evidence, share_evidence

    rnds = np.array([45974, 0, 12345, 65535])
    result = {
        "rnd": rnds,
        "reached": np.array([[True, False, False, False], [True, True, False, False]]),
        "steps": np.array([[3, 0, 0, 0], [10, 30, 0, 0]]),
        "end": np.array([[1.0, 9.0, 9.0, 9.0], [2.0, 4.0, 6.0, 8.0]]),
        "near": np.array([[False, False, False, False], [True, False, False, False]]),
        "frozen_reached": np.array([[True, False, False, False]]),
        "frozen_near": np.array([[False, False, False, True]]),
        "frozen_distance": np.array([[1.0, 2.0, 3.0, 4.0]]),
    }
    row = layers._row("two layers, H=8", result)
    assert row["reached_last"] == share_evidence([True, True, False, False], rnds)
    assert row["reached_last"]["share"] == 0.5 and row["reached_last"]["n"] == 4
    assert row["reached_by_episode"] == [0.25, 0.5]
    assert (row["reached_first"], row["reached_ever"]) == (0.25, 0.5)
    assert row["reached_runs"] == [3, 8] and (row["states"], row["episodes"]) == (4, 2)
    assert row["steps_last"]["median"] == 20.0 and row["end_last"]["median"] == 5.0
    assert row["frozen_reached"]["share"] == 0.25 and row["distance"]["median"] == 2.5
    assert row["frozen_reached"] == share_evidence(result["frozen_reached"], rnds)
    assert row["distance"]["interval"] == evidence(result["frozen_distance"], rnds)["interval"]
    assert (
        row["distance"]["n_effective"] == evidence(result["frozen_distance"], rnds)["n_effective"]
    )
    assert (row["near_last"], row["frozen_near"]) == (0.25, 0.25)
    assert row["hidden"] == 8 and row["obstacle"] is True and row["encoder"] == "ramps"
    result["reached"][-1] = False
    assert layers._row("one layer", result)["steps_last"] is None
    control = layers._control_row(result)
    assert control["encoder"] == "q-boxes" and control["first_episode"] == 1
    assert control["runs"] == rnds.tolist() and control["arithmetic"] is None
    result["reached"][:] = False
    assert layers._control_row(result)["first_episode"] == 0


def test_the_refusals():
    with pytest.raises(ValueError, match="network must be one of"):
        layers.network_config("three layers")
    with pytest.raises(ValueError, match="must be positive"):
        layers.run(2, episodes=0)


# -- the command ----------------------------------------------------------------------

ARGS = [
    "layers",
    "--count",
    "3",
    "--workers",
    "1",
    "--no-progress",
    "--episodes",
    "2",
    "--episode-steps",
    "40",
]


def _run(extra, capsys):
    status = experiment_main([*ARGS, *extra])
    out, err = capsys.readouterr()
    return status, out, err


def _quiet(argv):
    import contextlib
    import io

    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        status = experiment_main([*ARGS, *argv])
    return status, out.getvalue(), err.getvalue()


@pytest.fixture(scope="module")
def command_runs(tmp_path_factory):
    """The command on the short schedule twice: with --json (and --plot, where
    matplotlib is), then plain, the rerun; and once --wide in float alone."""
    try:
        import matplotlib  # noqa: F401

        plotted = True
    except ImportError:
        plotted = False
    folder = tmp_path_factory.mktemp("layers")
    extra = ["--json", str(folder / "layers.json")] + (["--plot", str(folder)] if plotted else [])
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(layers, "FROZEN_STEPS", 15)
        patch.setattr(layers, "CONTROL_EPISODES", 3)
        first = _quiet(extra)
        again = _quiet([])
        wide = _quiet(["--wide", "--arithmetic", "float", "--no-control"])
    return folder, plotted, first, again, wide


def test_the_command_prints_its_table_and_a_rerun_agrees(command_runs):
    folder, plotted, (status, told, err), (again, first, err_again), wide = command_runs
    assert status == again == wide[0] == 0 and err == err_again == wide[2] == ""
    written = sorted(
        ["layers.json"] + (["layers-frozen.png", "layers-reached.png"] if plotted else [])
    )
    assert told.startswith(first)  # the rerun's table, then a line for each file
    assert sorted(told[len(first) :].splitlines()) == [f"wrote {folder / n}" for n in written]
    lines = first.splitlines()
    document = json.loads((folder / "layers.json").read_text())
    # blank, arithmetic, header; networks; the rows beside the control; control, bound
    beside = {"fixed": [*layers.BUDGET_ROWS, *layers.TABLE_ROWS], "float": [*layers.BUDGET_ROWS]}
    blocks = {kind: 3 + len(layers.NETWORKS) + len(beside[kind]) + 2 for kind in beside}
    tail = layers._legend(document) + layers._control_note(document)
    assert len(lines) == 3 + sum(blocks.values()) + len(tail)
    assert lines[len(lines) - len(tail) :] == tail
    assert "3 RND states" in lines[0] and "2 episodes of 40" in lines[1]
    for kind, at in (("fixed", 3), ("float", 3 + blocks["fixed"])):
        assert lines[at : at + 3] == ["", f"{kind}:", layers._header(False)]
        names = [line[: layers.NAME].rstrip() for line in lines[at + 3 : at + blocks[kind]]]
        assert names == [
            *layers.NETWORKS,
            *beside[kind],
            layers.CONTROL,
            "perfect controller (bound)",
        ]
    assert max(map(len, lines)) <= 80
    assert "1.5 times the ASN's learning" in first  # 3 control episodes against 2
    assert "Q's table, one layer, fixed 0/4" in first
    shown = wide[1].splitlines()
    assert max(map(len, shown)) > 80 and "float:" in shown and "fixed:" not in shown
    assert layers.CONTROL not in wide[1]


def test_the_json_and_the_figures(command_runs):
    folder, plotted, (status, _, _), _, _ = command_runs
    assert status == 0
    document = json.loads((folder / "layers.json").read_text())
    assert document["experiment"] == "layers" and document["task"] == "obstacle"
    assert document["obstacle"] == [[15, 25], [-40, 40], [-40, 40]]
    assert [row["network"] for row in document["rows"]] == [*layers.NETWORKS] * 2
    assert [row["arithmetic"] for row in document["rows"]] == ["fixed"] * 11 + ["float"] * 11
    assert [(row["network"], row["arithmetic"]) for row in document["control_rows"]] == [
        *((name, "fixed") for name in (*layers.BUDGET_ROWS, *layers.TABLE_ROWS)),
        *((name, "float") for name in layers.BUDGET_ROWS),
    ]
    assert [row["episodes"] for row in document["control_rows"]] == [3, 3, 2, 2, 3, 3]
    assert all(row["states"] == 2 for row in document["control_rows"])
    assert document["budget"] == {"steps": 80, "control_steps": 120, "ratio": 1.5}
    for row in document["rows"] + document["control_rows"] + [document["control"]]:
        for figure in ("reached_last", "frozen_reached", "distance"):
            assert {"n", "n_effective", "interval"} <= set(row[figure])
            assert 0 < row[figure]["n_effective"] <= row[figure]["n"] == row["states"]
    assert all(len(row["reached_by_episode"]) == 2 for row in document["rows"])
    assert len(document["control"]["reached_by_episode"]) == 3  # its own episodes
    assert document["control"]["episodes"] == 3
    assert document["bound"] == {
        "steps": [87, 71, 91, 66],
        "reached_in_episode": False,
        "reached_frozen": False,
    }
    if not plotted:
        pytest.skip("matplotlib is not installed: no figures")
    assert sorted(p.name for p in folder.iterdir()) == [
        "layers-frozen.png",
        "layers-reached.png",
        "layers.json",
    ]


@pytest.mark.parametrize(
    "argv, message",
    [
        (["layers", "--episodes", "0"], "argument --episodes: must be 1..1000"),
        (["layers", "--episode-steps", "x"], "argument --episode-steps"),
        (["layers", "--plot", "/dev/null/folder", "--count", "1"], "cannot make the folder"),
    ],
)
def test_bad_arguments_are_one_line(argv, message, capsys):
    try:
        status = experiment_main(argv)
    except SystemExit as exit:
        status = exit.code
    _, err = capsys.readouterr()
    assert status == 2 and err.count("\n") == 1 and message in err


# -- the detour objective's control and bound ---------------------------------------


def test_the_bound_is_the_fewest_steps_round_the_wall():
    """A breadth-first search: straight in without the wall, round it with."""
    assert layers.perfect_steps([(14, 0, 0), (0, 30, 0)], low=-10, high=40) == [9, 25]
    assert layers.perfect_steps([(20, 0, 0)]) == [-1]  # inside the wall: never
    assert layers.perfect_steps([(3, 4, 0)]) == [0]
    assert layers.perfect_steps([(60, 0, 0)]) == [87]
    # round the wall: y out to 41 while x comes to 26, then both in to the ball of 5
    assert 41 < layers.perfect_steps([(60, 0, 0)])[0] < 60 + 41


@pytest.mark.parametrize(
    "position, r",
    [((0, 0, 0), 100), ((5, -5, 5), 100), ((6, 0, 0), -1), ((101, 0, 0), -100), ((30, 9, 9), -1)],
)
def test_the_controls_payoff_is_the_detour_objective(position, r):
    assert layers.detour_payoff(position) == r
    config = layers.network_config("detour, one layer")
    from asn.core.evaluation import Learning

    assert Learning(config).reinforcement(0, 0, 1, position, layers.GOAL) == r


def test_the_control_moves_as_the_arm_and_is_stopped_by_the_wall():
    control = layers.QControl(1)
    control.position = (26, 0, 0)
    assert control.move(layers.MOVES.index((-1, 0, 0))) == -1 and control.position == (26, 0, 0)
    control.position = (26, 40, 0)
    control.move(layers.MOVES.index((0, 1, 0)))
    assert control.position == (26, 41, 0)
    control.move(layers.MOVES.index((-1, 0, 0)))
    assert control.position == (25, 41, 0)  # past the wall's span, x goes on


def test_the_control_learns_a_way_it_is_shown():
    """One box from the goal: Q-learning finds the goal's box (+100) and keeps to it."""
    control = layers.QControl(7)
    outcomes = []
    for _ in range(30):
        control.position = (12, 0, 0)
        outcomes.append(control.episode(60, learn=True))
    assert sum(o[0] for o in outcomes) >= 5  # within 5 of the goal on the way
    control.position = (12, 0, 0)
    control.episode(60, learn=False)
    assert layers.detour_payoff(control.position) == 100  # it stays in the goal's box


def test_the_control_gets_round_a_small_wall(monkeypatch):
    """A wall in front of the goal box, 11 steps round into the region: Q-learning gets round."""
    monkeypatch.setattr(layers, "OBSTACLE", ((7, 9), (-6, 6), (-6, 6)))
    monkeypatch.setattr(layers, "STARTS", ((14, 0, 0),))
    assert layers.perfect_steps(layers.STARTS, low=-30, high=40) == [11]
    got = layers.run_control([1], episodes=100, episode_steps=200)
    reached, steps = got["reached"][:, 0], got["steps"][:, 0]
    assert reached[:20].sum() <= 5 and reached[50:].all()  # 5 of the first 20, then every one
    assert np.median(steps[80:]) < np.median(steps[:20][reached[:20]]) / 1.5  # and sooner
    assert got["frozen_reached"].all()


# -- the method's edges, as tables -------------------------------------------------------
# `asn experiment layers`: the method's edges, as tables.
#
# The frozen runs on a scripted batch (distances chosen by hand, so the
# radius's edge, the machines' axis and every step's reading are each seen),
# a learning so short that the weights are near zero (only then can noise in
# the frozen runs move an arm), the refusals' edges, the progress's count of
# machine-steps, and the rows of a chunked run against each network's own.

from asn.experiments.common import summary  # noqa: E402
from asn.experiments.measures import evidence  # noqa: E402

# -- the frozen runs on a scripted batch ------------------------------------------------


class ScriptedBatch:
    """A batch whose frozen runs walk the positions of SCRIPT.

    SCRIPT[start index] is (steps, machines, joints) of positions after each
    step; steps(n, every=k) returns them and their squared distances, the
    rows of the steps numbered k, 2k, ... as asn.batch.Batch.steps does, and
    remembers C and STD at the time.
    """

    def __init__(self, script, positions):
        self.script, self.positions = script, positions
        self.c, self.std = 100, 200
        self.told = []
        self.start = None

    def move_to(self, start):
        self.start = layers.STARTS.index(tuple(start))

    def steps(self, n, *, every, record):
        assert record == ("position", "distance2")
        self.told.append((self.start, n, self.c, self.std))
        rows = np.asarray(self.script[self.start], dtype=np.int64)[:n][every - 1 :: every]
        return {"position": rows, "distance2": (rows.astype(np.float64) ** 2).sum(axis=-1)}

    @property
    def position(self):
        return np.asarray(self.positions[self.start])


# 3 frozen steps, 2 machines, for each of the 4 starts: the region is the cube
# |p| <= 5 per joint, the old test the ball d <= 5
FAR = [9, 0, 0]
SCRIPT = [
    [[[5, 0, 0], FAR], [[6, 0, 0], FAR], [[7, 0, 0], FAR]],  # 0: in both on step 1 only
    [[FAR, FAR], [FAR, [0, 4, 0]], [FAR, FAR]],  # 1: in both on step 2 only
    [[[5, 5, 5], FAR], [[6, 0, 0], FAR], [FAR, [-5, -5, -5]]],  # the cube's corners only
    [[FAR, [0, 0, 0]], [FAR, [0, 0, 0]], [[6, 5, 5], [0, 0, 0]]],  # 1 at the goal; 0 never
]
POSITIONS = [
    [[3, 4, 0], [0, 0, 0]],
    [[0, 0, 0], [6, 8, 0]],
    [[1, 2, 2], [-2, 0, 0]],
    [[0, 0, 12], [0, 0, 0]],
]


def test_the_frozen_runs_read_every_step_at_c_0_std_0(monkeypatch):
    monkeypatch.setattr(layers, "FROZEN_STEPS", 3)
    b = ScriptedBatch(SCRIPT, POSITIONS)
    got = layers._frozen(b)
    assert b.told == [(k, 3, 0, 0) for k in range(4)]
    assert got["frozen_reached"].tolist() == [
        [True, False],
        [False, True],
        [True, True],
        [False, True],
    ]
    assert got["frozen_near"].tolist() == [
        [True, False],
        [False, True],
        [False, False],
        [False, True],
    ]
    assert got["frozen_distance"].tolist() == [[5.0, 0.0], [0.0, 10.0], [3.0, 2.0], [12.0, 0.0]]


# -- noise in the frozen runs matters only with small weights ----------------------------


def scalar(rnd, network, episodes, episode_steps):
    """:func:`scalar_run` without each episode's end distance: (reached, first
    step) per episode, the frozen runs' (reached, distance) per start."""
    out, frozen = scalar_run(rnd, network, episodes, episode_steps)
    return [(reached, first) for reached, first, *_ in out], frozen


EDGE_STATES = [45974, 0, 12345, 65535, 777, 31000]


@pytest.mark.parametrize("network", ["one layer", "one layer, no obstacle"])
def test_one_learning_step_then_frozen_runs_are_the_scalar_machines(network, monkeypatch):
    monkeypatch.setattr(layers, "FROZEN_STEPS", 6)
    got = layers.run_network(EDGE_STATES, network, episodes=1, episode_steps=1)
    moved = False
    for k, rnd in enumerate(EDGE_STATES):
        episodes, frozen = scalar(rnd, network, 1, 1)
        assert got["reached"][:, k].tolist() == [e[0] for e in episodes]
        assert got["frozen_distance"][:, k].tolist() == pytest.approx([f[1] for f in frozen])
        moved = moved or any(
            f[1] != math.dist(s, layers.GOAL) for f, s in zip(frozen, layers.STARTS, strict=True)
        )
    assert moved  # some frozen arm moves: there is something to see


def test_the_states_come_back_as_a_flat_array(monkeypatch):
    monkeypatch.setattr(layers, "FROZEN_STEPS", 1)
    got = layers.run_network(np.array([[12345], [0]]), "one layer", episodes=1, episode_steps=1)
    assert isinstance(got["rnd"], np.ndarray) and got["rnd"].dtype == np.int64
    assert got["rnd"].tolist() == [12345, 0]
    assert got["reached"].shape == (1, 2) and got["frozen_distance"].shape == (4, 2)
    listed = layers.run_network([7, 8], "one layer", episodes=1, episode_steps=1)
    assert isinstance(listed["rnd"], np.ndarray) and listed["rnd"].tolist() == [7, 8]


# -- run: refusals, progress, rows -----------------------------------------------------


@pytest.mark.parametrize("episodes, episode_steps", [(0, 1), (1, 0), (-1, 5), (5, -1), (0, 0)])
def test_run_refuses_a_schedule_that_is_not_positive(episodes, episode_steps):
    with pytest.raises(ValueError, match="^episodes and episode_steps must be positive$"):
        layers.run(1, episodes=episodes, episode_steps=episode_steps)


def test_the_least_schedule_runs(monkeypatch):
    monkeypatch.setattr(layers, "FROZEN_STEPS", 1)
    document = layers.run(2, episodes=1, episode_steps=1, control_episodes=1, workers=1)
    assert (document["episodes"], document["episode_steps"], document["states"]) == (1, 1, 2)
    assert document["control"]["episodes"] == 1
    assert [len(row["reached_by_episode"]) for row in document["rows"]] == [1] * 11


def test_progress_counts_every_machine_step(monkeypatch):
    monkeypatch.setattr(layers, "FROZEN_STEPS", 2)
    told = []
    layers.run(
        3,
        episodes=2,
        episode_steps=3,
        workers=1,
        control=False,
        progress=lambda done, total: told.append((done, total)),
    )
    # 11 networks x 3 states x (2 x 3 learning + 4 starts x 2 frozen) machine-steps
    assert told == [(42 * k, 462) for k in range(1, 12)]


def test_the_rows_are_each_network_on_every_state(monkeypatch):
    """Chunks of 2 of 3 states: each row is that network's run of all three.

    The control and the rows beside it run too (their tasks follow the
    networks'), on 2 episodes of their own: the rows read only the networks'."""
    monkeypatch.setattr(layers, "FROZEN_STEPS", 12)
    document = layers.run(3, episodes=2, episode_steps=20, control_episodes=2, chunk=2, workers=1)
    rnds = layers.states(3)
    for row, name in zip(document["rows"], layers.NETWORKS, strict=True):
        alone = layers.run_network(rnds, name, episodes=2, episode_steps=20)
        assert row["network"] == name and row["built"] is True  # the figures plot built rows
        assert row["distance"] == summary(alone["frozen_distance"]) | evidence(
            alone["frozen_distance"], rnds
        )
        assert row["end_last"] == summary(alone["end"][-1])
        assert row["reached_by_episode"] == alone["reached"].mean(axis=1).tolist()
    distances = [row["distance"]["median"] for row in document["rows"]]
    assert len(set(distances)) > 1  # the networks differ, so a mixed row would show


# -- the control's fast form against its reference ---------------------------------------
# FastQControl is QControl in plain Python numbers: every figure the same to the bit.


def _same(a: dict, b: dict) -> bool:
    return a.keys() == b.keys() and all(
        np.array_equal(a[k], b[k]) and a[k].dtype == b[k].dtype for k in a
    )


@pytest.mark.parametrize(
    "rnds, episodes, episode_steps, obstacle, starts",
    [
        ([45974, 0], 40, 500, None, None),  # the task's own
        ([1], 100, 200, ((7, 9), (-6, 6), (-6, 6)), ((14, 0, 0),)),  # it gets round
        ([3], 30, 200, None, ((96, 99, -97), (-103, 0, 5))),  # out of the workspace: -100
        ([5], 60, 30, ((-50, 50), (-50, 50), (-50, 50)), ((10, 0, 0), (4, 5, -5))),  # inside
        ([12345], 3, 3000, None, ((-300, 250, 0),)),  # past the boxes' edges
    ],
)
def test_the_fast_control_is_its_reference(
    rnds, episodes, episode_steps, obstacle, starts, monkeypatch
):
    if obstacle is not None:
        monkeypatch.setattr(layers, "OBSTACLE", obstacle)
    if starts is not None:
        monkeypatch.setattr(layers, "STARTS", starts)
    fast = layers.run_control(rnds, episodes, episode_steps)
    reference = layers.run_control(rnds, episodes, episode_steps, reference=True)
    assert _same(fast, reference)
    # something to count where it gets round the small wall, or starts in the region
    assert fast["steps"].any() == (obstacle is not None)


def test_the_fast_control_reads_the_same_boxes():
    for p in range(-400, 400):
        for other in (-106, -105, 0, 4, 5, 114, 115):
            assert layers._box3(p, other, -p) == layers.q_box((p, other, -p))
        box, low, high = layers._span(p)
        assert low <= p <= high and box == layers.q_box((-200, -200, p))
        assert (low == -math.inf) == (box == 0) and (high == math.inf) == (box == layers._SIDE - 1)


def test_the_fast_control_walks_and_is_paid_as_the_reference():
    """One episode from each of a table of places, learning and greedy."""
    faces = [(26, 40, 40), (26, -40, -40), (14, 40, -40), (20, 41, 40), (20, 40, 41), (26, 0, 40)]
    faces += [(20, -41, -40), (20, 0, -41), (14, 0, 0), (25, 41, 0), (15, 0, 41), (26, 41, 41)]
    places = [(26, 0, 0), (26, 40, 0), (3, 3, 3), (101, 0, 0), (0, -101, 99), (20, 0, 0)]
    places += [(100, 0, 0), (-100, 50, 0), (0, 100, -100), (100, -100, 100)]  # the workspace's edge
    runs = [(p, s) for p in places for s in (9, 10)] + [(p, s) for p in faces for s in range(8)]
    for start, seed in runs:
        for learn in (True, False):
            fast, slow = layers.FastQControl(seed), layers.QControl(seed)
            fast.position = slow.position = start
            assert fast.episode(80, learn) == slow.episode(80, learn)
            assert fast.position == slow.position
            assert np.array_equal(np.array(fast.q), slow.q)


def test_the_controls_episodes_are_its_own(monkeypatch):
    monkeypatch.setattr(layers, "FROZEN_STEPS", 5)
    document = layers.run(1, episodes=1, episode_steps=5, control_episodes=3, workers=1)
    assert document["control"]["episodes"] == 3
    assert len(document["control"]["reached_by_episode"]) == 3
    assert len(document["rows"][0]["reached_by_episode"]) == 1
    with pytest.raises(ValueError, match="^control_episodes must be positive$"):
        layers.run(1, control_episodes=0)
    assert layers.EXPERIMENT.quick["control_episodes"] == layers.QUICK_CONTROL_EPISODES
    assert layers.QUICK_CONTROL_EPISODES < layers.CONTROL_EPISODES


@pytest.mark.parametrize(
    "start, got, first, end, near",
    [
        (0, [True, False], [1, 0], [7.0, 9.0], [True, False]),  # d = 5 on the ball's edge
        (1, [False, True], [0, 2], [9.0, 9.0], [False, True]),
        (2, [True, True], [1, 3], [9.0, math.sqrt(75)], [False, False]),  # the cube's corners
        (3, [False, True], [0, 1], [math.sqrt(86), 0.0], [False, True]),
    ],
)
def test_an_episode_counts_the_region_its_first_step_and_the_ball(start, got, first, end, near):
    b = ScriptedBatch(SCRIPT, POSITIONS)
    b.start = start
    reached, steps, last, close = layers._episode(b, 3)
    assert (reached.tolist(), steps.tolist(), close.tolist()) == (got, first, near)
    assert last.tolist() == pytest.approx(end)
