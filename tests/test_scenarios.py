"""Scenario objects: selection by name, noise draw order, and the clock the schedules see."""

from __future__ import annotations

import numpy as np
import pytest

from stewart_gym.scenarios import (
    SCENARIOS,
    MassScale,
    SensorNoise,
    WrenchDisturbance,
    platform_disturbance,
    select_scenario,
)
from stewart_gym.validation import ConfigurationError


def test_select_scenario_keeps_only_the_named_part() -> None:
    parts = {
        "disturbance": WrenchDisturbance(platform_disturbance(100.0)),
        "truth": MassScale(1.1),
        "noise": SensorNoise((("x", 0.1, 3),)),
    }
    kept = {name: select_scenario(name, **parts) for name in SCENARIOS}
    assert kept["nominal"].disturbance is kept["nominal"].truth is kept["nominal"].noise is None
    assert kept["disturbance"].disturbance is parts["disturbance"] and kept["disturbance"].noise is None
    assert kept["uncertainty"].truth is parts["truth"] and kept["uncertainty"].disturbance is None
    assert kept["noise"].noise is parts["noise"] and kept["noise"].truth is None
    with pytest.raises(ConfigurationError, match="scenario"):
        select_scenario("windy")


def test_sensor_noise_draws_channels_in_order() -> None:
    noise = SensorNoise((("a", 0.5, 6), ("b", 2.0, 3)))
    drawn = noise.draw(np.random.default_rng(3))
    rng = np.random.default_rng(3)
    assert np.array_equal(drawn["a"], rng.normal(0.0, 0.5, 6))
    assert np.array_equal(drawn["b"], rng.normal(0.0, 2.0, 3))
    with pytest.raises(ConfigurationError, match="b noise"):
        SensorNoise((("b", -1.0, 3),))


def test_the_6_s_knock_fires_on_step_600() -> None:
    """The bug the step-count clock fixes: a running sum of 10 ms steps is 5.9999999999999 s after
    600 steps, which misses the knock due at 6 s; 600 * 0.01 is exactly 6."""
    schedule = platform_disturbance(1.0)
    drifted = 0.0
    for _ in range(600):
        drifted += 0.01
    assert drifted < 6.0 and schedule.wrench(drifted)[1] == 0.0
    assert schedule.wrench(600 * 0.01)[1] == 2.0  # the 2 W lateral knock
