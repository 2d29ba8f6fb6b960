"""The policy interface shared by classical baselines and SB3 models.

A policy offers SB3's ``predict(obs, state=None, episode_start=None, deterministic=True)`` and
``reset()``. Baselines keep their controller memory (integrators, warm starts) per vectorised env
slot, so SB3's ``evaluate_policy`` can drive them on a ``VecEnv`` too.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from typing import Any, ClassVar

import gymnasium as gym
import numpy as np

from stewart_gym.validation import ConfigurationError


class BaselinePolicy(ABC):
    """A classical controller built from the env it drives.

    Subclasses implement :meth:`initial_memory` and :meth:`act`; they may read only the
    observation, the observation layout and the env's published nominal model. What a baseline
    needs of an env is declared in class attributes that :meth:`supports` checks, so the registry
    finds the envs it drives without naming them.

    Parameters
    ----------
    env
        The env to drive; ``ConfigurationError`` with :meth:`supports`'s reason if it cannot.
    """

    #: registry name, e.g. ``"fl_lqr"``
    name: str = ""
    #: nominal-model classes the design needs (empty: any model)
    model_types: ClassVar[tuple[type, ...]] = ()
    #: the model's ``effort_unit`` the design's actions are in (empty: any), e.g. ``("N",)`` for
    #: a controller that commands leg forces
    effort_units: ClassVar[tuple[str, ...]] = ()
    #: observation blocks :meth:`act` reads
    observation_blocks: ClassVar[tuple[str, ...]] = ()
    #: env attributes and the values they must have (an action or observation mode)
    env_attributes: ClassVar[dict[str, Any]] = {}
    #: env constructor keywords that give an env those attributes (see ``baselines.env_kwargs_for``)
    env_kwargs: ClassVar[dict[str, Any]] = {}

    @classmethod
    def supports(cls, env: gym.Env) -> str | None:
        """None if this baseline can drive ``env``, else the reason it cannot."""
        base = env.unwrapped
        model = getattr(base, "model", None)
        if cls.model_types and not isinstance(model, cls.model_types):
            kinds = " or ".join(t.__name__ for t in cls.model_types)
            return f"{cls.name} needs a model of type {kinds}, the env's is {type(model).__name__}"
        unit = getattr(model, "effort_unit", None)
        if cls.effort_units and unit not in cls.effort_units:
            return f"{cls.name} commands {' or '.join(cls.effort_units)}, the env's actions are in {unit}"
        layout = getattr(base, "observation_layout", {})
        missing = [block for block in cls.observation_blocks if block not in layout]
        if missing:
            return f"{cls.name} needs the observation blocks {', '.join(missing)}"
        for key, value in cls.env_attributes.items():
            actual = getattr(base, key, None)
            if actual != value:
                return f"{cls.name} needs {key}={value!r}, the env has {key}={actual!r}"
        return None

    def __init__(self, env: gym.Env) -> None:
        reason = self.supports(env)
        if reason is not None:
            raise ConfigurationError(reason)
        base: Any = env.unwrapped  # a stewart_gym env: model, layout and dt
        self.model = base.model
        self.observation_layout: dict[str, slice] = dict(base.observation_layout)
        self.observation_mode: str = getattr(base, "observation_mode", "pose")
        self.dt: float = float(base.dt)
        self.action_shape: tuple[int, ...] = tuple(env.action_space.shape or ())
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
    """No action at all: the floor every controller must clear.

    Parameters
    ----------
    env
        Any env of the package.
    """

    name = "zero"

    def initial_memory(self) -> dict[str, Any]:
        return {}

    def act(self, observation: np.ndarray, memory: dict[str, Any]) -> np.ndarray:
        return np.zeros(self.action_shape)
