"""``stewart-gym train``: a stable-baselines3 agent (pure, residual on a baseline, or cloned from
one first), for one seed or several (needs the rl extra)."""

from __future__ import annotations

import argparse
from functools import partial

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
from stewart_gym.validation import at_least

HELP = "train a stable-baselines3 agent (needs the rl extra)"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The env, the algorithm and its budget, the prior, the scenarios, the files and the seeds."""
    add_env_arguments(parser)
    parser.add_argument("--algo", default="SAC", help="SAC, TD3 or PPO")
    parser.add_argument("--timesteps", type=int, help="env steps (default: the hyperparameter file's)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument(
        "--seeds", metavar="S1,S2,...", help="one agent per seed, into OUT/seed_<S> (with --workers/--ray)"
    )
    parser.add_argument("--out", default="agent", metavar="DIR", help="folder the agent is saved to")
    parser.add_argument("--residual", metavar="BASELINE", help="learn a bounded correction to this baseline")
    parser.add_argument("--residual-scale", type=float, metavar="S", help="span of the correction (fraction)")
    parser.add_argument(
        "--scenarios", default="nominal", help="training scenarios, comma-separated, or 'all' (mixed)"
    )
    parser.add_argument(
        "--hyperparams", metavar="YAML", help="rl-zoo3-style file (default: agents/hyperparams)"
    )
    parser.add_argument("--eval-every", type=int, default=5000, metavar="STEPS")
    parser.add_argument("--checkpoint-every", type=int, default=20_000, metavar="STEPS")
    parser.add_argument(
        "--actor-warmup", type=int, default=0, metavar="STEPS", help="SAC/TD3: steps of critic-only learning"
    )
    parser.add_argument(
        "--imitate", metavar="BASELINE", help="pure agent: clone this baseline into the actor before RL"
    )
    parser.add_argument("--imitation-steps", type=int, default=20_000, metavar="STEPS")
    add_scale_arguments(parser)


def cmd_train(args: argparse.Namespace) -> int:
    """Check every argument (the checks of :mod:`agents.train`), then train and save."""
    from agents.hyperparameters import load_hyperparameters
    from agents.registry import make_policy_env
    from agents.train import (
        check_action_scale,
        check_algorithm,
        check_baseline,
        check_imitation,
        train_agent,
    )
    from stewart_gym.envs.keywords import make_env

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
    check_imitation(
        env_id,
        args.imitate,
        args.residual,
        args.imitation_steps,
        ("--imitate", "--residual", "--imitation-steps"),
    )
    check_action_scale(args.residual_scale, "--residual-scale")
    check_out_folder("--out", args.out)
    prior = args.residual or "hold"
    # bad keywords (with the prior's own, e.g. an action mode) fail before training starts
    (make_policy_env(args.residual, env_id, kwargs) if args.residual else make_env(env_id, kwargs)).close()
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

        return train_seeds(run, args.seeds, args.out, executor(args))
    progress(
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
