"""The toy sixth env (``tests/lag_leg_env.py``): built from the parts, driven by fl_lqr through
``supports``. The contract suite runs on it through ``conftest.CONTRACT_ENV_IDS``."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
from lag_leg_env import ENV_ID, LagLeg

import baselines


def test_lag_leg_follows_its_first_order_law() -> None:
    leg = LagLeg(1000.0, 0.01)
    leg.reset()
    leg.set_command(np.full(6, 0.5))
    forces = [leg.step(0.001, np.zeros(6), np.zeros(6))[0] for _ in range(3)]
    assert np.allclose(forces, [50.0, 95.0, 135.5])  # f += dt/τ (500 - f)


def test_fl_lqr_drives_the_toy_env_through_supports() -> None:
    assert baselines.baselines_for(ENV_ID) == ["zero", "joint_pid", "fl_lqr"]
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
