"""The electric platform's baselines: the drive cascade (fl_lqr through current PI loops) and the
leg PID on voltage, their design functions against python-control, and their tracking."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

import baselines
from baselines.electric_control import current_pi_gains, voltage_pid_gains
from stewart_gym.models.electric import ElectricLegSpec
from stewart_gym.validation import ConfigurationError

ENV_ID = "stewart_gym/StewartElectric-v0"


def _episode(policy_name: str, steps: int = 300, **kwargs) -> tuple[float, dict]:
    env = gym.make(ENV_ID, max_episode_steps=steps, **kwargs)
    policy = baselines.make(policy_name, env)
    obs, _ = env.reset(seed=0)
    policy.reset()
    errors, info = [], {}
    for _ in range(steps):
        obs, _, terminated, truncated, info = env.step(policy.predict(obs, deterministic=True)[0])
        assert not terminated, info["termination"]
        errors.append(np.linalg.norm(info["position_error"]))
    env.close()
    return float(np.sqrt(np.mean(np.square(errors)))), info


def test_current_loop_design_places_its_pole_at_the_sampled_crossover() -> None:
    leg = ElectricLegSpec()
    kp, ki, poles = current_pi_gains(leg.resistance, leg.inductance, 0.01, 50.0)
    assert kp == pytest.approx(leg.inductance * 50.0) and ki == pytest.approx(leg.resistance * 50.0)
    # by hand: the armature sampled with a zero-order hold is (1 - q)/R / (z - q), q = e^(-R dt/L),
    # the PI ((kp + ki dt) z - kp) / (z - 1); the loop's characteristic polynomial is
    # (z - 1)(z - q) + (1 - q)/R ((kp + ki dt) z - kp)
    q = np.exp(-leg.resistance * 0.01 / leg.inductance)
    g = (1.0 - q) / leg.resistance
    by_hand = np.roots([1.0, -(1.0 + q) + g * (kp + ki * 0.01), q - g * kp])
    np.testing.assert_allclose(np.sort(poles.real), np.sort(by_hand.real), atol=1e-9)
    assert np.max(np.abs(poles)) < 0.6  # nearly the integrator's 1 - ω dt = 0.5
    with pytest.raises(ConfigurationError, match="unstable"):
        current_pi_gains(leg.resistance, leg.inductance, 0.01, 300.0)


def test_voltage_pid_design_puts_a_triple_pole_at_the_bandwidth() -> None:
    leg = ElectricLegSpec()
    mass, damping, per_volt = 60.0, leg.short_circuit_damping, leg.force_per_amp / leg.resistance
    *_, poles = voltage_pid_gains(mass, damping, per_volt, 40.0)
    np.testing.assert_allclose(poles.real, -40.0, atol=0.5)
    with pytest.raises(ConfigurationError, match="bandwidth"):
        voltage_pid_gains(mass, damping, per_volt, 10.0)  # below c / 3m = 26 rad/s


@pytest.mark.parametrize("policy", ["fl_lqr", "joint_pid"])
def test_both_baselines_track_the_circle_to_a_tenth_of_a_millimetre(policy: str) -> None:
    rmse, _ = _episode(policy)
    assert rmse < 1e-4


def test_the_cascade_is_fl_lqr_through_its_current_loops() -> None:
    # the drive cascade holds each motor's current at the thrust fl_lqr asks for: the measured
    # force follows the current, and the tracking is that of fl_lqr on ideal force legs
    rmse, info = _episode("fl_lqr")
    leg = ElectricLegSpec()
    np.testing.assert_allclose(
        info["leg_forces"], leg.force_per_amp * info["motor_currents"], rtol=0.1, atol=20
    )
    posture = gym.make("stewart_gym/StewartPosture-v0", max_episode_steps=300)
    policy = baselines.make("fl_lqr", posture)
    obs, _ = posture.reset(seed=0)
    errors = []
    for _ in range(300):
        obs, *_, info = posture.step(policy.predict(obs, deterministic=True)[0])
        errors.append(np.linalg.norm(info["position_error"]))
    force_legs = float(np.sqrt(np.mean(np.square(errors))))
    assert rmse < 2.0 * force_legs + 2e-5


def test_the_payload_error_costs_the_cascade_its_steady_offset_and_not_the_leg_pid() -> None:
    # fl_lqr has no integral action on the pose: a 10 % heavier payload leaves it ~1.8 mm low,
    # where each leg PID's integrator takes the extra weight up
    cascade, _ = _episode("fl_lqr", scenario="uncertainty")
    leg_pid, _ = _episode("joint_pid", scenario="uncertainty")
    assert cascade > 1e-3
    assert leg_pid < 1e-4
