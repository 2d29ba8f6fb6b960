"""``stewart-gym run``: one episode of one policy, its metrics, and optionally a plot and a video."""

from __future__ import annotations

import argparse
import time
from typing import Any

from agents.registry import make_policy, make_policy_env
from stewart_gym.cli.options import UsageError, add_env_arguments, env_kwargs, no_scenario_keyword, progress
from stewart_gym.envs import canonical_env_id
from stewart_gym.evaluation import format_value, run_episode
from stewart_gym.outputs import check_outputs, check_plot, check_video, write_outputs
from stewart_gym.scenarios import SCENARIOS, check_scenario
from stewart_gym.validation import at_least

HELP = "one episode of one policy"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The env, the policy, the scenario, the seed and the optional files."""
    add_env_arguments(parser)
    parser.add_argument(
        "--policy", required=True, help="baseline or agent name, or sb3:PATH to a saved agent"
    )
    parser.add_argument("--scenario", default="nominal", help=f"one of {', '.join(SCENARIOS)}")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--plot", metavar="FILE", help="reference vs response plot (png, pdf, svg)")
    parser.add_argument("--video", metavar="FILE", help="GIF (or MP4 with imageio-ffmpeg) of the episode")


def cmd_run(args: argparse.Namespace) -> int:
    """Run the episode, print one metric a line, then write the plot and the video."""
    env_id = canonical_env_id(args.env)
    kwargs = env_kwargs(env_id, args.env_kwarg)
    check_scenario(args.scenario)
    no_scenario_keyword(kwargs, "--scenario")
    at_least("--seed", args.seed, 0)
    check_outputs([("--plot", args.plot, check_plot), ("--video", args.video, check_video)])
    if args.video:
        if kwargs.get("render_mode", "rgb_array") != "rgb_array":
            raise UsageError(
                "--video records frames with render_mode='rgb_array'; drop the render_mode keyword"
            )
        kwargs["render_mode"] = "rgb_array"
    env = make_policy_env(args.policy, env_id, kwargs, scenario=args.scenario)
    base: Any = env.unwrapped
    try:
        policy = make_policy(args.policy, env)
        progress(f"[run] {env_id} policy={args.policy} scenario={args.scenario} seed={args.seed}")
        start = time.perf_counter()
        result = run_episode(env, policy, seed=args.seed, record_frames=bool(args.video))
        elapsed = time.perf_counter() - start
    finally:
        env.close()
    steps = int(result.metrics["episode_length"])
    progress(f"[run] {steps} steps in {elapsed:.1f} s; termination: {result.termination}")
    width = max(map(len, result.metrics), default=0)
    for name, value in result.metrics.items():
        print(f"{name:{width}s}  {format_value(value)}", flush=True)

    def plot(path: str) -> None:
        from stewart_gym.plotting import plot_tracking

        plot_tracking(result.trajectory, path, title=f"{env_id} — {args.policy}")

    def video(path: str) -> None:
        from stewart_gym.plotting import write_video

        write_video(result.trajectory.frames, path, fps=int(round(1.0 / base.dt)))

    write_outputs(
        [("--plot", args.plot, plot), ("--video", args.video, video)], lambda line: progress(f"[run] {line}")
    )
    return 0
