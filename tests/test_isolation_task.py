"""IsolationTask: reward terms, termination bound, start limits and sensor blocks, by hand."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from stewart_gym.tasks.excitation import SineExcitation, make_excitation
from stewart_gym.tasks.isolation import SENSOR_BOUNDS, IsolationTask, sensor_layout
from stewart_gym.tasks.layout import observation_box
from stewart_gym.validation import ConfigurationError


def test_reward_terms_match_hand_computed_kernels() -> None:
    task = IsolationTask()
    u = np.array([1.0, -1.0, 0.0, 0.0, 0.0, 0.5])
    linear, angular, effort = task.reward_terms(np.array([3.0, 4.0, 0.0]), np.array([0.0, 0.0, 2.0]), u)
    # |a| = 5 m/s²; |α| = 2 rad/s² at a 0.1 m lever = 0.2 m/s², half weight; mean(u²) = 2.25 / 6
    assert linear == pytest.approx(0.5 * math.exp(-5.0) + 0.5 * math.exp(-50.0), rel=1e-15)
    assert angular == pytest.approx(0.5 * (0.5 * math.exp(-0.2) + 0.5 * math.exp(-2.0)), rel=1e-15)
    assert effort == pytest.approx(-0.01 * 2.25 / 6.0, rel=1e-15)


def test_still_payload_scores_full_kernels_and_a_non_finite_one_scores_nothing() -> None:
    task = IsolationTask()
    zero = np.zeros(3)
    assert task.reward_terms(zero, zero, np.zeros(6)) == (1.0, 0.5, -0.0)
    linear, angular, _ = task.reward_terms(
        np.array([np.inf, 0.0, 0.0]), np.array([np.nan, 0.0, 0.0]), np.zeros(6)
    )
    assert linear == 0.0 and angular == 0.0


def test_divergence_past_five_centimetres_or_non_finite() -> None:
    task = IsolationTask()
    assert not task.diverged(True, np.array([0.0, 0.0, 0.049]))
    assert task.diverged(True, np.array([0.0, 0.0, -0.051]))
    assert task.diverged(True, np.array([0.03, 0.03, 0.03]))  # 52 mm off, no axis past 50 mm
    assert task.diverged(False, np.zeros(3))


def test_start_limits() -> None:
    task = IsolationTask()
    task.check_start({"initial_position": np.array([0.0, 0.0, 0.0049])}, {})
    with pytest.raises(ConfigurationError, match="initial_rpy must stay within 0.05"):
        task.check_start({"initial_rpy": np.array([0.0, 0.06, 0.0])}, {"initial_rpy": [0.0, 0.06, 0.0]})


def test_observation_writes_blocks_adds_noise_and_clips() -> None:
    layout = sensor_layout("forces")
    box = observation_box(layout, SENSOR_BOUNDS)
    low, high = box.low.astype(np.float64), box.high.astype(np.float64)
    state = SimpleNamespace(
        leg_forces=np.array([34.4, 34.4, 34.4, 34.4, 34.4, 9000.0]),
        payload_acceleration=np.array([0.1, -0.2, 0.3]),
        payload_angular_velocity=np.array([0.0, 0.0, np.nan]),
        leg_deformations=np.zeros(6),
    )
    noise = {"payload_acceleration": np.array([1.0, 1.0, 1.0])}
    obs, finite = IsolationTask.observation(np.zeros(12), layout, state, noise, low, high)
    assert not finite and obs.dtype == np.float32
    expected = [34.4] * 5 + [5000.0] + [1.1, 0.8, 1.3] + [0.0, 0.0, 0.0]
    np.testing.assert_array_equal(obs, np.array(expected, dtype=np.float32))


def test_excitation_choice() -> None:
    task = IsolationTask(excitation="sine", axis="z", level=0.7, sine_frequency=30.0)
    rng = np.random.default_rng(0)
    sine = task.base_excitation({}, rng)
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
