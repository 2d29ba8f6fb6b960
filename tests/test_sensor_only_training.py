"""Every sensor-only observation mode is trainable: ``stewart-gym train`` runs on it, and the
saved agent drives the env of that mode through the mode's own learning declaration."""

from __future__ import annotations

import json
from pathlib import Path

import gymnasium as gym
import pytest
from agent_checks import assert_reproduces_its_evaluation

from stewart_gym.cli import main
from stewart_gym.envs import ENV_IDS
from stewart_gym.envs.card import env_card

REPO = Path(__file__).resolve().parents[1]

#: how each sensor-only mode's learning declaration obtains the velocities it does not measure
#: as a pose twist
VELOCITIES = {
    ("StewartPosture-v0", "leg_lengths"): "measured leg rates",
    ("StewartServo-v0", "servo_angles"): "measured servo rates",
    ("Puma560Tracking-v0", "positions"): "two-frame history of the encoders (finite differences)",
    ("StewartPneumatic-v0", "leg_lengths"): "measured leg rates",
    ("StewartHydraulic-v0", "leg_lengths"): "measured leg rates",
    ("StewartElectric-v0", "leg_lengths"): "measured leg rates",
    ("StewartVibration-v0", "forces_deformations"): "measured payload rates",
}
#: a known discrepancy, left open: an isolator agent trained by ``stewart-gym train`` scores
#: another return in the trainer's final evaluation (40.73 on 20 steps) than the same saved
#: network, normaliser and interface through the harness (41.88), in either observation mode;
#: the harness agrees with a fresh LearningWrapper, and an agent trained by ``train_agent``
#: directly agrees with its record. Strict: the test flags the day it is mended.
KNOWN_DISCREPANCY = pytest.mark.xfail(
    strict=True, reason="isolator: trainer's final evaluation differs from the harness (see the comment)"
)
#: every observation mode but each env's default, from the modes the envs declare
MODES = [
    pytest.param(
        env_id.split("/")[-1],
        mode,
        marks=[KNOWN_DISCREPANCY] if env_id.endswith("StewartVibration-v0") else [],
    )
    for env_id in ENV_IDS
    for mode in env_card(env_id).mode_keywords["observation"][1:]
]


def test_every_declared_sensor_mode_has_its_expected_velocities() -> None:
    assert sorted(tuple(p.values) for p in MODES) == sorted(VELOCITIES)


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
@pytest.mark.parametrize(("env_name", "mode"), MODES)
def test_train_runs_on_a_sensor_only_mode(tmp_path: Path, env_name: str, mode: str) -> None:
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
    assert policy.interface.declaration.velocities == VELOCITIES[(env_name, mode)]
    env.close()
    assert_reproduces_its_evaluation(out, f"stewart_gym/{env_name}", max_episode_steps=20)
