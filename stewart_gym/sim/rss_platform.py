"""PyBullet simulation of the 6-RSS servo platform (R-U-S legs closed on a free platform).

Conventions of :mod:`stewart_gym.sim.ups_platform`: one client per sim, URDF written to a temporary
folder and loaded once, velocity motors off, damping zeroed, loops closed by point-to-point
constraints with pivots in the links' centre-of-mass frames, state read once per control step.
The servo torques come from :class:`~stewart_gym.actuators.servo.ServoActuator`, evaluated every
physics step from the servo angles and rates (its torque–speed envelope and position loop need
them).
"""

from __future__ import annotations

import math

import numpy as np

from stewart_gym.actuators.servo import ServoActuator
from stewart_gym.models.rotations import FloatArray
from stewart_gym.models.servo_platform_model import ServoPlatformModel
from stewart_gym.sim.closed_chain import ClosedChainPlatformSim
from stewart_gym.sim.quiet import pybullet
from stewart_gym.sim.rss_urdf import servo_frames, servo_legs_urdf, servo_platform_urdf, universal_frames


class RSSPlatformSim(ClosedChainPlatformSim):
    """A closed-chain 6-RSS platform in its own PyBullet client.

    Parameters
    ----------
    model
        Nominal model whose geometry and leg masses build the scene.
    actuator
        The six servos.
    platform_mass, platform_inertia, solver_iterations, gui
        As for :class:`~stewart_gym.sim.closed_chain.ClosedChainPlatformSim`.
    """

    rate_difference_step = 1e-7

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
        self._servos = [3 * i for i in range(6)]
        self._driven = self._servos
        self._drive_column = 0
        self._servo_frames = servo_frames(model)
        self._universal = universal_frames(model)
        super().__init__(
            model,
            actuator,
            legs_urdf=servo_legs_urdf(model),
            platform_urdf=servo_platform_urdf(model),
            name="rss",
            rod_pivot=[0.0, 0.0, model.geometry.rod_length / 2.0],  # the rod end, in its COM frame
            platform_mass=platform_mass,
            platform_inertia=platform_inertia,
            solver_iterations=solver_iterations,
            gui=gui,
        )

    # ----------------------------------------------------------------- kinematics of the chains
    def _arm_rotations(self, angles: FloatArray) -> FloatArray:
        """Each arm's frame: its servo frame turned by the servo angle about the shaft (z)."""
        c = np.array([math.cos(a) for a in angles])  # math, as rot_z: the same bits at reset
        s = np.array([math.sin(a) for a in angles])
        turns = np.zeros((len(angles), 3, 3))
        turns[:, 0, 0], turns[:, 0, 1], turns[:, 1, 0], turns[:, 1, 1] = c, -s, s, c
        turns[:, 2, 2] = 1.0
        return self._servo_frames @ turns

    def chain_joint_angles(self, position: FloatArray, rotation: FloatArray) -> FloatArray:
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

    # ----------------------------------------------------------------- stepping
    def step(self, command: FloatArray, substeps: int) -> None:
        """Latch a normalised command and advance ``substeps`` physics steps."""
        self.check_open()
        actuator = self.actuator
        actuator.set_command(command)
        legs, servos, control = self._legs, self._servos, pybullet.TORQUE_CONTROL
        set_motors, step_physics, joint_states = self._set_motors, self._step_physics, self._joint_states
        wrench = self._wrench
        apply_load = bool(np.any(wrench))
        force, torque = wrench[:3].tolist(), wrench[3:].tolist()
        angles, rates = self.state.drive_positions, self.state.drive_rates
        torques = self._efforts
        for k in range(substeps):
            if k:
                states = joint_states(legs, servos)
                angles = np.array([s[0] for s in states])
                rates = np.array([s[1] for s in states])
            torques = actuator.step(self.physics_dt, angles, rates)
            set_motors(legs, servos, control, forces=torques.tolist())
            if apply_load:
                self._apply_wrench(force, torque)
            step_physics()
        self._efforts = np.array(torques, dtype=float)
        self._read_state()

    def _bare_efforts(self, command: FloatArray) -> list[float]:
        return (self.actuator.spec.stall_torque * command).tolist()

    # ----------------------------------------------------------------- derived from the state
    def rod_ends(self) -> FloatArray:
        """World position of each rod's platform end from the leg chain's joint angles, (6, 3)."""
        q = self.state.joint_positions
        geometry = self.model.geometry
        tips = geometry.arm_tips(q[:, 0])
        sines, cosines = np.sin(q[:, 1:]), np.cos(q[:, 1:])
        local = np.column_stack((sines[:, 1], -sines[:, 0] * cosines[:, 1], cosines[:, 0] * cosines[:, 1]))
        frames = self._arm_rotations(q[:, 0]) @ self._universal
        return tips + geometry.rod_length * (frames @ local[:, :, None])[:, :, 0]

    def loop_closure_gaps(self) -> FloatArray:
        """Distance between each rod end and its platform ball joint, m (zero for a closed loop)."""
        state = self.state
        joints = state.position + self.model.geometry.platform_points @ state.rotation.T
        return np.linalg.norm(self.rod_ends() - joints, axis=1)

    # ----------------------------------------------------------------- rendering
    def render_rgb(self, width: int = 320, height: int = 240) -> np.ndarray:
        """RGB image from PyBullet's software renderer, uint8 (H, W, 3)."""
        target = self.model.home_position * np.array([1.0, 1.0, 0.5])
        return self.render_camera(target, 0.6, width=width, height=height, near=0.01, far=5.0)
