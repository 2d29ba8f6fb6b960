"""Episode runner and metrics shared by the CLI, the tests and the agents.

Metrics are failure-aware: the steps an episode did not live (it terminated before the registered
``max_episode_steps``) count at the env's declared failure bound (``failure_bounds``, e.g. 300 mm
of position error on the posture platform), so failing fast never looks better than surviving.

Any object with SB3's ``predict(obs, state, episode_start, deterministic)`` (and optionally
``reset()``) is a policy here. Metrics carry their unit in their name; the summary of a set of
episodes gives ``mean``, ``std`` and ``worst`` for every metric.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol

import gymnasium as gym
import numpy as np

from stewart_gym.cueing_metrics import cueing_metrics, failure_padding
from stewart_gym.statistics import Interval, mean_interval
from stewart_gym.validation import ConfigurationError

AXES_POSITION = ("x", "y", "z")
AXES_ORIENTATION = ("roll", "pitch", "yaw")


class Policy(Protocol):
    def predict(
        self,
        observation: np.ndarray,
        state: Any = None,
        episode_start: np.ndarray | None = None,
        deterministic: bool = True,
    ) -> tuple[np.ndarray, Any]: ...


@dataclass
class Trajectory:
    """Per-step record of one episode (arrays stacked over steps)."""

    time: list[float] = field(default_factory=list)
    info: list[dict[str, Any]] = field(default_factory=list)
    actions: list[np.ndarray] = field(default_factory=list)
    rewards: list[float] = field(default_factory=list)
    frames: list[np.ndarray] = field(default_factory=list)
    #: per step, what the policy reports about itself (``policy.diagnostics()`` if it has one),
    #: e.g. a state estimate; it belongs to the observation the action was computed from
    policy_info: list[dict[str, Any]] = field(default_factory=list)

    def stack(self, key: str) -> np.ndarray:
        return np.array([i[key] for i in self.info], dtype=float)


@dataclass
class EpisodeResult:
    metrics: dict[str, float]
    trajectory: Trajectory
    termination: str | None


def _lower_is_better(name: str) -> bool:
    return name not in ("return", "episode_length") and not name.startswith("reduction_vs_")


def _error_metrics(errors: np.ndarray, scale: float, unit: str, total: str, axes: Sequence[str]) -> dict:
    e = errors * scale
    metrics = {
        f"rmse_{total}_{unit}": float(np.sqrt(np.mean(np.sum(e**2, axis=1)))),
        f"max_{total}_error_{unit}": float(np.max(np.linalg.norm(e, axis=1))),
    }
    for k, axis in enumerate(axes):
        metrics[f"rmse_{axis}_{unit}"] = float(np.sqrt(np.mean(e[:, k] ** 2)))
        metrics[f"max_error_{axis}_{unit}"] = float(np.max(np.abs(e[:, k])))
    return metrics


def _effort_metrics(values: np.ndarray, quantity: str, unit: str) -> dict[str, float]:
    return {
        f"rms_{quantity}_{unit}": float(np.sqrt(np.mean(values**2))),
        f"peak_{quantity}_{unit}": float(np.max(np.abs(values))),
    }


#: info key -> function of the stacked per-step values giving named metrics. Envs of every family
#: report their tracking error and effort under one of these keys, in SI units.
METRIC_EXTRACTORS: dict[str, Callable[[np.ndarray], dict[str, float]]] = {
    "position_error": lambda e: _error_metrics(e, 1e3, "mm", "position", AXES_POSITION),
    "orientation_error": lambda e: _error_metrics(e, 180.0 / math.pi, "deg", "orientation", AXES_ORIENTATION),
    "joint_error": lambda e: _error_metrics(
        e, 1e3, "mrad", "joint", [f"q{k + 1}" for k in range(e.shape[1])]
    ),
    "leg_forces": lambda f: _effort_metrics(f, "force", "n"),
    "joint_torques": lambda tau: _effort_metrics(tau, "torque", "nm"),
}


def _isolation_metrics(pairs: np.ndarray) -> dict[str, float]:
    """RMS payload and base acceleration (norm over axes) and their ratio in dB (negative: isolated).

    ``pairs`` stacks ``[payload acceleration (3), base acceleration (3)]`` per step, m/s².
    """
    payload = float(np.sqrt(np.mean(np.sum(pairs[:, :3] ** 2, axis=1))))
    base = float(np.sqrt(np.mean(np.sum(pairs[:, 3:6] ** 2, axis=1))))
    ratio = 20.0 * math.log10(payload / base) if payload > 0.0 and base > 0.0 else math.nan
    return {
        "rms_payload_acceleration_mps2": payload,
        "rms_base_acceleration_mps2": base,
        "isolation_db": ratio,
    }


METRIC_EXTRACTORS["isolation_accelerations"] = _isolation_metrics
METRIC_EXTRACTORS["cueing_signals"] = cueing_metrics


def _uniform_padding(values: np.ndarray, bound: float, missing: int) -> np.ndarray:
    """``missing`` rows at the error norm ``bound``, equal on every axis."""
    width = values.shape[1]
    return np.repeat(np.full((1, width), bound / math.sqrt(width)), missing, axis=0)


def _isolation_padding(values: np.ndarray, bound: float, missing: int) -> np.ndarray:
    """``missing`` ``isolation_accelerations`` rows: the payload half at the norm ``bound``, the
    base half repeating the episode's RMS base acceleration per axis."""
    row = np.empty(values.shape[1])
    row[:3] = bound / math.sqrt(3.0)
    row[3:] = np.sqrt(np.mean(values[:, 3:] ** 2, axis=0))
    return np.repeat(row[None, :], missing, axis=0)


#: info key -> the rows that stand for the steps a failed episode did not live, from the episode's
#: stacked values, the env's bound and the missing step count (default: :func:`_uniform_padding`)
FAILURE_PADDINGS: dict[str, Callable[[np.ndarray, float, int], np.ndarray]] = {
    "isolation_accelerations": _isolation_padding,
    "cueing_signals": failure_padding,
}


def tracking_metrics(
    trajectory: Trajectory, failure_bounds: dict[str, float] | None = None, missing_steps: int = 0
) -> dict[str, float]:
    """Every metric of :data:`METRIC_EXTRACTORS` whose info key the env reports.

    Failure-aware: where an episode ended ``missing_steps`` before its horizon and the env declares
    a bound for an info key (``env.unwrapped.failure_bounds``), the missing steps count at that
    bound, so a policy that fails early never scores a better error than one that survives.
    """
    metrics: dict[str, float] = {}
    if not trajectory.info:
        return metrics
    first = trajectory.info[0]
    bounds = failure_bounds or {}
    for key, extract in METRIC_EXTRACTORS.items():
        if key in first:
            values = trajectory.stack(key)
            if missing_steps > 0 and key in bounds:
                padding = FAILURE_PADDINGS.get(key, _uniform_padding)
                values = np.vstack((values, padding(values, bounds[key], missing_steps)))
            metrics.update(extract(values))
    return metrics


def run_episode(
    env: gym.Env,
    policy: Policy,
    seed: int | None = None,
    options: dict[str, Any] | None = None,
    record_frames: bool = False,
) -> EpisodeResult:
    """Run one episode to termination or truncation and compute its metrics."""
    if hasattr(policy, "reset"):
        policy.reset()
    obs, _ = env.reset(seed=seed, options=options)
    trajectory = Trajectory()
    dt = float(getattr(env.unwrapped, "dt", 0.0))
    if record_frames:
        trajectory.frames.append(np.asarray(env.render()))
    episode_start = np.array([True])
    termination: str | None = None
    while True:
        action, _ = policy.predict(obs, state=None, episode_start=episode_start, deterministic=True)
        episode_start = np.array([False])
        if hasattr(policy, "diagnostics"):
            trajectory.policy_info.append(policy.diagnostics())
        obs, reward, terminated, truncated, info = env.step(action)
        trajectory.time.append(float(info.get("time", len(trajectory.time) * dt)))
        trajectory.info.append(info)
        trajectory.actions.append(np.asarray(action, dtype=float))
        trajectory.rewards.append(float(reward))
        if record_frames:
            trajectory.frames.append(np.asarray(env.render()))
        if terminated or truncated:
            termination = info.get("termination") if terminated else None
            if terminated and termination is None:
                termination = "terminated"
            break
    horizon = env.spec.max_episode_steps if env.spec is not None else None
    missing = max(0, horizon - len(trajectory.rewards)) if (termination and horizon) else 0
    metrics = tracking_metrics(trajectory, getattr(env.unwrapped, "failure_bounds", None), missing)
    metrics["return"] = float(np.sum(trajectory.rewards))
    metrics["episode_length"] = float(len(trajectory.rewards))
    metrics["failure_rate"] = 1.0 if termination is not None else 0.0
    return EpisodeResult(metrics=metrics, trajectory=trajectory, termination=termination)


def summarize(episodes: Sequence[dict[str, float]]) -> dict[str, dict[str, float]]:
    """``{metric: {mean, std, worst}}`` over episodes; worst is the max, or the min for return."""
    names = sorted({k for e in episodes for k in e})
    summary: dict[str, dict[str, float]] = {}
    for name in names:
        values = np.array([e[name] for e in episodes if name in e], dtype=float)
        worst = float(values.max() if _lower_is_better(name) else values.min())
        summary[name] = {
            "mean": float(values.mean()),
            "std": float(values.std()),
            "worst": worst,
        }
    return summary


@dataclass
class Evaluation:
    policy: str
    scenario: str
    episodes: list[dict[str, float]]
    terminations: list[str | None]

    def summary(self) -> dict[str, dict[str, float]]:
        return summarize(self.episodes)

    def intervals(self) -> dict[str, Interval]:
        """Each metric's mean over episodes with its 95 % percentile-bootstrap interval
        (:func:`stewart_gym.statistics.mean_interval`)."""
        names = sorted({k for e in self.episodes for k in e})
        return {name: _interval([e[name] for e in self.episodes if name in e]) for name in names}

    def row(self) -> dict[str, Any]:
        """One JSON row of ``stewart-gym compare``: policy, scenario, episodes, then per metric
        ``{mean, std, worst, ci95_low, ci95_high, values}`` (``values``: one per episode, in
        seed order, so that two rows of the same seeds pair up)."""
        summary, intervals = self.summary(), self.intervals()
        metrics = {
            name: {
                **stats,
                "ci95_low": intervals[name].low,
                "ci95_high": intervals[name].high,
                "values": [float(e[name]) for e in self.episodes if name in e],
            }
            for name, stats in summary.items()
        }
        return {"policy": self.policy, "scenario": self.scenario, "episodes": len(self.episodes), **metrics}


def evaluate(
    make_env: Callable[[], gym.Env],
    make_policy: Callable[[gym.Env], Policy],
    policy_name: str,
    scenario: str,
    episodes: int = 3,
    seed: int = 0,
    progress: Callable[[int, int, EpisodeResult], None] | None = None,
    draw: Callable[[int], tuple[Any, gym.Env]] | None = None,
) -> Evaluation:
    """Run ``episodes`` seeded episodes (seeds ``seed, seed+1, ...``) in one env instance; with
    ``draw`` (the benchmark protocol, :func:`stewart_gym.protocols.draw_episode` bound to an env
    and scenario), each episode in the env ``draw(seed + k)`` builds, with its own policy, reset
    seed and options."""
    if episodes < 1:
        raise ConfigurationError(f"episodes must be >= 1, got {episodes}")
    if draw is not None:
        return _evaluate_drawn(draw, make_policy, policy_name, scenario, episodes, seed, progress)
    env = make_env()
    try:
        policy = make_policy(env)
        results: list[dict[str, float]] = []
        terminations: list[str | None] = []
        for k in range(episodes):
            result = run_episode(env, policy, seed=seed + k)
            results.append(result.metrics)
            terminations.append(result.termination)
            if progress is not None:
                progress(k + 1, episodes, result)
    finally:
        env.close()
    return Evaluation(policy_name, scenario, results, terminations)


def _interval(values: list[float]) -> Interval:
    """:func:`mean_interval`, or the mean with no interval (NaN ends) where a value is not finite
    (a correlation of a still signal, say)."""
    if all(math.isfinite(v) for v in values):
        return mean_interval(values)
    mean = float(np.mean(values))
    return Interval(mean, math.nan, math.nan)


def _evaluate_drawn(
    draw: Callable[[int], tuple[Any, gym.Env]],
    make_policy: Callable[[gym.Env], Policy],
    policy_name: str,
    scenario: str,
    episodes: int,
    seed: int,
    progress: Callable[[int, int, EpisodeResult], None] | None,
) -> Evaluation:
    results: list[dict[str, float]] = []
    terminations: list[str | None] = []
    for k in range(episodes):
        episode, env = draw(seed + k)
        try:
            result = run_episode(env, make_policy(env), seed=episode.seed, options=episode.options)
        finally:
            env.close()
        results.append(result.metrics)
        terminations.append(result.termination)
        if progress is not None:
            progress(k + 1, episodes, result)
    return Evaluation(policy_name, scenario, results, terminations)


def format_value(value: float) -> str:
    """Compact number formatting for tables."""
    if not math.isfinite(value):
        return str(value)
    magnitude = abs(value)
    if magnitude >= 1000:
        return f"{value:.0f}"
    if magnitude >= 10:
        return f"{value:.1f}"
    return f"{value:.3g}"
