"""A check the training tests share: an agent saved by the trainer, loaded by the public loader
and run by the public harness, earns exactly the evaluation return the trainer recorded."""

from __future__ import annotations

import json
from pathlib import Path

import gymnasium as gym
import pytest

from stewart_gym.evaluation import run_episode


def assert_reproduces_its_evaluation(folder: Path, env_id: str, **env_kwargs: object) -> None:
    """Load the agent in ``folder`` on ``env_id`` built with its evaluation keywords (and
    ``env_kwargs``), run one episode at the trainer's evaluation seed and compare its return and
    length with the metadata's ``evaluation``: a network, normalisation, interface or feature
    that differs between training and loading shows here."""
    from agents.callbacks import EVAL_SEED
    from agents.loading import load_agent

    meta = json.loads((folder / "metadata.json").read_text())
    recorded = meta["evaluation"]
    env = gym.make(env_id, **{**meta["eval_env_kwargs"], **env_kwargs})
    try:
        episode = run_episode(env, load_agent(folder, env), seed=EVAL_SEED)
    finally:
        env.close()
    assert len(episode.trajectory.rewards) == recorded["mean_length"]
    assert sum(episode.trajectory.rewards) == pytest.approx(recorded["mean_return"], rel=1e-9, abs=1e-9)
