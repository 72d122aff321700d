"""The gym's env, vector env and agent take every encoder and actuator from the one table.

A new entry of asn.core.encoders.ENCODER_FORMS (the ASN's: not critic_only) or
asn.core.actuators.ACTUATOR_FORMS is covered here without a line of this file changing.
"""

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium")

from asn.core.actuators import ACTUATOR_FORMS  # noqa: E402
from asn.core.config import ENCODERS  # noqa: E402
from asn.core.machine import Machine  # noqa: E402
from asn.gym import ENV_ID, ASNAgent  # noqa: E402


@pytest.mark.parametrize("encoder", sorted(ENCODERS))
def test_the_agent_follows_the_machine_with_every_encoder(encoder):
    options = {"joints": 2, "encoder": encoder}
    env = gymnasium.make(ENV_ID, **options)
    observation, _ = env.reset(options={"start": (30, -20)})
    agent = ASNAgent(env.observation_space, env.action_space, rnd=777, encoder=encoder)
    m = Machine(rnd=777, **options)
    m.move_to(30, -20)
    m.init()
    assert agent.network.inputs == m.network.inputs
    for step in range(60):
        observation, reward, *_ = env.step(agent.act(observation))
        agent.learn(reward)
        m.step()
        assert observation.tolist() == list(m.position), f"step {step}"
        assert agent.network.w == m.network.w


def _positions(env, actions):
    env.reset(options={"start": (0, 0, 0)})
    return [env.step(np.array(a))[0].tolist()[:3] for a in actions]


ACTIONS = [(2, 2, 0)] * 4 + [(1, 0, 2)] * 3  # action indices: moves +1 +1 -1, then 0 -1 +1


@pytest.mark.parametrize("actuator", sorted(ACTUATOR_FORMS))
def test_every_actuator_is_offered_or_refused_by_its_entry(actuator):
    if ACTUATOR_FORMS[actuator].by_activation:
        with pytest.raises(ValueError, match="moves by activation"):
            gymnasium.make(ENV_ID, actuator=actuator)
        return
    env = gymnasium.make(ENV_ID, actuator=actuator)
    vector = gymnasium.make_vec(
        ENV_ID, num_envs=2, vectorization_mode="vector_entry_point", actuator=actuator
    )
    vector.reset(options={"start": np.zeros((2, 3), int)})
    vectors = [vector.step(np.array([a, a]))[0][:, :3].tolist() for a in ACTIONS]
    singles = _positions(env, ACTIONS)
    assert [v[0] for v in vectors] == [v[1] for v in vectors] == singles


def test_the_env_moves_by_the_entry_it_is_given():
    """Acceleration carries its velocity where the increment does not."""
    moved = {
        name: _positions(gymnasium.make(ENV_ID, actuator=name), ACTIONS)
        for name in ("increment", "acceleration")
    }
    assert moved["increment"][3] == [4, 4, -4]
    assert moved["acceleration"][3] == [10, 10, -10]
