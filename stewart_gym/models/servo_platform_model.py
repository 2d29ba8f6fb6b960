"""The nominal model of the 6-RSS servo platform that a controller designer knows.

``env.unwrapped.model`` of ``StewartServo-v0``: geometry, platform and leg mass properties, servo
constants, limits and time steps. Defaults are seed 000 Table 2 (platform 1.26 kg, inertia
1e-4 diag(1.705, 1.705, 3.408) kg m², r_T = 115 mm, home [0, 0, 150] mm, T = 10 ms) with standard
gravity; the paper's g = 9.85 m/s² only rescales the gravity feed-forward (0.4 % more weight) and
leaves every gain, pole and overshoot figure of the feedback-linearized loop unchanged, since the
linearization cancels gravity exactly.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from stewart_gym.models.nominal import STANDARD_GRAVITY, PlatformTiming
from stewart_gym.models.rotations import FloatArray
from stewart_gym.models.rss_kinematics import RSSGeometry
from stewart_gym.models.servo_spec import ServoSpec
from stewart_gym.validation import positive, principal_inertia, step_ratio


@dataclass(frozen=True)
class ServoLegMasses:
    """One leg: an aluminium arm (servo horn), the universal-joint cross at its tip, and a rod
    with two rod ends (M3 threaded rod and ball links of a typical build)."""

    arm_mass: float = 0.008
    cross_mass: float = 0.002
    rod_mass: float = 0.012

    def __post_init__(self) -> None:
        for name in ("arm_mass", "cross_mass", "rod_mass"):
            positive(name, getattr(self, name))


@dataclass(frozen=True)
class ServoPlatformModel(PlatformTiming):
    """Nominal model of the rotary-servo platform (SI units; platform frame at its COM)."""

    geometry: RSSGeometry = field(default_factory=RSSGeometry.seed000_hobby)
    platform_mass: float = 1.26
    platform_inertia: FloatArray = field(default_factory=lambda: 1e-4 * np.array([1.705, 1.705, 3.408]))
    legs: ServoLegMasses = field(default_factory=ServoLegMasses)
    servo: ServoSpec = field(default_factory=ServoSpec)
    ball_joint_limit: float = math.radians(40.0)
    control_dt: float = 0.01
    physics_dt: float = 0.001
    gravity: float = STANDARD_GRAVITY

    def __post_init__(self) -> None:
        positive("platform_mass", self.platform_mass)
        inertia = principal_inertia("platform_inertia", self.platform_inertia)
        object.__setattr__(self, "platform_inertia", inertia)
        positive("gravity", self.gravity)
        positive("ball_joint_limit", self.ball_joint_limit)
        step_ratio(self.control_dt, self.physics_dt)

    @property
    def home_position(self) -> FloatArray:
        return np.array(self.geometry.home_position)

    @property
    def effort_limits(self) -> FloatArray:
        """Servo torque of ``u = ±1`` in torque mode, per action channel, N m (in angle mode
        ``u = ±1`` is instead the angle target ``±servo.angle_range``)."""
        return np.full(6, float(self.servo.stall_torque))

    effort_unit = "N m"

    @property
    def arm_com_distance(self) -> float:
        """Distance of the arm's (arm plus cross) centre of mass from the shaft, m."""
        legs, h = self.legs, self.geometry.arm_length
        return (legs.arm_mass * h / 2 + legs.cross_mass * h) / (legs.arm_mass + legs.cross_mass)

    @property
    def arm_inertia(self) -> float:
        """Inertia about the servo axis of arm, cross and reflected rotor, kg m²."""
        legs, h = self.legs, self.geometry.arm_length
        return legs.arm_mass * h * h / 3.0 + legs.cross_mass * h * h + self.servo.armature

    def leg_gravity_torques(self, position: FloatArray, rotation: FloatArray) -> FloatArray:
        """Servo torques (N m) that hold the legs' own weight at a pose.

        Virtual work: the arm's weight needs ``g cos θ (m_arm+cross) c``; a uniform rod hangs half
        on each end, so half its weight acts at the arm tip (``½ m_rod g h cos θ``) and half on the
        platform joint (added as a platform wrench mapped through the Jacobian).
        """
        g = self.gravity
        geometry = self.geometry
        angles = geometry.servo_angles(position, rotation)
        legs = self.legs
        arm = (
            legs.arm_mass + legs.cross_mass
        ) * self.arm_com_distance + 0.5 * legs.rod_mass * geometry.arm_length
        rotated = geometry.platform_points @ np.asarray(rotation, float).T
        half_rod = 0.5 * legs.rod_mass * g
        wrench = np.concatenate(
            ([0.0, 0.0, 6 * half_rod], half_rod * np.cross(rotated, [0.0, 0.0, 1.0]).sum(0))
        )
        return g * arm * np.cos(angles) + geometry.wrench_to_servo_torques(position, rotation, wrench)

    def gravity_servo_torques(self, position: FloatArray, rotation: FloatArray) -> FloatArray:
        """Static servo torques (N m) that hold platform and legs still at a pose."""
        weight = np.array([0.0, 0.0, self.platform_mass * self.gravity, 0.0, 0.0, 0.0])
        platform = self.geometry.wrench_to_servo_torques(position, rotation, weight)
        return platform + self.leg_gravity_torques(position, rotation)
