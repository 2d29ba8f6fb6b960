"""SB3 agents train on the envs and run through the same harness as the baselines."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

from stewart_gym.cli import main
from stewart_gym.evaluation import run_episode

pytest.importorskip("stable_baselines3")

from agents.loading import load_agent  # noqa: E402
from agents.train import train_agent  # noqa: E402

ENV_ID = "stewart_gym/StewartPosture-v0"


def test_trained_agent_saves_loads_and_evaluates(tmp_path) -> None:
    path = str(tmp_path / "ppo.zip")
    result = train_agent(
        ENV_ID, "PPO", timesteps=128, seed=0, env_kwargs={"reference": "random"}, path=path,
        progress=False, n_steps=64, batch_size=32, n_epochs=1,
    )  # fmt: skip
    assert result.timesteps == 128
    env = gym.make(ENV_ID)
    agent = load_agent(path, env)
    obs, _ = env.reset(seed=0)
    action, _ = agent.predict(obs, deterministic=True)
    assert action.shape == (6,) and np.all(np.abs(action) <= 1.0)
    episode = run_episode(env, agent, seed=0)
    env.close()
    assert episode.metrics["episode_length"] >= 1
    assert (
        main(["compare", ENV_ID, "--policies", f"sb3:{path}", "--scenarios", "nominal", "--episodes", "1"])
        == 0
    )


def test_training_input_is_validated(tmp_path) -> None:
    with pytest.raises(ValueError, match="algorithm"):
        train_agent(ENV_ID, "DQNX", timesteps=10, path=str(tmp_path / "x.zip"))
    with pytest.raises(ValueError, match="timesteps"):
        train_agent(ENV_ID, "SAC", timesteps=0, path=str(tmp_path / "x.zip"))
    env = gym.make(ENV_ID)
    with pytest.raises(ValueError, match="no saved agent"):
        load_agent(str(tmp_path / "missing.zip"), env)
    env.close()
