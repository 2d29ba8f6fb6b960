"""The motion-cueing metrics against signals built by hand: RMS and peak errors, Pearson
correlation, the lag of a delayed copy, false-cue onsets, and the failure padding of an episode
that ends at a stroke limit."""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np
import pytest

import baselines
from stewart_gym.cueing_metrics import FAILURE_ANGULAR_VELOCITY_ERROR, cueing_metrics, failure_padding
from stewart_gym.evaluation import run_episode, tracking_metrics
from stewart_gym.models.vestibular import thresholds

DT = 0.01
CUEING = "stewart_gym/StewartMotionCueing-v0"


def _rows(vehicle: np.ndarray, simulator: np.ndarray, stroke: float = 0.3) -> np.ndarray:
    """``cueing_signals`` rows with these (steps, 6) perceived signals."""
    steps = len(vehicle)
    return np.column_stack((DT * np.arange(steps), vehicle, simulator, np.full(steps, stroke)))


def _surge(signal: np.ndarray) -> np.ndarray:
    out = np.zeros((len(signal), 6))
    out[:, 0] = signal
    return out


def test_rms_and_peak_errors_are_those_of_the_difference() -> None:
    t = DT * np.arange(2000)
    vehicle = 2.0 * np.sin(2.0 * math.pi * 0.5 * t)
    metrics = cueing_metrics(_rows(_surge(vehicle), _surge(0.5 * vehicle)))
    # the error is the sine at amplitude 1: RMS 1/√2 over whole periods, peak 1
    assert metrics["rms_error_surge_mps2"] == pytest.approx(1.0 / math.sqrt(2.0), rel=1e-3)
    assert metrics["rms_specific_force_error_mps2"] == pytest.approx(1.0 / math.sqrt(2.0), rel=1e-3)
    assert metrics["peak_error_surge_mps2"] == pytest.approx(1.0, abs=1e-3)
    assert metrics["correlation_surge"] == pytest.approx(1.0, abs=1e-9)
    assert metrics["lag_surge_s"] == 0.0
    assert metrics["max_stroke_use"] == pytest.approx(0.3)


def test_the_perceived_motion_error_counts_each_channel_in_its_thresholds() -> None:
    """An error of one threshold on every channel is sqrt(6) thresholds; one of two thresholds on
    surge alone is 2; the two senses add in quadrature."""
    limits = np.concatenate(thresholds())
    still = np.zeros((400, 6))
    assert cueing_metrics(_rows(np.tile(limits, (400, 1)), still))["rms_perceived_motion_error"] == (
        pytest.approx(math.sqrt(6.0))
    )
    assert cueing_metrics(_rows(_surge(np.full(400, 2 * limits[0])), still))[
        "rms_perceived_motion_error"
    ] == pytest.approx(2.0)
    pitch = np.zeros((400, 6))
    pitch[:, 4] = 3.0 * limits[4]
    pitch[:, 0] = 4.0 * limits[0]
    assert cueing_metrics(_rows(pitch, still))["rms_perceived_motion_error"] == pytest.approx(5.0)


def test_a_delayed_copy_has_its_delay_as_lag_and_a_still_channel_none() -> None:
    t = DT * np.arange(2000)
    delay = 0.25
    vehicle = np.sin(2.0 * math.pi * 0.3 * t)
    simulator = np.sin(2.0 * math.pi * 0.3 * (t - delay))
    metrics = cueing_metrics(_rows(_surge(vehicle), _surge(simulator)))
    assert metrics["lag_surge_s"] == pytest.approx(delay, abs=DT)
    # Pearson of a sine and its copy a phase φ behind: cos φ
    assert metrics["correlation_surge"] == pytest.approx(math.cos(2.0 * math.pi * 0.3 * delay), abs=5e-3)
    assert math.isnan(metrics["correlation_sway"]) and math.isnan(metrics["lag_sway_s"])


def test_false_cues_count_onsets_of_a_wrong_signed_or_unprompted_felt_cue() -> None:
    surge_threshold = thresholds()[0][0]
    vehicle = np.zeros(100)
    vehicle[10:40] = 1.0
    simulator = np.zeros(100)
    simulator[10:40] = 0.5  # right sign above threshold: a true cue
    simulator[50:60] = 2.0 * surge_threshold  # felt while the vehicle is still: one false cue
    simulator[70:80] = -2.0 * surge_threshold  # a second one
    simulator[85:90] = 0.5 * surge_threshold  # below threshold: not felt
    metrics = cueing_metrics(_rows(_surge(vehicle), _surge(simulator)))
    assert metrics["false_cues_surge"] == 2.0
    opposite = cueing_metrics(_rows(_surge(vehicle), _surge(-simulator)))
    # the inverted true cue is a third false cue; the two unprompted cues stay false
    assert opposite["false_cues_surge"] == 3.0
    assert opposite["correlation_surge"] < -0.5


def test_failure_padding_weighs_in_the_errors_and_not_in_the_felt_cue() -> None:
    t = DT * np.arange(500)
    vehicle = np.sin(2.0 * math.pi * 0.5 * t)
    lived = _rows(_surge(vehicle), _surge(0.8 * vehicle))
    bound, missing = 2.0, 1500
    padded = np.vstack((lived, failure_padding(lived, bound, missing)))
    alone, metrics = cueing_metrics(lived), cueing_metrics(padded)
    lived_ms = alone["rms_specific_force_error_mps2"] ** 2
    expected = math.sqrt((500 * lived_ms + missing * bound**2) / 2000)
    assert metrics["rms_specific_force_error_mps2"] == pytest.approx(expected, rel=1e-9)
    assert metrics["rms_angular_velocity_error_degps"] == pytest.approx(
        math.degrees(FAILURE_ANGULAR_VELOCITY_ERROR) * math.sqrt(missing / 2000), rel=1e-9
    )
    assert metrics["max_stroke_use"] == 1.0
    for name in ("correlation_surge", "lag_surge_s", "false_cues_surge"):
        assert metrics[name] == alone[name], name


def test_an_episode_that_ends_at_a_stroke_limit_scores_worse_than_the_still_platform() -> None:
    env = gym.make(CUEING)

    class Corner:
        """Commands the corner of the workspace box: legs leave their stroke."""

        def predict(self, obs, state=None, episode_start=None, deterministic=True):
            return -np.ones(6, dtype=np.float32), None

    failed = run_episode(env, Corner(), seed=0)
    still = run_episode(env, baselines.make("zero", env), seed=0)
    env.close()
    assert failed.termination == "stroke_limit" and still.termination is None
    assert failed.metrics["episode_length"] < 2000
    metric = "rms_specific_force_error_mps2"
    assert failed.metrics[metric] > still.metrics[metric]
    lived = failed.metrics["episode_length"]
    unpadded = tracking_metrics(failed.trajectory)[metric]
    bound = env.unwrapped.failure_bounds["cueing_signals"]
    padded = math.sqrt((lived * unpadded**2 + (2000 - lived) * bound**2) / 2000)
    assert failed.metrics[metric] == pytest.approx(padded, rel=1e-9)
