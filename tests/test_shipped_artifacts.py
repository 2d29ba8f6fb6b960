"""Shipped agents carry no path of the machine they were trained on."""

from __future__ import annotations

from pathlib import Path, PurePosixPath, PureWindowsPath
from typing import Any

import pytest

from agents.hyperparameters import HYPERPARAMS_DIR, PACKAGE_ROOT, recorded_path
from agents.loading import pretrained_agents, read_metadata
from stewart_gym.envs import ENV_IDS

SHIPPED = [(env_id, name) for env_id in ENV_IDS for name in pretrained_agents(env_id)]


def _strings(value: Any) -> list[str]:
    if isinstance(value, dict):
        return [s for v in value.values() for s in _strings(v)]
    if isinstance(value, list):
        return [s for v in value for s in _strings(v)]
    return [value] if isinstance(value, str) else []


@pytest.mark.parametrize(("env_id", "name"), SHIPPED)
def test_shipped_metadata_holds_no_absolute_path(env_id: str, name: str) -> None:
    meta = read_metadata(pretrained_agents(env_id)[name])
    absolute = [
        s
        for s in _strings(meta)
        if PurePosixPath(s).is_absolute() or PureWindowsPath(s).drive or "/tmp/" in s
    ]
    assert absolute == [], f"{name}: {absolute}"
    source = meta["hyperparameter_file"]
    assert (PACKAGE_ROOT / source).is_file(), source  # relative to the package, and there


def test_a_recorded_hyperparameter_file_is_relative_to_the_package_or_named(tmp_path: Path) -> None:
    assert recorded_path(HYPERPARAMS_DIR / "ppo.yml") == "agents/hyperparams/ppo.yml"
    assert recorded_path(tmp_path / "mine.yml") == "mine.yml"
    from agents.pretrain import SHIPPED as RECIPES

    assert len(SHIPPED) == len(RECIPES) >= 8
