"""StewartPneumatic-v0: the pressure blocks in the layout, the trapped air that holds the
platform, the three phases as scenarios, the noisy transducers, and the state-block layer."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

import stewart_gym  # noqa: F401  (registers the envs)
from stewart_gym.actuators.blocks import StateBlock, with_state_blocks
from stewart_gym.actuators.pneumatic import PRESSURE_BLOCKS
from stewart_gym.models.pneumatic_platform import PneumaticPlatformModel
from stewart_gym.tasks.pose_layouts import POSE_BOUNDS, POSE_LAYOUT
from stewart_gym.validation import ConfigurationError

ENV_ID = "stewart_gym/StewartPneumatic-v0"


def test_pressure_blocks_sit_where_the_docstring_says_and_read_the_chambers() -> None:
    env = gym.make(ENV_ID)
    layout = env.unwrapped.observation_layout
    assert env.observation_space.shape == (54,)
    assert layout["leg_rates"] == slice(36, 42)
    assert layout["chamber_pressures_p"] == slice(42, 48) and layout["chamber_pressures_n"] == slice(48, 54)
    obs, info = env.reset(seed=0)
    obs, *_, info = env.step(np.zeros(6, dtype=np.float32))
    for name in PRESSURE_BLOCKS:
        np.testing.assert_allclose(obs[layout[name]], info[name], rtol=1e-6)
    # the chambers hold the static leg forces at home: A (p_p - p_n) equals them
    model: PneumaticPlatformModel = env.unwrapped.model
    statics = model.gravity_leg_forces(model.home_position, np.eye(3))
    area = model.leg.area
    np.testing.assert_allclose(
        area * (info["chamber_pressures_p"] - info["chamber_pressures_n"]), statics, rtol=0.02
    )
    assert env.observation_space.low[layout["chamber_pressures_p"]].min() == 0.0
    env.close()


def test_leg_lengths_mode_keeps_the_pressures() -> None:
    env = gym.make(ENV_ID, observation="leg_lengths")
    layout = env.unwrapped.observation_layout
    assert env.observation_space.shape == (42,)
    assert list(layout)[:2] == ["leg_lengths", "leg_rates"] and list(layout)[-2:] == list(PRESSURE_BLOCKS)
    env.close()


def test_shut_valves_hold_the_platform() -> None:
    """Valves at null trap the air that carries the payload: after 3 s the platform has moved
    by under 0.1 mm."""
    still = {"position_offset": (0.0, 0.0, 0.0), "rpy_offset": (0.0, 0.0, 0.0)}
    env = gym.make(ENV_ID, reference="step", reference_kwargs=still)
    _, info = env.reset(seed=0)
    start = info["position"].copy()
    for _ in range(300):
        _, _, terminated, _, info = env.step(np.zeros(6, dtype=np.float32))
        assert not terminated
    assert np.linalg.norm(info["position"] - start) < 1e-4
    env.close()


def test_disturbance_is_seed002s_impulse_at_both_times() -> None:
    """Phase II: a downward force of impulse / control_dt over exactly one control step at 0.2 s
    and at 0.5 s (the clock the env reads, k · control_dt), and nothing in between."""
    env = gym.make(ENV_ID, scenario="disturbance", impulse=20.0)
    schedule = env.unwrapped.scenario.disturbance.schedule
    forces = np.array([schedule.wrench(k * 0.01)[2] for k in range(1000)])
    assert list(np.flatnonzero(forces)) == [20, 50]
    assert forces.sum() * 0.01 == pytest.approx(-40.0)  # two impulses of 20 N s
    env.close()


def test_uncertainty_makes_payload_and_pistons_heavier() -> None:
    """Phase III: the simulated payload and the simulated piston rods are ``1 + mass_error`` times
    the nominal ones; the published model stays nominal."""
    env = gym.make(ENV_ID, scenario="uncertainty", mass_error=0.1)
    base = env.unwrapped
    sim = base.sim
    assert sim.model.legs.rod_mass == pytest.approx(1.1 * base.model.legs.rod_mass)
    payload = sim.client.getDynamicsInfo(sim._platform, -1)[0]
    assert payload == pytest.approx(1.1 * base.model.platform_mass)
    assert base.model.legs.rod_mass == 3.0 and base.model.platform_mass == 150.0
    env.close()


def test_noise_scenario_adds_transducer_noise_to_the_pressures() -> None:
    env = gym.make(ENV_ID, scenario="noise", pressure_noise=800.0)
    layout = env.unwrapped.observation_layout
    env.reset(seed=3)
    deviations = []
    for _ in range(200):
        obs, *_, info = env.step(np.zeros(6, dtype=np.float32))
        deviations.append(obs[layout["chamber_pressures_p"]] - info["chamber_pressures_p"])
    assert np.std(deviations) == pytest.approx(800.0, rel=0.1)
    env.close()


def test_bad_pneumatic_keywords_are_refused_by_name() -> None:
    for kwargs, name in (
        ({"supply_pressure": 0.5e5}, "supply_pressure"),
        ({"rod_diameter": 0.1}, "rod_diameter"),
        ({"rest_pressure": 9e5}, "rest_pressure"),
        ({"impulse": -1.0}, "impulse"),
        ({"pressure_noise": -1.0}, "pressure_noise"),
        ({"impulse_times": (0.2, -0.5)}, "impulse_times"),
    ):
        with pytest.raises(ConfigurationError, match=name):
            gym.make(ENV_ID, **kwargs)


def test_state_blocks_extend_a_layout_by_name_and_refuse_unknown_ones() -> None:
    blocks = (
        StateBlock("load_pressures", 6, "Pa", 2e7, False, 1e6, 0.0, "load pressure"),
        StateBlock("spool_positions", 6, "-", 1.0, False, 1.0, 0.0, "spools"),
    )
    layout, bounds, positive = with_state_blocks(
        POSE_LAYOUT, POSE_BOUNDS, ("leg_lengths",), blocks, ["spool_positions"]
    )
    assert layout["spool_positions"] == slice(36, 42) and "load_pressures" not in layout
    assert bounds["spool_positions"] == 1.0 and positive == ("leg_lengths",)
    with pytest.raises(ConfigurationError, match="valve_current"):
        with_state_blocks(POSE_LAYOUT, POSE_BOUNDS, (), blocks, ["valve_current"])
