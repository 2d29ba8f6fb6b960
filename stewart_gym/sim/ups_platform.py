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
from stewart_gym.sim.closed_chain import ClosedChainPlatformSim
from stewart_gym.sim.quiet import pybullet
from stewart_gym.sim.urdf_builder import leg_home_frames, legs_urdf, platform_urdf


class UPSPlatformSim(ClosedChainPlatformSim):
    """A closed-chain U-P-S platform in its own PyBullet client.

    Parameters
    ----------
    model
        Nominal model whose geometry and leg masses build the scene.
    actuator
        Leg actuator turning normalised commands into axial forces at the physics rate.
    platform_mass, platform_inertia, solver_iterations, gui
        As for :class:`~stewart_gym.sim.closed_chain.ClosedChainPlatformSim`.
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
        self._slides = [3 * i + 2 for i in range(6)]
        self._driven = self._slides
        self._drive_column = 2
        self._frames = leg_home_frames(model)
        self._base_points = np.array(model.geometry.base_points)
        super().__init__(
            model,
            actuator,
            legs_urdf=legs_urdf(model),
            platform_urdf=platform_urdf(model),
            name="ups",
            rod_pivot=[0.0, 0.0, model.legs.rod_length / 2.0],  # joint centre in the rod's COM frame
            platform_mass=platform_mass,
            platform_inertia=platform_inertia,
            solver_iterations=solver_iterations,
            gui=gui,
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

    # ----------------------------------------------------------------- stepping
    def step(self, command: FloatArray, substeps: int) -> None:
        """Latch a normalised command and advance ``substeps`` physics steps."""
        self.check_open()
        actuator = self.actuator
        actuator.set_command(command)
        legs, slides, control = self._legs, self._slides, pybullet.TORQUE_CONTROL
        set_motors, step_physics = self._set_motors, self._step_physics
        wrench = self._wrench
        apply_load = bool(np.any(wrench))
        force, torque = wrench[:3].tolist(), wrench[3:].tolist()
        lengths, rates = self.state.drive_positions, self.state.drive_rates
        needs_state = actuator.needs_leg_state
        if actuator.holds_force and not apply_load:
            forces = actuator.step(self.physics_dt, lengths, rates)
            force_list = forces.tolist()
            for _ in range(substeps):
                set_motors(legs, slides, control, forces=force_list)
                step_physics()
            self._efforts = np.array(forces, dtype=float)
            self._read_state()
            return
        for _ in range(substeps):
            if needs_state:
                states = self._joint_states(legs, slides)
                lengths = np.array([s[0] for s in states])
                rates = np.array([s[1] for s in states])
            forces = actuator.step(self.physics_dt, lengths, rates)
            set_motors(legs, slides, control, forces=forces.tolist())
            if apply_load:
                self._apply_wrench(force, torque)
            step_physics()
        self._efforts = np.array(forces, dtype=float)
        self._read_state()

    def _bare_efforts(self, command: FloatArray) -> list[float]:
        return (self.actuator.force_limit * command).tolist()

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

    # ----------------------------------------------------------------- rendering
    def render_rgb(self, width: int = 320, height: int = 240) -> np.ndarray:
        """An RGB image of the platform from PyBullet's software renderer, uint8 (H, W, 3)."""
        target = self.model.home_position * np.array([1.0, 1.0, 0.5])
        return self.render_camera(target, 3.2, width=width, height=height)
