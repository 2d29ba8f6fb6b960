"""The nominal model of a U-P-S Stewart platform that a controller designer knows.

This is what ``env.unwrapped.model`` publishes: geometry, rigid-body properties, limits and time
steps. Scenarios may perturb the simulated truth (payload mass, inertia); this model stays nominal.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from stewart_gym.models.kinematics import StewartGeometry, cross_rows
from stewart_gym.models.nominal import STANDARD_GRAVITY, PlatformTiming
from stewart_gym.models.rotations import FloatArray
from stewart_gym.validation import ConfigurationError, positive, principal_inertia, step_ratio


@dataclass(frozen=True)
class LegMassProperties:
    """Mass properties of one U-P-S leg (all six legs are identical).

    The cylinder (actuator body with motor) turns with the universal joint at the base; its centre
    of mass sits ``cylinder_length / 2`` up the leg axis. The rod slides in it and ends at the
    platform's spherical joint; its centre of mass sits ``rod_length / 2`` below that joint. The
    cross of the universal joint (``yoke_mass``) turns about the first joint axis only.
    """

    cylinder_mass: float = 8.0
    cylinder_length: float = 0.7
    rod_mass: float = 3.0
    rod_length: float = 0.7
    yoke_mass: float = 0.5
    radius: float = 0.04

    def __post_init__(self) -> None:
        for name in ("cylinder_mass", "cylinder_length", "rod_mass", "rod_length", "yoke_mass"):
            positive(name, getattr(self, name))
        positive("radius", self.radius)


@dataclass(frozen=True)
class StewartPlatformModel(PlatformTiming):
    """Nominal geometry, mass properties, limits and time steps of a force-driven Stewart platform.

    The platform frame has its origin at the moving body's centre of mass (platform plus payload)
    and its axes along the principal axes of inertia; ``platform_inertia`` holds the principal
    moments in that frame, kg m^2. Forces are in N, lengths in m, times in s.
    """

    geometry: StewartGeometry
    platform_mass: float
    platform_inertia: FloatArray
    legs: LegMassProperties
    stroke: tuple[float, float]
    force_limit: float
    control_dt: float
    physics_dt: float
    gravity: float = STANDARD_GRAVITY
    home_position: FloatArray = field(default=None)  # type: ignore[assignment,arg-type]

    def __post_init__(self) -> None:
        positive("platform_mass", self.platform_mass)
        inertia = principal_inertia("platform_inertia", self.platform_inertia)
        object.__setattr__(self, "platform_inertia", inertia)
        low, high = self.stroke
        if not (0.0 < low < high and math.isfinite(high)):
            raise ConfigurationError(
                f"stroke must be (min, max) leg lengths with 0 < min < max, got {self.stroke}"
            )
        positive("force_limit", self.force_limit)
        positive("gravity", self.gravity)
        step_ratio(self.control_dt, self.physics_dt)
        home = self.geometry.home_position if self.home_position is None else self.home_position
        object.__setattr__(self, "home_position", np.asarray(home, dtype=float).copy())
        home_lengths = self.geometry.leg_lengths(self.home_position, np.eye(3))
        if np.any(home_lengths <= low) or np.any(home_lengths >= high):
            raise ConfigurationError(
                f"home pose leg lengths {np.round(home_lengths, 4)} are outside the stroke {self.stroke}"
            )

    def stroke_use(self, lengths: FloatArray) -> FloatArray:
        """Each leg's distance from mid-stroke over half the stroke (1: at an end)."""
        middle, half = self._stroke_middle_and_half()
        return np.abs(np.asarray(lengths, dtype=float) - middle) / half

    def stroke_use_of_floats(self, lengths: Sequence[float]) -> list[float]:
        """:meth:`stroke_use` of leg lengths given as Python floats (a control step's), as
        floats: the same values."""
        middle, half = self._stroke_middle_and_half()
        return [abs(length - middle) / half for length in lengths]

    def _stroke_middle_and_half(self) -> tuple[float, float]:
        low, high = self.stroke
        return 0.5 * (low + high), 0.5 * (high - low)

    @property
    def effort_limits(self) -> FloatArray:
        """Leg force of ``u = ±1`` per action channel, N."""
        return np.full(6, float(self.force_limit))

    effort_unit = "N"

    def inertia_world(self, rotation: FloatArray) -> FloatArray:
        """Platform inertia tensor about its centre of mass in world axes, ``R I Rᵀ``."""
        return (rotation * self.platform_inertia) @ rotation.T

    def leg_space_inertia(self, position: FloatArray, rotation: FloatArray) -> FloatArray:
        """Inertia the six legs see, ``J⁻ᵀ diag(m, m, m, R I Rᵀ) J⁻¹`` plus each rod's mass on the
        diagonal, kg (seed 002's ``M*``, its Eq. 9; leg inertia across the axes neglected)."""
        J_inv = np.linalg.inv(self.geometry.jacobian(position, rotation))
        M = np.zeros((6, 6))
        M[:3, :3] = self.platform_mass * np.eye(3)
        M[3:, 3:] = self.inertia_world(rotation)
        return np.asarray(J_inv.T @ M @ J_inv + self.legs.rod_mass * np.eye(6), dtype=np.float64)

    def wrench_to_leg_forces(
        self, position: FloatArray, rotation: FloatArray, wrench: FloatArray
    ) -> FloatArray:
        """Leg forces whose resultant on the platform is ``wrench`` = [force, torque about the
        centre of mass] in world axes, by solving ``Jᵀ f = wrench``."""
        J = self.geometry.jacobian(position, rotation)
        return np.asarray(np.linalg.solve(J.T, wrench), dtype=np.float64)

    def leg_gravity_wrench(self, position: FloatArray, rotation: FloatArray) -> FloatArray:
        """Wrench (world axes, about the centre of mass) that the legs' own weight puts on the
        platform through the spherical joints.

        A leg hangs between its universal joint and the platform; with no moment transmitted
        across the leg axis, the platform joint carries ``(c / l) g⊥`` with
        ``c = m_cyl l_cyl / 2 + m_rod (l - l_rod / 2)`` the leg's first mass moment about the
        universal joint and ``g⊥`` gravity's component across the leg.
        """
        return self._leg_gravity_wrench(*self.geometry.leg_parts(position, rotation)[:2])

    def _first_moments(self, lengths: FloatArray) -> FloatArray:
        """Each leg's first mass moment about its universal joint at length ``lengths``,
        ``c = m_cyl l_cyl / 2 + m_rod (l - l_rod / 2)``, kg m."""
        legs = self.legs
        return legs.cylinder_mass * legs.cylinder_length / 2 + legs.rod_mass * (lengths - legs.rod_length / 2)

    def _leg_gravity_wrench(self, arms: FloatArray, vectors: FloatArray) -> FloatArray:
        """:meth:`leg_gravity_wrench` from the joint arms ``R b_i`` and the leg vectors."""
        lengths = np.sqrt(np.add.reduce(vectors * vectors, axis=1))  # np.linalg.norm's own sum
        n = vectors / lengths[:, None]
        moment = self._first_moments(lengths)
        g = np.array([0.0, 0.0, -self.gravity])
        across = g[None, :] - (n @ g)[:, None] * n
        loads = (moment / lengths)[:, None] * across
        return np.concatenate((loads.sum(axis=0), cross_rows(arms, loads).sum(axis=0)))

    def wrench_to_leg_forces_with_legs(
        self, position: FloatArray, rotation: FloatArray, wrench: FloatArray
    ) -> FloatArray:
        """Actuator forces that put ``wrench`` on the platform once the legs' own weight is
        accounted for: the weight each leg hangs on the platform and the rod's weight that the
        actuator carries along the axis. Leg inertia is neglected."""
        parts = self.geometry.leg_parts(position, rotation)
        J = self.geometry.jacobian_of_parts(parts)
        platform_part = wrench - self._leg_gravity_wrench(*parts[:2])
        return np.linalg.solve(J.T, platform_part) + self.legs.rod_mass * self.gravity * J[:, 2]

    def gravity_leg_forces(self, position: FloatArray, rotation: FloatArray) -> FloatArray:
        """Static actuator forces that hold the platform still at a pose (platform and leg
        weights)."""
        weight = np.array([0.0, 0.0, self.platform_mass * self.gravity, 0.0, 0.0, 0.0])
        return self.wrench_to_leg_forces_with_legs(position, rotation, weight)
