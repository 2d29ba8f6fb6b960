"""Tests of the rotation helpers against scipy.spatial.transform and finite differences."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from stewart_gym.models.rotations import (
    matrix_to_quaternion,
    matrix_to_rpy,
    matrix_to_zxz,
    quaternion_conjugate,
    quaternion_multiply,
    quaternion_rate_matrix,
    quaternion_to_matrix,
    rot_x,
    rot_y,
    rot_z,
    rpy_rate_matrix,
    rpy_rate_matrix_derivative,
    rpy_to_matrix,
    skew,
    so3_exp,
    so3_log,
    wxyz_to_xyzw,
    xyzw_to_wxyz,
    zxz_to_matrix,
)

RNG_SEED = 11


def random_unit_vectors(n: int, rng: np.random.Generator) -> np.ndarray:
    v = rng.normal(size=(n, 3))
    return v / np.linalg.norm(v, axis=1, keepdims=True)


def random_rotations(n: int, seed: int = RNG_SEED) -> np.ndarray:
    return Rotation.random(n, random_state=seed).as_matrix()


def assert_rotation(R: np.ndarray) -> None:
    np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-14)
    assert np.linalg.det(R) == pytest.approx(1.0, abs=1e-14)


# ------------------------------------------------------------------------ elementary rotations


def test_skew_is_the_cross_product_matrix() -> None:
    rng = np.random.default_rng(RNG_SEED)
    for v, w in rng.normal(size=(20, 2, 3)):
        S = skew(v)
        np.testing.assert_allclose(S @ w, np.cross(v, w), atol=1e-14)
        np.testing.assert_array_equal(S, -S.T)


@pytest.mark.parametrize(("fn", "axis"), [(rot_x, "x"), (rot_y, "y"), (rot_z, "z")])
def test_elementary_rotations_match_scipy(fn, axis: str) -> None:
    for angle in (-2.5, -0.3, 0.0, 0.7, 3.0):
        expected = Rotation.from_euler(axis, angle).as_matrix()
        np.testing.assert_allclose(fn(angle), expected, atol=1e-15)


# ------------------------------------------------------------------------------ roll-pitch-yaw


def test_rpy_matches_fixed_axis_products_and_scipy() -> None:
    rng = np.random.default_rng(RNG_SEED)
    for roll, pitch, yaw in rng.uniform(-math.pi, math.pi, size=(50, 3)):
        R = rpy_to_matrix(roll, pitch, yaw)
        np.testing.assert_allclose(R, rot_z(yaw) @ rot_y(pitch) @ rot_x(roll), atol=1e-15)
        # scipy's lowercase sequence is extrinsic: x first, about the fixed axes.
        scipy_R = Rotation.from_euler("xyz", [roll, pitch, yaw]).as_matrix()
        np.testing.assert_allclose(R, scipy_R, atol=1e-15)
        assert_rotation(R)


def test_matrix_to_rpy_round_trip() -> None:
    rng = np.random.default_rng(RNG_SEED)
    n = 200
    angles = np.column_stack(
        (
            rng.uniform(-math.pi, math.pi, n),
            rng.uniform(-math.pi / 2 + 1e-3, math.pi / 2 - 1e-3, n),
            rng.uniform(-math.pi, math.pi, n),
        )
    )
    for rpy in angles:
        np.testing.assert_allclose(matrix_to_rpy(rpy_to_matrix(*rpy)), rpy, atol=1e-12)
    for R in random_rotations(200):
        np.testing.assert_allclose(rpy_to_matrix(*matrix_to_rpy(R)), R, atol=1e-13)


@pytest.mark.parametrize("pitch", [math.pi / 2, -math.pi / 2])
def test_matrix_to_rpy_gimbal_lock(pitch: float) -> None:
    R = rpy_to_matrix(0.4, pitch, -0.9)
    rpy = matrix_to_rpy(R)
    assert rpy[1] == pytest.approx(pitch, abs=1e-7)
    assert rpy[2] == 0.0
    np.testing.assert_allclose(rpy_to_matrix(*rpy), R, atol=1e-12)


# Close to gimbal lock a branch that assumes cos(pitch) = 0 would rebuild the matrix off by ~d.


@pytest.mark.parametrize("d", [1e-2, 1e-4, 1e-6])
@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_matrix_to_rpy_near_gimbal_lock(d: float, sign: float) -> None:
    R = rpy_to_matrix(0.4, sign * (math.pi / 2 - d), -0.9)
    np.testing.assert_allclose(rpy_to_matrix(*matrix_to_rpy(R)), R, atol=1e-9)


# --------------------------------------------------------------------------------- z-x-z Euler


def test_zxz_matches_scipy_intrinsic() -> None:
    rng = np.random.default_rng(RNG_SEED)
    for phi, theta, psi in rng.uniform(-math.pi, math.pi, size=(50, 3)):
        R = zxz_to_matrix(phi, theta, psi)
        # scipy's uppercase sequence is intrinsic: about the moving z, then x', then z''.
        np.testing.assert_allclose(R, Rotation.from_euler("ZXZ", [phi, theta, psi]).as_matrix(), atol=1e-15)
        np.testing.assert_allclose(R, rot_z(phi) @ rot_x(theta) @ rot_z(psi), atol=1e-15)


def test_matrix_to_zxz_round_trip() -> None:
    rng = np.random.default_rng(RNG_SEED)
    n = 200
    angles = np.column_stack(
        (
            rng.uniform(-math.pi, math.pi, n),
            rng.uniform(1e-3, math.pi - 1e-3, n),
            rng.uniform(-math.pi, math.pi, n),
        )
    )
    for zxz in angles:
        np.testing.assert_allclose(matrix_to_zxz(zxz_to_matrix(*zxz)), zxz, atol=1e-12)
    for R in random_rotations(200):
        zxz = matrix_to_zxz(R)
        assert 0.0 <= zxz[1] <= math.pi
        np.testing.assert_allclose(zxz_to_matrix(*zxz), R, atol=1e-13)
    # The seed 003 pose has theta < 0; its matrix comes back with theta in [0, pi].
    R = zxz_to_matrix(0.1, -1.4, 0.1)
    np.testing.assert_allclose(matrix_to_zxz(R), [0.1 - math.pi, 1.4, 0.1 - math.pi], atol=1e-12)


@pytest.mark.parametrize("theta", [0.0, math.pi])
def test_matrix_to_zxz_degenerate(theta: float) -> None:
    R = zxz_to_matrix(0.7, theta, -0.2)
    zxz = matrix_to_zxz(R)
    assert zxz[2] == 0.0
    np.testing.assert_allclose(zxz_to_matrix(*zxz), R, atol=1e-12)


# --------------------------------------------------------------------------------- quaternions


def test_quaternion_to_matrix_matches_scipy() -> None:
    rng = np.random.default_rng(RNG_SEED)
    for q in rng.normal(size=(100, 4)):
        # Not normalised on purpose: both normalise first. scipy is scalar-last.
        expected = Rotation.from_quat(np.roll(q, -1)).as_matrix()
        np.testing.assert_allclose(quaternion_to_matrix(q), expected, atol=1e-14)


def test_matrix_to_quaternion_matches_scipy() -> None:
    # Include half-turns about each axis and near them, where the trace is negative.
    near_pi = [
        Rotation.from_rotvec((math.pi - d) * axis).as_matrix() for axis in np.eye(3) for d in (0.0, 1e-6, 0.1)
    ]
    for R in np.concatenate((random_rotations(200), near_pi)):
        q = matrix_to_quaternion(R)
        expected = np.roll(Rotation.from_matrix(R).as_quat(), 1)
        expected *= np.sign(expected[0]) if expected[0] != 0.0 else 1.0
        assert q[0] >= 0.0
        assert np.linalg.norm(q) == pytest.approx(1.0, abs=1e-15)
        if q[0] < 1e-9:  # a half turn: q and -q both have a zero scalar part
            q = q * np.sign(q @ expected)
        np.testing.assert_allclose(q, expected, atol=1e-12)
        np.testing.assert_allclose(quaternion_to_matrix(q), R, atol=1e-13)


def test_quaternion_multiply_composes_rotations() -> None:
    rng = np.random.default_rng(RNG_SEED)
    for p, q in rng.normal(size=(50, 2, 4)):
        p, q = p / np.linalg.norm(p), q / np.linalg.norm(q)
        pq = quaternion_multiply(p, q)
        np.testing.assert_allclose(
            quaternion_to_matrix(pq), quaternion_to_matrix(p) @ quaternion_to_matrix(q), atol=1e-14
        )
        scipy_pq = Rotation.from_quat(np.roll(p, -1)) * Rotation.from_quat(np.roll(q, -1))
        expected = np.roll(scipy_pq.as_quat(canonical=False), 1)
        np.testing.assert_allclose(pq * np.sign(pq @ expected), expected, atol=1e-14)
        np.testing.assert_allclose(
            quaternion_multiply(q, quaternion_conjugate(q)), [1.0, 0.0, 0.0, 0.0], atol=1e-15
        )


def test_quaternion_rate_matrix_against_finite_differences() -> None:
    rng = np.random.default_rng(RNG_SEED)
    h = 1e-6
    for q, omega_body in zip(rng.normal(size=(20, 4)), rng.normal(size=(20, 3)), strict=True):
        q = q / np.linalg.norm(q)

        def at(t: float, q: np.ndarray = q, omega_body: np.ndarray = omega_body) -> np.ndarray:
            # Body-frame angular velocity: the increment multiplies on the right.
            R = quaternion_to_matrix(q) @ so3_exp(omega_body * t)
            return matrix_to_quaternion(R) * np.sign(q[0] if q[0] != 0 else 1.0)

        numeric = (at(h) - at(-h)) / (2.0 * h)
        np.testing.assert_allclose(quaternion_rate_matrix(q) @ omega_body, numeric, atol=1e-8)


def test_pybullet_quaternion_order() -> None:
    q_wxyz = np.array([0.5, -0.5, 0.5, 0.5])
    assert wxyz_to_xyzw(q_wxyz) == (-0.5, 0.5, 0.5, 0.5)
    np.testing.assert_array_equal(xyzw_to_wxyz(wxyz_to_xyzw(q_wxyz)), q_wxyz)


# --------------------------------------------------------------------------- SO(3) exp and log


def test_so3_exp_matches_scipy() -> None:
    rng = np.random.default_rng(RNG_SEED)
    axes = random_unit_vectors(100, rng)
    angles = np.concatenate(([0.0, 1e-12, 1e-9, 1e-7], rng.uniform(0.0, math.pi, 96)))
    for axis, angle in zip(axes, angles, strict=True):
        w = angle * axis
        R = so3_exp(w)
        np.testing.assert_allclose(R, Rotation.from_rotvec(w).as_matrix(), atol=1e-15)
        assert_rotation(R)


def test_so3_log_matches_scipy_and_round_trips() -> None:
    for R in random_rotations(300):
        w = so3_log(R)
        expected = Rotation.from_matrix(R).as_rotvec()
        if np.linalg.norm(expected) < 3.0:  # away from pi, where +-axis are both valid
            np.testing.assert_allclose(w, expected, atol=1e-12)
        np.testing.assert_allclose(so3_exp(w), R, atol=1e-13)
        assert np.linalg.norm(w) <= math.pi + 1e-12


@pytest.mark.parametrize("angle", [0.0, 1e-12, 1e-8, 1e-6, 1e-4, 0.5, 2.0])
def test_so3_log_small_and_moderate_angles(angle: float) -> None:
    w = angle * np.array([0.48, -0.6, 0.64])
    np.testing.assert_allclose(so3_log(so3_exp(w)), w, rtol=1e-9, atol=1e-20)


# Near pi, taking the axis from 0.5 (R + I) (which keeps the antisymmetric part) is off by ~2d, and
# acos(trace) loses ~1.5e-8 rad at d = 0: these cases guard against both.


@pytest.mark.parametrize(
    "d",
    [
        1e-1,
        1e-2,
        3e-4,
        1e-4,
        1e-6,
        0.0,
    ],
)
def test_so3_log_near_pi_accuracy(d: float) -> None:
    rng = np.random.default_rng(RNG_SEED)
    worst = 0.0
    for axis in random_unit_vectors(50, rng):
        w = (math.pi - d) * axis
        log = so3_log(Rotation.from_rotvec(w).as_matrix())
        error = np.linalg.norm(log - w)
        if d == 0.0:  # a half turn about -axis is the same rotation
            error = min(error, np.linalg.norm(log + w))
        worst = max(worst, error)
    assert worst < 1e-9


@pytest.mark.parametrize("d", [0.0, 1e-8, 1e-6, 1e-4, 1e-3])
def test_so3_log_near_pi_is_a_valid_logarithm(d: float) -> None:
    rng = np.random.default_rng(RNG_SEED)
    for axis in random_unit_vectors(50, rng):
        R = so3_exp((math.pi - d) * axis)
        w = so3_log(R)
        assert np.linalg.norm(w) <= math.pi + 1e-12
        np.testing.assert_allclose(so3_exp(w), R, atol=1e-3)


# ------------------------------------------------------------------------ roll-pitch-yaw rates


def _omega_world(rpy: np.ndarray, rpy_dot: np.ndarray, h: float = 1e-6) -> np.ndarray:
    """World angular velocity of the rpy trajectory ``rpy + t rpy_dot`` at t = 0, numerically."""
    R_plus = rpy_to_matrix(*(rpy + h * rpy_dot))
    R_minus = rpy_to_matrix(*(rpy - h * rpy_dot))
    return so3_log(R_plus @ R_minus.T) / (2.0 * h)


def test_rpy_rate_matrix_against_finite_differences() -> None:
    rng = np.random.default_rng(RNG_SEED)
    for rpy, rpy_dot in rng.uniform(-1.2, 1.2, size=(50, 2, 3)):
        np.testing.assert_allclose(rpy_rate_matrix(rpy) @ rpy_dot, _omega_world(rpy, rpy_dot), atol=1e-8)


def test_rpy_rate_matrix_derivative_against_finite_differences() -> None:
    rng = np.random.default_rng(RNG_SEED)
    h = 1e-6
    for rpy, rpy_dot in rng.uniform(-1.2, 1.2, size=(50, 2, 3)):
        numeric = (rpy_rate_matrix(rpy + h * rpy_dot) - rpy_rate_matrix(rpy - h * rpy_dot)) / (2.0 * h)
        np.testing.assert_allclose(rpy_rate_matrix_derivative(rpy, rpy_dot), numeric, atol=1e-8)


def test_tilted_rpy_is_matrix_to_rpy_away_from_gimbal_lock() -> None:
    from stewart_gym.models.rotations import matrix_to_rpy, rpy_to_matrix, tilted_rpy

    rng = np.random.default_rng(7)
    for rpy in rng.uniform([-0.5, -0.5, -3.1], [0.5, 0.5, 3.1], (200, 3)):
        rotation = rpy_to_matrix(*rpy)
        np.testing.assert_allclose(tilted_rpy(rotation), matrix_to_rpy(rotation), atol=1e-12)
        np.testing.assert_allclose(tilted_rpy(rotation), rpy, atol=1e-12)


def test_tilted_rpy_of_rows_is_tilted_rpy_exactly() -> None:
    """The float form the cueing env calls every step: the same values to the bit, NaN too."""
    from stewart_gym.models.rotations import rpy_to_matrix, tilted_rpy, tilted_rpy_of_rows

    rng = np.random.default_rng(8)
    rotations = [rpy_to_matrix(*rpy) for rpy in rng.uniform(-0.5, 0.5, (100, 3))] + [np.full((3, 3), np.nan)]
    for rotation in rotations:
        from_rows = np.array(tilted_rpy_of_rows(rotation.ravel().tolist()))
        assert from_rows.tobytes() == tilted_rpy(rotation).tobytes()


def test_tilted_rpy_keeps_nan_and_clamps_rounding_past_one() -> None:
    from stewart_gym.models.rotations import tilted_rpy

    assert np.isnan(tilted_rpy(np.full((3, 3), np.nan))).all()  # a diverged state reads as NaN
    rotation = np.eye(3)
    rotation[2, 0] = 1.0 + 1e-15  # rounding past a unit sine: pitch -90°, not a math domain error
    assert tilted_rpy(rotation)[1] == -math.pi / 2
