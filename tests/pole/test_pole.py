"""The cart-pole of BSA83 (asn.pole.cartpole), its decoder, and `asn experiment pole`."""

import json
import math

import numpy as np
import pytest

from asn.commands import experiment as experiment_command
from asn.core.fixedpoint import Random
from asn.experiments import pole as ex
from asn.pole import agents
from asn.pole import runs as pole_runs
from asn.pole import cartpole as pole
from asn.pole import kernel as pole_kernel

# One Euler step, expected values worked independently of asn.pole.cartpole: the
# equations of motion as the 2x2 linear system of the Lagrangian
#   (mc + m) x_acc + m l cos(th) th_acc = a F - mu_c sgn(x_dot) + m l th_dot**2 sin(th)
#   cos(th) x_acc + (4/3) l th_acc      = g sin(th) - mu_p th_dot / (m l)
# solved once with numpy.linalg.solve (g 9.8, mc 1, m 0.1, l 0.5, F 10,
# mu_c 0.0005, mu_p 0.000002, tau 0.02), then Euler.  From rest under +1 the
# numbers are exact fractions: x_acc = 400/41, th_acc = -600/41, so
# x_dot = 8/41 = 0.19512195..., th_dot = -12/41 = -0.29268292...
STEPS = [
    ((0.0, 0.0, 0.0, 0.0), 1, (0.0, 8 / 41, 0.0, -12 / 41)),
    ((0.0, 0.0, 0.0, 0.0), -1, (0.0, -8 / 41, 0.0, 12 / 41)),
    (
        (0.1, 0.5, math.pi / 6, -1.0),
        1,
        (0.11, 0.6859876994688959, 0.5035987755982988, -1.0946039087972341),
    ),
    ((-1.0, -0.3, -0.1, 2.0), -1, (-1.006, -0.49393563624454667, -0.06, 2.2600967242945846)),
    ((2.0, 1.5, 0.2, 0.5), 1, (2.03, 1.6918143031976445, 0.21, 0.2764220016798713)),
]


@pytest.mark.parametrize("state, action, expected", STEPS)
def test_one_step_against_the_equations(state, action, expected):
    assert pole.step(state, action) == pytest.approx(expected, rel=1e-12, abs=1e-15)


def test_x_acceleration_squares_theta_dot_not_theta():
    # theta 0.2, theta_dot 0: squaring theta (the reproduction's slip) would
    # add m l theta**2 sin(theta) to the push; with theta_dot 0 it must not.
    state = (0.0, 0.0, 0.2, 0.0)
    x_acc, theta_acc = pole.accelerations(state, 1)
    expected = (10.0 + 0.05 * (0.0 - theta_acc * math.cos(0.2))) / 1.1
    assert x_acc == pytest.approx(expected, rel=1e-14)


# The decoder: boxes worked by hand from the thresholds (x at +-0.8; x_dot at
# +-0.5; theta at -6, -1, 0, 1, 6 degrees; theta_dot at +-50 degrees/s),
# number = x + 3 x_dot + 9 theta + 54 theta_dot; a value on an edge is above it.
R = math.radians
BOXES = [
    ((0.0, 0.0, 0.0, 0.0), 1 + 3 + 27 + 54),
    ((-1.0, -1.0, -0.2, -1.0), 0),
    ((1.0, 1.0, 0.2, 1.0), 2 + 6 + 45 + 108),
    ((0.8, 0.5, R(1.0), R(50.0)), 2 + 6 + 36 + 108),
    ((-0.8, -0.5, R(-1.0), -0.01), 1 + 3 + 18 + 54),
    ((0.0, 0.0, -1e-9, 0.0), 1 + 3 + 18 + 54),
    ((0.0, 0.0, R(-6.0), 0.0), 1 + 3 + 9 + 54),
    ((0.0, 0.0, R(6.0), 0.0), 1 + 3 + 45 + 54),
    ((2.4, 0.0, 0.0, 0.0), 2 + 3 + 27 + 54),
    ((-2.4, 0.0, 0.0, 0.0), 0 + 3 + 27 + 54),
    ((0.0, 0.0, R(12.0), 0.0), 1 + 3 + 45 + 54),
    ((0.0, 0.0, -R(12.0), 0.0), 1 + 3 + 0 + 54),
    ((2.41, 0.0, 0.0, 0.0), -1),
    ((-2.41, 0.0, 0.0, 0.0), -1),
    ((0.0, 0.0, R(12.01), 0.0), -1),
    ((0.0, 0.0, -R(12.01), 0.0), -1),
]


@pytest.mark.parametrize("state, expected", BOXES)
def test_box(state, expected):
    assert pole.box(state) == expected
    assert pole.failed(state) == (expected == -1)


def test_box_batch_equals_box():
    states = np.array([s for s, _ in BOXES])
    assert pole.box_batch(states).tolist() == [b for _, b in BOXES]


def test_step_batch_equals_step_exactly():
    rng = np.random.default_rng(3)
    states = rng.uniform(-1, 1, (200, 4)) * [2.4, 2.0, 0.2, 2.0]
    states[:5, 1] = 0.0  # sgn(0) = 0
    actions = np.where(rng.random(200) < 0.5, 1, -1)
    batch = pole.step_batch(states, actions)
    for lane in range(200):
        state = tuple(states[lane].tolist())
        assert tuple(batch[lane].tolist()) == pole.step(state, int(actions[lane]))


@pytest.mark.parametrize("action", [0, 2, -2, 0.5, None])
def test_bad_action(action):
    with pytest.raises(pole.PoleError, match="the action is"):
        pole.step(pole.START, action)


@pytest.mark.parametrize("state", [(0.0, 0.0, 0.0), (0.0,) * 5, ()])
def test_bad_state(state):
    with pytest.raises(pole.PoleError, match=r"a state is \(x, x_dot, theta, theta_dot\)"):
        pole.step(state, 1)


def test_reset():
    assert pole.reset() == (0.0, 0.0, 0.0, 0.0)
    assert pole.reset(7) == (0.0, 0.0, 0.0, 0.0)
    a, b = pole.reset(7, spread=0.05), pole.reset(7, spread=0.05)
    assert a == b and a != pole.reset(8, spread=0.05)
    assert all(-0.05 <= v <= 0.05 for v in a) and len(set(a)) == 4


# == the experiment ==========================================================


@pytest.mark.parametrize("arithmetic", ex.ARITHMETICS)
@pytest.mark.parametrize("learner", ["ase-ace", "ase"])
def test_lanes_equal_scalar_runs(learner, arithmetic):
    seeds, trials, cap = ([0, 1, 2, 3], 12, 1500) if arithmetic == "float" else ([0, 3], 9, 400)
    lanes = pole_runs.run_batch(learner, seeds, trials=trials, cap=cap, arithmetic=arithmetic)
    scalar = [pole_runs.run_scalar(learner, seed, trials, cap, arithmetic) for seed in seeds]
    assert lanes.tolist() == scalar


def test_fixed_and_float_differ_and_the_baselines_do_not():
    for learner in ("ase-ace", "ase"):
        assert (
            pole_runs.run_batch(learner, [0, 1], 6, 500, "fixed").tolist()
            != pole_runs.run_batch(learner, [0, 1], 6, 500, "float").tolist()
        )
    for learner in ("q", "random"):
        assert (
            pole_runs.run_batch(learner, [0, 1], 6, 500, "fixed").tolist()
            == pole_runs.run_batch(learner, [0, 1], 6, 500, "float").tolist()
        )


def test_fixed_first_trial_pushes_by_the_listing_s_gauss():
    # Until the first failure every W is 0 (R = 0; the critic's r_hat is 0),
    # so y = +1 exactly where GAUSS (STD 100, from RND = the seed) >= 0.
    source = Random(9)
    state, steps = pole.START, 0
    while pole.box(state) >= 0:
        state, steps = pole.step(state, 1 if source.gauss(100) >= 0 else -1), steps + 1
    for learner in ("ase-ace", "ase"):
        assert pole_runs.run_batch(learner, [9], 1, 10_000, "fixed")[0].tolist() == [steps]


def test_fixed_ase_with_ace_learns_to_balance_and_the_ase_alone_hardly():
    lengths = pole_runs.run("ase-ace", [0, 1, 2, 3], 100, cap=5000, arithmetic="fixed")
    assert lengths[:, :10].mean() < 50 and lengths[:, -10:].mean() > 1000
    assert (lengths[:, -1] == 5000).sum() >= 2
    alone = pole_runs.run("ase", [0, 1, 2, 3], 100, cap=5000, arithmetic="fixed")
    assert alone[:, -10:].mean() < 200


def test_a_lane_does_not_depend_on_the_others():
    together = pole_runs.run_batch("ase-ace", [5, 6, 7], trials=10, cap=1000)
    alone = pole_runs.run_batch("ase-ace", [6], trials=10, cap=1000)
    assert together[1].tolist() == alone[0].tolist()


@pytest.mark.skipif(pole_kernel.load() is None, reason="no C compiler")
@pytest.mark.parametrize("arithmetic", ex.ARITHMETICS)
@pytest.mark.parametrize("learner", ex.LEARNERS)
def test_compiled_equals_numpy_lanes(learner, arithmetic):
    seeds = [0, 1, 2]
    assert (
        pole_kernel.run_compiled(learner, seeds, 15, 2500, arithmetic).tolist()
        == pole_runs.run_batch(learner, seeds, 15, 2500, arithmetic).tolist()
    )


def test_cap_ends_the_run_and_pads_it():
    lengths = pole_runs.run_batch("ase-ace", [0], trials=30, cap=60)
    row = lengths[0].tolist()
    first = row.index(60)
    assert all(v < 60 for v in row[:first]) and row[first:] == [60] * (30 - first)
    assert ex.summarise(lengths, 60)["trial_reaching_cap"] == [first + 1]


@pytest.mark.parametrize("runner", ["batch", "compiled"])
@pytest.mark.parametrize("learner", ex.LEARNERS)
def test_a_trial_that_lasts_the_cap_is_the_cap_even_one_step_before_its_failure(runner, learner):
    # the first trial fails at step `first`; capped one step before, the run
    # stops at the cap: that trial and every later one count the cap
    run = pole_runs.run_batch if runner == "batch" else pole_kernel.run_compiled
    if runner == "compiled" and pole_kernel.load() is None:
        pytest.skip("the compiled pole kernel is not built here")
    first = int(run(learner, [4], 3, 10_000)[0, 0])
    assert first > 2
    assert run(learner, [4, 5], 3, first - 1)[0].tolist() == [first - 1] * 3
    assert run(learner, [4], 3, first)[0, 0] == first


@pytest.mark.parametrize("learner", ["ase-ace", "ase"])
def test_first_trial_counts_the_failing_step(learner):
    # Until the first failure every weight is 0 (r = 0, and the critic's
    # r_hat = 0.95 * 0 - 0), so the ASE pushes by the sign of its noise alone.
    rng = np.random.default_rng(9)
    state, steps = pole.START, 0
    while pole.box(state) >= 0:
        state, steps = pole.step(state, 1 if rng.standard_normal() >= 0 else -1), steps + 1
    assert pole_runs.run_batch(learner, [9], trials=1, cap=10_000)[0].tolist() == [steps]


def test_experiment_shape_and_rerun_equal():
    a = ex.experiment(["ase-ace", "ase", "q", "random"], runs=3, trials=4, seed=11, cap=300)
    b = ex.experiment(["ase-ace", "ase", "q", "random"], runs=3, trials=4, seed=11, cap=300)
    assert a == b
    assert a["seeds"] == [11, 12, 13]
    assert list(a["tasks"]) == ["bsa83"] and a["tasks"]["bsa83"]["cap"] == 300
    rows = a["tasks"]["bsa83"]["conditions"]
    assert [(r["learner"], r["arithmetic"]) for r in rows] == [
        ("ase-ace", "float"),
        ("ase-ace", "fixed"),
        ("ase", "float"),
        ("ase", "fixed"),
        ("q", "float"),
        ("random", "float"),
    ]
    for data in rows:
        assert np.array(data["lengths"]).shape == (3, 4)
        assert data["mean"] == pytest.approx(np.mean(data["lengths"], axis=0).tolist())
    c = ex.experiment(["ase-ace"], runs=3, trials=4, seed=12, cap=300, arithmetic="float")
    lanes_c = c["tasks"]["bsa83"]["conditions"][0]["lengths"]
    assert lanes_c[0] == rows[0]["lengths"][1]


@pytest.mark.parametrize(
    "args, message",
    [
        (("nope", 2, 3, 10), "unknown learner"),
        (("ase", 0, 3, 10), "at least 1"),
        (("ase", 2, 0, 10), "at least 1"),
        (("ase", 2, 3, 0), "at least 1"),
    ],
)
def test_impossible_experiments(args, message):
    learner, runs, trials, cap = args
    with pytest.raises(ex.ExperimentError, match=message):
        pole_runs.run_batch(learner, list(range(runs)), trials, cap)
    with pytest.raises(ex.ExperimentError, match=message):
        ex.experiment([learner], runs, trials, 0, cap)


def test_command_on_a_tiny_count(capsys):
    status = experiment_command.main(["pole", "--runs", "2", "--trials", "3", "--cap", "200"])
    out = capsys.readouterr().out
    assert status == 0
    lines = out.splitlines()
    assert lines[0] == "pole, BSA83's cart-pole: 2 runs x 3 trials, seeds 0-1"
    start = lines.index("condition            1-3")
    assert [" ".join(line.split()[:2]) for line in lines[start + 1 : start + 8]] == [
        "ase-ace float",
        "ase-ace fixed",
        "ase float",
        "ase fixed",
        "q float",
        "random float",
        "perfect 200",
    ]
    assert max(len(line) for line in lines) <= 80


def test_command_json_to_stdout_and_file(capsys, tmp_path):
    argv = ["pole", "--runs", "2", "--trials", "3", "--cap", "200", "--learner", "ase"]
    assert experiment_command.main(argv + ["--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data == ex.experiment(["ase"], 2, 3, 0, 200)
    path = tmp_path / "pole.json"
    assert experiment_command.main(argv + ["--json", str(path)]) == 0
    assert json.loads(path.read_text()) == data


def test_command_plot(capsys, tmp_path):
    pytest.importorskip("matplotlib")
    argv = ["pole", "--runs", "2", "--trials", "3", "--cap", "200", "--plot", str(tmp_path)]
    assert experiment_command.main(argv) == 0
    assert (tmp_path / "pole.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_experiment_records_its_arithmetic():
    fixed = ex.experiment(["ase", "q"], 2, 3, 0, 200, arithmetic="fixed")
    assert fixed["arithmetic"] == "fixed"
    ase, q = fixed["tasks"]["bsa83"]["conditions"]
    assert (ase["arithmetic"], q["arithmetic"]) == ("fixed", "float")
    assert ase["lengths"] == pole_runs.run_batch("ase", [0, 1], 3, 200, "fixed").tolist()
    assert ex.experiment(["ase"], 2, 3, 0, 200)["arithmetic"] == "both"


def test_command_arithmetic_fixed(capsys):
    argv = [
        "pole",
        "--runs",
        "2",
        "--trials",
        "3",
        "--cap",
        "200",
        "--learner",
        "ase-ace",
        "--arithmetic",
        "fixed",
    ]
    assert experiment_command.main(argv + ["--json"]) == 0
    assert json.loads(capsys.readouterr().out) == ex.experiment(
        ["ase-ace"], 2, 3, 0, 200, arithmetic="fixed"
    )
    assert experiment_command.main(argv) == 0
    out = capsys.readouterr().out
    assert "ase-ace fixed" in out and "ase-ace float" not in out


@pytest.mark.parametrize(
    "call",
    [
        lambda: agents.make_agent("ase", 1, "double"),
        lambda: pole_runs.run_scalar("ase", 0, 1, 10, "double"),
        lambda: ex.experiment(["ase"], 1, 1, 0, 10, arithmetic="double"),
    ],
)
def test_unknown_arithmetic(call):
    with pytest.raises(ex.ExperimentError, match="unknown arithmetic 'double'"):
        call()


def test_unknown_task():
    with pytest.raises(ex.ExperimentError, match="unknown task 'mujoco'"):
        ex.experiment(["ase"], 1, 1, 0, 10, tasks=["mujoco"])


def test_gym_task_without_gymnasium_says_so_in_one_line(capsys, monkeypatch):
    monkeypatch.setitem(__import__("sys").modules, "gymnasium", None)
    with pytest.raises(ex.ExperimentError, match=r"needs gymnasium: pip install 'asn\[gym\]'"):
        ex.experiment(["ase"], 1, 1, tasks=["gym"])
    for task in ("gym", "both"):
        status = experiment_command.main(["pole", "--runs", "1", "--trials", "1", "--task", task])
        captured = capsys.readouterr()
        assert status == 2 and captured.out == ""
        assert captured.err == (
            "asn experiment pole: the gym task needs gymnasium: pip install 'asn[gym]'\n"
        )


@pytest.mark.parametrize(
    "argv",
    [
        ["--runs", "0"],
        ["--learner", "sarsa"],
        ["--trials", "x"],
        ["--task", "mujoco"],
        ["--arithmetic", "double"],
    ],
)
def test_command_bad_options(argv, capsys):
    with pytest.raises(SystemExit) as stop:
        experiment_command.main(["pole"] + argv)
    assert stop.value.code == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err
