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


class LinkageLimits:
    """The limit checks of one servo platform model."""

    def __init__(self, model: ServoPlatformModel, singular_margin_deg: float = 5.0) -> None:
        self._directions = model.geometry.arm_directions
        self.angle_range = model.servo.angle_range
        self._cos_joint = math.cos(model.ball_joint_limit)
        self._sin_singular = math.sin(math.radians(singular_margin_deg))

    def violated(self, state: Any, rods: np.ndarray) -> str | None:
        """The first limit broken by the state (``rotation``, ``drive_positions``) whose rods, arm
        tip to platform joint, are ``rods`` (6, 3)."""
        angles = state.drive_positions
        if float(np.abs(angles).max()) > self.angle_range:
            return "stroke_limit"
        lengths = np.sqrt(np.einsum("ij,ij->i", rods, rods))
        if ((rods @ state.rotation[:, 2]) < self._cos_joint * lengths).any():
            return "joint_limit"
        # the arm's tangent is -sin θ d + cos θ e_z (d its direction at θ = 0)
        along = np.cos(angles) * rods[:, 2] - np.sin(angles) * np.einsum("ij,ij->i", rods, self._directions)
        if (np.abs(along) < self._sin_singular * lengths).any():
            return "singularity"
        return None
