"""Seed 001's §3.1 observer: convergence, tracking, Theorem 3.1's inequality, agreement with
Newton-Raphson forward kinematics, all against the simulated truth of StewartPosture-v0."""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np
import pytest

import baselines
import stewart_gym  # noqa: F401  (registers the envs)
from baselines.leg_observer import LegLengthObserver, PlatformEstimate, rotation_error
from baselines.observer_design import observer_gain, riccati_inequality
from stewart_gym.models.rotations import rpy_to_matrix, so3_exp
from stewart_gym.validation import ConfigurationError

DT = 0.01
STEPS = 300  # 3 s of the circle under fl_lqr


@pytest.fixture(scope="module")
def run():
    """fl_lqr drives the circle in leg_lengths mode; the observer starts 20 mm and 2° off (and
    at rest) and sees the leg lengths and the commanded forces only."""
    env = gym.make("stewart_gym/StewartPosture-v0", observation="leg_lengths", reference="circle")
    model = env.unwrapped.model
    layout = env.unwrapped.observation_layout
    policy = baselines.make("fl_lqr", env)
    policy.reset()
    obs, _ = env.reset(seed=0)
    observer = LegLengthObserver(model)
    estimate = PlatformEstimate(
        model.home_position + np.array([0.02, 0.0, 0.0]),
        so3_exp(np.radians([2.0, 0.0, 0.0])),
        np.zeros(3),
        np.zeros(3),
    )
    lengths = obs[layout["leg_lengths"]].astype(float)
    fk_pose = (model.home_position, np.eye(3))
    rows = []
    for k in range(STEPS):
        action, _ = policy.predict(obs, episode_start=np.array([k == 0]))
        forces = np.asarray(action, dtype=float) * model.force_limit
        obs, _, terminated, truncated, info = env.step(action)
        new_lengths = obs[layout["leg_lengths"]].astype(float)
        estimate = observer.update(estimate, forces, lengths, new_lengths, DT)
        lengths = new_lengths
        fk_pose = model.geometry.forward_kinematics(lengths, *fk_pose)
        true_rotation = rpy_to_matrix(*info["rpy"])
        rows.append(
            (
                np.linalg.norm(estimate.position - info["position"]),
                rotation_error(estimate.rotation, true_rotation),
                np.linalg.norm(estimate.position - fk_pose[0]),
                rotation_error(estimate.rotation, fk_pose[1]),
                np.linalg.norm(fk_pose[0] - info["position"]),
            )
        )
        assert not terminated and not truncated
    env.close()
    return np.array(rows)


def test_converges_from_a_wrong_initial_estimate(run) -> None:
    # measured: within 0.1 mm and 0.01° after 0.20 s, and from then on
    inside = (run[:, 0] < 1e-4) & (run[:, 1] < math.radians(0.01))
    outside = np.flatnonzero(~inside)
    convergence_time = (outside[-1] + 1) * DT
    assert convergence_time <= 0.3
    assert run[0, 0] > 5e-3  # it did start far off (11 mm after the first step)


def test_tracks_the_moving_platform(run) -> None:
    # measured over 1-3 s of the circle: 0.019 mm and 0.00009° at most
    steady = run[100:]
    assert steady[:, 0].max() < 0.04e-3
    assert math.degrees(steady[:, 1].max()) < 3e-4


def test_agrees_with_newton_raphson_forward_kinematics(run) -> None:
    # measured over 1-3 s: the observer sits 0.019 mm and 0.00009° from NR FK on the same leg
    # lengths, and NR FK 0.0001 mm from PyBullet's platform: the offset is the observer's own,
    # the acceleration its nominal model misses (the legs' inertia), divided by K₂ = 1581 1/s²
    steady = run[100:]
    assert steady[:, 2].max() < 0.04e-3
    assert math.degrees(steady[:, 3].max()) < 3e-4
    assert steady[:, 4].max() < 0.001e-3
    np.testing.assert_allclose(steady[:, 2], steady[:, 0], atol=0.001e-3)


def test_chosen_gain_satisfies_theorem_3_1() -> None:
    K, P, poles, check = observer_gain(alpha=10.0, gamma=10.0, r=1e-6)
    assert check.satisfied
    assert check.min_p_eigenvalue > 0.0 and check.max_eigenvalue < 0.0
    assert K.shape == (12, 6)
    # the error poles decay faster than the prescribed alpha: -23.3 ± 32.2j per leg
    assert np.all(poles.real < -10.0)
    np.testing.assert_allclose(K[0, 0], 46.609, rtol=1e-3)
    np.testing.assert_allclose(K[6, 0], 1580.78, rtol=1e-3)
    _, recheck = riccati_inequality(K, P, 10.0, 10.0)
    assert recheck == check


def test_a_low_gain_violates_theorem_3_1() -> None:
    K, P, _, _ = observer_gain()
    _, check = riccati_inequality(0.2 * K, P, 10.0, 10.0)
    assert not check.satisfied and check.max_eigenvalue > 1.0  # measured 4.0
    _, check = riccati_inequality(K, -P, 10.0, 10.0)
    assert not check.satisfied  # P must be positive definite
    with pytest.raises(ConfigurationError, match="lower r"):
        observer_gain(alpha=10.0, gamma=20.0, r=1e-2)
    with pytest.raises(ConfigurationError, match="alpha"):
        observer_gain(alpha=0.0)


def test_prediction_inverts_the_models_leg_force_mapping() -> None:
    """The observer's wrench of the actuator forces is the inverse of the model's
    ``wrench_to_leg_forces_with_legs``."""
    env = gym.make("stewart_gym/StewartPosture-v0")
    model = env.unwrapped.model  # type: ignore[attr-defined]
    env.close()
    observer = LegLengthObserver(model)
    position, rotation = model.home_position + np.array([0.02, -0.01, 0.03]), so3_exp([0.02, 0.03, -0.01])
    wrench = np.array([30.0, -20.0, 1500.0, 5.0, -8.0, 3.0])
    forces = model.wrench_to_leg_forces_with_legs(position, rotation, wrench)
    arms, n, lengths, J = observer._legs(position, rotation)
    np.testing.assert_allclose(observer._wrench(arms, n, lengths, J, forces), wrench, atol=1e-9)
