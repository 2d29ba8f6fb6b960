"""``stewart-gym train``: a stable-baselines3 agent (pure, residual on a baseline, or cloned from
one first), for one seed or several (needs the rl extra).

The arguments become :func:`agents.training_request.training_request`'s keywords, which checks
them and builds the trainer's config; :func:`agents.training_request.run_training` trains it. The
shipped agents' recipes (:mod:`agents.pretrain`) go through the same two calls."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import TYPE_CHECKING, Any

from stewart_gym.cli.options import (
    UsageError,
    add_env_arguments,
    add_scale_arguments,
    no_scenario_keyword,
    parse_env_kwargs,
)
from stewart_gym.envs import canonical_env_id
from stewart_gym.scenarios import SCENARIOS
from stewart_gym.validation import ConfigurationError, at_least

if TYPE_CHECKING:
    from agents.training_request import TrainingRequest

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
    from agents.training_request import report_result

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
    return report_result(args.env, result)


def request_from_args(args: argparse.Namespace) -> TrainingRequest:
    """The checked request of these arguments (:func:`agents.training_request.training_request`):
    the ``--env-kwarg`` pairs, ``--scenarios`` and ``--seeds`` parsed, every option passed on."""
    from agents.multi_seed import parse_seeds
    from agents.training_request import training_request

    kwargs = parse_env_kwargs(args.env_kwarg)
    no_scenario_keyword(kwargs, "--scenarios")
    return training_request(
        args.env,
        algorithm=args.algo,
        timesteps=args.timesteps,
        seed=args.seed,
        seeds=None if args.seeds is None else parse_seeds(args.seeds),
        out=args.out,
        residual=args.residual,
        residual_scale=args.residual_scale,
        scenarios=list(SCENARIOS) if args.scenarios == "all" else args.scenarios.split(","),
        hyperparams=args.hyperparams,
        protocol=args.protocol,
        n_envs=args.n_envs,
        eval_every=args.eval_every,
        checkpoint_every=args.checkpoint_every,
        actor_warmup=args.actor_warmup,
        imitate=args.imitate,
        imitation_steps=args.imitation_steps,
        env_kwargs=kwargs,
        workers=args.workers,
        ray=args.ray,
    )


def cmd_train(args: argparse.Namespace) -> int:
    """Check every argument (:func:`request_from_args`), then train and save (or ``--resume``)."""
    from agents.training_request import run_training

    if args.resume is not None:
        return _resume(args)
    return run_training(request_from_args(args))
