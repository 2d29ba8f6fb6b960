"""An outside baseline for :mod:`mytoy.lag_leg`: a leg-space PD on the reference pose's static forces."""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np

from baselines.joint_pid import leg_effective_mass
from baselines.policy import BaselinePolicy
from stewart_gym.models.platform_model import StewartPlatformModel
from stewart_gym.models.rotations import rpy_to_matrix


class LegPD(BaselinePolicy):
    """``f = f_g(pose_ref) + k_p e + k_d ė`` per leg, ``e = l_d - l`` from the inverse kinematics of
    the reference pose, ``ė`` by a backward difference of ``e``; gains of a critically damped
    pair at ``bandwidth`` rad/s on the leg-space effective mass. No integral: the steady error
    under a payload error stays, which is what tells it apart from ``joint_pid``."""

    name = "leg_pd"
    model_types = (StewartPlatformModel,)
    effort_units = ("N",)
    observation_blocks = ("leg_lengths", "reference_position", "reference_rpy")

    @classmethod
    def supports(cls, env: gym.Env) -> str | None:
        from mytoy.lag_leg import StewartLagLegEnv

        if not isinstance(env.unwrapped, StewartLagLegEnv):
            return f"{cls.name} drives mytoy's lag-leg env only"
        return super().supports(env)

    def __init__(self, env: Any, bandwidth: float = 10.0) -> None:
        super().__init__(env)
        mass = leg_effective_mass(self.model)
        self.kp, self.kd = mass * bandwidth**2, 2.0 * mass * bandwidth

    def initial_memory(self) -> dict[str, Any]:
        return {"error": None}

    def act(self, observation: np.ndarray, memory: dict[str, Any]) -> np.ndarray:
        layout, model = self.observation_layout, self.model
        position = observation[layout["reference_position"]].astype(float)
        rotation = rpy_to_matrix(*observation[layout["reference_rpy"]].astype(float))
        error = model.geometry.leg_lengths(position, rotation) - observation[layout["leg_lengths"]]
        previous = error if memory["error"] is None else memory["error"]
        memory["error"] = error
        force = model.gravity_leg_forces(position, rotation) + self.kp * error
        force = force + self.kd * (error - previous) / self.dt
        return np.clip(force / model.force_limit, -1.0, 1.0)
