"""The ideal force leg: saturation and the first-order lag against their closed forms."""

from __future__ import annotations

import math

import numpy as np
import pytest

from stewart_gym.actuators.force import IdealForceActuator


def test_ideal_actuator_follows_the_command_at_once() -> None:
    actuator = IdealForceActuator(4000.0)
    actuator.reset()
    actuator.set_command(np.array([1.0, -1.0, 0.5, 0.0, 0.25, -0.25]))
    forces = actuator.step(1e-3, np.ones(6), np.zeros(6))
    np.testing.assert_allclose(forces, [4000.0, -4000.0, 2000.0, 0.0, 1000.0, -1000.0])
    assert actuator.holds_force


def test_first_order_lag_matches_the_exponential() -> None:
    tau, dt = 0.02, 1e-3
    actuator = IdealForceActuator(1000.0, time_constant=tau)
    actuator.reset()
    actuator.set_command(np.ones(6))
    history = [actuator.step(dt, np.ones(6), np.zeros(6))[0] for _ in range(100)]
    t = dt * np.arange(1, 101)
    np.testing.assert_allclose(history, 1000.0 * (1.0 - np.exp(-t / tau)), rtol=1e-12)
    assert history[19] == pytest.approx(1000.0 * (1.0 - math.exp(-1.0)), rel=1e-12)  # 63 % at t = tau
    assert not actuator.holds_force


def test_state_round_trip_and_validation() -> None:
    actuator = IdealForceActuator(1000.0, time_constant=0.01)
    actuator.reset()
    actuator.set_command(np.full(6, 0.3))
    actuator.step(1e-3, np.ones(6), np.zeros(6))
    state = actuator.get_state()
    after = actuator.step(1e-3, np.ones(6), np.zeros(6)).copy()
    actuator.set_state(state)
    np.testing.assert_array_equal(actuator.step(1e-3, np.ones(6), np.zeros(6)), after)
    with pytest.raises(ValueError, match="force_limit"):
        IdealForceActuator(0.0)
    with pytest.raises(ValueError, match="time_constant"):
        IdealForceActuator(10.0, time_constant=-1.0)


def test_env_lag_slows_the_force_response() -> None:
    import gymnasium as gym

    import stewart_gym  # noqa: F401

    forces = {}
    for tau in (0.0, 0.05):
        env = gym.make("stewart_gym/StewartPosture-v0", actuator_time_constant=tau)
        env.reset(seed=0)
        hold = env.unwrapped.hold_action()
        _, _, _, _, info = env.step(hold)
        forces[tau] = info["leg_forces"]
        env.close()
    full = hold.astype(float) * 4000.0
    np.testing.assert_allclose(forces[0.0], full, rtol=1e-6)
    # after one 10 ms control step a 50 ms lag from zero force reaches 1 - exp(-0.2) = 18 %
    np.testing.assert_allclose(forces[0.05], full * (1.0 - math.exp(-0.2)), rtol=1e-3)
