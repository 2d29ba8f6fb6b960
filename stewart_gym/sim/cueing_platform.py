"""The motion platform under a motion-cueing policy: the posture platform with its own pose
controller inside the simulator step.

A cueing policy commands a pose; a motion system's own controller makes the platform follow it
(the simulator's "inner loop", :mod:`stewart_gym.sim.pose_servo`: a prefilter and a
computed-torque tracker). The tracker reads the simulator's true pose and twist (a motion
system's own pose sensing, taken as ideal: the ``noise`` scenario perturbs what the cueing policy
observes).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from stewart_gym.models.platform_model import StewartPlatformModel
from stewart_gym.models.rotations import FloatArray, rpy_to_matrix
from stewart_gym.sim.pose_servo import CommandPrefilter, PoseCommandTracker
from stewart_gym.sim.ups_platform import UPSPlatformSim
from stewart_gym.validation import ConfigurationError, non_negative, positive


class OccupantHead:
    """The motion an occupant feels at the head, ``height`` (m) above the platform's centre of
    mass: the specific force and the angular velocity in the head (platform) frame, from the
    simulated motion, the head's acceleration the backward difference of its velocity over the
    control step ``dt`` (s), so that tilt is felt as acceleration."""

    def __init__(self, height: float, dt: float, gravity: float) -> None:
        self.height, self.dt = float(height), float(dt)
        self._gravity = float(gravity)
        self._velocity = (0.0, 0.0, 0.0)

    def reset(self) -> None:
        """At rest: the next :meth:`motion` has no acceleration to difference."""
        self._velocity = (0.0, 0.0, 0.0)

    def motion(self, state: Any, advance: bool) -> list[float]:
        """The specific force (m/s²) then the angular velocity (rad/s) at the head, head axes, six
        floats, from the platform ``state`` (position, rotation, velocity, angular velocity);
        ``advance`` False (the state of a reset) takes the acceleration as zero."""
        # on Python floats: every control step asks, and these are three-element vectors
        values = state.floats  # position, rotation by rows, velocity, angular velocity, ...
        r00, r01, r02, r10, r11, r12, r20, r21, r22, vx, vy, vz, wx, wy, wz = values[3:18]
        h = self.height
        ax, ay, az = r02 * h, r12 * h, r22 * h  # the head's arm, R [0, 0, h]
        velocity = (vx + wy * az - wz * ay, vy + wz * ax - wx * az, vz + wx * ay - wy * ax)
        if advance:
            last, dt = self._velocity, self.dt
            fx, fy = (velocity[0] - last[0]) / dt, (velocity[1] - last[1]) / dt
            fz = (velocity[2] - last[2]) / dt + self._gravity
        else:
            fx, fy, fz = 0.0, 0.0, self._gravity
        self._velocity = velocity
        columns = ((r00, r10, r20), (r01, r11, r21), (r02, r12, r22))  # Rᵀ's rows
        force = [c0 * fx + c1 * fy + c2 * fz for c0, c1, c2 in columns]
        return force + [c0 * wx + c1 * wy + c2 * wz for c0, c1, c2 in columns]


class RateCommand:
    """The ``action="rates"`` command of the cueing env (after Scheidel et al. 2024, whose PPO
    agent acts on the rates of change of the platform's acceleration and angular velocity, for
    stable exploration): ``u[:3]`` sets the jerk (``u · jerk_limit``, m/s³) and ``u[3:]`` the
    angular acceleration (``u · angular_acceleration_limit``, rad/s²), integrated per control step
    into the commanded acceleration, velocity and displacement, and angular velocity and angles
    (small angles: the rpy rates are the angular velocity). A coordinate that reaches the
    workspace box stops there, its rate and acceleration zeroed.

    With ``return_bandwidth`` ``ω > 0`` the integrators leak back to neutral, as a washout's return
    stage does: the jerk is ``u · jerk_limit - 3ω a - 3ω² v - ω³ p`` (a triple pole at ``-ω``) and
    the angular acceleration ``u · angular_acceleration_limit - 2ω θ̇ - ω² θ`` (a double pole), so
    that a zero action returns the command to neutral and white exploration noise keeps a bounded
    spread, where the pure integrators drift as ``t^2.5``.

    Parameters
    ----------
    dt
        Control step, s.
    jerk_limit, angular_acceleration_limit
        The command's jerk (m/s³) and angular acceleration (rad/s²) of ``|u| = 1``.
    workspace
        The box's half-widths: displacement (3, m), then roll, pitch, yaw (3, rad).
    return_bandwidth
        ``ω``, rad/s; 0 (the default): pure integrators.
    """

    def __init__(
        self,
        dt: float,
        jerk_limit: float,
        angular_acceleration_limit: float,
        workspace: FloatArray,
        return_bandwidth: float = 0.0,
    ) -> None:
        self.dt = positive("control_dt", dt)
        self.scale = np.array(
            [positive("jerk_limit", jerk_limit)] * 3
            + [positive("angular_acceleration_limit", angular_acceleration_limit)] * 3
        )
        self.return_bandwidth = non_negative("rates_return_bandwidth", return_bandwidth)
        self._box = np.array(workspace, dtype=float)
        self.reset()

    def reset(self) -> None:
        """At rest at neutral."""
        #: the commanded pose (6), its rates (6) and the translational acceleration (3)
        self.pose, self.rates, self.acceleration = np.zeros(6), np.zeros(6), np.zeros(3)

    def step(self, u: FloatArray) -> FloatArray:
        """Integrate one control step of the normalised ``u`` (6,); return the pose coordinates."""
        dt, change = self.dt, np.asarray(u, dtype=float) * self.scale
        w = self.return_bandwidth
        if w > 0.0:
            change[:3] -= 3.0 * w * self.acceleration + 3.0 * w**2 * self.rates[:3] + w**3 * self.pose[:3]
            change[3:] -= 2.0 * w * self.rates[3:] + w**2 * self.pose[3:]
        self.acceleration = self.acceleration + change[:3] * dt
        self.rates[:3] += self.acceleration * dt
        self.rates[3:] += change[3:] * dt
        self.pose = self.pose + self.rates * dt
        held = np.abs(self.pose) >= self._box
        if np.any(held):
            self.pose = np.clip(self.pose, -self._box, self._box)
            self.rates[held] = 0.0
            self.acceleration[held[:3]] = 0.0
        return self.pose.copy()

    def stop_at(self, pose: FloatArray) -> None:
        """Hold the command at ``pose``, at rest (the stroke guard of :class:`CueingPlatformSim`)."""
        self.pose = np.asarray(pose, dtype=float).copy()
        self.rates[:] = 0.0
        self.acceleration[:] = 0.0

    def state(self) -> FloatArray:
        """``[acceleration (3), velocity (3), angular velocity (3)]`` of the command."""
        return np.concatenate((self.acceleration, self.rates[:3], self.rates[3:]))


#: the rate command's stroke guard: a step of the integrated command that would put a leg beyond
#: this fraction of its half stroke from mid-stroke is not taken (the command stops where it was)
RATE_STROKE_GUARD = 0.9


class CueingPlatformSim(UPSPlatformSim):
    """The U-P-S platform whose command is a normalised pose (``u ∈ [-1, 1]⁶`` times the
    ``workspace`` box: displacement half-widths, m, then roll, pitch, yaw, rad; the env passes the
    task's), followed by the prefilter and the tracker at every control step (the legs are the
    ideal force legs of ``StewartPosture-v0``).

    With a :class:`RateCommand` the integrated command has a stroke guard, as a motion system's
    command limiter: a step that would take a leg past :data:`RATE_STROKE_GUARD` of its half
    stroke (the inverse kinematics of the commanded pose) is not taken, and the command stops at
    rest where it was. The workspace box alone does not keep the legs in their stroke (some of its
    corners are outside it), and integrated rates reach the box's corners.
    """

    def __init__(
        self,
        nominal: StewartPlatformModel,
        *args: Any,
        workspace: FloatArray,
        prefilter_bandwidth: float = 30.0,
        tracker_bandwidth: float = 20.0,
        rates: RateCommand | None = None,
        **kwargs: Any,
    ) -> None:
        super().__init__(nominal, *args, **kwargs)
        self.nominal = nominal
        #: the rate command of ``action="rates"`` (None: the command is the normalised pose)
        self.rates = rates
        self.prefilter = CommandPrefilter(prefilter_bandwidth, nominal.control_dt)
        self.tracker = PoseCommandTracker(nominal, tracker_bandwidth)
        self._scale = np.array(workspace, dtype=float)
        self._scale_floats = self._scale.tolist()
        #: the last command (normalised, as applied), its pose coordinates (displacement m,
        #: roll-pitch-yaw rad) and the leg forces it gave (N)
        self.last_normalized = np.zeros(6)
        self.last_command = np.zeros(6)
        self.last_forces = np.zeros(6)

    def command_pose(self, command: FloatArray) -> FloatArray:
        """The pose coordinates of a normalised command."""
        return np.asarray(command, dtype=float) * self._scale

    def stroke_use(self, pose: FloatArray) -> float:
        """The largest leg excursion from mid-stroke over half the stroke at the pose coordinates
        ``pose`` (the inverse kinematics of the nominal model; 1 is a stroke end)."""
        model = self.nominal
        lengths = model.geometry.leg_lengths(model.home_position + pose[:3], rpy_to_matrix(*pose[3:]))
        return float(np.max(model.stroke_use(lengths)))

    def reset_tracking(self, pose: FloatArray) -> None:
        """Start the prefilter at rest at ``pose`` (after the platform is placed there)."""
        self.prefilter.reset(np.asarray(pose, dtype=float))
        self.last_command = np.asarray(pose, dtype=float).copy()
        self.last_normalized = self.last_command / self._scale
        if self.rates is not None:
            self.rates.reset()

    def _forces_for(self, command: FloatArray) -> FloatArray:
        if self.rates is not None:  # the action is the rate of change; the command, the pose
            previous = self.rates.pose.copy()
            pose = self.rates.step(command)
            if self.stroke_use(pose) > RATE_STROKE_GUARD:
                self.rates.stop_at(previous)
                pose = previous
            command = pose / self._scale
        normalized = np.asarray(command, dtype=float).tolist()
        pose_floats = [c * s for c, s in zip(normalized, self._scale_floats, strict=True)]
        values = self.state.floats
        p, R, v, w = values[0:3], (values[3:6], values[6:9], values[9:12]), values[12:15], values[15:18]
        forces = self.tracker.leg_forces_of_floats(p, R, v, w, self.prefilter.desired_then_step(pose_floats))
        self.last_normalized, self.last_command = np.array(normalized), np.array(pose_floats)
        self.last_forces = forces
        # minimum(maximum(.)) in place is np.clip's arithmetic without its per-call dispatch
        normalized_forces = forces / self.nominal.force_limit
        return np.minimum(
            np.maximum(normalized_forces, -1.0, out=normalized_forces), 1.0, out=normalized_forces
        )

    def step(self, command: FloatArray, substeps: int) -> None:
        super().step(self._forces_for(command), substeps)

    def step_bare(self, command: FloatArray, physics_steps: int) -> None:
        """The benchmark's reference: the simulator's own work as :meth:`step` does it, the pose
        servo (prefilter and tracker on the platform's state read back) every control step, the
        force legs and the physics at every physics step; no observation, reward or checks."""
        substeps = self.nominal.substeps
        if physics_steps % substeps:
            raise ConfigurationError(
                f"physics_steps must be whole control steps of {substeps} physics steps, got {physics_steps}"
            )
        for _ in range(physics_steps // substeps):
            super().step(self._forces_for(command), substeps)

    def step_physics_alone(self, command: FloatArray, physics_steps: int) -> None:
        """The benchmark's second reference, the physics alone: the legs held at the forces of one
        servo step for all ``physics_steps``, so that what the env adds is measured against
        PyBullet's own work (the servo counted as the env's Python, not as the plant's)."""
        super().step_bare(self._forces_for(command), physics_steps)
