"""smc_observer: seed 001 §3's output-feedback sliding mode control on StewartPosture-v0, with
numbers measured on the thesis' cases (4 s episodes; ``benchmarks.thesis_observer_cases`` runs
the full 10 s table)."""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np
import pytest

import baselines
import stewart_gym  # noqa: F401  (registers the envs)
from agents.registry import policy_names
from baselines.smc_observer import ObserverSlidingMode
from benchmarks.thesis_observer_cases import estimation_errors, run_case
from stewart_gym.cli import main
from stewart_gym.validation import ConfigurationError

STEPS = 400
FORCE_LIMIT = 4000.0


@pytest.mark.parametrize(
    ("case", "max_rmse_mm", "max_rmse_deg", "max_obs_mm", "max_obs_deg"),
    [
        # measured: 0.048 mm, 0.00014°; observer 0.024 mm, 0.00008° at most
        ("3 circle", 0.08, 0.0005, 0.04, 0.0003),
        # measured: 0.0005 mm, 0.0121°; observer 0.0004 mm, 0.0070° at most
        ("2 rotation", 0.005, 0.02, 0.002, 0.012),
        # +10 % payload, measured: 0.96 mm (3.35 mm peak while the integral settles), 0.00015°;
        # observer 0.70 mm at most (the heavier payload's Δm g / K₂ in leg space)
        ("5 mass uncertainty", 1.5, 0.0005, 1.0, 0.0003),
    ],
)
def test_tracks_the_thesis_cases(case, max_rmse_mm, max_rmse_deg, max_obs_mm, max_obs_deg) -> None:
    result = run_case("smc_observer", case, steps=STEPS)
    metrics = result.metrics
    assert result.termination is None and metrics["episode_length"] == STEPS
    assert metrics["rmse_position_mm"] < max_rmse_mm
    assert metrics["rmse_orientation_deg"] < max_rmse_deg
    assert metrics["peak_force_n"] < 0.2 * FORCE_LIMIT
    errors = estimation_errors(result)
    assert errors is not None
    assert errors[0].max() * 1e3 < max_obs_mm
    assert math.degrees(errors[1].max()) < max_obs_deg


def test_sliding_mode_beats_fl_lqr_under_mass_uncertainty() -> None:
    """The integral sliding surface removes the sag fl_lqr keeps (measured 0.96 vs 2.41 mm)."""
    smc = run_case("smc_observer", "5 mass uncertainty", steps=STEPS).metrics["rmse_position_mm"]
    lqr = run_case("fl_lqr", "5 mass uncertainty", steps=STEPS).metrics["rmse_position_mm"]
    assert smc < 0.6 * lqr


def test_supports_force_platforms_in_both_observation_modes() -> None:
    for observation, uses_observer in (("leg_lengths", True), ("pose", False)):
        env = gym.make("stewart_gym/StewartPosture-v0", observation=observation)
        policy = baselines.make("smc_observer", env)
        assert isinstance(policy, ObserverSlidingMode) and policy.uses_observer is uses_observer
        env.close()
    env = gym.make("stewart_gym/StewartServo-v0")
    assert ObserverSlidingMode.supports(env) is not None
    with pytest.raises(ConfigurationError):
        baselines.make("smc_observer", env)
    env.close()


def test_registry_runs_it_in_leg_lengths_mode() -> None:
    assert "smc_observer" in baselines.baselines_for("StewartPosture-v0")
    assert baselines.env_kwargs_for("smc_observer", "StewartPosture-v0") == {"observation": "leg_lengths"}
    assert "smc_observer" in policy_names("StewartPosture-v0")


def test_compare_lists_smc_observer(capsys) -> None:
    argv = ["compare", "StewartPosture-v0", "--env-kwarg", "observation=leg_lengths"]
    argv += ["--policies", "smc_observer", "--scenarios", "nominal", "--episodes", "1"]
    assert main(argv) == 0
    rows = [line.split() for line in capsys.readouterr().out.splitlines()]
    row = next(r for r in rows if r and r[0] == "smc_observer")
    assert row[1] == "nominal" and float(row[2]) < 0.08  # measured 0.0417 mm over 10 s


def test_pose_mode_runs_the_same_law_on_the_measured_state() -> None:
    env = gym.make("stewart_gym/StewartPosture-v0", reference="circle", max_episode_steps=STEPS)
    from stewart_gym.evaluation import run_episode

    result = run_episode(env, baselines.make("smc_observer", env), seed=0)
    env.close()
    assert result.termination is None
    assert result.metrics["rmse_position_mm"] < 0.08
    assert np.isfinite(result.metrics["return"])
