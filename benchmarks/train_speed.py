"""Training throughput of SAC, TD3, PPO and sb3-contrib's TQC, CrossQ and RecurrentPPO on every
env, one torch thread, with the shipped settings; and the speed-up of ``--n-envs``.

    python -m benchmarks.train_speed [--steps 3000] [--envs A,B] [--algos SAC,TD3,PPO,TQC,CrossQ,RecurrentPPO]
    python -m benchmarks.train_speed --envs StewartPosture-v0 --algos PPO --n-envs 1,2 --steps 8192

For each (env, algorithm) it trains ``--steps`` steps after the warm-up (``learning_starts`` of the
off-policy algorithms, which sample without gradient steps) and prints env steps per second, the
same env's steps per second through the learning interface without training (one run, so the
ratio says what the learner costs on top of the simulation), and what a 45-minute budget buys.
With ``--n-envs 1,2`` each (env, algorithm) trains once per count of training envs (worker
processes when more than one), one after the other in this run, and the last column is the
speed-up over the first count. The rate counts from the first step to the last (the workers'
start is not in it), the final evaluation episode included. Algorithms whose package is not
installed (sb3-contrib) are skipped with a note.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time

import gymnasium as gym
import numpy as np

from agents.algorithms import algorithm_info, check_algorithm
from agents.train import train_agent
from agents.wrappers import LearningWrapper
from stewart_gym.envs import ENV_IDS
from stewart_gym.validation import ConfigurationError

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


def _train_steps_per_s(env_id: str, algorithm: str, steps: int, n_envs: int = 1) -> float:
    warmup = 1000 if algorithm_info(algorithm).off_policy else 0
    with tempfile.TemporaryDirectory() as folder:
        result = train_agent(
            env_id, algorithm, timesteps=warmup + steps, path=folder, eval_every=0,
            eval_episodes=1, checkpoint_every=0, progress_s=1e9, n_envs=n_envs,
        )  # fmt: skip
        # the time includes the off-policy warm-up (env steps without gradient steps) and one
        # final evaluation episode, so the rate is a little optimistic for SAC/TD3
        return result.timesteps / result.seconds


def _available(names: str) -> list[str]:
    algorithms = []
    for name in names.split(","):
        try:
            algorithms.append(check_algorithm(name, "--algos"))
        except ConfigurationError as error:
            print(f"[train-speed] skipped: {error}", file=sys.stderr)
    return algorithms


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--steps", type=int, default=3000)
    parser.add_argument("--envs")
    parser.add_argument("--algos", default="SAC,TD3,PPO,TQC,CrossQ,RecurrentPPO")
    parser.add_argument("--n-envs", default="1", metavar="N1,N2", help="training envs per run (default 1)")
    args = parser.parse_args(argv)
    env_ids = [f"stewart_gym/{e.split('/')[-1]}" for e in args.envs.split(",") if e] if args.envs else ENV_IDS
    counts = [int(n) for n in args.n_envs.split(",")]
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(f"[train-speed] {os.cpu_count()} CPUs, load average {load:.2f} at the start", file=sys.stderr)
    header = (
        f"{'env':22s} {'algo':12s} {'n_envs':>6s} {'train steps/s':>13s} {'env steps/s':>12s} {'ratio':>6s}"
    )
    print(f"{header} {'45 min':>8s} {'speed-up':>8s}")
    for env_id in env_ids:
        bare = _env_steps_per_s(env_id, args.steps)
        for algorithm in _available(args.algos):
            first = None
            for n_envs in counts:
                rate = _train_steps_per_s(env_id, algorithm, args.steps, n_envs)
                first = first or rate
                budget = rate * 60.0 * BUDGET_MINUTES
                print(
                    f"{env_id.split('/')[-1]:22s} {algorithm:12s} {n_envs:6d} {rate:13.0f} {bare:12.0f} "
                    f"{bare / rate:6.1f} {budget / 1000:7.0f}k {rate / first:7.2f}x",
                    flush=True,
                )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
