"""Shared fixtures of the test suite."""

from __future__ import annotations

import pytest
from mytoy import ENV_ID as LAG_LEG_ENV_ID

import stewart_gym
from stewart_gym.testing.plugin import make_env  # noqa: F401  (the fixture, shared with the plugin)

#: Every registered env id; tests parametrized over it cover future envs automatically.
ENV_IDS: tuple[str, ...] = tuple(stewart_gym.ENV_IDS)

#: The envs the contract suite checks: the package's and the outside package's env (``mytoy``,
#: registered on import), built from the public parts.
CONTRACT_ENV_IDS: tuple[str, ...] = (*ENV_IDS, LAG_LEG_ENV_ID)


@pytest.fixture(params=CONTRACT_ENV_IDS)
def env_id(request: pytest.FixtureRequest) -> str:
    """Each registered env id in turn."""
    return request.param
