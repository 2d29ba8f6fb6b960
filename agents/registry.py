"""Every policy by name: the papers' baselines, the shipped agents and saved agents.

A policy name is one of

- a baseline (``"fl_lqr"``, :mod:`baselines`), built from the env it will drive;
- a shipped agent of the env (``"residual_ppo"``, a folder under ``agents/pretrained/<env>/``);
- ``"sb3:PATH"``: an agent saved by ``stewart-gym train`` (a folder) or a bare SB3 ``.zip``.

:func:`make_policy` builds any of them for an env and checks it against that env (a baseline's
``supports``, an agent's env id and spaces); :func:`list_policies` names the ones an env offers.
A policy may need env keywords (a baseline's action mode, the keywords an agent was evaluated
with): :func:`policy_env_kwargs` gives them and :func:`make_policy_env` builds the env with them.
Listing agents needs no SB3; only loading one does.
"""

from __future__ import annotations

import importlib.util
import warnings
from collections.abc import Sequence
from functools import partial
from pathlib import Path
from typing import Any

import gymnasium as gym

import baselines
from agents.algorithms import ALGORITHMS, extra_of
from agents.compatibility import AgentKeywordWarning, warn_sweep_differences
from agents.loading import (
    METADATA_FILE,
    agent_env_kwargs,
    agent_summary,
    load_agent,
    pretrained_agents,
    read_metadata,
)
from stewart_gym.cells import EvaluationCell
from stewart_gym.envs import canonical_env_id
from stewart_gym.envs.card import env_card
from stewart_gym.envs.keywords import make_env
from stewart_gym.evaluation import Policy
from stewart_gym.protocols import check_protocol, draw_episode
from stewart_gym.validation import ConfigurationError

__all__ = [
    "SAVED_PREFIX",
    "AgentsLeftOutWarning",
    "agents_available",
    "check_policies",
    "fitting_agents",
    "evaluation_cell",
    "list_policies",
    "loadable_agents",
    "missing_package",
    "make_policy",
    "make_policy_env",
    "policy_env_kwargs",
    "policy_names",
    "shipped_agents",
]

#: prefix of a policy name that is the path of a saved agent
SAVED_PREFIX = "sb3:"


def _env_id(env_id: str) -> str:
    return canonical_env_id(env_id)


def shipped_agents(env_id: str) -> list[str]:
    """Names of the agents shipped for ``env_id`` (with or without the namespace)."""
    return list(pretrained_agents(_env_id(env_id)))


def _agent_path(name: str, env_id: str) -> str | None:
    """The saved agent ``name`` stands for (``sb3:PATH`` or a shipped agent), None for a baseline."""
    if name.startswith(SAVED_PREFIX):
        return name[len(SAVED_PREFIX) :]
    folder = pretrained_agents(env_id).get(name)
    return None if folder is None else str(folder)


def _describe_agent(env_id: str, name: str) -> str:
    summary = agent_summary(pretrained_agents(env_id)[name])
    kind = summary.start + (" about the holding effort" if summary.prior == "hold" else "")
    if summary.teacher is not None:
        kind += f", cloned from {summary.teacher}"
    budget = f"{summary.steps} steps ({summary.minutes:.0f} min, 1 core)"
    text = f"pretrained {summary.algorithm} agent, {kind}, {budget}"
    missing = missing_package(env_id, name)
    if missing is not None:
        text += f"; not loadable here: needs {missing} (pip install 'stewart-gym[{extra_of(missing)}]')"
    return text


def list_policies(env_id: str) -> dict[str, str]:
    """The policies ``env_id`` offers by name, each with a one-line description: the baselines
    that drive it (in registry order), then its shipped agents (what ``stewart-gym list`` prints).

    Examples
    --------
    >>> list(list_policies("StewartPosture-v0"))  # doctest: +SKIP
    ['zero', 'joint_pid', 'fl_lqr', 'smc_observer', 'bc_ppo']
    """
    env_id = _env_id(env_id)
    found = {name: baselines.describe(name) for name in baselines.baselines_for(env_id)}
    found.update({name: _describe_agent(env_id, name) for name in pretrained_agents(env_id)})
    return found


def _unknown(name: str, env_id: str) -> ConfigurationError:
    agents = ", ".join(shipped_agents(env_id)) or "none"
    return ConfigurationError(
        f"unknown policy {name!r} for {env_id}; baselines: {', '.join(baselines.baselines_for(env_id))}; "
        f"agents: {agents}"
    )


class AgentsLeftOutWarning(UserWarning):
    """Shipped agents a default policy list left out because a package they need is missing."""


def _installed(package: str) -> bool:
    try:
        return importlib.util.find_spec(package) is not None
    except ImportError:  # an import hook that refuses the package
        return False


def agents_available() -> bool:
    """True when shipped agents can be loaded here (the ``rl`` extra, stable-baselines3, is
    installed)."""
    return _installed("stable_baselines3")


def missing_package(env_id: str, name: str) -> str | None:
    """The first package that shipped agent ``name`` of ``env_id`` needs and that is not
    installed here (``stable_baselines3``, or its algorithm's: ``sb3_contrib`` for CrossQ),
    None when it can be loaded."""
    meta = read_metadata(pretrained_agents(_env_id(env_id))[name])
    algorithm = ALGORITHMS.get(meta.get("algorithm", ""))
    needed = ["stable_baselines3"] + ([algorithm.package] if algorithm is not None else [])
    return next((package for package in needed if not _installed(package)), None)


def loadable_agents(env_id: str, names: Sequence[str]) -> list[str]:
    """The shipped agents among ``names`` that can be loaded here; one
    :class:`AgentsLeftOutWarning` names the others and the extra that brings them."""
    missing = {name: missing_package(env_id, name) for name in names}
    left_out = {name: package for name, package in missing.items() if package is not None}
    if left_out:
        packages = sorted(set(left_out.values()))
        extras = sorted({extra_of(package) for package in packages})
        warnings.warn(
            AgentsLeftOutWarning(
                f"left out the shipped agent(s) {', '.join(left_out)} of {_env_id(env_id)}: they need "
                f"{', '.join(packages)} (pip install 'stewart-gym[{','.join(extras)}]')"
            ),
            stacklevel=3,
        )
    return [name for name in names if missing[name] is None]


def fitting_agents(env_id: str, env_kwargs: dict[str, Any] | None = None) -> list[str]:
    """The shipped agents of ``env_id`` that drive the env these keywords build: each keyword an
    agent was evaluated with (its observation mode, its prior's action mode) is either unset in
    ``env_kwargs`` or equal there, and its observation mode is the one ``env_kwargs`` select
    (the env's default when unset), so a ``leg_lengths`` agent joins a ``leg_lengths`` table
    only."""
    env_id = _env_id(env_id)
    default_mode = env_card(env_id).common_defaults.get("observation")
    chosen = {"observation": default_mode, **(env_kwargs or {})}

    def fits(needed: dict[str, Any]) -> bool:
        agreed = all(chosen[key] == value for key, value in needed.items() if key in chosen)
        return agreed and needed.get("observation", default_mode) == chosen["observation"]

    return [name for name, folder in pretrained_agents(env_id).items() if fits(agent_env_kwargs(folder))]


def policy_names(
    env_id: str,
    text: str | None = None,
    env_kwargs: dict[str, Any] | None = None,
    agents_by_default: bool = False,
) -> list[str]:
    """The policies a comma-separated list names (``--policies``), each checked to be a baseline
    of ``env_id``, one of its shipped agents or ``sb3:PATH``; ``"all"``: every baseline and the
    shipped agents that fit ``env_kwargs`` (:func:`fitting_agents`) and can be loaded here
    (:func:`loadable_agents`: one warning names those left out); None: the env's baselines, and
    with ``agents_by_default`` also those agents, so that ``stewart-gym compare ENV`` sets the
    papers' controllers against the trained agents with whatever extras are installed. An agent
    named explicitly is not filtered: loading it raises the error naming its extra.

    Raises
    ------
    ConfigurationError
        Naming the first unknown policy and what ``env_id`` offers.
    """
    env_id = _env_id(env_id)
    available = baselines.baselines_for(env_id)
    agents = shipped_agents(env_id)
    if text == "all" or (not text and agents_by_default):
        return [*available, *loadable_agents(env_id, fitting_agents(env_id, env_kwargs))]
    if not text:
        return list(available)
    names = text.split(",")
    for name in names:
        if not name.startswith(SAVED_PREFIX) and name not in available and name not in agents:
            raise _unknown(name, env_id)
    return names


def policy_env_kwargs(name: str, env_id: str, env_kwargs: dict[str, Any] | None = None) -> dict[str, Any]:
    """The env keywords policy ``name`` needs on ``env_id`` (a baseline's action mode, the
    keywords an agent was evaluated with), overridden by ``env_kwargs``."""
    env_id = _env_id(env_id)
    path = _agent_path(name, env_id)
    needed = agent_env_kwargs(path) if path is not None else baselines.env_kwargs_for(name, env_id)
    return {**needed, **(env_kwargs or {})}


def make_policy_env(
    name: str, env_id: str, env_kwargs: dict[str, Any] | None = None, **extra: Any
) -> gym.Env:
    """``env_id`` built for policy ``name``: its :func:`policy_env_kwargs` and ``extra``
    (``scenario="noise"``), the keywords' names and types checked first."""
    env_id = _env_id(env_id)
    return make_env(env_id, policy_env_kwargs(name, env_id, env_kwargs), **extra)


def make_policy(name: str, env: gym.Env) -> Policy:
    """Policy ``name`` (a baseline, a shipped agent or ``sb3:PATH``) built for ``env``.

    Parameters
    ----------
    name : str
        See the module docstring; :func:`list_policies` gives an env's names.
    env : gymnasium.Env
        The env it will drive, built with the policy's keywords (:func:`make_policy_env`).

    Returns
    -------
    Policy
        An object with SB3's ``predict(obs, state, episode_start, deterministic)`` and ``reset()``.

    Raises
    ------
    ConfigurationError
        If ``name`` is unknown, a baseline cannot drive ``env``, or a saved agent does not fit it
        (another env's agent, other observation or action spaces); see
        :func:`agents.loading.load_agent` for the keyword warning.

    Examples
    --------
    >>> env = make_policy_env("bc_ppo", "StewartPosture-v0")  # doctest: +SKIP
    >>> policy = make_policy("bc_ppo", env)  # doctest: +SKIP
    """
    spec = env.unwrapped.spec
    env_id = spec.id if spec is not None else ""
    path = _agent_path(name, env_id) if spec is not None else None
    if path is not None:
        return load_agent(path, env, name=name)
    if spec is not None and name not in baselines.all_baselines():
        raise _unknown(name, env_id)
    return baselines.make(name, env)


def make_policy_quietly(name: str, env: gym.Env) -> Policy:
    """:func:`make_policy` without the agent-keyword warning (a cell whose keywords were
    reported once, by :func:`check_policies`)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", AgentKeywordWarning)
        return make_policy(name, env)


def check_policies(
    env_id: str,
    names: Sequence[str],
    env_kwargs: dict[str, Any] | None = None,
    cell_kwargs: Sequence[dict[str, Any]] | None = None,
) -> None:
    """Build each policy once on a nominal ``env_id``: a bad agent path, an agent of another env
    or a baseline that cannot drive the env fails now, before any episode runs. An agent that
    will drive envs built with other keywords than its training's gets one
    :class:`~agents.compatibility.AgentKeywordWarning` here, listing every value of
    ``cell_kwargs`` (the keywords each cell adds to ``env_kwargs``: a sweep's values); the cells
    (:func:`evaluation_cell`) then build it without warning."""
    env_id = _env_id(env_id)
    for name in names:
        env = make_policy_env(name, env_id, env_kwargs, scenario="nominal")
        try:
            make_policy_quietly(name, env)
        finally:
            env.close()
        path = _agent_path(name, env_id)
        if path is not None and Path(path).is_dir() and (Path(path) / METADATA_FILE).is_file():
            cells = [
                policy_env_kwargs(name, env_id, {**(env_kwargs or {}), **c}) for c in cell_kwargs or [{}]
            ]
            warn_sweep_differences(name, read_metadata(Path(path)), env_id, cells)


def evaluation_cell(
    name: str,
    env_id: str,
    env_kwargs: dict[str, Any] | None,
    scenario: str,
    episodes: int,
    seed: int,
    protocol: str = "paper",
) -> EvaluationCell:
    """Policy ``name`` on ``env_id`` in ``scenario`` for ``episodes`` episodes seeded ``seed,
    seed + 1, ...``, as a picklable cell (:mod:`stewart_gym.cells`) a worker process can run;
    under the ``benchmark`` protocol each episode's task and scenario magnitudes are drawn
    (:mod:`stewart_gym.protocols`)."""
    env_id = _env_id(env_id)
    kwargs = policy_env_kwargs(name, env_id, env_kwargs)
    draw = (
        partial(draw_episode, env_id, kwargs, scenario) if check_protocol(protocol) == "benchmark" else None
    )
    return EvaluationCell(
        partial(make_env, env_id, kwargs, scenario=scenario),
        partial(make_policy_quietly, name),
        name,
        scenario,
        episodes,
        seed,
        draw,
    )
