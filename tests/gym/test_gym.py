"""asn.gym: the manipulator as a Gymnasium environment, its vector form, the ASN as an agent.

Expected values are worked here from the task's definition (position plus
move, payoff the wrapped sum of squared errors, reward POLD - P) with this
file's own 16-bit wrap, or taken from Appendix A and from asn.Machine.
"""

import json
import re
import warnings
from pathlib import Path

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium")

from gymnasium.error import InvalidAction, ResetNeeded  # noqa: E402
from gymnasium.utils.env_checker import check_env  # noqa: E402

from asn import Machine  # noqa: E402
from asn.gym import ENV_ID, ASNAgent, ManipulatorEnv, ManipulatorVectorEnv  # noqa: E402
from asn.gym.vector import MAX_NUM_ENVS, check_num_envs  # noqa: E402

README = Path(__file__).resolve().parents[2] / "docs" / "GYM.md"


def wrap(n):
    """A signed 16-bit cell, written out independently of asn.core.fixedpoint."""
    return (n + 32768) % 65536 - 32768


def payoff(position, goal=(0, 0, 0)):
    total = 0
    for p, g in zip(position, goal):
        error = wrap(p - g)
        total = wrap(total + wrap(error * error))
    return total


# -- the environment ------------------------------------------------------------


@pytest.mark.parametrize(
    "keywords",
    [
        {},
        {"goal_inputs": True},
        {"stepsize": 3, "goal": (5, -5, 0)},
        {"max_steps": 5, "spread": 300},
    ],
)
def test_check_env_passes_without_warnings(keywords):
    env = gymnasium.make(ENV_ID, **keywords)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_env(env.unwrapped)


def test_spaces():
    env = gymnasium.make(ENV_ID)
    assert env.observation_space == gymnasium.spaces.Box(-32768, 32767, (3,), np.int16)
    assert env.action_space == gymnasium.spaces.MultiDiscrete([3, 3, 3])
    with_goal = gymnasium.make(ENV_ID, goal_inputs=True)
    assert with_goal.observation_space.shape == (6,)


# (start, goal, stepsize, actions, positions after each step)
STEP_TABLE = [
    ((10, 10, 10), (0, 0, 0), 1, [(0, 0, 0), (2, 1, 0)], [(9, 9, 9), (10, 9, 8)]),
    ((0, 0, 0), (5, -5, 0), 2, [(2, 0, 1), (2, 2, 2)], [(2, -2, 0), (4, 0, 2)]),
    ((180, 180, 0), (0, 0, 0), 1, [(2, 2, 1)], [(181, 181, 0)]),  # P wraps
    ((32767, -32768, 0), (0, 0, 0), 1, [(2, 0, 1)], [(-32768, 32767, 0)]),  # joints wrap
]


@pytest.mark.parametrize("start, goal, stepsize, actions, positions", STEP_TABLE)
def test_steps_move_evaluate_and_reward(start, goal, stepsize, actions, positions):
    env = gymnasium.make(ENV_ID, goal=goal, stepsize=stepsize)
    observation, info = env.reset(options={"start": start})
    assert observation.tolist() == list(start)
    assert info["payoff"] == payoff(start, goal)
    pold = payoff(start, goal)
    for action, position in zip(actions, positions):
        observation, reward, terminated, truncated, info = env.step(np.array(action))
        assert observation.tolist() == list(position)
        p = payoff(position, goal)
        assert info["payoff"] == p
        assert reward == wrap(pold - p) and isinstance(reward, float)
        assert (terminated, truncated) == (False, False)
        pold = p


# (keywords, start, actions, observations: position then velocity), worked by hand
VELOCITY_TABLE = [
    (
        {"actuator": "velocity", "speed_limit": 4, "stepsize": 3},
        (0, 0),
        [(2, 0), (2, 1), (0, 0)],
        [(3, -3, 3, -3), (6, -3, 3, 0), (3, -6, -3, -3)],
    ),
    (
        {"actuator": "acceleration", "speed_limit": 4, "stepsize": 3},
        (0, 0),
        [(2, 0), (2, 1), (0, 1)],
        [(3, -3, 3, -3), (7, -6, 4, -3), (8, -9, 1, -3)],
    ),
    ({"actuator": "increment", "stepsize": 2}, (1, 1), [(2, 0)], [(3, -1)]),
]


@pytest.mark.parametrize("keywords, start, actions, observations", VELOCITY_TABLE)
def test_two_joints_and_the_velocity_actuators(keywords, start, actions, observations):
    env = gymnasium.make(ENV_ID, joints=2, **keywords)
    width = 4 if keywords["actuator"] != "increment" else 2
    assert env.observation_space.shape == (width,)
    assert env.action_space == gymnasium.spaces.MultiDiscrete([3, 3])
    observation, _ = env.reset(options={"start": start})
    assert observation.tolist() == list(start) + [0, 0][: width - 2]
    for action, expected in zip(actions, observations):
        observation, reward, *_ = env.step(np.array(action))
        assert observation.tolist() == list(expected)[:width]


def test_agent_follows_a_two_joint_tiles_machine_with_goal_inputs():
    options = {"joints": 2, "encoder": "tiles", "tilings": 3, "tiles": 4, "goal_inputs": True}
    env = gymnasium.make(ENV_ID, **options)
    observation, _ = env.reset(options={"start": (40, -30)})
    agent = ASNAgent(
        env.observation_space, env.action_space, rnd=1234, encoder="tiles", tilings=3, tiles=4
    )
    m = Machine(rnd=1234, **options)
    m.move_to(40, -30)
    m.init()
    assert agent.network.inputs == m.network.inputs == 2 * 2 * 12
    for step in range(300):
        observation, reward, *_ = env.step(agent.act(observation))
        agent.learn(reward)
        m.step()
        assert observation.tolist() == list(m.position) + [0, 0], f"step {step}"
        assert agent.network.w == m.network.w


def test_goal_from_reset_and_in_the_observation():
    env = gymnasium.make(ENV_ID, goal_inputs=True, goal=(1, 2, 3))
    observation, info = env.reset(options={"start": (0, 0, 0)})
    assert observation.tolist() == [0, 0, 0, 1, 2, 3]
    observation, info = env.reset(options={"start": (0, 0, 0), "goal": (-7, 0, 7)})
    assert observation.tolist() == [0, 0, 0, -7, 0, 7]
    assert info["payoff"] == 98
    observation, _ = env.reset(options={"start": (4, 4, 4)})  # back to the env's goal
    assert observation.tolist() == [4, 4, 4, 1, 2, 3]


def test_reset_seed_is_reproducible_and_draws_in_the_workspace():
    env = gymnasium.make(ENV_ID)
    first = [env.reset(seed=7)[0].tolist()] + [env.reset()[0].tolist() for _ in range(20)]
    again = [env.reset(seed=7)[0].tolist()] + [env.reset()[0].tolist() for _ in range(20)]
    assert first == again
    assert env.reset(seed=8)[0].tolist() != first[0]
    values = np.array(first)
    assert values.min() >= -100 and values.max() <= 100 and len({*map(tuple, first)}) > 15
    small = gymnasium.make(ENV_ID, spread=2)
    drawn = np.array([small.reset(seed=s)[0] for s in range(50)])
    assert set(drawn.ravel().tolist()) == {-2, -1, 0, 1, 2}


def test_truncation_after_max_steps_and_never_termination():
    env = gymnasium.make(ENV_ID, max_steps=3)
    env.reset(seed=0)
    flags = [env.step(np.array([1, 1, 1]))[2:4] for _ in range(3)]
    assert flags == [(False, False), (False, False), (False, True)]
    with pytest.raises(ResetNeeded):
        env.step(np.array([1, 1, 1]))
    env.reset()
    assert env.step(np.array([1, 1, 1]))[2:4] == (False, False)


def test_the_default_horizon_is_appendix_a_s_2000_steps():
    env = gymnasium.make(ENV_ID)
    env.reset(seed=0)
    truncated = [env.step(np.array([1, 1, 1]))[3] for _ in range(2000)]
    assert truncated.index(True) == 1999 and truncated.count(True) == 1


# -- bad input ------------------------------------------------------------------

BAD_ACTIONS = [
    ("too short", np.array([1, 1])),
    ("too long", np.array([1, 1, 1, 1])),
    ("a matrix", np.array([[1, 1, 1]])),
    ("3 is no index", np.array([1, 3, 1])),
    ("negative", np.array([-1, 1, 1])),
    ("floats", np.array([1.0, 1.0, 1.0])),
    ("a scalar", 1),
    ("a string", "111"),
    ("None", None),
    ("booleans", np.array([True, False, True])),
]


@pytest.mark.parametrize("what, action", BAD_ACTIONS, ids=[a for a, _ in BAD_ACTIONS])
def test_bad_actions_raise_and_change_nothing(what, action):
    env = ManipulatorEnv()
    env.reset(options={"start": (10, 10, 10)})
    with pytest.raises(InvalidAction, match="the action must be 3 integers"):
        env.step(action)
    assert env.plant.sense() == (10, 10, 10) and env.pold == 300 and env.elapsed == 0


BAD_SETUPS = [
    ({"joints": 9}, "joints must be an integer in 1..8"),
    ({"actuator": "variable"}, "the 'variable' actuator (moves by activation) is not"),
    ({"arithmetic": "float"}, "arithmetic must be 'fixed'"),
    ({"colour": 1}, "unknown option 'colour'"),
    ({"goal": (1, 2)}, "goal must be 3 integers"),
    ({"stepsize": 1.5}, "stepsize must be an integer"),
    ({"max_steps": 0}, "max_steps must be an integer in 1"),
    ({"max_steps": 2**31}, "max_steps must be an integer in 1..2147483647"),
    ({"spread": -1}, "spread must be an integer in 0"),
    ({"render_mode": "human"}, "renders nothing"),
]


@pytest.mark.parametrize("keywords, message", BAD_SETUPS)
def test_bad_environment_keywords(keywords, message):
    with pytest.raises(ValueError, match=re.escape(message)):
        ManipulatorEnv(**keywords)


BAD_RESETS = [
    ({"start": (1, 2)}, "start must be 3 integers"),
    ({"start": (1, 2, 40000)}, "start must be 3 integers"),
    ({"start": (1.5, 2, 3)}, "start must be 3 integers"),
    ({"goal": "abc"}, "goal must be 3 integers"),
    ({"begin": (1, 2, 3)}, "unknown reset option 'begin'"),
    ({"start": None}, "start must be 3 integers in -32768..32767, not None"),
    ({"goal": None}, "goal must be 3 integers in -32768..32767, not None"),
]


@pytest.mark.parametrize("options, message", BAD_RESETS)
def test_bad_reset_options(options, message):
    env = ManipulatorEnv()
    with pytest.raises(ValueError, match=re.escape(message)):
        env.reset(options=options)
    with pytest.raises(ResetNeeded):  # a failed reset begins no episode
        env.step(np.array([1, 1, 1]))


@pytest.mark.parametrize("options", ["notadict", [("start", (1, 2, 3))], 5])
def test_reset_options_must_be_a_dict(options):
    message = f"reset options must be a dict, not {options!r}"
    env, vector = ManipulatorEnv(), ManipulatorVectorEnv(2)
    with pytest.raises(ValueError, match=f"^{re.escape(message)}$"):
        env.reset(options=options)
    with pytest.raises(ValueError, match=f"^{re.escape(message)}$"):
        vector.reset(options=options)
    with pytest.raises(ResetNeeded):  # nothing began
        env.step(np.array([1, 1, 1]))


@pytest.mark.parametrize("limit", [0, -1, 2**31, 1.5, True])
def test_the_vector_refuses_an_episode_limit_outside_1_to_2_31(limit):
    message = f"max_episode_steps must be an integer in 1..2147483647, not {limit!r}"
    with pytest.raises(ValueError, match=f"^{re.escape(message)}$"):
        ManipulatorVectorEnv(2, max_episode_steps=limit)
    assert ManipulatorVectorEnv(2, max_episode_steps=1).max_steps == 1


def test_the_registration_names_the_horizon_and_time_limit_truncates_there():
    env = gymnasium.make(ENV_ID)
    assert env.spec.max_episode_steps == 2000
    short = gymnasium.make(ENV_ID, max_steps=3, max_episode_steps=3)
    short.reset(options={"start": (5, 5, 5)})
    flags = [short.step(np.array([1, 1, 1]))[3] for _ in range(3)]
    assert flags == [False, False, True]
    vector = gymnasium.make_vec(
        ENV_ID, num_envs=2, vectorization_mode="vector_entry_point", max_episode_steps=4
    )
    assert vector.unwrapped.max_steps == 4  # the fewer of max_steps and max_episode_steps
    vector.reset(seed=1)
    flags = [vector.step(np.ones((2, 3), int))[3].tolist() for _ in range(4)]
    assert flags == [[False, False]] * 3 + [[True, True]]
    assert ManipulatorVectorEnv(1, max_steps=9, max_episode_steps=20).max_steps == 9


def test_import_without_gymnasium_names_the_extra():
    import subprocess
    import sys

    script = (
        "import sys; sys.modules['gymnasium'] = None\n"
        "try:\n    import asn.gym\n"
        "except ImportError as e:\n    print(type(e).__name__, e)"
    )
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True)
    assert done.returncode == 0 and done.stderr == ""
    assert done.stdout.strip() == (
        "ImportError asn.gym needs gymnasium, an optional extra: pip install 'asn[gym]'"
    )


def test_the_largest_horizon():
    assert ManipulatorEnv(max_steps=2**31 - 1).max_steps == 2**31 - 1
    assert ManipulatorVectorEnv(1, max_steps=2**31 - 1).single.max_steps == 2**31 - 1


def test_step_before_reset():
    with pytest.raises(ResetNeeded):
        ManipulatorEnv().step(np.array([1, 1, 1]))
    with pytest.raises(ResetNeeded):
        ManipulatorVectorEnv(2).step(np.ones((2, 3), int))


# -- the vector environment -----------------------------------------------------


def _singles_with_next_step_autoreset(n, seed, keywords, actions):
    """N single environments driven as Gymnasium's next-step autoreset says."""
    envs = [gymnasium.make(ENV_ID, **keywords) for _ in range(n)]
    first = [env.reset(seed=seed + i) for i, env in enumerate(envs)]
    rows = [np.array([o for o, _ in first])]
    done = [False] * n
    for action in actions:
        step = []
        for i, env in enumerate(envs):
            if done[i]:
                observation, info = env.reset()
                step.append((observation, 0.0, False, False, info["payoff"]))
            else:
                observation, reward, terminated, truncated, info = env.step(action[i])
                step.append((observation, reward, terminated, truncated, info["payoff"]))
            done[i] = step[-1][2] or step[-1][3]
        rows.append(step)
    return rows


@pytest.mark.parametrize(
    "keywords",
    [
        {"max_steps": 7},
        {"max_steps": 4, "goal_inputs": True, "goal": (3, -2, 1), "stepsize": 5},
        {"max_steps": 1, "spread": 32767},  # autoreset every other step; wraps
        {"max_steps": 9, "joints": 2, "actuator": "velocity", "speed_limit": 2, "stepsize": 3},
        {"max_steps": 9, "joints": 5, "actuator": "acceleration", "goal_inputs": True},
    ],
)
def test_vector_equals_single_environments_step_for_step(keywords):
    n, seed = 6, 1982
    rng = np.random.default_rng(0)
    joints = keywords.get("joints", 3)
    actions = rng.integers(0, 3, size=(40, n, joints))
    singles = _singles_with_next_step_autoreset(n, seed, keywords, actions)
    vector = gymnasium.make_vec(
        ENV_ID, num_envs=n, vectorization_mode="vector_entry_point", **keywords
    )
    assert vector.metadata["autoreset_mode"] == gymnasium.vector.AutoresetMode.NEXT_STEP
    observations, infos = vector.reset(seed=seed)
    assert (observations == singles[0]).all() and observations.dtype == np.int16
    truncations_seen = 0
    for action, expected in zip(actions, singles[1:]):
        observations, rewards, terminations, truncations, infos = vector.step(action)
        assert (observations == np.array([e[0] for e in expected])).all()
        assert rewards.tolist() == [e[1] for e in expected]
        assert terminations.tolist() == [e[2] for e in expected]
        assert truncations.tolist() == [e[3] for e in expected]
        assert infos["payoff"].tolist() == [e[4] for e in expected]
        truncations_seen += int(truncations.sum())
    assert truncations_seen > 0


def _random_env_keywords(rng) -> dict:
    """A configuration drawn over every Config option, with a box near the starts."""
    joints = rng.randint(1, 4)
    keywords = {
        "joints": joints,
        "max_steps": rng.randint(1, 12),
        "spread": rng.choice([3, 8, 100]),
        "stepsize": rng.choice([1, 2, 5]),
        "goal": tuple(rng.randint(-6, 6) for _ in range(joints)),
        "encoder": rng.choice(["ramps", "boxes", "tiles"]),
        "goal_inputs": rng.random() < 0.5,
        "actuator": rng.choice(["increment", "velocity", "acceleration", "variable"]),
        "arithmetic": rng.choice(["fixed", "fixed", "fixed", "float"]),
        "evaluation": rng.choice(["every-step"] * 4 + ["goal"]),
        "hidden": rng.choice([0, 0, 2]),
    }
    if keywords["actuator"] in ("velocity", "acceleration"):
        keywords["speed_limit"] = rng.randint(1, 4)
    if rng.random() < 0.7:
        lows = [rng.randint(-5, 2) for _ in range(joints)]
        keywords["obstacle"] = [(lo, lo + rng.randint(0, 6)) for lo in lows]
    return keywords


@pytest.mark.parametrize("seed", range(40))
def test_vector_equals_single_environments_for_random_configurations(seed):
    """Every option: the vector form refuses what the single one refuses, else equals it."""
    import random

    rng = random.Random(seed)
    keywords = _random_env_keywords(rng)
    try:
        ManipulatorEnv(**keywords)
    except ValueError as refused:
        with pytest.raises(ValueError) as also:
            ManipulatorVectorEnv(3, **keywords)
        assert str(also.value) == str(refused)
        return
    n, joints = 4, keywords["joints"]
    actions = np.random.default_rng(seed).integers(0, 3, size=(30, n, joints))
    singles = _singles_with_next_step_autoreset(n, seed, keywords, actions)
    vector = ManipulatorVectorEnv(n, **keywords)
    observations, _ = vector.reset(seed=seed)
    assert (observations == singles[0]).all()
    for action, expected in zip(actions, singles[1:]):
        observations, rewards, terminations, truncations, infos = vector.step(action)
        assert (observations == np.array([e[0] for e in expected])).all()
        assert rewards.tolist() == [e[1] for e in expected]
        assert truncations.tolist() == [e[3] for e in expected]
        assert infos["payoff"].tolist() == [e[4] for e in expected]


OBSTACLE = [[5, 15], [5, 15], [-40, 40]]


@pytest.mark.parametrize("actuator", ["increment", "velocity", "acceleration"])
def test_the_vector_arms_stop_at_the_obstacle_as_the_single_arm_does(actuator):
    """From 16 10 0 a move of x by -1 would enter the box: x stays, reward 0."""
    single = gymnasium.make(ENV_ID, obstacle=OBSTACLE, actuator=actuator).unwrapped
    single.reset(options={"start": (16, 10, 0)})
    observation, reward, *_ = single.step(np.array([0, 1, 1]))
    vector = ManipulatorVectorEnv(2, obstacle=OBSTACLE, actuator=actuator)
    vector.reset(options={"start": (16, 10, 0)})
    observations, rewards, *_ = vector.step(np.array([[0, 1, 1]] * 2))
    assert observation[:3].tolist() == [16, 10, 0] and reward == 0.0
    assert observations[:, :3].tolist() == [[16, 10, 0]] * 2 and rewards.tolist() == [0.0, 0.0]
    assert (observations == observation).all()


def _same(a, b) -> bool:
    """Deep equality of observations and infos (dicts, object arrays of arrays)."""
    if isinstance(a, dict):
        return isinstance(b, dict) and a.keys() == b.keys() and all(_same(a[k], b[k]) for k in a)
    if isinstance(a, np.ndarray) and a.dtype == object:
        return a.shape == b.shape and all(_same(x, y) for x, y in zip(a, b, strict=True))
    if a is None or b is None:
        return a is b
    a, b = np.asarray(a), np.asarray(b)
    return a.shape == b.shape and a.dtype == b.dtype and (a == b).all()


MODES = list(gymnasium.vector.AutoresetMode)


@pytest.mark.parametrize("mode", MODES)
@pytest.mark.parametrize(
    "keywords",
    [
        {"max_steps": 3},
        {"max_steps": 1, "spread": 32767},
        {
            "max_steps": 5,
            "joints": 2,
            "actuator": "acceleration",
            "goal_inputs": True,
            "goal": (4, -4),
            "stepsize": 2,
        },
    ],
)
def test_vector_equals_gymnasium_s_sync_vector_env_in_every_autoreset_mode(mode, keywords):
    n, seed = 5, 7
    joints = keywords.get("joints", 3)
    reference = gymnasium.vector.SyncVectorEnv(
        [lambda: ManipulatorEnv(**keywords)] * n, autoreset_mode=mode
    )
    vector = ManipulatorVectorEnv(n, autoreset_mode=mode, **keywords)
    assert vector.metadata["autoreset_mode"] == mode
    for a, b in zip(reference.reset(seed=seed), vector.reset(seed=seed), strict=True):
        assert _same(a, b)
    rng = np.random.default_rng(1)
    resets = 0
    for _ in range(25):
        ended = reference._autoreset_envs.copy()
        if mode == gymnasium.vector.AutoresetMode.DISABLED and ended.any():
            options = {"reset_mask": ended, "start": (1,) * joints}
            with pytest.raises(ResetNeeded, match="reset it with options"):
                vector.step(np.ones((n, joints), int))
            expected = reference.reset(options=dict(options))
            assert all(
                _same(a, b) for a, b in zip(expected, vector.reset(options=options), strict=True)
            )
            resets += 1
        action = rng.integers(0, 3, size=(n, joints))
        expected, got = reference.step(action), vector.step(action)
        assert all(_same(a, b) for a, b in zip(expected, got, strict=True)), (expected, got)
        resets += int(expected[3].any())
    assert resets > 3


def test_vector_views_of_the_engine_s_arrays():
    assert ManipulatorVectorEnv().num_envs == 1
    vector = ManipulatorVectorEnv(2, joints=2, actuator="velocity", goal=(3, 4))
    vector.reset(options={"start": [(1, 2), (5, 6)]})
    vector.step(np.array([[2, 0], [1, 2]]))
    assert vector.position.tolist() == [[2, 1], [5, 7]]
    assert vector.velocity.tolist() == [[1, -1], [0, 1]]
    assert vector.goal.tolist() == [[3, 4], [3, 4]]
    assert vector.pos.shape == (2, 2) and vector.pos.tolist() == [[2, 5], [1, 7]]
    vector.position[0, 0] = 99  # a copy
    assert vector.position[0, 0] == 2


def test_vector_reset_mask_resets_only_those():
    vector = ManipulatorVectorEnv(3, max_steps=50)
    vector.reset(options={"start": (5, 5, 5)})
    vector.step(np.full((3, 3), 2))
    mask = np.array([False, True, False])
    observations, infos = vector.reset(options={"reset_mask": mask, "start": (1, 2, 3)})
    assert observations.tolist() == [[6, 6, 6], [1, 2, 3], [6, 6, 6]]
    assert infos["payoff"].tolist() == [0, 14, 0] and infos["_payoff"].tolist() == [0, 1, 0]
    assert vector.elapsed.tolist() == [1, 0, 1]


def test_a_masked_reset_reseeds_only_the_masked_environments():
    """reset(seed=100) with mask [True, False]: env 1 keeps its generator."""
    masked, plain = ManipulatorVectorEnv(2, max_steps=1), ManipulatorVectorEnv(2, max_steps=1)
    for vector in (masked, plain):
        vector.reset(seed=5)
    masked.reset(seed=100, options={"reset_mask": np.array([True, False])})
    single = ManipulatorEnv(max_steps=1)
    first, _ = single.reset(seed=100)
    assert masked.position[0].tolist() == first.tolist()
    for vector in (masked, plain):
        vector.step(np.ones((2, 3), int))  # truncated: the next step resets
    after_masked, *_ = masked.step(np.ones((2, 3), int))
    after_plain, *_ = plain.step(np.ones((2, 3), int))
    assert after_masked[1].tolist() == after_plain[1].tolist()  # env 1's own draw
    single.step(np.array([1, 1, 1]))
    assert after_masked[0].tolist() == single.reset()[0].tolist()  # env 0 from seed 100


@pytest.mark.parametrize(
    "call, error, message",
    [
        (
            lambda v: v.reset(options={"reset_mask": [True, False]}),
            ValueError,
            r"reset_mask must be a numpy bool array of shape \(2,\)",
        ),
        (lambda v: v.reset(options={"reset_mask": np.array([1, 0])}), ValueError, "bool array"),
        (lambda v: v.reset(options={"reset_mask": np.zeros(3, bool)}), ValueError, r"shape \(2,\)"),
        (lambda v: v.reset(options={"reset_mask": np.zeros(2, bool)}), ValueError, "one True"),
        (
            lambda v: ManipulatorVectorEnv(2).reset(
                options={"reset_mask": np.array([True, False])}
            ),
            ValueError,
            "first reset",
        ),
        (
            lambda v: ManipulatorVectorEnv(2, autoreset_mode="sometimes"),
            ValueError,
            "autoreset_mode must be one of NextStep, SameStep, Disabled, not 'sometimes'",
        ),
    ],
)
def test_vector_bad_reset_masks_and_modes_change_nothing(call, error, message):
    vector = ManipulatorVectorEnv(2)
    vector.reset(options={"start": (9, 9, 9)})
    with pytest.raises(error, match=message):
        call(vector)
    assert vector.position.tolist() == [[9, 9, 9]] * 2


def test_vector_autoreset_mode_by_name_and_through_make_vec():
    assert (
        ManipulatorVectorEnv(1, autoreset_mode="SameStep").autoreset_mode
        == gymnasium.vector.AutoresetMode.SAME_STEP
    )
    vector = gymnasium.make_vec(
        ENV_ID,
        num_envs=2,
        vectorization_mode="vector_entry_point",
        autoreset_mode=gymnasium.vector.AutoresetMode.DISABLED,
    )
    assert vector.metadata["autoreset_mode"] == gymnasium.vector.AutoresetMode.DISABLED


def test_vector_reset_options_per_environment_and_seed_lists():
    vector = ManipulatorVectorEnv(2)
    observations, infos = vector.reset(options={"start": [(1, 2, 3), (4, 5, 6)], "goal": (1, 0, 0)})
    assert observations.tolist() == [[1, 2, 3], [4, 5, 6]]
    assert infos["payoff"].tolist() == [0 + 4 + 9, 9 + 25 + 36]
    a = vector.reset(seed=[5, 9])[0]
    b = ManipulatorVectorEnv(2).reset(seed=[5, 9])[0]
    assert (a == b).all()
    assert a[1].tolist() == ManipulatorEnv().reset(seed=9)[0].tolist()


@pytest.mark.parametrize(
    "actions",
    [
        np.ones((3, 3), int),
        np.ones((2, 2), int),
        np.full((2, 3), 3),
        np.full((2, 3), -1),
        np.ones((2, 3)),
        "abc",
        None,
    ],
)
def test_vector_bad_actions_change_nothing(actions):
    vector = ManipulatorVectorEnv(2)
    vector.reset(options={"start": (10, 10, 10)})
    with pytest.raises(InvalidAction, match=r"shape \(2, 3\)"):
        vector.step(actions)
    assert vector.position.tolist() == [[10, 10, 10]] * 2 and vector.elapsed.tolist() == [0, 0]


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda v: v.reset(seed=[1]), "seed must be an int or 2 seeds"),
        (lambda v: v.reset(options={"start": np.zeros((3, 3), int)}), "start must be 3 integers"),
        (lambda v: v.reset(options={"goal": [(1, 2, 3), (1, 2)]}), "goal must be 3 integers"),
        (lambda v: v.reset(options={"here": 1}), "unknown reset option 'here'"),
    ],
)
def test_vector_bad_resets(call, message):
    with pytest.raises(ValueError, match=re.escape(message)):
        call(ManipulatorVectorEnv(2))


def test_bad_num_envs():
    with pytest.raises(ValueError, match="num_envs must be an integer in 1"):
        ManipulatorVectorEnv(0)


@pytest.mark.parametrize("num_envs", [10**7, MAX_NUM_ENVS + 1])
def test_num_envs_past_what_fits_in_memory_is_refused_in_one_line(num_envs):
    with pytest.raises(ValueError) as raised:
        gymnasium.make_vec(ENV_ID, num_envs=num_envs, vectorization_mode="vector_entry_point")
    message = str(raised.value)
    assert "\n" not in message
    assert message.startswith(f"num_envs must be at most {MAX_NUM_ENVS:,} (about 2,048 bytes")
    assert message.endswith(f"GiB), not {num_envs}")


@pytest.mark.parametrize(
    ("num_envs", "taken"),
    [
        (1, True),
        (MAX_NUM_ENVS, True),
        (np.int64(3), True),
        (True, False),
        (1.5e7, False),
        ("x", False),
    ],
)
def test_num_envs_up_to_the_cap_are_taken(num_envs, taken):
    if taken:
        assert check_num_envs(num_envs) == num_envs
    else:
        with pytest.raises(ValueError, match=f"an integer in 1..1048576, not {num_envs!r}$"):
            check_num_envs(num_envs)


# -- the agent: Appendix A through agent and environment --------------------------


@pytest.fixture(scope="module")
def agent_run():
    """2,000 learning steps of ASNAgent on asn/Manipulator-v0 from (10, 10, 10)."""
    env = gymnasium.make(ENV_ID)
    observation, _ = env.reset(options={"start": (10, 10, 10)})
    agent = ASNAgent(env.observation_space, env.action_space, rnd=45974)
    record = [{"position": observation.tolist()}]
    truncated = False
    for _ in range(2000):
        assert not truncated
        action = agent.act(observation)
        y = list(agent.network.y)
        observation, reward, terminated, truncated, info = env.step(action)
        agent.learn(reward)
        record.append(
            {
                "position": observation.tolist(),
                "payoff": info["payoff"],
                "reinforcement": reward,
                "y": y,
                "s": list(agent.network.s),
                "x": list(agent.network.x),
                "w": [list(row) for row in agent.network.w],
            }
        )
    assert truncated
    return record


def test_agent_follows_the_machine_step_for_step(agent_run):
    m = Machine(rnd=45974)
    m.move_to(10, 10, 10)
    m.init()
    for step in range(1, 2001):
        m.step()
        now = agent_run[step]
        assert now["position"] == list(m.position), f"step {step}"
        assert (now["payoff"], now["reinforcement"]) == (m.payoff, m.reinforcement)
        assert now["w"] == m.weights.tolist(), f"step {step}"


def test_agent_reproduces_appendix_a(agent_run, appendix):
    printed = {
        int(k): v["position"]
        for k, v in appendix["positions"].items()
        if int(k) <= 2000 and v["position"] is not None
    }
    printed.update({int(k): v for k, v in appendix["very_short_lines"].items() if int(k) <= 2000})
    assert len(printed) == 89 + 1  # steps 11..100 but 60 (illegible), and 1000
    for step, position in printed.items():
        assert agent_run[step]["position"] == position, f"step {step}"
    for entry in appendix["long_steps"]:
        now = agent_run[entry["step"]]
        assert now["position"] == entry["position"]
        assert now["y"] == entry["action"]
        assert now["reinforcement"] == entry["reinforcement"]
    for step in ("1000", "2000"):
        dump, now = appendix["show_net"][step], agent_run[int(step)]
        assert [row["w"] for row in dump["inputs"]] == [list(c) for c in zip(*now["w"])]
        assert dump["s"] == now["s"] and dump["y"] == now["y"]


def test_the_gymnasium_page_s_examples_run():
    """Every python block of docs/GYM.md, in order, in one namespace."""
    text = README.read_text()
    section = text.split("# Beyond 1982: Gymnasium")[1].split("\n## ")[0]
    blocks = [part.split("\n```")[0] for part in section.split("```python\n")[1:]]
    assert len(blocks) >= 3
    namespace = {}
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # check_env's warnings too
        for code in blocks:
            exec(compile(code, "docs/GYM.md", "exec"), namespace)
    assert namespace["positions"][1000 - 1] == [0, 5, 1]  # VERY-SHORT after 1000 steps
    assert namespace["agent"].network.inputs == 24  # 4 observations x 6 boxes


# -- the agent on other spaces, and its bad input --------------------------------


def test_agent_on_cartpole_discrete_and_float_box_bounds():
    env = gymnasium.make("CartPole-v1")
    high = np.array([2.4, 3.0, 0.21, 3.5])
    agent = ASNAgent(
        env.observation_space, env.action_space, bounds=(-high, high), encoder="boxes", boxes=6
    )
    assert agent.network.cells == 1 and agent.network.inputs == 24
    observation, _ = env.reset(seed=3)
    x = None
    for _ in range(30):
        action = agent.act(observation)
        assert env.action_space.contains(action)
        x = list(agent.network.x)
        observation, reward, terminated, truncated, _ = env.step(action)
        agent.learn(reward)
        if terminated or truncated:
            observation, _ = env.reset()
    assert x.count(100) == 4 and sum(x) == 400  # one box on per variable


def test_agent_scales_a_float_box_onto_the_workspace():
    space = gymnasium.spaces.Box(np.array([0.0, -1.0]), np.array([1.0, 1.0]), dtype=np.float64)
    agent = ASNAgent(space, gymnasium.spaces.Discrete(3), encoder="boxes", boxes=4)
    agent.act(np.array([0.0, 0.99]))  # -100 and 99: the first and the last box
    assert agent.network.x == [100, 0, 0, 0, 0, 0, 0, 100]
    agent.learn(0)
    agent.act(np.array([0.5, -0.26]))  # 0 -> box 2; -26 -> box 1
    assert agent.network.x == [0, 0, 100, 0, 0, 100, 0, 0]


@pytest.mark.parametrize(
    "nvec, start, y, expected",
    [
        ([3, 3], [0, 0], [-100, 100], [0, 2]),
        ([3, 3], [0, 0], [0, 0], [1, 1]),
        ([2, 2], [0, 0], [-100, 100], [0, 1]),
        ([2, 3], [5, -1], [0, -100], [5, -1]),
    ],
)
def test_agent_actions_from_y(nvec, start, y, expected):
    space = gymnasium.spaces.MultiDiscrete(nvec, start=start)
    agent = ASNAgent(gymnasium.spaces.Box(-5, 5, (1,), np.int64), space)
    assert agent._action(y).tolist() == expected


def test_agent_discrete_two_choices():
    agent = ASNAgent(gymnasium.spaces.Box(-5, 5, (1,), np.int64), gymnasium.spaces.Discrete(2))
    assert [int(agent._action([y])) for y in (-100, 0, 100)] == [0, 0, 1]


def test_agent_is_reproducible_from_rnd():
    space = gymnasium.spaces.Box(-100, 100, (3,), np.int16)
    runs = []
    for rnd in (7, 7, 8):
        agent = ASNAgent(space, gymnasium.spaces.MultiDiscrete([3, 3, 3]), rnd=rnd)
        runs.append([agent.act(np.array([5, -5, 0], np.int16)).tolist() for _ in range(40)])
    assert runs[0] == runs[1] != runs[2]


def test_agent_c_and_std():
    space = gymnasium.spaces.Box(-100, 100, (1,), np.int16)
    quiet = ASNAgent(space, gymnasium.spaces.Discrete(3), std=0, c=10000)
    assert int(quiet.act(np.array([0], np.int16))) == 1  # no noise, no weight: Y 0
    quiet.learn(1)  # x 25 * y 0: no change
    assert quiet.network.w == [[0, 0]]
    quiet.network.w[0] = [100, 0]
    assert int(quiet.act(np.array([0], np.int16))) == 2  # S = 0.25
    quiet.learn(2)  # w += 0.25 * 1 * 2 * 1.00
    assert quiet.network.w == [[150, 50]]


BOX3 = gymnasium.spaces.Box(-100, 100, (3,), np.int16)
MD3 = gymnasium.spaces.MultiDiscrete([3, 3, 3])

BAD_AGENTS = [
    ((gymnasium.spaces.Discrete(4), MD3), {}, "needs a Box observation space"),
    ((BOX3, gymnasium.spaces.Discrete(4)), {}, "choose among 2 or 3 actions"),
    ((BOX3, gymnasium.spaces.MultiDiscrete([[3, 3]])), {}, "(one dimension)"),
    ((BOX3, gymnasium.spaces.Box(0, 1, (3,))), {}, "Discrete or MultiDiscrete"),
    ((gymnasium.spaces.Box(-np.inf, np.inf, (2,)), MD3), {}, "pass bounds=(low, high)"),
    ((gymnasium.spaces.Box(0, 1, (2,)), MD3), {"bounds": (1, 1)}, "finite bounds low < high"),
    ((gymnasium.spaces.Box(0, 70000, (2,), np.int64), MD3), {}, "must be cells"),
    ((BOX3, MD3), {"joints": 3}, "does not take 'joints'"),
    ((BOX3, MD3), {"encoder": "wavelets"}, "encoder must be one of"),
    ((BOX3, MD3), {"rnd": 65536}, "rnd must be an integer in 0..65535"),
    ((BOX3, MD3), {"c": 1.0}, "c must be an integer"),
    ((BOX3, MD3), {"std": 40000}, "std must be an integer"),
]


@pytest.mark.parametrize("space_pair, keywords, message", BAD_AGENTS)
def test_bad_agent_setups(space_pair, keywords, message):
    with pytest.raises(ValueError, match=re.escape(message)):
        ASNAgent(*space_pair, **keywords)


@pytest.mark.parametrize(
    "observation",
    [
        np.array([0, 0, 101], np.int16),
        np.array([0, 0], np.int16),
        np.array([0.5, 0, 0]),
        np.zeros((1, 3), np.int16),
        "abc",
        [[1, 2], [3]],
        [1, 2, 3],
    ],
)
def test_agent_refuses_observations_outside_the_space(observation):
    agent = ASNAgent(BOX3, MD3)
    state = agent.random.state
    with pytest.raises(ValueError, match="outside the observation space"):
        agent.act(observation)
    assert agent.random.state == state and agent.network.x == [0] * 6


@pytest.mark.parametrize(
    "reward, error",
    [
        (float("nan"), ValueError),
        (float("inf"), ValueError),
        ("1", ValueError),
        (None, ValueError),
        (True, ValueError),
    ],
)
def test_agent_refuses_bad_rewards(reward, error):
    agent = ASNAgent(BOX3, MD3)
    agent.act(np.array([10, 10, 10], np.int16))
    with pytest.raises(error, match="finite number"):
        agent.learn(reward)
    agent.learn(5)  # still ready to learn once


def test_agent_learns_once_per_act():
    agent = ASNAgent(BOX3, MD3)
    with pytest.raises(RuntimeError, match="needs an act"):
        agent.learn(1)
    agent.act(np.array([10, 10, 10], np.int16))
    agent.learn(1)
    with pytest.raises(RuntimeError, match="needs an act"):
        agent.learn(1)


def test_module_names_and_the_default_rnd():
    import asn.gym

    assert {
        "ASNAgent",
        "ManipulatorEnv",
        "ManipulatorVectorEnv",
        "BoxesAgent",
        "cartpole_trials",
    } <= set(asn.gym.__all__)
    assert ASNAgent(BOX3, MD3).random.state == 45974  # Appendix A's RND by default


# -- Gymnasium's CartPole-v1 and the 1983 learners ----------------------------------

from asn.gym import POLE_LEARNERS, BoxesAgent, cartpole_trials  # noqa: E402
from asn.pole import cartpole as pole  # noqa: E402

DEG = np.pi / 180
# (x, x_dot, theta, theta_dot) -> box: x + 3 x_dot + 9 theta + 54 theta_dot, worked by hand
BOX_TABLE = [
    ((0.0, 0.0, 0.0, 0.0), 1 + 3 * 1 + 9 * 3 + 54 * 1),
    ((-1.0, -0.6, -7 * DEG, -60 * DEG), 0),
    ((1.0, 0.6, 7 * DEG, 60 * DEG), 2 + 3 * 2 + 9 * 5 + 54 * 2),
    ((0.79, 0.49, 0.5 * DEG, 49 * DEG), 1 + 3 * 1 + 9 * 3 + 54 * 1),
    ((0.0, 0.0, -2 * DEG, 0.0), 1 + 3 * 1 + 9 * 1 + 54 * 1),
    ((2.5, 0.0, 0.0, 0.0), -1),
    ((0.0, 0.0, 13 * DEG, 0.0), -1),
]


@pytest.mark.parametrize("state, expected", BOX_TABLE)
def test_boxes_of_a_cartpole_observation(state, expected):
    assert BoxesAgent("random", seed=0).box(np.array(state, np.float32)) == expected


@pytest.mark.parametrize("learner", POLE_LEARNERS)
def test_a_boxes_agent_is_its_learner_of_the_pole_agents_table(learner):
    from asn.pole.agents import LEARNERS, make_agent

    agent = BoxesAgent(learner, seed=0)
    assert POLE_LEARNERS is LEARNERS and agent.learner == learner
    assert type(agent.agent) is type(make_agent(learner, 1))


def test_boxes_agent_reads_gymnasium_s_cartpole_state():
    env = gymnasium.make("CartPole-v1")
    observation, _ = env.reset(seed=5)
    agent = BoxesAgent(seed=5)
    assert agent.box(observation) == pole.box(tuple(env.unwrapped.state))
    for _ in range(20):
        action = agent.act(observation)
        assert action in (0, 1)
        observation, _, terminated, _, _ = env.step(action)
        agent.learn(observation, terminated)
        if terminated:
            break


@pytest.mark.parametrize("learner", POLE_LEARNERS)
def test_cartpole_trials_are_reproducible_and_bounded(learner):
    first = cartpole_trials(learner, 3, 6, max_steps=60)
    assert first == cartpole_trials(learner, 3, 6, max_steps=60)
    assert first != cartpole_trials(learner, 4, 6, max_steps=60)
    assert len(first) == 6 and all(1 <= n <= 60 for n in first)


def test_ase_with_ace_learns_to_balance_gymnasium_s_pole():
    lengths = cartpole_trials("ase-ace", 1, 40, max_steps=200)
    assert np.mean(lengths[:10]) < 60 and np.mean(lengths[-10:]) > 150
    assert lengths[-5:] == [200] * 5
    random = cartpole_trials("random", 1, 40, max_steps=200)
    assert max(random) < 100


@pytest.mark.parametrize(
    "call, error, message",
    [
        (
            lambda: BoxesAgent("sarsa"),
            ValueError,
            r"^unknown learner 'sarsa' \(one of ase-ace, ase, q, random\)$",
        ),
        (
            lambda: cartpole_trials("sarsa", 0, 1),
            ValueError,
            r"^unknown learner 'sarsa' \(one of ase-ace, ase, q, random\)$",
        ),
        (lambda: BoxesAgent().act(np.zeros(3)), ValueError, "4 values, not 3"),
        (lambda: BoxesAgent().act(np.array([3.0, 0, 0, 0])), ValueError, "past the failure"),
        (lambda: BoxesAgent().learn(np.zeros(4), False), RuntimeError, "needs an act"),
    ],
)
def test_boxes_agent_bad_input(call, error, message):
    with pytest.raises(error, match=message):
        call()


# -- `asn experiment pole --task gym`: the learners as lanes on CartPole-v1 -------------

from asn.commands import experiment as experiment_command  # noqa: E402
from asn.experiments import pole as pole_experiment  # noqa: E402
from asn.gym import cartpole as gym_cartpole  # noqa: E402
from asn.gym import run_gym  # noqa: E402
from asn.pole import runs as pole_runs  # noqa: E402


@pytest.mark.parametrize("learner", POLE_LEARNERS)
def test_gym_lanes_equal_single_cartpole_runs(learner):
    seeds = [3, 4, 5]
    lanes = run_gym(learner, seeds, 9)
    assert lanes.tolist() == [cartpole_trials(learner, seed, 9) for seed in seeds]


def test_gym_lane_does_not_depend_on_the_others():
    together = run_gym("ase-ace", [7, 8], 6)
    assert together[1].tolist() == run_gym("ase-ace", [8], 6)[0].tolist()


@pytest.mark.parametrize(
    "learner, seeds, trials, message",
    [
        ("sarsa", [0], 1, "unknown learner 'sarsa'"),
        ("ase", [], 1, "at least 1"),
        ("ase", [0], 0, "at least 1"),
    ],
)
def test_gym_impossible_runs(learner, seeds, trials, message):
    with pytest.raises(pole_experiment.ExperimentError, match=message):
        run_gym(learner, seeds, trials)


DEG_ = np.pi / 180


def test_gym_boxes_of_live_lanes_and_a_past_limit_observation():
    corner = [-1.0, -0.6, -7 * DEG_, -60 * DEG_]  # box 0, a valid box
    past = [3.0, 0.0, 0.0, 0.0]  # past 2.4 m
    boxes = gym_cartpole._boxes(np.array([corner, past]), np.array([True, False]))
    assert boxes.tolist() == [0, 0]
    with pytest.raises(pole_experiment.ExperimentError, match="past the failure limits"):
        gym_cartpole._boxes(np.array([corner, past]), np.array([True, True]))


def test_gym_fixed_lanes_are_their_own_runs():
    together = run_gym("ase-ace", [7, 8], 6, "fixed")
    assert together[1].tolist() == run_gym("ase-ace", [8], 6, "fixed")[0].tolist()
    assert together.tolist() != run_gym("ase-ace", [7, 8], 6).tolist()


def test_gym_trials_end_at_cartpole_s_truncation():
    lengths = run_gym("ase-ace", [1], 40)[0].tolist()
    assert max(lengths) == 500 and all(1 <= n <= 500 for n in lengths)


def test_experiment_on_both_tasks(capsys, tmp_path):
    argv = [
        "pole",
        "--runs",
        "2",
        "--trials",
        "3",
        "--cap",
        "200",
        "--task",
        "both",
        "--learner",
        "ase",
        "--learner",
        "random",
    ]
    assert experiment_command.main(argv + ["--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert list(data["tasks"]) == ["bsa83", "gym"]
    assert data["tasks"]["bsa83"]["cap"] == 200 and data["tasks"]["gym"]["cap"] == 500

    def lengths(task, learner, arithmetic="float"):
        (condition,) = [
            c
            for c in data["tasks"][task]["conditions"]
            if (c["learner"], c["arithmetic"]) == (learner, arithmetic)
        ]
        return condition["lengths"]

    assert lengths("gym", "ase") == [cartpole_trials("ase", seed, 3) for seed in (0, 1)]
    assert lengths("bsa83", "ase") == pole_runs.run_batch("ase", [0, 1], 3, 200).tolist()
    assert experiment_command.main(argv) == 0
    lines = capsys.readouterr().out.splitlines()
    titles = [line for line in lines if line.startswith("pole, ")]
    assert titles == [
        "pole, BSA83's cart-pole: 2 runs x 3 trials, seeds 0-1",
        "pole, Gymnasium's CartPole-v1: 2 runs x 3 trials, seeds 0-1",
    ]


def test_experiment_plot_on_both_tasks(capsys, tmp_path):
    pytest.importorskip("matplotlib")
    argv = [
        "pole",
        "--runs",
        "1",
        "--trials",
        "2",
        "--cap",
        "100",
        "--task",
        "both",
        "--learner",
        "random",
        "--plot",
        str(tmp_path),
    ]
    assert experiment_command.main(argv) == 0
    assert (tmp_path / "pole.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
