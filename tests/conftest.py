"""Shared fixtures of the test suite."""

from __future__ import annotations

import gymnasium as gym
import pytest
from mytoy import ENV_ID as LAG_LEG_ENV_ID

import stewart_gym

#: Every registered env id; tests parametrized over it cover future envs automatically.
ENV_IDS: tuple[str, ...] = tuple(stewart_gym.ENV_IDS)

#: The envs the contract suite checks: the package's and the outside package's env (``mytoy``,
#: registered on import), built from the public parts.
CONTRACT_ENV_IDS: tuple[str, ...] = (*ENV_IDS, LAG_LEG_ENV_ID)


@pytest.fixture(params=CONTRACT_ENV_IDS)
def env_id(request: pytest.FixtureRequest) -> str:
    """Each registered env id in turn."""
    return request.param


@pytest.fixture
def make_env():
    """``gym.make`` that closes every env it made when the test ends."""
    made: list[gym.Env] = []

    def _make(env_id: str, **kwargs) -> gym.Env:
        env = gym.make(env_id, **kwargs)
        made.append(env)
        return env

    yield _make
    for env in made:
        env.close()
