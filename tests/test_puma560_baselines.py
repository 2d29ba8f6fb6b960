"""Seed 004's computed torque (with and without Kalman filter) and PD+gravity do what they claim."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

import baselines
import stewart_gym  # noqa: F401
from baselines.computed_torque import error_dynamics_matrix
from baselines.joint_kalman import design_joint_kalman
from stewart_gym.evaluation import run_episode

ENV_ID = "stewart_gym/Puma560Tracking-v0"


def _episode(policy: str, seed: int = 0, policy_kwargs: dict | None = None, **env_kwargs):
    env = gym.make(ENV_ID, **env_kwargs)
    try:
        result = run_episode(env, baselines.make(policy, env, **(policy_kwargs or {})), seed=seed)
    finally:
        env.close()
    traj = result.trajectory
    return result, traj.stack("joint_error"), traj.stack("joint_torques"), np.array(traj.time)


def test_table2_regulation_settles_within_1_mrad_in_2_s() -> None:
    result, error, torques, t = _episode("computed_torque_kf")
    assert result.termination is None
    outside = np.flatnonzero(np.abs(error).max(axis=1) > 1e-3)
    settle = t[outside[-1]] if outside.size else 0.0
    assert settle < 2.0, settle  # measured 1.73 s
    limits = np.array([56, 97, 52, 10, 10, 10])
    assert np.all(np.abs(torques) <= limits + 1e-9)
    # the 0.5 rad step saturates joints 1-2 for the first 0.1 s at most
    assert np.count_nonzero(np.any(np.abs(torques) >= limits - 1e-9, axis=1)) <= 10  # measured 6 (60 ms)


@pytest.mark.parametrize(("reference", "bound_mrad"), [("quintic", 1.5), ("sine", 6.0)])
def test_tracking_rms_error(reference: str, bound_mrad: float) -> None:
    result, _, _, _ = _episode("computed_torque", reference=reference)
    assert result.termination is None
    # measured: quintic 0.73 mrad, sine 4.0 mrad (omega_n = 5 rad/s, 10 ms zero-order hold)
    assert result.metrics["rmse_joint_mrad"] < bound_mrad, result.metrics["rmse_joint_mrad"]
    pd, _, _, _ = _episode("pd_gravity", reference=reference)
    assert pd.metrics["rmse_joint_mrad"] > 10 * result.metrics["rmse_joint_mrad"]


def test_kalman_filter_beats_finite_differences_under_1_mrad_noise() -> None:
    kf, kf_error, kf_torques, _ = _episode("computed_torque_kf", scenario="noise", reference="quintic")
    fd, fd_error, fd_torques, _ = _episode(
        "computed_torque",
        scenario="noise",
        reference="quintic",
        policy_kwargs={"velocity": "finite_difference"},
    )
    limits = np.array([56, 97, 52, 10, 10, 10])
    assert np.all(np.abs(kf_torques) < limits)  # never saturates
    # measured RMS error: Kalman 3.9 mrad, finite difference 61 mrad; peak |τ|/limit 0.59 vs 0.73
    assert kf.metrics["rmse_joint_mrad"] < 0.3 * fd.metrics["rmse_joint_mrad"]
    chatter_kf = np.abs(np.diff(kf_torques, axis=0)).mean()
    chatter_fd = np.abs(np.diff(fd_torques, axis=0)).mean()
    assert chatter_kf < 0.7 * chatter_fd, (chatter_kf, chatter_fd)  # measured 3.7 vs 6.7 N m per step


def test_disturbance_is_rejected_and_the_arm_returns() -> None:
    result, error, _, t = _episode("computed_torque", scenario="disturbance")
    assert result.termination is None
    loaded = (t > 2.0) & (t < 2.5)
    assert np.abs(error[loaded]).max() > 5e-3  # the load step does push the arm off
    assert np.abs(error[-1]).max() < 1e-3  # measured 0.06 mrad at 5 s


def test_kalman_design_and_paper_matrices() -> None:
    design = design_joint_kalman(0.01, 3.0, 1e-3, 0.14)
    for j in range(6):
        assert np.allclose(design.A @ design.gains[j], design.predictor_gains[j])
    assert np.all(np.abs(design.poles) < 1.0)
    paper = error_dynamics_matrix(np.ones(6), np.ones(6))  # seed 004 Eq. (22)
    assert np.array_equal(paper[:2, :2], [[0, 1], [-1, -1]]) and np.count_nonzero(paper) == 18
    with pytest.raises(ValueError, match="position_noise"):
        design_joint_kalman(0.01, 3.0, 0.0, None)


def test_kalman_design_follows_the_env_sensor_noise() -> None:
    """The filter is designed for the sensors the env declares (env.unwrapped.position_noise)."""
    import gymnasium as gym

    import baselines

    designs = {}
    for noise in (1e-3, 2e-3):
        env = gym.make("stewart_gym/Puma560Tracking-v0", position_noise=noise)
        assert env.unwrapped.position_noise == noise
        designs[noise] = repr(baselines.make("computed_torque_kf", env).design)
        env.close()
    assert designs[1e-3] != designs[2e-3]
