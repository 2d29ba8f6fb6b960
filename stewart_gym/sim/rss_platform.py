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
from stewart_gym.sim.bullet_sim import readonly
from stewart_gym.sim.closed_chain import ChainScene, ClosedChainPlatformSim, PlatformState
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
    _linkage_state: PlatformState | None = None
    _linkage_value: tuple[FloatArray, FloatArray]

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

    # ----------------------------------------------------------------- derived from the state
    def rod_vectors(self) -> FloatArray:
        """Each arm tip to its platform joint as the published pose places them, world axes,
        (6, 3); computed once per state, with :meth:`loop_closure_gaps` (read-only)."""
        return self._linkage()[0]

    def loop_closure_gaps(self) -> FloatArray:
        """Distance between each rod end (placed by the leg chain's joint angles) and its platform
        ball joint (placed by the platform's pose), m (zero for a closed loop)."""
        return self._linkage()[1]

    def _linkage(self) -> tuple[FloatArray, FloatArray]:
        state = self.state
        if self._linkage_state is not state:
            q = state.joint_positions
            geometry = self.model.geometry
            rods = state.position + geometry.platform_points @ state.rotation.T - geometry.arm_tips(q[:, 0])
            # the rod's direction from the chain: servo frame, turn about the shaft, universal joint
            sines, cosines = np.sin(q), np.cos(q)
            c, s = cosines[:, 0], sines[:, 0]
            local = np.column_stack(
                (sines[:, 2], -sines[:, 1] * cosines[:, 2], cosines[:, 1] * cosines[:, 2])
            )
            arm = np.einsum("kij,kj->ki", self._universal, local)
            arm[:, 0], arm[:, 1] = c * arm[:, 0] - s * arm[:, 1], s * arm[:, 0] + c * arm[:, 1]
            directions = np.einsum("kij,kj->ki", self._servo_frames, arm)
            gaps = geometry.rod_length * directions - rods
            rods.flags.writeable = False
            self._linkage_value = (rods, readonly(np.sqrt(np.einsum("ij,ij->i", gaps, gaps))))
            self._linkage_state = state
        return self._linkage_value
