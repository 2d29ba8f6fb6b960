"""Every env composes its task through the one Task interface: ``SimEnv`` takes the task's reset
options, reward terms and ``info`` keys, the env's ``info`` starts with them in order, and every
simulator takes the normalised action (the arm's and the isolator's convert it to N m and N)."""

from __future__ import annotations

from typing import Any

import numpy as np

from stewart_gym.models.nominal import NominalModel
from stewart_gym.sim.protocol import Simulator
from stewart_gym.tasks.task import Task


def test_the_env_is_composed_of_a_task_a_nominal_model_and_a_simulator(env_id: str, make_env: Any) -> None:
    env = make_env(env_id).unwrapped
    task = env.task
    assert isinstance(task, Task) and isinstance(env.model, NominalModel) and isinstance(env.sim, Simulator)
    assert env.reward_terms == task.reward_names and env.reset_option_names == task.reset_option_names
    prefix = ("time", *task.reward_names, "termination", *task.info_keys)
    assert tuple(env.info_keys[: len(prefix)]) == prefix
    assert set(env.failure_bounds) <= set(task.info_keys)
    _, info = env.reset(seed=0)
    assert tuple(info)[: len(prefix)] == prefix
    info = env.step(env.action_space.sample())[4]
    assert tuple(info)[: len(prefix)] == prefix


def test_the_arm_and_the_isolator_simulators_take_the_normalised_action(make_env: Any) -> None:
    u = np.array([0.5, -0.25, 0.1, 0.0, -1.0, 1.0])
    arm = make_env("stewart_gym/Puma560Tracking-v0").unwrapped
    arm.reset(seed=0)
    info = arm.step(u)[4]
    np.testing.assert_array_equal(arm.sim.state.joint_torques, u * arm.model.torque_limit)
    np.testing.assert_array_equal(info["joint_torques"], u * arm.model.torque_limit)
    isolator = make_env("stewart_gym/StewartVibration-v0").unwrapped
    _, info = isolator.reset(seed=0)
    np.testing.assert_array_equal(info["leg_forces"], np.zeros(6))
    info = isolator.step(u)[4]
    np.testing.assert_array_equal(info["leg_forces"], u * isolator.model.force_limit)
    np.testing.assert_array_equal(isolator.sim.state.actuator_forces, info["leg_forces"])
