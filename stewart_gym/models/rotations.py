"""Rotation helpers: skew matrices, SO(3) exp/log, roll-pitch-yaw, z-x-z Euler, quaternions.

Conventions
-----------
- Rotation matrices map body coordinates to world coordinates: ``x_world = R @ x_body``.
- Roll-pitch-yaw (seed 001 §2.1) are rotations about the *fixed* world axes x, y, z applied in that
  order, so ``R = Rz(yaw) @ Ry(pitch) @ Rx(roll)``.
- z-x-z Euler angles (seed 003 Eq. 3, Harib & Srinivasan) are ``R = Rz(phi) @ Rx(theta) @ Rz(psi)``.
- Quaternions are unit quaternions with the scalar first, ``q = [a, b, c, d]`` (seed 000).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]


def skew(v: ArrayLike) -> FloatArray:
    """Return the skew-symmetric matrix ``S(v)`` with ``S(v) @ w == cross(v, w)``."""
    x, y, z = np.asarray(v, dtype=float)
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def rot_x(angle: float) -> FloatArray:
    """Rotation about the x axis by ``angle`` radians."""
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def rot_y(angle: float) -> FloatArray:
    """Rotation about the y axis by ``angle`` radians."""
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def rot_z(angle: float) -> FloatArray:
    """Rotation about the z axis by ``angle`` radians."""
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def so3_exp(rotation_vector: ArrayLike) -> FloatArray:
    """Rodrigues' formula: the rotation matrix of a rotation vector (axis times angle)."""
    w = np.asarray(rotation_vector, dtype=float)
    angle = math.sqrt(float(w @ w))
    K = skew(w)
    if angle < 1e-8:
        return np.eye(3) + K + 0.5 * (K @ K)
    return np.eye(3) + (math.sin(angle) / angle) * K + ((1.0 - math.cos(angle)) / angle**2) * (K @ K)


def so3_log(rotation: ArrayLike) -> FloatArray:
    """Rotation vector (axis times angle, angle in [0, pi]) of a rotation matrix."""
    R = np.asarray(rotation, dtype=float)
    vee = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    cos_angle = 0.5 * (R[0, 0] + R[1, 1] + R[2, 2] - 1.0)
    angle = math.atan2(0.5 * math.sqrt(float(vee @ vee)), cos_angle)
    if angle < 1e-6:
        return 0.5 * vee
    if angle > 0.9 * math.pi:
        # Near pi the antisymmetric part vanishes: the symmetric part is cos I + (1 - cos) k kᵀ.
        B = (0.5 * (R + R.T) - cos_angle * np.eye(3)) / (1.0 - cos_angle)
        k = int(np.argmax(np.diag(B)))
        axis = B[:, k] / np.linalg.norm(B[:, k])
        if vee @ axis < 0.0:
            axis = -axis
        return angle * axis
    return (angle / (2.0 * math.sin(angle))) * vee


def rpy_to_matrix(roll: float, pitch: float, yaw: float) -> FloatArray:
    """Fixed-axis roll-pitch-yaw to a rotation matrix, ``Rz(yaw) Ry(pitch) Rx(roll)``."""
    cr, sr = math.cos(roll), math.sin(roll)
    cp, sp = math.cos(pitch), math.sin(pitch)
    cy, sy = math.cos(yaw), math.sin(yaw)
    return np.array(
        [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ]
    )


def matrix_to_rpy(rotation: ArrayLike) -> FloatArray:
    """Inverse of :func:`rpy_to_matrix`; pitch in [-pi/2, pi/2], yaw and roll in (-pi, pi].

    At gimbal lock (pitch = ±pi/2) only a combination of roll and yaw is defined; yaw is then 0.
    """
    R = np.asarray(rotation, dtype=float)
    horizontal = math.hypot(R[0, 0], R[1, 0])
    yaw = math.atan2(R[1, 0], R[0, 0]) if horizontal > 1e-12 else 0.0
    pitch = math.atan2(-R[2, 0], horizontal)
    rest = (rot_z(yaw) @ rot_y(pitch)).T @ R  # what is left is a rotation about x
    roll = math.atan2(rest[2, 1], rest[1, 1])
    return np.array([roll, pitch, yaw])


def _clamped_unit(value: float) -> float:
    """``value`` clamped to [-1, 1]; NaN stays NaN (``min``/``max`` would turn it into a bound)."""
    return math.copysign(1.0, value) if abs(value) > 1.0 else value


def tilted_rpy(rotation: np.ndarray) -> np.ndarray:
    """:func:`matrix_to_rpy` in closed form, for a rotation far from gimbal lock (a platform's,
    whose tilt is capped at 30 degrees, or the isolator's payload, which tilts by milliradians);
    the two agree to rounding there, and this one is cheap enough for every control step."""
    r = rotation
    return np.array(_tilted(r[0, 0], r[1, 0], float(r[2, 0]), r[2, 1], r[2, 2]))


def tilted_rpy_of_rows(rows: Sequence[float]) -> list[float]:
    """:func:`tilted_rpy` of a rotation given as its nine entries row by row, Python floats (a
    simulator's state as read), as three floats: the same values."""
    r00, _, _, r10, _, _, r20, r21, r22 = rows
    return _tilted(r00, r10, r20, r21, r22)


def _tilted(r00: float, r10: float, r20: float, r21: float, r22: float) -> list[float]:
    return [math.atan2(r21, r22), -math.asin(_clamped_unit(r20)), math.atan2(r10, r00)]


def rpy_rate_matrix(rpy: ArrayLike) -> FloatArray:
    """Matrix ``E`` with ``omega_world = E @ rpy_dot`` for fixed-axis roll-pitch-yaw."""
    _, pitch, yaw = np.asarray(rpy, dtype=float)
    cp, sp = math.cos(pitch), math.sin(pitch)
    cy, sy = math.cos(yaw), math.sin(yaw)
    return np.array([[cp * cy, -sy, 0.0], [cp * sy, cy, 0.0], [-sp, 0.0, 1.0]])


def rpy_rate_matrix_derivative(rpy: ArrayLike, rpy_dot: ArrayLike) -> FloatArray:
    """Time derivative of :func:`rpy_rate_matrix`, so ``omega_dot = E rpy_ddot + E_dot rpy_dot``."""
    _, pitch, yaw = np.asarray(rpy, dtype=float)
    _, dpitch, dyaw = np.asarray(rpy_dot, dtype=float)
    cp, sp = math.cos(pitch), math.sin(pitch)
    cy, sy = math.cos(yaw), math.sin(yaw)
    return np.array(
        [
            [-sp * cy * dpitch - cp * sy * dyaw, -cy * dyaw, 0.0],
            [-sp * sy * dpitch + cp * cy * dyaw, -sy * dyaw, 0.0],
            [-cp * dpitch, 0.0, 0.0],
        ]
    )


def zxz_to_matrix(phi: float, theta: float, psi: float) -> FloatArray:
    """z-x-z Euler angles of seed 003 Eq. (3) to a rotation matrix, ``Rz(phi) Rx(theta) Rz(psi)``."""
    return rot_z(phi) @ rot_x(theta) @ rot_z(psi)


def matrix_to_zxz(rotation: ArrayLike) -> FloatArray:
    """Inverse of :func:`zxz_to_matrix`, with theta in [0, pi]."""
    R = np.asarray(rotation, dtype=float)
    theta = math.atan2(math.hypot(R[0, 2], R[1, 2]), R[2, 2])
    if abs(math.sin(theta)) > 1e-12:
        phi = math.atan2(R[0, 2], -R[1, 2])
        psi = math.atan2(R[2, 0], R[2, 1])
    else:  # theta = 0 or pi: only phi +- psi is defined; put it all in phi
        psi = 0.0
        phi = math.atan2(R[1, 0], R[0, 0])
    return np.array([phi, theta, psi])


def quaternion_to_matrix(quaternion: ArrayLike) -> FloatArray:
    """Scalar-first unit quaternion to rotation matrix, ``R = I + 2a S(rho) + 2 S(rho)^2`` (seed 000
    Eq. 9). The quaternion is normalised first."""
    q = np.asarray(quaternion, dtype=float)
    q = q / np.linalg.norm(q)
    S = skew(q[1:])
    return np.eye(3) + 2.0 * q[0] * S + 2.0 * (S @ S)


def matrix_to_quaternion(rotation: ArrayLike) -> FloatArray:
    """Rotation matrix to the scalar-first unit quaternion with a non-negative scalar part."""
    R = np.asarray(rotation, dtype=float)
    trace = R[0, 0] + R[1, 1] + R[2, 2]
    if trace > 0.0:
        s = 2.0 * math.sqrt(trace + 1.0)
        q = np.array([0.25 * s, (R[2, 1] - R[1, 2]) / s, (R[0, 2] - R[2, 0]) / s, (R[1, 0] - R[0, 1]) / s])
    else:
        i = int(np.argmax([R[0, 0], R[1, 1], R[2, 2]]))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2.0 * math.sqrt(max(1.0 + R[i, i] - R[j, j] - R[k, k], 1e-300))
        q = np.empty(4)
        q[0] = (R[k, j] - R[j, k]) / s
        q[1 + i] = 0.25 * s
        q[1 + j] = (R[j, i] + R[i, j]) / s
        q[1 + k] = (R[k, i] + R[i, k]) / s
    if q[0] < 0.0:
        q = -q
    return q / np.linalg.norm(q)


def quaternion_multiply(p: ArrayLike, q: ArrayLike) -> FloatArray:
    """Hamilton product ``p ⊗ q`` of scalar-first quaternions."""
    a1, v1 = float(np.asarray(p)[0]), np.asarray(p, dtype=float)[1:]
    a2, v2 = float(np.asarray(q)[0]), np.asarray(q, dtype=float)[1:]
    return np.concatenate(([a1 * a2 - v1 @ v2], a1 * v2 + a2 * v1 + np.cross(v1, v2)))


def quaternion_conjugate(q: ArrayLike) -> FloatArray:
    """Conjugate (the inverse, for a unit quaternion) of a scalar-first quaternion."""
    q = np.asarray(q, dtype=float)
    return np.concatenate(([q[0]], -q[1:]))


def quaternion_rate_matrix(q: ArrayLike) -> FloatArray:
    """The 4x3 map of seed 000 Eq. (3): ``q_dot = 0.5 [-rho^T; a I + S(rho)] omega_body``."""
    q = np.asarray(q, dtype=float)
    return 0.5 * np.vstack((-q[1:][None, :], q[0] * np.eye(3) + skew(q[1:])))


def xyzw_to_wxyz(q_xyzw: ArrayLike) -> FloatArray:
    """PyBullet's scalar-last quaternion to this package's scalar-first one."""
    x, y, z, w = np.asarray(q_xyzw, dtype=float)
    return np.array([w, x, y, z], dtype=float)


def wxyz_to_xyzw(q_wxyz: ArrayLike) -> tuple[float, float, float, float]:
    """This package's scalar-first quaternion to PyBullet's scalar-last tuple."""
    w, x, y, z = (float(v) for v in np.asarray(q_wxyz, dtype=float))
    return (x, y, z, w)
