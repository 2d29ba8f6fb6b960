"""Kinematics of the 6-RSS rotary-servo Stewart platform (pure numpy).

Six servos on the base swing arms of length ``h`` in vertical planes; a rod of fixed length ``s``
joins each arm tip (universal joint) to a platform joint (ball joint). This is the machine of
seed 000 (§1: "6 rotary servos ... 6 fixed length bars").

Conventions (those of :mod:`stewart_gym.models.kinematics`)
------------------------------------------------------------
- Servo ``i`` turns about the horizontal axis ``k_i = d_i × e_z`` through its shaft point ``a_i``
  (base = world frame). At servo angle ``θ_i = 0`` its arm points along the horizontal unit
  vector ``d_i``; the arm tip is ``c_i(θ) = a_i + h (cos θ d_i + sin θ e_z)``, so a positive angle
  lifts the tip.
- The platform point ``b_i`` is given in the platform frame; a pose is ``(p, R)`` and the vector
  from the shaft to the platform joint is ``L_i = p + R b_i - a_i``, computed by the shared
  :class:`~stewart_gym.models.kinematics.StewartGeometry` (its "base points" are the shafts).
- A twist is ``[v; ω]``, both world axes, ``v`` of the platform reference point.

Inverse kinematics is closed form: ``|L_i - h u_i(θ)|² = s²`` is ``f cos θ + g sin θ = e`` with
``e = |L|² + h² - s²``, ``f = 2h d·L``, ``g = 2h e_z·L``; the branch ``θ = atan2(g, f) - acos(e/ρ)``,
``ρ = √(f² + g²)``, is the one that holds the arm near horizontal at home (elbow out). No solution
(``|e| > ρ``) means the pose is out of reach.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

from stewart_gym.models.kinematics import ForwardKinematicsError, StewartGeometry, cross_rows
from stewart_gym.models.rotations import FloatArray, so3_exp
from stewart_gym.validation import ConfigurationError

__all__ = ["RSSGeometry", "ReachError"]

_E_Z = np.array([0.0, 0.0, 1.0])
_FK_MAX_CONDITION = 1e8


class ReachError(ValueError):
    """A platform pose that the arms and rods cannot reach (no inverse-kinematics solution)."""


class RSSGeometry:
    """Layout of a 6-RSS platform and its kinematics.

    Parameters
    ----------
    servo_points : array_like, shape (6, 3)
        Servo shaft centres ``a_i`` (world), m.
    arm_directions : array_like, shape (6, 3)
        Horizontal unit vectors ``d_i`` along each arm at ``θ = 0``.
    platform_points : array_like, shape (6, 3)
        Platform ball-joint centres ``b_i`` (platform frame), m.
    arm_length, rod_length : float
        ``h`` and ``s``, m.
    home_position : array_like, shape (3,)
        Platform position at home (identity rotation), m.

    Raises
    ------
    ValueError
        Naming the parameter: wrong shape, non-finite, non-unit or non-horizontal arm directions,
        non-positive lengths, or a home pose out of reach.
    """

    def __init__(
        self,
        servo_points: ArrayLike,
        arm_directions: ArrayLike,
        platform_points: ArrayLike,
        arm_length: float,
        rod_length: float,
        home_position: ArrayLike,
    ) -> None:
        home = np.array(home_position, dtype=float)
        self.stewart = StewartGeometry(servo_points, platform_points, home)
        d = np.array(arm_directions, dtype=float)
        if d.shape != (6, 3) or not np.all(np.isfinite(d)):
            raise ConfigurationError(f"arm_directions must be a finite (6, 3) array, got shape {d.shape}")
        if np.abs(np.linalg.norm(d, axis=1) - 1.0).max() > 1e-9 or np.abs(d[:, 2]).max() > 1e-9:
            raise ConfigurationError("arm_directions must be horizontal unit vectors")
        for name, value in (("arm_length", arm_length), ("rod_length", rod_length)):
            if not (math.isfinite(value) and value > 0.0):
                raise ConfigurationError(f"{name} must be positive and finite, got {value}")
        self.arm_directions = d
        self.servo_axes = cross_rows(d, np.tile(_E_Z, (6, 1)))
        self.arm_length = float(arm_length)
        self.rod_length = float(rod_length)
        self.home_angles = self.servo_angles(home, np.eye(3))

    # ------------------------------------------------------------------ presets
    @classmethod
    def seed000_hobby(
        cls,
        platform_radius: float = 0.115,
        home_height: float = 0.150,
        servo_radius: float = 0.100,
        arm_length: float = 0.030,
        base_pair_angle_deg: float = 20.0,
        platform_pair_angle_deg: float = 10.0,
    ) -> RSSGeometry:
        """Seed 000 Table 2 platform (radius 115 mm, home height 150 mm) on a hobby-servo base.

        Servo shafts at 100 mm radius in pairs 20° apart centred at 0°, 120°, 240°; platform joints
        in pairs 10° apart centred at 60°, 180°, 300° (the symmetric layout of
        :meth:`StewartGeometry.symmetric`); 30 mm arms (a long MG996R horn) pointing tangentially
        toward their rod's platform joint; the rod length (159.6 mm by default) makes the arms
        horizontal at home. Of the layouts we scanned this one has the best-conditioned home
        Jacobian (condition number 26; a 40°/20° layout gives 69, with a third of the yaw
        authority). Paper figures: r_T and the home height; the rest is our choice of a
        typical desk-size build.
        """
        layout = StewartGeometry.symmetric(
            servo_radius,
            platform_radius,
            math.radians(base_pair_angle_deg),
            math.radians(platform_pair_angle_deg),
            home_height,
        )
        a, b = np.array(layout.base_points), np.array(layout.platform_points)
        angles = np.arctan2(a[:, 1], a[:, 0])
        tangent = np.column_stack((-np.sin(angles), np.cos(angles), np.zeros(6)))
        # each arm points along the tangent toward its platform joint
        sign = np.sign(np.einsum("ij,ij->i", b - a, tangent))
        d = tangent * sign[:, None]
        tips = a + arm_length * d
        home = np.array([0.0, 0.0, home_height])
        rod = float(np.linalg.norm(home + b[0] - tips[0]))
        return cls(a, d, b, arm_length, rod, home)

    # ------------------------------------------------------------------ properties
    @property
    def servo_points(self) -> FloatArray:
        return self.stewart.base_points

    @property
    def platform_points(self) -> FloatArray:
        return self.stewart.platform_points

    @property
    def home_position(self) -> FloatArray:
        return self.stewart.home_position

    def __reduce__(self) -> tuple[type[RSSGeometry], tuple]:
        return type(self), (
            self.servo_points,
            self.arm_directions,
            self.platform_points,
            self.arm_length,
            self.rod_length,
            self.home_position,
        )

    # ------------------------------------------------------------------ inverse kinematics
    def arm_tips(self, angles: ArrayLike) -> FloatArray:
        """Arm-tip (universal joint) centres for servo angles ``angles`` (rad), shape (6, 3)."""
        theta = np.asarray(angles, dtype=float)
        h = self.arm_length
        return (
            self.servo_points
            + h * np.cos(theta)[:, None] * self.arm_directions
            + h * np.sin(theta)[:, None] * _E_Z
        )

    def _angles_unchecked(self, legs: FloatArray) -> tuple[FloatArray, FloatArray]:
        h, s = self.arm_length, self.rod_length
        e = np.einsum("ij,ij->i", legs, legs) + h * h - s * s
        f = 2.0 * h * np.einsum("ij,ij->i", legs, self.arm_directions)
        g = 2.0 * h * legs[:, 2]
        rho = np.sqrt(f * f + g * g)
        ratio = e / rho
        return np.arctan2(g, f) - np.arccos(np.clip(ratio, -1.0, 1.0)), ratio

    def servo_angles(self, position: ArrayLike, rotation: ArrayLike) -> FloatArray:
        """Closed-form inverse kinematics: the six servo angles (rad) of a pose.

        Raises
        ------
        ReachError
            When a rod cannot reach its platform joint from any arm angle (names the servos).
        """
        legs = self.stewart.leg_vectors(position, rotation)
        angles, ratio = self._angles_unchecked(legs)
        bad = np.flatnonzero(~(np.abs(ratio) <= 1.0))
        if bad.size:
            raise ReachError(
                f"pose out of reach: servo(s) {bad.tolist()} cannot reach their platform joint "
                f"(|e|/rho = {np.round(np.abs(ratio[bad]), 4).tolist()} > 1)"
            )
        return (angles + math.pi) % (2.0 * math.pi) - math.pi

    def rod_vectors(self, position: ArrayLike, rotation: ArrayLike, angles: ArrayLike) -> FloatArray:
        """Vectors from each arm tip to its platform joint, world axes, shape (6, 3)."""
        p, R = np.asarray(position, float), np.asarray(rotation, float)
        return p + self.platform_points @ R.T - self.arm_tips(angles)

    def _jacobians(
        self, position: FloatArray, rotation: FloatArray, angles: FloatArray
    ) -> tuple[FloatArray, FloatArray]:
        rods = self.rod_vectors(position, rotation, angles)
        n = rods / np.linalg.norm(rods, axis=1)[:, None]
        rotated = self.platform_points @ rotation.T
        rod_jacobian = np.concatenate((n, cross_rows(rotated, n)), axis=1)
        tangent = -np.sin(angles)[:, None] * self.arm_directions + np.cos(angles)[:, None] * _E_Z
        lever = self.arm_length * np.einsum("ij,ij->i", n, tangent)
        return rod_jacobian, lever

    def rod_jacobian(self, position: ArrayLike, rotation: ArrayLike) -> FloatArray:
        """Rows ``[n_iᵀ, ((R b_i) × n_i)ᵀ]`` (seed 000 Eq. 6 with the arm tips as base points).

        ``J_rodᵀ f`` is the wrench on the platform of axial rod forces ``f`` (N, pushing).
        """
        p, R = np.asarray(position, float), np.asarray(rotation, float)
        return self._jacobians(p, R, self.servo_angles(p, R))[0]

    def lever_arms(self, position: ArrayLike, rotation: ArrayLike) -> FloatArray:
        """``h n_i·u'_i(θ_i)`` (m): servo torque per unit rod force, ``τ_i = lever_i f_i``."""
        p, R = np.asarray(position, float), np.asarray(rotation, float)
        return self._jacobians(p, R, self.servo_angles(p, R))[1]

    def jacobian(self, position: ArrayLike, rotation: ArrayLike) -> FloatArray:
        """Servo Jacobian ``θ̇ = J [v; ω]``: ``J = diag(1/lever) J_rod``, shape (6, 6).

        Its transpose maps servo torques to the platform wrench, ``w = Jᵀ τ`` (massless legs).
        """
        p, R = np.asarray(position, float), np.asarray(rotation, float)
        rod_jacobian, lever = self._jacobians(p, R, self.servo_angles(p, R))
        return rod_jacobian / lever[:, None]

    def wrench_to_servo_torques(
        self, position: ArrayLike, rotation: ArrayLike, wrench: ArrayLike
    ) -> FloatArray:
        """Servo torques (N m) that put ``wrench`` = [force; torque] (world, N and N m, about the
        platform reference point) on the platform: rod forces ``f = J_rod⁻ᵀ w``, then
        ``τ_i = lever_i f_i``."""
        p, R = np.asarray(position, float), np.asarray(rotation, float)
        rod_jacobian, lever = self._jacobians(p, R, self.servo_angles(p, R))
        return lever * np.linalg.solve(rod_jacobian.T, np.asarray(wrench, dtype=float))

    # ------------------------------------------------------------------ forward kinematics
    def forward_kinematics(
        self,
        angles: ArrayLike,
        initial_position: ArrayLike | None = None,
        initial_rotation: ArrayLike | None = None,
        *,
        tol: float = 1e-12,
        max_iterations: int = 50,
    ) -> tuple[FloatArray, FloatArray]:
        """Platform pose with the given servo angles, Newton–Raphson on SO(3).

        Each step solves ``J Δ = θ_target - θ(p, R)``, then ``p += Δ[:3]``, ``R = exp(Δ[3:]) R``
        (the convention of :meth:`StewartGeometry.forward_kinematics`); warm-start it from the
        previous pose in a control loop. Raises :class:`ForwardKinematicsError` when it does not
        converge, meets an unreachable pose or an ill-conditioned Jacobian (condition > 1e8).
        """
        target = np.asarray(angles, dtype=float)
        if target.shape != (6,) or not np.all(np.isfinite(target)):
            raise ValueError(f"angles must be 6 finite servo angles, got {target}")
        p = np.array(self.home_position if initial_position is None else initial_position, dtype=float)
        R = np.eye(3) if initial_rotation is None else np.array(initial_rotation, dtype=float)
        residual = math.inf
        current, ratio = self._angles_unchecked(p + self.platform_points @ R.T - self.servo_points)
        if not np.all(np.abs(ratio) <= 1.0):
            raise ForwardKinematicsError("forward kinematics: the initial guess is out of reach")
        for _ in range(max_iterations + 1):
            error = (target - current + math.pi) % (2.0 * math.pi) - math.pi
            residual = float(np.abs(error).max())
            if residual <= tol:
                return p, 1.5 * R - 0.5 * (R @ R.T @ R)
            rod_jacobian, lever = self._jacobians(p, R, current)
            J = rod_jacobian / lever[:, None]
            if not np.linalg.cond(J) < _FK_MAX_CONDITION:
                raise ForwardKinematicsError("forward kinematics met a singular servo Jacobian")
            step = np.linalg.solve(J, error)
            for _ in range(30):  # backtrack while a step leaves the reachable workspace
                p_new, R_new = p + step[:3], so3_exp(step[3:]) @ R
                angles, ratio = self._angles_unchecked(
                    p_new + self.platform_points @ R_new.T - self.servo_points
                )
                if np.all(np.abs(ratio) <= 1.0):
                    break
                step = 0.5 * step
            else:
                raise ForwardKinematicsError("forward kinematics left the reachable workspace")
            p, R, current = p_new, R_new, angles
        raise ForwardKinematicsError(f"forward kinematics did not converge: residual {residual:.3g} rad")
