"""The fast deterministic action of a trained network (agents/inference.py) is SB3's
``predict(..., deterministic=True)`` bit for bit, on every shipped agent it serves."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

from stewart_gym.envs import ENV_IDS

pytest.importorskip("stable_baselines3")

from agents.loading import agent_env_kwargs, load_agent, pretrained_agents  # noqa: E402


def _shipped() -> list[tuple[str, str]]:
    return [(env_id, name) for env_id in ENV_IDS for name in pretrained_agents(env_id)]


@pytest.mark.parametrize(("env_id", "name"), _shipped())
def test_the_fast_action_is_sb3_s_deterministic_predict(env_id: str, name: str) -> None:
    folder = pretrained_agents(env_id)[name]
    env = gym.make(env_id, **agent_env_kwargs(folder))
    agent = load_agent(folder, env)
    if agent._actor is None:  # a network the fast path does not serve runs predict itself
        assert type(agent.model).__name__ != "PPO" or agent.model.policy.use_sde
        env.close()
        return
    obs, _ = env.reset(seed=3)
    agent.reset()
    rng = np.random.default_rng(0)
    for _ in range(40):
        features = agent.features(obs)
        fast = agent._actor(features)
        slow, _ = agent.model.predict(features, deterministic=True)
        assert fast.dtype == slow.dtype and fast.shape == slow.shape
        assert np.array_equal(fast, slow), (fast, slow)
        noisy = agent.interface.action(obs, slow) + rng.normal(0.0, 0.05, env.action_space.shape)
        obs, _, terminated, _, _ = env.step(np.clip(noisy, -1.0, 1.0).astype(np.float32))
        if terminated:
            break
    env.close()


def test_networks_without_a_fast_form_are_left_to_predict(tmp_path) -> None:
    from stable_baselines3 import SAC

    from agents.inference import deterministic_actor

    env = gym.make("stewart_gym/StewartVibration-v0")
    model = SAC("MlpPolicy", env, learning_starts=0, buffer_size=100, seed=0)
    assert deterministic_actor(model) is None
    env.close()
