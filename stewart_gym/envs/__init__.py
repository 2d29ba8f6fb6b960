"""Gymnasium environments of stewart_gym; ``ENV_IDS`` lists the registered ids."""

from __future__ import annotations

import importlib
import typing
from collections.abc import Collection

import gymnasium as gym

from stewart_gym.validation import ConfigurationError

NAMESPACE = "stewart_gym"

#: env name (without namespace) -> (entry point, max_episode_steps)
_ENVS: dict[str, tuple[str, int]] = {
    "StewartPosture-v0": ("stewart_gym.envs.stewart_posture:StewartPostureEnv", 1000),
    "Puma560Tracking-v0": ("stewart_gym.envs.puma560:Puma560TrackingEnv", 500),
    "StewartVibration-v0": ("stewart_gym.envs.stewart_vibration:StewartVibrationEnv", 500),
    "StewartServo-v0": ("stewart_gym.envs.stewart_servo:StewartServoEnv", 1000),
    "StewartPneumatic-v0": ("stewart_gym.envs.stewart_pneumatic:StewartPneumaticEnv", 1000),
    "StewartHydraulic-v0": ("stewart_gym.envs.stewart_hydraulic:StewartHydraulicEnv", 1000),
    "StewartMotionCueing-v0": ("stewart_gym.envs.stewart_motion_cueing:StewartMotionCueingEnv", 2000),
}

ENV_IDS: tuple[str, ...] = tuple(f"{NAMESPACE}/{name}" for name in _ENVS)


def register_envs() -> None:
    """Register every env with Gymnasium (idempotent)."""
    for name, (entry_point, max_steps) in _ENVS.items():
        env_id = f"{NAMESPACE}/{name}"
        if env_id not in gym.registry:
            gym.register(id=env_id, entry_point=entry_point, max_episode_steps=max_steps)


def canonical_env_id(name: str, known: Collection[str] = ENV_IDS) -> str:
    """``name`` as registered with Gymnasium: a bare stewart_gym name gets its namespace.

    Parameters
    ----------
    name : str
        An env id, with or without the ``stewart_gym/`` prefix.
    known : collection of str
        The ids accepted: the package's envs (default), or ``gymnasium.registry`` for any
        registered env (the baselines' registry, which drives test envs too).

    Raises
    ------
    ConfigurationError
        If neither ``name`` nor its namespaced form is in ``known``.
    """
    for env_id in (name, f"{NAMESPACE}/{name}"):
        if env_id in known:
            return env_id
    raise ConfigurationError(f"unknown env {name!r}; known envs: {', '.join(ENV_IDS)}")


def env_class(env_id: str) -> type[gym.Env]:
    """The class registered as ``env_id`` (imported, not instantiated, where the entry point is a
    ``"module:Class"`` string)."""
    entry_point = gym.spec(env_id).entry_point
    if isinstance(entry_point, str):
        module, name = entry_point.split(":")
        return typing.cast(type[gym.Env], getattr(importlib.import_module(module), name))
    if isinstance(entry_point, type):
        return entry_point
    env = gym.make(env_id)  # a factory function: the class is what it builds
    try:
        return type(env.unwrapped)
    finally:
        env.close()
