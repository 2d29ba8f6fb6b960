"""The fuzzy-compensated washout: its rule table's properties, and seed 001's claim that the fuzzy
compensator improves on the optimal washout, measured on the simulated platform."""

from __future__ import annotations

import itertools

import gymnasium as gym
import numpy as np
import pytest

import baselines
import stewart_gym  # noqa: F401  (registers the envs)
from baselines.fuzzy_washout import FuzzyWashout, fuzzy_output, memberships
from stewart_gym.evaluation import run_episode
from stewart_gym.validation import ConfigurationError


def test_the_rule_table_is_odd_zero_at_rest_and_saturates() -> None:
    values = np.linspace(-1.5, 1.5, 13)
    for e, r in itertools.product(values, values):
        assert memberships(e).sum() == pytest.approx(1.0)
        assert fuzzy_output(-e, -r) == pytest.approx(-fuzzy_output(e, r))
        assert -1.0 <= fuzzy_output(e, r) <= 1.0
    assert fuzzy_output(0.0, 0.0) == 0.0
    assert fuzzy_output(5.0, 5.0) == 1.0  # an onset the error and the input agree on: the full push
    assert fuzzy_output(1.0, -1.0) == 0.0  # a release: no push (it would be a false cue)
    with pytest.raises(ConfigurationError, match="correction"):
        FuzzyWashout(0.01, correction=0.0)


@pytest.mark.parametrize(
    ("maneuver", "optimal", "fuzzy"),
    [("acceleration_step", 0.296, 0.260), ("braking_trapezoid", 0.387, 0.324)],
)
def test_the_fuzzy_compensator_improves_on_the_optimal_washout(
    maneuver: str, optimal: float, fuzzy: float
) -> None:
    """RMS perceived specific-force error, m/s², measured (nominal, 20 s): 0.296 → 0.260 on the
    acceleration step, 0.387 → 0.324 on the braking trapezoid (the braking step 0.418 → 0.386, the
    double lane change 0.920 → 0.912), at about 10 % more angular-velocity error, both inside the
    workspace."""
    results = {}
    for name in ("optimal_washout", "fuzzy_washout"):
        env = gym.make("stewart_gym/StewartMotionCueing-v0", maneuver=maneuver)
        results[name] = run_episode(env, baselines.make(name, env), seed=0).metrics
        env.close()
    assert results["optimal_washout"]["rms_specific_force_error_mps2"] == pytest.approx(optimal, abs=0.005)
    assert results["fuzzy_washout"]["rms_specific_force_error_mps2"] == pytest.approx(fuzzy, abs=0.005)
    for metrics in results.values():
        assert metrics["failure_rate"] == 0.0 and metrics["max_stroke_use"] < 0.5
