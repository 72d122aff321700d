"""The general core through the scalar machine: Machine(**options).

Tables: each actuator's plant motion with weights set by hand (STD 0,
C 0: y and S are known, nothing learns), the inputs SENSE writes, the
refusals, SAVE/RESTORE round trips of every option, and the shell's option
words as transcripts. The 1982 configuration's bit-exactness is held by
tests/test_golden.py, tests/original/ and tests/test_fastpath.py, untouched.
"""

import io
import itertools
import json

import pytest

from asn import CartesianManipulator, Machine
from asn.core.config import Config
from asn.core.state import StateFileError
from asn.shell.repl import Output, run_lines
from asn.words.vocabulary import AsnForth

EVERY_OPTION = [
    dict(joints=j, encoder=e, goal_inputs=g, actuator=a, arithmetic=r)
    for j, e, g, a, r in itertools.product(
        (1, 3, 8),
        ("ramps", "boxes", "tiles"),
        (False, True),
        ("increment", "variable", "velocity", "acceleration"),
        ("fixed", "float"),
    )
]


def _frozen(options, weight, stepsize=1, start=0):
    """A machine with every weight `weight`, STD 0 and C 0 (y and S fixed by hand)."""
    m = Machine(c=0, std=0, **options)
    m.stepsize = stepsize
    joints = m.config.joints
    m.move_to(*([start] * joints))
    m.network.w = [[weight] * m.network.inputs for _ in range(joints)]
    return m


def _walk(m, n):
    out = []
    for _ in range(n):
        m.step()
        out.append((m.position[0], m.velocity[0]))
    return out


# == each actuator's motion, worked out by hand ==================================
# One joint at 0, weights 10.00 (1000), so S = 10.00 * (x0 + x1) > 0 and y = +1
# at every position the walk reaches; at 0 the ramps are 0.25 each: S = 5.00.
MOTIONS = [
    # increment: p += y * STEPSIZE
    ("increment", 1, {}, [(1, 0), (2, 0), (3, 0)]),
    ("increment", 3, {}, [(3, 0), (6, 0), (9, 0)]),
    # variable: p += clamp(S * STEPSIZE / 1.00, -max_step, max_step); S = 5.00 at 0
    ("variable", 1, {}, [(5, 0)]),
    ("variable", 3, {}, [(10, 0)]),  # 15 held at max_step 10
    ("variable", 3, {"max_step": 20}, [(15, 0)]),
    # velocity: v = clamp(y * STEPSIZE, -L, L), p += v
    ("velocity", 3, {}, [(3, 3), (6, 3), (9, 3)]),
    ("velocity", 5, {}, [(4, 4), (8, 4)]),  # held at speed_limit 4
    # acceleration: v = clamp(v + y * STEPSIZE, -L, L), p += v
    ("acceleration", 1, {}, [(1, 1), (3, 2), (6, 3), (10, 4), (14, 4)]),
    ("acceleration", 2, {"speed_limit": 5}, [(2, 2), (6, 4), (11, 5), (16, 5)]),
]


@pytest.mark.parametrize("arithmetic", ["fixed", "float"])
@pytest.mark.parametrize("actuator, stepsize, sizes, walk", MOTIONS)
def test_each_actuator_moves_the_arm_as_its_table_says(actuator, stepsize, sizes, walk, arithmetic):
    options = dict(joints=1, actuator=actuator, arithmetic=arithmetic, **sizes)
    weight = 10.0 if arithmetic == "float" else 1000
    m = _frozen(options, weight, stepsize)
    assert _walk(m, len(walk)) == walk
    assert (
        m.plant.sense()
        == m.last_position
        == tuple(float(p) if arithmetic == "float" else p for p in (walk[-1][0],))
    )


def test_a_negative_activation_moves_down_and_a_small_one_not_at_all():
    m = _frozen(dict(joints=2, actuator="variable", max_step=20), -1000)
    m.step()
    assert m.position == (-10, -10)  # S = -10.00 * 4 inputs of 0.25 each
    m = _frozen(dict(joints=1, actuator="variable"), 100)  # S = 0.50: y = 1, moves 0
    m.step()
    assert (m.network.y[0], m.position) == (100, (0,))


def test_move_to_puts_the_arm_at_rest():
    m = _frozen(dict(joints=1, actuator="acceleration"), 1000)
    _walk(m, 3)
    m.move_to(7)
    assert (m.velocity, m.plant.velocity, m.position) == ((0,), (0,), (7,))


# == the inputs SENSE writes ======================================================
SENSED = [
    # (options, position, goal, x): ramps `p -100 75 */ 25 +` clamped, 0..100
    (dict(joints=1), (30,), (0,), [0, 65]),
    (dict(joints=2, goal_inputs=True), (30, -30), (75, 0), [0, 65, 65, 0, 0, 100, 25, 25]),
    (dict(joints=1, encoder="boxes", boxes=4), (-1,), (0,), [0, 100, 0, 0]),
    (
        dict(joints=1, encoder="boxes", boxes=4, goal_inputs=True),
        (50,),
        (-100,),
        [0, 0, 0, 100, 100, 0, 0, 0],
    ),
    # tiling 1's edge moved up half a tile: 0 is in its first tile
    (dict(joints=1, encoder="tiles", tilings=2, tiles=2), (0,), (0,), [0, 50, 50, 0]),
    (dict(joints=1, encoder="tiles", tilings=2, tiles=2), (-51,), (0,), [50, 0, 50, 0]),
    # velocity ramps at rest: 0.50 each, after the position's inputs
    (dict(joints=1, actuator="velocity"), (30,), (0,), [0, 65, 50, 50]),
]


@pytest.mark.parametrize("options, position, goal, x", SENSED)
def test_sense_writes_the_encoders_inputs(options, position, goal, x):
    m = Machine(**options)
    m.set_goal(*goal)
    m.move_to(*position)
    m.sense()
    assert m.network.x == x
    assert m.network.inputs == len(x) == m.config.inputs


def test_the_velocity_inputs_follow_the_velocity_act_left():
    m = _frozen(dict(joints=1, actuator="velocity", speed_limit=4), 1000, stepsize=2)
    m.step()  # v = 2: ramps 0.25 and 0.75
    m.sense()
    assert m.network.x[-2:] == [25, 75]


# == every option: deterministic, reproducible, and consistent ====================
@pytest.mark.parametrize(
    "options", EVERY_OPTION, ids=lambda o: "-".join(str(v) for v in o.values())
)
def test_every_option_runs_the_same_twice(options):
    def run():
        m = Machine(1234, **options)
        joints = m.config.joints
        m.set_goal(*([20] * joints))
        m.move_to(*([-30] * joints))
        m.init()
        m.steps(40)
        return m.to_dict()

    first = run()
    assert first == run()
    assert first["nsteps"] == 40
    assert first.get("config", Config().to_dict()) == Config(**options).to_dict()


def test_one_tiling_of_tiles_is_boxes_step_for_step():
    a = Machine(7, encoder="tiles", tilings=1, tiles=5)
    b = Machine(7, encoder="boxes", boxes=5)
    for m in (a, b):
        m.move_to(40, -40, 10)
        m.init()
        m.steps(300)
    assert (a.position, a.p, a.network.w, a.rnd) == (b.position, b.p, b.network.w, b.rnd)


def test_unused_sizes_leave_the_1982_program_and_its_fast_path():
    a, b = Machine(), Machine(boxes=9, tiles=3, max_step=2, speed_limit=7)
    for m in (a, b):
        m.move_to(10, 10, 10)
        m.init()
        m.steps(500)
    assert b.config.is_1982
    assert (a.position, a.p, a.network.w, a.rnd) == (b.position, b.p, b.network.w, b.rnd)


def test_the_general_path_of_the_1982_config_equals_the_fast_path():
    """DEBUG makes the machine take the word-by-word path; its trace is thrown away."""
    fast, slow = Machine(), Machine(out=io.StringIO())
    slow.debug = 1
    for m in (fast, slow):
        m.move_to(10, 10, 10)
        m.init()
        m.steps(60)
    assert (fast.position, fast.p, fast.network.w, fast.rnd) == (
        slow.position,
        slow.p,
        slow.network.w,
        slow.rnd,
    )


def test_float_noise_takes_the_same_draws_untruncated():
    fixed, real = Machine(arithmetic="fixed"), Machine(arithmetic="float")
    for m in (fixed, real):
        m.move_to(10, 10, 10)
        m.init()
        m.calc_act()
    assert fixed.rnd == real.rnd  # eight RANDOMs a cell, both
    for a_fixed, a_real in zip(fixed.network.a, real.network.a):
        assert abs(a_fixed / 100 - a_real) < 0.02  # GAUSS truncates to hundredths


def test_float_learning_is_not_wrapped():
    m = Machine(arithmetic="float")
    m.move_to(150, 150, 150)  # 3 * 150**2 = 67,500: no cell
    assert m.p == 67500.0 and isinstance(m.p, float)
    assert Machine().p == 0


# == refusals: one line naming the argument and its values; nothing changes =======
REFUSALS = [
    (dict(joints=0), "joints must be an integer in 1..8, not 0"),
    (dict(joints=9), "joints must be an integer in 1..8, not 9"),
    (dict(encoder="cmac"), "encoder must be one of 'ramps', 'boxes', 'tiles', 'box-table', not 'cmac'"),
    (dict(actuator="torque"), "actuator must be one of 'increment', 'variable'"),
    (dict(arithmetic="double"), "arithmetic must be one of 'fixed', 'float'"),
    (dict(tiles=201), "tiles must be an integer in 1..200, not 201"),
    (dict(goal_inputs=1), "goal_inputs must be True or False, not 1"),
    (dict(speed=3), "unknown option 'speed': the options are joints, encoder"),
]


@pytest.mark.parametrize("options, message", REFUSALS)
def test_an_impossible_configuration_is_refused(options, message):
    with pytest.raises(ValueError, match="^" + message.replace("(", r"\(")) as e:
        Machine(**options)
    assert "\n" not in str(e.value)
    m = Machine()
    before = m.to_dict()
    with pytest.raises(ValueError):
        m.reconfigured(**options)
    assert m.to_dict() == before


def test_a_plant_must_fit_the_configuration():
    with pytest.raises(ValueError, match="joints must be the plant's 3, not 2"):
        Machine(plant=CartesianManipulator(), joints=2)
    with pytest.raises(ValueError, match="actuator 'velocity' needs a plant"):
        Machine(plant=CartesianManipulator(), actuator="velocity")
    with pytest.raises(ValueError, match="another configuration"):
        Machine(
            plant=CartesianManipulator(config=Config(actuator="velocity")),
            actuator="velocity",
            boxes=4,
        )
    arm = CartesianManipulator(config=Config(joints=2, actuator="velocity"))
    assert Machine(plant=arm, joints=2, actuator="velocity").config.joints == 2


def test_the_arm_refuses_the_wrong_joint_count():
    with pytest.raises(ValueError, match="expected 2 joint values, got 3"):
        CartesianManipulator(config=Config(joints=2)).move_to(1, 2, 3)
    with pytest.raises(ValueError, match="MOVE-TO needs 4 joints, got 3"):
        Machine(joints=4).move_to(1, 2, 3)
    with pytest.raises(ValueError, match="!GOAL needs 4 joints, got 3"):
        Machine(joints=4).set_goal(1, 2, 3)


# == reconfiguring keeps the variables and zeroes the network ======================
def test_reconfigured_keeps_the_variables_and_zeroes_the_network():
    m = Machine(99, c=40, std=150)
    m.move_to(10, -20, 30)
    m.init()
    m.steps(20)
    m.set_goal(5, 6, 7)
    m.stepsize = 2
    n = m.reconfigured(joints=2, encoder="boxes")
    assert (n.rnd, n.c, n.std, n.stepsize, n.p, n.pold, n.r) == (
        m.rnd,
        40,
        150,
        2,
        m.p,
        m.pold,
        m.r,
    )
    assert (n.position, n.goal, n.nsteps) == (m.position[:2], (5, 6), 0)
    assert n.network.w == [[0] * 10, [0] * 10]
    grown = n.reconfigured(joints=4)
    assert (grown.position, grown.goal) == (m.position[:2] + (0, 0), (5, 6, 0, 0))


# == SAVE / RESTORE ================================================================
@pytest.mark.parametrize(
    "options",
    EVERY_OPTION[::3]
    + [
        dict(encoder="tiles", tilings=3, tiles=7),
        dict(encoder="boxes", boxes=11),
        dict(actuator="variable", max_step=3),
        dict(actuator="velocity", speed_limit=9),
        dict(boxes=2),
    ],
    ids=lambda o: "-".join(str(v) for v in o.values()),
)
def test_save_restore_resumes_exactly(tmp_path, options):
    m = Machine(4321, **options)
    joints = m.config.joints
    m.set_goal(*([15] * joints))
    m.move_to(*([-25] * joints))
    m.init()
    m.steps(33)
    path = tmp_path / "m.json"
    m.save(path)
    r = Machine.restore(path)
    assert r.config == m.config and r.velocity == m.velocity
    m.steps(40)
    r.steps(40)
    assert r.to_dict() == m.to_dict()


def test_a_1982_file_has_no_config_and_loads_as_1982(tmp_path):
    data = Machine().to_dict()
    assert "config" not in data and "velocity" not in data
    assert Machine.from_dict(data).config == Config()


BAD_CONFIGS = [
    ({"joints": 9}, "field 'config': joints must be an integer in 1..8, not 9"),
    ({"hidden": 40}, "field 'config': hidden must be an integer in 0..32, not 40"),
    ({"layers": 2}, "field 'config': unknown option 'layers'"),
    ([], "field 'config': a configuration must be a mapping, not list"),
]


@pytest.mark.parametrize("config, message", BAD_CONFIGS)
def test_a_file_with_a_bad_config_is_refused(config, message):
    data = Machine(joints=2).to_dict()
    data["config"] = config
    with pytest.raises(StateFileError, match="^" + message):
        Machine.from_dict(json.loads(json.dumps(data)))


def test_a_float_file_is_refused_with_a_nonfinite_number():
    data = json.loads(json.dumps(Machine(arithmetic="float").to_dict()))
    data["p"] = "1e999"
    with pytest.raises(StateFileError, match="field 'p' must be a finite number"):
        Machine.from_dict(data)


def test_a_file_whose_sizes_disagree_with_its_config_is_refused():
    data = json.loads(json.dumps(Machine(joints=2).to_dict()))
    data["config"]["encoder"] = "boxes"
    with pytest.raises(StateFileError, match="2 cells and 10 inputs"):
        Machine.from_dict(data)


# == the shell's option words =======================================================
def transcript(lines):
    buffer = io.StringIO()
    out = Output(buffer)
    f = AsnForth(Machine(), out=out)
    run_lines(f, lines, out)
    return buffer.getvalue(), f


SHELL = [
    (
        ["JOINTS ? ENCODER ? ACTUATOR ? ARITHMETIC ? GOAL-INPUTS ? NUM-BOXES ?"],
        "OK JOINTS ? ENCODER ? ACTUATOR ? ARITHMETIC ? GOAL-INPUTS ? NUM-BOXES ?\n"
        "3 0 0 0 0 5 OK \n",
    ),
    (
        ["9 JOINTS !", "JOINTS ?"],
        "OK 9 JOINTS !\nJOINTS 9 REFUSED: joints must be an integer in 1..8, not 9\n"
        "OK JOINTS ?\n3 OK \n",
    ),
    (
        ["7 ACTUATOR !"],
        "OK 7 ACTUATOR !\nACTUATOR 7 REFUSED: ACTUATOR must be one of INCREMENT (0), "
        "VARIABLE-INCREMENT (1), VELOCITY (2), ACCELERATION (3)\n",
    ),
    (
        ["2 JOINTS ! BOXES ENCODER ! NUM-CELLS . NUM-INPUTS ."],
        "OK 2 JOINTS ! BOXES ENCODER ! NUM-CELLS . NUM-INPUTS .\n2 10 OK \n",
    ),
    (
        ["1 JOINTS ! TILES ENCODER ! 2 NUM-TILINGS ! 1 GOAL-INPUTS ! NUM-INPUTS ."],
        "OK 1 JOINTS ! TILES ENCODER ! 2 NUM-TILINGS ! 1 GOAL-INPUTS ! NUM-INPUTS .\n20 OK \n",
    ),
    (
        ["2 JOINTS ! VELOCITY ACTUATOR ! 0 0 !GOAL 10 -10 MOVE-TO SHORT 2 STEPS"],
        "OK 2 JOINTS ! VELOCITY ACTUATOR ! 0 0 !GOAL 10 -10 MOVE-TO SHORT 2 STEPS\n"
        "DISTANCE ENCODER RETURNED 200 \n",
    ),
]


@pytest.mark.parametrize("lines, start", SHELL)
def test_the_option_words(lines, start):
    text, _ = transcript(lines)
    assert text.startswith(start)


def test_a_refused_option_changes_nothing():
    _, f = transcript(["10 10 10 MOVE-TO INIT 5 STEPS"])
    before = f.machine.to_dict()
    run_lines(f, ["0 JOINTS !", "201 NUM-TILES !", "3 ARITHMETIC !"], Output(io.StringIO()))
    assert f.machine.to_dict() == before


def test_help_keeps_1982_and_help_options_lists_the_new_words():
    text, f = transcript(["HELP", "HELP-OPTIONS"])
    from asn.core.printing import HELP_TEXT

    assert text.startswith("OK HELP\n" + HELP_TEXT)
    for word in (
        "JOINTS",
        "NUM-BOXES",
        "NUM-TILINGS",
        "NUM-TILES",
        "MAX-STEP",
        "SPEED-LIMIT",
        "GOAL-INPUTS",
        "ENCODER",
        "ACTUATOR",
        "ARITHMETIC",
    ):
        assert f"\n  {word} " in text
    assert "HELP-OPTIONS" not in HELP_TEXT


def test_float_values_reach_the_stack_as_cells():
    text, f = transcript(["FLOAT ARITHMETIC ! 150 150 150 MOVE-TO P ? 0 @POS ."])
    assert text.endswith("\n1964 150 OK \n")  # 67,500 rounded, as a cell
    assert f.machine.p == 67500.0


def test_a_configured_shell_machine_is_saved_and_restored(tmp_path):
    path = tmp_path / "opt"
    _, f = transcript(
        [
            "2 JOINTS ! TILES ENCODER ! ACCELERATION ACTUATOR !",
            "5 -5 MOVE-TO INIT 7 STEPS",
            f"SAVE {path}",
        ]
    )
    saved = f.machine.to_dict()
    _, g = transcript([f"RESTORE {path}", "JOINTS ? ENCODER ? ACTUATOR ?"])
    assert g.machine.to_dict() == saved


# == the arm of N joints and the float arm =========================================
def test_the_arm_of_a_configuration():
    arm = CartesianManipulator(position=(40000,), config=Config(joints=1, actuator="velocity"))
    assert (arm.position, arm.goal, arm.velocity, arm.stepsize) == ((-25536,), (0,), (0,), 1)
    with pytest.raises(ValueError, match="each must be a cell"):
        arm.act((40000,))
    from asn.core.plant import FloatArm

    real = FloatArm(position=(5,), config=Config(joints=1, arithmetic="float"))
    assert (real.position, real.velocity, real.stepsize) == ((5.0,), (0.0,), 1)
    real.set_goal(-3)
    assert real.eval() == 64.0
    real.act((1.0,))
    assert real.position == (6.0,)
    with pytest.raises(ValueError, match="moves: expected 1 joint values, got 2"):
        real.act((1.0, 1.0))


def test_the_float_payoff_is_measured_from_the_goal():
    m = Machine(joints=1, arithmetic="float")
    m.set_goal(3)
    m.move_to(10)
    assert m.p == 49.0
