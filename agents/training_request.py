"""A ``stewart-gym train`` run as library objects: :func:`training_request` checks the command's
options (the same names, values already parsed) and builds the trainer's own
:class:`~agents.training_config.TrainingConfig` from them; :func:`run_training` trains it, for one
seed or several, and reports as the command does.

``stewart-gym train`` (:mod:`stewart_gym.cli.train`) parses its arguments into these keywords, and
:mod:`agents.pretrain` builds them from each recipe, so a recipe trains exactly as its printed
command would. Bad input raises :class:`~stewart_gym.validation.ConfigurationError` naming the
command's option (``--algo``, ``--residual``, ...), before anything trains: the env is built once
with its keywords (and the prior's own, e.g. an action mode) to show they hold.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import partial
from typing import Any

from agents.multi_seed import check_seeds
from agents.training_config import (
    TrainingConfig,
    check_action_scale,
    check_baseline,
    check_imitation,
    check_n_envs,
    check_training_seed,
)
from stewart_gym.envs import canonical_env_id
from stewart_gym.outputs import check_out_folder
from stewart_gym.parallel import Executor
from stewart_gym.protocols import PROTOCOLS
from stewart_gym.scenarios import check_scenario
from stewart_gym.validation import ConfigurationError, at_least, one_of

__all__ = ["TrainingRequest", "report_result", "run_training", "training_request"]


@dataclass(frozen=True)
class TrainingRequest:
    """One checked ``stewart-gym train`` request.

    Attributes
    ----------
    env : str
        The env as the caller named it (a ``module:id`` keeps its module), for the hints printed.
    config : TrainingConfig
        The run: with one seed, the one trained (``config.seed`` into ``config.path``); with
        ``seeds``, the run each seed repeats with its own ``seed`` and ``path``.
    seeds : tuple of int
        Several training seeds, one agent each in ``config.path/seed_<k>``
        (:func:`agents.multi_seed.train_seeds`); empty for one run.
    executor : Executor
        Where the seeds' runs go (``--workers``, ``--ray``).
    hyperparameter_file : str
        The name of the hyperparameter file read (the progress line).
    envs_per_scenario : int
        Training envs per scenario, the request's or the file's (the progress line).
    """

    env: str
    config: TrainingConfig
    seeds: tuple[int, ...] = ()
    executor: Executor = Executor()
    hyperparameter_file: str = ""
    envs_per_scenario: int = 1


def training_request(
    env: str,
    *,
    algorithm: str = "SAC",
    timesteps: int | None = None,
    seed: int = 0,
    seeds: Sequence[int] | None = None,
    out: str = "agent",
    residual: str | None = None,
    residual_scale: float | None = None,
    scenarios: Sequence[str] = ("nominal",),
    hyperparams: str | None = None,
    protocol: str = "paper",
    n_envs: int | None = None,
    eval_every: int = 5000,
    checkpoint_every: int = 20_000,
    actor_warmup: int = 0,
    imitate: str | None = None,
    imitation_steps: int = 20_000,
    env_kwargs: Mapping[str, Any] | None = None,
    workers: int = 1,
    ray: str | None = None,
) -> TrainingRequest:
    """The checked request of ``stewart-gym train ENV`` with these options (each keyword is the
    option of the same name, ``algorithm`` is ``--algo``, ``env_kwargs`` the ``--env-kwarg``
    pairs); the defaults are the command's.

    Parameters
    ----------
    env : str
        An env id, with or without the ``stewart_gym/`` prefix, or ``"module:id"``.
    timesteps : int, optional
        Env steps (default: the hyperparameter file's ``n_timesteps``).
    seeds : sequence of int, optional
        Several seeds (then ``workers`` or ``ray`` may fan them out); None: one run at ``seed``.
    out : str
        The agent folder (with ``seeds``, the folder of the ``seed_<k>`` folders).
    residual : str, optional
        A baseline of the env: train a bounded correction to it (else a pure agent).
    scenarios : sequence of str
        The training scenarios (several: mixed).
    hyperparams : str, optional
        An rl-zoo3-style file (default: ``agents/hyperparams/[residual_]<algo>.yml``).

    The other keywords are those of :class:`~agents.training_config.TrainingConfig`.

    Raises
    ------
    ConfigurationError
        Naming the option, for any value the run could not train with.
    """
    from agents.algorithms import check_algorithm
    from agents.hyperparameters import load_hyperparameters
    from agents.registry import make_policy_env
    from stewart_gym.envs.keywords import check_env_keywords, make_env

    env_id = canonical_env_id(env)
    kwargs = dict(env_kwargs or {})
    check_env_keywords(env_id, kwargs)
    algorithm = check_algorithm(algorithm, "--algo")
    if residual is not None:
        check_baseline(env_id, residual, "--residual")
    scenarios = tuple(scenarios)
    if not scenarios:
        raise ConfigurationError("--scenarios must name at least one scenario")
    for scenario in scenarios:
        check_scenario(scenario)
    file = load_hyperparameters(env_id, algorithm, residual is not None, hyperparams)
    timesteps = timesteps if timesteps is not None else file.n_timesteps
    at_least("--timesteps", timesteps, 1)
    check_training_seed(seed, "--seed")
    for option, value in (
        ("--eval-every", eval_every),
        ("--checkpoint-every", checkpoint_every),
        ("--actor-warmup", actor_warmup),
    ):
        at_least(option, value, 0)
    check_n_envs(n_envs, "--n-envs")
    check_imitation(
        env_id, imitate, residual, imitation_steps, ("--imitate", "--residual", "--imitation-steps")
    )
    envs = n_envs if n_envs is not None else file.n_envs
    if imitate and (envs > 1 or algorithm == "RecurrentPPO"):
        raise ConfigurationError("--imitate clones into a feed-forward actor in one process: not with "
                                 f"--algo {algorithm} and --n-envs {envs}")  # fmt: skip
    check_action_scale(residual_scale, "--residual-scale")
    one_of("--protocol", protocol, PROTOCOLS)
    check_out_folder("--out", out)
    # bad keywords (with the prior's own, e.g. an action mode) fail before training starts
    (make_policy_env(residual, env_id, kwargs) if residual else make_env(env_id, kwargs)).close()
    if seeds is None and (workers != 1 or ray is not None):
        raise ConfigurationError("--workers and --ray fan out over --seeds; give --seeds S1,S2,...")
    config = TrainingConfig(
        env_id,
        algorithm,
        timesteps,
        seed=seed,
        path=out,
        env_kwargs=kwargs,
        scenarios=scenarios,
        prior=residual or "hold",
        action_scale=residual_scale,
        hyperparameter_file=hyperparams,
        n_envs=n_envs,
        eval_every=eval_every,
        checkpoint_every=checkpoint_every,
        actor_warmup=actor_warmup,
        imitate=imitate,
        imitation_steps=imitation_steps,
        protocol=protocol,
    )
    return TrainingRequest(
        env,
        config,
        seeds=() if seeds is None else check_seeds(seeds),
        executor=Executor(workers=workers, ray=ray),
        hyperparameter_file=file.source.name,
        envs_per_scenario=envs,
    )


def report_result(env: str, result: Any) -> int:
    """Print the outcome of a run (a :class:`~agents.train.TrainingResult`) and the command that
    evaluates or continues it; the exit code: 0, or 130 for an interrupted run."""
    if result.interrupted:
        print(
            f"interrupted after {result.timesteps} steps; continue with: "
            f"stewart-gym train {env} --resume {result.path}"
        )
        return 130
    print(
        f"saved {result.path} after {result.timesteps} steps in {result.seconds:.1f} s "
        f"(best evaluation: return {result.best_return:.1f}, failure rate {result.best_failure_rate:.2f})"
    )
    print(f"evaluate it with: stewart-gym compare {env} --policies sb3:{result.path}")
    return 0


def run_training(request: TrainingRequest) -> int:
    """Train ``request`` (:func:`agents.train.train`; with seeds, one agent per seed through
    :func:`agents.multi_seed.train_seeds`) and print the outcome; the exit code (0; 1 when a
    seed failed; 130 when a single run was interrupted)."""
    import sys

    from agents.train import train

    config = request.config
    if request.seeds:
        from agents.multi_seed import train_seeds

        return train_seeds(partial(train, config), request.seeds, config.path, request.executor)
    print(
        f"[train] {config.algorithm} on {config.env_id} for {config.timesteps} steps, seed {config.seed}, "
        f"prior {config.prior}, scenarios {','.join(config.scenarios)}, {request.envs_per_scenario} "
        f"env(s) per scenario, hyperparameters {request.hyperparameter_file}",
        file=sys.stderr,
        flush=True,
    )
    return report_result(request.env, train(config))
