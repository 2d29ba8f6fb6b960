"""Every numeric keyword of every env refuses a negative value with a ConfigurationError naming
it, unless a negative value means something (a signed error); a new keyword cannot slip through."""

from __future__ import annotations

import warnings
from typing import Any

import gymnasium as gym
import pytest

import stewart_gym
from stewart_gym.envs.keywords import env_keywords, keyword_defaults
from stewart_gym.validation import ConfigurationError

#: keywords whose negative values are meaningful: ``mass_error`` is a signed fraction of the
#: payload's (the PUMA's link and payload) mass, negative for a lighter one
SIGNED = {"mass_error"}


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _negative(value: Any) -> Any:
    if isinstance(value, tuple):
        return tuple(_negative(v) for v in value)
    return -abs(value) if value else type(value)(-1)


def numeric_keywords(env_id: str) -> dict[str, Any]:
    """The keywords of ``env_id`` whose default is a number or a tuple of numbers, with it."""
    defaults = keyword_defaults(env_id)
    found = {}
    for name in env_keywords(env_id):
        default = defaults.get(name)
        if _is_number(default) or (
            isinstance(default, tuple) and default and all(_is_number(v) for v in default)
        ):
            found[name] = default
    return found


def _build_and_step(env_id: str, **kwargs: Any) -> None:
    env = gym.make(env_id, **kwargs)
    try:
        env.reset(seed=0)
        env.step(env.action_space.sample() * 0)
    finally:
        env.close()


@pytest.mark.parametrize("env_id", stewart_gym.ENV_IDS)
def test_every_numeric_keyword_refuses_a_negative_value_naming_it(env_id: str) -> None:
    keywords = numeric_keywords(env_id)
    assert len(keywords) >= 8, keywords  # the enumeration found the env's keywords
    accepted = []
    for name, default in keywords.items():
        if name in SIGNED:
            continue
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                _build_and_step(env_id, **{name: _negative(default)})
        except ConfigurationError as error:
            assert name in str(error), f"{name}: the error does not name it: {error}"
            continue
        accepted.append(name)
    assert accepted == [], f"{env_id} runs with negative {', '.join(accepted)}"


@pytest.mark.parametrize("env_id", stewart_gym.ENV_IDS)
def test_the_signed_keywords_run_negative(env_id: str) -> None:
    for name in SIGNED & set(numeric_keywords(env_id)):
        _build_and_step(env_id, **{name: -0.1})


@pytest.mark.parametrize(
    ("name", "value"),
    [
        ("preview_dt", -0.1),
        ("jerk_limit", -10.0),
        ("angular_acceleration_limit", -1.0),
        ("rates_return_bandwidth", -1.0),
    ],
)
def test_the_cueing_envs_rate_and_preview_keywords_are_checked(name: str, value: float) -> None:
    with pytest.raises(ConfigurationError, match=name):
        gym.make("stewart_gym/StewartMotionCueing-v0", action="rates", preview_steps=2, **{name: value})
