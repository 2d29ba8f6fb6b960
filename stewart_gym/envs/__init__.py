"""Gymnasium environments of stewart_gym; ``ENV_IDS`` lists the registered ids."""

from __future__ import annotations

import importlib
import typing
from collections.abc import Collection

import gymnasium as gym

from stewart_gym.validation import ConfigurationError

NAMESPACE = "stewart_gym"

#: env name with its version (without namespace) -> (entry point, max_episode_steps[, keywords]).
#: Versions stand side by side: a revision that changes an env's results registers a new
#: version (``StewartPosture-v1``, with the keywords that set its new defaults, or a new class)
#: and leaves the old one as it was; an env's name is its registration's (``SimEnv.env_name``).
_ENVS: dict[str, tuple[str, int] | tuple[str, int, dict[str, object]]] = {
    "StewartPosture-v0": ("stewart_gym.envs.stewart_posture:StewartPostureEnv", 1000),
    "Puma560Tracking-v0": ("stewart_gym.envs.puma560:Puma560TrackingEnv", 500),
    "StewartVibration-v0": ("stewart_gym.envs.stewart_vibration:StewartVibrationEnv", 500),
    "StewartServo-v0": ("stewart_gym.envs.stewart_servo:StewartServoEnv", 1000),
    "StewartPneumatic-v0": ("stewart_gym.envs.stewart_pneumatic:StewartPneumaticEnv", 1000),
    "StewartHydraulic-v0": ("stewart_gym.envs.stewart_hydraulic:StewartHydraulicEnv", 1000),
    "StewartElectric-v0": ("stewart_gym.envs.stewart_electric:StewartElectricEnv", 1000),
    "StewartMotionCueing-v0": ("stewart_gym.envs.stewart_motion_cueing:StewartMotionCueingEnv", 2000),
}

ENV_IDS: tuple[str, ...] = tuple(f"{NAMESPACE}/{name}" for name in _ENVS)


def register_envs() -> None:
    """Register every env with Gymnasium (idempotent)."""
    for name, (entry_point, max_steps, *keywords) in _ENVS.items():
        env_id = f"{NAMESPACE}/{name}"
        if env_id not in gym.registry:
            kwargs = dict(keywords[0]) if keywords else {}
            gym.register(id=env_id, entry_point=entry_point, max_episode_steps=max_steps, kwargs=kwargs)


def canonical_env_id(name: str, known: Collection[str] | None = None) -> str:
    """``name`` as registered with Gymnasium: a bare stewart_gym name gets its namespace, and
    ``"module:id"`` (the form ``gymnasium.make`` takes) imports ``module`` first, so that an env
    another package registers on import is found.

    Parameters
    ----------
    name : str
        An env id, with or without the ``stewart_gym/`` prefix, or ``"module:id"``.
    known : collection of str, optional
        The ids accepted (default: every id registered with Gymnasium).

    Raises
    ------
    ConfigurationError
        If the module does not import, or neither ``name`` nor its namespaced form is known.
    """
    if ":" in name:
        module, _, name = name.partition(":")
        try:
            importlib.import_module(module)
        except ImportError as error:
            raise ConfigurationError(f"env: cannot import module {module!r} ({error})") from None
    ids = gym.registry if known is None else known
    for env_id in (name, f"{NAMESPACE}/{name}"):
        if env_id in ids:
            return env_id
    raise ConfigurationError(
        f"unknown env {name!r}; known envs: {', '.join(ENV_IDS)}, any id registered with Gymnasium, "
        "or module:id"
    )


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
