"""Train a stable-baselines3 agent on a stewart_gym env, fit for one CPU core.

The agent learns on :class:`agents.wrappers.LearningWrapper` (scaled features with memory, actions
about a prior) with VecNormalize on the features. One torch thread per process. During training:
a progress line every ``progress_s`` seconds (steps, steps/s, recent episode return, length and
termination reasons, ETA), a checkpoint every ``checkpoint_every`` steps, and an evaluation on a
separately seeded env per training scenario (the env's own task, deterministic actions) every
``eval_every`` steps that keeps the best agent (fewest failures, then highest mean return, with
the hyperparameters' ``reward_weights`` applied: they restate the objective, where
``correction_cost`` and ``error_cost`` only shape training).
The saved agent is a folder: ``model.zip``, ``vecnormalize.pkl`` and
``metadata.json`` (env id and keywords, algorithm, hyperparameters, interface, seed, steps, wall
time, versions, evaluation), plus ``evaluations.csv``, the learning curve.
"""

from __future__ import annotations

import collections
import dataclasses
import json
import math
import pickle
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

from agents.hyperparameters import load_hyperparameters
from agents.loading import METADATA_FILE, MODEL_FILE, NORMALIZER_FILE
from agents.wrappers import LearningWrapper
from stewart_gym.validation import ConfigurationError, at_least

ALGORITHMS = ("SAC", "TD3", "PPO")
EVAL_SEED = 1_000_000  # evaluation episodes are seeded apart from training ones


#: span of a learned correction, as a fraction of the action range: (0, MAX_ACTION_SCALE]
MAX_ACTION_SCALE = 2.0


def check_algorithm(algorithm: str, option: str = "algorithm") -> str:
    """``algorithm`` in upper case; :class:`ConfigurationError` naming ``option`` unless it is one
    of :data:`ALGORITHMS` (in any case)."""
    if algorithm.upper() not in ALGORITHMS:
        raise ConfigurationError(f"{option} must be one of {', '.join(ALGORITHMS)}, got {algorithm!r}")
    return algorithm.upper()


def check_action_scale(scale: float | None, option: str = "action_scale") -> float | None:
    """``scale`` (None: the hyperparameter file's); :class:`ConfigurationError` naming ``option``
    unless it lies in (0, :data:`MAX_ACTION_SCALE`]."""
    if scale is not None and not 0.0 < scale <= MAX_ACTION_SCALE:
        raise ConfigurationError(f"{option} must be in (0, {MAX_ACTION_SCALE:g}], got {scale}")
    return scale


def check_baseline(env_id: str, name: str, option: str) -> str:
    """``name``; :class:`ConfigurationError` naming ``option`` unless it is a baseline that drives
    ``env_id`` (a residual agent's prior, an imitated teacher)."""
    import baselines

    available = baselines.baselines_for(env_id)
    if name not in available:
        raise ConfigurationError(f"{option} {name!r} is not a baseline of {env_id}: {', '.join(available)}")
    return name


def check_imitation(
    env_id: str,
    imitate: str | None,
    prior: str | None,
    steps: int,
    options: tuple[str, str, str] = ("imitate", "prior", "imitation_steps"),
) -> None:
    """:class:`ConfigurationError` unless ``imitate`` (when given) is a baseline of ``env_id``
    cloned into a pure agent (no residual ``prior``) from ``steps`` >= 1 teacher steps; the
    message names the three ``options`` (the CLI's ``--imitate``, ``--residual``,
    ``--imitation-steps``)."""
    if imitate is None:
        return
    if prior not in (None, "hold"):
        raise ConfigurationError(f"{options[0]} starts a pure agent; it does not combine with {options[1]}")
    check_baseline(env_id, imitate, options[0])
    at_least(options[2], steps, 1)


@dataclass
class TrainingResult:
    path: str
    timesteps: int
    seconds: float
    best_return: float
    best_failure_rate: float


def _make_training_env(
    env_id: str,
    env_kwargs: dict[str, Any],
    scenario: str,
    interface: dict[str, Any],
    randomize: bool,
    costs: dict[str, Any],
) -> gym.Env:
    """``costs``: the training-only LearningWrapper keywords (costs, reward weights, teacher)."""
    from stable_baselines3.common.monitor import Monitor

    env = gym.make(env_id, **{**env_kwargs, "scenario": scenario})
    return Monitor(LearningWrapper(env, randomize_task=randomize, **costs, **interface))


def _last_linear(module: Any) -> Any:
    import torch.nn as nn

    linears = [m for m in module.modules() if isinstance(m, nn.Linear)]
    return linears[-1]


def _zero_last_layer(model: Any, algorithm: str, log_std_init: float | None = None) -> None:
    """Start the learned correction at exactly zero, so training starts at the prior; for SAC
    without gSDE, also start its exploration at ``exp(log_std_init)`` (SB3 applies
    ``policy_kwargs["log_std_init"]`` only with gSDE), so that the first episodes explore about
    the prior instead of shaking the machine apart."""
    import torch

    with torch.no_grad():
        if algorithm == "SAC" and log_std_init is not None and not model.use_sde:
            layer = _last_linear(model.actor.log_std)
            layer.weight.zero_()
            layer.bias.fill_(float(log_std_init))
        if algorithm == "SAC":
            modules = [model.actor.mu]
        elif algorithm == "TD3":
            modules = [model.actor.mu, model.actor_target.mu]
        else:
            modules = [model.policy.action_net]
        for module in modules:
            layer = _last_linear(module)
            layer.weight.zero_()
            layer.bias.zero_()


def evaluate_features(
    model: Any, envs: Sequence[gym.Env], normalizer: Any, episodes: int, seed: int
) -> tuple[float, float, float]:
    """Mean return, failure rate and mean length of deterministic episodes on wrapped envs (one
    per training scenario; ``episodes`` in all, at least one per env)."""
    returns, failures, lengths = [], 0, []
    per_env = max(1, episodes // len(envs))
    for env, k in ((env, k) for env in envs for k in range(per_env)):
        obs, _ = env.reset(seed=seed + k)
        total, steps = 0.0, 0
        while True:
            action, _ = model.predict(normalizer.normalize_obs(obs[None, :])[0], deterministic=True)
            obs, reward, terminated, truncated, _ = env.step(action)
            total += float(reward)
            steps += 1
            if terminated or truncated:
                failures += int(terminated)
                break
        returns.append(total)
        lengths.append(steps)
    return float(np.mean(returns)), failures / len(returns), float(np.mean(lengths))


def _set_actor_trainable(model: Any, trainable: bool) -> None:
    for parameter in model.actor.parameters():
        parameter.requires_grad_(trainable)


def _callback(
    total: int,
    out: Path,
    save: Any,
    eval_env: Sequence[gym.Env] | None,
    eval_every: int,
    eval_episodes: int,
    checkpoint_every: int,
    progress_s: float,
    actor_warmup: int = 0,
) -> Any:
    from stable_baselines3.common.callbacks import BaseCallback

    class Progress(BaseCallback):
        def __init__(self) -> None:
            super().__init__()
            self.start = time.perf_counter()
            self.last_print = 0.0
            self.returns: collections.deque[float] = collections.deque(maxlen=20)
            self.lengths: collections.deque[int] = collections.deque(maxlen=20)
            self.reasons: collections.Counter[str] = collections.Counter()
            self.best = (-math.inf, 1.0)
            self.next_eval = 0  # the first evaluation is of the untrained agent (a residual: its prior)
            self.next_checkpoint = checkpoint_every
            self.curve: list[tuple[int, float, float, float, float]] = []

        def _on_training_start(self) -> None:
            if actor_warmup > 0 and hasattr(self.model, "actor"):
                _set_actor_trainable(self.model, False)

        def _on_step(self) -> bool:
            if actor_warmup > 0 and self.num_timesteps == actor_warmup and hasattr(self.model, "actor"):
                _set_actor_trainable(self.model, True)
            for info, done in zip(self.locals["infos"], self.locals["dones"], strict=True):
                if done and "episode" in info:
                    self.returns.append(float(info["episode"]["r"]))
                    self.lengths.append(int(info["episode"]["l"]))
                    self.reasons[str(info.get("termination") or "truncated")] += 1
            n = self.num_timesteps
            now = time.perf_counter()
            if now - self.last_print > progress_s:
                self.last_print = now
                self._print(n, now)
            if eval_env is not None and eval_every > 0 and n >= self.next_eval:
                self.next_eval += eval_every
                self._evaluate(n, now)
            if checkpoint_every and n >= self.next_checkpoint:
                self.next_checkpoint += checkpoint_every
                save(out / "checkpoint", {"checkpoint_steps": n})
            return True

        def _print(self, n: int, now: float) -> None:
            rate = n / max(now - self.start, 1e-9)
            ret = f"{np.mean(self.returns):.1f}" if self.returns else "-"
            length = f"{np.mean(self.lengths):.0f}" if self.lengths else "-"
            reasons = ", ".join(f"{k} {v}" for k, v in self.reasons.most_common(3)) or "-"
            eta = (total - n) / max(rate, 1e-9)
            print(
                f"[train] {n}/{total} steps  {rate:.0f} steps/s  return {ret}  length {length}  "
                f"ends: {reasons}  ETA {eta / 60:.1f} min",
                file=sys.stderr,
                flush=True,
            )

        def _evaluate(self, n: int, now: float) -> None:
            normalizer = self.model.get_vec_normalize_env()
            assert eval_env is not None
            mean_return, failure_rate, length = evaluate_features(
                self.model, eval_env, normalizer, eval_episodes, EVAL_SEED
            )
            self.curve.append((n, now - self.start, mean_return, failure_rate, length))
            better = (failure_rate, -mean_return) < (self.best[1], -self.best[0])
            if better:
                self.best = (mean_return, failure_rate)
                save(out, {"best_at_steps": n, "evaluation": _evaluation(mean_return, failure_rate, length)})
            print(
                f"[eval] {n} steps: return {mean_return:.1f}, failure rate {failure_rate:.2f}, "
                f"length {length:.0f}{'  (best so far, saved)' if better else ''}",
                file=sys.stderr,
                flush=True,
            )
            with open(out / "evaluations.csv", "w", encoding="utf-8") as f:
                f.write("timesteps,seconds,mean_return,failure_rate,mean_length\n")
                for row in self.curve:
                    f.write(",".join(f"{v:.6g}" for v in row) + "\n")

    return Progress()


def _evaluation(mean_return: float, failure_rate: float, length: float) -> dict[str, float]:
    return {"mean_return": mean_return, "failure_rate": failure_rate, "mean_length": length}


def train_agent(
    env_id: str,
    algorithm: str = "SAC",
    timesteps: int = 50_000,
    seed: int = 0,
    env_kwargs: dict[str, Any] | None = None,
    path: str | Path = "agent",
    scenarios: Sequence[str] = ("nominal",),
    prior: str | None = None,
    action_scale: float | None = None,
    hyperparameter_file: str | None = None,
    eval_every: int = 5000,
    eval_episodes: int = 3,
    checkpoint_every: int = 20_000,
    progress_s: float = 10.0,
    actor_warmup: int = 0,
    imitate: str | None = None,
    imitation_steps: int = 20_000,
    **overrides: Any,
) -> TrainingResult:
    """Train ``algorithm`` on ``env_id`` and save the agent folder ``path``.

    Parameters
    ----------
    env_id : str
        A registered env id.
    algorithm : {"SAC", "TD3", "PPO"}
    timesteps : int
        Environment steps in all (>= 1).
    seed : int
        Seed of the networks, the training episodes and the task draws.
    env_kwargs : dict, optional
        Env keywords; they override the hyperparameter entry's ``env_kwargs``, which override the
        prior's (e.g. ``action_mode="angle"`` for ``servo_ik``).
    path : str or Path
        Folder the agent is saved to.
    scenarios : sequence of str
        One training env per scenario, stepped together (several = domain randomisation over them).
    prior : str, optional
        ``"hold"`` (a pure-RL agent) or a baseline name (a residual agent); default: the file's.
    action_scale : float, optional
        Span of the learned correction (default from the hyperparameter file).
    hyperparameter_file : str, optional
        rl-zoo3-style YAML (default ``agents/hyperparams/<algo>.yml``, or ``residual_<algo>.yml``
        for a residual prior).
    eval_every, eval_episodes, checkpoint_every, progress_s
        Evaluation, checkpoint and progress periods (``eval_every=0``: no evaluation during
        training, one at the end; ``checkpoint_every=0``: no checkpoints).
    actor_warmup : int
        Off-policy algorithms: steps during which only the critic learns (the actor, and so the
        exploration about the prior, stays as initialised), so that the first actor updates
        follow a critic that has seen the prior's behaviour instead of an untrained one.
    imitate, imitation_steps
        A pure agent only: a baseline whose behaviour is cloned into the actor from
        ``imitation_steps`` noisy teacher steps before RL starts (:mod:`agents.imitation`).
    **overrides
        SB3 constructor keywords that replace the file's.

    Returns
    -------
    TrainingResult
    """
    import torch

    torch.set_num_threads(1)
    algorithm = check_algorithm(algorithm)
    check_action_scale(action_scale)
    at_least("timesteps", timesteps, 1)
    import stable_baselines3 as sb3
    from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

    import baselines
    import stewart_gym

    config = load_hyperparameters(
        env_id, algorithm, residual=prior not in (None, "hold"), path=hyperparameter_file
    )
    prior = prior or config.prior
    if prior != "hold":
        check_baseline(env_id, prior, "prior")
    check_imitation(env_id, imitate, prior, imitation_steps)
    interface: dict[str, Any] = {
        "prior": prior,
        "action_scale": float(action_scale if action_scale is not None else config.action_scale),
        "leak_time": config.leak_time,
        "task_space": config.task_space,
    }
    kwargs = {
        **(baselines.env_kwargs_for(prior, env_id) if prior != "hold" else {}),
        **config.env_kwargs,
        **(env_kwargs or {}),
    }

    costs = {
        "correction_cost": config.correction_cost,
        "error_cost": config.error_cost,
        "reward_weights": config.reward_weights,
        "teacher": config.teacher,
        "imitation_cost": config.imitation_cost,
    }

    def factory(scenario: str) -> Callable[[], gym.Env]:
        return lambda: _make_training_env(env_id, kwargs, scenario, interface, config.randomize_task, costs)

    factories = [factory(s) for s in scenarios]
    gamma = float(config.parameters.get("gamma", 0.99))
    venv = VecNormalize(DummyVecEnv(factories), **config.normalize, clip_obs=10.0, gamma=gamma)
    venv.seed(seed)
    params = {**config.parameters, **overrides}
    noise_std = params.pop("action_noise_std", None)
    if noise_std is not None:
        from stable_baselines3.common.noise import NormalActionNoise

        size = int(np.prod(venv.action_space.shape or (0,)))
        params["action_noise"] = NormalActionNoise(np.zeros(size), np.full(size, float(noise_std)))
    if algorithm in ("SAC", "TD3") and len(scenarios) > 1:
        params.setdefault("train_freq", 1)
        params["gradient_steps"] = max(1, len(scenarios) // 2)
    model = getattr(sb3, algorithm)("MlpPolicy", venv, seed=seed, verbose=0, device="cpu", **params)
    _zero_last_layer(model, algorithm, params.get("policy_kwargs", {}).get("log_std_init"))
    out = Path(path)
    out.mkdir(parents=True, exist_ok=True)
    eval_env = [
        LearningWrapper(
            gym.make(env_id, **{**kwargs, "scenario": s}),
            randomize_task=False,
            reward_weights=config.reward_weights,  # the objective; the costs only shape training
            **interface,
        )
        for s in scenarios
    ]
    start = time.perf_counter()
    base_meta = {
        "env_id": env_id,
        "eval_env_kwargs": kwargs,
        "training_scenarios": list(scenarios),
        "training_tasks": "randomized" if config.randomize_task else "default",
        **costs,
        "algorithm": algorithm,
        "hyperparameters": {
            k: repr(v) if not isinstance(v, (int, float, str)) else v for k, v in params.items()
        },
        "hyperparameter_file": str(config.source),
        "interface": interface,
        "seed": seed,
        "total_timesteps": timesteps,
        "package_version": stewart_gym.__version__,
        "sb3_version": sb3.__version__,
        "torch_threads": torch.get_num_threads(),
        "actor_warmup": actor_warmup,
    }
    if imitate:
        from agents.imitation import imitate as clone

        cloned = clone(model, venv, imitate, imitation_steps, seed=seed)
        base_meta["imitation"] = dataclasses.asdict(cloned)
        print(
            f"[imitation] {imitate}: {cloned.steps} teacher steps, label rms {cloned.label_rms:.3f}, "
            f"fit mse {cloned.fit_mse:.4f}",
            file=sys.stderr,
            flush=True,
        )

    def save(folder: Path, extra: dict[str, Any]) -> None:
        folder.mkdir(parents=True, exist_ok=True)
        model.save(str(folder / MODEL_FILE))
        normalizer = model.get_vec_normalize_env()
        with open(folder / NORMALIZER_FILE, "wb") as f:
            venv_ref, normalizer.venv = normalizer.venv, None
            try:
                pickle.dump(normalizer, f)
            finally:
                normalizer.venv = venv_ref
        elapsed = time.perf_counter() - start
        meta: dict[str, Any] = {
            **base_meta,
            "timesteps_done": int(model.num_timesteps),
            "wall_time_s": round(elapsed, 1),
        }
        previous = folder / METADATA_FILE
        if previous.is_file():
            old = json.loads(previous.read_text(encoding="utf-8"))
            meta = {**{k: old[k] for k in ("best_at_steps", "evaluation") if k in old}, **meta}
        meta.update(extra)
        meta["steps_per_s"] = round(meta["timesteps_done"] / max(elapsed, 1e-9), 1)
        (folder / METADATA_FILE).write_text(json.dumps(meta, indent=2) + "\n", encoding="utf-8")

    callback = _callback(
        timesteps, out, save, eval_env, eval_every, eval_episodes, checkpoint_every, progress_s, actor_warmup
    )
    model.learn(total_timesteps=timesteps, callback=callback)
    if callback.best[0] == -math.inf:  # no evaluation ran: the final agent is the saved one
        mean_return, failure_rate, length = evaluate_features(
            model, eval_env, model.get_vec_normalize_env(), eval_episodes, EVAL_SEED
        )
        callback.best = (mean_return, failure_rate)
        save(
            out,
            {
                "best_at_steps": model.num_timesteps,
                "evaluation": _evaluation(mean_return, failure_rate, length),
            },
        )
    else:
        save(out / "final", {})
        meta_path = out / METADATA_FILE
        meta = json.loads(meta_path.read_text(encoding="utf-8"))
        meta["training_wall_time_s"] = round(time.perf_counter() - start, 1)
        meta["training_timesteps"] = int(model.num_timesteps)
        meta_path.write_text(json.dumps(meta, indent=2) + "\n", encoding="utf-8")
    seconds = time.perf_counter() - start
    for env in eval_env:
        env.close()
    venv.close()
    return TrainingResult(str(out), int(model.num_timesteps), seconds, callback.best[0], callback.best[1])
