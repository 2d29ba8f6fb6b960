"""Each baseline does what its paper claims, in this simulator, with numbers."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

import baselines
import stewart_gym  # noqa: F401  (registers the envs)
from baselines.joint_pid import leg_pid_gains
from stewart_gym.evaluation import run_episode

ENV_ID = "stewart_gym/StewartPosture-v0"
FORCE_LIMIT = 4000.0


def _episode(policy: str, **env_kwargs):
    env = gym.make(ENV_ID, **env_kwargs)
    try:
        return run_episode(env, baselines.make(policy, env), seed=0)
    finally:
        env.close()


@pytest.fixture(scope="module")
def circle_results():
    return {name: _episode(name, reference="circle") for name in ("zero", "joint_pid", "fl_lqr")}


def test_zero_policy_falls_and_fails(circle_results) -> None:
    zero = circle_results["zero"]
    assert zero.metrics["failure_rate"] == 1.0
    assert zero.termination in ("stroke_limit", "divergence")
    assert zero.metrics["rmse_position_mm"] > 100.0


@pytest.mark.parametrize(
    ("name", "max_position_mm", "max_orientation_deg"),
    # measured: joint_pid 0.34 mm / 0.005 deg, fl_lqr 0.057 mm / 0.0006 deg
    [("joint_pid", 1.0, 0.02), ("fl_lqr", 0.2, 0.005)],
)
def test_circle_tracking_nominal(circle_results, name, max_position_mm, max_orientation_deg) -> None:
    result = circle_results[name]
    metrics = result.metrics
    assert result.termination is None and metrics["episode_length"] == 1000
    assert metrics["rmse_position_mm"] < max_position_mm
    assert metrics["rmse_orientation_deg"] < max_orientation_deg
    assert metrics["rmse_position_mm"] < circle_results["zero"].metrics["rmse_position_mm"] / 100
    # forces stay well inside the 4 kN limit: the circle needs about 560 N
    assert metrics["peak_force_n"] < 0.25 * FORCE_LIMIT


def test_fl_lqr_beats_joint_pid_on_the_circle(circle_results) -> None:
    fl = circle_results["fl_lqr"].metrics["rmse_position_mm"]
    pid = circle_results["joint_pid"].metrics["rmse_position_mm"]
    assert fl < pid / 3


@pytest.mark.parametrize("name", ["joint_pid", "fl_lqr"])
def test_disturbance_is_rejected(name) -> None:
    result = _episode(name, reference="circle", scenario="disturbance")
    assert result.termination is None
    error = np.linalg.norm(result.trajectory.stack("position_error"), axis=1) * 1e3
    t = np.asarray(result.trajectory.time)
    assert error.max() < 20.0  # the 2 W, 20 ms knock at 6 s peaks near 8-12 mm
    # back on the reference after the last impulse (8.0-8.05 s): within 0.5 mm over the last 0.5 s
    assert error[t > 9.5].max() < 0.5
    assert result.metrics["peak_force_n"] < FORCE_LIMIT


def test_fl_lqr_payload_error_matches_closed_form() -> None:
    """With no integral action the +10 % payload sags by Δm g / (m_nominal k_p)."""
    env = gym.make(ENV_ID, reference="step", scenario="uncertainty")
    policy = baselines.make("fl_lqr", env)
    kp = policy.translation_gain[2, 2]
    result = run_episode(env, policy, seed=0, options={"reference": _still(env)})
    env.close()
    sag = result.trajectory.stack("position_error")[-50:, 2].mean()
    expected = -0.10 * env.unwrapped.model.gravity / kp
    assert result.termination is None
    assert sag == pytest.approx(expected, rel=0.05)


def test_joint_pid_integrator_removes_payload_error() -> None:
    env = gym.make(ENV_ID, scenario="uncertainty")
    result = run_episode(env, baselines.make("joint_pid", env), seed=0, options={"reference": _still(env)})
    env.close()
    assert abs(result.trajectory.stack("position_error")[-50:, 2].mean()) < 0.05e-3


def _still(env):
    from stewart_gym.tasks.references import StepReference

    return StepReference(env.unwrapped.model.home_position)


def test_fl_lqr_output_feedback_from_leg_lengths() -> None:
    """With only leg lengths and rates, forward kinematics gives the pose: same accuracy."""
    result = _episode("fl_lqr", reference="rotation", observation="leg_lengths")
    assert result.termination is None
    assert result.metrics["rmse_position_mm"] < 0.2
    assert result.metrics["rmse_orientation_deg"] < 0.02


@pytest.mark.parametrize("name", ["joint_pid", "fl_lqr"])
def test_noise_keeps_tracking(name) -> None:
    result = _episode(name, reference="circle", scenario="noise")
    assert result.termination is None
    assert result.metrics["rmse_position_mm"] < 1.0
    assert result.metrics["peak_force_n"] < 0.25 * FORCE_LIMIT


def test_fl_lqr_gains_are_the_papers_and_alpha_stable() -> None:
    env = gym.make(ENV_ID)
    policy = baselines.make("fl_lqr", env)
    env.close()
    for gain, poles in (
        (policy.translation_gain, policy.translation_poles),
        (policy.attitude_gain, policy.attitude_poles),
    ):
        np.testing.assert_allclose(gain[:, :3], 400.4 * np.eye(3), rtol=5e-3, atol=1e-9)
        np.testing.assert_allclose(gain[:, 3:], 40.0 * np.eye(3), rtol=5e-3, atol=1e-9)
        assert np.all(np.real(poles) < -policy.alpha)


def test_leg_pid_gains_place_a_triple_pole() -> None:
    kp, ki, kd, poles = leg_pid_gains(90.0, 15.0)
    assert (kp, ki, kd) == pytest.approx((3 * 90 * 15**2, 90 * 15**3, 3 * 90 * 15))
    np.testing.assert_allclose(np.sort_complex(poles).real, -15.0, atol=1e-3)
    with pytest.raises(ValueError, match="bandwidth"):
        leg_pid_gains(90.0, -1.0)


def test_unknown_or_mismatched_baseline_is_refused() -> None:
    env = gym.make(ENV_ID)
    with pytest.raises(ValueError, match="unknown policy"):
        baselines.make("nope", env)
    env.close()
    assert baselines.baselines_for(ENV_ID) == ["zero", "joint_pid", "fl_lqr", "smc_observer"]


def test_baselines_run_under_sb3_evaluate_policy() -> None:
    pytest.importorskip("stable_baselines3")
    from stable_baselines3.common.evaluation import evaluate_policy
    from stable_baselines3.common.monitor import Monitor
    from stable_baselines3.common.vec_env import DummyVecEnv

    vec = DummyVecEnv([lambda: Monitor(gym.make(ENV_ID, reference="rotation")) for _ in range(2)])
    policy = baselines.make("joint_pid", vec.envs[0])
    mean, _ = evaluate_policy(policy, vec, n_eval_episodes=2)
    vec.close()
    assert mean > 2900.0  # 1000 steps of at most 3 reward each (alive + two kernels), near-perfect tracking


def test_reference_keywords_reach_the_reference() -> None:
    result = _episode("fl_lqr", reference="circle", reference_kwargs={"radius": 0.05, "period": 2.0})
    reference = result.trajectory.stack("reference_position")
    home = np.array([0.0, 0.0, 0.9])
    radius = np.linalg.norm(reference[500:, :2] - np.array([0.0, 0.05]), axis=1)
    np.testing.assert_allclose(radius, 0.05, atol=1e-6)
    assert np.allclose(reference[0], home, atol=1e-4)
    # a circle twice as fast needs four times the acceleration; FL + feed-forward still tracks it
    assert result.termination is None and result.metrics["rmse_position_mm"] < 0.2
    with pytest.raises(ValueError, match="reference_kwargs"):
        gym.make(ENV_ID, reference_kwargs={"radiuz": 0.05})


def test_registry_is_derived_from_supports() -> None:
    """No env-name table: each baseline's classes say which envs they drive."""
    from baselines.registry import _BASELINES, _class

    expected = {
        "StewartPosture-v0": ["zero", "joint_pid", "fl_lqr", "smc_observer"],
        "StewartServo-v0": ["zero", "fl_lqr", "servo_ik"],
        "Puma560Tracking-v0": ["zero", "computed_torque", "computed_torque_kf", "pd_gravity"],
        "StewartVibration-v0": ["zero", "passive", "iff", "pid_force"],
    }
    for name, drivers in expected.items():
        assert baselines.baselines_for(name) == drivers
    env = gym.make(ENV_ID)
    for name, (paths, _) in _BASELINES.items():
        reasons = [_class(path).supports(env) for path in paths]
        assert (name in expected["StewartPosture-v0"]) == (None in reasons), name
    with pytest.raises(ValueError, match="iff does not drive|iff needs a model of type IsolatorModel"):
        baselines.make("iff", env)
    env.close()
