"""Imitation start of an agent: behaviour cloning of a baseline into the actor before RL.

A pure agent (prior ``"hold"``) has no baseline at run time, but it may start from one; a
residual agent may start from another baseline than its prior (its network then learns the
difference between the two). Every step is labelled with the teacher's clean action expressed
as the agent's correction, ``a* = clip((u_teacher - prior) / scale, -1, 1)`` with ``prior`` the
holding action or the residual's baseline, and the actor is fitted to the labels by mean
squared error. The data comes in ``rounds`` (DAgger): in the first the teacher drives, in the
later ones the actor fitted so far does, so that the data holds the states the actor itself
drifts into; Gaussian noise on the executed action widens both. Off-policy algorithms also keep
these transitions in their replay buffer, so that the critic first learns the value of the
behaviour the actor starts from. The observation statistics are frozen at the end (the actor was
fitted under them). RL then trains the network alone: the shipped policy is the network (on its
prior), the teacher is not part of it.
"""

from __future__ import annotations

import sys
import time
from dataclasses import dataclass
from typing import Any

import numpy as np

from agents.wrappers import LearningWrapper, teacher_correction
from stewart_gym.validation import ConfigurationError


@dataclass(frozen=True)
class ImitationResult:
    """What the cloning reached: the teacher, the labelled steps and data rounds, the rms of the
    labels and the actor's final mean squared error on them (in correction units)."""

    teacher: str
    steps: int
    rounds: int
    label_rms: float
    fit_mse: float


def _wrappers(venv: Any) -> list[LearningWrapper]:
    wrappers = []
    for env in venv.venv.envs:  # VecNormalize -> DummyVecEnv -> Monitor -> LearningWrapper
        while not isinstance(env, LearningWrapper):
            env = env.env
        wrappers.append(env)
    return wrappers


def teacher_label(wrapper: LearningWrapper, teacher: Any) -> np.ndarray:
    """The teacher's action on the wrapper's current raw observation, as the agent's correction."""
    return teacher_correction(wrapper.interface, teacher, wrapper.raw_observation)


def _actor_output(model: Any, obs: Any) -> Any:
    if hasattr(model, "actor"):  # SAC and TD3: the deterministic, squashed action
        return (
            model.actor(obs, deterministic=True) if hasattr(model.actor, "action_dist") else model.actor(obs)
        )
    return model.policy.get_distribution(obs).get_actions(deterministic=True)


def imitate(
    model: Any,
    venv: Any,
    teacher_name: str,
    steps: int,
    *,
    noise: float = 0.1,
    rounds: int = 3,
    epochs: int = 100,
    seed: int = 0,
) -> ImitationResult:
    """Clone ``teacher_name`` into ``model``'s actor (see the module docstring).

    Parameters
    ----------
    model
        A freshly built SB3 SAC, TD3 or PPO model on ``venv``.
    venv
        Its ``VecNormalize(DummyVecEnv(...))`` of :class:`~agents.wrappers.LearningWrapper` envs
        (a pure agent's or a residual's); its observation statistics are updated by the teacher's steps.
    teacher_name
        A baseline that drives the env.
    steps
        Labelled steps in all (>= 1), across the vectorised envs and the rounds.
    noise
        Standard deviation of the Gaussian noise on the executed correction.
    rounds
        Data rounds (>= 1): the teacher drives the first, the actor fitted so far the others.
    epochs
        Passes of the mean-squared-error fit over the data gathered so far, after each round.
    seed
        Seed of the noise and of the minibatch order.

    Returns
    -------
    ImitationResult
    """
    import torch

    import baselines

    if steps < 1 or rounds < 1:
        raise ConfigurationError(f"imitation steps and rounds must be >= 1, got {steps} and {rounds}")
    wrappers = _wrappers(venv)
    if any(w.interface.task_space for w in wrappers):
        raise ConfigurationError("imitation clones joint-space corrections, not task-space wrenches")
    teachers = [baselines.make(teacher_name, w.env) for w in wrappers]
    rng = np.random.default_rng(seed)
    start = time.perf_counter()
    buffer = getattr(model, "replay_buffer", None)
    network = model.actor if hasattr(model, "actor") else model.policy
    optimizer = torch.optim.Adam(network.parameters(), lr=1e-3)
    generator = torch.Generator().manual_seed(seed)
    features: list[np.ndarray] = []
    labels: list[np.ndarray] = []
    venv.reset()
    for teacher in teachers:
        teacher.reset()
    original = venv.get_original_obs()
    per_round = max(1, steps // (len(wrappers) * rounds))
    for round_index in range(rounds):
        for _ in range(per_round):
            label = np.stack([teacher_label(w, t) for w, t in zip(wrappers, teachers, strict=True)])
            if round_index == 0:
                driven = label
            else:
                driven, _ = model.predict(venv.normalize_obs(original), deterministic=True)
            executed = np.clip(driven + rng.normal(0.0, noise, label.shape), -1.0, 1.0).astype(np.float32)
            features.append(original)
            labels.append(label)
            _, _, dones, infos = venv.step(executed)
            following = venv.get_original_obs()
            if buffer is not None:
                after = following.copy()
                for i, done in enumerate(dones):
                    if done and "terminal_observation" in infos[i]:
                        after[i] = venv.unnormalize_obs(infos[i]["terminal_observation"])
                buffer.add(original, after, executed, venv.get_original_reward(), dones, infos)
            for teacher, done in zip(teachers, dones, strict=True):
                if done:
                    teacher.reset()
            original = following
        x = torch.as_tensor(venv.normalize_obs(np.concatenate(features)), dtype=torch.float32)
        y = torch.as_tensor(np.concatenate(labels), dtype=torch.float32)
        for _ in range(epochs):
            for batch in torch.randperm(len(x), generator=generator).split(256):
                loss = torch.mean((_actor_output(model, x[batch]) - y[batch]) ** 2)
                optimizer.zero_grad()
                loss.backward()
                optimizer.step()
        print(
            f"[imitation] round {round_index + 1}/{rounds}: {len(x)} labelled steps, last batch mse "
            f"{loss.item():.2e}, {time.perf_counter() - start:.0f} s",
            file=sys.stderr,
            flush=True,
        )
    venv.training = False  # the statistics the actor was fitted under
    with torch.no_grad():
        mse = float(torch.mean((_actor_output(model, x) - y) ** 2))
    if hasattr(model, "actor_target"):
        model.actor_target.load_state_dict(model.actor.state_dict())
    return ImitationResult(teacher_name, len(x), rounds, float(np.sqrt(np.mean(np.square(y.numpy())))), mse)
