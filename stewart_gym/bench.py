"""Env speed against the bare physics of the same scene, measured in one run.

Env steps and bare physics steps (``sim.step_bare``: the plant's own per-physics-step work, no
observation, reward or checks) are timed in interleaved chunks, each chunk of env steps paired
with the bare chunk of the same simulated time that follows it; the ratio reported is the median
of the paired ratios, so that a machine whose speed drifts (shared cores, frequency scaling)
still gives a stable ratio. Speeds are from the median chunk times.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any

import gymnasium as gym
import numpy as np

from stewart_gym.validation import ConfigurationError


@dataclass(frozen=True)
class BenchResult:
    """Median speeds, the median paired env / bare time ratio and its quartiles."""

    env_steps_per_s: float
    bare_physics_steps_per_s: float
    ratio: float
    ratio_quartiles: tuple[float, float]
    control_dt: float
    physics_dt: float
    chunks: int

    @property
    def real_time_factor(self) -> float:
        return self.env_steps_per_s * self.control_dt


def measure_speed(env: gym.Env, steps: int = 1000, repeats: int = 5, chunk: int = 200) -> BenchResult:
    """Time ``repeats × steps`` env steps and the same simulated time of bare physics.

    Parameters
    ----------
    env
        The env (with ``unwrapped.sim.step_bare`` and ``unwrapped.model.substeps``).
    steps, repeats
        Env steps per repeat, and repeats.
    chunk
        Env steps per timed chunk (at most ``steps``).

    Returns
    -------
    BenchResult
    """
    if steps < 1 or repeats < 1 or chunk < 1:
        raise ConfigurationError(f"steps, repeats and chunk must be >= 1, got {steps}, {repeats}, {chunk}")
    base: Any = env.unwrapped  # a stewart_gym env: model, sim, dt
    hold = base.hold_action() if hasattr(base, "hold_action") else np.zeros(env.action_space.shape or ())
    action = np.asarray(hold, dtype=np.float32)
    substeps = base.model.substeps
    chunk = min(chunk, steps)
    env_times, bare_times = [], []
    for _ in range(repeats * max(1, steps // chunk)):
        env.reset(seed=0)
        elapsed = 0.0
        for _ in range(chunk):
            t0 = time.perf_counter()
            _, _, terminated, truncated, _ = env.step(action)
            elapsed += time.perf_counter() - t0
            if terminated or truncated:
                env.reset()
        env_times.append(elapsed)
        env.reset(seed=0)
        t0 = time.perf_counter()
        base.sim.step_bare(action, chunk * substeps)
        bare_times.append(time.perf_counter() - t0)
    env_t, bare_t = np.array(env_times), np.array(bare_times)
    low, high = np.percentile(env_t / bare_t, [25.0, 75.0])
    return BenchResult(
        env_steps_per_s=chunk / float(np.median(env_t)),
        bare_physics_steps_per_s=chunk * substeps / float(np.median(bare_t)),
        ratio=float(np.median(env_t / bare_t)),
        ratio_quartiles=(float(low), float(high)),
        control_dt=float(base.dt),
        physics_dt=float(base.model.physics_dt),
        chunks=len(env_times),
    )
