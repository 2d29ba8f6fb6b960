"""Conventions every motion-cueing part shares (vehicle signals, platform commands, workspace).

Frames and signs (ISO 8855 vehicle axes, also the head frame of a seated occupant facing forward):
x forward, y left, z up; roll about x, pitch about y, yaw about z, right-handed, so that a positive
pitch tilts the nose *down* and a positive roll drops the right side.

- **Specific force** ``f = a - g`` in the frame of the body it is felt in, with ``g = (0, 0, -g₀)``
  in the world: at rest and level ``f = (0, 0, +g₀)``, what an accelerometer reads. A platform
  tilted by roll φ and pitch θ at rest gives ``f = Rᵀ (0, 0, g₀) = (-g₀ sin θ, g₀ sin φ cos θ,
  g₀ cos φ cos θ)``: tilt coordination cues a forward acceleration ``f_x > 0`` with a nose-up pitch
  ``θ = -asin(f_x / g₀)`` and a leftward ``f_y > 0`` with ``φ = asin(f_y / g₀)``.
- **Angular velocity** in the same body frame, rad/s.
- A **cue command** (what a washout filter outputs and the env's ``pose`` action encodes) is the
  platform's displacement from its neutral pose, world axes (m), and its roll, pitch, yaw (rad,
  fixed axes, :func:`stewart_gym.models.rotations.rpy_to_matrix`).

The workspace (:data:`WORKSPACE_POSITION`, :data:`WORKSPACE_RPY`) is the box the env's actions
span, inside the posture platform's 0.80-1.30 m leg stroke: every corner of the box (all six
limits at once) keeps the legs between 0.849 and 1.276 m.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from stewart_gym.models.nominal import STANDARD_GRAVITY

#: largest platform displacement from neutral per axis (x, y, z), m
WORKSPACE_POSITION = np.array([0.20, 0.20, 0.10])
#: largest roll, pitch, yaw from neutral, rad
WORKSPACE_RPY = np.radians([15.0, 15.0, 20.0])
#: the workspace box's half-widths as one vector: displacement (m), then roll, pitch, yaw (rad)
WORKSPACE = np.concatenate((WORKSPACE_POSITION, WORKSPACE_RPY))
#: specific force at rest and level, body frame, m/s²
REST_SPECIFIC_FORCE = np.array([0.0, 0.0, STANDARD_GRAVITY])


@dataclass(frozen=True)
class CueCommand:
    """A washout filter's output for one step: platform displacement from neutral (m, world axes)
    and roll, pitch, yaw (rad)."""

    position: np.ndarray
    rpy: np.ndarray

    def clipped(self) -> CueCommand:
        """The command inside the workspace box."""
        return CueCommand(
            np.clip(self.position, -WORKSPACE_POSITION, WORKSPACE_POSITION),
            np.clip(self.rpy, -WORKSPACE_RPY, WORKSPACE_RPY),
        )


def tilt_for_specific_force(
    surge: float, sway: float, gravity: float = STANDARD_GRAVITY
) -> tuple[float, float]:
    """Roll and pitch (rad) at which gravity alone gives the level specific force ``(surge, sway)``
    (m/s², clipped to ±g): ``θ = -asin(f_x/g)``, ``φ = asin(f_y / (g cos θ))``."""
    pitch = -math.asin(max(-1.0, min(1.0, surge / gravity)))
    roll = math.asin(max(-1.0, min(1.0, sway / (gravity * math.cos(pitch)))))
    return roll, pitch
