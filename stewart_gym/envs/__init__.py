"""Gymnasium environments of stewart_gym; ``ENV_IDS`` lists the registered ids."""

from __future__ import annotations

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
}

ENV_IDS: tuple[str, ...] = tuple(f"{NAMESPACE}/{name}" for name in _ENVS)


def register_envs() -> None:
    """Register every env with Gymnasium (idempotent)."""
    for name, (entry_point, max_steps) in _ENVS.items():
        env_id = f"{NAMESPACE}/{name}"
        if env_id not in gym.registry:
            gym.register(id=env_id, entry_point=entry_point, max_episode_steps=max_steps)


def canonical_env_id(name: str) -> str:
    """Accept an env id with or without the ``stewart_gym/`` prefix; raise ``ValueError`` if unknown."""
    env_id = name if name.startswith(f"{NAMESPACE}/") else f"{NAMESPACE}/{name}"
    if env_id not in ENV_IDS:
        raise ConfigurationError(f"unknown env {name!r}; known envs: {', '.join(ENV_IDS)}")
    return env_id
