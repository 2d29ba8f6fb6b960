"""PD control plus gravity compensation: the classical reference for the PUMA 560.

``τ = K_p (q_d - q) + K_d (q̇_d - q̇) + G(q)``, per-joint gains scaled by the arm's total inertia at
qz (``K_p,i = m_i ω²``, ``K_d,i = 2 ζ m_i ω`` with ``m_i`` the diagonal of M(qz) + J_a), no
friction or inertia model. It stops short of a set point by about the Coulomb friction over K_p.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np

from baselines.policy import BaselinePolicy
from stewart_gym.models.puma560 import Puma560Model
from stewart_gym.validation import ConfigurationError


class PDGravity(BaselinePolicy):
    """PD plus gravity compensation from the measured state (differenced angles without rates).

    Parameters
    ----------
    env
        The env to drive: an arm (``Puma560Model``) observing joint angles and the reference.
    natural_frequency, damping_ratio
        Per-joint error dynamics on the diagonal of the home inertia, rad/s and - (default 8, 1).
    """

    name = "pd_gravity"
    model_types = (Puma560Model,)
    observation_blocks = ("positions", "reference_positions", "reference_velocities")

    def __init__(self, env: gym.Env, natural_frequency: float = 8.0, damping_ratio: float = 1.0) -> None:
        super().__init__(env)
        if not (np.isfinite(natural_frequency) and natural_frequency > 0):
            raise ConfigurationError(f"natural_frequency must be > 0 rad/s, got {natural_frequency}")
        if not (np.isfinite(damping_ratio) and damping_ratio > 0):
            raise ConfigurationError(f"damping_ratio must be > 0, got {damping_ratio}")
        inertia = np.diag(self.model.total_mass_matrix(self.model.home_position))
        self.kp = inertia * natural_frequency**2
        self.kd = inertia * 2 * damping_ratio * natural_frequency
        self.limits = np.asarray(self.model.torque_limit, dtype=float)
        self.has_rates = "velocities" in self.observation_layout

    def initial_memory(self) -> dict[str, Any]:
        return {"previous_q": None}

    def act(self, observation: np.ndarray, memory: dict[str, Any]) -> np.ndarray:
        layout = self.observation_layout
        q = observation[layout["positions"]].astype(float)
        if self.has_rates:
            qd = observation[layout["velocities"]].astype(float)
        else:
            previous = memory["previous_q"]
            qd = np.zeros(6) if previous is None else (q - previous) / self.dt
            memory["previous_q"] = q
        tau = (
            self.kp * (observation[layout["reference_positions"]] - q)
            + self.kd * (observation[layout["reference_velocities"]] - qd)
            + self.model.gravity_torques(q)
        )
        return np.clip(tau / self.limits, -1.0, 1.0)
