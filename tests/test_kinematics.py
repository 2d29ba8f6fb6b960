"""Tests of the Stewart-platform inverse and forward kinematics (seed 003, first principles)."""

from __future__ import annotations

import copy
import math
import pickle

import numpy as np
import pytest

from stewart_gym.models.kinematics import (
    ForwardKinematicsError,
    GeometryError,
    StewartGeometry,
)
from stewart_gym.models.rotations import rpy_to_matrix, so3_exp, so3_log, zxz_to_matrix

# Seed 003 (Harib & Srinivasan 2003): published pose and Table 3 leg lengths.
HS_POSE = (0.2, 0.3, -0.4, 0.1, -1.4, 0.1)
HS_TABLE3 = np.array([3.0508, 3.2324, 3.2997, 3.4560, 3.5797, 3.6935])
HS_PRESENT_VALUE = np.array([3.0513, 3.2327, 3.2994, 3.4565, 3.5791, 3.6938])


def hs_pose() -> tuple[np.ndarray, np.ndarray]:
    x, y, z, phi, theta, psi = HS_POSE
    return np.array([x, y, z]), zxz_to_matrix(phi, theta, psi)


def random_poses(
    geometry: StewartGeometry, n: int, max_shift: float, max_angle: float, seed: int
) -> list[tuple[np.ndarray, np.ndarray]]:
    """Uniform translations within +-max_shift of home and rpy angles within +-max_angle."""
    rng = np.random.default_rng(seed)
    shifts = rng.uniform(-max_shift, max_shift, size=(n, 3))
    angles = rng.uniform(-max_angle, max_angle, size=(n, 3))
    return [(geometry.home_position + s, rpy_to_matrix(*a)) for s, a in zip(shifts, angles, strict=True)]


def rotation_error(R1: np.ndarray, R2: np.ndarray) -> float:
    return float(np.linalg.norm(so3_log(R1 @ R2.T)))


# ------------------------------------------------------------------------------- seed 003 tables


def test_harib_srinivasan_table3_leg_lengths() -> None:
    geometry = StewartGeometry.harib_srinivasan()
    lengths = geometry.leg_lengths(*hs_pose())
    np.testing.assert_allclose(lengths, HS_TABLE3, rtol=0.0, atol=1e-4)
    np.testing.assert_allclose(lengths, HS_PRESENT_VALUE, rtol=0.0, atol=1e-3)


def test_harib_srinivasan_b6_typo() -> None:
    geometry = StewartGeometry.harib_srinivasan()
    assert geometry.platform_points[5, 0] == pytest.approx(0.1125)
    position, rotation = hs_pose()
    printed = np.array(geometry.platform_points)
    printed[5, 0] = -0.1125  # the value Table 2 prints
    legs = position + printed @ rotation.T - geometry.base_points
    errors = np.linalg.norm(legs, axis=1) - HS_TABLE3
    np.testing.assert_allclose(errors[:5], 0.0, atol=1e-4)
    assert errors[5] == pytest.approx(-5.9e-3, abs=0.3e-3)  # 3.6876 m instead of 3.6935 m
    assert abs(geometry.leg_lengths(position, rotation)[5] - HS_TABLE3[5]) < 6e-5
    # The printed b6 is b5 again, which the geometry check rejects.
    with pytest.raises(GeometryError, match="platform_points: points 4 and 5 coincide"):
        StewartGeometry(geometry.base_points, printed, geometry.home_position)


def test_harib_srinivasan_fk_recovers_published_pose() -> None:
    geometry = StewartGeometry.harib_srinivasan()
    position, rotation = hs_pose()
    guess = so3_exp([0.02, -0.01, 0.015]) @ rotation
    p, R = geometry.forward_kinematics(geometry.leg_lengths(position, rotation), position + 0.01, guess)
    assert np.max(np.abs(p - position)) < 1e-9
    assert rotation_error(R, rotation) < 1e-9


# ------------------------------------------------------------------------------------ presets


def test_symmetric_layout_angles_and_home() -> None:
    tb, tp = math.radians(20.0), math.radians(30.0)
    geometry = StewartGeometry.symmetric(0.8, 0.5, tb, tp, 0.9)
    base_deg = np.degrees(np.arctan2(geometry.base_points[:, 1], geometry.base_points[:, 0]))
    plat_deg = np.degrees(np.arctan2(geometry.platform_points[:, 1], geometry.platform_points[:, 0]))
    expected_base = np.array([-10.0, 10.0, 110.0, 130.0, 230.0, 250.0])
    expected_plat = np.array([-45.0, 45.0, 75.0, 165.0, 195.0, 285.0])
    np.testing.assert_allclose(np.mod(base_deg, 360.0), np.mod(expected_base, 360.0), atol=1e-12)
    np.testing.assert_allclose(np.mod(plat_deg, 360.0), np.mod(expected_plat, 360.0), atol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(geometry.base_points, axis=1), 0.8)
    np.testing.assert_allclose(np.linalg.norm(geometry.platform_points, axis=1), 0.5)
    np.testing.assert_array_equal(geometry.base_points[:, 2], 0.0)
    np.testing.assert_array_equal(geometry.home_position, [0.0, 0.0, 0.9])
    home_lengths = geometry.leg_lengths(geometry.home_position, np.eye(3))
    np.testing.assert_allclose(home_lengths, home_lengths[0], rtol=1e-14)


def test_motion_simulator_and_isolator_presets() -> None:
    sim = StewartGeometry.motion_simulator()
    ref = StewartGeometry.symmetric(0.8, 0.5, math.radians(20), math.radians(20), 0.9)
    np.testing.assert_array_equal(sim.base_points, ref.base_points)
    np.testing.assert_array_equal(sim.platform_points, ref.platform_points)
    iso = StewartGeometry.seed003_isolator()
    # Leg 0 of the isolator spans the base point at -0.15 rad and the platform point at -60° + 0.25
    # rad, 0.12 m above it.
    a0 = 0.18 * np.array([math.cos(-0.15), math.sin(-0.15), 0.0])
    angle = math.radians(-60.0) + 0.25
    b0 = 0.17 * np.array([math.cos(angle), math.sin(angle), 0.12 / 0.17])
    length = iso.leg_lengths(iso.home_position, np.eye(3))[0]
    assert length == pytest.approx(np.linalg.norm(b0 - a0), rel=1e-14)


def test_home_poses_are_well_conditioned() -> None:
    for geometry in (
        StewartGeometry.motion_simulator(),
        StewartGeometry.seed003_isolator(),
        StewartGeometry.harib_srinivasan(),
    ):
        assert np.linalg.cond(geometry.jacobian(geometry.home_position, np.eye(3))) < 1e3


def test_default_home_position() -> None:
    sim = StewartGeometry.motion_simulator()
    shifted = sim.base_points + np.array([0.1, -0.2, 0.3])
    geometry = StewartGeometry(shifted, sim.platform_points)
    np.testing.assert_allclose(geometry.home_position, [0.1, -0.2, 0.3 + 0.8], atol=1e-15)


def test_geometry_is_immutable_and_copyable() -> None:
    geometry = StewartGeometry.harib_srinivasan()
    with pytest.raises(ValueError, match="read-only"):
        geometry.base_points[0, 0] = 1.0
    with pytest.raises(AttributeError):
        geometry.home_position = np.zeros(3)
    for clone in (copy.deepcopy(geometry), pickle.loads(pickle.dumps(geometry))):
        np.testing.assert_array_equal(clone.base_points, geometry.base_points)
        np.testing.assert_array_equal(clone.platform_points, geometry.platform_points)
        np.testing.assert_array_equal(clone.home_position, geometry.home_position)


# ------------------------------------------------------------------------- geometry validation


def _sim_points() -> tuple[np.ndarray, np.ndarray]:
    sim = StewartGeometry.motion_simulator()
    return np.array(sim.base_points), np.array(sim.platform_points)


@pytest.mark.parametrize("name", ["base_points", "platform_points"])
def test_geometry_rejects_bad_points(name: str) -> None:
    base, platform = _sim_points()

    def build(points: np.ndarray) -> None:
        if name == "base_points":
            StewartGeometry(points, platform)
        else:
            StewartGeometry(base, points, home_position=(0.0, 0.0, 0.9))

    good = base if name == "base_points" else platform
    with pytest.raises(GeometryError, match=f"{name} must have shape \\(6, 3\\)"):
        build(good[:5])
    nan = good.copy()
    nan[2, 1] = np.nan
    with pytest.raises(GeometryError, match=f"{name} must be finite"):
        build(nan)
    coincident = good.copy()
    coincident[4] = coincident[1]
    with pytest.raises(GeometryError, match=f"{name}: points 1 and 4 coincide"):
        build(coincident)
    collinear = np.outer(np.arange(6.0), [0.3, 0.2, 0.1])
    with pytest.raises(GeometryError, match=f"{name}: the six points are collinear"):
        build(collinear)
    with pytest.raises(GeometryError, match=name):
        build([["a"] * 3] * 6)


def test_geometry_rejects_bad_home_position() -> None:
    base, platform = _sim_points()
    with pytest.raises(GeometryError, match="home_position must have shape"):
        StewartGeometry(base, platform, home_position=(0.0, 0.9))
    with pytest.raises(GeometryError, match="home_position must be finite"):
        StewartGeometry(base, platform, home_position=(0.0, np.inf, 0.9))
    # Platform in the base plane: every leg is horizontal, so the Jacobian loses the z direction.
    with pytest.raises(GeometryError, match="home_position: the home pose is singular"):
        StewartGeometry(base, platform, home_position=(0.0, 0.0, 0.0))


@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        ({"base_radius": 0.0}, "base_radius"),
        ({"platform_radius": -0.5}, "platform_radius"),
        ({"base_pair_angle": 0.0}, "base_pair_angle"),
        ({"platform_pair_angle": 2.0 * math.pi / 3.0}, "platform_pair_angle"),
        ({"home_height": -0.1}, "home_height"),
        ({"home_height": math.nan}, "home_height"),
    ],
)
def test_symmetric_rejects_bad_parameters(kwargs: dict[str, float], name: str) -> None:
    params = {
        "base_radius": 0.8,
        "platform_radius": 0.5,
        "base_pair_angle": 0.3,
        "platform_pair_angle": 0.3,
        "home_height": 0.9,
    }
    params.update(kwargs)
    with pytest.raises(GeometryError, match=name):
        StewartGeometry.symmetric(**params)


# ------------------------------------------------------------------------- inverse kinematics


def test_leg_vectors_directions_and_lengths_agree() -> None:
    geometry = StewartGeometry.motion_simulator()
    position = geometry.home_position + np.array([0.05, -0.02, 0.03])
    rotation = rpy_to_matrix(0.1, -0.05, 0.2)
    legs = geometry.leg_vectors(position, rotation)
    for i in range(6):
        expected = position + rotation @ geometry.platform_points[i] - geometry.base_points[i]
        np.testing.assert_allclose(legs[i], expected, atol=1e-15)
    lengths = geometry.leg_lengths(position, rotation)
    np.testing.assert_allclose(lengths, np.linalg.norm(legs, axis=1), rtol=1e-15)
    directions = geometry.leg_directions(position, rotation)
    np.testing.assert_allclose(directions * lengths[:, None], legs, atol=1e-15)


def test_pose_inputs_are_validated() -> None:
    geometry = StewartGeometry.motion_simulator()
    with pytest.raises(ValueError, match="position must have shape"):
        geometry.leg_lengths(np.zeros(2), np.eye(3))
    with pytest.raises(ValueError, match="rotation must be finite"):
        geometry.jacobian(geometry.home_position, np.full((3, 3), np.nan))


def test_jacobian_matches_finite_differences() -> None:
    rng = np.random.default_rng(3)
    h = 1e-6
    for geometry in (StewartGeometry.motion_simulator(), StewartGeometry.harib_srinivasan()):
        for position, rotation in random_poses(geometry, 20, 0.1, math.radians(10.0), seed=4):
            twist = rng.normal(size=6)
            v, w = twist[:3], twist[3:]
            plus = geometry.leg_lengths(position + v * h, so3_exp(w * h) @ rotation)
            minus = geometry.leg_lengths(position - v * h, so3_exp(-w * h) @ rotation)
            numeric = (plus - minus) / (2.0 * h)
            analytic = geometry.jacobian(position, rotation) @ twist
            assert np.linalg.norm(analytic - numeric) < 1e-6 * np.linalg.norm(numeric)


def test_jacobian_transpose_is_the_leg_force_wrench() -> None:
    rng = np.random.default_rng(5)
    geometry = StewartGeometry.motion_simulator()
    for position, rotation in random_poses(geometry, 20, 0.1, math.radians(10.0), seed=6):
        forces = rng.normal(scale=100.0, size=6)
        wrench = geometry.jacobian(position, rotation).T @ forces
        directions = geometry.leg_directions(position, rotation)
        lever = geometry.platform_points @ rotation.T
        leg_forces = forces[:, None] * directions
        np.testing.assert_allclose(wrench[:3], leg_forces.sum(axis=0), atol=1e-10)
        np.testing.assert_allclose(wrench[3:], np.cross(lever, leg_forces).sum(axis=0), atol=1e-10)


# ------------------------------------------------------------------------- forward kinematics


@pytest.mark.parametrize(
    ("preset", "max_shift", "max_angle_deg"),
    [("motion_simulator", 0.15, 15.0), ("seed003_isolator", 0.005, 2.0)],
)
def test_forward_inverse_round_trip(preset: str, max_shift: float, max_angle_deg: float) -> None:
    geometry = getattr(StewartGeometry, preset)()
    worst_position, worst_rotation = 0.0, 0.0
    for position, rotation in random_poses(geometry, 1000, max_shift, math.radians(max_angle_deg), seed=7):
        p, R = geometry.forward_kinematics(geometry.leg_lengths(position, rotation))
        worst_position = max(worst_position, float(np.max(np.abs(p - position))))
        worst_rotation = max(worst_rotation, rotation_error(R, rotation))
    assert worst_position < 1e-9
    assert worst_rotation < 1e-9


def test_forward_kinematics_warm_start_converges_quadratically() -> None:
    geometry = StewartGeometry.motion_simulator()
    position = geometry.home_position + np.array([0.1, -0.05, 0.08])
    rotation = rpy_to_matrix(0.1, -0.2, 0.15)
    target_p = position + np.array([1e-3, 5e-4, -1e-3])
    target_R = rpy_to_matrix(0.101, -0.2, 0.151)
    lengths = geometry.leg_lengths(target_p, target_R)
    p, R, iterations, residual = geometry.forward_kinematics_with_info(lengths, position, rotation)
    assert iterations <= 3
    assert residual <= 1e-12
    np.testing.assert_allclose(p, target_p, atol=1e-12)
    np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-15)
    assert np.linalg.det(R) == pytest.approx(1.0, abs=1e-15)
    # Starting at the solution takes no step.
    assert geometry.forward_kinematics_with_info(lengths, p, R)[2] == 0


@pytest.mark.parametrize(
    "lengths",
    [
        # At home every leg is 1.0427 m. Platform points 0 and 1 are 0.766 m apart and base points
        # 0 and 1 are 0.278 m apart, so legs 0 and 1 must satisfy l0 + l1 >= 0.766 - 0.278 and
        # |l0 - l1| <= 0.766 + 0.278. (All legs 10x longer is reachable: the platform rises.)
        np.full(6, 0.104),
        np.array([10.4, 1.04, 1.04, 1.04, 1.04, 1.04]),
        np.array([0.3, 2.5, 0.3, 2.5, 0.3, 2.5]),
    ],
    ids=["ten_times_shorter", "one_leg_ten_times_longer", "inconsistent"],
)
def test_forward_kinematics_rejects_impossible_lengths(lengths: np.ndarray) -> None:
    geometry = StewartGeometry.motion_simulator()
    with pytest.raises(ForwardKinematicsError, match="residual .* condition number"):
        geometry.forward_kinematics(lengths)


def test_forward_kinematics_iteration_limit_message() -> None:
    geometry = StewartGeometry.motion_simulator()
    lengths = geometry.leg_lengths(geometry.home_position + 0.1, rpy_to_matrix(0.2, 0.1, 0.0))
    with pytest.raises(ForwardKinematicsError, match="did not converge after 1 iterations"):
        geometry.forward_kinematics(lengths, max_iterations=1)


def test_forward_kinematics_validates_inputs() -> None:
    geometry = StewartGeometry.motion_simulator()
    lengths = geometry.leg_lengths(geometry.home_position, np.eye(3))
    with pytest.raises(ValueError, match="leg_lengths must be finite"):
        geometry.forward_kinematics(np.where(np.arange(6) == 2, np.nan, lengths))
    with pytest.raises(ValueError, match="leg_lengths must have shape"):
        geometry.forward_kinematics(lengths[:5])
    with pytest.raises(ValueError, match="leg_lengths must be > 0"):
        geometry.forward_kinematics(np.where(np.arange(6) == 0, 0.0, lengths))
    with pytest.raises(ValueError, match="initial_position must have shape"):
        geometry.forward_kinematics(lengths, initial_position=np.zeros(4))
    with pytest.raises(ValueError, match="initial_rotation must be a rotation"):
        geometry.forward_kinematics(lengths, initial_rotation=2.0 * np.eye(3))
    with pytest.raises(ValueError, match="max_iterations must be >= 0"):
        geometry.forward_kinematics(lengths, max_iterations=-1)
    assert not issubclass(ForwardKinematicsError, ValueError)
