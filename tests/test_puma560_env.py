"""Puma560Tracking-v0: the simulated arm against roboticstoolbox-python's forward dynamics."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

import stewart_gym  # noqa: F401  (registers the envs)
from stewart_gym.envs.puma560 import disturbance_torques
from stewart_gym.info_keys import undocumented
from stewart_gym.models.nominal import STANDARD_GRAVITY
from stewart_gym.models.puma560 import VALID_LINKS
from stewart_gym.tasks.joint_references import QuinticMove, default_sines

ENV_ID = "stewart_gym/Puma560Tracking-v0"
Q0 = np.array([0.3, 0.4, -0.5, 0.2, 0.6, -0.3])
QD0 = np.array([0.5, -0.6, 0.7, -0.8, 0.9, -1.0])  # no joint stops within the step: no stiction


def _rtb_accel():
    rtb = pytest.importorskip("roboticstoolbox")
    robot = rtb.models.DH.Puma560()
    for link, ours in zip(robot.links, VALID_LINKS, strict=True):
        link.d, link.I = ours.d, np.diag(ours.inertia)
    robot.gravity = [0.0, 0.0, -STANDARD_GRAVITY]  # the toolbox's default is 9.81
    return lambda q, qd: robot.accel(q, qd, np.zeros(6))  # armature and friction included


def test_zero_action_step_matches_roboticstoolbox_forward_dynamics() -> None:
    accel = _rtb_accel()
    env = gym.make(ENV_ID)
    _, info = env.reset(seed=0, options={"initial_position": Q0, "initial_velocity": QD0})
    _, _, terminated, _, info = env.step(np.zeros(6, np.float32))
    assert not terminated
    q_env, qd_env = info["joint_positions"], info["joint_velocities"]
    env.close()
    # the same semi-implicit Euler at the same 1 ms: agreement to rounding
    q, qd = Q0.copy(), QD0.copy()
    for _ in range(10):
        qd = qd + 1e-3 * accel(q, qd)
        q = q + 1e-3 * qd
    assert np.abs(q_env - q).max() < 1e-9 and np.abs(qd_env - qd).max() < 1e-9
    # fine RK4 of the continuous dynamics: within semi-implicit Euler's O(dt) error, ½·dt·T·|q̈| ≈ 5e-5 rad
    x = np.concatenate((Q0, QD0))
    h = 1e-4
    for _ in range(100):
        f = lambda s: np.concatenate((s[6:], accel(s[:6], s[6:])))  # noqa: E731
        k1 = f(x)
        k2 = f(x + h / 2 * k1)
        k3 = f(x + h / 2 * k2)
        k4 = f(x + h * k3)
        x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    assert np.abs(q_env - x[:6]).max() < 1e-4 and np.abs(qd_env - x[6:]).max() < 2e-3
    assert np.abs(x[:6] - Q0 - 0.01 * QD0).max() > 1e-4  # the dynamics did something


def test_armature_sets_the_wrist_acceleration() -> None:
    env = gym.make(ENV_ID)
    env.reset(seed=0, options={"initial_position": np.zeros(6)})
    model = env.unwrapped.model
    action = env.unwrapped.hold_action().astype(float)
    action[5] += 1.0  # +10 N m on joint 6 above the hold torque (joint 6 axis is vertical at qz)
    _, _, _, _, info = env.step(action.astype(np.float32))
    env.close()
    inertia = model.total_mass_matrix(np.zeros(6))
    # 10 N m minus Coulomb friction, on the joint-6 inertia with armature (0.19 kg m², not 4e-5)
    expected = np.linalg.solve(inertia, np.r_[np.zeros(5), 10.0 - model.coulomb_positive[5]])[5] * 0.01
    assert info["joint_velocities"][5] == pytest.approx(expected, rel=0.02)
    assert model.armature[5] > 1000 * inertia[5, 5] / 2000


def test_hold_action_holds_and_stiction_keeps_still() -> None:
    env = gym.make(ENV_ID)
    env.reset(seed=0)
    hold = env.unwrapped.hold_action()
    for _ in range(100):
        _, _, terminated, _, info = env.step(hold)
    env.close()
    assert not terminated and np.abs(info["joint_positions"]).max() < 1e-6


def test_partial_stiction_stops_the_stuck_joint_and_respects_coulomb() -> None:
    """Joints 4-6 at rest under hold torques, 1-3 moving: the stuck joints' friction (solved
    together, given the sliding joints' Coulomb torque) keeps them exactly at rest for one
    physics step, inside their Coulomb levels; the sliding joints feel full Coulomb friction."""
    env = gym.make(ENV_ID)
    base = env.unwrapped
    model, sim = base.model, base.sim
    q0, qd0 = Q0.copy(), np.array([0.5, -0.6, 0.7, 0.0, 0.0, 0.0])
    sim.reset(q0, qd0)
    tau = model.gravity_torques(q0)
    sim.step(tau / model.torque_limit, 1)  # the simulator takes the normalised command
    friction, qd = sim.friction_torques(), sim.state.joint_velocities
    env.close()
    assert np.abs(qd[3:]).max() < 1e-9, qd
    assert np.all(-model.coulomb_positive[3:] - 1e-12 <= friction[3:])
    assert np.all(friction[3:] <= -model.coulomb_negative[3:] + 1e-12)
    assert np.abs(friction[3:]).max() > 0.0  # the stuck joints do need friction to stay still
    assert np.allclose(friction[:3], model.friction(qd0)[:3], rtol=1e-12, atol=1e-12)


def test_uncertainty_truth_differs_while_model_stays_nominal() -> None:
    nominal, uncertain = gym.make(ENV_ID), gym.make(ENV_ID, scenario="uncertainty")
    model = uncertain.unwrapped.model
    assert np.array_equal(nominal.unwrapped.model.masses, model.masses)
    q = np.array([0.2, 0.5, 0.3, 0.1, 0.4, 0.2])
    for env, different in ((nominal, False), (uncertain, True)):
        sim = env.unwrapped.sim
        gravity = sim.body_inverse_dynamics(q, np.zeros(6), np.zeros(6))
        gap = np.abs(gravity - model.gravity_torques(q)).max()
        assert (gap > 1.0) if different else (gap < 1e-9), gap  # +10 % link 2 and a 1 kg payload
        env.close()


def test_noise_scenario_measures_with_one_mrad() -> None:
    env = gym.make(ENV_ID, scenario="noise")
    obs, info = env.reset(seed=0)
    layout = env.unwrapped.observation_layout
    errors = []
    hold = env.unwrapped.hold_action()
    for _ in range(200):
        obs, _, _, _, info = env.step(hold)
        errors.append(obs[layout["positions"]] - info["joint_positions"])
    env.close()
    assert np.std(errors) == pytest.approx(1e-3, rel=0.1)


def test_positions_observation_has_no_rates() -> None:
    env = gym.make(ENV_ID, observation="positions")
    obs, _ = env.reset(seed=0)
    assert obs.shape == (30,) and "velocities" not in env.unwrapped.observation_layout
    env.close()


def test_disturbance_schedule() -> None:
    assert np.array_equal(disturbance_torques(1.0), np.zeros(6))
    assert disturbance_torques(2.0)[1] == 8.0 and disturbance_torques(3.01)[1] == 50.0
    assert np.array_equal(disturbance_torques(3.05), np.zeros(6))


@pytest.mark.parametrize("reference", [QuinticMove((0.0,) * 6, (0.5,) * 6, 0.2, 1.5), default_sines()])
def test_reference_derivatives_are_consistent(reference) -> None:
    h = 1e-6
    for t in np.linspace(0.05, 2.0, 17):
        q_minus, qd_minus, _ = reference.evaluate(t - h)
        q_plus, qd_plus, _ = reference.evaluate(t + h)
        _, qd, qdd = reference.evaluate(t)
        assert np.allclose((q_plus - q_minus) / (2 * h), qd, atol=1e-6)
        assert np.allclose((qd_plus - qd_minus) / (2 * h), qdd, atol=1e-4)


def test_info_holds_exactly_the_declared_documented_keys() -> None:
    env = gym.make(ENV_ID, scenario="noise")
    base = env.unwrapped
    _, info = env.reset(seed=0)
    assert sorted(info) == sorted(base.info_keys)
    assert undocumented(info) == []
    _, _, _, _, info = env.step(np.zeros(6, np.float32))
    assert sorted(info) == sorted(base.info_keys)
    assert np.array_equal(info["joint_error"], info["joint_positions"] - info["reference_joint_positions"])
    noise = info["measured_joint_positions"] - info["joint_positions"]
    assert 0.0 < np.abs(noise).max() < 0.01  # the noise scenario's 1 mrad sensors
    env.close()


def test_tracking_plot_draws_the_joint_panels(tmp_path) -> None:
    pytest.importorskip("matplotlib")
    import baselines
    from stewart_gym.evaluation import run_episode
    from stewart_gym.plotting import plot_tracking

    env = gym.make(ENV_ID, max_episode_steps=5)
    trajectory = run_episode(env, baselines.make("zero", env), seed=0).trajectory
    env.close()
    path = tmp_path / "joints.png"
    plot_tracking(trajectory, str(path))  # reads the joint info keys; the pose plot would fail
    assert path.stat().st_size > 0
