"""``stewart-gym transmissibility``: stepped-sine |T(f)| and phase of StewartVibration-v0 under a
baseline, as a table, JSON and a Bode plot beside the linear model's curve
(:mod:`stewart_gym.transmissibility`)."""

from __future__ import annotations

import argparse
import math
from typing import Any

import numpy as np

import baselines
from stewart_gym.cli.options import add_env_arguments, env_kwargs, progress
from stewart_gym.envs import canonical_env_id
from stewart_gym.envs.keywords import make_env
from stewart_gym.outputs import check_output, check_outputs, check_plot, write_outputs
from stewart_gym.transmissibility import (
    frequency_grid,
    measure_transmissibility,
    model_feedback,
    plot_bode,
    write_json,
)
from stewart_gym.validation import ConfigurationError, non_negative

HELP = "stepped-sine |T(f)| and phase from simulation"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The env, the policy, the axis, the frequency grid, the settling time and the files."""
    add_env_arguments(parser)
    parser.add_argument("--policy", default="passive")
    parser.add_argument("--axis", choices=("x", "y", "z"), default="z")
    parser.add_argument("--fmin", type=float, default=5.0)
    parser.add_argument("--fmax", type=float, default=200.0)
    parser.add_argument("--points", type=int, default=30)
    parser.add_argument("--settle", type=float, default=1.5, help="seconds discarded per frequency")
    parser.add_argument("--json", metavar="FILE")
    parser.add_argument("--plot", metavar="FILE", help="Bode plot with the linear model's curve")


def cmd_transmissibility(args: argparse.Namespace) -> int:
    """Measure, print a table, write JSON and a Bode plot; every argument is checked before the
    first frequency runs."""
    env_id = canonical_env_id(args.env)
    kwargs = env_kwargs(env_id, args.env_kwarg)
    if not env_id.endswith("StewartVibration-v0"):
        raise ConfigurationError(f"transmissibility needs StewartVibration-v0, got {env_id}")
    freqs = frequency_grid(args.fmin, args.fmax, args.points, ("--fmin", "--fmax", "--points"))
    non_negative("--settle", args.settle)
    check_outputs([("--json", args.json, check_output), ("--plot", args.plot, check_plot)])
    env = make_env(env_id, kwargs)
    try:
        base: Any = env.unwrapped
        nyquist = 0.5 / base.dt
        if args.fmax >= nyquist:
            raise ConfigurationError(
                f"--fmax must be below half the control rate ({nyquist:g} Hz), got {args.fmax}"
            )
        policy = baselines.make(args.policy, env)

        def report(done: int, total: int, f: float, ratio: complex) -> None:
            progress(f"[transmissibility] {done}/{total} {f:7.2f} Hz  {20 * math.log10(abs(ratio)):6.1f} dB")

        result = measure_transmissibility(
            env, policy, freqs, axis=args.axis, settle=args.settle, progress=report
        )
        model = base.model
        dense = np.geomspace(args.fmin, args.fmax, 400)
        curve = {"frequency_hz": dense, "T": model.transmissibility(dense, args.axis, model_feedback(policy))}
    finally:
        env.close()
    peak = int(np.argmax(result["magnitude"]))
    print(f"{env_id} policy={args.policy} axis={args.axis}")
    print(f"{'f [Hz]':>9} {'|T| [dB]':>9} {'phase [deg]':>11}")
    for f, m, p in zip(result["frequency_hz"], result["magnitude_db"], result["phase_deg"], strict=True):
        print(f"{f:9.2f} {m:9.2f} {p:11.1f}")
    print(f"peak {result['magnitude_db'][peak]:.2f} dB at {result['frequency_hz'][peak]:.2f} Hz", flush=True)

    def plot(path: str) -> None:
        plot_bode(result, curve, path, title=f"{env_id} {args.policy} {args.axis}")

    write_outputs(
        [
            ("--json", args.json, lambda path: write_json(path, env_id, args.policy, args.axis, result)),
            ("--plot", args.plot, plot),
        ],
        lambda line: progress(f"[transmissibility] {line}"),
    )
    return 0
