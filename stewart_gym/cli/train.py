"""``stewart-gym train``: a stable-baselines3 agent (pure, residual on a baseline, or cloned from
one first), for one seed or several (needs the rl extra)."""

from __future__ import annotations

import argparse
from functools import partial
from pathlib import Path
from typing import Any

from stewart_gym.cli.options import (
    UsageError,
    add_env_arguments,
    add_scale_arguments,
    env_kwargs,
    executor,
    no_scenario_keyword,
    progress,
)
from stewart_gym.envs import canonical_env_id
from stewart_gym.outputs import check_out_folder
from stewart_gym.scenarios import SCENARIOS, check_scenario
from stewart_gym.validation import ConfigurationError, at_least

HELP = "train a stable-baselines3 agent (needs the rl extra)"


#: defaults of the options that set up a run; with --resume, the run's own settings hold instead
DEFAULTS: dict[str, Any] = {
    "algo": "SAC", "seed": 0, "seeds": None, "out": "agent", "residual": None, "residual_scale": None,
    "scenarios": "nominal", "hyperparams": None, "eval_every": 5000, "checkpoint_every": 20_000,
    "actor_warmup": 0, "imitate": None, "imitation_steps": 20_000, "n_envs": None, "env_kwarg": None,
    "workers": 1, "ray": None, "protocol": "paper",
}  # fmt: skip


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The env, the algorithm and its budget, the prior, the scenarios, the files and the seeds."""
    from agents.algorithms import ALGORITHMS

    add_env_arguments(parser)
    parser.add_argument(
        "--algo",
        default=DEFAULTS["algo"],
        help=f"{', '.join(ALGORITHMS)} (TQC, CrossQ, RecurrentPPO: contrib extra)",
    )
    parser.add_argument("--timesteps", type=int, help="env steps (default: the hyperparameter file's)")
    parser.add_argument("--seed", type=int, default=DEFAULTS["seed"])
    parser.add_argument(
        "--seeds", metavar="S1,S2,...", help="one agent per seed, into OUT/seed_<S> (with --workers/--ray)"
    )
    parser.add_argument("--out", default=DEFAULTS["out"], metavar="DIR", help="folder the agent is saved to")
    parser.add_argument("--residual", metavar="BASELINE", help="learn a bounded correction to this baseline")
    parser.add_argument("--residual-scale", type=float, metavar="S", help="span of the correction (fraction)")
    parser.add_argument(
        "--scenarios",
        default=DEFAULTS["scenarios"],
        help="training scenarios, comma-separated, or 'all' (mixed)",
    )
    parser.add_argument(
        "--hyperparams", metavar="YAML", help="rl-zoo3-style file (default: agents/hyperparams)"
    )
    parser.add_argument(
        "--protocol",
        default=DEFAULTS["protocol"],
        help="paper (default): the env's own tasks; benchmark: every training and model-selection "
        "episode's task drawn from the env's training distribution",
    )
    parser.add_argument(
        "--n-envs",
        type=int,
        metavar="N",
        help="training envs per scenario, each in a worker process when N > 1 (default: the file's, 1)",
    )
    parser.add_argument("--eval-every", type=int, default=DEFAULTS["eval_every"], metavar="STEPS")
    parser.add_argument("--checkpoint-every", type=int, default=DEFAULTS["checkpoint_every"], metavar="STEPS")
    parser.add_argument(
        "--actor-warmup",
        type=int,
        default=DEFAULTS["actor_warmup"],
        metavar="STEPS",
        help="off-policy algorithms: steps of critic-only learning",
    )
    parser.add_argument(
        "--imitate", metavar="BASELINE", help="pure agent: clone this baseline into the actor before RL"
    )
    parser.add_argument("--imitation-steps", type=int, default=DEFAULTS["imitation_steps"], metavar="STEPS")
    parser.add_argument(
        "--resume",
        metavar="DIR",
        help="continue the training saved in DIR from its checkpoint (with --timesteps: to that many steps)",
    )
    add_scale_arguments(parser)


def _resume(args: argparse.Namespace) -> int:
    """``--resume DIR``: the run's own settings, its env checked, on to its (or --timesteps') steps."""
    from agents.agent_folder import read_checkpoint
    from agents.train import resume_training

    given = [
        f"--{dest.replace('_', '-')}" for dest, default in DEFAULTS.items() if getattr(args, dest) != default
    ]
    if given:
        raise UsageError(
            f"--resume continues a run with its own settings; it takes --timesteps only, not {given[0]}"
        )
    env_id = canonical_env_id(args.env)
    saved = read_checkpoint(Path(args.resume), "--resume")["config"]["env_id"]
    if canonical_env_id(saved) != env_id:
        raise ConfigurationError(f"--resume: {args.resume!r} is a training on {saved}, not {env_id}")
    at_least("--timesteps", args.timesteps, 1)
    result = resume_training(args.resume, args.timesteps, "--resume")
    return _report(args.env, result)


def _report(env_id: str, result: Any) -> int:
    """The outcome line(s); exit code 130 for an interrupted run, which ``--resume`` continues."""
    if result.interrupted:
        print(
            f"interrupted after {result.timesteps} steps; continue with: "
            f"stewart-gym train {env_id} --resume {result.path}"
        )
        return 130
    print(
        f"saved {result.path} after {result.timesteps} steps in {result.seconds:.1f} s "
        f"(best evaluation: return {result.best_return:.1f}, failure rate {result.best_failure_rate:.2f})"
    )
    print(f"evaluate it with: stewart-gym compare {env_id} --policies sb3:{result.path}")
    return 0


def cmd_train(args: argparse.Namespace) -> int:
    """Check every argument (the checks of :mod:`agents.train`), then train and save."""
    from agents.algorithms import check_algorithm
    from agents.hyperparameters import load_hyperparameters
    from agents.registry import make_policy_env
    from agents.train import train
    from agents.training_config import (
        TrainingConfig,
        check_action_scale,
        check_baseline,
        check_imitation,
        check_n_envs,
    )
    from stewart_gym.envs.keywords import make_env

    if args.resume is not None:
        return _resume(args)
    env_id = canonical_env_id(args.env)
    kwargs = env_kwargs(env_id, args.env_kwarg)
    no_scenario_keyword(kwargs, "--scenarios")
    algorithm = check_algorithm(args.algo, "--algo")
    if args.residual is not None:
        check_baseline(env_id, args.residual, "--residual")
    scenarios = list(SCENARIOS) if args.scenarios == "all" else args.scenarios.split(",")
    for scenario in scenarios:
        check_scenario(scenario)
    config = load_hyperparameters(env_id, algorithm, args.residual is not None, args.hyperparams)
    timesteps = args.timesteps if args.timesteps is not None else config.n_timesteps
    at_least("--timesteps", timesteps, 1)
    for option, value in (
        ("--seed", args.seed),
        ("--eval-every", args.eval_every),
        ("--checkpoint-every", args.checkpoint_every),
        ("--actor-warmup", args.actor_warmup),
    ):
        at_least(option, value, 0)
    check_n_envs(args.n_envs, "--n-envs")
    check_imitation(
        env_id,
        args.imitate,
        args.residual,
        args.imitation_steps,
        ("--imitate", "--residual", "--imitation-steps"),
    )
    n_envs = args.n_envs if args.n_envs is not None else config.n_envs
    if args.imitate and (n_envs > 1 or algorithm == "RecurrentPPO"):
        raise ConfigurationError("--imitate clones into a feed-forward actor in one process: not with "
                                 f"--algo {algorithm} and --n-envs {n_envs}")  # fmt: skip
    check_action_scale(args.residual_scale, "--residual-scale")
    check_out_folder("--out", args.out)
    prior = args.residual or "hold"
    # bad keywords (with the prior's own, e.g. an action mode) fail before training starts
    (make_policy_env(args.residual, env_id, kwargs) if args.residual else make_env(env_id, kwargs)).close()
    if args.seeds is None and (args.workers != 1 or args.ray is not None):
        raise UsageError("--workers and --ray fan out over --seeds; give --seeds S1,S2,...")
    run = partial(
        train,
        TrainingConfig(
            env_id,
            algorithm,
            timesteps,
            env_kwargs=kwargs,
            scenarios=tuple(scenarios),
            prior=prior,
            action_scale=args.residual_scale,
            hyperparameter_file=args.hyperparams,
            n_envs=args.n_envs,
            eval_every=args.eval_every,
            checkpoint_every=args.checkpoint_every,
            actor_warmup=args.actor_warmup,
            imitate=args.imitate,
            imitation_steps=args.imitation_steps,
            protocol=args.protocol,
        ),
    )
    if args.seeds is not None:
        from agents.multi_seed import train_seeds

        return train_seeds(run, args.seeds, args.out, executor(args))
    progress(
        f"[train] {algorithm} on {env_id} for {timesteps} steps, seed {args.seed}, prior {prior}, "
        f"scenarios {','.join(scenarios)}, {n_envs} env(s) per scenario, hyperparameters {config.source.name}"
    )
    return _report(args.env, run(seed=args.seed, path=args.out))
