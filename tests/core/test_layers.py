"""The two-layer ASN (hidden=H) and the obstacle (obstacle=box).

Tables worked by hand: the obstacle's blocking, joint by joint, in the
arm, the machine and the batch; the hidden layer's forward pass and
UPDATE-WS for one step of a one-joint machine with two hidden elements,
in cells and in float64. Then Batch == Machine over random configurations
of every option with these two, SAVE/RESTORE round trips, the step's
rollback, the shell's words, and the 1982 program untouched.
"""

import io
import json
import random

import numpy as np
import pytest

from asn import CartesianManipulator, Machine
from asn.batch import Batch
from asn.batch import arrays
from asn.core.actuators import block
from asn.core.config import Config
from asn.core.fixedpoint import Random
from asn.core.plant import FloatArm, PlantError
from asn.core.state import StateFileError
from asn.shell.repl import Output, run_lines
from asn.words.vocabulary import AsnForth
from support.general_lanes import assert_same, batch, machines, random_options, random_run

BOX2 = ((20, 30), (-40, 40))

# == the obstacle: block(box, start, target, velocity) ============================
# joints move in order; joint i is stopped if the arm with the joints before it
# moved (or stopped) and the joints after it at the start would be in the box
BLOCKING = [
    # box, start, target, velocity -> position, velocity
    (BOX2, (31, 5), (30, 4), (0, 0), ((31, 4), (0, 0))),  # x stopped, y slides
    (BOX2, (31, 5), (32, 6), (0, 0), ((32, 6), (0, 0))),  # moving away: free
    (BOX2, (31, 41), (30, 40), (-1, -1), ((30, 41), (-1, 0))),  # x first, then y stopped
    (BOX2, (30, 41), (30, 40), (0, -1), ((30, 41), (0, 0))),  # onto the top face
    (BOX2, (19, 0), (20, 0), (3, 0), ((19, 0), (0, 0))),  # the face x = 20 is in
    (BOX2, (19, 40), (20, 41), (1, 1), ((19, 41), (0, 1))),  # x first: (20, 40) is in
    (BOX2, (19, 41), (20, 40), (1, -1), ((20, 41), (1, 0))),  # x goes, y then stopped
    (BOX2, (25, 0), (26, 1), (0, 0), ((25, 0), (0, 0))),  # inside: no move stays in
    (BOX2, (25, 39), (25, 41), (0, 2), ((25, 41), (0, 2))),  # inside: leaving is free
    (BOX2, (35, 0), (15, 0), (0, 0), ((15, 0), (0, 0))),  # a jump over the box
    (((0, 0),), (1,), (0,), (-1,), ((1,), (0,))),  # a one-cell box
    (None, (31, 5), (30, 4), (-1, -1), ((30, 4), (-1, -1))),  # no obstacle
]


def block_array(box, start, target, velocity):
    """asn.batch.arrays.block (in place) on copies of target and velocity."""
    p, v = np.array(target, copy=True), np.array(velocity, copy=True)
    arrays.block(box, start, p, v)
    return p, v


@pytest.mark.parametrize("box, start, target, velocity, expected", BLOCKING)
def test_the_obstacle_blocks_joint_by_joint(box, start, target, velocity, expected):
    assert block(box, start, target, velocity) == expected
    floats = block(
        box, tuple(map(float, start)), tuple(map(float, target)), tuple(map(float, velocity))
    )
    assert floats == tuple(tuple(map(float, part)) for part in expected)
    p, v = block_array(
        box, np.array(start)[:, None], np.array(target)[:, None], np.array(velocity)[:, None]
    )
    assert (tuple(p[:, 0].tolist()), tuple(v[:, 0].tolist())) == expected


def test_block_array_is_block_machine_by_machine():
    rng = random.Random(5)
    box = ((-3, 3), (-3, 3), (0, 2))
    starts = [[rng.randint(-5, 5) for _ in range(3)] for _ in range(200)]
    targets = [[s + rng.randint(-2, 2) for s in start] for start in starts]
    speeds = [[rng.randint(-2, 2) for _ in range(3)] for _ in range(200)]
    p, v = block_array(box, np.array(starts).T, np.array(targets).T, np.array(speeds).T)
    for k in range(200):
        assert (tuple(p[:, k]), tuple(v[:, k])) == block(box, starts[k], targets[k], speeds[k])


def test_block_leaves_its_arguments_alone_and_wants_a_pair_per_joint():
    start, target, speed = np.array([[31], [5]]), np.array([[30], [4]]), np.array([[-1], [2]])
    p, v = block_array(BOX2, start, target, speed)
    assert start.ravel().tolist() == [31, 5] and speed.ravel().tolist() == [-1, 2]
    assert p.ravel().tolist() == [31, 4] and v.ravel().tolist() == [0, 2]
    with pytest.raises(ValueError):
        block(((0, 1),), (1, 2), (0, 0), (0, 0))


@pytest.mark.parametrize("arm", [CartesianManipulator, FloatArm])
def test_the_arm_cannot_enter_the_box_and_eval_is_the_distance(arm):
    config = Config(
        obstacle=((20, 30), (-40, 40), (-40, 40)),
        arithmetic="float" if arm is FloatArm else "fixed",
    )
    a = arm(config=config)
    a.move_to(31, 5, 0)
    a.act((-1, -1, 1))  # x stopped at the face, y and z slide
    assert a.sense() == (31, 4, 1) and a.eval() == 31 * 31 + 16 + 1
    a.move_to(25, 0, 0)  # MOVE-TO may place it inside
    assert a.sense() == (25, 0, 0)


def test_the_machine_is_stopped_where_the_arm_is():
    m = Machine(c=0, std=0, obstacle=((20, 30), (-40, 40), (-40, 40)))
    m.move_to(31, 0, 0)
    m.network.w = [[-1000] * 6 for _ in range(3)]  # S < 0 everywhere: y = -1 for all
    m.steps(3)  # x stopped at the face, y and z go
    assert m.last_position == m.position == (31, -3, -3)
    assert m.p == 961 + 9 + 9 and m.velocity == (0, 0, 0)


def test_an_obstacle_needs_the_simulated_arm():
    class Driver:
        goal, stepsize = (0, 0, 0), 1

        def sense(self):
            return (0, 0, 0)

        def act(self, moves):
            pass

        def eval(self):
            return 0

        def move_to(self, *j):
            pass

        def set_goal(self, *g):
            pass

    with pytest.raises(ValueError, match="^obstacle needs the simulated arm"):
        Machine(plant=Driver(), obstacle=((0, 1),) * 3)


# == the hidden layer, one step worked by hand =====================================
# One joint at 30, goal 0, C 100, STD 0 (GAUSS is 0, RND still moves).
# SENSE: x0 = 25 - 30*100/75 = -15 -> 0, x1 = 25 + 40 = 65.
# hidden w = [[100, -50], [-20, 10]]: S = -50*65/100 = -32 (toward zero) -> y -1.00;
#                                       S = 10*65/100 = 6 -> y 1.00.
# output w = [[30, 50]] on x = (-100, 100): S = -30 + 50 = 20 -> y 1.00: joint to 31.
# EVAL 961; POLD 900 (MOVE-TO); R = -61.
# UPDATE-WS, w += ((x y 100 */) R *) C 10000 */:
#   hidden 0: x1: (65 * -100 / 100) * -61 = 3965 -> 3965 * 100 / 10000 = 39: -50 + 39 = -11
#   hidden 1: x1: -3965 -> -39: 10 - 39 = -29; x0 = 0 changes nothing
#   output: (-100 * -61) -> 61: 30 + 61 = 91; (100 * -61) -> -61: 50 - 61 = -11
def _hand_machine(arithmetic):
    m = Machine(c=100, std=0, joints=1, hidden=2, arithmetic=arithmetic)
    m.move_to(30)
    scale = 100 if arithmetic == "float" else 1
    m.hidden_weights = np.array([[100, -50], [-20, 10]]) / scale
    m.network.w = [[0.3, 0.5]] if arithmetic == "float" else [[30, 50]]
    return m


def test_the_hidden_layer_forward_pass_and_update_by_hand():
    m = _hand_machine("fixed")
    rnd = m.rnd
    m.step()
    assert m.hidden.x == [0, 65]
    assert m.hidden.s == [-32, 6] and m.hidden.y == [-100, 100]
    assert m.network.x == [-100, 100] and m.network.s == [20] and m.network.y == [100]
    assert m.position == (31,) and m.p == 961 and m.r == -61
    assert m.hidden_weights.tolist() == [[100, -11], [-20, -29]]
    assert m.weights.tolist() == [[91, -11]]
    r = Random(rnd)
    for _ in range(8 * 3):  # two hidden elements, then one cell
        r.random()
    assert m.rnd == r.state


def test_the_float_hidden_layer_by_hand():
    m = _hand_machine("float")
    m.step()
    assert m.hidden.x == [0.0, 0.25 + 30 / 75]
    assert m.hidden.y == [-1.0, 1.0] and m.network.x == [-1.0, 1.0] and m.network.y == [1.0]
    assert m.network.s == pytest.approx([0.2])
    assert m.position == (31.0,) and m.p == 961.0 and m.r == -61.0
    x1 = 0.25 + 30 / 75
    assert m.hidden_weights.ravel().tolist() == pytest.approx(
        [1.0, -0.5 + x1 * 61 / 100, -0.2, 0.1 - x1 * 61 / 100]
    )
    assert m.network.w[0] == pytest.approx([0.3 + 0.61, 0.5 - 0.61])


def test_the_shapes_and_the_api():
    m = Machine(hidden=5, encoder="boxes", boxes=4)
    assert m.hidden.cells == 5 and m.hidden.inputs == 12
    assert m.network.cells == 3 and m.network.inputs == 5
    assert m.weights.shape == (3, 5) and m.hidden_weights.shape == (5, 12)
    assert m.config.elements == 8 and m.config.output_inputs == 5 and m.config.cells == 3
    assert Machine().hidden is None and Machine().hidden_weights is None
    with pytest.raises(ValueError, match="shape"):
        m.hidden_weights = np.zeros((5, 6))
    with pytest.raises(ValueError, match="needs a hidden layer"):
        Machine().hidden_weights = np.zeros((1, 6))


def test_zero_net_zeroes_both_layers():
    m = Machine(hidden=3)
    m.move_to(40, -20, 10)
    m.steps(20)
    assert np.abs(m.hidden_weights).sum() > 0
    m.zero_net()
    assert not m.hidden_weights.any() and m.hidden.y == [0, 0, 0] and not m.weights.any()


class _Stream(io.StringIO):
    fail = False

    def write(self, text):
        if self.fail:
            raise OSError("the terminal went away")
        return super().write(text)


def test_a_step_failing_after_learning_restores_the_hidden_weights():
    out = _Stream()
    m = Machine(hidden=2, out=out)
    m.move_to(20, 20, 20)
    m.short()
    m.steps(10)
    before = (m.rnd, m.hidden_weights.tolist(), m.weights.tolist(), m.position)
    out.fail = True  # SHOW-STATE fails, after LEARN-NET
    with pytest.raises(OSError):
        m.step()
    assert (m.rnd, m.hidden_weights.tolist(), m.weights.tolist()) == before[:3]


def test_a_failed_step_leaves_both_layers_as_they_were():
    class Failing(CartesianManipulator):
        fail = False

        def eval(self):
            if self.fail:
                raise PlantError("encoder lost")
            return super().eval()

    plant = Failing(config=Config(hidden=2))
    m = Machine(plant=plant, hidden=2)
    m.move_to(20, 20, 20)
    m.steps(10)
    before = (
        m.rnd,
        m.hidden_weights.tolist(),
        list(m.hidden.y),
        list(m.hidden.x),
        list(m.hidden.s),
        list(m.hidden.a),
        m.weights.tolist(),
        list(m.network.x),
    )
    plant.fail = True
    with pytest.raises(PlantError):
        m.step()
    assert (
        m.rnd,
        m.hidden_weights.tolist(),
        list(m.hidden.y),
        list(m.hidden.x),
        list(m.hidden.s),
        list(m.hidden.a),
        m.weights.tolist(),
        list(m.network.x),
    ) == before


def test_show_net_shows_the_hidden_layer_first():
    out = io.StringIO()
    m = Machine(hidden=2, out=out)
    m.show_net()
    lines = out.getvalue().splitlines()
    assert lines[0] == "HIDDEN LAYER"
    assert lines[1] == "X   0.00     0.00   0.00"
    assert lines[10] == "               H1     H2"  # after six X rows, a gap, S and Y
    assert lines[11] == "H   0.00     0.00   0.00   0.00"
    assert lines[-1].split() == ["DX", "DY", "DZ"] and len(lines) == 11 + 6


# == Batch == Machine over random configurations ====================================


def random_layer_options(rng: random.Random, arithmetic: str) -> dict:
    options = random_options(rng, arithmetic)
    if rng.random() < 0.8:
        options["hidden"] = rng.randint(1, 8)
    if rng.random() < 0.6:
        options["obstacle"] = [
            sorted([rng.randint(-60, 60), rng.randint(-60, 60)]) for _ in range(options["joints"])
        ]
    return options


def _same_hidden(b, ms):
    for k, m in enumerate(ms):
        if m.hidden is None:
            assert b.hidden_weights.shape[1] == 0
            continue
        assert b.hidden_weights[k].tolist() == [list(row) for row in m.hidden.w]
        assert b.hidden_x[k].tolist() == list(m.hidden.x)
        assert b.hidden_s[k].tolist() == list(m.hidden.s)
        assert b.hidden_y[k].tolist() == list(m.hidden.y)


@pytest.mark.parametrize("seed", range(60))
def test_random_layer_configurations(seed):
    rng = random.Random(30_000 + seed)
    options = random_layer_options(rng, "float" if seed % 4 == 3 else "fixed")
    run = random_run(rng, options, rng.randint(1, 4))
    b = batch(run, options, chunk=rng.choice([1, 2, 4096]))
    ms = machines(run, options)
    for n in (rng.randint(1, 30), rng.randint(1, 10)):
        b.steps(n)
        for m in ms:
            m.steps(n)
        assert_same(b, ms)
        _same_hidden(b, ms)


def test_init_and_the_words_between_runs_with_a_hidden_layer():
    options = {"hidden": 4, "obstacle": [[5, 15], [-30, 30], [-30, 30]]}
    run = random_run(random.Random(8), options, 3)
    b, ms = batch(run, options), machines(run, options)
    b.steps(25)
    for m in ms:
        m.steps(25)
    b.init()
    for m in ms:
        m.init()
    assert_same(b, ms)
    _same_hidden(b, ms)
    assert not b.hidden_weights.any()
    b.move_to((40, 0, 0))
    for m in ms:
        m.move_to(40, 0, 0)
    b.steps(30)
    for m in ms:
        m.steps(30)
    assert_same(b, ms)
    _same_hidden(b, ms)
    assert (b.subset([2]).hidden_weights[0] == b.hidden_weights[2]).all()


@pytest.mark.parametrize("arithmetic", ["fixed", "float"])
def test_batch_weights_of_both_layers_can_be_set(arithmetic):
    b = Batch([1, 2], (10, 10, 10), hidden=2, arithmetic=arithmetic)
    hidden = np.arange(12).reshape(2, 6) * 7000  # wrapped as cells in fixed
    output = np.arange(6).reshape(3, 2) * 9 - 20
    b.hidden_weights = hidden
    b.weights = output
    m = Machine(1, hidden=2, arithmetic=arithmetic)
    m.move_to(10, 10, 10)
    if arithmetic == "fixed":
        m.hidden_weights = hidden
        assert b.hidden_weights[1].tolist() == m.hidden_weights.tolist()
        assert m.hidden_weights[1, 5] == 11 * 7000 - 65536
    else:
        m.hidden.w = hidden.astype(float).tolist()
    m.network.w = output.tolist() if arithmetic == "fixed" else output.astype(float).tolist()
    assert b.weights[0].tolist() == m.weights.tolist()
    b.steps(5)
    m.steps(5)
    assert b.hidden_weights[0].tolist() == m.hidden.w and b.weights[0].tolist() == m.network.w


@pytest.mark.parametrize(
    "options",
    [
        {},
        {"arithmetic": "float"},
        {"hidden": 3},
        {"hidden": 3, "arithmetic": "float"},
        {"actuator": "acceleration"},
        {"actuator": "velocity", "hidden": 2},
    ],
)
def test_batch_arms_are_stopped_at_the_wall_as_machines(options):
    """Starts behind the wall x 15..25: the greedy arm is stopped at its face."""
    options = {"obstacle": [[15, 25], [-40, 40], [-40, 40]], **options}
    rnds = [45974, 1, 2, 3]
    b = Batch(rnds, (60, 0, 0), **options)
    ms = []
    for rnd in rnds:
        m = Machine(rnd, **options)
        m.move_to(60, 0, 0)
        ms.append(m)
    b.steps(300)
    for m in ms:
        m.steps(300)
    assert_same(b, ms)
    _same_hidden(b, ms)
    blocked = [m for m in ms if m.position[0] == 26]
    assert blocked or not options.get("hidden")  # the 1982 network reaches the face
    assert all(
        not (15 <= m.position[0] <= 25 and abs(m.position[1]) <= 40 and abs(m.position[2]) <= 40)
        for m in ms
    )


# == SAVE and RESTORE ================================================================


@pytest.mark.parametrize(
    "options",
    [
        {"hidden": 3},
        {"hidden": 1, "arithmetic": "float", "actuator": "variable"},
        {"obstacle": [[0, 5], [-50, 50], [-50, 50]]},
        {"joints": 2, "hidden": 32, "obstacle": [[-5, 5], [0, 0]], "encoder": "tiles"},
    ],
)
def test_save_restore_resumes_exactly(tmp_path, options):
    m = Machine(77, **options)
    joints = m.config.joints
    m.move_to(*([30] * joints))
    m.steps(25)
    path = tmp_path / "m.json"
    m.save(path)
    r = Machine.restore(path)
    assert r.config == m.config and r.to_dict() == m.to_dict()
    m.steps(30)
    r.steps(30)
    assert r.to_dict() == m.to_dict()
    data = json.loads(path.read_text())
    assert ("hidden" in data) == bool(m.config.hidden)
    assert data["config"]["obstacle"] == options.get("obstacle")


def test_a_1982_file_is_as_it_was():
    data = Machine().to_dict()
    assert set(data) == {
        "format",
        "version",
        "rnd",
        "cells",
        "inputs",
        "c",
        "std",
        "p",
        "pold",
        "r",
        "nsteps",
        "longv",
        "debug",
        "exponents",
        "position",
        "goal",
        "stepsize",
        "w",
        "x",
        "s",
        "y",
        "yold",
    }


BAD_FILES = [
    (lambda d: d.pop("hidden"), "field 'hidden' must hold the hidden layer"),
    (lambda d: d["hidden"]["w"].pop(), "field 'w' must hold 2 rows"),
    (lambda d: d["hidden"]["x"].append(0), "field 'x' must be a list of 6 integers"),
    (lambda d: d["hidden"].update(a=[1, 2, 3]), "field 'a' must be a list of 2 integers"),
    (
        lambda d: d["hidden"]["y"].__setitem__(0, 40000),
        "field 'y' must be an integer in -32768..32767",
    ),
    (lambda d: d.update(inputs=6), "the simulated arm's network has 3 cells and 2 inputs"),
]


@pytest.mark.parametrize("spoil, message", BAD_FILES)
def test_a_bad_hidden_layer_in_a_file_is_refused(spoil, message):
    m = Machine(hidden=2)
    m.steps(3)
    data = json.loads(json.dumps(m.to_dict()))
    spoil(data)
    with pytest.raises(StateFileError, match="^" + message):
        Machine.from_dict(data)


@pytest.mark.parametrize("options", [{}, {"joints": 2}])
def test_a_hidden_layer_without_hidden_is_refused(options):
    data = json.loads(json.dumps(Machine(**options).to_dict()))
    data["hidden"] = Machine(hidden=1).to_dict()["hidden"]
    with pytest.raises(StateFileError, match="^field 'hidden' needs a configuration with hidden"):
        Machine.from_dict(data)


def test_reconfigured_builds_a_zero_hidden_layer_and_keeps_the_rest():
    m = Machine(hidden=2)
    m.move_to(10, 20, 30)
    m.steps(10)
    r = m.reconfigured(hidden=4, obstacle=[[0, 1]] * 3)
    assert r.hidden.cells == 4 and not r.hidden_weights.any()
    assert r.position == m.position and r.rnd == m.rnd
    assert r.reconfigured(hidden=0, obstacle=None).config == Config()


# == the shell ======================================================================


def transcript(lines):
    buffer = io.StringIO()
    out = Output(buffer)
    f = AsnForth(Machine(), out=out)
    run_lines(f, lines, out)
    return buffer.getvalue(), f


SHELL = [
    (
        ["4 HIDDEN ! HIDDEN ? NUM-CELLS . NUM-INPUTS ."],
        "OK 4 HIDDEN ! HIDDEN ? NUM-CELLS . NUM-INPUTS .\n4 3 4 OK \n",
    ),
    (
        ["33 HIDDEN !", "HIDDEN ?"],
        "OK 33 HIDDEN !\nHIDDEN 33 REFUSED: hidden must be an integer in 0..32, not 33\n"
        "OK HIDDEN ?\n0 OK \n",
    ),
    (
        ["20 30 -40 40 -40 40 !OBSTACLE 31 0 0 MOVE-TO 30 0 0 MOVE-TO 1 0 0 MOVE-TO"],
        "OK 20 30 -40 40 -40 40 !OBSTACLE 31 0 0 MOVE-TO 30 0 0 MOVE-TO 1 0 0 MOVE-TO\n"
        "DISTANCE ENCODER RETURNED 961 \nDISTANCE ENCODER RETURNED 900 \n"
        "DISTANCE ENCODER RETURNED 1 \nOK \n",
    ),
    (
        ["1 0 0 1 0 1 !OBSTACLE"],
        "OK 1 0 0 1 0 1 !OBSTACLE\n!OBSTACLE REFUSED: obstacle must be None or 3 pairs "
        "(lo, hi) of cells with lo <= hi, not [[1, 0], [0, 1], [0, 1]]\nOK \n",
    ),
]


@pytest.mark.parametrize("lines, expected", SHELL)
def test_the_words(lines, expected):
    text, _ = transcript(lines)
    assert text == expected


def test_the_obstacle_words_set_and_clear_the_box():
    _, f = transcript(["20 30 -40 40 -40 40 !OBSTACLE"])
    assert f.machine.config.obstacle == ((20, 30), (-40, 40), (-40, 40))
    text, _ = transcript(["20 30 -40 40 -40 40 !OBSTACLE HELP-OPTIONS"])
    assert "  OBSTACLE       20 30 -40 40 -40 40 lo1 hi1" in text
    assert "  HIDDEN         0     0..32: hidden ASN elements" in text
    run_lines(f, ["NO-OBSTACLE"], Output(io.StringIO()))
    assert f.machine.config == Config()
    text, _ = transcript(["HELP-OPTIONS"])
    assert "  OBSTACLE       NONE" in text


def test_a_refused_box_changes_nothing():
    _, f = transcript(["4 HIDDEN ! 10 10 10 MOVE-TO INIT 5 STEPS"])
    before = f.machine.to_dict()
    run_lines(
        f,
        ["5 1 0 1 0 1 !OBSTACLE", "0 1 0 1 0 -1 !OBSTACLE", "1 2 !OBSTACLE"],
        Output(io.StringIO()),
    )
    assert f.machine.to_dict() == before


# == 1982 ===========================================================================


def test_the_options_are_plain_json_values():
    c = Config(hidden=np.int64(4), obstacle=np.array([[1, 2], [3, 4], [5, 6]]))
    data = c.to_dict()
    assert type(data["hidden"]) is int and data["obstacle"] == [[1, 2], [3, 4], [5, 6]]
    assert json.loads(json.dumps(data)) == data and Config.from_dict(data) == c


def test_show_net_labels_all_32_hidden_rows():
    out = io.StringIO()
    Machine(hidden=32, out=out).show_net()
    rows = out.getvalue().split("H32\n")[1].splitlines()[:32]
    assert [row[0] for row in rows] == ["H"] * 32


def test_the_defaults_are_1982():
    assert Config(hidden=0, obstacle=None) == Config() and Config().is_1982
    assert not Config(hidden=1).is_1982
    assert not Config(obstacle=[[0, 0]] * 3).is_1982
    assert type(Batch([1], hidden=0)) is Batch
    assert Batch([1, 2], joints=2).hidden_x.shape == (2, 0)
    assert Batch([1, 2], joints=2).hidden_weights.shape == (2, 0, 4)


@pytest.mark.parametrize("arithmetic", ["fixed", "float"])
def test_a_hidden_batch_of_mixed_c_and_std_is_its_machines(arithmetic):
    options = {"hidden": 3, "arithmetic": arithmetic}
    run = {
        "rnd": [7, 8, 9, 10],
        "start": [[30, -20, 10]] * 4,
        "goal": [[0, 0, 0]] * 4,
        "c": [100, 37, 5000, -100],
        "std": [200, 150, 1000, 0],
        "stepsize": [1, 2, 1, 1],
    }
    b, ms = batch(run, options), machines(run, options)
    b.steps(40)
    for m in ms:
        m.steps(40)
    assert_same(b, ms)
    _same_hidden(b, ms)


@pytest.mark.parametrize("arithmetic", ["fixed", "float"])
def test_a_hidden_batch_records_as_its_machines_step(arithmetic):
    options = {"hidden": 2, "arithmetic": arithmetic, "obstacle": [[5, 9], [-9, 9], [-9, 9]]}
    run = {**random_run(random.Random(11), options, 3), "c": [100] * 3, "std": [200] * 3}
    b, ms = batch(run, options), machines(run, options)
    out = b.steps(12, every=3, record=("position", "payoff", "reinforcement"))
    assert len({tuple(row) for row in out["position"][:, 0].tolist()}) == 4  # it moves
    for row in range(4):
        for m in ms:
            m.steps(3)
        assert out["position"][row].tolist() == [list(m.position) for m in ms]
        assert out["payoff"][row].tolist() == [m.p for m in ms]
        assert out["reinforcement"][row].tolist() == [m.r for m in ms]
