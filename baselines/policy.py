"""The policy interface shared by classical baselines and SB3 models.

A policy offers SB3's ``predict(obs, state=None, episode_start=None, deterministic=True)`` and
``reset()``. Baselines keep their controller memory (integrators, warm starts) per vectorised env
slot, so SB3's ``evaluate_policy`` can drive them on a ``VecEnv`` too.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from typing import Any

import gymnasium as gym
import numpy as np


class BaselinePolicy(ABC):
    """A classical controller built from the env it drives.

    Subclasses implement :meth:`initial_memory` and :meth:`act`; they may read only the
    observation, the observation layout and the env's published nominal model.
    """

    #: registry name, e.g. ``"fl_lqr"``
    name: str = ""

    def __init__(self, env: gym.Env) -> None:
        base = env.unwrapped
        self.model = base.model
        self.observation_layout: dict[str, slice] = dict(base.observation_layout)
        self.observation_mode: str = getattr(base, "observation_mode", "pose")
        self.dt: float = float(base.dt)
        self.action_shape = env.action_space.shape
        self._memories: list[dict[str, Any]] = []

    @abstractmethod
    def initial_memory(self) -> dict[str, Any]:
        """Controller memory at the start of an episode."""

    @abstractmethod
    def act(self, observation: np.ndarray, memory: dict[str, Any]) -> np.ndarray:
        """Normalised action for one observation; may update ``memory`` in place."""

    def reset(self) -> None:
        """Forget all controller memory (call at the start of every episode)."""
        self._memories = []

    def predict(
        self,
        observation: np.ndarray,
        state: Any = None,
        episode_start: np.ndarray | None = None,
        deterministic: bool = True,
    ) -> tuple[np.ndarray, Any]:
        """SB3-compatible call; ``observation`` may be one observation or a batch."""
        obs = np.asarray(observation, dtype=np.float64)
        batched = obs.ndim == 2
        batch = obs if batched else obs[None, :]
        while len(self._memories) < len(batch):
            self._memories.append(self.initial_memory())
        if episode_start is not None:
            for i, start in enumerate(np.atleast_1d(episode_start)):
                if start:
                    self._memories[i] = self.initial_memory()
        actions = np.stack(
            [np.clip(self.act(o, self._memories[i]), -1.0, 1.0) for i, o in enumerate(batch)]
        ).astype(np.float32)
        return (actions if batched else actions[0]), state


class ZeroPolicy(BaselinePolicy):
    """No action at all: the floor every controller must clear."""

    name = "zero"

    def initial_memory(self) -> dict[str, Any]:
        return {}

    def act(self, observation: np.ndarray, memory: dict[str, Any]) -> np.ndarray:
        return np.zeros(self.action_shape)
