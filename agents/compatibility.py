"""Whether a saved agent fits the env it is about to drive.

Three checks, from hard to soft: the env it was trained on (its metadata's ``env_id``), the
network's observation and action spaces against what the env (through the agent's interface)
will give and take (shape, dtype and bounds: two envs whose observations merely have the same
size are told apart), and the env keywords it was trained with. The first two raise
:class:`~stewart_gym.validation.ConfigurationError`; different keywords give one
:class:`AgentKeywordWarning`, since an agent may be evaluated off its training conditions on
purpose (a heavier payload, another step size).
"""

from __future__ import annotations

import json
import warnings
from typing import Any

import gymnasium as gym
import numpy as np

from stewart_gym.envs.card import env_card
from stewart_gym.envs.keywords import keyword_defaults
from stewart_gym.validation import ConfigurationError

#: keywords that choose the evaluation conditions, never the agent's inputs or outputs
CONDITION_KEYWORDS = ("scenario", "render_mode", "max_episode_steps")


class AgentKeywordWarning(UserWarning):
    """An agent drives an env built with other keywords than the ones it was trained with."""


def _describe(space: gym.Space) -> str:
    if isinstance(space, gym.spaces.Box):
        low, high = np.unique(space.low), np.unique(space.high)
        bounds = f"[{low[0]:g}, {high[0]:g}]" if low.size == high.size == 1 else "per-element bounds"
        return f"Box{space.shape} {space.dtype} {bounds}"
    return str(space)


def check_spaces(agent: str, model: Any, observation_space: gym.Space, action_space: gym.Space) -> None:
    """``ConfigurationError`` unless the SB3 ``model``'s spaces equal the ones it will get."""
    for kind, theirs, ours in (
        ("observation", model.observation_space, observation_space),
        ("action", model.action_space, action_space),
    ):
        if theirs != ours:
            raise ConfigurationError(
                f"agent {agent!r} was trained with {kind} space {_describe(theirs)}; "
                f"this env gives {_describe(ours)}"
            )


def check_env_id(agent: str, meta: dict[str, Any], env_name: str) -> None:
    """``ConfigurationError`` unless the metadata names ``env_name`` (without namespace)."""
    trained_on = meta.get("env_id")
    if not isinstance(trained_on, str):
        raise ConfigurationError(f"agent {agent!r}: its metadata.json names no env_id")
    if trained_on.split("/", 1)[-1] != env_name:
        raise ConfigurationError(
            f"agent {agent!r} was trained on {trained_on.split('/', 1)[-1]}, not {env_name}"
        )


def _plain(value: Any) -> str:
    """A keyword value as JSON text, so that a tuple and the list it became in metadata agree."""
    return json.dumps(value, sort_keys=True, default=repr)


def keyword_differences(meta: dict[str, Any], env: gym.Env) -> dict[str, tuple[Any, Any]]:
    """Keyword -> (trained with, now) for each env keyword that differs from the agent's training
    (``meta["eval_env_kwargs"]``, defaults filled in), scenario and render mode aside."""
    base = env.unwrapped
    if base.spec is None:
        return {}
    return keyword_differences_of(meta, base.spec.id, getattr(base, "_ezpickle_kwargs", {}))


def keyword_differences_of(
    meta: dict[str, Any], env_id: str, env_kwargs: dict[str, Any]
) -> dict[str, tuple[Any, Any]]:
    """:func:`keyword_differences` of an env ``env_id`` that ``env_kwargs`` would build. An agent
    trained on randomized tasks was trained on every value of the env's
    ``task_keywords_trained_whole`` (the cueing env's maneuvers, one an episode): those are
    conditions too."""
    defaults = keyword_defaults(env_id)
    trained = {**defaults, **meta.get("eval_env_kwargs", {})}
    now = {**defaults, **env_kwargs}
    conditions = set(CONDITION_KEYWORDS)
    if meta.get("training_tasks") == "randomized":
        conditions |= set(env_card(env_id).task_keywords_trained_whole)
    return {
        key: (trained.get(key), now.get(key))
        for key in sorted(set(trained) | set(now))
        if key not in conditions and _plain(trained.get(key)) != _plain(now.get(key))
    }


def warn_sweep_differences(
    agent: str, meta: dict[str, Any], env_id: str, cells: list[dict[str, Any]]
) -> None:
    """One :class:`AgentKeywordWarning` for an agent about to drive envs built with each of
    ``cells`` (env keywords, one dict per evaluation cell): each differing keyword once, with
    every value it takes (a robustness sweep's values)."""
    merged: dict[str, tuple[Any, list[Any]]] = {}
    for kwargs in cells:
        for key, (then, now) in keyword_differences_of(meta, env_id, kwargs).items():
            values = merged.setdefault(key, (then, []))[1]
            if _plain(now) not in map(_plain, values):
                values.append(now)
    if merged:
        listed = ", ".join(
            f"{k}={'/'.join(repr(v) for v in nows)} (trained with {then!r})"
            for k, (then, nows) in merged.items()
        )
        warnings.warn(f"agent {agent!r} drives an env built with {listed}", AgentKeywordWarning, stacklevel=3)


def warn_keyword_differences(agent: str, meta: dict[str, Any], env: gym.Env) -> None:
    """One :class:`AgentKeywordWarning` listing the keywords that differ, if any."""
    different = keyword_differences(meta, env)
    if different:
        listed = ", ".join(f"{k}={now!r} (trained with {then!r})" for k, (then, now) in different.items())
        warnings.warn(f"agent {agent!r} drives an env built with {listed}", AgentKeywordWarning, stacklevel=3)
