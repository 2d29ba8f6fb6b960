"""What a leg actuator with state costs: env steps per second of a pneumatic-leg platform
against the force-leg platform it is built on, measured in one run.

    python -m benchmarks.leg_actuator_speed [--steps 200] [--repeats 7] [--env StewartPneumatic-v0]

Both envs hold their platform at home with their own holding action (force legs: the static
forces; pneumatic legs: valves at null). Chunks of ``--steps`` env steps alternate between the
two envs, and the ratio printed is the median of the paired chunk ratios (time of the actuator
env over time of ``StewartPosture-v0``), with its quartiles, so that a machine whose speed drifts
still gives a stable ratio. ``stewart-gym bench ENV`` gives each env's real-time factor and its
env/bare-physics ratio.
"""

from __future__ import annotations

import argparse
import time

import gymnasium as gym
import numpy as np

import stewart_gym  # noqa: F401  (registers the envs)

REFERENCE = "stewart_gym/StewartPosture-v0"


def _chunk(env: gym.Env, action: np.ndarray, steps: int) -> float:
    start = time.perf_counter()
    for _ in range(steps):
        _, _, terminated, truncated, _ = env.step(action)
        if terminated or truncated:
            env.reset()
    return time.perf_counter() - start


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=200)
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--env", default="StewartPneumatic-v0")
    args = parser.parse_args(argv)
    env_id = args.env if "/" in args.env else f"stewart_gym/{args.env}"
    envs = [gym.make(REFERENCE).unwrapped, gym.make(env_id).unwrapped]
    actions = [np.asarray(env.hold_action(), dtype=np.float32) for env in envs]
    for env, action in zip(envs, actions, strict=True):
        env.reset(seed=0)
        _chunk(env, action, args.steps // 4)  # warm caches
    times = np.array(
        [
            [_chunk(env, a, args.steps) for env, a in zip(envs, actions, strict=True)]
            for _ in range(args.repeats)
        ]
    )
    ratios = times[:, 1] / times[:, 0]
    speeds = args.steps / np.median(times, axis=0)
    print(f"{REFERENCE}: {speeds[0]:.0f} env steps/s")
    print(f"{env_id}: {speeds[1]:.0f} env steps/s")
    q1, median, q3 = np.percentile(ratios, [25, 50, 75])
    print(
        f"time ratio {env_id.split('/')[-1]} / StewartPosture-v0: {median:.2f} (quartiles {q1:.2f}-{q3:.2f})"
    )
    for env in envs:
        env.close()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
