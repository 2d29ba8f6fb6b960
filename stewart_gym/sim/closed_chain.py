"""What the closed-chain platform simulators share: six 3-joint leg chains on a fixed base, each
chain's last link pinned to one free platform body by a point-to-point constraint (the spherical
joint), actuators driving one joint per chain.

The subclass builds the URDF text, names the driven joints and the chains' joint angles of a
pose; this base loads the bodies, closes the loops, places the mechanism on a pose and twist,
applies external wrenches on the platform, publishes the state after every reset, step and
restore as one immutable :class:`PlatformState` (``sim.state``), and takes snapshots including
the Python-side actuator and load state.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from stewart_gym.models.rotations import FloatArray, matrix_to_quaternion, so3_exp, wxyz_to_xyzw
from stewart_gym.records import frozen_record
from stewart_gym.sim.bullet_sim import BulletSim, readonly
from stewart_gym.sim.quiet import pybullet
from stewart_gym.validation import ConfigurationError


@dataclass(frozen=True)
class PlatformState:
    """What the simulated platform is doing, published as ``sim.state`` after every reset, step and
    restore. Arrays are read-only, and each step publishes a new snapshot, so a reader may keep them.

    Attributes
    ----------
    position, rotation
        Platform centre-of-mass position (m, world) and rotation matrix (body to world).
    velocity, angular_velocity
        Platform linear (m/s) and angular (rad/s) velocity, world axes.
    joint_positions
        The three joint variables of each chain, (6, 3).
    drive_positions, drive_rates
        The driven joint of each chain: leg lengths (m) and rates (m/s) for U-P-S legs, servo
        angles (rad) and rates (rad/s) for R-S-S legs.
    efforts
        Efforts the actuators applied during the last physics step: leg forces (N) or servo
        torques (N m).
    actuator_state
        The actuator's published state blocks by name (chamber pressures, say; see
        :mod:`stewart_gym.actuators.blocks`); empty for actuators without state.
    floats
        Everything read, as Python floats, in the order above (position, rotation row by row,
        velocity, angular velocity, joint positions chain by chain, drive rates), for per-step
        arithmetic on a few numbers, where numpy's per-call cost is most of the work.
    """

    position: FloatArray
    rotation: FloatArray
    velocity: FloatArray
    angular_velocity: FloatArray
    joint_positions: FloatArray
    drive_positions: FloatArray
    drive_rates: FloatArray
    efforts: FloatArray
    actuator_state: Mapping[str, FloatArray] = field(default_factory=dict)
    floats: tuple[float, ...] = ()


@dataclass(frozen=True)
class ChainScene:
    """What a subclass builds its scene from: the URDF text of the fixed-base leg chains and of
    the free platform, the prefix of their temporary file names, the spherical joint's centre in
    each chain end's COM frame, the actuated joint of each chain and which of a chain's three
    joint variables it is."""

    legs_urdf: str
    platform_urdf: str
    name: str
    rod_pivot: Sequence[float]
    driven: list[int]
    drive_column: int


@dataclass
class PlatformSnapshot:
    """A saved simulator state: PyBullet's own plus the actuator state, the external wrench and
    the actuator efforts (forces or torques) last applied."""

    bullet_state: int
    actuator_state: FloatArray
    external_wrench: FloatArray
    efforts: FloatArray


class ClosedChainPlatformSim(BulletSim):
    """Base of the six-chain platform simulators (see the module docstring).

    Subclasses implement :meth:`_scene` (which may also set what their kinematics need),
    :meth:`chain_joint_angles`, and set :attr:`camera`.

    Parameters
    ----------
    model
        Nominal model: ``geometry.platform_points``, ``platform_mass``, ``platform_inertia``,
        ``home_position``, ``physics_dt``, ``gravity``.
    actuator
        The actuators, with ``reset``, ``set_command``, ``step``, ``get_state`` and ``set_state``.
    platform_mass, platform_inertia
        Simulated truth of the moving body (default: the model's nominal values).
    solver_iterations
        PyBullet constraint-solver iterations per physics step.
    gui
        Open the PyBullet GUI instead of the headless DIRECT server.
    """

    #: step of the central difference that turns a platform twist into joint rates
    rate_difference_step = 1e-6
    #: camera of :meth:`render_rgb`: distance (m), near and far planes (m)
    camera: tuple[float, float, float] = (3.2, 0.05, 20.0)
    #: the state after the last reset, step or restore
    state: PlatformState

    def __init__(
        self,
        model: Any,
        actuator: Any,
        *,
        platform_mass: float | None = None,
        platform_inertia: FloatArray | None = None,
        solver_iterations: int = 50,
        gui: bool = False,
    ) -> None:
        scene = self._scene(model)
        self._driven, self._drive_column = scene.driven, scene.drive_column
        super().__init__(
            physics_dt=model.physics_dt, gravity=model.gravity, solver_iterations=solver_iterations, gui=gui
        )
        self.model = model
        self.actuator = actuator
        c = self.client
        name = scene.name
        self._legs = self.load_urdf_text(scene.legs_urdf, fixed_base=True, name=f"{name}_legs.urdf")
        self._platform = self.load_urdf_text(
            scene.platform_urdf, fixed_base=False, name=f"{name}_platform.urdf"
        )
        self._all_joints = list(range(18))
        self.free_joints(self._legs, self._all_joints)
        self.free_joints(self._platform, [])
        for i, b in enumerate(model.geometry.platform_points):
            c.createConstraint(
                self._legs,
                3 * i + 2,
                self._platform,
                -1,
                pybullet.JOINT_POINT2POINT,
                [0.0, 0.0, 0.0],
                [float(v) for v in scene.rod_pivot],
                b.tolist(),
            )
        self._platform_points = np.array(model.geometry.platform_points)
        self._hold_wrench(np.zeros(6))
        self._efforts = np.zeros(6)
        self.set_mass_properties(
            model.platform_mass if platform_mass is None else platform_mass,
            model.platform_inertia if platform_inertia is None else platform_inertia,
        )
        self.reset(model.home_position, np.eye(3))

    # ----------------------------------------------------------------- for the subclasses
    def _scene(self, model: Any) -> ChainScene:
        """The URDF text and driven joints of the scene (called first thing in the constructor)."""
        raise NotImplementedError

    def chain_joint_angles(self, position: FloatArray, rotation: FloatArray) -> FloatArray:
        """The three joint variables of each chain, (6, 3), of a platform pose."""
        raise NotImplementedError

    # ----------------------------------------------------------------- state setting
    def set_mass_properties(self, mass: float, inertia: FloatArray) -> None:
        """Change the simulated truth of the moving body (payload scenarios)."""
        inertia = np.asarray(inertia, dtype=float)
        if not (np.isfinite(mass) and mass > 0.0):
            raise ConfigurationError(f"platform mass must be positive, got {mass}")
        if inertia.shape != (3,) or np.any(inertia <= 0) or 2 * inertia.max() > inertia.sum():
            raise ConfigurationError(f"platform inertia must be 3 valid principal moments, got {inertia}")
        self.client.changeDynamics(
            self._platform, -1, mass=float(mass), localInertiaDiagonal=inertia.tolist()
        )

    def reset(
        self,
        position: FloatArray,
        rotation: FloatArray,
        velocity: FloatArray | None = None,
        angular_velocity: FloatArray | None = None,
    ) -> None:
        """Put the platform at a pose and twist with the legs on it (loop closed exactly); clears
        the external wrench and the actuator state."""
        c = self.client
        position = np.asarray(position, dtype=float)
        rotation = np.asarray(rotation, dtype=float)
        v = np.zeros(3) if velocity is None else np.asarray(velocity, dtype=float)
        w = np.zeros(3) if angular_velocity is None else np.asarray(angular_velocity, dtype=float)
        joints = self.chain_joint_angles(position, rotation)
        h = self.rate_difference_step  # joint rates by a central difference of the inverse kinematics
        ahead = self.chain_joint_angles(position + h * v, so3_exp(h * w) @ rotation)
        behind = self.chain_joint_angles(position - h * v, so3_exp(-h * w) @ rotation)
        rates = (ahead - behind) / (2 * h)
        for i in range(6):
            for k in range(3):
                c.resetJointState(self._legs, 3 * i + k, joints[i, k], rates[i, k])
        c.resetBasePositionAndOrientation(
            self._platform, position.tolist(), wxyz_to_xyzw(matrix_to_quaternion(rotation))
        )
        c.resetBaseVelocity(self._platform, v.tolist(), w.tolist())
        self._hold_wrench(np.zeros(6))
        self.actuator.place(joints[:, self._drive_column].copy())
        self.actuator.reset()
        self._efforts = np.zeros(6)
        self._read_state()

    def reset_actuator(self, initial_force: FloatArray | None) -> None:
        """Restart the actuators from ``initial_force`` (N) at the present pose (after
        :meth:`reset`) and publish the state."""
        self.actuator.reset(initial_force)
        self._read_state()

    def set_external_wrench(self, force: FloatArray, torque: FloatArray) -> None:
        """Force (N) and torque (N m), world axes, at the platform's centre of mass, applied every
        physics step until changed."""
        self._hold_wrench(np.concatenate((np.asarray(force, float), np.asarray(torque, float))))

    def _hold_wrench(self, wrench: FloatArray) -> None:
        self._wrench = wrench
        self._loaded = bool(wrench.any())  # asked every control step, so kept, not recomputed

    def _apply_wrench(self, force: list[float], torque: list[float]) -> None:
        """Apply the external wrench for the coming physics step (PyBullet clears it after each)."""
        position = self._base_pose(self._platform)[0]
        self._apply_force(self._platform, -1, force, position, pybullet.WORLD_FRAME)
        self._apply_torque(self._platform, -1, torque, pybullet.WORLD_FRAME)

    # ----------------------------------------------------------------- stepping
    def step(self, command: FloatArray, substeps: int) -> None:
        """Latch a normalised command and advance ``substeps`` physics steps, the actuators
        evaluated at every one (from the driven joints' state where they need it)."""
        self._physics_steps(command, substeps, bare=False)
        self._read_state()

    def step_bare(self, command: FloatArray, physics_steps: int) -> None:
        """The plant's own work, the benchmark's reference time: the actuators and the physics
        as :meth:`step` runs them (an actuator that needs the driven joints' state reads it every
        physics step), with no external load and no state read-back between the physics steps
        (the state is published once, at the end)."""
        self._physics_steps(command, physics_steps, bare=True)
        self._read_state()

    def _physics_steps(self, command: FloatArray, steps: int, bare: bool) -> None:
        self.check_open()
        actuator = self.actuator
        actuator.set_command(command)
        legs, driven, control = self._legs, self._driven, pybullet.TORQUE_CONTROL
        set_motors, step_physics, joint_states = self._set_motors, self._step_physics, self._joint_states
        wrench = self._wrench
        apply_load = not bare and self._loaded
        positions: Any = self.state.drive_positions  # an array, or lists for a list-reading actuator
        rates: Any = self.state.drive_rates
        if actuator.holds_force and not apply_load:
            efforts = actuator.step(self.physics_dt, positions, rates)
            effort_list = efforts.tolist()
            for _ in range(steps):
                set_motors(legs, driven, control, forces=effort_list)
                step_physics()
            self._efforts = np.array(efforts, dtype=float)
            return
        needs_state = actuator.needs_leg_state
        first_read = 0 if bare else 1  # after a step or reset the published state is the current one
        efforts = self._efforts
        as_list = actuator.reads_lists
        force, torque = wrench[:3].tolist(), wrench[3:].tolist()
        for k in range(steps):
            if needs_state and k >= first_read:
                states = joint_states(legs, driven)
                if as_list:
                    positions, rates = [s[0] for s in states], [s[1] for s in states]
                else:
                    positions = np.array([s[0] for s in states])
                    rates = np.array([s[1] for s in states])
            efforts = actuator.step(self.physics_dt, positions, rates)
            set_motors(legs, driven, control, forces=efforts.tolist())
            if apply_load:
                self._apply_wrench(force, torque)
            step_physics()
        self._efforts = np.array(efforts, dtype=float)

    def _read_state(self) -> None:
        """Read the chains and the platform from PyBullet and publish :attr:`state`: one
        read-only buffer of everything read, and views of it (no copies)."""
        states = self._joint_states(self._legs, self._all_joints)
        position, orientation = self._base_pose(self._platform)
        velocity, angular_velocity = self._base_velocity(self._platform)
        floats = (
            *position,
            *self._quaternion_matrix(orientation),
            *velocity,
            *angular_velocity,
            *[s[0] for s in states],
            *[states[k][1] for k in self._driven],
        )
        read = readonly(np.array(floats))
        q = read[18:36].reshape(6, 3)
        self.state = frozen_record(
            PlatformState,
            position=read[0:3],
            rotation=read[3:12].reshape(3, 3),
            velocity=read[12:15],
            angular_velocity=read[15:18],
            joint_positions=q,
            drive_positions=q[:, self._drive_column],
            drive_rates=read[36:42],
            efforts=readonly(self._efforts),
            actuator_state=self.actuator.published_state(),
            floats=floats,
        )

    # ----------------------------------------------------------------- snapshots
    def save_state(self) -> PlatformSnapshot:
        """Snapshot of the whole simulation; release it with :meth:`discard_state`."""
        return PlatformSnapshot(
            self.client.saveState(), self.actuator.get_state(), self._wrench.copy(), self.state.efforts.copy()
        )

    def restore_state(self, snapshot: PlatformSnapshot) -> None:
        """Return to a snapshot taken by :meth:`save_state`."""
        self.client.restoreState(stateId=snapshot.bullet_state)
        self.actuator.set_state(snapshot.actuator_state)
        self._hold_wrench(snapshot.external_wrench.copy())
        self._efforts = snapshot.efforts.copy()
        self._read_state()

    # ----------------------------------------------------------------- rendering
    def render_rgb(self, width: int = 320, height: int = 240) -> np.ndarray:
        """An RGB image of the platform from PyBullet's software renderer, uint8 (H, W, 3)."""
        distance, near, far = self.camera
        target = self.model.home_position * np.array([1.0, 1.0, 0.5])
        return self.render_camera(target, distance, width=width, height=height, near=near, far=far)
