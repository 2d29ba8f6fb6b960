"""What every PyBullet simulator of the package shares: its own client, URDF loading, rendering,
closing.

One client per simulator (SB3 builds envs inside worker processes), gravity and a fixed physics
step set at once, URDF text loaded once through a temporary file, joints freed of PyBullet's
default velocity motors and damping, an ``rgb_array`` camera on the tiny renderer, and an
idempotent ``close``.
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray

from stewart_gym.sim.display import require_display
from stewart_gym.sim.quiet import bullet_client, pybullet, quiet_stdout


def readonly(array: NDArray[np.float64]) -> NDArray[np.float64]:
    """``array`` marked read-only: a published state is never written, so readers need no copy."""
    array.flags.writeable = False
    return array


class BulletSim:
    """Base of the package's PyBullet simulators.

    Parameters
    ----------
    physics_dt
        Fixed physics step, s.
    gravity
        Standard gravity, m/s² (along -z).
    solver_iterations
        Constraint-solver iterations per step (PyBullet's default when None).
    gui
        Open the PyBullet GUI instead of the headless DIRECT server;
        :class:`~stewart_gym.validation.DisplayError` where no display can be reached (checked
        before connecting: PyBullet would end the process).
    """

    def __init__(
        self, *, physics_dt: float, gravity: float, solver_iterations: int | None = None, gui: bool = False
    ) -> None:
        self.physics_dt = float(physics_dt)
        if gui:
            require_display()
        with quiet_stdout():
            self._client: bullet_client.BulletClient | None = bullet_client.BulletClient(
                connection_mode=pybullet.GUI if gui else pybullet.DIRECT
            )
        c = self._client
        c.setGravity(0.0, 0.0, -float(gravity))
        parameters = {"fixedTimeStep": self.physics_dt, "numSubSteps": 0}
        if solver_iterations is not None:
            parameters["numSolverIterations"] = int(solver_iterations)
        c.setPhysicsEngineParameter(**parameters)
        # Bound client calls, looked up once: each attribute access on the client builds a new
        # partial, which costs more than the cheaper calls themselves.
        self._set_motors = c.setJointMotorControlArray
        self._step_physics = c.stepSimulation
        self._joint_states = c.getJointStates
        self._link_states = c.getLinkStates
        self._base_pose = c.getBasePositionAndOrientation
        self._base_velocity = c.getBaseVelocity
        self._quaternion_matrix = c.getMatrixFromQuaternion
        self._apply_force = c.applyExternalForce
        self._apply_torque = c.applyExternalTorque

    @property
    def client(self) -> bullet_client.BulletClient:
        """The simulator's own PyBullet client; ``RuntimeError`` once closed."""
        self.check_open()
        return self._client

    def check_open(self) -> None:
        """``RuntimeError`` once closed (for methods that only use bound client calls)."""
        if self._client is None:
            raise RuntimeError("the simulator is closed")

    def load_urdf_text(self, text: str, *, fixed_base: bool, name: str = "body.urdf") -> int:
        """Load URDF text (inertias taken from the file, not from collision shapes)."""
        with tempfile.TemporaryDirectory(prefix="stewart_gym_") as folder:
            path = os.path.join(folder, name)
            with open(path, "w", encoding="utf-8") as f:
                f.write(text)
            return self.client.loadURDF(
                path, useFixedBase=fixed_base, flags=pybullet.URDF_USE_INERTIA_FROM_FILE
            )

    def free_joints(self, body: int, joints: Sequence[int], **dynamics: float) -> None:
        """Switch off the default velocity motors and zero all damping of ``body``'s links."""
        c = self.client
        if joints:
            c.setJointMotorControlArray(
                body, list(joints), pybullet.VELOCITY_CONTROL, forces=[0.0] * len(joints)
            )
        for link in range(-1, c.getNumJoints(body)):
            c.changeDynamics(body, link, linearDamping=0.0, angularDamping=0.0, jointDamping=0.0, **dynamics)

    def discard_state(self, snapshot: Any) -> None:
        """Free the PyBullet memory held by a snapshot of this simulator (its ``bullet_state``)."""
        self.client.removeState(snapshot.bullet_state)

    def render_camera(
        self,
        target: Sequence[float],
        distance: float,
        *,
        yaw: float = 35.0,
        pitch: float = -20.0,
        width: int = 320,
        height: int = 240,
        near: float = 0.05,
        far: float = 20.0,
    ) -> np.ndarray:
        """An RGB image from PyBullet's software renderer, uint8 (H, W, 3)."""
        c = self.client
        view = c.computeViewMatrixFromYawPitchRoll(
            [float(v) for v in target], distance=distance, yaw=yaw, pitch=pitch, roll=0.0, upAxisIndex=2
        )
        projection = c.computeProjectionMatrixFOV(fov=45.0, aspect=width / height, nearVal=near, farVal=far)
        renderer = pybullet.ER_TINY_RENDERER
        _, _, rgba, _, _ = c.getCameraImage(width, height, view, projection, renderer=renderer)
        return np.asarray(rgba, dtype=np.uint8).reshape(height, width, 4)[:, :, :3].copy()

    def close(self) -> None:
        """Disconnect from PyBullet; calling it again does nothing."""
        if self._client is not None:
            try:
                self._client.disconnect()
            except pybullet.error:
                pass
            self._client = None
