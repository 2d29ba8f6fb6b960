"""PyBullet simulation of a U-P-S Stewart platform with actuated prismatic legs.

Each leg is a chain universal joint (two revolutes) then prismatic joint, rooted at a base point;
the chain's last link is pinned to the free platform body by a point-to-point constraint, which
plays the spherical joint. U-P-S legs have no free spin about their own axis, so the closed
mechanism has exactly six degrees of freedom. The prismatic joint variable is the leg length.
"""

from __future__ import annotations

import numpy as np

from stewart_gym.actuators.base import LegActuator
from stewart_gym.models.platform_model import StewartPlatformModel
from stewart_gym.models.rotations import FloatArray
from stewart_gym.sim.closed_chain import ChainScene, ClosedChainPlatformSim
from stewart_gym.sim.urdf_builder import leg_home_frames, legs_urdf, platform_urdf


class UPSPlatformSim(ClosedChainPlatformSim):
    """A closed-chain U-P-S platform in its own PyBullet client, built as
    :class:`~stewart_gym.sim.closed_chain.ClosedChainPlatformSim` from a
    :class:`~stewart_gym.models.platform_model.StewartPlatformModel` (its geometry and leg masses
    build the scene) and a :class:`~stewart_gym.actuators.base.LegActuator` (axial forces at the
    physics rate)."""

    model: StewartPlatformModel
    actuator: LegActuator

    def _scene(self, model: StewartPlatformModel) -> ChainScene:
        self._frames = leg_home_frames(model)
        self._base_points = np.array(model.geometry.base_points)
        return ChainScene(
            legs_urdf=legs_urdf(model),
            platform_urdf=platform_urdf(model),
            name="ups",
            rod_pivot=[0.0, 0.0, model.legs.rod_length / 2.0],  # joint centre in the rod's COM frame
            driven=[3 * i + 2 for i in range(6)],
            drive_column=2,
        )

    # ----------------------------------------------------------------- kinematics of the chains
    def chain_joint_angles(self, position: FloatArray, rotation: FloatArray) -> FloatArray:
        """Universal-joint angles (6, 2) and leg lengths (6,) of a platform pose, stacked (6, 3)."""
        vectors = self.model.geometry.leg_vectors(position, rotation)
        lengths = np.linalg.norm(vectors, axis=1)
        local = np.einsum("kji,kj->ki", self._frames, vectors / lengths[:, None])
        # local direction = Rx(u1) Ry(u2) e_z = [sin u2, -sin u1 cos u2, cos u1 cos u2]
        u2 = np.arcsin(np.clip(local[:, 0], -1.0, 1.0))
        u1 = np.arctan2(-local[:, 1], local[:, 2])
        return np.column_stack((u1, u2, lengths))

    # ----------------------------------------------------------------- derived from the state
    def loop_closure_gaps(self) -> FloatArray:
        """Distance between each leg's rod end and its platform joint, m (zero for a closed loop)."""
        state = self.state
        q = state.joint_positions
        sines, cosines = np.sin(q[:, :2]), np.cos(q[:, :2])
        local = np.empty((6, 3))
        local[:, 0] = sines[:, 1]
        local[:, 1] = -sines[:, 0] * cosines[:, 1]
        local[:, 2] = cosines[:, 0] * cosines[:, 1]
        local *= q[:, 2:3]
        ends = self._base_points + (self._frames @ local[:, :, None])[:, :, 0]
        gaps = ends - state.position - self._platform_points @ state.rotation.T
        return np.sqrt((gaps * gaps).sum(axis=1))
