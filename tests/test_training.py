"""The trainer: several training envs in worker processes repeat exactly, an interrupted training
resumes from its checkpoint with its evaluation history whole, the learning interface travels as
one value, and the command line refuses what it cannot do."""

from __future__ import annotations

import csv
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

from stewart_gym.cli import main

pytest.importorskip("stable_baselines3")

from agents.hyperparameters import load_hyperparameters  # noqa: E402
from agents.loading import load_agent, pretrained_agents, read_metadata  # noqa: E402
from agents.train import train_agent  # noqa: E402
from agents.training_config import InterfaceSettings, TrainingConfig  # noqa: E402
from agents.training_plan import resolve  # noqa: E402
from stewart_gym.envs import ENV_IDS  # noqa: E402
from stewart_gym.scenarios import SCENARIOS  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
POSTURE = "stewart_gym/StewartPosture-v0"
PPO_SHORT = {"n_steps": 64, "batch_size": 32, "n_epochs": 1}
#: a SAC that learns from the first steps and fast enough to be interrupted mid-run
SAC_YAML = """StewartPosture-v0:
  policy: 'MlpPolicy'
  n_timesteps: 1500
  policy_kwargs: "dict(net_arch=[16, 16])"
  buffer_size: 5000
  batch_size: 32
  learning_starts: 100
  train_freq: 4
  gradient_steps: 1
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'hold'
        action_scale: 1.0
        task_space: true
"""


def _csv(path: Path) -> np.ndarray:
    return np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)


def _parameters(folder: str) -> list[np.ndarray]:
    from stable_baselines3 import PPO

    model = PPO.load(Path(folder) / "final" / "model.zip", device="cpu")
    return [p.detach().numpy().copy() for p in model.policy.parameters()]


@pytest.mark.slow  # two trainings in worker processes
def test_two_runs_with_the_same_n_envs_repeat_exactly(tmp_path) -> None:
    runs = [
        train_agent(
            POSTURE,
            "PPO",
            256,
            seed=3,
            path=tmp_path / name,
            n_envs=2,
            eval_every=128,
            eval_episodes=1,
            checkpoint_every=0,
            progress_s=1e9,
            **PPO_SHORT,
        )  # fmt: skip
        for name in ("a", "b")
    ]
    assert read_metadata(Path(runs[0].path))["n_envs"] == 2
    for a, b in zip(_parameters(runs[0].path), _parameters(runs[1].path), strict=True):
        np.testing.assert_array_equal(a, b)
    curves = [_csv(Path(r.path) / "evaluations.csv") for r in runs]
    np.testing.assert_array_equal(curves[0][:, [0, 2, 3, 4]], curves[1][:, [0, 2, 3, 4]])  # not the times


def test_two_seeds_of_a_recipe_train_on_different_task_streams() -> None:
    from agents.callbacks import EVAL_SEED
    from agents.seed_selection import SELECTION_SEED
    from agents.training_config import ENV_SEED_STRIDE, MAX_TRAINING_SEED, env_seed
    from agents.training_plan import make_vec_env
    from stewart_gym.validation import ConfigurationError

    def first_tasks(seed: int) -> list[tuple[float, ...]]:
        config = TrainingConfig(POSTURE, "PPO", 10, seed=seed, scenarios=SCENARIOS, protocol="benchmark")
        venv = make_vec_env(resolve(config))
        venv.seed(env_seed(seed))
        venv.reset()
        # the drawn reference's pose at two instants names the task
        samples = [[e.unwrapped.task.reference.evaluate(t) for t in (1.3, 2.7)] for e in venv.envs]
        venv.close()
        return [tuple(np.concatenate([np.r_[p.position, p.rpy] for p in pair])) for pair in samples]

    seed_0, seed_1 = first_tasks(0), first_tasks(1)
    assert len(set(seed_0)) == len(seed_0) == 4
    # with env i seeded seed + i, seed 1's env i was seed 0's env i + 1
    assert not set(seed_0) & set(seed_1)
    # the last seed's envs stay below the seed selection's and the evaluation's streams
    assert env_seed(MAX_TRAINING_SEED) + ENV_SEED_STRIDE <= min(SELECTION_SEED, EVAL_SEED)
    with pytest.raises(ConfigurationError, match="seed must be an integer from 0 to"):
        resolve(TrainingConfig(POSTURE, "PPO", 10, seed=MAX_TRAINING_SEED + 1))


def test_a_resumed_run_draws_new_tasks_of_its_own_seed() -> None:
    """After each resume a run's envs take the next streams of their seed's own block: not the
    streams the run already drew from, not another seed's (a resume had reseeded ``seed + steps
    done``, another seed's block after a thousand steps)."""
    from agents.training_config import ENV_SEED_STRIDE, env_seed, resumed_env_seed
    from stewart_gym.validation import ConfigurationError

    n = 8
    streams = [set(range(env_seed(3), env_seed(3) + n))]
    for resumes in (1, 2, 3):
        start = resumed_env_seed(3, resumes, n)
        streams.append(set(range(start, start + n)))
    assert all(not a & b for k, a in enumerate(streams) for b in streams[k + 1 :])
    assert all(env_seed(3) <= s < env_seed(4) for block in streams for s in block)
    last = ENV_SEED_STRIDE // n - 1
    assert resumed_env_seed(3, last, n) + n <= env_seed(4)
    with pytest.raises(ConfigurationError, match="task streams are used up"):
        resumed_env_seed(3, last + 1, n)


@pytest.mark.slow  # trains on several subprocess envs (16 s)
def test_n_envs_counts_envs_per_scenario(tmp_path) -> None:
    plan = resolve(TrainingConfig(POSTURE, "PPO", 10, scenarios=("nominal", "noise"), n_envs=3))
    assert plan.n_envs == 3 and plan.total_envs == 6
    # two envs of each of two scenarios collect one rollout of 4 x 64 steps
    result = train_agent(
        POSTURE, "PPO", 10, path=tmp_path, scenarios=("nominal", "noise"), n_envs=2, eval_every=0,
        eval_episodes=1, checkpoint_every=0, progress_s=1e9, **PPO_SHORT,
    )  # fmt: skip
    assert result.timesteps == 4 * 64


def test_the_hyperparameter_file_sets_n_envs(tmp_path) -> None:
    source = tmp_path / "ppo.yml"
    source.write_text("StewartPosture-v0:\n  policy: 'MlpPolicy'\n  n_envs: 2\n")
    assert resolve(TrainingConfig(POSTURE, "PPO", 10, hyperparameter_file=str(source))).n_envs == 2
    config = TrainingConfig(POSTURE, "PPO", 10, hyperparameter_file=str(source), n_envs=1)
    assert resolve(config).n_envs == 1  # the request wins
    source.write_text("StewartPosture-v0:\n  policy: 'MlpPolicy'\n  n_envs: 0\n")
    with pytest.raises(ValueError, match="n_envs"):
        load_hyperparameters(POSTURE, "PPO", path=source)
    # an rl-zoo-style string that is no Python literal names its key instead of a parser traceback
    source.write_text("StewartPosture-v0:\n  policy: 'MlpPolicy'\n  env_kwargs: \"dict(action='x')\"\n")
    with pytest.raises(ValueError, match="env_kwargs is not a Python literal"):
        load_hyperparameters(POSTURE, "PPO", path=source)


def _wait_for(path: Path, process: subprocess.Popen, timeout: float = 120.0) -> None:
    deadline = time.monotonic() + timeout
    while not path.is_file():
        if process.poll() is not None:
            raise AssertionError(f"training ended before {path.name} appeared: {process.stderr.read()}")
        if time.monotonic() > deadline:
            process.kill()
            raise AssertionError(f"no {path} after {timeout} s")
        time.sleep(0.05)


@pytest.mark.slow  # a 1500-step SAC training in a child process, interrupted and resumed
def test_an_interrupted_training_resumes_with_its_history_whole(tmp_path) -> None:
    from stable_baselines3 import SAC

    (tmp_path / "sac.yml").write_text(SAC_YAML)
    out = tmp_path / "run"
    command = [
        sys.executable, "-m", "stewart_gym.cli", "train", "StewartPosture-v0", "--out", str(out),
        "--hyperparams", str(tmp_path / "sac.yml"), "--eval-every", "200", "--checkpoint-every", "200",
    ]  # fmt: skip
    env = {**os.environ, "PYTHONHASHSEED": "0", "OMP_NUM_THREADS": "1"}
    process = subprocess.Popen(
        command, cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
    )
    _wait_for(out / "checkpoint" / "trainer_state.json", process)
    process.send_signal(signal.SIGINT)
    stdout, stderr = process.communicate(timeout=120)
    assert process.returncode == 130, stderr
    assert "--resume" in stdout
    state = json.loads((out / "checkpoint" / "trainer_state.json").read_text())
    stopped = state["timesteps_done"]
    assert 200 <= stopped < 1500
    before = _csv(out / "evaluations.csv")
    assert before[-1, 0] <= stopped
    assert main(["train", "StewartPosture-v0", "--resume", str(out)]) == 0
    assert json.loads((out / "checkpoint" / "trainer_state.json").read_text())["resumes"] == 1
    after = _csv(out / "evaluations.csv")
    np.testing.assert_array_equal(after[: len(before)], before)  # the rows before the interrupt
    assert len(after) > len(before) and np.all(np.diff(after[:, 0]) > 0)
    assert after[-1, 0] >= 1300  # evaluated every 200 steps up to the end
    # its step count, SAC collecting train_freq (4) steps at a time
    assert 1500 <= read_metadata(out / "final")["timesteps_done"] < 1504
    # the replay buffer was carried over: the checkpoint written at the end of the run holds the
    # steps of both sessions but the one the interrupt stopped in (SB3 stores a transition after
    # the callbacks of its step)
    model = SAC.load(out / "checkpoint" / "model.zip", device="cpu")
    model.load_replay_buffer(out / "checkpoint" / "replay_buffer.pkl")
    steps = read_metadata(out / "checkpoint")["timesteps_done"]
    assert model.replay_buffer.size() == steps - 1 > steps - stopped


def test_resume_refuses_what_it_cannot_continue(tmp_path, capsys) -> None:
    assert main(["train", "StewartPosture-v0", "--resume", str(tmp_path)]) == 2
    assert "--resume" in capsys.readouterr().err
    train_agent(
        POSTURE, "PPO", 64, path=tmp_path, eval_every=0, eval_episodes=1, checkpoint_every=64,
        progress_s=1e9, **PPO_SHORT,
    )  # fmt: skip
    assert main(["train", "StewartPosture-v0", "--resume", str(tmp_path), "--algo", "TD3"]) == 2
    assert "--algo" in capsys.readouterr().err
    assert main(["train", "StewartServo-v0", "--resume", str(tmp_path)]) == 2
    assert main(["train", "StewartPosture-v0", "--resume", str(tmp_path)]) == 2  # it is at its step count
    assert "steps" in capsys.readouterr().err
    assert main(["train", "StewartPosture-v0", "--n-envs", "0"]) == 2


def test_interface_settings_are_the_shipped_metadata_entries() -> None:
    entries = [
        read_metadata(p)["interface"] for env_id in ENV_IDS for p in pretrained_agents(env_id).values()
    ]
    assert entries
    for entry in entries:
        assert InterfaceSettings.from_dict(entry).as_dict() == entry


def test_a_saved_config_is_the_config() -> None:
    config = TrainingConfig(
        POSTURE, "TD3", 123, seed=4, scenarios=("nominal", "noise"), n_envs=2, prior="fl_lqr"
    )
    assert TrainingConfig.from_json(json.loads(json.dumps(config.to_json()))) == config


def test_the_agent_loads_from_every_folder_the_trainer_writes(tmp_path) -> None:
    train_agent(
        POSTURE, "PPO", 128, path=tmp_path, eval_every=64, eval_episodes=1, checkpoint_every=64,
        progress_s=1e9, **PPO_SHORT,
    )  # fmt: skip
    env = gym.make(POSTURE)
    obs, _ = env.reset(seed=0)
    observations = [obs]
    for _ in range(19):
        obs, *_ = env.step(env.action_space.sample())
        observations.append(obs)
    actions = {}
    for folder in (tmp_path, tmp_path / "final", tmp_path / "checkpoint"):
        policy = load_agent(folder, env)
        actions[folder.name] = np.array([policy.predict(o)[0] for o in observations])
        assert actions[folder.name].shape == (20, *env.action_space.shape)
    env.close()
    # the checkpoint is the last step's agent, which final/ is too
    np.testing.assert_array_equal(actions["final"], actions["checkpoint"])
    assert read_metadata(tmp_path / "final")["timesteps_done"] == 128
    assert read_metadata(tmp_path / "checkpoint")["timesteps_done"] == 128
    # the folder itself holds the best evaluation of evaluations.csv
    with open(tmp_path / "evaluations.csv", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    best = max(rows, key=lambda row: float(row["mean_return"]))  # the first of equals
    assert len(rows) >= 3 and read_metadata(tmp_path)["best_at_steps"] == int(best["timesteps"])
