"""Kinematics and statics of the 6-RSS servo platform, checked against first principles."""

from __future__ import annotations

import math
import pickle

import numpy as np
import pytest

from stewart_gym.models.kinematics import ForwardKinematicsError
from stewart_gym.models.rotations import rpy_to_matrix, so3_exp, so3_log
from stewart_gym.models.rss_kinematics import ReachError, RSSGeometry
from stewart_gym.models.servo_platform_model import ServoPlatformModel

GEOMETRY = RSSGeometry.seed000_hobby()


def poses(n: int, shift: float = 0.008, angle: float = math.radians(4.0), seed: int = 0):
    rng = np.random.default_rng(seed)
    for _ in range(n):
        yield (
            GEOMETRY.home_position + rng.uniform(-shift, shift, 3),
            rpy_to_matrix(*rng.uniform(-angle, angle, 3)),
        )


def test_seed000_table2_geometry_and_home() -> None:
    radii = np.linalg.norm(GEOMETRY.platform_points[:, :2], axis=1)
    np.testing.assert_allclose(radii, 0.115)  # r_T, seed 000 Table 2
    np.testing.assert_allclose(GEOMETRY.home_position, [0.0, 0.0, 0.150])
    np.testing.assert_allclose(GEOMETRY.home_angles, 0.0, atol=1e-12)  # arms horizontal at home
    assert GEOMETRY.rod_length == pytest.approx(0.15963, abs=1e-5)
    assert np.linalg.cond(GEOMETRY.jacobian(GEOMETRY.home_position, np.eye(3))) < 30.0  # measured 26.4


def test_inverse_kinematics_closes_every_rod() -> None:
    for p, R in poses(50):
        angles = GEOMETRY.servo_angles(p, R)
        rods = p + GEOMETRY.platform_points @ R.T - GEOMETRY.arm_tips(angles)
        np.testing.assert_allclose(np.linalg.norm(rods, axis=1), GEOMETRY.rod_length, rtol=0, atol=1e-12)


def test_inverse_kinematics_matches_a_brute_force_root() -> None:
    """The closed form equals the root of |L - h u(θ)| - s found by bisection near θ = 0."""
    p, R = next(poses(1, seed=3))
    legs = p + GEOMETRY.platform_points @ R.T - GEOMETRY.servo_points
    closed = GEOMETRY.servo_angles(p, R)
    for i in range(6):

        def residual(t: float, i: int = i) -> float:
            u = math.cos(t) * GEOMETRY.arm_directions[i] + math.sin(t) * np.array([0.0, 0.0, 1.0])
            return float(np.linalg.norm(legs[i] - GEOMETRY.arm_length * u)) - GEOMETRY.rod_length

        lo, hi = -1.2, 1.2
        assert residual(lo) * residual(hi) < 0
        for _ in range(80):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if residual(lo) * residual(mid) > 0 else (lo, mid)
        assert closed[i] == pytest.approx(0.5 * (lo + hi), abs=1e-10)


def test_out_of_reach_pose_raises_naming_the_servos() -> None:
    with pytest.raises(ReachError, match="out of reach"):
        GEOMETRY.servo_angles(GEOMETRY.home_position + [0.0, 0.0, 0.05], np.eye(3))
    assert issubclass(ReachError, ValueError)


def test_jacobian_matches_finite_differences() -> None:
    rng = np.random.default_rng(1)
    h = 1e-7
    for p, R in poses(20, seed=2):
        twist = rng.normal(size=6)
        ahead = GEOMETRY.servo_angles(p + h * twist[:3], so3_exp(h * twist[3:]) @ R)
        behind = GEOMETRY.servo_angles(p - h * twist[:3], so3_exp(-h * twist[3:]) @ R)
        np.testing.assert_allclose(GEOMETRY.jacobian(p, R) @ twist, (ahead - behind) / (2 * h), atol=1e-6)


def test_forward_kinematics_round_trip() -> None:
    for p, R in poses(30, seed=4):
        angles = GEOMETRY.servo_angles(p, R)
        p_fk, R_fk = GEOMETRY.forward_kinematics(angles)
        assert np.linalg.norm(p_fk - p) < 1e-10
        assert np.linalg.norm(so3_log(R_fk @ R.T)) < 1e-10


def test_forward_kinematics_rejects_bad_input_and_unreachable_angles() -> None:
    with pytest.raises(ValueError, match="angles"):
        GEOMETRY.forward_kinematics([0.0] * 5)
    with pytest.raises(ValueError, match="angles"):
        GEOMETRY.forward_kinematics([np.nan] + [0.0] * 5)
    with pytest.raises(ForwardKinematicsError):
        GEOMETRY.forward_kinematics([1.5, -1.5, 1.5, -1.5, 1.5, -1.5], max_iterations=20)


def test_servo_torques_satisfy_virtual_work_and_rod_statics() -> None:
    rng = np.random.default_rng(5)
    for p, R in poses(10, seed=6):
        wrench, twist = rng.normal(size=6), rng.normal(size=6)
        torques = GEOMETRY.wrench_to_servo_torques(p, R, wrench)
        rates = GEOMETRY.jacobian(p, R) @ twist
        assert torques @ rates == pytest.approx(wrench @ twist, rel=1e-9)  # power balance
        forces = torques / GEOMETRY.lever_arms(p, R)
        np.testing.assert_allclose(GEOMETRY.rod_jacobian(p, R).T @ forces, wrench, atol=1e-9)


def _potential(model: ServoPlatformModel, angles: np.ndarray, guess) -> float:
    """Potential energy of platform, arms and rods at servo angles (forward kinematics)."""
    g, legs, geometry = model.gravity, model.legs, model.geometry
    p, R = geometry.forward_kinematics(angles, guess[0], guess[1])
    tips = geometry.arm_tips(angles)
    joints = p + geometry.platform_points @ R.T
    arm_z = (tips[:, 2] - geometry.servo_points[:, 2]) * model.arm_com_distance / geometry.arm_length
    rod_z = 0.5 * (tips[:, 2] + joints[:, 2])
    return g * (
        model.platform_mass * p[2]
        + (legs.arm_mass + legs.cross_mass) * arm_z.sum()
        + legs.rod_mass * rod_z.sum()
    )


def test_gravity_torques_are_the_gradient_of_the_potential_energy() -> None:
    model = ServoPlatformModel()
    for p, R in poses(3, seed=7):
        angles = model.geometry.servo_angles(p, R)
        h = 1e-6
        gradient = np.empty(6)
        for i in range(6):
            step = np.zeros(6)
            step[i] = h
            gradient[i] = (
                _potential(model, angles + step, (p, R)) - _potential(model, angles - step, (p, R))
            ) / (2 * h)
        np.testing.assert_allclose(model.gravity_servo_torques(p, R), gradient, rtol=1e-6, atol=1e-9)


def test_geometry_pickles_and_validates() -> None:
    clone = pickle.loads(pickle.dumps(GEOMETRY))
    np.testing.assert_array_equal(clone.servo_points, GEOMETRY.servo_points)
    assert clone.rod_length == GEOMETRY.rod_length
    with pytest.raises(ValueError, match="arm_length"):
        RSSGeometry.seed000_hobby(arm_length=-0.03)
    with pytest.raises(ValueError, match="arm_directions"):
        RSSGeometry(
            GEOMETRY.servo_points,
            np.tile([0.0, 0.0, 1.0], (6, 1)),
            GEOMETRY.platform_points,
            0.03,
            0.16,
            GEOMETRY.home_position,
        )
