"""Each env's documentation page agrees with what the env publishes."""

from __future__ import annotations

import re

import gymnasium as gym
import numpy as np
import pytest

import stewart_gym

#: the observation mode each docstring's table describes (default: the env's default mode)
TABLE_MODE = {"stewart_gym/StewartVibration-v0": {"observation": "forces_deformations"}}


def _table_rows(doc: str) -> list[list[str]]:
    section = doc.split("## Observation Space", 1)[1].split("## Rewards", 1)[0]
    rows = [
        line.strip().strip("|").split("|") for line in section.splitlines() if line.strip().startswith("|")
    ]
    return [[cell.strip() for cell in row] for row in rows[2:]]  # past the header and its rule


@pytest.mark.parametrize("env_id", stewart_gym.ENV_IDS)
def test_observation_table_matches_observation_layout(env_id: str) -> None:
    env = gym.make(env_id, **TABLE_MODE.get(env_id, {}))
    base = env.unwrapped
    documented = []
    for row in _table_rows(type(base).__doc__):
        for low, high in re.findall(r"(\d+)-(\d+)", row[0]):
            documented.append((int(low), int(high) + 1))
        if len(row) == 4:  # a bound column: "±5"
            low, high = re.match(r"(\d+)-(\d+)", row[0]).groups()
            bound = float(row[3].lstrip("±"))
            assert np.all(base.observation_space.high[int(low) : int(high) + 1] == np.float32(bound)), row
    published = sorted((part.start, part.stop) for part in base.observation_layout.values())
    assert sorted(documented) == published
    env.close()
