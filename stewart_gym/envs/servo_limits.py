"""The 6-RSS linkage's own limits, checked on the simulator's state every control step.

A servo leaves its angle range (``"stroke_limit"``), a rod tilts past the ball joint's cone
around the platform normal (``"joint_limit"``), or an arm and its rod come within 5° of
collinear, where the servo loses authority over the rod (``"singularity"``).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from stewart_gym.models.servo_platform_model import ServoPlatformModel

_UP = np.array([0.0, 0.0, 1.0])


class LinkageLimits:
    """The limit checks of one servo platform model."""

    def __init__(self, model: ServoPlatformModel, singular_margin_deg: float = 5.0) -> None:
        self.geometry = model.geometry
        self.angle_range = model.servo.angle_range
        self._cos_joint = math.cos(model.ball_joint_limit)
        self._sin_singular = math.sin(math.radians(singular_margin_deg))

    def violated(self, state: Any) -> str | None:
        """The first limit the state (``position``, ``rotation``, ``drive_positions``) breaks."""
        angles = state.drive_positions
        if float(np.abs(angles).max()) > self.angle_range:
            return "stroke_limit"
        rods = self.geometry.rod_vectors(state.position, state.rotation, angles)
        rods /= np.sqrt(np.einsum("ij,ij->i", rods, rods))[:, None]
        if float((rods @ state.rotation[:, 2]).min()) < self._cos_joint:
            return "joint_limit"
        theta = angles[:, None]
        tangent = -np.sin(theta) * self.geometry.arm_directions + np.cos(theta) * _UP
        if float(np.abs(np.einsum("ij,ij->i", rods, tangent)).min()) < self._sin_singular:
            return "singularity"
        return None
