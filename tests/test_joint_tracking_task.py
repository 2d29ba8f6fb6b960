"""JointTrackingTask: errors, reward terms, termination and observation blocks, by hand."""

from __future__ import annotations

import math

import numpy as np
import pytest

from stewart_gym.tasks.joint_layouts import POSITIONS_LAYOUT, STATE_LAYOUT
from stewart_gym.tasks.joint_references import QuinticMove, SetPoint
from stewart_gym.tasks.joint_tracking import JointErrors, JointState, JointTrackingTask
from stewart_gym.validation import ConfigurationError

LIMITS = np.array([[-2.0, 2.0]] * 6)


def _task() -> JointTrackingTask:
    """The task, its episode begun on a set point at home (q_d = 0)."""
    task = JointTrackingTask(np.zeros(6), LIMITS, max_joint_error=1.0, max_joint_velocity=10.0)
    task.begin_episode({"reference": SetPoint((0.0,) * 6)}, np.random.default_rng(0))
    return task


def _state(task: JointTrackingTask, q: object, qd: object = (0.0,) * 6) -> JointState:
    """The state of an arm at ``q``, ``qd`` read exactly, at t = 0."""
    q, qd = np.array(q, dtype=float), np.array(qd, dtype=float)
    return task.state_at(0.0, q, qd, q, qd)


def test_errors_are_true_minus_reference_with_their_norm() -> None:
    errors = _task().errors(np.array([0.3, 0.0, 0.0, 0.4, 0.0, 0.0]), np.zeros(6))
    assert np.array_equal(errors.error, [0.3, 0.0, 0.0, 0.4, 0.0, 0.0])
    assert errors.norm == pytest.approx(0.5, abs=1e-15)


def test_reward_terms_by_hand() -> None:
    u = np.array([1.0, -1.0, 0.5, 0.0, 0.0, 0.0])  # mean(u²) = 2.25 / 6 = 0.375
    task = _task()
    terms = task.reward_terms(_state(task, [0.3, 0.0, 0.0, 0.4, 0.0, 0.0]), u, None)  # |e| = 0.5 rad
    assert list(terms) == ["reward_alive", "reward_tracking", "reward_effort"]
    assert terms["reward_alive"] == 1.0
    # 0.5 e^-1 + 0.5 e^-25 (wide 0.5 rad, narrow 0.02 rad)
    assert terms["reward_tracking"] == pytest.approx(0.18393972058572117 + 6.94397e-12, abs=1e-15)
    assert terms["reward_effort"] == pytest.approx(-0.01875, abs=1e-15)
    assert task.reward_terms(_state(task, np.zeros(6)), np.zeros(6), None)["reward_tracking"] == 1.0
    infinite = _state(task, [math.inf, 0.0, 0.0, 0.0, 0.0, 0.0])
    assert task.reward_terms(infinite, np.zeros(6), "divergence")["reward_tracking"] == 0.0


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
    failure = task.failure(_state(task, q, qd), np.zeros(42))
    assert failure == ("divergence" if diverged else None)


def test_a_non_finite_observation_diverges() -> None:
    task = _task()
    obs = np.zeros(30)
    obs[3] = math.inf
    assert task.failure(_state(task, np.zeros(6)), obs) == "divergence"
    assert task.failure_bounds == {"joint_error": 1.0}


def test_observation_blocks_are_reference_minus_measured() -> None:
    sample = (np.full(6, 0.5), np.full(6, 0.2), np.full(6, -1.0))
    q, qd = np.full(6, 0.1), np.full(6, 0.3)
    true = JointErrors(np.zeros(6), 0.0)
    state = JointState(sample, true, q + 1.0, qd + 1.0, {"positions": q, "velocities": qd})
    obs = np.full(42, np.nan)
    _task().write_observation(obs, STATE_LAYOUT, state)
    assert np.allclose(obs[STATE_LAYOUT["position_error"]], 0.4, rtol=0, atol=1e-15)
    assert np.allclose(obs[STATE_LAYOUT["velocity_error"]], -0.1, rtol=0, atol=1e-15)
    assert np.array_equal(obs[STATE_LAYOUT["reference_accelerations"]], np.full(6, -1.0))
    assert np.array_equal(obs[:6], q) and np.array_equal(obs[6:12], qd)  # measured, not true
    small = np.full(30, np.nan)
    _task().write_observation(small, POSITIONS_LAYOUT, state)  # no rate blocks
    assert not np.isnan(small).any() and np.array_equal(small[:6], q)


def test_reference_choice_and_start() -> None:
    task = JointTrackingTask(np.zeros(6), LIMITS, max_joint_error=1.0, max_joint_velocity=10.0)
    rng = np.random.default_rng(0)
    task.begin_episode({}, rng)
    assert isinstance(task.reference, SetPoint)  # the default reference, "regulation"
    q, qd = task.initial_state({})
    assert np.array_equal(q, np.zeros(6)) and np.array_equal(qd, np.zeros(6))
    move = QuinticMove((0.1,) * 6, (0.2,) * 6, t0=0.0, duration=1.0)
    task.begin_episode({"reference": move}, rng)
    assert task.reference is move
    q, _ = task.initial_state({"initial_velocity": [0.5] * 6})
    assert np.array_equal(q, np.full(6, 0.1))
    with pytest.raises(ConfigurationError, match="reference must be one of"):
        task.choose_reference("circle", rng)
    with pytest.raises(ConfigurationError, match="initial_position must be 6 finite values"):
        task.initial_state({"initial_position": [0.0] * 5})
