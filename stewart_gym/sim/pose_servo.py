"""A motion system's own pose servo: the command prefilter and the computed-torque tracker.

:class:`CommandPrefilter` turns a commanded pose into a smooth desired trajectory (position,
velocity, acceleration: a critically damped second-order filter per axis, exact per control
step), and :class:`PoseCommandTracker` computes the leg forces that follow it on the nominal
rigid-body model: the desired acceleration fed forward with a PD correction,
``W = M (a_d + 2ζω (v_d - v) + ω² (p_d - p)) + G + [0; ω × I ω]``, the rotation error the rotation
vector of ``R_d Rᵀ``, mapped to the legs with their own weight
(:meth:`~stewart_gym.models.platform_model.StewartPlatformModel.wrench_to_leg_forces_with_legs`).
This is the computed-torque law of ``StewartPosture-v0``'s ``fl_lqr`` baseline in its simplest
form.

Both run inside every control step of the cueing simulator, on Python floats: on three- and
six-element vectors numpy's per-call overhead is most of the cost. The tracker reads the
simulator's state as floats (:attr:`~stewart_gym.sim.closed_chain.PlatformState.floats`) and
solves its one 6 x 6 system by LAPACK's ``dgesv`` called directly (``numpy.linalg.solve`` calls
the same routine behind some microseconds of checks); the 3 x 3 products are written out
(:func:`_dot_rows`), where comprehensions cost more than their arithmetic. A call takes about
25 µs here, against 88 µs for the same law on arrays; ``tests/test_cueing_platform.py`` checks it
against the model's array arithmetic at random states.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from scipy.linalg.lapack import dgesv

from stewart_gym.models.platform_model import StewartPlatformModel
from stewart_gym.models.rotations import FloatArray, so3_log
from stewart_gym.validation import positive


class CommandPrefilter:
    """Six critically damped second-order filters ``ω_f² / (s + ω_f)²`` from the commanded pose
    coordinates (displacement m, roll-pitch-yaw rad) to a desired trajectory with its first two
    derivatives; the command is held over each control step (exact zero-order-hold update). On
    Python floats, as the tracker is: six two-state filters are a few dozen multiplications.

    Parameters
    ----------
    bandwidth
        ``ω_f``, rad/s (the filter's lag at low frequency is ``2/ω_f``).
    dt
        Control step, s.
    """

    def __init__(self, bandwidth: float, dt: float) -> None:
        w = positive("prefilter_bandwidth", bandwidth)
        # exact discretisation of [A B; 0 0], A = [[0, 1], [-w², -2w]], B = [0, w²] (the matrix
        # exponential by its Jordan form): x' = Ad x + Bd u
        e, h = math.exp(-w * dt), dt
        self._ad = ((e * (1.0 + w * h), e * h), (e * (-w * w * h), e * (1.0 - w * h)))
        self._bd = (1.0 - e * (1.0 + w * h), w * w * h * e)
        #: the acceleration row of A, and B's
        self._a1, self._b1 = (-w * w, -2.0 * w), w * w
        self._pose, self._rate = [0.0] * 6, [0.0] * 6

    def reset(self, pose: FloatArray) -> None:
        """At rest at ``pose`` (6,)."""
        self._pose, self._rate = [float(p) for p in pose], [0.0] * 6

    def step(self, command: Sequence[float]) -> None:
        """Advance one control step with ``command`` (6,) held."""
        (a00, a01), (a10, a11) = self._ad
        b0, b1 = self._bd
        pose, rate = self._pose, self._rate
        self._pose = [p * a00 + v * a01 + c * b0 for p, v, c in zip(pose, rate, command, strict=True)]
        self._rate = [p * a10 + v * a11 + c * b1 for p, v, c in zip(pose, rate, command, strict=True)]

    def desired_then_step(self, command: Sequence[float]) -> tuple[list[float], list[float], list[float]]:
        """:meth:`desired` for ``command`` held, then :meth:`step` with it (the servo's use, every
        control step): the same values, without :meth:`desired`'s copies of the state lists,
        which :meth:`step` replaces rather than writes."""
        desired = self._pose, self._rate, self._accelerations(command)
        self.step(command)
        return desired

    def desired(self, command: Sequence[float]) -> tuple[list[float], list[float], list[float]]:
        """Desired pose coordinates, their rates and accelerations now (six floats each), for
        ``command`` held."""
        return list(self._pose), list(self._rate), self._accelerations(command)

    def _accelerations(self, command: Sequence[float]) -> list[float]:
        (k0, k1), b = self._a1, self._b1
        moves = zip(self._pose, self._rate, command, strict=True)
        return [p * k0 + v * k1 + b * c for p, v, c in moves]


class PoseCommandTracker:
    """Leg forces that make the platform follow a desired pose trajectory (module docstring).

    Parameters
    ----------
    model
        The nominal platform model.
    bandwidth
        ``ω`` of the PD error dynamics, rad/s; ``damping`` its ``ζ``.
    """

    def __init__(self, model: StewartPlatformModel, bandwidth: float, damping: float = 1.0) -> None:
        self.model = model
        self.kp = positive("tracker_bandwidth", bandwidth) ** 2
        self.kd = 2.0 * positive("tracker_damping", damping) * bandwidth
        geometry, legs = model.geometry, model.legs
        #: per leg, its platform joint (platform axes) then its base point, six floats
        self._leg_points = [
            (*joint.tolist(), *base.tolist())
            for joint, base in zip(geometry.platform_points, geometry.base_points, strict=True)
        ]
        self._home = model.home_position.tolist()
        self._inertia = model.platform_inertia.tolist()
        # each leg's first mass moment about its universal joint is c0 + m_rod l
        self._moment_at_zero = (
            legs.cylinder_mass * legs.cylinder_length - legs.rod_mass * legs.rod_length
        ) / 2
        self._rod_mass, self._rod_weight = legs.rod_mass, legs.rod_mass * model.gravity

    def leg_forces(
        self,
        position: FloatArray,
        rotation: FloatArray,
        velocity: FloatArray,
        angular_velocity: FloatArray,
        desired: tuple[Sequence[float], Sequence[float], Sequence[float]],
    ) -> FloatArray:
        """Leg forces (N) for the platform's state and the desired pose coordinates, rates and
        accelerations (displacement from home and roll-pitch-yaw; rpy rates taken as the angular
        velocity, exact to first order in the small cueing angles)."""
        parts = (position, rotation, velocity, angular_velocity)
        p, flat, v, w = (np.asarray(part, dtype=float).ravel().tolist() for part in parts)
        return self.leg_forces_of_floats(p, (flat[0:3], flat[3:6], flat[6:9]), v, w, desired)

    def leg_forces_of_floats(
        self,
        p: Sequence[float],
        R: Sequence[Sequence[float]],
        velocity: Sequence[float],
        angular_velocity: Sequence[float],
        desired: tuple[Sequence[float], Sequence[float], Sequence[float]],
    ) -> FloatArray:
        """:meth:`leg_forces` of a state given as Python floats: position, the rotation's rows,
        velocity, angular velocity (the simulator's state as read, every control step)."""
        pose, rates, accelerations = desired
        (hx, hy, hz), (px, py, pz), (vx, vy, vz) = self._home, p, velocity
        wx, wy, wz = angular_velocity
        dx, dy, dz = pose[0], pose[1], pose[2]
        rx, ry, rz = self._rotation_error(pose[3:], R)
        (a0, a1, a2, a3, a4, a5), (v0, v1, v2, v3, v4, v5) = accelerations, rates
        kp, kd = self.kp, self.kd
        # the desired acceleration with the PD correction, axis by axis
        cx = a0 + kd * (v0 - vx) + kp * (hx + dx - px)
        cy = a1 + kd * (v1 - vy) + kp * (hy + dy - py)
        cz = a2 + kd * (v2 - vz) + kp * (hz + dz - pz)
        alpha_x = a3 + kd * (v3 - wx) + kp * rx
        alpha_y = a4 + kd * (v4 - wy) + kp * ry
        alpha_z = a5 + kd * (v5 - wz) + kp * rz
        # the world inertia R I Rᵀ (row i: R's row i scaled by I, dotted with each row of R),
        # then I α + ω × I ω
        ix, iy, iz = self._inertia
        inertia = [_dot_rows((r0 * ix, r1 * iy, r2 * iz), R) for r0, r1, r2 in R]
        spin_x, spin_y, spin_z = _dot_rows(angular_velocity, inertia)
        torque_x, torque_y, torque_z = _dot_rows((alpha_x, alpha_y, alpha_z), inertia)
        mass, gravity = self.model.platform_mass, self.model.gravity
        wrench = [
            mass * cx,
            mass * cy,
            mass * (cz + gravity),
            torque_x + (wy * spin_z - wz * spin_y),
            torque_y + (wz * spin_x - wx * spin_z),
            torque_z + (wx * spin_y - wy * spin_x),
        ]
        return self._forces_for_wrench(p, R, wrench)

    @staticmethod
    def _rotation_error(rpy: Sequence[float], R: Sequence[Sequence[float]]) -> list[float]:
        """The rotation vector of ``R_d Rᵀ``, ``R_d`` the roll-pitch-yaw matrix of ``rpy``
        (:func:`~stewart_gym.models.rotations.so3_log`'s branches)."""
        cr, sr = math.cos(rpy[0]), math.sin(rpy[0])
        cp, sp = math.cos(rpy[1]), math.sin(rpy[1])
        cy, sy = math.cos(rpy[2]), math.sin(rpy[2])
        Rd = (
            (cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr),
            (sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr),
            (-sp, cp * sr, cp * cr),
        )
        # E = R_d Rᵀ: row i, R_d's row i dotted with each row of R
        (e00, e01, e02), (e10, e11, e12), (e20, e21, e22) = [_dot_rows(row, R) for row in Rd]
        vee = (e21 - e12, e02 - e20, e10 - e01)
        cos_angle = 0.5 * (e00 + e11 + e22 - 1.0)
        angle = math.atan2(0.5 * math.sqrt(vee[0] ** 2 + vee[1] ** 2 + vee[2] ** 2), cos_angle)
        if angle < 1e-6:
            return [0.5 * v for v in vee]
        if angle > 0.9 * math.pi:
            return so3_log(np.array(((e00, e01, e02), (e10, e11, e12), (e20, e21, e22)))).tolist()
        scale = angle / (2.0 * math.sin(angle))
        return [scale * v for v in vee]

    def _forces_for_wrench(
        self, p: Sequence[float], R: Sequence[Sequence[float]], wrench: list[float]
    ) -> FloatArray:
        """Actuator forces that put ``wrench`` on the platform with the legs' own weight accounted
        for (:meth:`StewartPlatformModel.wrench_to_leg_forces_with_legs`'s law, the same forces
        to rounding, by one solve).

        The legs' weight on the platform, ``Σ w_i (n_z,i n_i - e_z)`` with ``w_i = (c_i / l_i) g``
        (:meth:`StewartPlatformModel.leg_gravity_wrench`), is ``Jᵀ (w n_z) - h`` with ``h = (0,
        0, Σ w, Σ w a_y, -Σ w a_x, 0)`` (``a × e_z = (a_y, -a_x, 0)`` for the arms ``a``), so the
        forces are ``solve(Jᵀ, wrench + h) - w n_z`` plus the rod's weight along each axis."""
        gravity, rod_mass, moment_at_zero = self.model.gravity, self._rod_mass, self._moment_at_zero
        rod_weight = self._rod_weight
        px, py, pz = p
        (r00, r01, r02), (r10, r11, r12), (r20, r21, r22) = R
        jacobian: list[tuple[float, ...]] = []  # a row per leg
        hung_x = hung_y = hung_z = 0.0
        along = []
        for jx, jy, jz, bx, by, bz in self._leg_points:
            ax, ay, az = (
                r00 * jx + r01 * jy + r02 * jz,
                r10 * jx + r11 * jy + r12 * jz,
                r20 * jx + r21 * jy + r22 * jz,
            )
            lx, ly, lz = ax + px - bx, ay + py - by, az + pz - bz
            length = math.sqrt(lx * lx + ly * ly + lz * lz)
            nx, ny, nz = lx / length, ly / length, lz / length
            jacobian.append((nx, ny, nz, ay * nz - az * ny, az * nx - ax * nz, ax * ny - ay * nx))
            weight = (moment_at_zero + rod_mass * length) / length * gravity
            hung_x, hung_y, hung_z = hung_x + weight * ax, hung_y + weight * ay, hung_z + weight
            along.append((rod_weight - weight) * nz)
        rhs = [wrench[0], wrench[1], wrench[2] + hung_z, wrench[3] + hung_y, wrench[4] - hung_x, wrench[5]]
        # LAPACK's dgesv, as numpy.linalg.solve calls it, without numpy's per-call checks; J in C
        # order is Jᵀ in Fortran order, so nothing is copied
        *_, forces, info = dgesv(np.array(jacobian).T, rhs)
        if info > 0:
            raise np.linalg.LinAlgError(f"the leg Jacobian is singular at the pose {p}, rotation {R}")
        return forces + np.array(along)


def _dot_rows(x: Sequence[float], rows: Sequence[Sequence[float]]) -> tuple[float, float, float]:
    """``(x · rows[0], x · rows[1], x · rows[2])`` of three-vectors on Python floats (each dot
    product summed left to right, as the array arithmetic it replaces)."""
    x0, x1, x2 = x
    (a0, a1, a2), (b0, b1, b2), (c0, c1, c2) = rows
    return x0 * a0 + x1 * a1 + x2 * a2, x0 * b0 + x1 * b1 + x2 * b2, x0 * c0 + x1 * c1 + x2 * c2
