"""Seed 000's fl_lqr (torque mode) and servo_ik (angle mode) on StewartServo-v0, with numbers."""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np
import pytest

import baselines
import stewart_gym  # noqa: F401
from baselines.fl_lqr import attitude_feedback_linearization
from baselines.platform_state import PlatformState
from baselines.servo_control import ServoFeedbackLinearizationLQR, ServoInverseKinematics
from stewart_gym.evaluation import run_episode
from stewart_gym.models.rotations import so3_exp

ENV_ID = "stewart_gym/StewartServo-v0"


def _episode(policy: str, reference: str, **kwargs):
    mode = "torque" if policy == "fl_lqr" else "angle"
    env = gym.make(ENV_ID, action_mode=mode, reference=reference, **kwargs)
    try:
        result = run_episode(env, baselines.make(policy, env), seed=0)
    finally:
        env.close()
    return result


def test_registry_maps_fl_lqr_per_env_and_servo_ik_needs_angle_mode() -> None:
    env = gym.make(ENV_ID)
    assert isinstance(baselines.make("fl_lqr", env), ServoFeedbackLinearizationLQR)
    assert set(baselines.baselines_for(ENV_ID)) == {"zero", "fl_lqr", "servo_ik"}
    assert baselines.env_kwargs_for("servo_ik", ENV_ID) == {"action_mode": "angle"}
    with pytest.raises(ValueError, match="action_mode"):
        baselines.make("servo_ik", env)
    angle_env = gym.make(ENV_ID, action_mode="angle")
    assert isinstance(baselines.make("servo_ik", angle_env), ServoInverseKinematics)
    with pytest.raises(ValueError, match="action_mode"):
        baselines.make("fl_lqr", angle_env)
    env.close()
    angle_env.close()


@pytest.mark.parametrize("alpha", [2.0, 10.0, 70.0])
def test_fl_lqr_poles_lie_left_of_minus_alpha_on_the_linearized_closed_loop(alpha: float) -> None:
    """Linearize the rigid-body attitude loop closed by the feedback linearization numerically
    (finite differences about the reference, non-trivial inertia and a spinning reference) and
    check its eigenvalues; the translational loop is the design's own A - BK."""
    env = gym.make(ENV_ID)
    policy = ServoFeedbackLinearizationLQR(env, alpha=alpha)
    assert np.all(policy.translation_poles.real < -alpha)
    inertia = env.unwrapped.model.platform_inertia
    R_d = so3_exp([0.1, -0.2, 0.3])

    def closed_loop(x: np.ndarray) -> np.ndarray:
        """d/dt of [rotation-vector error (body), body rate error] under the FL torque."""
        R = R_d @ so3_exp(x[:3])
        omega_body = x[3:]
        state = PlatformState(
            np.zeros(3),
            R,
            np.zeros(3),
            R @ omega_body,
            np.zeros(6),
            np.zeros(6),
            np.zeros(3),
            R_d,
            np.zeros(3),
            np.zeros(3),
            np.zeros(3),
            np.zeros(3),
        )
        torque = attitude_feedback_linearization(state, inertia, policy.attitude_gain)
        omega_dot = (torque - np.cross(omega_body, inertia * omega_body)) / inertia
        return np.concatenate((omega_body, omega_dot))  # small-angle kinematics at x = 0

    h = 1e-7
    A = np.column_stack([(closed_loop(h * e) - closed_loop(-h * e)) / (2 * h) for e in np.eye(6)])
    poles = np.linalg.eigvals(A)
    assert np.all(poles.real < -alpha), poles
    np.testing.assert_allclose(np.sort(poles.real), np.sort(policy.attitude_poles.real), rtol=1e-4)
    env.close()


def test_fl_lqr_regulates_from_the_seed000_tilt() -> None:
    result = _episode("fl_lqr", "regulation")
    m, info = result.metrics, result.trajectory.info
    assert result.termination is None
    final = np.degrees(np.linalg.norm(info[-1]["orientation_error"]))
    assert final < 0.05  # measured 0.003 deg
    settle = next(k for k, i in enumerate(info) if np.degrees(np.linalg.norm(i["orientation_error"])) < 0.5)
    assert settle * 0.01 < 0.4  # measured 0.23 s: poles at -20 rad/s
    assert m["rmse_orientation_deg"] < 1.0  # measured 0.62
    assert m["max_position_error_mm"] < 0.5  # measured 0.19
    assert m["peak_torque_nm"] < env_stall()  # measured 0.12 N m: no saturation


def env_stall() -> float:
    return 11.0 * 9.80665e-2


@pytest.mark.parametrize(
    ("reference", "position_mm", "orientation_deg"),
    [("circle", 0.05, 0.02), ("rotation", 0.05, 0.1)],
)
def test_fl_lqr_tracks_with_rmse_floors(reference: str, position_mm: float, orientation_deg: float) -> None:
    result = _episode("fl_lqr", reference)
    m = result.metrics
    assert result.termination is None
    # measured: circle 0.012 mm / 0.003 deg, rotation 0.004 mm / 0.022 deg
    assert m["rmse_position_mm"] < position_mm
    assert m["rmse_orientation_deg"] < orientation_deg
    assert m["peak_torque_nm"] < 0.5 * env_stall()  # measured 0.13 N m
    # the zero policy, for contrast, falls within a fraction of a second
    env = gym.make(ENV_ID, reference=reference)
    zero = run_episode(env, baselines.make("zero", env), seed=0)
    env.close()
    assert zero.termination is not None and zero.metrics["episode_length"] < 50


@pytest.mark.parametrize(
    ("reference", "position_mm", "orientation_deg"),
    [("circle", 0.2, 0.02), ("rotation", 0.1, 0.15), ("regulation", 2.0, 1.0)],
)
def test_servo_ik_regulates_and_tracks_with_rmse_floors(
    reference: str, position_mm: float, orientation_deg: float
) -> None:
    result = _episode("servo_ik", reference)
    m = result.metrics
    assert result.termination is None
    # measured: circle 0.172 mm / 0.006 deg, rotation 0.026 mm / 0.098 deg,
    # regulation 0.73 mm / 0.48 deg (the servos slam at stall torque from the 5 deg tilt)
    assert m["rmse_position_mm"] < position_mm
    assert m["rmse_orientation_deg"] < orientation_deg
    torques = np.array([i["joint_torques"] for i in result.trajectory.info])
    assert np.abs(torques).max() <= env_stall() + 1e-9
    assert np.degrees(np.linalg.norm(result.trajectory.info[-1]["orientation_error"])) < 0.3  # measured 0.14


def test_torques_stay_inside_the_servo_envelope_under_disturbance() -> None:
    result = _episode("fl_lqr", "circle", scenario="disturbance")
    assert result.termination is None
    info = result.trajectory.info
    torques = np.array([i["joint_torques"] for i in info])
    assert np.abs(torques).max() <= env_stall() + 1e-9
    assert result.metrics["max_position_error_mm"] < 10.0
    assert max(i["loop_closure_gap"] for i in info) < 2e-4
    assert math.isfinite(result.metrics["return"])
