"""Every sensor-only observation mode is trainable: ``stewart-gym train`` runs on it, and the
saved agent drives the env of that mode through the mode's own learning declaration."""

from __future__ import annotations

import json
from pathlib import Path

import gymnasium as gym
import pytest

from stewart_gym.cli import main

REPO = Path(__file__).resolve().parents[1]

MODES = [
    ("StewartPosture-v0", "leg_lengths", "measured leg rates"),
    ("StewartServo-v0", "servo_angles", "measured servo rates"),
    ("Puma560Tracking-v0", "positions", "two-frame history of the encoders (finite differences)"),
    ("StewartPneumatic-v0", "leg_lengths", "measured leg rates"),
    ("StewartHydraulic-v0", "leg_lengths", "measured leg rates"),
]


def _tiny_ppo(env_name: str, folder: Path) -> Path:
    source = (REPO / "agents/hyperparams/ppo.yml").read_text()
    entry = source.split(f"stewart_gym/{env_name}:", 1)[1].split("\n\n", 1)[0]
    lines = [
        line
        for line in entry.splitlines()
        if not line.strip().startswith(("n_steps", "batch_size", "n_epochs", "n_timesteps"))
    ]
    lines.insert(1, "  n_steps: 32\n  batch_size: 32\n  n_epochs: 1")
    path = folder / "tiny.yml"
    path.write_text(f"stewart_gym/{env_name}:" + "\n".join(lines) + "\n")
    return path


@pytest.mark.filterwarnings("ignore:agent 'agent' drives an env built with max_episode_steps")
@pytest.mark.parametrize(("env_name", "mode", "velocities"), MODES)
def test_train_runs_on_a_sensor_only_mode(tmp_path: Path, env_name: str, mode: str, velocities: str) -> None:
    pytest.importorskip("stable_baselines3")
    from agents.loading import load_agent

    out = tmp_path / "agent"
    code = main(
        [
            "train", env_name, "--algo", "PPO", "--timesteps", "32", "--out", str(out),
            "--hyperparams", str(_tiny_ppo(env_name, tmp_path)), "--eval-every", "0",
            "--checkpoint-every", "0", "--env-kwarg", f"observation={mode}",
            "--env-kwarg", "max_episode_steps=20",
        ]
    )  # fmt: skip
    assert code == 0
    meta = json.loads((out / "metadata.json").read_text())
    assert meta["eval_env_kwargs"]["observation"] == mode
    env = gym.make(f"stewart_gym/{env_name}", observation=mode, max_episode_steps=20)
    policy = load_agent(out, env)
    assert policy.interface.declaration.velocities == velocities
    obs, _ = env.reset(seed=0)
    policy.reset()
    action, _ = policy.predict(obs)
    assert env.action_space.contains(action)
    env.close()
