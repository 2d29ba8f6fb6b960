"""IsolationTask: reward terms, termination bound, start limits and sensor blocks, by hand."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from stewart_gym.tasks.excitation import SineExcitation, make_excitation
from stewart_gym.tasks.isolation import ISOLATION_REWARD_TERMS, IsolationState, IsolationTask, sensor_layout
from stewart_gym.validation import ConfigurationError


def _sensors(**values: np.ndarray) -> SimpleNamespace:
    """A still isolator's sensor state, ``values`` replacing fields."""
    zero3, zero6 = np.zeros(3), np.zeros(6)
    fields = dict(
        leg_forces=zero6,
        leg_deformations=zero6,
        payload_acceleration=zero3,
        base_acceleration=zero3,
        payload_angular_acceleration=zero3,
        payload_angular_velocity=zero3,
        payload_offset=zero3,
        payload_rotation=np.eye(3),
        actuator_forces=zero6,
    )
    return SimpleNamespace(**{**fields, **values})


def _state(
    gap: float = 0.0, noise: dict[str, np.ndarray] | None = None, **values: np.ndarray
) -> IsolationState:
    return IsolationState(_sensors(**values), noise, gap)  # type: ignore[arg-type]


def _terms(
    task: IsolationTask, acceleration: np.ndarray, alpha: np.ndarray, u: np.ndarray
) -> tuple[float, ...]:
    state = _state(payload_acceleration=acceleration, payload_angular_acceleration=alpha)
    terms = task.reward_terms(state, u, None)
    assert list(terms) == list(ISOLATION_REWARD_TERMS) and terms["reward_alive"] == 1.0
    return terms["reward_linear"], terms["reward_angular"], terms["reward_effort"]


def test_reward_terms_match_hand_computed_kernels() -> None:
    task = IsolationTask()
    u = np.array([1.0, -1.0, 0.0, 0.0, 0.0, 0.5])
    linear, angular, effort = _terms(task, np.array([3.0, 4.0, 0.0]), np.array([0.0, 0.0, 2.0]), u)
    # |a| = 5 m/s²; |α| = 2 rad/s² at a 0.1 m lever = 0.2 m/s², half weight; mean(u²) = 2.25 / 6
    assert linear == pytest.approx(0.5 * math.exp(-5.0) + 0.5 * math.exp(-50.0), rel=1e-15)
    assert angular == pytest.approx(0.5 * (0.5 * math.exp(-0.2) + 0.5 * math.exp(-2.0)), rel=1e-15)
    assert effort == pytest.approx(-0.01 * 2.25 / 6.0, rel=1e-15)


def test_still_payload_scores_full_kernels_and_a_non_finite_one_scores_nothing() -> None:
    task = IsolationTask()
    zero = np.zeros(3)
    assert _terms(task, zero, zero, np.zeros(6)) == (1.0, 0.5, -0.0)
    linear, angular, _ = _terms(task, np.array([np.inf, 0.0, 0.0]), np.array([np.nan, 0.0, 0.0]), np.zeros(6))
    assert linear == 0.0 and angular == 0.0


def test_divergence_past_five_centimetres_or_non_finite() -> None:
    task = IsolationTask()
    finite = np.zeros(12)
    assert task.failure(_state(payload_offset=np.array([0.0, 0.0, 0.049])), finite) is None
    assert task.failure(_state(payload_offset=np.array([0.0, 0.0, -0.051])), finite) == "divergence"
    off = _state(payload_offset=np.array([0.03, 0.03, 0.03]))  # 52 mm off, no axis past 50 mm
    assert task.failure(off, finite) == "divergence"
    assert task.failure(_state(), np.array([0.0, np.nan])) == "divergence"
    assert task.failure(_state(gap=np.inf), finite) == "divergence"


def test_start_limits() -> None:
    task = IsolationTask()
    task.check_start({"initial_position": np.array([0.0, 0.0, 0.0049])}, {})
    with pytest.raises(ConfigurationError, match="initial_rpy must stay within 0.05"):
        task.check_start({"initial_rpy": np.array([0.0, 0.06, 0.0])}, {"initial_rpy": [0.0, 0.06, 0.0]})


def test_observation_writes_the_sensor_blocks_with_their_noise() -> None:
    layout = sensor_layout("forces")
    state = _state(
        noise={"payload_acceleration": np.array([1.0, 1.0, 1.0])},
        leg_forces=np.array([34.4, 34.4, 34.4, 34.4, 34.4, 9000.0]),
        payload_acceleration=np.array([0.1, -0.2, 0.3]),
        payload_angular_velocity=np.array([0.0, 0.0, np.nan]),
        leg_deformations=np.full(6, 0.01),  # not in the "forces" layout
    )
    obs = np.full(12, -7.0)
    IsolationTask().write_observation(obs, layout, state)
    expected = [34.4] * 5 + [9000.0] + [1.1, 0.8, 1.3] + [0.0, 0.0, np.nan]
    np.testing.assert_array_equal(obs, np.array(expected))
    assert IsolationTask().failure(state, obs) == "divergence"  # the NaN gyro reading


def test_excitation_choice() -> None:
    task = IsolationTask(excitation="sine", axis="z", level=0.7, sine_frequency=30.0)
    rng = np.random.default_rng(0)
    task.begin_episode({}, rng)
    sine = task.episode_excitation
    assert isinstance(sine, SineExcitation) and (sine.amplitude, sine.frequency, sine.axis) == (
        0.7,
        30.0,
        "z",
    )
    given = make_excitation("ramp", "x")
    assert task.base_excitation({"excitation": given}, rng) is given
    assert task.base_excitation({"excitation": "sweep", "axis": "y"}, rng).axis == "y"
    with pytest.raises(ConfigurationError, match="excitation"):
        task.base_excitation({"excitation": "bogus"}, rng)
    with pytest.raises(ConfigurationError, match="sine_frequency"):
        IsolationTask(sine_frequency=0.0)
