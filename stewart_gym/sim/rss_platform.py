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
from stewart_gym.sim.closed_chain import ChainScene, ClosedChainPlatformSim
from stewart_gym.sim.rss_urdf import servo_frames, servo_legs_urdf, universal_frames
from stewart_gym.sim.urdf_builder import platform_urdf


class RSSPlatformSim(ClosedChainPlatformSim):
    """A closed-chain 6-RSS platform in its own PyBullet client, built as
    :class:`~stewart_gym.sim.closed_chain.ClosedChainPlatformSim` from a
    :class:`~stewart_gym.models.servo_platform_model.ServoPlatformModel` (its geometry and leg
    masses build the scene) and a :class:`~stewart_gym.actuators.servo.ServoActuator`."""

    model: ServoPlatformModel
    actuator: ServoActuator
    rate_difference_step = 1e-7
    camera = (0.6, 0.01, 5.0)

    def _scene(self, model: ServoPlatformModel) -> ChainScene:
        self._servo_frames = servo_frames(model)
        self._universal = universal_frames(model)
        return ChainScene(
            legs_urdf=servo_legs_urdf(model),
            platform_urdf=platform_urdf(model, name="servo_platform", thickness=0.006, overhang=1.08),
            name="rss",
            rod_pivot=[0.0, 0.0, model.geometry.rod_length / 2.0],  # the rod end, in its COM frame
            driven=[3 * i for i in range(6)],
            drive_column=0,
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
