"""A training run resolved: a :class:`~agents.training_config.TrainingConfig` checked and completed
from its hyperparameter file, and the envs it trains and evaluates on.

The training envs are :class:`~agents.wrappers.LearningWrapper` envs in SB3's ``Monitor``, one per
(scenario, copy) in scenario-major order, vectorised in the training process (``n_envs`` 1) or in
worker processes (``SubprocVecEnv``, ``n_envs`` > 1); the evaluation envs, one per scenario, step
in the training process with the env's own tasks and the objective's ``reward_weights``.
"""

from __future__ import annotations

import dataclasses
import signal
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import gymnasium as gym

from agents.algorithms import algorithm_info, check_algorithm
from agents.hyperparameters import load_hyperparameters, recorded_path
from agents.training_config import (
    ENV_SEED_STRIDE,
    InterfaceSettings,
    TrainingConfig,
    check_action_scale,
    check_baseline,
    check_imitation,
    check_n_envs,
    check_training_seed,
)
from agents.wrappers import TRAINING_ENV_CHECKER, LearningWrapper
from stewart_gym.envs.keywords import make_env
from stewart_gym.protocols import check_protocol
from stewart_gym.validation import ConfigurationError, at_least


@dataclass(frozen=True)
class TrainingPlan:
    """A checked run with every setting filled in.

    Attributes
    ----------
    config : TrainingConfig
        The request, its algorithm in SB3's spelling.
    interface : InterfaceSettings
        The learning interface (the request's prior and scale, else the file's).
    env_kwargs : dict
        Env keywords: the prior's, then the file's ``env_kwargs``, then the request's.
    costs : dict
        The training-only LearningWrapper keywords (costs, reward weights, teacher).
    randomize_task : bool
        Draw training tasks (:class:`~agents.wrappers.LearningWrapper`).
    normalize : dict
        VecNormalize's ``norm_obs`` and ``norm_reward``.
    policy : str
        The SB3 policy name.
    parameters : dict
        SB3 constructor keywords: the file's, then the request's ``overrides``.
    n_envs : int
        Training envs per scenario.
    source : str
        The hyperparameter file read.
    """

    config: TrainingConfig
    interface: InterfaceSettings
    env_kwargs: dict[str, Any]
    costs: dict[str, Any]
    randomize_task: bool
    normalize: dict[str, Any]
    policy: str
    parameters: dict[str, Any] = field(default_factory=dict)
    n_envs: int = 1
    source: str = ""

    @property
    def task_draws(self) -> str | None:
        """The split the training wrappers draw their tasks from (``"training"`` under the
        benchmark protocol), None for the paper protocol's."""
        return "training" if self.config.protocol == "benchmark" else None

    @property
    def total_envs(self) -> int:
        """Training envs in all: ``n_envs`` per scenario."""
        return self.n_envs * len(self.config.scenarios)


def resolve(config: TrainingConfig) -> TrainingPlan:
    """Check ``config`` (:class:`ConfigurationError` naming the parameter) and complete it from
    its hyperparameter file."""
    import baselines

    algorithm = check_algorithm(config.algorithm)
    info = algorithm_info(algorithm)
    check_action_scale(config.action_scale)
    check_n_envs(config.n_envs)
    check_training_seed(config.seed)
    at_least("timesteps", config.timesteps, 1)
    check_protocol(config.protocol)
    if not config.scenarios:
        raise ConfigurationError("scenarios must name at least one scenario")
    residual = config.prior not in (None, "hold")
    file = load_hyperparameters(config.env_id, algorithm, residual=residual, path=config.hyperparameter_file)
    prior = config.prior or file.prior
    if prior != "hold":
        check_baseline(config.env_id, prior, "prior")
    check_imitation(config.env_id, config.imitate, prior, config.imitation_steps)
    n_envs = config.n_envs if config.n_envs is not None else file.n_envs
    if config.imitate and (n_envs > 1 or info.recurrent):
        raise ConfigurationError(
            f"imitate clones into a feed-forward actor stepped in one process: not with {algorithm} "
            f"and n_envs {n_envs}"
        )
    if n_envs * len(config.scenarios) > ENV_SEED_STRIDE:
        raise ConfigurationError(
            f"n_envs {n_envs} x {len(config.scenarios)} scenarios is more than the {ENV_SEED_STRIDE} "
            "training envs a seed's streams hold"
        )
    scale = config.action_scale if config.action_scale is not None else file.action_scale
    interface = dataclasses.replace(file.interface, prior=prior, action_scale=float(scale))
    env_kwargs = {
        **(baselines.env_kwargs_for(prior, config.env_id) if prior != "hold" else {}),
        **file.env_kwargs,
        **config.env_kwargs,
    }
    costs = {
        "correction_cost": file.correction_cost,
        "error_cost": file.error_cost,
        "reward_weights": file.reward_weights,
        "teacher": file.teacher,
        "imitation_cost": file.imitation_cost,
    }
    return TrainingPlan(
        config=dataclasses.replace(config, algorithm=algorithm),
        interface=interface,
        env_kwargs=env_kwargs,
        costs=costs,
        randomize_task=file.randomize_task,
        normalize=file.normalize,
        policy=file.policy or info.policy,
        parameters={**file.parameters, **config.overrides},
        n_envs=n_envs,
        source=recorded_path(file.source),
    )


def make_training_env(
    env_id: str,
    env_kwargs: dict[str, Any],
    scenario: str,
    interface: InterfaceSettings,
    randomize: bool,
    costs: dict[str, Any],
    in_worker: bool = False,
    task_draws: str | None = None,
) -> gym.Env:
    """One training env (``costs``: the training-only LearningWrapper keywords). In a worker
    process (``in_worker``) Ctrl-C is left to the training process, which stops the run and
    checkpoints it while its workers keep serving."""
    from stable_baselines3.common.monitor import Monitor

    if in_worker:
        signal.signal(signal.SIGINT, signal.SIG_IGN)
    env = make_env(env_id, env_kwargs, scenario=scenario, env_checker=TRAINING_ENV_CHECKER)
    wrapped = LearningWrapper.from_settings(
        env, interface, randomize_task=randomize, task_draws=task_draws, **costs
    )
    return Monitor(wrapped)


def make_vec_env(plan: TrainingPlan) -> Any:
    """The training envs (see the module docstring), not yet seeded or normalised."""
    from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv

    config = plan.config
    in_worker = plan.n_envs > 1

    def factory(scenario: str) -> Callable[[], gym.Env]:
        return lambda: make_training_env(
            config.env_id,
            plan.env_kwargs,
            scenario,
            plan.interface,
            plan.randomize_task,
            plan.costs,
            in_worker,
            plan.task_draws,
        )

    factories = [factory(s) for s in config.scenarios for _ in range(plan.n_envs)]
    return SubprocVecEnv(factories) if in_worker else DummyVecEnv(factories)


def make_eval_envs(plan: TrainingPlan) -> list[gym.Env]:
    """One evaluation env per training scenario: the env's own tasks, the objective's weights."""
    return [
        LearningWrapper.from_settings(
            make_env(plan.config.env_id, plan.env_kwargs, scenario=s, env_checker=TRAINING_ENV_CHECKER),
            plan.interface,
            randomize_task=False,
            task_draws=plan.task_draws,
            reward_weights=plan.costs["reward_weights"],  # the objective; the costs only shape training
        )
        for s in plan.config.scenarios
    ]
