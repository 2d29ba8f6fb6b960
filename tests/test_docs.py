"""Each env's documentation page agrees with what the env publishes."""

from __future__ import annotations

import re

import gymnasium as gym
import numpy as np
import pytest

import stewart_gym
from stewart_gym.envs import env_class
from stewart_gym.envs.arguments import argument_mismatches, arguments_table
from stewart_gym.envs.keywords import env_keywords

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


@pytest.mark.parametrize("env_id", stewart_gym.ENV_IDS)
def test_arguments_table_matches_the_constructor_keywords(env_id: str) -> None:
    """Every keyword (the env's own, the shared ones with its ``common_defaults``, the robustness
    ones) has one row whose type and default are the constructor's."""
    assert argument_mismatches(env_id, env_class(env_id).__doc__ or "") == []


def _with_row(doc: str, name: str, row: str | None) -> str:
    """``doc`` with the Arguments row of ``name`` replaced by ``row`` (None: removed)."""
    lines = doc.splitlines()
    k = next(i for i, line in enumerate(lines) if line.strip().startswith(f"| ``{name}`` |"))
    lines[k : k + 1] = [] if row is None else [row]
    return "\n".join(lines)


@pytest.mark.parametrize(
    ("name", "row", "problem"),
    [
        ("platform_mass", "| ``platform_mass`` | float | 160.0 | kg |", "platform_mass: default 160.0"),
        ("platform_mass", "| ``platform_mass`` | int | 150.0 | kg |", "platform_mass: type 'int'"),
        ("observation", '| ``observation`` | str | "leg_lengths" | mode |', "observation: default"),
        ("control_delay", None, "control_delay: no row"),
        ("stroke", "| ``stroke`` | tuple[float, float] | (0.8,) | m |", "stroke: default (0.8,)"),
        ("gap_tolerance", "| ``gap_tolerance`` | float | 2 mm | m |", "not a Python literal"),
        ("gap_tolerance", "| ``gap_tolerance`` | float | 0.002 |  |", "gap_tolerance: no description"),
        ("gap_tolerance", "| ``gap_tol`` | float | 0.002 | m |", "gap_tol: documented but not a keyword"),
    ],
)
def test_arguments_check_finds_a_row_that_disagrees(name: str, row: str | None, problem: str) -> None:
    env_id = "stewart_gym/StewartPosture-v0"
    doc = _with_row(env_class(env_id).__doc__ or "", name, row)
    assert any(problem in line for line in argument_mismatches(env_id, doc)), argument_mismatches(env_id, doc)


def test_numbers_in_the_table_agree_to_one_part_in_a_thousand() -> None:
    env_id = "stewart_gym/StewartPosture-v0"
    doc = env_class(env_id).__doc__ or ""
    close = _with_row(doc, "platform_mass", "| ``platform_mass`` | float | 150.1 | kg |")
    far = _with_row(doc, "platform_mass", "| ``platform_mass`` | float | 150.2 | kg |")
    assert argument_mismatches(env_id, close) == []
    assert argument_mismatches(env_id, far) != []


@pytest.mark.parametrize("env_id", stewart_gym.ENV_IDS)
def test_the_table_skeleton_of_an_env_lacks_only_descriptions(env_id: str) -> None:
    """:func:`arguments_table` (the start of a new env's table) writes what the check reads."""
    doc = f"## Arguments\n{arguments_table(env_id)}\n\n## Version History\n"
    problems = argument_mismatches(env_id, doc)
    assert problems and all(line.endswith(": no description") for line in problems)
    assert len(problems) == len(env_keywords(env_id))
