"""Each env declares its observation and action modes (``mode_keywords``), the default first;
every declared combination builds, and any other value is refused naming the keyword."""

from __future__ import annotations

import math

import gymnasium as gym
import pytest

import stewart_gym
from stewart_gym.envs.card import env_card
from stewart_gym.envs.keywords import keyword_defaults, mode_combinations
from stewart_gym.validation import ConfigurationError


@pytest.mark.parametrize("env_id", stewart_gym.ENV_IDS)
def test_every_declared_mode_builds_and_the_default_comes_first(env_id: str) -> None:
    modes = env_card(env_id).mode_keywords
    assert "observation" in modes
    defaults = keyword_defaults(env_id)
    assert {name: values[0] for name, values in modes.items()} == {name: defaults[name] for name in modes}
    combinations = mode_combinations(env_id)
    assert len(combinations) == math.prod(len(v) for v in modes.values())
    for combination in combinations:
        env = gym.make(env_id, **combination)
        try:
            obs, _ = env.reset(seed=0)
            assert env.observation_space.contains(obs), combination
            assert env.unwrapped.observation_mode == combination["observation"]
        finally:
            env.close()
    for name in modes:
        with pytest.raises(ConfigurationError, match=name):
            gym.make(env_id, **{name: "no_such_mode"})


def test_the_modes_enumerated_include_the_ones_once_missing_from_hand_written_lists() -> None:
    assert {"observation": "forces_deformations"} in mode_combinations("stewart_gym/StewartVibration-v0")
    cueing = mode_combinations("stewart_gym/StewartMotionCueing-v0")
    assert cueing == [
        {"observation": "cueing", "action": "pose"},
        {"observation": "cueing", "action": "rates"},
    ]
