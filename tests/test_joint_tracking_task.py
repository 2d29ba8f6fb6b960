"""JointTrackingTask: errors, reward terms, termination and observation blocks, by hand."""

from __future__ import annotations

import math

import numpy as np
import pytest

from stewart_gym.tasks.joint_layouts import POSITIONS_LAYOUT, STATE_LAYOUT
from stewart_gym.tasks.joint_references import QuinticMove, SetPoint
from stewart_gym.tasks.joint_tracking import JointTrackingTask
from stewart_gym.validation import ConfigurationError

LIMITS = np.array([[-2.0, 2.0]] * 6)


def _task() -> JointTrackingTask:
    return JointTrackingTask(np.zeros(6), LIMITS, max_joint_error=1.0, max_joint_velocity=10.0)


def test_errors_are_true_minus_reference_with_their_norm() -> None:
    errors = _task().errors(np.array([0.3, 0.0, 0.0, 0.4, 0.0, 0.0]), np.zeros(6))
    assert np.array_equal(errors.error, [0.3, 0.0, 0.0, 0.4, 0.0, 0.0])
    assert errors.norm == pytest.approx(0.5, abs=1e-15)


def test_reward_terms_by_hand() -> None:
    u = np.array([1.0, -1.0, 0.5, 0.0, 0.0, 0.0])  # mean(u²) = 2.25 / 6 = 0.375
    terms = _task().reward_terms(0.5, u)
    assert list(terms) == ["reward_alive", "reward_tracking", "reward_effort"]
    assert terms["reward_alive"] == 1.0
    # 0.5 e^-1 + 0.5 e^-25 (wide 0.5 rad, narrow 0.02 rad)
    assert terms["reward_tracking"] == pytest.approx(0.18393972058572117 + 6.94397e-12, abs=1e-15)
    assert terms["reward_effort"] == pytest.approx(-0.01875, abs=1e-15)
    assert _task().reward_terms(0.0, np.zeros(6))["reward_tracking"] == 1.0
    assert _task().reward_terms(math.inf, np.zeros(6))["reward_tracking"] == 0.0


@pytest.mark.parametrize(
    ("q", "qd", "diverged"),
    [
        ([0.9, 0, 0, 0, 0, 0], [9.0, 0, 0, 0, 0, 0], False),
        ([1.1, 0, 0, 0, 0, 0], [0.0] * 6, True),  # a joint 1.1 rad off, bound 1 rad
        ([0.0] * 6, [0, 0, 0, 0, 0, -10.5], True),  # a rate past 10 rad/s
        ([0.0] * 6, [0, math.nan, 0, 0, 0, 0], True),
    ],
)
def test_divergence_bounds(q: list[float], qd: list[float], diverged: bool) -> None:
    task = _task()
    errors = task.errors(np.array(q), np.zeros(6))
    assert task.diverged(errors, np.array(qd), np.zeros(42)) is diverged


def test_a_non_finite_observation_diverges() -> None:
    task = _task()
    obs = np.zeros(30)
    obs[3] = math.inf
    assert task.diverged(task.errors(np.zeros(6), np.zeros(6)), np.zeros(6), obs)
    assert task.failure_bounds == {"joint_error": 1.0}


def test_observation_blocks_are_reference_minus_measured() -> None:
    sample = (np.full(6, 0.5), np.full(6, 0.2), np.full(6, -1.0))
    q, qd = np.full(6, 0.1), np.full(6, 0.3)
    obs = np.full(42, np.nan)
    _task().write_observation(obs, STATE_LAYOUT, sample, q, qd)
    assert np.allclose(obs[STATE_LAYOUT["position_error"]], 0.4, rtol=0, atol=1e-15)
    assert np.allclose(obs[STATE_LAYOUT["velocity_error"]], -0.1, rtol=0, atol=1e-15)
    assert np.array_equal(obs[STATE_LAYOUT["reference_accelerations"]], np.full(6, -1.0))
    assert np.isnan(obs[:12]).all()  # the measurement blocks are the env's
    small = np.full(30, np.nan)
    _task().write_observation(small, POSITIONS_LAYOUT, sample, q, qd)  # no rate error block
    assert np.isnan(small[:6]).all() and not np.isnan(small[6:]).any()


def test_reference_choice_and_start() -> None:
    task = _task()
    rng = np.random.default_rng(0)
    set_point = task.reference("regulation", rng)
    assert isinstance(set_point, SetPoint)
    q, qd = task.initial_state(set_point, {})
    assert np.array_equal(q, np.zeros(6)) and np.array_equal(qd, np.zeros(6))
    move = QuinticMove((0.1,) * 6, (0.2,) * 6, t0=0.0, duration=1.0)
    assert task.reference(move, rng) is move
    q, _ = task.initial_state(move, {"initial_velocity": [0.5] * 6})
    assert np.array_equal(q, np.full(6, 0.1))
    with pytest.raises(ConfigurationError, match="reference must be one of"):
        task.reference("circle", rng)
    with pytest.raises(ConfigurationError, match="initial_position must be 6 finite values"):
        task.initial_state(move, {"initial_position": [0.0] * 5})
