"""PyBullet simulation of a U-P-S Stewart platform with actuated prismatic legs.

Each leg is a chain universal joint (two revolutes) then prismatic joint, rooted at a base point;
the chain's last link is pinned to the free platform body by a point-to-point constraint, which
plays the spherical joint. U-P-S legs have no free spin about their own axis, so the closed
mechanism has exactly six degrees of freedom. The prismatic joint variable is the leg length.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from stewart_gym.actuators.base import LegActuator
from stewart_gym.models.platform_model import StewartPlatformModel
from stewart_gym.models.rotations import FloatArray, matrix_to_quaternion, so3_exp, wxyz_to_xyzw
from stewart_gym.sim.bullet_sim import BulletSim
from stewart_gym.sim.quiet import pybullet
from stewart_gym.sim.urdf_builder import leg_home_frames, legs_urdf, platform_urdf


@dataclass
class SimSnapshot:
    """A saved simulator state: PyBullet's own plus the Python-side actuator and load state."""

    bullet_state: int
    actuator_state: FloatArray
    external_wrench: FloatArray
    leg_forces: FloatArray


class UPSPlatformSim(BulletSim):
    """A closed-chain U-P-S platform in its own PyBullet client.

    Parameters
    ----------
    model
        Nominal model whose geometry and leg masses build the scene.
    actuator
        Leg actuator turning normalised commands into axial forces at the physics rate.
    platform_mass, platform_inertia
        Simulated truth of the moving body (default: the model's nominal values).
    solver_iterations
        PyBullet constraint-solver iterations per physics step.
    gui
        Open the PyBullet GUI instead of the headless DIRECT server.
    """

    def __init__(
        self,
        model: StewartPlatformModel,
        actuator: LegActuator,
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
        self._legs = self.load_urdf_text(legs_urdf(model), fixed_base=True, name="legs.urdf")
        self._platform = self.load_urdf_text(platform_urdf(model), fixed_base=False, name="platform.urdf")
        self._u1 = [3 * i for i in range(6)]
        self._u2 = [3 * i + 1 for i in range(6)]
        self._slides = [3 * i + 2 for i in range(6)]
        all_joints = list(range(18))
        self.free_joints(self._legs, all_joints)
        self.free_joints(self._platform, [])
        rod_pivot = [0.0, 0.0, model.legs.rod_length / 2.0]  # joint centre in the rod's COM frame
        for slide, b in zip(self._slides, model.geometry.platform_points, strict=True):
            c.createConstraint(
                self._legs,
                slide,
                self._platform,
                -1,
                pybullet.JOINT_POINT2POINT,
                [0.0, 0.0, 0.0],
                rod_pivot,
                b.tolist(),
            )
        # Bound client calls, looked up once: the client's attribute lookup costs more than the
        # cheaper calls themselves.
        self._set_motors = c.setJointMotorControlArray
        self._step_physics = c.stepSimulation
        self._joint_states = c.getJointStates
        self._base_pose = c.getBasePositionAndOrientation
        self._base_velocity = c.getBaseVelocity
        self._quaternion_matrix = c.getMatrixFromQuaternion
        self._frames = leg_home_frames(model)
        self._base_points = np.array(model.geometry.base_points)
        self._platform_points = np.array(model.geometry.platform_points)
        self._all_joints = all_joints
        self._wrench = np.zeros(6)
        self._forces = np.zeros(6)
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

    def leg_joint_angles(self, position: FloatArray, rotation: FloatArray) -> FloatArray:
        """Universal-joint angles (6, 2) and leg lengths (6,) of a platform pose, stacked (6, 3)."""
        vectors = self.model.geometry.leg_vectors(position, rotation)
        lengths = np.linalg.norm(vectors, axis=1)
        local = np.einsum("kji,kj->ki", self._frames, vectors / lengths[:, None])
        # local direction = Rx(u1) Ry(u2) e_z = [sin u2, -sin u1 cos u2, cos u1 cos u2]
        u2 = np.arcsin(np.clip(local[:, 0], -1.0, 1.0))
        u1 = np.arctan2(-local[:, 1], local[:, 2])
        return np.column_stack((u1, u2, lengths))

    def reset(
        self,
        position: FloatArray,
        rotation: FloatArray,
        velocity: FloatArray | None = None,
        angular_velocity: FloatArray | None = None,
    ) -> None:
        """Put the platform at a pose and twist, with the legs on it (loop closed exactly)."""
        c = self.client
        position = np.asarray(position, dtype=float)
        rotation = np.asarray(rotation, dtype=float)
        v = np.zeros(3) if velocity is None else np.asarray(velocity, dtype=float)
        w = np.zeros(3) if angular_velocity is None else np.asarray(angular_velocity, dtype=float)
        joints = self.leg_joint_angles(position, rotation)
        h = 1e-6  # joint rates by a central difference of the closed-form inverse kinematics
        ahead = self.leg_joint_angles(position + h * v, so3_exp(h * w) @ rotation)
        behind = self.leg_joint_angles(position - h * v, so3_exp(-h * w) @ rotation)
        rates = (ahead - behind) / (2 * h)
        for i in range(6):
            for k, joint in enumerate((self._u1[i], self._u2[i], self._slides[i])):
                c.resetJointState(self._legs, joint, joints[i, k], rates[i, k])
        c.resetBasePositionAndOrientation(
            self._platform, position.tolist(), wxyz_to_xyzw(matrix_to_quaternion(rotation))
        )
        c.resetBaseVelocity(self._platform, v.tolist(), w.tolist())
        self._wrench = np.zeros(6)
        self.actuator.reset()
        self._forces = np.zeros(6)
        self._read_state()

    def set_external_wrench(self, force: FloatArray, torque: FloatArray) -> None:
        """Force (N) and torque (N m), world axes, at the platform's centre of mass, applied every
        physics step until changed."""
        self._wrench = np.concatenate((np.asarray(force, float), np.asarray(torque, float)))

    # ----------------------------------------------------------------- stepping
    def step(self, command: FloatArray, substeps: int) -> None:
        """Latch a normalised command and advance ``substeps`` physics steps."""
        c = self.client
        actuator = self.actuator
        actuator.set_command(command)
        legs, slides, control = self._legs, self._slides, pybullet.TORQUE_CONTROL
        set_motors, step_physics = self._set_motors, self._step_physics
        wrench = self._wrench
        apply_load = bool(np.any(wrench))
        force, torque = wrench[:3].tolist(), wrench[3:].tolist()
        lengths, rates = self._lengths, self._rates
        needs_state = actuator.needs_leg_state
        if actuator.holds_force and not apply_load:
            forces = actuator.step(self.physics_dt, lengths, rates)
            force_list = forces.tolist()
            for _ in range(substeps):
                set_motors(legs, slides, control, forces=force_list)
                step_physics()
            self._forces = np.array(forces, dtype=float)
            self._read_state()
            return
        for _ in range(substeps):
            if needs_state:
                states = c.getJointStates(legs, slides)
                lengths = np.array([s[0] for s in states])
                rates = np.array([s[1] for s in states])
            forces = actuator.step(self.physics_dt, lengths, rates)
            set_motors(legs, slides, control, forces=forces.tolist())
            if apply_load:
                position = c.getBasePositionAndOrientation(self._platform)[0]
                c.applyExternalForce(self._platform, -1, force, position, pybullet.WORLD_FRAME)
                c.applyExternalTorque(self._platform, -1, torque, pybullet.WORLD_FRAME)
            step_physics()
        self._forces = np.array(forces, dtype=float)
        self._read_state()

    def step_bare(self, command: np.ndarray, physics_steps: int) -> None:
        """The least work any controller of this scene needs: a constant force command sent and
        the physics stepped, with no state read-back. The benchmark's reference time."""
        forces = (self.actuator.force_limit * np.asarray(command, dtype=float)).tolist()
        legs, slides, control = self._legs, self._slides, pybullet.TORQUE_CONTROL
        set_motors, step_physics = self._set_motors, self._step_physics
        for _ in range(physics_steps):
            set_motors(legs, slides, control, forces=forces)
            step_physics()
        self._read_state()

    def _read_state(self) -> None:
        states = self._joint_states(self._legs, self._all_joints)
        q = np.array([s[0] for s in states]).reshape(6, 3)
        self._joint_positions = q
        self._lengths = q[:, 2].copy()
        self._rates = np.array([states[k][1] for k in self._slides])
        position, orientation = self._base_pose(self._platform)
        velocity, angular_velocity = self._base_velocity(self._platform)
        self._position = np.array(position)
        self._rotation = np.array(self._quaternion_matrix(orientation)).reshape(3, 3)
        self._velocity = np.array(velocity)
        self._angular_velocity = np.array(angular_velocity)

    # ----------------------------------------------------------------- accessors
    def leg_lengths(self) -> FloatArray:
        """Prismatic joint positions, m (what a leg's length sensor reads)."""
        return self._lengths.copy()

    def leg_rates(self) -> FloatArray:
        """Prismatic joint velocities, m/s."""
        return self._rates.copy()

    def leg_forces(self) -> FloatArray:
        """Axial forces the actuators applied during the last physics step, N."""
        return self._forces.copy()

    def platform_pose(self) -> tuple[FloatArray, FloatArray]:
        """Platform centre-of-mass position (m, world) and rotation matrix (body to world)."""
        return self._position.copy(), self._rotation.copy()

    def platform_twist(self) -> tuple[FloatArray, FloatArray]:
        """Platform linear velocity (m/s) and angular velocity (rad/s), both in world axes."""
        return self._velocity.copy(), self._angular_velocity.copy()

    def loop_closure_gaps(self) -> FloatArray:
        """Distance between each leg's rod end and its platform joint, m (zero for a closed loop)."""
        q = self._joint_positions
        sines, cosines = np.sin(q[:, :2]), np.cos(q[:, :2])
        local = np.empty((6, 3))
        local[:, 0] = sines[:, 1]
        local[:, 1] = -sines[:, 0] * cosines[:, 1]
        local[:, 2] = cosines[:, 0] * cosines[:, 1]
        local *= q[:, 2:3]
        ends = self._base_points + (self._frames @ local[:, :, None])[:, :, 0]
        gaps = ends - self._position - self._platform_points @ self._rotation.T
        return np.sqrt((gaps * gaps).sum(axis=1))

    # ----------------------------------------------------------------- snapshots, rendering
    def save_state(self) -> SimSnapshot:
        """Snapshot of the whole simulation; release it with :meth:`discard_state`."""
        return SimSnapshot(
            self.client.saveState(), self.actuator.get_state(), self._wrench.copy(), self._forces.copy()
        )

    def restore_state(self, snapshot: SimSnapshot) -> None:
        """Return to a snapshot taken by :meth:`save_state`."""
        self.client.restoreState(stateId=snapshot.bullet_state)
        self.actuator.set_state(snapshot.actuator_state)
        self._wrench = snapshot.external_wrench.copy()
        self._forces = snapshot.leg_forces.copy()
        self._read_state()

    def discard_state(self, snapshot: SimSnapshot) -> None:
        """Free the PyBullet memory held by a snapshot."""
        self.client.removeState(snapshot.bullet_state)

    def render_rgb(self, width: int = 320, height: int = 240) -> np.ndarray:
        """An RGB image of the platform from PyBullet's software renderer, uint8 (H, W, 3)."""
        target = self.model.home_position * np.array([1.0, 1.0, 0.5])
        return self.render_camera(target, 3.2, width=width, height=height)
