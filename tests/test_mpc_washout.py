"""The model-predictive washout's properties: its constraints hold on every maneuver (workspace,
tilt rate), a held acceleration is washed out to zero displacement and cued by tilt, and a step
costs a few milliseconds on one core (the figure itself belongs to the benchmark)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from baselines.mpc_washout import MPCWashout
from stewart_gym.tasks.cueing_frames import REST_SPECIFIC_FORCE, WORKSPACE_POSITION, WORKSPACE_RPY
from stewart_gym.tasks.maneuvers import MANEUVERS
from stewart_gym.validation import ConfigurationError

DT = 0.01


def _run(forces: np.ndarray, rates: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    washout = MPCWashout(DT)
    positions, angles = [], []
    for f, w in zip(forces, rates, strict=True):
        command = washout.step(f, w)
        positions.append(command.position)
        angles.append(command.rpy)
    return np.array(positions), np.array(angles)


@pytest.mark.parametrize("name", [n for n in MANEUVERS if n != "random_drive"])
def test_every_maneuver_stays_in_the_workspace_with_the_tilt_rate_limited(name: str) -> None:
    """The constraints are 90 % of the box and 3 °/s of tilt rate, imposed on the 0.1 s prediction
    grid: between its points the 10 ms command overshoots by under 1 % of the box (0.905 of it in
    the slalom's sway), so the command stays within 92 % of the box, and the tilt rate within 2 %
    of its limit, on every maneuver, its whole length."""
    maneuver = MANEUVERS[name]()
    times = np.arange(0.0, maneuver.duration, DT)
    motion = [maneuver.evaluate(float(t)) for t in times]
    positions, angles = _run(
        np.array([m.specific_force for m in motion]), np.array([m.angular_velocity for m in motion])
    )
    assert np.all(np.abs(positions) <= 0.92 * WORKSPACE_POSITION)
    assert np.all(np.abs(angles) <= 0.92 * WORKSPACE_RPY)
    tilt_rate = np.abs(np.diff(angles[:, :2], axis=0)) / DT
    assert tilt_rate.max() <= math.radians(3.0) * 1.02


def test_a_held_braking_is_cued_by_tilt_and_washed_out_to_neutral() -> None:
    """-3 m/s² for 4 s: the platform pitches nose-down (positive pitch, cueing_frames' signs) at the
    tilt-rate limit, never leaves the box, and is back within 2 mm and 0.1° of neutral 11 s after
    the braking ends."""
    steps = 1500
    forces = np.tile(REST_SPECIFIC_FORCE, (steps, 1))
    forces[100:500, 0] = -3.0
    positions, angles = _run(forces, np.zeros((steps, 3)))
    assert angles[499, 1] == pytest.approx(math.radians(3.0) * 4.0, rel=0.02)
    assert abs(positions[-1, 0]) < 2e-3 and abs(angles[-1, 1]) < math.radians(0.1)


def test_bad_horizon_is_refused() -> None:
    with pytest.raises(ConfigurationError, match="horizon"):
        MPCWashout(DT, horizon=0)


def test_the_tuned_mpc_feels_closer_than_the_default_on_a_tuning_maneuver() -> None:
    """``mpc_washout_tuned`` (benchmarks/tune_mpc_washout.py's best grid point) against the default
    MPC on the braking step, through the env: a lower combined perceived-motion error, inside
    the workspace, its tilt rate at its own limit."""
    import gymnasium as gym

    import baselines
    from baselines.mpc_washout import TUNED_SETTINGS, MPCSettings
    from stewart_gym.evaluation import run_episode

    assert TUNED_SETTINGS != MPCSettings()
    env = gym.make("stewart_gym/StewartMotionCueing-v0", maneuver="braking_step")
    try:
        default, tuned = (
            run_episode(env, baselines.make(name, env), seed=0).metrics
            for name in ("mpc_washout", "mpc_washout_tuned")
        )
    finally:
        env.close()
    assert tuned["failure_rate"] == 0.0 and tuned["max_stroke_use"] < 0.95
    assert tuned["rms_perceived_motion_error"] < 0.95 * default["rms_perceived_motion_error"]
