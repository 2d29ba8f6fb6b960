"""sb3-contrib's TQC, CrossQ and RecurrentPPO through the trainer: each learns briefly, saves an
agent that loads and runs, starts a residual exactly at its baseline, and a recurrent agent's
LSTM state is carried step to step by the trainer's evaluation and by the harness alike."""

from __future__ import annotations

import json
import sys

import gymnasium as gym
import numpy as np
import pytest

import baselines
from stewart_gym.cli import main
from stewart_gym.envs import ENV_IDS
from stewart_gym.evaluation import run_episode

pytest.importorskip("stable_baselines3")

from agent_checks import assert_reproduces_its_evaluation  # noqa: E402

from agents.hyperparameters import load_hyperparameters  # noqa: E402
from agents.loading import load_agent  # noqa: E402
from agents.train import train_agent  # noqa: E402

POSTURE = "stewart_gym/StewartPosture-v0"
CONTRIB = ("TQC", "CrossQ", "RecurrentPPO")
#: a learn this short checks that the pieces fit: a few gradient steps, evaluations on the way
SHORT = {
    "TQC": {"learning_starts": 50, "batch_size": 32, "buffer_size": 1000},
    "CrossQ": {"learning_starts": 50, "batch_size": 32, "buffer_size": 1000},
    "RecurrentPPO": {"n_steps": 64, "batch_size": 32, "n_epochs": 1},
}
#: the pure and residual files each new algorithm's entries share their interface with
TWIN = {"TQC": "SAC", "CrossQ": "SAC", "RecurrentPPO": "PPO"}


def _train(tmp_path, algorithm: str, timesteps: int = 200, **kwargs):
    pytest.importorskip("sb3_contrib")
    options = {"eval_every": 100, "eval_episodes": 1, "checkpoint_every": 0, "progress_s": 1e9}
    return train_agent(
        POSTURE, algorithm, timesteps, path=tmp_path, **{**options, **SHORT[algorithm], **kwargs}
    )


@pytest.mark.parametrize("algorithm", CONTRIB)
def test_short_learn_saves_an_agent_that_loads_and_runs(tmp_path, algorithm: str) -> None:
    result = _train(tmp_path, algorithm)
    assert result.timesteps >= 200
    meta = json.loads((tmp_path / "metadata.json").read_text())
    assert meta["algorithm"] == algorithm
    assert meta["hyperparameter_file"] == f"agents/hyperparams/{algorithm.lower()}.yml"  # no machine path
    # the saved agent (the best evaluation) earns what the trainer recorded, through the harness
    assert_reproduces_its_evaluation(tmp_path, POSTURE)
    env = gym.make(POSTURE)
    final = run_episode(env, load_agent(tmp_path / "final", env), seed=0)
    env.close()
    assert final.metrics["episode_length"] >= 1


@pytest.mark.parametrize("algorithm", CONTRIB)
def test_residual_with_zero_correction_reproduces_its_baseline(tmp_path, algorithm: str) -> None:
    # the one evaluation, at the first step, saves the untrained network (the residual_ files)
    _train(tmp_path, algorithm, 64, prior="fl_lqr", eval_every=10**9)
    env = gym.make(POSTURE)
    agent = load_agent(tmp_path, env)
    with_agent = run_episode(env, agent, seed=2)
    with_baseline = run_episode(env, baselines.make("fl_lqr", env), seed=2)
    env.close()
    np.testing.assert_array_equal(with_agent.trajectory.actions, with_baseline.trajectory.actions)
    assert with_agent.metrics == with_baseline.metrics


def test_a_recurrent_agent_carries_its_state(tmp_path) -> None:
    from agents.callbacks import EVAL_SEED, evaluate_features
    from agents.training_config import InterfaceSettings
    from agents.wrappers import LearningWrapper

    _train(tmp_path, "RecurrentPPO", 128)
    env = gym.make(POSTURE)
    agent = load_agent(tmp_path / "final", env)
    harness = run_episode(env, agent, seed=EVAL_SEED)  # passes state=None: the agent keeps it
    forgetful = load_agent(tmp_path / "final", env)  # the same network, its state dropped each step
    obs, _ = env.reset(seed=EVAL_SEED)
    agent.reset()
    forgetful.reset()
    state, contract, stateless = None, [], []
    for k in range(len(harness.trajectory.actions)):
        # SB3's contract: the caller passes the state back
        action, state = agent.predict(obs, state=state, episode_start=np.array([k == 0]))
        correction, _ = forgetful.model.predict(
            forgetful.features(obs), state=None, episode_start=np.array([True])
        )
        contract.append(action)
        stateless.append(forgetful.interface.action(obs, correction))
        obs, *_ = env.step(action)
    np.testing.assert_array_equal(contract, harness.trajectory.actions)
    assert not np.array_equal(stateless, contract)  # the LSTM state changes the actions
    # the trainer's evaluation carries the state too: it scores the harness's episode
    settings = InterfaceSettings.from_dict(
        json.loads((tmp_path / "final" / "metadata.json").read_text())["interface"]
    )
    wrapped = LearningWrapper.from_settings(gym.make(POSTURE), settings, randomize_task=False)
    mean_return, _, length = evaluate_features(agent.model, [wrapped], agent.normalizer, 1, EVAL_SEED)
    assert length == len(harness.trajectory.actions)
    assert mean_return == pytest.approx(sum(harness.trajectory.rewards), rel=1e-12, abs=0.0)
    wrapped.close()
    env.close()


def test_a_missing_sb3_contrib_names_the_option(monkeypatch, capsys) -> None:
    monkeypatch.setitem(sys.modules, "sb3_contrib", None)  # import sb3_contrib raises ImportError
    assert main(["train", "StewartPosture-v0", "--algo", "tqc"]) == 2
    message = capsys.readouterr().err
    assert "--algo TQC" in message and "stewart-gym[rl]" in message


@pytest.mark.parametrize("algorithm", CONTRIB)
def test_hyperparameter_files_cover_every_env(algorithm: str) -> None:
    pytest.importorskip("sb3_contrib")
    from stable_baselines3.common.vec_env import DummyVecEnv

    from agents.algorithms import algorithm_class
    from agents.train import _model_parameters
    from agents.training_config import TrainingConfig
    from agents.training_plan import make_training_env, resolve

    for env_id in ENV_IDS:
        for prior in (None, "residual"):
            twin = load_hyperparameters(env_id, TWIN[algorithm], residual=prior is not None)
            new = load_hyperparameters(env_id, algorithm, residual=prior is not None)
            for key in ("prior", "action_scale", "leak_time", "task_space", "randomize_task", "n_timesteps"):
                assert getattr(new, key) == getattr(twin, key), (env_id, key)
            # the entry's keywords build the model
            plan = resolve(TrainingConfig(env_id, algorithm, 10, prior=None if prior is None else new.prior))
            venv = DummyVecEnv(
                [
                    lambda e=env_id, p=plan: make_training_env(
                        e, p.env_kwargs, "nominal", p.interface, False, {}
                    )
                ]
            )
            params = _model_parameters(plan, venv.action_space.shape[0])
            algorithm_class(algorithm)(plan.policy, venv, device="cpu", **params)
            venv.close()
