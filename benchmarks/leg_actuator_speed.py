"""What a leg actuator with state costs: env steps per second of a fluid-leg platform against the
force-leg platform it is built on, measured in one run (``stewart_gym.bench.measure_against``;
the same as ``stewart-gym bench ENV --against StewartPosture-v0``).

    python -m benchmarks.leg_actuator_speed [--steps 200] [--repeats 7] [--env StewartPneumatic-v0]

Both envs hold their platform at home with their own holding action (force legs: the static
forces; fluid legs: valves at null). Chunks of ``--steps`` env steps alternate between the two
envs, and the ratio printed is the median of the paired chunk ratios (time of the actuator env over
time of ``StewartPosture-v0``), with its quartiles.
"""

from __future__ import annotations

import argparse

import gymnasium as gym

import stewart_gym  # noqa: F401  (registers the envs)
from stewart_gym.bench import measure_against

REFERENCE = "stewart_gym/StewartPosture-v0"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=200)
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--env", default="StewartPneumatic-v0")
    args = parser.parse_args(argv)
    env_id = args.env if "/" in args.env else f"stewart_gym/{args.env}"
    env, reference = gym.make(env_id), gym.make(REFERENCE)
    try:
        pair = measure_against(env, reference, steps=args.steps, repeats=args.repeats, chunk=args.steps)
    finally:
        env.close()
        reference.close()
    print(f"{REFERENCE}: {pair.reference_steps_per_s:.0f} env steps/s")
    print(f"{env_id}: {pair.env_steps_per_s:.0f} env steps/s")
    q1, q3 = pair.ratio_quartiles
    print(
        f"time ratio {env_id.split('/')[-1]} / StewartPosture-v0: {pair.ratio:.2f}"
        f" (quartiles {q1:.2f}-{q3:.2f})"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
