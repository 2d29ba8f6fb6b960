"""An env's card: what the tools read of an env, declared once per env class.

``compare`` (its columns, its reference policy), ``sweep`` and the RL table (the main metric),
the robustness sweep (which keyword sets which parameter), the agents' compatibility checks
(the keywords an agent may be evaluated under) and the keyword machinery (the modes, the common
defaults) read one frozen :class:`EnvCard` through :func:`env_card`, never an attribute probed
on the class. An env class sets ``card = EnvCard(...)``; a subclass that changes a field writes
``card = replace(Base.card, field=...)``. An env that is not a stewart_gym env (any Gymnasium
id) reads as :data:`DEFAULT_CARD`.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

import gymnasium as gym

from stewart_gym.envs.perturbations import DEFAULT_ROBUSTNESS_KEYWORDS

__all__ = ["DEFAULT_CARD", "DEFAULT_TABLE_METRICS", "EnvCard", "env_card"]

#: the columns of a comparison table unless the card names its own
DEFAULT_TABLE_METRICS: tuple[str, ...] = (
    "rmse_position_mm",
    "max_position_error_mm",
    "rmse_orientation_deg",
    "max_orientation_error_deg",
    "rms_force_n",
    "peak_force_n",
    "rms_torque_nm",
    "peak_torque_nm",
    "failure_rate",
    "return",
)


def _frozen(mapping: Mapping[str, Any]) -> Mapping[str, Any]:
    return MappingProxyType(dict(mapping))


@dataclass(frozen=True)
class EnvCard:
    """The declared facts of one env class (see the module docstring)."""

    #: the failure-aware metric a sweep and the RL table report, and its label (None: none)
    main_metric: tuple[str, str] | None = None
    #: the columns of ``compare``'s table
    table_metrics: tuple[str, ...] = DEFAULT_TABLE_METRICS
    #: a policy the others are measured against in the table, and the metric (None: none)
    reference_policy: tuple[str, str] | None = None
    #: robustness parameter -> the env keyword that sets it (:mod:`stewart_gym.envs.perturbations`)
    robustness_keywords: Mapping[str, str] = field(default_factory=lambda: DEFAULT_ROBUSTNESS_KEYWORDS)
    #: the keywords that choose an observation or action mode, each with every value it takes
    #: (the default first); the constructor checks against these, and tests and tools enumerate
    #: an env's modes from them
    mode_keywords: Mapping[str, tuple[str, ...]] = field(default_factory=dict)
    #: this env's defaults of the keywords every env takes (``SimEnv.__init__``), ``observation``
    #: at least
    common_defaults: Mapping[str, Any] = field(default_factory=dict)
    #: task keywords whose values an agent is trained on all together (one drawn an episode),
    #: so that evaluating it under one of them is no change of conditions
    task_keywords_trained_whole: tuple[str, ...] = ()
    #: the env's own ``info`` keys beyond the shared vocabulary (:mod:`stewart_gym.info_keys`),
    #: key -> (unit, meaning); the shipped envs add none, an outside env may
    info_keys: Mapping[str, tuple[str, str]] = field(default_factory=dict)

    def __post_init__(self) -> None:
        for name in ("robustness_keywords", "mode_keywords", "common_defaults", "info_keys"):
            object.__setattr__(self, name, _frozen(getattr(self, name)))


DEFAULT_CARD = EnvCard()


def env_card(env: str | type | gym.Env) -> EnvCard:
    """The card of an env id, env class or env (:data:`DEFAULT_CARD` for one that declares none)."""
    if isinstance(env, str):
        from stewart_gym.envs import env_class

        env = env_class(env)
    elif isinstance(env, gym.Env):
        env = type(env.unwrapped)
    card = getattr(env, "card", DEFAULT_CARD)
    return card if isinstance(card, EnvCard) else DEFAULT_CARD
