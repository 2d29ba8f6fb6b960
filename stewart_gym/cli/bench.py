"""``stewart-gym bench``: env steps per second and their ratio to bare physics stepping."""

from __future__ import annotations

import argparse
from typing import Any

from stewart_gym.cli.options import add_env_arguments, env_kwargs, progress
from stewart_gym.envs import canonical_env_id
from stewart_gym.envs.keywords import make_env
from stewart_gym.validation import at_least

HELP = "env speed and its ratio to bare physics stepping"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The env, the steps per repeat and the repeats."""
    add_env_arguments(parser)
    parser.add_argument("--steps", type=int, default=1000)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument(
        "--against",
        metavar="ENV",
        help="also time the env against this one (default env keywords) in alternating chunks",
    )


def cmd_bench(args: argparse.Namespace) -> int:
    """Measure (:func:`stewart_gym.bench.measure_speed`) and print the figures."""
    from stewart_gym.bench import measure_speed

    env_id = canonical_env_id(args.env)
    against = None if args.against is None else canonical_env_id(args.against)
    at_least("--steps", args.steps, 1)
    at_least("--repeats", args.repeats, 1)
    env = make_env(env_id, env_kwargs(env_id, args.env_kwarg))
    base: Any = env.unwrapped
    substeps = base.model.substeps
    progress(
        f"[bench] {env_id}: {args.repeats} x {args.steps} env steps and {args.steps * substeps} bare"
        " physics steps each, interleaved in chunks, 1 core"
    )
    try:
        result = measure_speed(env, steps=args.steps, repeats=args.repeats)
    finally:
        env.close()
    print(f"env                      {env_id}")
    print(f"env steps per second     {result.env_steps_per_s:.0f}")
    print(f"real-time factor         {result.real_time_factor:.1f}x  (control dt {result.control_dt} s)")
    print(
        f"bare physics steps/s     {result.bare_physics_steps_per_s:.0f}  (physics dt {result.physics_dt} s)"
    )
    low, high = result.ratio_quartiles
    print(
        f"env / bare physics time  {result.ratio:.3f}  (median of {result.chunks} paired chunks;"
        f" quartiles {low:.3f}-{high:.3f})"
    )
    if result.physics_alone_ratio is not None:
        alone = result.physics_alone_ratio
        print(f"env / physics alone      {alone:.3f}  (median of the same chunks; the servo counted as env)")
    if against is not None:
        _print_against(env_id, against, args)
    return 0


def _print_against(env_id: str, against: str, args: argparse.Namespace) -> None:
    """Time ``env_id`` (with the command's keywords) against ``against`` in one run."""
    from stewart_gym.bench import measure_against

    progress(f"[bench] {env_id} against {against}: alternating chunks of env steps, holding actions")
    env = make_env(env_id, env_kwargs(env_id, args.env_kwarg))
    reference = make_env(against, {})
    try:
        pair = measure_against(env, reference, steps=args.steps, repeats=args.repeats)
    finally:
        env.close()
        reference.close()
    low, high = pair.ratio_quartiles
    print(f"{against:<24} {pair.reference_steps_per_s:.0f} env steps/s (same run)")
    print(
        f"time per step / {against.split('/')[-1]}  {pair.ratio:.2f}  (median of {pair.chunks} paired"
        f" chunks; quartiles {low:.2f}-{high:.2f})"
    )
