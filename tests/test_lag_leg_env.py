"""The outside package's env (``tests/outside/mytoy/lag_leg.py``): built from the parts, driven
by fl_lqr through ``supports``. The contract suite runs on it through ``conftest.CONTRACT_ENV_IDS``."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
from mytoy import ENV_ID
from mytoy.lag_leg import LagLeg

import baselines


def test_lag_leg_follows_its_first_order_law() -> None:
    leg = LagLeg(1000.0, 0.01)
    leg.reset()
    leg.set_command(np.full(6, 0.5))
    forces = [leg.step(0.001, np.zeros(6), np.zeros(6))[0] for _ in range(3)]
    assert np.allclose(forces, [50.0, 95.0, 135.5])  # f += dt/τ (500 - f)


def test_fl_lqr_drives_the_toy_env_through_supports() -> None:
    assert baselines.baselines_for(ENV_ID) == ["zero", "joint_pid", "fl_lqr", "smc_observer", "leg_pd"]
    env = gym.make(ENV_ID, reference="circle")
    policy = baselines.make("fl_lqr", env)
    obs, info = env.reset(seed=0)
    errors = []
    for _ in range(300):
        action, _ = policy.predict(obs)
        obs, _, terminated, truncated, info = env.step(action)
        assert not (terminated or truncated), info["termination"]
        errors.append(np.linalg.norm(info["position_error"]))
    env.close()
    # measured: 0.064 mm RMS over 3 s of the 50 mm circle with 5 ms legs (0.054 mm with ideal legs)
    assert float(np.sqrt(np.mean(np.square(errors)))) < 0.5e-3


def test_the_lag_state_block_is_in_the_observation_and_the_features() -> None:
    """The leg's published block ends the observation; the one learning interface reads it by
    its declared scale (no code in agents/ knows this env)."""
    from agents.interface import Interface

    env = gym.make(ENV_ID)
    base = env.unwrapped
    posture = gym.make("stewart_gym/StewartPosture-v0")
    assert base.observation_space.shape[0] == posture.observation_space.shape[0] + 6
    obs, _ = env.reset(seed=0)
    part = base.observation_layout["lagged_leg_forces"]
    forces = base.model.gravity_leg_forces(base.sim.state.position, base.sim.state.rotation)
    np.testing.assert_allclose(obs[part], forces, rtol=1e-6)  # settled at the statics at reset
    interface = Interface(env)
    assert interface.size == Interface(posture).size + 6
    features = interface.observe(obs)
    errors = interface.last_errors.size
    np.testing.assert_allclose(features[-errors - 6 : -errors], forces / 1000.0, rtol=1e-6)
    env.close()
    posture.close()


def test_the_toy_env_trains_with_no_code_in_agents(tmp_path) -> None:
    """A few hundred PPO steps on the new env through the package's trainer: the hyperparameters
    are a YAML entry, the features are the env's declaration."""
    import pytest

    pytest.importorskip("stable_baselines3")
    from agents.loading import load_agent
    from agents.train import train_agent

    config = tmp_path / "ppo.yml"
    config.write_text(
        f"{ENV_ID}:\n  policy: 'MlpPolicy'\n  n_steps: 128\n  batch_size: 64\n  n_epochs: 1\n"
        '  policy_kwargs: "dict(net_arch=[16, 16])"\n  env_wrapper:\n'
        "    - agents.wrappers.LearningWrapper:\n        prior: 'fl_lqr'\n        action_scale: 0.02\n",
        encoding="utf-8",
    )
    result = train_agent(
        ENV_ID,
        "PPO",
        timesteps=256,
        path=tmp_path / "agent",
        prior="fl_lqr",
        hyperparameter_file=str(config),
        eval_every=0,
        checkpoint_every=0,
        eval_episodes=1,
    )
    assert result.timesteps >= 256
    assert result.best_failure_rate == 0.0  # a residual on fl_lqr that started at zero
    env = gym.make(ENV_ID)
    policy = load_agent(tmp_path / "agent", env)
    assert policy.interface.size == 6 + 30 + 6 + 6  # errors, states, the lag block, integrals
    env.close()
