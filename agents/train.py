"""Train a stable-baselines3 agent on a stewart_gym env.

The agent sees exactly what the baselines see (the env's observation) and is judged by the same
harness (``stewart-gym compare ENV --policies sb3:PATH``).
"""

from __future__ import annotations

import sys
import time
from dataclasses import dataclass
from typing import Any

import gymnasium as gym

#: Defaults per algorithm: continuous-control settings in the spirit of the SB3 zoo for
#: MuJoCo-like tasks, scaled down to what two CPU cores train in minutes.
HYPERPARAMETERS: dict[str, dict[str, Any]] = {
    "SAC": {"learning_rate": 3e-4, "buffer_size": 200_000, "batch_size": 256, "learning_starts": 1000},
    "TD3": {"learning_rate": 1e-3, "buffer_size": 200_000, "batch_size": 256, "learning_starts": 1000},
    "PPO": {"learning_rate": 3e-4, "n_steps": 2048, "batch_size": 64, "gae_lambda": 0.95},
}


@dataclass
class TrainingResult:
    path: str
    timesteps: int
    seconds: float


def train_agent(
    env_id: str,
    algorithm: str = "SAC",
    timesteps: int = 50_000,
    seed: int = 0,
    env_kwargs: dict[str, Any] | None = None,
    path: str = "agent.zip",
    progress: bool = True,
    **overrides: Any,
) -> TrainingResult:
    """Train ``algorithm`` on ``env_id`` for ``timesteps`` steps and save it to ``path``.

    Pass ``env_kwargs={"reference": "random"}`` on the Stewart envs so that every (seeded) episode
    differs. Raises ``ValueError`` for an unknown algorithm or a non-positive number of timesteps.
    """
    algorithm = algorithm.upper()
    if algorithm not in HYPERPARAMETERS:
        raise ValueError(f"algorithm must be one of {', '.join(HYPERPARAMETERS)}, got {algorithm!r}")
    if timesteps < 1:
        raise ValueError(f"timesteps must be >= 1, got {timesteps}")
    try:
        import stable_baselines3 as sb3
        from stable_baselines3.common.callbacks import BaseCallback
        from stable_baselines3.common.monitor import Monitor
    except ImportError as error:
        raise ValueError("training needs stable-baselines3: pip install 'stewart-gym[rl]'") from error

    kwargs = dict(env_kwargs or {})
    env = Monitor(gym.make(env_id, **kwargs))

    class _Progress(BaseCallback):
        def __init__(self) -> None:
            super().__init__()
            self._last = 0.0

        def _on_step(self) -> bool:
            now = time.perf_counter()
            if progress and (now - self._last > 5.0 or self.num_timesteps == timesteps):
                self._last = now
                print(f"[train] {self.num_timesteps}/{timesteps} steps", file=sys.stderr, flush=True)
            return True

    params = {**HYPERPARAMETERS[algorithm], **overrides}
    model = getattr(sb3, algorithm)("MlpPolicy", env, seed=seed, verbose=0, device="cpu", **params)
    start = time.perf_counter()
    model.learn(total_timesteps=timesteps, callback=_Progress())
    seconds = time.perf_counter() - start
    model.save(path)
    env.close()
    return TrainingResult(path=path, timesteps=timesteps, seconds=seconds)
