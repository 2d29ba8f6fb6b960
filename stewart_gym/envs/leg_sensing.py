"""The pose a Stewart platform without external sensors computes from its leg sensors.

Under sensor noise a real platform knows only its leg lengths and rates: the pose comes from
forward kinematics (Newton iterations from the last estimate) and the twist from the inverse
Jacobian, ``twist = J⁻¹ l̇``. An estimate that does not converge keeps the true pose; the env's
divergence test ends such an episode.
"""

from __future__ import annotations

import numpy as np

from stewart_gym.models.kinematics import ForwardKinematicsError, StewartGeometry


class LegSensorPose:
    """Forward kinematics of measured leg lengths, warm-started from the last estimate."""

    def __init__(self, geometry: StewartGeometry) -> None:
        self.geometry = geometry
        self._estimate: tuple[np.ndarray, np.ndarray] | None = None

    def reset(self, position: np.ndarray, rotation: np.ndarray) -> None:
        """Start the estimate at the episode's initial pose."""
        self._estimate = (position.copy(), rotation.copy())

    def estimate(
        self, lengths: np.ndarray, rates: np.ndarray, true_position: np.ndarray, true_rotation: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Position, rotation and twist (v, ω) computed from ``lengths`` and ``rates``."""
        guess_p, guess_r = self._estimate if self._estimate is not None else (true_position, true_rotation)
        position, rotation = true_position, true_rotation
        try:
            position, rotation = self.geometry.forward_kinematics(lengths, guess_p, guess_r)
        except (ForwardKinematicsError, ValueError):
            pass
        self._estimate = (position, rotation)
        twist = np.linalg.solve(self.geometry.jacobian(position, rotation), rates)
        return position, rotation, twist
