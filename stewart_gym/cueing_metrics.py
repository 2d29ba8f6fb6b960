"""Motion-cueing metrics, measured as the field measures them (NOTES §3.5; Casas et al. 2015 on
correlation and delay; false cues and workspace use), from the ``cueing_signals`` an env reports
per step: ``[t, f̂_vehicle (3), ω̂_vehicle (3), f̂_simulator (3), ω̂_simulator (3), stroke use]``.

Per channel (surge, sway, heave: perceived specific force, m/s²; roll, pitch, yaw: perceived
angular velocity, reported in °/s):

- ``rms_error_<ch>``, ``peak_error_<ch>``: of the sensation error, perceived vehicle minus
  perceived simulator;
- ``correlation_<ch>``: the Pearson correlation of the two perceived signals (NaN where either
  is still: its standard deviation below 1 % of the channel's threshold, e.g. a channel the
  maneuver does not move);
- ``lag_<ch>_s``: the delay of the simulator's perceived signal at the maximum of the cross
  correlation, within ±1 s (positive: the simulator lags);
- ``false_cues_<ch>``: the number of onsets of a false cue, a perceived simulator signal above
  the channel's perception threshold (Table 2.1) with the sign opposite to the perceived
  vehicle's, or while the vehicle's is below threshold.

Overall: ``rms_perceived_motion_error``, what the occupant notices over both senses: the RMS over
time of the norm of the six channels' sensation errors, each divided by its perception threshold
(Table 2.1: 0.17 m/s² on surge and sway, 0.28 on heave, 3.0, 3.6 and 2.6 °/s on roll, pitch and
yaw), so that a specific-force error bought with a tilt rate above the canals' threshold counts
(the noticed-error idea of the env's reward; 1 is one threshold on one channel);
``rms_specific_force_error_mps2`` and ``rms_angular_velocity_error_degps`` (norms over the three
channels of each sense), and ``max_stroke_use`` (the largest leg excursion from mid-stroke over half
the stroke; 1 is a stroke end).

Failure-aware like every env's metrics (:mod:`stewart_gym.evaluation`): the steps an episode that
ended at a stroke limit did not live are rows of :func:`failure_padding`, a sensation error at the
env's bound (specific force, m/s²) and at :data:`FAILURE_ANGULAR_VELOCITY_ERROR` on every step,
at the stroke end. They weigh in the RMS and peak errors and the stroke use; correlation, lag and
false cues describe the cue the occupant felt, so they are taken over the lived steps only (the
padding's time is NaN).
"""

from __future__ import annotations

import math

import numpy as np

from stewart_gym.models.vestibular import thresholds

CHANNELS: tuple[str, ...] = ("surge", "sway", "heave", "roll", "pitch", "yaw")
#: the columns of ``stewart-gym compare`` on the cueing env: overall sensation errors, the
#: longitudinal mode's channels (surge and pitch: seed 001's chapter 5 comparison) with their
#: correlation, lag and false cues, the sway channel, and the workspace used (every metric is in
#: the JSON)
CUEING_TABLE_METRICS: tuple[str, ...] = (
    "rms_perceived_motion_error",
    "rms_specific_force_error_mps2",
    "rms_angular_velocity_error_degps",
    "rms_error_surge_mps2",
    "peak_error_surge_mps2",
    "correlation_surge",
    "lag_surge_s",
    "false_cues_surge",
    "rms_error_pitch_degps",
    "false_cues_pitch",
    "rms_error_sway_mps2",
    "correlation_sway",
    "max_stroke_use",
    "failure_rate",
    "return",
)
#: the lag search window, s
MAX_LAG = 1.0
#: a perceived signal whose standard deviation is below this fraction of its channel's threshold
#: counts as still: its correlation and lag are NaN (the still platform's numerical noise is not
#: a cue)
STILL_FRACTION = 0.01


#: the angular-velocity sensation error norm of a step a failed episode did not live, rad/s
#: (17 °/s: above the 12.9 °/s RMS that the still platform leaves on the slalom, the most of any
#: maneuver; the specific-force bound is the env's)
FAILURE_ANGULAR_VELOCITY_ERROR = 0.3


def failure_padding(values: np.ndarray, bound: float, missing: int) -> np.ndarray:
    """``missing`` ``cueing_signals`` rows for the steps a failed episode did not live: the
    simulator still, the vehicle perceived at the error norm ``bound`` (m/s², equal on the three
    axes) and :data:`FAILURE_ANGULAR_VELOCITY_ERROR`, the stroke use 1, the time NaN."""
    row = np.zeros(values.shape[1])
    row[0] = math.nan
    row[1:4] = bound / math.sqrt(3.0)
    row[4:7] = FAILURE_ANGULAR_VELOCITY_ERROR / math.sqrt(3.0)
    row[13] = 1.0
    return np.repeat(row[None, :], missing, axis=0)


def _thresholds() -> np.ndarray:
    """Perception thresholds of the six channels, SI (m/s² then rad/s)."""
    return np.concatenate(thresholds())


def _correlation(a: np.ndarray, b: np.ndarray, still: float) -> float:
    sa, sb = float(np.std(a)), float(np.std(b))
    if sa < still or sb < still:
        return math.nan
    return float(np.mean((a - a.mean()) * (b - b.mean())) / (sa * sb))


def _lag(vehicle: np.ndarray, simulator: np.ndarray, dt: float, still: float) -> float:
    if dt <= 0.0 or np.std(vehicle) < still or np.std(simulator) < still:
        return math.nan
    a, b = vehicle - vehicle.mean(), simulator - simulator.mean()
    reach = min(len(a) - 1, int(round(MAX_LAG / dt)))
    best, best_lag = -math.inf, 0
    for k in range(-reach, reach + 1):
        value = float(a[: len(a) - k] @ b[k:]) if k >= 0 else float(a[-k:] @ b[: len(b) + k])
        if value > best:
            best, best_lag = value, k
    return best_lag * dt


def _false_cue_onsets(vehicle: np.ndarray, simulator: np.ndarray, threshold: float) -> int:
    felt = np.abs(simulator) > threshold
    wrong = felt & ((np.abs(vehicle) < threshold) | (np.sign(simulator) != np.sign(vehicle)))
    return int(np.count_nonzero(wrong[1:] & ~wrong[:-1]) + int(wrong[0]))


def cueing_metrics(rows: np.ndarray) -> dict[str, float]:
    """The metrics of the module docstring from the stacked ``cueing_signals`` (steps, 14); rows
    with a NaN time are :func:`failure_padding`."""
    lived = np.isfinite(rows[:, 0])
    times = rows[lived, 0]
    dt = float(np.median(np.diff(times))) if len(times) > 1 else 0.0
    error = rows[:, 1:7] - rows[:, 7:13]
    vehicle, simulator = rows[lived, 1:7], rows[lived, 7:13]
    limits = _thresholds()
    metrics: dict[str, float] = {
        "rms_perceived_motion_error": float(np.sqrt(np.mean(np.sum((error / limits) ** 2, axis=1)))),
        "rms_specific_force_error_mps2": float(np.sqrt(np.mean(np.sum(error[:, :3] ** 2, axis=1)))),
        "rms_angular_velocity_error_degps": math.degrees(
            float(np.sqrt(np.mean(np.sum(error[:, 3:] ** 2, axis=1))))
        ),
        "max_stroke_use": float(np.max(rows[:, 13])),
    }
    for k, channel in enumerate(CHANNELS):
        scale, unit = (1.0, "mps2") if k < 3 else (180.0 / math.pi, "degps")
        e = error[:, k]
        metrics[f"rms_error_{channel}_{unit}"] = scale * float(np.sqrt(np.mean(e**2)))
        metrics[f"peak_error_{channel}_{unit}"] = scale * float(np.max(np.abs(e)))
        still = STILL_FRACTION * limits[k]
        metrics[f"correlation_{channel}"] = _correlation(vehicle[:, k], simulator[:, k], still)
        metrics[f"lag_{channel}_s"] = _lag(vehicle[:, k], simulator[:, k], dt, still)
        metrics[f"false_cues_{channel}"] = float(_false_cue_onsets(vehicle[:, k], simulator[:, k], limits[k]))
    return metrics
