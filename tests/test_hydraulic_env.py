"""StewartHydraulic-v0 against closed forms: the chambers that hold the platform at reset, the oil
spring's heave frequency, the valve-controlled leg's steady speed, and the observation layout."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

import stewart_gym  # noqa: F401  (registers the envs)
from baselines.hydraulic_control import valve_velocity_gain
from stewart_gym.actuators.hydraulic import PRESSURE_BLOCKS
from stewart_gym.models.hydraulic_platform import HydraulicPlatformModel
from stewart_gym.validation import ConfigurationError

ENV_ID = "stewart_gym/StewartHydraulic-v0"
STILL = {"position_offset": (0.0, 0.0, 0.0), "rpy_offset": (0.0, 0.0, 0.0)}


def test_pressure_blocks_sit_where_the_docstring_says_and_hold_the_platform() -> None:
    env = gym.make(ENV_ID)
    layout = env.unwrapped.observation_layout
    assert env.observation_space.shape == (54,)
    assert layout["leg_rates"] == slice(36, 42)
    assert layout["chamber_pressures_a"] == slice(42, 48) and layout["chamber_pressures_b"] == slice(48, 54)
    obs, _ = env.reset(seed=0)
    model: HydraulicPlatformModel = env.unwrapped.model
    statics = model.gravity_leg_forces(model.home_position, np.eye(3))
    force = model.leg.pressure_force(obs[layout["chamber_pressures_a"]], obs[layout["chamber_pressures_b"]])
    np.testing.assert_allclose(force, statics, rtol=1e-4)
    mean = 0.5 * (obs[layout["chamber_pressures_a"]] + obs[layout["chamber_pressures_b"]])
    np.testing.assert_allclose(mean, model.leg.mean_pressure, rtol=0.01)
    obs, *_, info = env.step(np.zeros(6, dtype=np.float32))
    for name in PRESSURE_BLOCKS:
        np.testing.assert_allclose(obs[layout[name]], info[name], rtol=1e-6)
    assert model.effort_unit == "mA" and np.all(model.effort_limits == 15.0)
    env.close()


def test_leg_lengths_mode_keeps_the_pressures() -> None:
    env = gym.make(ENV_ID, observation="leg_lengths")
    layout = env.unwrapped.observation_layout
    assert env.observation_space.shape == (42,)
    assert list(layout)[:2] == ["leg_lengths", "leg_rates"] and list(layout)[-2:] == list(PRESSURE_BLOCKS)
    env.close()


def test_shut_valves_hold_the_platform_but_for_the_leakage_creep() -> None:
    """The trapped oil carries the payload; what moves it is the cross-piston leakage
    ``q = C_ip (p_B - p_A)``. With the force held (the oil far stiffer than the load changes),
    continuity of both chambers gives the creep ``l̇ = q (A_A/V_A + A_B/V_B) / (A_A²/V_A +
    A_B²/V_B)``, 91 µm/s here; over 3 s the simulated legs creep at it within 3 %."""
    env = gym.make(ENV_ID, reference="step", reference_kwargs=STILL)
    layout, model = env.unwrapped.observation_layout, env.unwrapped.model
    leg = model.leg
    obs, _ = env.reset(seed=0)
    start = obs[layout["leg_lengths"]].astype(float)
    leak = leg.internal_leakage * (obs[layout["chamber_pressures_b"]] - obs[layout["chamber_pressures_a"]])
    for _ in range(300):
        obs, _, terminated, _, _ = env.step(np.zeros(6, dtype=np.float32))
        assert not terminated
    v_a, v_b = model.chamber_volumes(start)
    creep = leak * (leg.cap_area / v_a + leg.rod_area / v_b) / (leg.cap_area**2 / v_a + leg.rod_area**2 / v_b)
    assert float(creep.mean()) == pytest.approx(9.1e-5, rel=0.02)
    np.testing.assert_allclose((obs[layout["leg_lengths"]] - start) / 3.0, creep, rtol=0.03)
    env.close()


def test_heave_oscillation_matches_the_oil_springs_closed_form() -> None:
    """With the valves shut and the seals frictionless, a vertical kick rings at the heave mode
    of ``M ẍ = -Jᵀ K_h J x``, ``K_h = β (A_A²/V_A + A_B²/V_B)`` per leg (Merritt's oil springs,
    the rods' mass moving with the platform): 632.7 rad/s closed form; the simulation's period,
    sampled every millisecond, gives it within 3 %."""
    env = gym.make(
        ENV_ID,
        reference="step",
        reference_kwargs=STILL,
        control_dt=0.001,
        physics_dt=0.0002,
        coulomb_friction=0.0,
        viscous_friction=0.0,
        max_episode_steps=200,
    )
    model: HydraulicPlatformModel = env.unwrapped.model
    env.reset(seed=0, options={"initial_velocity": (0.0, 0.0, 0.002)})
    heights = []
    for _ in range(120):
        _, _, terminated, _, info = env.step(np.zeros(6, dtype=np.float32))
        assert not terminated
        heights.append(info["position"][2])
    signal = np.asarray(heights) - np.convolve(heights, np.ones(10) / 10.0, mode="same")
    signal = signal[10:-10]
    spectrum = np.abs(np.fft.rfft(signal * np.hanning(signal.size), 1 << 15))
    frequencies = 2.0 * np.pi * np.fft.rfftfreq(1 << 15, 0.001)
    band = (frequencies > 300.0) & (frequencies < 1500.0)
    measured = frequencies[band][np.argmax(spectrum[band])]
    p, R = model.home_position, np.eye(3)
    J = model.geometry.jacobian(p, R)
    v_a, v_b = model.chamber_volumes(model.geometry.leg_lengths(p, R))
    leg = model.leg
    stiffness = leg.bulk_modulus * (leg.cap_area**2 / v_a + leg.rod_area**2 / v_b)
    mass = np.zeros((6, 6))
    mass[:3, :3] = model.platform_mass * np.eye(3)
    mass[3:, 3:] = model.inertia_world(R)
    mass += model.legs.rod_mass * J.T @ J
    values, vectors = np.linalg.eig(np.linalg.solve(mass, J.T @ np.diag(stiffness) @ J))
    heave = float(np.sqrt(values[np.argmax(np.abs(vectors[2]))].real))
    assert heave == pytest.approx(632.7, abs=0.5)
    assert measured == pytest.approx(heave, rel=0.03)
    env.close()


@pytest.mark.parametrize("command", [0.05, 0.2, -0.05, -0.2])
def test_a_constant_opening_moves_the_legs_at_the_valves_steady_speed(command: float) -> None:
    """Six legs at one opening: after 0.2 s each extends (or retracts) at the single-rod
    cylinder's steady speed through its two open lands at the load pressure it carries
    (:func:`~baselines.hydraulic_control.valve_velocity_gain`), within 3 %."""
    env = gym.make(ENV_ID, reference="step", reference_kwargs=STILL)
    layout, model = env.unwrapped.observation_layout, env.unwrapped.model
    obs, _ = env.reset(seed=0)
    for _ in range(20):
        obs, _, terminated, _, info = env.step(np.full(6, command, dtype=np.float32))
        assert not terminated
    load = float(np.mean(info["chamber_pressures_a"] - model.leg.area_ratio * info["chamber_pressures_b"]))
    speed = valve_velocity_gain(model.leg, load, extending=command > 0) * abs(command)
    np.testing.assert_allclose(obs[layout["leg_rates"]], np.sign(command) * speed, rtol=0.03)
    env.close()


def test_bad_leg_data_is_refused_with_the_parameter_named() -> None:
    with pytest.raises(ConfigurationError, match="rod_diameter"):
        gym.make(ENV_ID, rod_diameter=0.07)
    with pytest.raises(ConfigurationError, match="pressure_noise"):
        gym.make(ENV_ID, pressure_noise=-1.0)
    with pytest.raises(ConfigurationError, match="bulk_modulus"):
        gym.make(ENV_ID, bulk_modulus=0.0)
