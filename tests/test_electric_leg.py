"""The electric leg (DC motor on a ball screw) against closed forms: stall force, no-load speed,
electrical time constant, back-EMF damping of a shorted leg, the rotor's inertia reflected into
the leg, and the shorted platform sinking at the speed its legs' damping allows."""

from __future__ import annotations

import math

import control
import gymnasium as gym
import numpy as np
import pytest

from stewart_gym.actuators.electric import CURRENT_BLOCK, ElectricActuator
from stewart_gym.models.electric import ElectricLegSpec
from stewart_gym.validation import ConfigurationError

SPEC = ElectricLegSpec()
DT = 1e-4


def _standstill(actuator: ElectricActuator, seconds: float, dt: float = DT) -> np.ndarray:
    zeros = np.zeros(6)
    force = zeros
    for _ in range(round(seconds / dt)):
        force = actuator.step(dt, zeros, zeros)
    return force


def _free_mass(mass: float, command: float, seconds: float, dt: float = DT) -> np.ndarray:
    """Leg rates of six free masses (no gravity) driven by the actuator, semi-implicit Euler."""
    actuator = ElectricActuator(SPEC)
    actuator.reset()
    actuator.set_command(np.full(6, command))
    rates, positions, history = np.zeros(6), np.zeros(6), []
    for _ in range(round(seconds / dt)):
        force = actuator.step(dt, positions, rates)
        rates = rates + dt * force / mass
        positions = positions + dt * rates
        history.append(rates[0])
    return np.array(history)


def test_default_leg_figures_follow_from_its_constants() -> None:
    ratio = 2.0 * math.pi / 0.01
    assert SPEC.screw_ratio == pytest.approx(ratio)
    assert SPEC.stall_force == pytest.approx(0.9 * ratio * 0.1 * 48.0 / 0.75)  # 3619 N
    assert SPEC.no_load_rate == pytest.approx(48.0 / (0.1 * ratio))  # 0.764 m/s
    assert SPEC.electrical_time_constant == pytest.approx(2e-3)
    assert SPEC.reflected_mass == pytest.approx(3e-5 * ratio**2)  # 11.8 kg
    assert SPEC.short_circuit_damping == pytest.approx(0.9 * ratio**2 * 0.01 / 0.75)  # 4737 N s/m
    assert SPEC.stall_force == pytest.approx(3619.1, abs=0.1)


def test_stall_force_at_full_voltage() -> None:
    actuator = ElectricActuator(SPEC)
    actuator.reset()
    actuator.set_command(np.full(6, 1.0))
    force = _standstill(actuator, 20 * SPEC.electrical_time_constant)
    np.testing.assert_allclose(force, SPEC.stall_force, rtol=1e-6)
    np.testing.assert_allclose(actuator.published_state()[CURRENT_BLOCK], SPEC.stall_current, rtol=1e-6)


def test_current_rises_with_the_electrical_time_constant() -> None:
    actuator = ElectricActuator(SPEC)
    actuator.reset()
    actuator.set_command(np.full(6, 0.5))
    _standstill(actuator, SPEC.electrical_time_constant)
    expected = (1.0 - math.exp(-1.0)) * 0.5 * SPEC.stall_current  # 63.2 % after one τ
    np.testing.assert_allclose(actuator.currents, expected, rtol=1e-9)


def test_shorted_leg_damps_with_the_back_emf_coefficient() -> None:
    actuator = ElectricActuator(SPEC)
    actuator.reset()
    actuator.set_command(np.zeros(6))
    rates = np.linspace(-0.3, 0.3, 6)
    for _ in range(round(0.05 / DT)):
        force = actuator.step(DT, np.zeros(6), rates)
    np.testing.assert_allclose(force, -SPEC.short_circuit_damping * rates, rtol=1e-6, atol=1e-9)


def test_free_leg_reaches_the_no_load_speed() -> None:
    rates = _free_mass(30.0, 1.0, 0.5)
    assert rates[-1] == pytest.approx(SPEC.no_load_rate, rel=1e-4)


def test_the_rotor_inertia_is_reflected_into_the_leg() -> None:
    # a 50 kg load from rest at 30 % voltage: the step response of
    # v/V = η r k_t / ((L s + R)(M s) + η r² k_t k_e) with M = 50 kg + J r²
    mass, command, seconds = 50.0, 0.3, 0.08
    simulated = _free_mass(mass, command, seconds)
    times = DT * np.arange(1, simulated.size + 1)

    def response(total_mass: float) -> np.ndarray:
        gain = SPEC.force_per_amp
        plant = control.tf(
            [gain],
            [SPEC.inductance * total_mass, SPEC.resistance * total_mass, gain * SPEC.back_emf_per_rate],
        )
        return control.forced_response(plant, times, np.full(times.size, command * 48.0)).outputs

    with_rotor = response(mass + SPEC.reflected_mass)
    without_rotor = response(mass)
    scale = SPEC.no_load_rate * command
    assert np.max(np.abs(simulated - with_rotor)) < 0.01 * scale
    assert np.max(np.abs(simulated - without_rotor)) > 0.05 * scale


def test_bad_leg_constants_are_refused_by_name() -> None:
    with pytest.raises(ConfigurationError, match="resistance"):
        ElectricLegSpec(resistance=0.0)
    with pytest.raises(ConfigurationError, match="screw_efficiency"):
        ElectricLegSpec(screw_efficiency=1.5)
    with pytest.raises(ConfigurationError, match="rotor_inertia"):
        gym.make("stewart_gym/StewartElectric-v0", rotor_inertia=-1.0)
    with pytest.raises(ConfigurationError, match="current_noise"):
        gym.make("stewart_gym/StewartElectric-v0", current_noise=-0.1)
    # a rotor whose reflected mass passes the platform's smallest leg-space inertia (26 kg at
    # home) cannot be simulated one physics step behind: refused, not left to diverge
    with pytest.raises(ConfigurationError, match="rotor_inertia"):
        gym.make("stewart_gym/StewartElectric-v0", rotor_inertia=1e-4)


def test_shorted_platform_sinks_at_the_speed_its_legs_damping_allows() -> None:
    # zero voltage shorts every winding: in steady descent each leg's back-EMF damping carries
    # its static share of the weight, f = -c l̇, so l̇ = -f_g / c and the platform's twist is J⁻¹ l̇
    env = gym.make("stewart_gym/StewartElectric-v0")
    base = env.unwrapped
    env.reset(seed=0)
    model = base.model
    for _ in range(40):  # 0.4 s: the descent settles in a few mechanical time constants
        _, _, terminated, _, info = env.step(np.zeros(6, dtype=np.float32))
        assert not terminated
    state = base.sim.state
    forces = model.gravity_leg_forces(state.position, state.rotation)
    twist = np.linalg.solve(
        model.geometry.jacobian(state.position, state.rotation), -forces / model.leg.short_circuit_damping
    )
    assert state.velocity[2] == pytest.approx(twist[2], rel=0.05)
    assert twist[2] < -0.04  # about 6 cm/s down
    np.testing.assert_allclose(info[CURRENT_BLOCK], info["leg_forces"] / model.leg.force_per_amp, rtol=0.05)
