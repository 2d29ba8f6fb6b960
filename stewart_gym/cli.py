"""``stewart-gym``: list envs and baselines, run, compare and benchmark policies."""

from __future__ import annotations

import argparse
import ast
import csv
import json
import sys
import time
import warnings
from collections.abc import Sequence
from functools import partial
from typing import Any, NoReturn

import gymnasium as gym
import numpy as np

import stewart_gym
from stewart_gym.cells import EvaluationCell, report_failures, run_evaluations
from stewart_gym.envs import ENV_IDS, canonical_env_id
from stewart_gym.envs.keywords import check_env_keywords
from stewart_gym.envs.scenarios import SCENARIOS, check_scenario
from stewart_gym.evaluation import Evaluation, format_value, run_episode
from stewart_gym.outputs import check_output, check_outputs, check_plot, check_video, write_outputs
from stewart_gym.parallel import Executor
from stewart_gym.validation import ConfigurationError

TABLE_METRICS = (
    "rmse_position_mm",
    "max_position_error_mm",
    "rmse_orientation_deg",
    "max_orientation_error_deg",
    "rms_force_n",
    "peak_force_n",
    "rms_torque_nm",
    "peak_torque_nm",
    "failure_rate",
    "return",
)


class UsageError(Exception):
    """Bad command-line input: reported in one line with exit code 2."""


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:
        raise UsageError(message)


def _env_kwargs(env_id: str, pairs: Sequence[str] | None) -> dict[str, Any]:
    """The ``--env-kwarg`` pairs as keywords of ``env_id``, their names and types checked."""
    kwargs = _parse_env_kwargs(pairs)
    check_env_keywords(env_id, kwargs)
    return kwargs


def _parse_env_kwargs(pairs: Sequence[str] | None) -> dict[str, Any]:
    kwargs: dict[str, Any] = {}
    for pair in pairs or ():
        key, sep, text = pair.partition("=")
        if not sep or not key.isidentifier():
            raise UsageError(f"--env-kwarg expects KEY=VALUE, got {pair!r}")
        try:
            kwargs[key] = ast.literal_eval(text)
        except (ValueError, SyntaxError):
            kwargs[key] = text
    return kwargs


def _make_env(env_id: str, env_kwargs: dict[str, Any], **extra: Any) -> gym.Env:
    kwargs = {**env_kwargs, **extra}
    check_env_keywords(env_id, kwargs)  # names and types, before gym.make trips on them
    return gym.make(env_id, **kwargs)


def _no_scenario_keyword(kwargs: dict[str, Any], option: str) -> None:
    """``UsageError`` for ``--env-kwarg scenario=...``, which ``option`` would silently override."""
    if "scenario" in kwargs:
        raise UsageError(f"choose the scenario with {option}, not --env-kwarg scenario=...")


def _at_least(option: str, value: int | float | None, low: float) -> None:
    """``UsageError`` naming ``option`` unless ``value`` (when given) is >= ``low``."""
    if value is not None and not value >= low:  # also refuses NaN
        raise UsageError(f"{option} must be >= {low:g}, got {value}")


def _agent_path(name: str, env_id: str) -> str | None:
    """The saved agent a policy name stands for: ``sb3:PATH`` or a shipped agent's name."""
    if name.startswith("sb3:"):
        return name[4:]
    try:
        from agents.loading import pretrained_agents
    except ImportError:
        return None
    folder = pretrained_agents(env_id).get(name)
    return None if folder is None else str(folder)


def _shipped_agents(env_id: str) -> list[str]:
    try:
        from agents.loading import pretrained_agents
    except ImportError:
        return []
    return list(pretrained_agents(env_id))


def _make_policy(name: str, env: gym.Env) -> Any:
    import baselines

    env_id = env.unwrapped.spec.id if env.unwrapped.spec is not None else ""
    path = _agent_path(name, env_id)
    if path is not None:
        from agents.loading import load_agent

        return load_agent(path, env, name=name)
    return baselines.make(name, env)


def _policy_env_kwargs(name: str, env_id: str, env_kwargs: dict[str, Any]) -> dict[str, Any]:
    """The env keywords a policy needs (a baseline's action mode, an agent's prior's), overridden
    by the user's."""
    import baselines

    path = _agent_path(name, env_id)
    if path is not None:
        from agents.loading import agent_env_kwargs

        return {**agent_env_kwargs(path), **env_kwargs}
    return {**baselines.env_kwargs_for(name, env_id), **env_kwargs}


def _progress(message: str) -> None:
    print(message, file=sys.stderr, flush=True)


# ----------------------------------------------------------------------------- subcommands
def cmd_list(args: argparse.Namespace) -> int:
    import baselines

    for env_id in ENV_IDS:
        spec = gym.spec(env_id)
        print(f"{env_id}  (max {spec.max_episode_steps} steps)")
        names = baselines.baselines_for(env_id)
        agents = _shipped_agents(env_id)
        width = max(map(len, [*names, *agents]), default=0)
        for name in names:
            print(f"    {name:{width}s}  {baselines.describe(name)}")
        for name in agents:
            print(f"    {name:{width}s}  {_describe_agent(env_id, name)}")
    print(f"scenarios: {', '.join(SCENARIOS)}")
    return 0


def _describe_agent(env_id: str, name: str) -> str:
    from agents.loading import pretrained_agents, read_metadata

    meta = read_metadata(pretrained_agents(env_id)[name])
    prior = meta["interface"]["prior"]
    kind = "pure RL about the holding effort" if prior == "hold" else f"residual on {prior}"
    if meta.get("imitation"):
        kind = f"pure network about the holding effort, cloned from {meta['imitation']['teacher']}"
    steps = meta.get("training_timesteps", meta.get("timesteps_done"))
    minutes = meta.get("training_wall_time_s", meta.get("wall_time_s", 0.0)) / 60.0
    return f"pretrained {meta['algorithm']} agent, {kind}, {steps} steps ({minutes:.0f} min, 1 core)"


def cmd_run(args: argparse.Namespace) -> int:
    env_id = canonical_env_id(args.env)
    kwargs = _env_kwargs(env_id, args.env_kwarg)
    check_scenario(args.scenario)
    _no_scenario_keyword(kwargs, "--scenario")
    _at_least("--seed", args.seed, 0)
    check_outputs([("--plot", args.plot, check_plot), ("--video", args.video, check_video)])
    if args.video:
        if kwargs.get("render_mode", "rgb_array") != "rgb_array":
            raise UsageError(
                "--video records frames with render_mode='rgb_array'; drop the render_mode keyword"
            )
        kwargs["render_mode"] = "rgb_array"
    kwargs = _policy_env_kwargs(args.policy, env_id, kwargs)
    env = _make_env(env_id, kwargs, scenario=args.scenario)
    base: Any = env.unwrapped
    try:
        policy = _make_policy(args.policy, env)
        _progress(f"[run] {env_id} policy={args.policy} scenario={args.scenario} seed={args.seed}")
        start = time.perf_counter()
        result = run_episode(env, policy, seed=args.seed, record_frames=bool(args.video))
        elapsed = time.perf_counter() - start
    finally:
        env.close()
    steps = int(result.metrics["episode_length"])
    _progress(f"[run] {steps} steps in {elapsed:.1f} s; termination: {result.termination}")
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
        [("--plot", args.plot, plot), ("--video", args.video, video)], lambda line: _progress(f"[run] {line}")
    )
    return 0


def _table(rows: list[Evaluation], columns: Sequence[str] = TABLE_METRICS) -> str:
    present = [m for m in columns if any(m in r.summary() for r in rows)]
    header = ["policy", "scenario", *present]
    lines = [header]
    for r in rows:
        s = r.summary()
        cells = [r.policy, r.scenario]
        for m in present:
            if m not in s:
                cells.append("-")
            elif len(r.episodes) > 1 and s[m]["std"] > 1e-9 * max(abs(s[m]["mean"]), 1e-12):
                cells.append(f"{format_value(s[m]['mean'])}±{format_value(s[m]['std'])}")
            else:
                cells.append(format_value(s[m]["mean"]))
        lines.append(cells)
    widths = [max(len(str(line[k])) for line in lines) for k in range(len(header))]
    return "\n".join("  ".join(str(c).rjust(w) for c, w in zip(line, widths, strict=True)) for line in lines)


def _write_csv(rows: list[dict[str, Any]], path: str) -> None:
    metrics = sorted({k for r in rows for k, v in r.items() if isinstance(v, dict)})
    fields = ["policy", "scenario", "episodes"]
    fields += [f"{m}.{stat}" for m in metrics for stat in ("mean", "std", "worst")]
    with open(path, "w", newline="", encoding="utf-8") as f:
        writer = csv.DictWriter(f, fieldnames=fields)
        writer.writeheader()
        for r in rows:
            flat = {k: r[k] for k in ("policy", "scenario", "episodes")}
            for m in metrics:
                for stat in ("mean", "std", "worst"):
                    flat[f"{m}.{stat}"] = r[m][stat] if m in r else ""
            writer.writerow(flat)


def _add_reduction_vs_reference(rows: list[Evaluation], reference: str, metric: str) -> None:
    """Add ``reduction_vs_<reference>_db`` = 20 log10(reference / policy) of ``metric`` to each
    episode of every row whose scenario has a ``reference`` row (same seeds, so episodes pair up)."""
    name = f"reduction_vs_{reference}_db"
    baseline = {r.scenario: r.episodes for r in rows if r.policy == reference}
    for r in rows:
        for k, episode in enumerate(r.episodes):
            ref = baseline.get(r.scenario)
            if ref is None or k >= len(ref) or metric not in episode or metric not in ref[k]:
                continue
            value, ref_value = episode[metric], ref[k][metric]
            if value > 0.0 and ref_value > 0.0:
                episode[name] = 20.0 * float(np.log10(ref_value / value))


def _check_policies(env_id: str, policies: Sequence[str], kwargs: dict[str, Any]) -> None:
    """Build each policy once on a nominal env: a bad agent path, an agent of another env or a
    baseline that cannot drive the env fails now, before any episode runs."""
    for name in policies:
        env = _make_env(env_id, _policy_env_kwargs(name, env_id, kwargs), scenario="nominal")
        try:
            _make_policy(name, env)
        finally:
            env.close()


def _print_table(env_id: str, args: argparse.Namespace, rows: list[Evaluation]) -> None:
    print(f"{env_id}: {args.episodes} episode(s) per cell, seed {args.seed}")
    env_class = gym.spec(env_id).entry_point
    columns = TABLE_METRICS
    if isinstance(env_class, str):
        import importlib

        module, name = env_class.split(":")
        cls = getattr(importlib.import_module(module), name)
        columns = getattr(cls, "table_metrics", TABLE_METRICS)
        reference = getattr(cls, "reference_policy", None)  # e.g. ("passive", "rms_..._mps2")
        if reference is not None:
            _add_reduction_vs_reference(rows, *reference)
    print(_table(rows, columns), flush=True)


def cmd_compare(args: argparse.Namespace) -> int:
    import baselines

    env_id = canonical_env_id(args.env)
    kwargs = _env_kwargs(env_id, args.env_kwarg)
    _no_scenario_keyword(kwargs, "--scenarios")
    policies = args.policies.split(",") if args.policies else baselines.baselines_for(env_id)
    scenarios = args.scenarios.split(",") if args.scenarios else list(SCENARIOS)
    for scenario in scenarios:
        check_scenario(scenario)
    available = baselines.baselines_for(env_id)
    agents = _shipped_agents(env_id)
    if args.policies == "all":
        policies = [*available, *agents]
    for name in policies:
        if not name.startswith("sb3:") and name not in available and name not in agents:
            raise UsageError(
                f"unknown policy {name!r} for {env_id}; baselines: {', '.join(available)}; "
                f"agents: {', '.join(agents) or 'none'}"
            )
    _at_least("--episodes", args.episodes, 1)
    _at_least("--seed", args.seed, 0)
    check_outputs([("--json", args.json, check_output), ("--csv", args.csv, check_output)])
    _check_policies(env_id, policies, kwargs)
    cells = [
        (
            f"{policy}/{scenario}",
            EvaluationCell(
                partial(_make_env, env_id, _policy_env_kwargs(policy, env_id, kwargs), scenario=scenario),
                partial(_make_policy, policy),
                policy,
                scenario,
                args.episodes,
                args.seed,
            ),
        )
        for policy in policies
        for scenario in scenarios
    ]
    finished: dict[int, Evaluation] = {}
    try:
        results, failures = run_evaluations(cells, _executor(args), "compare", finished)
    except BaseException:  # Ctrl-C or bad input mid-run: the finished cells are not lost
        if finished:
            _print_table(env_id, args, [finished[k] for k in sorted(finished)])
            _progress(
                f"[compare] stopped after {len(finished)} of {len(cells)} cells; the finished ones are above"
            )
        raise
    rows = [r for r in results if r is not None]
    _print_table(env_id, args, rows)
    json_rows = [r.row() for r in rows]

    def write_json(path: str) -> None:
        with open(path, "w", encoding="utf-8") as f:
            json.dump(json_rows, f, indent=2)

    write_outputs(
        [("--json", args.json, write_json), ("--csv", args.csv, lambda path: _write_csv(json_rows, path))],
        lambda line: _progress(f"[compare] {line}"),
    )
    return report_failures(failures, "compare")


def _executor(args: argparse.Namespace) -> Executor:
    """Where ``--workers`` / ``--ray`` say the cells run."""
    return Executor(workers=args.workers, ray=args.ray)


def cmd_bench(args: argparse.Namespace) -> int:
    from stewart_gym.bench import measure_speed

    env_id = canonical_env_id(args.env)
    _at_least("--steps", args.steps, 1)
    _at_least("--repeats", args.repeats, 1)
    env = _make_env(env_id, _env_kwargs(env_id, args.env_kwarg))
    base: Any = env.unwrapped
    substeps = base.model.substeps
    _progress(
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
    return 0


def cmd_train(args: argparse.Namespace) -> int:
    import baselines
    from agents.hyperparameters import load_hyperparameters
    from agents.train import ALGORITHMS, train_agent

    env_id = canonical_env_id(args.env)
    kwargs = _env_kwargs(env_id, args.env_kwarg)
    _no_scenario_keyword(kwargs, "--scenarios")
    algorithm = args.algo.upper()
    if algorithm not in ALGORITHMS:
        raise UsageError(f"--algo must be one of {', '.join(ALGORITHMS)}, got {args.algo!r}")
    if args.residual is not None and args.residual not in baselines.baselines_for(env_id):
        raise UsageError(
            f"--residual {args.residual!r} is not a baseline of {env_id}: "
            f"{', '.join(baselines.baselines_for(env_id))}"
        )
    scenarios = list(SCENARIOS) if args.scenarios == "all" else args.scenarios.split(",")
    for scenario in scenarios:
        check_scenario(scenario)
    config = load_hyperparameters(env_id, algorithm, args.residual is not None, args.hyperparams)
    timesteps = args.timesteps if args.timesteps is not None else config.n_timesteps
    _at_least("--timesteps", timesteps, 1)
    for option, value in (
        ("--seed", args.seed),
        ("--eval-every", args.eval_every),
        ("--checkpoint-every", args.checkpoint_every),
        ("--actor-warmup", args.actor_warmup),
    ):
        _at_least(option, value, 0)
    if args.imitate is not None:
        if args.residual is not None:
            raise UsageError("--imitate starts a pure agent; it does not combine with --residual")
        if args.imitate not in baselines.baselines_for(env_id):
            raise UsageError(
                f"--imitate {args.imitate!r} is not a baseline of {env_id}: "
                f"{', '.join(baselines.baselines_for(env_id))}"
            )
        _at_least("--imitation-steps", args.imitation_steps, 1)
    scale = args.residual_scale
    if scale is not None and not 0.0 < scale <= 2.0:
        raise UsageError(f"--residual-scale must be in (0, 2], got {scale}")
    _check_out_folder(args.out)
    prior = args.residual or "hold"
    prior_kwargs = baselines.env_kwargs_for(prior, env_id) if args.residual else {}
    _make_env(env_id, {**prior_kwargs, **kwargs}).close()  # bad keywords fail before training starts
    if args.seeds is None and (args.workers != 1 or args.ray is not None):
        raise UsageError("--workers and --ray fan out over --seeds; give --seeds S1,S2,...")
    run = partial(
        train_agent,
        env_id,
        algorithm,
        timesteps,
        env_kwargs=kwargs,
        scenarios=scenarios,
        prior=prior,
        action_scale=args.residual_scale,
        hyperparameter_file=args.hyperparams,
        eval_every=args.eval_every,
        checkpoint_every=args.checkpoint_every,
        actor_warmup=args.actor_warmup,
        imitate=args.imitate,
        imitation_steps=args.imitation_steps,
    )
    if args.seeds is not None:
        from agents.multi_seed import train_seeds

        return train_seeds(run, args.seeds, args.out, _executor(args))
    _progress(
        f"[train] {algorithm} on {env_id} for {timesteps} steps, seed {args.seed}, prior {prior}, "
        f"scenarios {','.join(scenarios)}, hyperparameters {config.source.name}"
    )
    result = run(seed=args.seed, path=args.out)
    print(
        f"saved {result.path} after {result.timesteps} steps in {result.seconds:.1f} s "
        f"(best evaluation: return {result.best_return:.1f}, failure rate {result.best_failure_rate:.2f})"
    )
    print(f"evaluate it with: stewart-gym compare {env_id} --policies sb3:{result.path}")
    return 0


def _check_out_folder(out: str) -> None:
    """``--out``: not a file, and its nearest existing folder writable (training creates it)."""
    import os
    from pathlib import Path

    folder = Path(out)
    if folder.exists() and not folder.is_dir():
        raise UsageError(f"--out {out!r} is a file, not a folder")
    existing = next(p for p in (folder, *folder.parents) if p.exists())
    if not existing.is_dir() or not os.access(existing, os.W_OK):
        raise UsageError(f"--out {out!r}: {str(existing)!r} is not a writable folder")


# ----------------------------------------------------------------------------- parser
def _scale_args(p: argparse.ArgumentParser) -> None:
    """``--workers`` and ``--ray``: where the cells run (results do not depend on it)."""
    p.add_argument("--workers", type=int, default=1, metavar="N", help="local worker processes (default 1)")
    p.add_argument(
        "--ray",
        nargs="?",
        const="",
        metavar="ADDRESS",
        help="run the cells as Ray tasks: on the cluster at ADDRESS ('auto', 'ray://HOST:10001'), "
        "or on a local Ray instance without ADDRESS (needs the ray extra)",
    )


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="stewart-gym", description=__doc__)
    parser.add_argument("--version", action="version", version=stewart_gym.__version__)
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    def env_args(p: argparse.ArgumentParser) -> None:
        p.add_argument("env", help="env id, with or without the stewart_gym/ prefix")
        p.add_argument(
            "--env-kwarg",
            action="append",
            metavar="KEY=VALUE",
            help="env constructor keyword (repeatable); VALUE is a Python literal or a string",
        )

    sub.add_parser("list", help="envs and their baselines").set_defaults(func=cmd_list)

    run = sub.add_parser("run", help="one episode of one policy")
    env_args(run)
    run.add_argument("--policy", required=True, help="baseline or agent name, or sb3:PATH to a saved agent")
    run.add_argument("--scenario", default="nominal", help=f"one of {', '.join(SCENARIOS)}")
    run.add_argument("--seed", type=int, default=0)
    run.add_argument("--plot", metavar="FILE", help="reference vs response plot (png, pdf, svg)")
    run.add_argument("--video", metavar="FILE", help="GIF (or MP4 with imageio-ffmpeg) of the episode")
    run.set_defaults(func=cmd_run)

    compare = sub.add_parser("compare", help="table of policies x scenarios")
    env_args(compare)
    compare.add_argument(
        "--policies", help="comma-separated baselines, agents, sb3:PATH, or 'all' (default: the baselines)"
    )
    compare.add_argument("--scenarios", help=f"comma-separated (default: {','.join(SCENARIOS)})")
    compare.add_argument("--episodes", type=int, default=3)
    compare.add_argument("--seed", type=int, default=0)
    compare.add_argument("--json", metavar="FILE")
    compare.add_argument("--csv", metavar="FILE")
    _scale_args(compare)
    compare.set_defaults(func=cmd_compare)

    train = sub.add_parser("train", help="train a stable-baselines3 agent (needs the rl extra)")
    env_args(train)
    train.add_argument("--algo", default="SAC", help="SAC, TD3 or PPO")
    train.add_argument("--timesteps", type=int, help="env steps (default: the hyperparameter file's)")
    train.add_argument("--seed", type=int, default=0)
    train.add_argument(
        "--seeds", metavar="S1,S2,...", help="one agent per seed, into OUT/seed_<S> (with --workers/--ray)"
    )
    train.add_argument("--out", default="agent", metavar="DIR", help="folder the agent is saved to")
    train.add_argument("--residual", metavar="BASELINE", help="learn a bounded correction to this baseline")
    train.add_argument("--residual-scale", type=float, metavar="S", help="span of the correction (fraction)")
    train.add_argument(
        "--scenarios", default="nominal", help="training scenarios, comma-separated, or 'all' (mixed)"
    )
    train.add_argument(
        "--hyperparams", metavar="YAML", help="rl-zoo3-style file (default: agents/hyperparams)"
    )
    train.add_argument("--eval-every", type=int, default=5000, metavar="STEPS")
    train.add_argument("--checkpoint-every", type=int, default=20_000, metavar="STEPS")
    train.add_argument(
        "--actor-warmup", type=int, default=0, metavar="STEPS", help="SAC/TD3: steps of critic-only learning"
    )
    train.add_argument(
        "--imitate", metavar="BASELINE", help="pure agent: clone this baseline into the actor before RL"
    )
    train.add_argument("--imitation-steps", type=int, default=20_000, metavar="STEPS")
    _scale_args(train)
    train.set_defaults(func=cmd_train)

    bench = sub.add_parser("bench", help="env speed and its ratio to bare physics stepping")
    env_args(bench)
    bench.add_argument("--steps", type=int, default=1000)
    bench.add_argument("--repeats", type=int, default=5)
    bench.set_defaults(func=cmd_bench)

    def cmd_robustness(args: argparse.Namespace) -> int:
        from stewart_gym.sweep import cmd_robustness as run_robustness

        return run_robustness(args)

    robustness = sub.add_parser("robustness", help="failure rate and main metric against one parameter")
    env_args(robustness)
    robustness.add_argument(
        "--policies", help="comma-separated baselines, agents, sb3:PATH, or 'all' (default: the baselines)"
    )
    robustness.add_argument("--param", required=True, help="mass_scale, noise_scale, disturbance_scale, ...")
    robustness.add_argument("--values", required=True, metavar="V1,V2,...", help="the parameter's values")
    robustness.add_argument("--scenario", default="nominal", help=f"one of {', '.join(SCENARIOS)}")
    robustness.add_argument("--episodes", type=int, default=3)
    robustness.add_argument("--seed", type=int, default=0)
    robustness.add_argument("--json", metavar="FILE")
    robustness.add_argument("--csv", metavar="FILE")
    robustness.add_argument("--plot", metavar="FILE", help="metric and failure rate against the parameter")
    _scale_args(robustness)
    robustness.set_defaults(func=cmd_robustness)

    def cmd_transmissibility(args: argparse.Namespace) -> int:
        from stewart_gym.transmissibility import cmd_transmissibility as run_transmissibility

        env_id = canonical_env_id(args.env)
        kwargs = _env_kwargs(env_id, args.env_kwarg)
        return run_transmissibility(args, env_kwargs=kwargs)

    trans = sub.add_parser("transmissibility", help="stepped-sine |T(f)| and phase from simulation")
    env_args(trans)
    trans.add_argument("--policy", default="passive")
    trans.add_argument("--axis", choices=("x", "y", "z"), default="z")
    trans.add_argument("--fmin", type=float, default=5.0)
    trans.add_argument("--fmax", type=float, default=200.0)
    trans.add_argument("--points", type=int, default=30)
    trans.add_argument("--settle", type=float, default=1.5, help="seconds discarded per frequency")
    trans.add_argument("--json", metavar="FILE")
    trans.add_argument("--plot", metavar="FILE", help="Bode plot with the linear model's curve")
    trans.set_defaults(func=cmd_transmissibility)
    return parser


def _one_line_warning(message: Warning | str, category: type[Warning], *_: Any, **__: Any) -> None:
    print(f"stewart-gym: warning: {message}", file=sys.stderr, flush=True)


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``stewart-gym`` console script.

    Exit codes: 0 done; 2 bad input (an argument, keyword, policy or output path; one line on
    stderr, and results already computed stay on stdout); 1 a fault in the package (its
    traceback); 130 interrupted.
    """
    try:
        with warnings.catch_warnings():
            warnings.showwarning = _one_line_warning
            args = build_parser().parse_args(argv)
            return int(args.func(args))
    except (UsageError, ConfigurationError) as error:
        # only bad input ends in one line; any other error (a LinAlgError in a run, say) keeps
        # its traceback and exits 1
        print(f"stewart-gym: error: {error}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130


if __name__ == "__main__":
    sys.exit(main())
