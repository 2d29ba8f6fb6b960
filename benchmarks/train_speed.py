"""Training throughput of SAC, TD3 and PPO on every env, one torch thread, with the shipped settings.

    python -m benchmarks.train_speed [--steps 3000] [--envs A,B] [--algos SAC,TD3,PPO]

For each (env, algorithm) it trains ``--steps`` steps after the warm-up (``learning_starts`` of the
off-policy algorithms, which sample without gradient steps) and prints env steps per second, the
same env's steps per second through the learning interface without training (one run, so the
ratio says what the learner costs on top of the simulation), and what a 45-minute budget buys.
"""

from __future__ import annotations

import argparse
import tempfile
import time

import gymnasium as gym
import numpy as np

from agents.train import train_agent
from agents.wrappers import LearningWrapper
from stewart_gym.envs import ENV_IDS

BUDGET_MINUTES = 45.0


def _env_steps_per_s(env_id: str, steps: int) -> float:
    env = LearningWrapper(gym.make(env_id), randomize_task=True)
    env.reset(seed=0)
    rng = np.random.default_rng(0)
    start = time.perf_counter()
    for _ in range(steps):
        _, _, terminated, truncated, _ = env.step(rng.uniform(-0.05, 0.05, env.action_space.shape))
        if terminated or truncated:
            env.reset()
    elapsed = time.perf_counter() - start
    env.close()
    return steps / elapsed


def _train_steps_per_s(env_id: str, algorithm: str, steps: int) -> float:
    warmup = 0 if algorithm == "PPO" else 1000
    with tempfile.TemporaryDirectory() as folder:
        result = train_agent(
            env_id, algorithm, timesteps=warmup + steps, path=folder, eval_every=0,
            eval_episodes=1, checkpoint_every=0, progress_s=1e9,
        )  # fmt: skip
        # the time includes the off-policy warm-up (env steps without gradient steps) and one
        # final evaluation episode, so the rate is a little optimistic for SAC/TD3
        return result.timesteps / result.seconds


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--steps", type=int, default=3000)
    parser.add_argument("--envs")
    parser.add_argument("--algos", default="SAC,TD3,PPO")
    args = parser.parse_args(argv)
    env_ids = [f"stewart_gym/{e.split('/')[-1]}" for e in args.envs.split(",")] if args.envs else ENV_IDS
    print(f"{'env':22s} {'algo':5s} {'train steps/s':>13s} {'env steps/s':>12s} {'ratio':>6s} {'45 min':>8s}")
    for env_id in env_ids:
        bare = _env_steps_per_s(env_id, args.steps)
        for algorithm in args.algos.split(","):
            rate = _train_steps_per_s(env_id, algorithm.upper(), args.steps)
            budget = rate * 60.0 * BUDGET_MINUTES
            print(
                f"{env_id.split('/')[-1]:22s} {algorithm:5s} {rate:13.0f} {bare:12.0f} {bare / rate:6.1f} "
                f"{budget / 1000:7.0f}k",
                flush=True,
            )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
