"""A saved agent drives only the env it fits: its env id, its spaces (not merely their sizes)
and, with one warning, the env keywords it was trained with. No training here: the agents are
untrained SB3 models, saved as they are built."""

from __future__ import annotations

import itertools
import json
import subprocess
import sys
import warnings
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import pytest

from stewart_gym.envs import ENV_IDS
from stewart_gym.validation import ConfigurationError

pytest.importorskip("stable_baselines3")

from stable_baselines3 import PPO  # noqa: E402

from agents.compatibility import AgentKeywordWarning  # noqa: E402
from agents.loading import load_agent, pretrained_agents  # noqa: E402
from agents.wrappers import LearningWrapper  # noqa: E402

POSTURE = "stewart_gym/StewartPosture-v0"
PUMA = "stewart_gym/Puma560Tracking-v0"
INTERFACE = {"prior": "hold", "action_scale": 0.1, "leak_time": 2.0, "task_space": False}


def _bare_zip(folder: Path, env_id: str, **kwargs: Any) -> Path:
    """An untrained SB3 model that acts on ``env_id``'s raw observation, saved as a bare zip."""
    env = gym.make(env_id, **kwargs)
    path = folder / f"{env_id.split('/')[1]}.zip"
    PPO("MlpPolicy", env, n_steps=64, batch_size=32, device="cpu", seed=0).save(path)
    env.close()
    return path


def _agent_folder(folder: Path, env_id: str, env_kwargs: dict[str, Any] | None = None, **meta: Any) -> Path:
    """An untrained agent folder (network on the learning interface, metadata, no normaliser)."""
    folder.mkdir(parents=True, exist_ok=True)
    env = LearningWrapper(gym.make(env_id, **(env_kwargs or {})), **INTERFACE)
    PPO("MlpPolicy", env, n_steps=64, batch_size=32, device="cpu", seed=0).save(folder / "model.zip")
    env.close()
    metadata = {
        "env_id": env_id, "algorithm": "PPO", "interface": INTERFACE, "eval_env_kwargs": env_kwargs or {},
        **meta,
    }  # fmt: skip
    (folder / "metadata.json").write_text(json.dumps(metadata))
    return folder


@pytest.fixture(scope="module")
def zips(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    folder = tmp_path_factory.mktemp("zips")
    return {env_id: _bare_zip(folder, env_id) for env_id in ENV_IDS}


@pytest.mark.parametrize(("trained", "driven"), list(itertools.permutations(ENV_IDS, 2)))
def test_a_bare_zip_refuses_every_other_env(zips: dict[str, Path], trained: str, driven: str) -> None:
    env = gym.make(driven)
    with pytest.raises(ConfigurationError, match="observation space"):
        load_agent(zips[trained], env)
    env.close()


@pytest.mark.parametrize("env_id", ENV_IDS)
def test_a_bare_zip_drives_its_own_env(zips: dict[str, Path], env_id: str) -> None:
    env = gym.make(env_id)
    obs, _ = env.reset(seed=0)
    action, _ = load_agent(zips[env_id], env).predict(obs, deterministic=True)
    assert action.shape == env.action_space.shape
    env.close()


def test_same_size_observations_of_two_envs_are_told_apart(tmp_path: Path) -> None:
    """StewartPosture-v0 with leg-length observations and the PUMA with joint positions both
    observe 30 numbers; the loader compares the spaces' bounds too, not only their sizes."""
    path = _bare_zip(tmp_path, POSTURE, observation="leg_lengths")
    puma = gym.make(PUMA, observation="positions")
    assert puma.observation_space.shape == (30,)
    with pytest.raises(ConfigurationError, match=r"observation space Box\(30,\)"):
        load_agent(path, puma)
    puma.close()
    posture = gym.make(POSTURE)  # the same env with its other (36-number) observation
    with pytest.raises(ConfigurationError, match="observation space"):
        load_agent(path, posture)
    posture.close()


def test_the_network_of_an_agent_folder_is_not_loaded_without_it(tmp_path: Path) -> None:
    folder = _agent_folder(tmp_path / "agent", POSTURE)
    env = gym.make(POSTURE)
    with pytest.raises(ConfigurationError, match="load the folder"):
        load_agent(folder / "model.zip", env)
    assert load_agent(folder, env).name == "agent"
    env.close()


def _shipped() -> list[tuple[str, Path]]:
    return [(env_id, folder) for env_id in ENV_IDS for folder in pretrained_agents(env_id).values()]


@pytest.mark.parametrize(("trained", "folder"), _shipped(), ids=lambda v: str(v).split("/")[-1])
def test_a_shipped_agent_refuses_every_other_env(trained: str, folder: Path) -> None:
    for driven in set(ENV_IDS) - {trained}:
        env = gym.make(driven)
        with pytest.raises(ConfigurationError, match=f"trained on {trained.split('/')[1]}"):
            load_agent(folder, env)
        env.close()


def test_a_network_whose_spaces_do_not_fit_its_interface_is_refused(tmp_path: Path) -> None:
    """Say an agent saved when features were clipped to ±5, or corrections spanned ±2."""
    folder = _agent_folder(tmp_path / "agent", POSTURE)
    for kind, bound, match in (
        ("observation_space", 5.0, r"observation space Box\(\d+,\) float32 \[-5, 5\]; this env gives"),
        ("action_space", 2.0, r"action space Box\(6,\) float32 \[-2, 2\]; this env gives .*\[-1, 1\]"),
    ):
        model = PPO.load(folder / "model.zip", device="cpu")
        space = getattr(model, kind)
        setattr(model, kind, gym.spaces.Box(-bound, bound, space.shape, np.float32))
        model.save(folder / "model.zip")
        env = gym.make(POSTURE)
        with pytest.raises(ConfigurationError, match=match):
            load_agent(folder, env)
        env.close()
        setattr(model, kind, space)
        model.save(folder / "model.zip")


def test_metadata_without_an_env_id_or_a_folder_without_metadata_is_refused(tmp_path: Path) -> None:
    folder = _agent_folder(tmp_path / "agent", POSTURE)
    meta = json.loads((folder / "metadata.json").read_text())
    del meta["env_id"]
    (folder / "metadata.json").write_text(json.dumps(meta))
    env = gym.make(POSTURE)
    with pytest.raises(ConfigurationError, match="names no env_id"):
        load_agent(folder, env)
    (folder / "metadata.json").unlink()
    with pytest.raises(ConfigurationError, match="no metadata.json"):
        load_agent(folder, env)
    env.close()


def test_other_env_keywords_give_one_warning_naming_them(tmp_path: Path) -> None:
    folder = _agent_folder(tmp_path / "agent", POSTURE, {"stroke": (0.8, 1.3), "reference": "circle"})
    same = gym.make(POSTURE, reference="circle", scenario="noise")  # scenario: a condition, not a keyword
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        load_agent(folder, same)  # the tuple saved as a JSON list still matches
    same.close()
    for kwargs, named in (
        ({"reference": "circle", "platform_mass": 200.0}, ["platform_mass=200.0 (trained with 150.0)"]),
        ({"reference": "step"}, ["reference='step' (trained with 'circle')"]),
        (
            {"reference": "circle", "stroke": (0.7, 1.3), "solver_iterations": 20},
            ["stroke", "solver_iterations"],
        ),
    ):
        env = gym.make(POSTURE, **kwargs)
        with pytest.warns(AgentKeywordWarning) as caught:
            load_agent(folder, env)
        env.close()
        assert len(caught) == 1
        message = str(caught[0].message)
        assert "\n" not in message and all(part in message for part in named), message


def test_the_cli_prints_the_keyword_warning_on_one_line(tmp_path: Path) -> None:
    folder = _agent_folder(tmp_path / "agent", POSTURE)
    args = ["run", "StewartPosture-v0", "--policy", f"sb3:{folder}", "--env-kwarg", "platform_mass=200.0"]
    done = subprocess.run(
        [sys.executable, "-m", "stewart_gym.cli", *args, "--env-kwarg", "max_episode_steps=5"],
        capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    warned = [line for line in done.stderr.splitlines() if "warning" in line]
    expected = "agent 'agent' drives an env built with platform_mass=200.0 (trained with 150.0)"
    assert warned == [f"stewart-gym: warning: {expected}"], done.stderr
    assert "episode_length" in done.stdout


def test_the_cli_refuses_a_shipped_agent_on_another_env_in_one_line() -> None:
    folder = pretrained_agents(POSTURE)["bc_ppo"]
    done = subprocess.run(
        [sys.executable, "-m", "stewart_gym.cli", "run", "StewartServo-v0", "--policy", f"sb3:{folder}"],
        capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert done.returncode == 2
    assert done.stderr.strip().splitlines() == [
        f"stewart-gym: error: agent {str(folder)!r} was trained on StewartPosture-v0, not StewartServo-v0"
    ]


@pytest.mark.slow  # a CLI sweep on worker processes (19 s); the one-line warning of compare runs by default
def test_a_sweep_warns_once_per_agent_in_the_cli_form_also_from_workers(tmp_path: Path) -> None:
    """The issue-18 report: a robustness sweep over an agent printed one raw warning per worker
    cell; now the main process names every swept value once, and the workers stay quiet."""
    folder = _agent_folder(tmp_path / "agent", POSTURE)
    args = [
        "robustness", "StewartPosture-v0", "--policies", f"joint_pid,sb3:{folder}", "--param", "mass_scale",
        "--values", "1,1.5,2,3", "--episodes", "1", "--workers", "2", "--env-kwarg", "max_episode_steps=5",
    ]  # fmt: skip
    done = subprocess.run(
        [sys.executable, "-m", "stewart_gym.cli", *args], capture_output=True, text=True, timeout=300
    )
    assert done.returncode == 0, done.stderr
    warned = [line for line in done.stderr.splitlines() if "warning" in line.lower()]
    expected = f"agent 'sb3:{folder}' drives an env built with mass_scale=1.5/2.0/3.0 (trained with 1.0)"
    assert warned == [f"stewart-gym: warning: {expected}"], done.stderr


def test_a_maneuver_is_a_condition_for_a_cueing_agent_trained_on_all_of_them() -> None:
    """The cueing env's randomized training drives every maneuver: evaluating such an agent on
    another maneuver than the env's default warns of nothing; one trained on the default only is
    warned."""
    from agents.compatibility import keyword_differences_of

    cueing = "stewart_gym/StewartMotionCueing-v0"
    randomized = {"eval_env_kwargs": {}, "training_tasks": "randomized"}
    assert keyword_differences_of(randomized, cueing, {"maneuver": "slalom"}) == {}
    assert keyword_differences_of(randomized, cueing, {"head_height": 1.0}) == {"head_height": (0.8, 1.0)}
    default = {"eval_env_kwargs": {}, "training_tasks": "default"}
    assert keyword_differences_of(default, cueing, {"maneuver": "slalom"}) == {
        "maneuver": ("braking_step", "slalom")
    }
