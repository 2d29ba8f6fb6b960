"""Load a saved SB3 agent so that the evaluation harness can run it like a baseline."""

from __future__ import annotations

import os
from typing import Any

import gymnasium as gym

ALGORITHMS = ("PPO", "SAC", "TD3", "A2C", "DDPG")


def load_agent(path: str, env: gym.Env) -> Any:
    """Load ``path`` (an SB3 ``.zip``), trying the algorithms in :data:`ALGORITHMS` in turn."""
    if not os.path.exists(path):
        raise ValueError(f"no saved agent at {path!r}")
    try:
        import stable_baselines3 as sb3
    except ImportError as error:
        raise ValueError("loading agents needs stable-baselines3: pip install 'stewart-gym[rl]'") from error
    errors = []
    for name in ALGORITHMS:
        try:
            return getattr(sb3, name).load(path, env=None, device="cpu")
        except Exception as error:  # noqa: BLE001 - the next algorithm may be the right one
            errors.append(f"{name}: {type(error).__name__}")
    raise ValueError(f"{path!r} is not a saved SB3 agent ({'; '.join(errors)})")
