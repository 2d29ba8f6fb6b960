"""The pose-tracking task shared by the Stewart posture and servo envs."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from stewart_gym.models.rotations import matrix_to_quaternion, rpy_to_matrix
from stewart_gym.tasks.pose_tracking import REGULATION, PoseTrackingTask
from stewart_gym.tasks.references import CircleReference, StepReference
from stewart_gym.validation import ConfigurationError

HOME = np.array([0.0, 0.0, 0.9])
TASK = PoseTrackingTask(
    home=HOME,
    reference_names=(REGULATION, "circle"),
    reference_sizes={"circle": {"radius": 0.02}},
    position_kernel=(0.05, 0.001),
    orientation_kernel=(math.radians(5.0), math.radians(0.1)),
    failure_bounds={"position_error": 0.3, "orientation_error": math.radians(30.0)},
)


def test_reference_choice_sizes_and_objects() -> None:
    rng = np.random.default_rng(0)
    circle = TASK.choose_reference("circle", rng)
    assert isinstance(circle, CircleReference) and circle.radius == 0.02
    regulation = TASK.choose_reference(REGULATION, rng)
    assert isinstance(regulation, StepReference)
    assert np.array_equal(regulation.evaluate(3.0).position, HOME)
    assert TASK.choose_reference(circle, rng) is circle
    with pytest.raises(ConfigurationError, match="reference must be one of regulation, circle"):
        TASK.choose_reference("sine", rng)


def test_errors_rewards_and_divergence() -> None:
    ref = StepReference(HOME).evaluate(0.0)
    rotation = rpy_to_matrix(0.0, 0.0, math.radians(2.0))
    errors = TASK.errors(HOME + np.array([0.003, 0.0, -0.004]), rotation, ref)
    assert errors.position_norm == pytest.approx(0.005, abs=1e-15)
    assert errors.orientation == pytest.approx([0.0, 0.0, math.radians(2.0)], abs=1e-15)
    task = dataclasses.replace(TASK)
    task.begin_episode({"reference": StepReference(HOME)}, np.random.default_rng(0))
    state = task.state_at(0.0, HOME + np.array([0.003, 0.0, -0.004]), rotation, {}, np.zeros(6), 0.0)
    terms = task.reward_terms(state, np.zeros(6), None)
    assert terms["reward_position"] == pytest.approx(0.5 * math.exp(-0.1) + 0.5 * math.exp(-5.0))
    assert terms["reward_orientation"] == pytest.approx(0.5 * math.exp(-0.4) + 0.5 * math.exp(-20.0))
    assert not TASK.diverged(0.3, math.radians(30.0)) and TASK.diverged(0.30001, 0.0)
    assert TASK.diverged(0.0, math.radians(30.01))


def test_reference_blocks_are_written_through_the_layout() -> None:
    ref = CircleReference(HOME, radius=0.05).evaluate(0.7)
    layout = {"reference_quaternion": slice(0, 4), "reference_velocity": slice(4, 7), "other": slice(7, 8)}
    obs = np.full(8, -1.0)
    TASK.write_reference(obs, layout, ref)
    assert np.array_equal(obs[0:4], matrix_to_quaternion(ref.rotation))
    assert np.array_equal(obs[4:7], ref.velocity) and obs[7] == -1.0
