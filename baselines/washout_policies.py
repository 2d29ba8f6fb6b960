"""The motion-cueing baselines on ``StewartMotionCueing-v0``: each washout algorithm (a filter
from the vehicle's specific force and angular velocity to a platform pose,
:class:`~stewart_gym.tasks.cueing_frames.CueCommand`) read from the observation and its command
normalised to the env's workspace box. The algorithms themselves live in their own modules
(:mod:`baselines.classical_washout`, :mod:`baselines.optimal_washout`,
:mod:`baselines.fuzzy_washout`); this module only connects them to the env."""

from __future__ import annotations

import importlib
from typing import Any, ClassVar, Protocol

import gymnasium as gym
import numpy as np

from baselines.policy import BaselinePolicy
from stewart_gym.tasks.cueing_frames import (
    REST_SPECIFIC_FORCE,
    WORKSPACE_POSITION,
    WORKSPACE_RPY,
    CueCommand,
)


class WashoutFilter(Protocol):
    """What a washout algorithm offers: a reset and one step per control period."""

    def reset(self) -> None: ...

    def step(self, specific_force: np.ndarray, angular_velocity: np.ndarray) -> CueCommand: ...


class WashoutPolicy(BaselinePolicy):
    """A washout algorithm driving the cueing env (see the module docstring); a subclass builds
    its algorithm from :attr:`algorithm`."""

    observation_blocks: ClassVar[tuple[str, ...]] = ("vehicle_specific_force", "vehicle_angular_velocity")
    #: a washout commands poses
    env_attributes: ClassVar[dict[str, Any]] = {"action_mode": "pose"}

    def __init__(self, env: gym.Env, **parameters: Any) -> None:
        super().__init__(env)
        self.parameters = dict(parameters)
        self._scale = np.concatenate((WORKSPACE_POSITION, WORKSPACE_RPY))

    #: the algorithm's class, ``"module:Class"`` (imported when first built)
    algorithm: ClassVar[str] = ""

    def make_filter(self) -> WashoutFilter:
        """A fresh algorithm at the env's control step, with the policy's keywords."""
        return _algorithm(self.algorithm)(self.dt, **self.parameters)  # type: ignore[no-any-return]

    def initial_memory(self) -> dict[str, Any]:
        return {"filter": self.make_filter()}

    def act(self, observation: np.ndarray, memory: dict[str, Any]) -> np.ndarray:
        layout = self.observation_layout
        force = observation[layout["vehicle_specific_force"]].astype(float) + REST_SPECIFIC_FORCE
        rate = observation[layout["vehicle_angular_velocity"]].astype(float)
        command = memory["filter"].step(force, rate)
        pose = np.concatenate((command.position, command.rpy))
        return np.clip(pose / self._scale, -1.0, 1.0)


def _algorithm(path: str) -> Any:
    module, name = path.split(":")
    return getattr(importlib.import_module(module), name)


class ClassicalWashoutPolicy(WashoutPolicy):
    """Reid & Nahon's classical washout (:class:`~baselines.classical_washout.ClassicalWashout`)."""

    name = "classical_washout"
    algorithm = "baselines.classical_washout:ClassicalWashout"


class TunedClassicalWashoutPolicy(WashoutPolicy):
    """The classical washout with its tuned parameters
    (:data:`~baselines.classical_washout.TUNED_PARAMETERS`), so that the comparison is also against
    a classical design tuned for this workspace."""

    name = "classical_washout_tuned"
    algorithm = "baselines.classical_washout:ClassicalWashout"

    def make_filter(self) -> WashoutFilter:
        from baselines.classical_washout import TUNED_PARAMETERS

        return _algorithm(self.algorithm)(self.dt, **{"parameters": TUNED_PARAMETERS, **self.parameters})  # type: ignore[no-any-return]


class OptimalWashoutPolicy(WashoutPolicy):
    """Sivan's optimal washout (:class:`~baselines.optimal_washout.OptimalWashout`)."""

    name = "optimal_washout"
    algorithm = "baselines.optimal_washout:OptimalWashout"


class FuzzyWashoutPolicy(WashoutPolicy):
    """The optimal washout with the fuzzy compensator (:class:`~baselines.fuzzy_washout.FuzzyWashout`)."""

    name = "fuzzy_washout"
    algorithm = "baselines.fuzzy_washout:FuzzyWashout"


class MPCWashoutPolicy(WashoutPolicy):
    """Model-predictive cueing (:class:`~baselines.mpc_washout.MPCWashout`)."""

    name = "mpc_washout"
    algorithm = "baselines.mpc_washout:MPCWashout"


class TunedMPCWashoutPolicy(WashoutPolicy):
    """The MPC washout with its tuned settings (:data:`~baselines.mpc_washout.TUNED_SETTINGS`:
    the tilt-rate limit and two cost weights, tuned like ``classical_washout_tuned`` on the
    maneuvers, on the env's combined perceived-motion error; ``benchmarks/tune_mpc_washout.py``)."""

    name = "mpc_washout_tuned"
    algorithm = "baselines.mpc_washout:MPCWashout"

    def make_filter(self) -> WashoutFilter:
        from baselines.mpc_washout import TUNED_SETTINGS

        return _algorithm(self.algorithm)(self.dt, **{**TUNED_SETTINGS.keywords(), **self.parameters})  # type: ignore[no-any-return]
