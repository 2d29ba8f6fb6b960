"""Env speed against the bare physics of the same scene, measured in one run.

Env steps and bare physics steps (``sim.step_bare``: the simulator's own work as its ``step``
does it, the actuators at every physics step and a motion system's pose servo at every control
step, with no observation, reward or checks) are timed in interleaved chunks, each chunk of env steps paired
with the bare chunk of the same simulated time that follows it; the ratio reported is the median
of the paired ratios, so that a machine whose speed drifts (shared cores, frequency scaling)
still gives a stable ratio. Speeds are from the median chunk times.

A simulator with a controller of its own inside its step (the cueing platform's pose servo) also
has ``sim.step_physics_alone``: the physics with the legs held, the servo run once per chunk.
The env is timed against that too (``physics_alone_ratio``), which counts the servo as the env's
Python rather than the plant's.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any

import gymnasium as gym
import numpy as np

from stewart_gym.validation import ConfigurationError


def _check_counts(steps: int, repeats: int, chunk: int) -> None:
    if steps < 1 or repeats < 1 or chunk < 1:
        raise ConfigurationError(f"steps, repeats and chunk must be >= 1, got {steps}, {repeats}, {chunk}")


@dataclass(frozen=True)
class BenchResult:
    """Median speeds, the median paired env / bare time ratio and its quartiles."""

    env_steps_per_s: float
    bare_physics_steps_per_s: float
    ratio: float
    ratio_quartiles: tuple[float, float]
    #: env / physics-alone time, median of the paired chunks (None: no inner controller)
    physics_alone_ratio: float | None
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
    _check_counts(steps, repeats, chunk)
    base: Any = env.unwrapped  # a stewart_gym env: model, sim, dt
    hold = base.hold_action() if hasattr(base, "hold_action") else np.zeros(env.action_space.shape or ())
    action = np.asarray(hold, dtype=np.float32)
    substeps = base.model.substeps
    chunk = min(chunk, steps)
    alone = getattr(base.sim, "step_physics_alone", None)
    env_times, bare_times, alone_times = [], [], []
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
        if alone is not None:
            env.reset(seed=0)
            t0 = time.perf_counter()
            alone(action, chunk * substeps)
            alone_times.append(time.perf_counter() - t0)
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
        physics_alone_ratio=float(np.median(env_t / np.array(alone_times))) if alone_times else None,
    )


@dataclass(frozen=True)
class PairResult:
    """Two envs stepped in alternating chunks: their median speeds, and the median of the paired
    chunk time ratios (``env`` over ``reference``) with its quartiles."""

    env_steps_per_s: float
    reference_steps_per_s: float
    ratio: float
    ratio_quartiles: tuple[float, float]
    chunks: int


def _hold(env: gym.Env) -> np.ndarray:
    base: Any = env.unwrapped
    hold = base.hold_action() if hasattr(base, "hold_action") else np.zeros(env.action_space.shape or ())
    return np.asarray(hold, dtype=np.float32)


def _timed_chunk(env: gym.Env, action: np.ndarray, steps: int) -> float:
    start = time.perf_counter()
    for _ in range(steps):
        _, _, terminated, truncated, _ = env.step(action)
        if terminated or truncated:
            env.reset()
    return time.perf_counter() - start


def measure_against(
    env: gym.Env, reference: gym.Env, steps: int = 1000, repeats: int = 5, chunk: int = 200
) -> PairResult:
    """Time ``env`` against ``reference`` in one run: chunks of ``chunk`` env steps alternate
    between the two, each holding its platform with its own holding action (``hold_action``:
    static forces for force legs, valves at null for fluid legs), so that a machine whose speed
    drifts still gives a stable ratio.

    Parameters
    ----------
    env, reference
        The two envs (compared per env step: give them the same control step for a per-second
        comparison).
    steps, repeats, chunk
        As in :func:`measure_speed`.

    Returns
    -------
    PairResult
    """
    _check_counts(steps, repeats, chunk)
    chunk = min(chunk, steps)
    pair = (env, reference)
    actions = [_hold(e) for e in pair]
    for e, action in zip(pair, actions, strict=True):
        e.reset(seed=0)
        _timed_chunk(e, action, max(1, chunk // 4))  # warm caches
    times = np.array(
        [
            [_timed_chunk(e, action, chunk) for e, action in zip(pair, actions, strict=True)]
            for _ in range(repeats * max(1, steps // chunk))
        ]
    )
    ratios = times[:, 0] / times[:, 1]
    low, high = np.percentile(ratios, [25.0, 75.0])
    speeds = chunk / np.median(times, axis=0)
    return PairResult(
        env_steps_per_s=float(speeds[0]),
        reference_steps_per_s=float(speeds[1]),
        ratio=float(np.median(ratios)),
        ratio_quartiles=(float(low), float(high)),
        chunks=len(times),
    )
