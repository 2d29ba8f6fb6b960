"""The envs' rewards and metrics are made to be learned and compared: staying alive always pays,
and failing early never scores a better error than surviving."""

from __future__ import annotations

import math
from typing import Any

import gymnasium as gym
import numpy as np
import pytest

import baselines
from stewart_gym.envs import ENV_IDS
from stewart_gym.evaluation import Trajectory, run_episode, tracking_metrics
from stewart_gym.scenarios import SCENARIOS
from stewart_gym.tasks.rewards import two_kernel

#: a baseline per env that survives every scenario (the env's paper controller)
SURVIVOR = {
    "stewart_gym/StewartPosture-v0": "fl_lqr",
    "stewart_gym/StewartServo-v0": "fl_lqr",
    "stewart_gym/Puma560Tracking-v0": "computed_torque",
    "stewart_gym/StewartVibration-v0": "iff",
    "stewart_gym/StewartPneumatic-v0": "smc",
    "stewart_gym/StewartHydraulic-v0": "backstepping",
    "stewart_gym/StewartElectric-v0": "fl_lqr",
    "stewart_gym/StewartMotionCueing-v0": "optimal_washout",
}


class RandomActions:
    """Uniform random actions from a seeded generator (the untrained agent's exploration)."""

    def __init__(self, shape: tuple[int, ...], seed: int) -> None:
        self.shape, self.seed = shape, seed
        self.reset()

    def reset(self) -> None:
        self.rng = np.random.default_rng(self.seed)

    def predict(self, obs: np.ndarray, **_: Any) -> tuple[np.ndarray, None]:
        return self.rng.uniform(-1.0, 1.0, self.shape).astype(np.float32), None


def test_two_kernel_has_a_slope_far_out_and_a_peak_at_zero() -> None:
    assert two_kernel(0.0, 0.05, 0.001) == 1.0
    assert two_kernel(math.nan, 0.05, 0.001) == 0.0
    far, farther = two_kernel(0.2, 0.05, 0.001), two_kernel(0.25, 0.05, 0.001)
    assert far - farther > 1e-3  # the wide kernel still tells 200 mm from 250 mm
    assert two_kernel(0.0005, 0.05, 0.001) - two_kernel(0.001, 0.05, 0.001) > 0.1  # the narrow one


# nominal in the default run; the other scenarios (full episodes each) with -m slow
@pytest.mark.parametrize(
    "scenario", [s if s == "nominal" else pytest.param(s, marks=pytest.mark.slow) for s in SCENARIOS]
)
@pytest.mark.parametrize("env_id", ENV_IDS)
def test_a_surviving_baseline_out_earns_zero_and_random_actions(env_id: str, scenario: str) -> None:
    name = SURVIVOR[env_id]
    env = gym.make(env_id, scenario=scenario, **baselines.env_kwargs_for(name, env_id))
    survivor = run_episode(env, baselines.make(name, env), seed=0)
    zero = run_episode(env, baselines.make("zero", env), seed=0)
    random = run_episode(env, RandomActions(env.action_space.shape, 0), seed=0)
    env.close()
    assert survivor.termination is None
    assert survivor.metrics["return"] > zero.metrics["return"], (survivor.metrics["return"], zero.metrics)
    assert survivor.metrics["return"] > random.metrics["return"]
    # every step earns more than 0.9, so the return grows with the steps survived
    rewards = np.array(survivor.trajectory.rewards + zero.trajectory.rewards + random.trajectory.rewards)
    assert rewards.min() > 0.9


def test_failure_aware_rmse_counts_missing_steps_at_the_bound() -> None:
    trajectory = Trajectory()
    for _ in range(10):
        trajectory.info.append({"position_error": np.array([0.003, 0.0, 0.004])})  # 5 mm
    alone = tracking_metrics(trajectory)
    padded = tracking_metrics(trajectory, {"position_error": 0.3}, missing_steps=30)
    assert alone["rmse_position_mm"] == pytest.approx(5.0)
    # 10 steps at 5 mm and 30 at 300 mm
    assert padded["rmse_position_mm"] == pytest.approx(math.sqrt((10 * 25.0 + 30 * 300.0**2) / 40))
    assert padded["max_position_error_mm"] == pytest.approx(300.0)
    assert tracking_metrics(trajectory, {"position_error": 0.3}, missing_steps=0) == alone


@pytest.mark.parametrize("env_id", ["stewart_gym/StewartServo-v0", "stewart_gym/Puma560Tracking-v0"])
def test_failing_fast_never_looks_better_than_surviving(env_id: str) -> None:
    env = gym.make(env_id)
    zero = run_episode(env, baselines.make("zero", env), seed=0)
    survivor = run_episode(env, baselines.make(SURVIVOR[env_id], env), seed=0)
    env.close()
    metric = "rmse_position_mm" if "Servo" in env_id else "rmse_joint_mrad"
    assert zero.termination is not None and survivor.termination is None
    assert zero.metrics[metric] > survivor.metrics[metric]
    bound = env.unwrapped.failure_bounds
    assert zero.metrics[metric.replace("rmse_", "max_").replace("_mm", "_error_mm").replace(
        "_mrad", "_error_mrad")] >= 1e3 * min(bound.values())  # fmt: skip
