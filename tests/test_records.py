"""The per-step frozen records made by :func:`stewart_gym.records.frozen_record`: every field
set, the same instance as the dataclass constructor makes, and still frozen."""

from __future__ import annotations

import dataclasses

import gymnasium as gym
import numpy as np
import pytest

import stewart_gym  # noqa: F401  (registers the envs)
from stewart_gym.records import frozen_record


@dataclasses.dataclass(frozen=True)
class _Pair:
    left: float
    right: tuple[int, ...] = ()


def test_a_frozen_record_equals_the_constructors_instance_and_stays_frozen() -> None:
    record = frozen_record(_Pair, left=1.5, right=(2,))
    assert record == _Pair(1.5, (2,))
    assert hash(record) == hash(_Pair(1.5, (2,)))
    with pytest.raises(dataclasses.FrozenInstanceError):
        record.left = 2.0  # type: ignore[misc]


def _fields_set_as_the_constructor_sets_them(record: object) -> None:
    names = [field.name for field in dataclasses.fields(record)]  # type: ignore[arg-type]
    assert list(vars(record)) == names, "every field, in the dataclass's order"
    remade = dataclasses.replace(record)  # type: ignore[type-var]  (through __init__)
    for name in names:
        assert getattr(remade, name) is getattr(record, name)
    with pytest.raises(dataclasses.FrozenInstanceError):
        setattr(record, names[0], None)


def test_the_simulators_published_state_is_a_whole_frozen_record() -> None:
    env = gym.make("stewart_gym/StewartMotionCueing-v0")
    env.reset(seed=0)
    env.step(env.action_space.sample())
    _fields_set_as_the_constructor_sets_them(env.unwrapped.sim.state)
    env.close()


@pytest.mark.parametrize("action", ["pose", "rates"])
def test_the_cueing_tasks_state_is_a_whole_frozen_record(action: str) -> None:
    env = gym.make("stewart_gym/StewartMotionCueing-v0", action=action, preview_steps=2)
    env.reset(seed=0)
    env.step(np.zeros(6, dtype=np.float32))
    _fields_set_as_the_constructor_sets_them(env.unwrapped._sense())
    env.close()
