"""PyBullet simulation of a U-P-S Stewart platform with actuated prismatic legs.

Each leg is a chain universal joint (two revolutes) then prismatic joint, rooted at a base point;
the chain's last link is pinned to the free platform body by a point-to-point constraint, which
plays the spherical joint. U-P-S legs have no free spin about their own axis, so the closed
mechanism has exactly six degrees of freedom. The prismatic joint variable is the leg length.
"""

from __future__ import annotations

import math

import numpy as np

from stewart_gym.actuators.base import LegActuator
from stewart_gym.models.platform_model import StewartPlatformModel
from stewart_gym.models.rotations import FloatArray
from stewart_gym.sim.closed_chain import ChainScene, ClosedChainPlatformSim
from stewart_gym.sim.urdf_builder import leg_home_frames, legs_urdf, platform_urdf
from stewart_gym.validation import contains_nan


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
        #: per leg, fifteen floats: its home frame by rows, its base point, its platform joint
        self._leg_constants = [
            (*frame.ravel().tolist(), *base.tolist(), *joint.tolist())
            for frame, base, joint in zip(
                self._frames, self._base_points, model.geometry.platform_points, strict=True
            )
        ]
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
        return np.array(self._gap_list())

    def largest_loop_closure_gap(self) -> float:
        """The largest of :meth:`loop_closure_gaps` (NaN where one is NaN, as ``np.max``), asked
        at every control step."""
        gaps = self._gap_list()
        return math.nan if contains_nan(gaps) else max(gaps)

    def _gap_list(self) -> list[float]:
        """The gaps on Python floats, leg by leg (numpy's per-call overhead on (6, 3) arrays is
        most of the cost of the same arithmetic on arrays)."""
        values = self.state.floats  # position, rotation by rows, ..., joint positions from 18
        px, py, pz, r00, r01, r02, r10, r11, r12, r20, r21, r22 = values[:12]
        gaps = []
        for constants, u1, u2, length in zip(
            self._leg_constants, values[18:36:3], values[19:36:3], values[20:36:3], strict=True
        ):
            f00, f01, f02, f10, f11, f12, f20, f21, f22, bx, by, bz, jx, jy, jz = constants
            # the rod end in the leg's home frame: length Rx(u1) Ry(u2) e_z
            cos2 = math.cos(u2)
            lx, ly, lz = math.sin(u2) * length, -math.sin(u1) * cos2 * length, math.cos(u1) * cos2 * length
            dx = bx + f00 * lx + f01 * ly + f02 * lz - px - (r00 * jx + r01 * jy + r02 * jz)
            dy = by + f10 * lx + f11 * ly + f12 * lz - py - (r10 * jx + r11 * jy + r12 * jz)
            dz = bz + f20 * lx + f21 * ly + f22 * lz - pz - (r20 * jx + r21 * jy + r22 * jz)
            gaps.append(math.sqrt(dx * dx + dy * dy + dz * dz))
        return gaps
