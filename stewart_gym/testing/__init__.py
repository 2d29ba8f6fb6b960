"""The env contract suite, runnable on any env id (the way Gymnasium's env checker is).

``python -m stewart_gym.testing ENV_ID [PYTEST ARGS ...]`` runs :mod:`stewart_gym.testing.contract`
on one registered env: a stewart_gym id (``StewartPosture-v0``), any id registered with
Gymnasium, or ``module:id`` (the module imported first, as ``gymnasium.make`` does), so that an
env of another package is held to the same contract as the shipped ones. It needs pytest
(``pip install 'stewart-gym[dev]'``).
"""

from __future__ import annotations

import importlib.util
import sys

from stewart_gym.envs import canonical_env_id
from stewart_gym.validation import ConfigurationError

__all__ = ["run_contract"]


def run_contract(env: str, pytest_args: list[str] | None = None) -> int:
    """Run the contract suite on ``env``; pytest's exit code (2 for an unknown env or no pytest)."""
    try:
        env_id = canonical_env_id(env)
    except ConfigurationError as error:
        print(f"stewart-gym testing: error: {error}", file=sys.stderr)
        return 2
    if importlib.util.find_spec("pytest") is None:
        print("stewart-gym testing: error: needs pytest: pip install 'stewart-gym[dev]'", file=sys.stderr)
        return 2
    import pytest

    module = env.partition(":")[0] if ":" in env else None
    args = ["-p", "stewart_gym.testing.plugin", "--pyargs", "stewart_gym.testing.contract"]
    args += ["--contract-env", env_id, "-p", "no:cacheprovider"]
    if module:
        args += ["--contract-import", module]
    return int(pytest.main([*args, *(pytest_args or [])]))
