"""The pytest plugin behind ``python -m stewart_gym.testing``: the ``env_id`` fixture over the
ids given with ``--contract-env``, and ``make_env``, a ``gymnasium.make`` that closes its envs."""

from __future__ import annotations

import importlib
from collections.abc import Callable, Iterator
from typing import Any

import gymnasium as gym
import pytest


def pytest_addoption(parser: pytest.Parser) -> None:
    group = parser.getgroup("stewart_gym contract")
    group.addoption("--contract-env", action="append", default=[], help="env id to check (repeatable)")
    group.addoption("--contract-import", action="append", default=[], help="module that registers it")


def pytest_configure(config: pytest.Config) -> None:
    import stewart_gym  # noqa: F401  (registers the package's envs)

    for module in config.getoption("--contract-import"):
        importlib.import_module(module)


def pytest_generate_tests(metafunc: pytest.Metafunc) -> None:
    if "env_id" in metafunc.fixturenames:
        ids = metafunc.config.getoption("--contract-env")
        if not ids:
            raise pytest.UsageError("--contract-env ENV_ID is required")
        metafunc.parametrize("env_id", ids)


@pytest.fixture
def make_env() -> Iterator[Callable[..., gym.Env]]:
    """``gym.make`` that closes every env it made when the test ends."""
    made: list[gym.Env] = []

    def _make(env_id: str, **kwargs: Any) -> gym.Env:
        env = gym.make(env_id, **kwargs)
        made.append(env)
        return env

    yield _make
    for env in made:
        env.close()
