"""StewartPosture-v0's own tests (and those of envs built on it, like the toy lag-leg env): its
nominal model against an uncertain truth, and its two observation modes."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import LAG_LEG_ENV_ID

from stewart_gym.testing.contract import SEED, MakeEnv, _actions, _rollout, _stewart_model

POSTURE_ENVS = ["stewart_gym/StewartPosture-v0", LAG_LEG_ENV_ID]


@pytest.mark.parametrize("env_id", POSTURE_ENVS)
def test_model_stays_nominal_while_uncertain_truth_differs(env_id: str, make_env: MakeEnv) -> None:
    nominal, uncertain = make_env(env_id), make_env(env_id, scenario="uncertainty")
    model = _stewart_model(nominal)
    uncertain_model = uncertain.unwrapped.model
    assert uncertain_model.platform_mass == model.platform_mass == 150.0
    assert np.array_equal(uncertain_model.platform_inertia, model.platform_inertia)
    home = model.home_position
    options = {"initial_position": home, "initial_rpy": np.zeros(3)}
    # Open loop: the nominal static leg forces, held for 0.5 s.
    action = (model.gravity_leg_forces(home, np.eye(3)) / model.force_limit).astype(np.float32)
    sink = {}
    for name, env in (("nominal", nominal), ("uncertainty", uncertain)):
        _, info = env.reset(seed=SEED, options=options)
        assert np.allclose(info["position"], home, atol=1e-12)
        for _ in range(50):
            _, _, terminated, truncated, info = env.step(action)
            assert not (terminated or truncated), f"{name}: {info['termination']}"
        sink[name] = info["position"] - home
    # measured: nominal drift 2.5e-5 mm, uncertainty (+10 % mass) sinks 108 mm in 0.5 s
    assert np.linalg.norm(sink["nominal"]) < 0.05e-3, sink
    assert sink["uncertainty"][2] < -1e-3, sink


@pytest.mark.parametrize("env_id", POSTURE_ENVS)
def test_leg_length_observation_matches_pose_observation(env_id: str, make_env: MakeEnv) -> None:
    pose_env = make_env(env_id)
    leg_env = make_env(env_id, observation="leg_lengths")
    pose_layout = pose_env.unwrapped.observation_layout
    leg_layout = leg_env.unwrapped.observation_layout
    blocks = sum(block.size for block in leg_env.unwrapped.observation_state_blocks)  # the lag leg's 6
    size = 30 + blocks
    assert leg_env.observation_space.shape == (size,)
    assert set(pose_layout) - set(leg_layout) == {
        "position_error",
        "orientation_error",
        "velocity",
        "angular_velocity",
    }
    shared = [key for key in leg_layout if key in pose_layout]
    model = _stewart_model(pose_env)
    home = model.home_position
    hover = model.gravity_leg_forces(home, np.eye(3)) / model.force_limit
    actions = [np.clip(hover + 0.2 * u, -1, 1) for u in _actions(pose_env, 40, seed=61)]
    for k, (a, b) in enumerate(
        zip(_rollout(pose_env, actions, SEED), _rollout(leg_env, actions, SEED), strict=True)
    ):
        obs_pose, obs_leg = a[0], b[0]
        assert obs_leg.shape == (size,) and leg_env.observation_space.contains(obs_leg)
        for key in shared:
            assert np.array_equal(obs_pose[pose_layout[key]], obs_leg[leg_layout[key]]), (k, key)
