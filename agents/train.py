"""Train a stable-baselines3 or sb3-contrib agent on a stewart_gym env, fit for one CPU core per
process, and continue an interrupted training.

The agent learns on :class:`agents.wrappers.LearningWrapper` (scaled features with memory, actions
about a prior) with VecNormalize on the features, one torch thread per process, the training envs
of :mod:`agents.training_plan` (``n_envs`` per scenario, in worker processes when more than one).
SB3's ``learn`` runs with the callbacks of :mod:`agents.callbacks`: a progress line every
``progress_s`` seconds, an evaluation on a separately seeded env per training scenario (the env's
own task, deterministic actions) every ``eval_every`` steps that keeps the best agent (fewest
failures, then highest mean return, with the hyperparameters' ``reward_weights`` applied: they
restate the objective, where ``correction_cost`` and ``error_cost`` only shape training), and a
checkpoint every ``checkpoint_every`` steps. Ctrl-C stops at the next step and leaves a checkpoint;
:func:`resume_training` continues it to its step count (model and optimisers, replay buffer,
observation statistics, step count, evaluation history and best agent), as rl-zoo3's continued
training does. The folders are described in :mod:`agents.agent_folder`.
"""

from __future__ import annotations

import dataclasses
import json
import math
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from agents.agent_folder import REPLAY_BUFFER_FILE, AgentWriter, read_checkpoint
from agents.algorithms import ALGORITHMS, algorithm_class, algorithm_info, check_algorithm
from agents.callbacks import (
    EVAL_SEED,
    ActorWarmupCallback,
    CheckpointCallback,
    Evaluation,
    EvaluationCallback,
    EvaluationHistory,
    InterruptCallback,
    ProgressCallback,
    evaluate_features,
)
from agents.loading import METADATA_FILE, MODEL_FILE, NORMALIZER_FILE
from agents.training_config import (
    MAX_ACTION_SCALE,
    InterfaceSettings,
    TrainingConfig,
    check_action_scale,
    check_baseline,
    check_imitation,
    env_seed,
    resumed_env_seed,
)
from agents.training_plan import TrainingPlan, make_eval_envs, make_vec_env, resolve
from stewart_gym.validation import ConfigurationError

__all__ = [
    "ALGORITHMS",
    "EVAL_SEED",
    "MAX_ACTION_SCALE",
    "InterfaceSettings",
    "TrainingConfig",
    "TrainingResult",
    "check_action_scale",
    "check_algorithm",
    "check_baseline",
    "check_imitation",
    "evaluate_features",
    "resume_training",
    "train",
    "train_agent",
]

#: algorithms whose actor samples a squashed Gaussian with a learned log-std head (SAC's actor)
_SQUASHED_GAUSSIAN = ("SAC", "TQC", "CrossQ")


@dataclass
class TrainingResult:
    """Where the agent was saved, the steps and seconds of this session, the best evaluation,
    and whether the run was interrupted (then ``OUT/checkpoint`` continues it)."""

    path: str
    timesteps: int
    seconds: float
    best_return: float
    best_failure_rate: float
    interrupted: bool = False


def _last_linear(module: Any) -> Any:
    import torch.nn as nn

    linears = [m for m in module.modules() if isinstance(m, nn.Linear)]
    return linears[-1]


def _zero_last_layer(model: Any, algorithm: str, log_std_init: float | None = None) -> None:
    """Start the learned correction at exactly zero, so training starts at the prior: the last
    layer of the actor's mean (SAC, TQC, CrossQ; TD3's actor and its target) or of the policy's
    action net (PPO, RecurrentPPO, after its LSTM). For the squashed-Gaussian actors without gSDE,
    also start their exploration at ``exp(log_std_init)`` (SB3 applies
    ``policy_kwargs["log_std_init"]`` only with gSDE), so that the first episodes explore about
    the prior instead of shaking the machine apart."""
    import torch

    with torch.no_grad():
        if algorithm in _SQUASHED_GAUSSIAN and log_std_init is not None and not model.use_sde:
            layer = _last_linear(model.actor.log_std)
            layer.weight.zero_()
            layer.bias.fill_(float(log_std_init))
        if algorithm in _SQUASHED_GAUSSIAN:
            modules = [model.actor.mu]
        elif algorithm == "TD3":
            modules = [model.actor.mu, model.actor_target.mu]
        else:
            modules = [model.policy.action_net]
        for module in modules:
            layer = _last_linear(module)
            layer.weight.zero_()
            layer.bias.zero_()


def _model_parameters(plan: TrainingPlan, action_size: int) -> dict[str, Any]:
    """The SB3 constructor keywords: the plan's, the exploration noise built, and for an
    off-policy learner stepping several envs, a gradient step per two env steps."""
    params = dict(plan.parameters)
    noise_std = params.pop("action_noise_std", None)
    if noise_std is not None:
        from stable_baselines3.common.noise import NormalActionNoise

        params["action_noise"] = NormalActionNoise(
            np.zeros(action_size), np.full(action_size, float(noise_std))
        )
    if algorithm_info(plan.config.algorithm).off_policy and plan.total_envs > 1:
        params.setdefault("train_freq", 1)
        params["gradient_steps"] = max(1, plan.total_envs // 2)
    return params


def _base_metadata(plan: TrainingPlan, params: dict[str, Any]) -> dict[str, Any]:
    import stable_baselines3 as sb3
    import torch

    import stewart_gym

    config = plan.config
    return {
        "env_id": config.env_id,
        "eval_env_kwargs": plan.env_kwargs,
        "training_scenarios": list(config.scenarios),
        "training_tasks": (
            "benchmark training distribution: scenario magnitudes and tasks"
            if plan.task_draws
            else "randomized"
            if plan.randomize_task
            else "default"
        ),
        "protocol": config.protocol,
        **plan.costs,
        "algorithm": config.algorithm,
        "hyperparameters": {
            k: repr(v) if not isinstance(v, (int, float, str)) else v for k, v in params.items()
        },
        "hyperparameter_file": plan.source,
        "interface": plan.interface.as_dict(),
        "seed": config.seed,
        "total_timesteps": config.timesteps,
        "n_envs": plan.n_envs,
        "package_version": stewart_gym.__version__,
        "sb3_version": sb3.__version__,
        "torch_threads": torch.get_num_threads(),
        "actor_warmup": config.actor_warmup,
    }


def _log(message: str) -> None:
    print(message, file=sys.stderr, flush=True)


def train(config: TrainingConfig, **changes: Any) -> TrainingResult:
    """Train the run ``config`` (with ``changes`` to its fields, e.g. ``seed=1``) and save the
    agent folder ``config.path`` (:mod:`agents.agent_folder`)."""
    import torch
    from stable_baselines3.common.vec_env import VecNormalize

    torch.set_num_threads(1)
    plan = resolve(dataclasses.replace(config, **changes))
    config = plan.config
    gamma = float(plan.parameters.get("gamma", 0.99))
    venv = VecNormalize(make_vec_env(plan), **plan.normalize, clip_obs=10.0, gamma=gamma)
    venv.seed(env_seed(config.seed))
    params = _model_parameters(plan, int(np.prod(venv.action_space.shape or (0,))))
    cls = algorithm_class(config.algorithm)
    model = cls(plan.policy, venv, seed=config.seed, verbose=0, device="cpu", **params)
    _zero_last_layer(model, config.algorithm, params.get("policy_kwargs", {}).get("log_std_init"))
    Path(config.path).mkdir(parents=True, exist_ok=True)
    writer = AgentWriter(model, _base_metadata(plan, params))
    if config.imitate:
        from agents.imitation import imitate as clone

        cloned = clone(model, venv, config.imitate, config.imitation_steps, seed=config.seed)
        writer.base_metadata["imitation"] = dataclasses.asdict(cloned)
        _log(
            f"[imitation] {config.imitate}: {cloned.steps} teacher steps, label rms {cloned.label_rms:.3f}, "
            f"fit mse {cloned.fit_mse:.4f}"
        )
    return _learn(plan, model, writer, EvaluationHistory(), next_eval=0, next_checkpoint=None)


def _best_saved(out: Path, history: EvaluationHistory) -> EvaluationHistory:
    """``history``, its best replaced by the saved best agent's evaluation where that one came
    after the checkpoint (a run killed without the chance to checkpoint)."""
    path = out / METADATA_FILE
    if not path.is_file():
        return history
    meta = json.loads(path.read_text(encoding="utf-8"))
    steps, summary = meta.get("best_at_steps"), meta.get("evaluation")
    if steps is None or summary is None or (history.best is not None and steps <= history.best.timesteps):
        return history
    best = Evaluation(
        int(steps), float(meta.get("wall_time_s", 0.0)), **{k: float(v) for k, v in summary.items()}
    )
    return EvaluationHistory(history.rows, best)


def resume_training(path: str | Path, timesteps: int | None = None, option: str = "resume") -> TrainingResult:
    """Continue the training saved in ``path`` from its checkpoint to its step count (or to
    ``timesteps`` in all); :class:`ConfigurationError` naming ``option`` when ``path`` holds no
    checkpoint or the run is already there."""
    import torch
    from stable_baselines3.common.vec_env import VecNormalize

    torch.set_num_threads(1)
    out = Path(path)
    state = read_checkpoint(out, option)
    config = TrainingConfig.from_json(state["config"])
    config = dataclasses.replace(config, path=str(out), timesteps=timesteps or config.timesteps)
    plan = resolve(config)
    done = int(state["timesteps_done"])
    if done >= config.timesteps:
        raise ConfigurationError(
            f"{option}: the run in {str(out)!r} has done {done} of its {config.timesteps} steps; "
            "give more --timesteps to train on"
        )
    folder = Path(state["folder"])
    venv = VecNormalize.load(str(folder / NORMALIZER_FILE), make_vec_env(plan))
    model = algorithm_class(config.algorithm).load(str(folder / MODEL_FILE), env=venv, device="cpu")
    if (folder / REPLAY_BUFFER_FILE).is_file():
        model.load_replay_buffer(str(folder / REPLAY_BUFFER_FILE))
    model.set_random_seed(config.seed + done)  # the networks' and exploration's draws go on anew
    resumes = int(state.get("resumes", 0)) + 1
    venv.seed(resumed_env_seed(config.seed, resumes, venv.num_envs))  # new tasks, the seed's own
    base = {**state["base_metadata"], "total_timesteps": config.timesteps}
    writer = AgentWriter(model, base, elapsed_before=float(state["wall_time_s"]))
    history = _best_saved(out, EvaluationHistory.from_json(state["evaluation"]))
    _log(
        f"[train] resuming {config.algorithm} on {config.env_id} in {out} at {done}/{config.timesteps} steps"
    )
    return _learn(plan, model, writer, history, state["next_eval"], state["next_checkpoint"], resumes)


def _learn(
    plan: TrainingPlan,
    model: Any,
    writer: AgentWriter,
    history: EvaluationHistory,
    next_eval: int,
    next_checkpoint: int | None,
    resumes: int = 0,
) -> TrainingResult:
    """Run SB3's ``learn`` to the plan's step count with the callbacks, then save the outcome."""
    from stable_baselines3.common.callbacks import CallbackList

    config = plan.config
    out = Path(config.path)
    eval_envs = make_eval_envs(plan)

    def save_best(evaluation: Evaluation) -> None:
        writer.save(out, {"best_at_steps": evaluation.timesteps, "evaluation": evaluation.summary()})

    evaluation = None
    if config.eval_every > 0:
        evaluation = EvaluationCallback(
            eval_envs, config.eval_every, config.eval_episodes, history, save_best,
            out / "evaluations.csv", writer.elapsed, next_eval,
        )  # fmt: skip

    def trainer_state() -> dict[str, Any]:
        return {
            "config": config.to_json(),
            "base_metadata": writer.base_metadata,
            "evaluation": history.to_json(),
            "next_eval": evaluation.next_at if evaluation is not None else 0,
            "next_checkpoint": checkpoint.next_at,
            "resumes": resumes,
        }

    checkpoint = CheckpointCallback(
        config.checkpoint_every, lambda: writer.save_checkpoint(out, trainer_state()), next_checkpoint
    )
    interrupt = InterruptCallback()
    callbacks = [
        ActorWarmupCallback(config.actor_warmup),
        ProgressCallback(config.timesteps, config.progress_s),
        *([evaluation] if evaluation is not None else []),
        checkpoint,
        interrupt,
    ]
    try:
        model.learn(
            total_timesteps=config.timesteps - model.num_timesteps,
            callback=CallbackList(callbacks),
            reset_num_timesteps=resumes == 0,
        )
    finally:
        interrupt.restore()
    if interrupt.interrupted:
        folder = writer.save_checkpoint(out, trainer_state())
        _log(
            f"[train] stopped at {model.num_timesteps}/{config.timesteps} steps; checkpoint saved in {folder}"
        )
    else:
        if config.checkpoint_every:  # the step callback's last one may precede the last update (PPO)
            writer.save_checkpoint(out, trainer_state())
        _finish(model, writer, history, eval_envs, out, config.eval_episodes)
    for env in eval_envs:
        env.close()
    model.get_env().close()
    best = history.best
    return TrainingResult(
        str(out),
        int(model.num_timesteps),
        time.perf_counter() - writer.start,  # this session, the imitation start included
        best.mean_return if best is not None else math.nan,
        best.failure_rate if best is not None else math.nan,
        interrupted=interrupt.interrupted,
    )


def _finish(
    model: Any,
    writer: AgentWriter,
    history: EvaluationHistory,
    eval_envs: list[Any],
    out: Path,
    episodes: int,
) -> None:
    """After the last step: with no evaluation so far, evaluate the final agent and save it as the
    agent; else save it as ``OUT/final`` and note the training's steps and time in the best one's
    metadata."""
    if history.best is None:
        mean_return, failure_rate, length = evaluate_features(
            model, eval_envs, model.get_vec_normalize_env(), episodes, EVAL_SEED
        )
        final = Evaluation(int(model.num_timesteps), writer.elapsed(), mean_return, failure_rate, length)
        history.best = final
        writer.save(out, {"best_at_steps": final.timesteps, "evaluation": final.summary()})
        return
    writer.save(out / "final", {})
    meta_path = out / METADATA_FILE
    meta = json.loads(meta_path.read_text(encoding="utf-8"))
    meta["training_wall_time_s"] = round(writer.elapsed(), 1)
    meta["training_timesteps"] = int(model.num_timesteps)
    meta_path.write_text(json.dumps(meta, indent=2) + "\n", encoding="utf-8")


def train_agent(
    env_id: str, algorithm: str = "SAC", timesteps: int = 50_000, **options: Any
) -> TrainingResult:
    """Train ``algorithm`` on ``env_id`` for ``timesteps`` env steps and save the agent folder
    ``path``: :func:`train` of a :class:`~agents.training_config.TrainingConfig`.

    Parameters
    ----------
    env_id, algorithm, timesteps
        As in :class:`~agents.training_config.TrainingConfig`.
    **options
        Its other fields (``seed``, ``path``, ``scenarios``, ``prior``, ``n_envs``, ...); any other
        keyword is an SB3 constructor keyword that replaces the hyperparameter file's.

    Returns
    -------
    TrainingResult
    """
    fields = {f.name for f in dataclasses.fields(TrainingConfig)} - {"overrides"}
    settings = {k: v for k, v in options.items() if k in fields}
    overrides = {k: v for k, v in options.items() if k not in fields}
    if "scenarios" in settings:
        settings["scenarios"] = tuple(settings["scenarios"])
    if "path" in settings:
        settings["path"] = str(settings["path"])
    settings["env_kwargs"] = dict(settings.get("env_kwargs") or {})
    return train(TrainingConfig(env_id, algorithm, timesteps, **settings, overrides=overrides))
