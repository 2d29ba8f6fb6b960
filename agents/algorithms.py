"""The learning algorithms ``stewart-gym train --algo`` offers and the loader reads: stable-baselines3's
SAC, TD3 and PPO, and sb3-contrib's TQC, CrossQ and RecurrentPPO (both packages in the ``rl`` extra).

Each is named once here with its package, its default policy (RecurrentPPO's ``MlpLstmPolicy``
keeps an LSTM state between steps) and whether it learns off-policy (a replay buffer, which a
checkpoint saves). Names are matched in any case and returned in SB3's spelling.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from stewart_gym.validation import ConfigurationError


@dataclass(frozen=True)
class Algorithm:
    """One trainable algorithm: its SB3 class name, the package holding it, its default policy,
    whether it learns off-policy and whether its policy is recurrent."""

    name: str
    package: str
    policy: str = "MlpPolicy"
    off_policy: bool = True
    recurrent: bool = False


ALGORITHMS: dict[str, Algorithm] = {
    a.name: a
    for a in (
        Algorithm("SAC", "stable_baselines3"),
        Algorithm("TD3", "stable_baselines3"),
        Algorithm("PPO", "stable_baselines3", off_policy=False),
        Algorithm("TQC", "sb3_contrib"),
        Algorithm("CrossQ", "sb3_contrib"),
        Algorithm("RecurrentPPO", "sb3_contrib", "MlpLstmPolicy", off_policy=False, recurrent=True),
    )
}
#: algorithms a bare ``.zip`` is tried with, in order, when no metadata names its algorithm
LOADABLE = ("PPO", "SAC", "TD3", "A2C", "DDPG", "TQC", "CrossQ", "RecurrentPPO")


def check_algorithm(name: str, option: str = "algorithm") -> str:
    """``name`` in SB3's spelling (``"tqc"`` -> ``"TQC"``); :class:`ConfigurationError` naming
    ``option`` unless it is one of :data:`ALGORITHMS`, or if its package is not installed."""
    spelled = {key.upper(): key for key in ALGORITHMS}.get(str(name).upper())
    if spelled is None:
        raise ConfigurationError(f"{option} must be one of {', '.join(ALGORITHMS)}, got {name!r}")
    algorithm_class(spelled, option)
    return spelled


def algorithm_info(name: str) -> Algorithm:
    """The :class:`Algorithm` of a name in SB3's spelling (see :func:`check_algorithm`)."""
    return ALGORITHMS[name]


#: the extra of this package's ``pyproject.toml`` that installs each learning package
EXTRAS = {"stable_baselines3": "rl", "sb3_contrib": "rl"}


def extra_of(package: str) -> str:
    """The ``stewart-gym`` extra that installs ``package`` (``"rl"`` for sb3-contrib)."""
    return EXTRAS[package]


def _package(package: str, option: str, name: str) -> Any:
    import importlib

    try:
        return importlib.import_module(package)
    except ImportError as error:
        raise ConfigurationError(
            f"{option} {name} needs the {package} package: pip install 'stewart-gym[{extra_of(package)}]'"
        ) from error


def algorithm_class(name: str, option: str = "algorithm") -> Any:
    """The SB3 class of ``name`` (one of :data:`LOADABLE`, in SB3's spelling); ConfigurationError
    naming ``option`` when its package is not installed."""
    package = ALGORITHMS[name].package if name in ALGORITHMS else "stable_baselines3"
    return getattr(_package(package, option, name), name)
