"""PyBullet simulation of the 6-RSS servo platform (R-U-S legs closed on a free platform).

Conventions of :mod:`stewart_gym.sim.ups_platform`: one client per sim, URDF written to a temporary
folder and loaded once, velocity motors off, damping zeroed, loops closed by point-to-point
constraints with pivots in the links' centre-of-mass frames, state read once per control step.
The servo torques come from :class:`~stewart_gym.actuators.servo.ServoActuator`, evaluated every
physics step from the servo angles and rates (its torque–speed envelope and position loop need
them).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from stewart_gym.actuators.servo import ServoActuator
from stewart_gym.models.rotations import FloatArray, matrix_to_quaternion, rot_z, so3_exp, wxyz_to_xyzw
from stewart_gym.models.servo_platform_model import ServoPlatformModel
from stewart_gym.sim.bullet_sim import BulletSim
from stewart_gym.sim.quiet import pybullet
from stewart_gym.sim.rss_urdf import servo_frames, servo_legs_urdf, servo_platform_urdf, universal_frames


@dataclass
class ServoSimSnapshot:
    bullet_state: int
    actuator_state: FloatArray
    external_wrench: FloatArray
    torques: FloatArray


class RSSPlatformSim(BulletSim):
    """A closed-chain 6-RSS platform in its own PyBullet client.

    Parameters
    ----------
    model
        Nominal model whose geometry and leg masses build the scene.
    actuator
        The six servos.
    platform_mass, platform_inertia
        Simulated truth of the moving body (default: nominal).
    solver_iterations
        Constraint-solver iterations per physics step.
    gui
        Open the PyBullet GUI.
    """

    def __init__(
        self,
        model: ServoPlatformModel,
        actuator: ServoActuator,
        *,
        platform_mass: float | None = None,
        platform_inertia: FloatArray | None = None,
        solver_iterations: int = 50,
        gui: bool = False,
    ) -> None:
        super().__init__(
            physics_dt=model.physics_dt, gravity=model.gravity, solver_iterations=solver_iterations, gui=gui
        )
        self.model = model
        self.actuator = actuator
        c = self.client
        self._legs = self.load_urdf_text(servo_legs_urdf(model), fixed_base=True, name="servo_legs.urdf")
        self._platform = self.load_urdf_text(
            servo_platform_urdf(model), fixed_base=False, name="servo_platform.urdf"
        )
        self._servos = [3 * i for i in range(6)]
        self._all_joints = list(range(18))
        self.free_joints(self._legs, self._all_joints)
        self.free_joints(self._platform, [])
        rod = model.geometry.rod_length
        for i, b in enumerate(model.geometry.platform_points):
            c.createConstraint(
                self._legs,
                3 * i + 2,
                self._platform,
                -1,
                pybullet.JOINT_POINT2POINT,
                [0.0, 0.0, 0.0],
                [0.0, 0.0, rod / 2.0],  # the rod end, in the rod's COM frame
                b.tolist(),
            )
        self._set_motors = c.setJointMotorControlArray
        self._step_physics = c.stepSimulation
        self._joint_states = c.getJointStates
        self._base_pose = c.getBasePositionAndOrientation
        self._base_velocity = c.getBaseVelocity
        self._quaternion_matrix = c.getMatrixFromQuaternion
        self._servo_frames = servo_frames(model)
        self._universal = universal_frames(model)
        self._wrench = np.zeros(6)
        self._torques = np.zeros(6)
        self.set_mass_properties(
            model.platform_mass if platform_mass is None else platform_mass,
            model.platform_inertia if platform_inertia is None else platform_inertia,
        )
        self.reset(model.home_position, np.eye(3))

    # ----------------------------------------------------------------- state setting
    def set_mass_properties(self, mass: float, inertia: FloatArray) -> None:
        """Change the simulated truth of the moving body (payload scenarios)."""
        inertia = np.asarray(inertia, dtype=float)
        if not (np.isfinite(mass) and mass > 0.0):
            raise ValueError(f"platform mass must be positive, got {mass}")
        if inertia.shape != (3,) or np.any(inertia <= 0) or 2 * inertia.max() > inertia.sum():
            raise ValueError(f"platform inertia must be 3 valid principal moments, got {inertia}")
        self.client.changeDynamics(
            self._platform, -1, mass=float(mass), localInertiaDiagonal=inertia.tolist()
        )

    def _arm_rotations(self, angles: FloatArray) -> FloatArray:
        return np.stack([frame @ rot_z(a) for frame, a in zip(self._servo_frames, angles, strict=True)])

    def joint_angles(self, position: FloatArray, rotation: FloatArray) -> FloatArray:
        """Servo and universal-joint angles (6, 3) of a pose (raises ``ReachError`` out of reach)."""
        geometry = self.model.geometry
        servo = geometry.servo_angles(position, rotation)
        rods = geometry.rod_vectors(position, rotation, servo)
        n = rods / np.linalg.norm(rods, axis=1)[:, None]
        arms = self._arm_rotations(servo)
        # local direction = Rx(u1) Ry(u2) e_z = [sin u2, -sin u1 cos u2, cos u1 cos u2]
        local = np.einsum("kji,kj->ki", arms @ self._universal, n)
        u2 = np.arcsin(np.clip(local[:, 0], -1.0, 1.0))
        u1 = np.arctan2(-local[:, 1], local[:, 2])
        return np.column_stack((servo, u1, u2))

    def reset(
        self,
        position: FloatArray,
        rotation: FloatArray,
        velocity: FloatArray | None = None,
        angular_velocity: FloatArray | None = None,
    ) -> None:
        """Put the platform at a pose and twist with the legs on it (loop closed exactly)."""
        c = self.client
        position = np.asarray(position, dtype=float)
        rotation = np.asarray(rotation, dtype=float)
        v = np.zeros(3) if velocity is None else np.asarray(velocity, dtype=float)
        w = np.zeros(3) if angular_velocity is None else np.asarray(angular_velocity, dtype=float)
        joints = self.joint_angles(position, rotation)
        h = 1e-7  # joint rates by a central difference of the closed-form inverse kinematics
        ahead = self.joint_angles(position + h * v, so3_exp(h * w) @ rotation)
        behind = self.joint_angles(position - h * v, so3_exp(-h * w) @ rotation)
        rates = (ahead - behind) / (2 * h)
        for i in range(6):
            for k in range(3):
                c.resetJointState(self._legs, 3 * i + k, joints[i, k], rates[i, k])
        c.resetBasePositionAndOrientation(
            self._platform, position.tolist(), wxyz_to_xyzw(matrix_to_quaternion(rotation))
        )
        c.resetBaseVelocity(self._platform, v.tolist(), w.tolist())
        self._wrench = np.zeros(6)
        self.actuator.reset()
        self._torques = np.zeros(6)
        self._read_state()

    def set_external_wrench(self, force: FloatArray, torque: FloatArray) -> None:
        """Force (N) and torque (N m), world axes, at the platform's COM, every physics step."""
        self._wrench = np.concatenate((np.asarray(force, float), np.asarray(torque, float)))

    # ----------------------------------------------------------------- stepping
    def step(self, command: FloatArray, substeps: int) -> None:
        """Latch a normalised command and advance ``substeps`` physics steps."""
        c = self.client
        actuator = self.actuator
        actuator.set_command(command)
        legs, servos, control = self._legs, self._servos, pybullet.TORQUE_CONTROL
        set_motors, step_physics, joint_states = self._set_motors, self._step_physics, self._joint_states
        wrench = self._wrench
        apply_load = bool(np.any(wrench))
        force, torque = wrench[:3].tolist(), wrench[3:].tolist()
        angles, rates = self._servo_angles, self._servo_rates
        torques = self._torques
        for k in range(substeps):
            if k:
                states = joint_states(legs, servos)
                angles = np.array([s[0] for s in states])
                rates = np.array([s[1] for s in states])
            torques = actuator.step(self.physics_dt, angles, rates)
            set_motors(legs, servos, control, forces=torques.tolist())
            if apply_load:
                position = c.getBasePositionAndOrientation(self._platform)[0]
                c.applyExternalForce(self._platform, -1, force, position, pybullet.WORLD_FRAME)
                c.applyExternalTorque(self._platform, -1, torque, pybullet.WORLD_FRAME)
            step_physics()
        self._torques = np.array(torques, dtype=float)
        self._read_state()

    def step_bare(self, command: np.ndarray, physics_steps: int) -> None:
        """Reference time for benchmarks: constant servo torques ``command × stall torque`` sent
        and the physics stepped, with no state read-back or actuator model."""
        torques = (self.actuator.spec.stall_torque * np.asarray(command, dtype=float)).tolist()
        legs, servos, control = self._legs, self._servos, pybullet.TORQUE_CONTROL
        set_motors, step_physics = self._set_motors, self._step_physics
        for _ in range(physics_steps):
            set_motors(legs, servos, control, forces=torques)
            step_physics()
        self._read_state()

    def _read_state(self) -> None:
        states = self._joint_states(self._legs, self._all_joints)
        q = np.array([s[0] for s in states]).reshape(6, 3)
        self._joint_positions = q
        self._servo_angles = q[:, 0].copy()
        self._servo_rates = np.array([states[k][1] for k in self._servos])
        position, orientation = self._base_pose(self._platform)
        velocity, angular_velocity = self._base_velocity(self._platform)
        self._position = np.array(position)
        self._rotation = np.array(self._quaternion_matrix(orientation)).reshape(3, 3)
        self._velocity = np.array(velocity)
        self._angular_velocity = np.array(angular_velocity)

    # ----------------------------------------------------------------- accessors
    def servo_angles(self) -> FloatArray:
        """Servo angles, rad (what the servo potentiometers read)."""
        return self._servo_angles.copy()

    def servo_rates(self) -> FloatArray:
        """Servo angular rates, rad/s."""
        return self._servo_rates.copy()

    def servo_torques(self) -> FloatArray:
        """Torques the servos applied during the last physics step, N m."""
        return self._torques.copy()

    def platform_pose(self) -> tuple[FloatArray, FloatArray]:
        """Platform COM position (m, world) and rotation matrix (body to world)."""
        return self._position.copy(), self._rotation.copy()

    def platform_twist(self) -> tuple[FloatArray, FloatArray]:
        """Platform linear (m/s) and angular (rad/s) velocity, world axes."""
        return self._velocity.copy(), self._angular_velocity.copy()

    def rod_ends(self) -> FloatArray:
        """World position of each rod's platform end from the leg chain's joint angles, (6, 3)."""
        q = self._joint_positions
        geometry = self.model.geometry
        tips = geometry.arm_tips(q[:, 0])
        sines, cosines = np.sin(q[:, 1:]), np.cos(q[:, 1:])
        local = np.column_stack((sines[:, 1], -sines[:, 0] * cosines[:, 1], cosines[:, 0] * cosines[:, 1]))
        frames = self._arm_rotations(q[:, 0]) @ self._universal
        return tips + geometry.rod_length * (frames @ local[:, :, None])[:, :, 0]

    def loop_closure_gaps(self) -> FloatArray:
        """Distance between each rod end and its platform ball joint, m (zero for a closed loop)."""
        joints = self._position + self.model.geometry.platform_points @ self._rotation.T
        return np.linalg.norm(self.rod_ends() - joints, axis=1)

    # ----------------------------------------------------------------- snapshots, rendering
    def save_state(self) -> ServoSimSnapshot:
        """Snapshot of the whole simulation; release it with :meth:`discard_state`."""
        return ServoSimSnapshot(
            self.client.saveState(), self.actuator.get_state(), self._wrench.copy(), self._torques.copy()
        )

    def restore_state(self, snapshot: ServoSimSnapshot) -> None:
        """Return to a snapshot taken by :meth:`save_state`."""
        self.client.restoreState(stateId=snapshot.bullet_state)
        self.actuator.set_state(snapshot.actuator_state)
        self._wrench = snapshot.external_wrench.copy()
        self._torques = snapshot.torques.copy()
        self._read_state()

    def discard_state(self, snapshot: ServoSimSnapshot) -> None:
        """Free the PyBullet memory held by a snapshot."""
        self.client.removeState(snapshot.bullet_state)

    def render_rgb(self, width: int = 320, height: int = 240) -> np.ndarray:
        """RGB image from PyBullet's software renderer, uint8 (H, W, 3)."""
        target = self.model.home_position * np.array([1.0, 1.0, 0.5])
        return self.render_camera(target, 0.6, width=width, height=height, near=0.01, far=5.0)
