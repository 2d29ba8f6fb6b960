"""The hydraulic platform's baselines: the valve-cylinder inversion of backstepping against the
model's closed forms, and the comparison seed 001's chapter 4 makes (backstepping against the
conventional leg PID, regulation and sinusoid, every scenario), with numbers."""

from __future__ import annotations

import functools

import gymnasium as gym
import numpy as np
import pytest

import baselines
import stewart_gym  # noqa: F401  (registers the envs)
from baselines.backstepping import spool_for_force_rate
from baselines.hydraulic_control import leg_position_gain, valve_velocity_gain
from stewart_gym.models.hydraulic import chamber_pressure_rates, valve_flows
from stewart_gym.scenarios import SCENARIOS
from stewart_gym.validation import ConfigurationError

ENV_ID = "stewart_gym/StewartHydraulic-v0"
STEPS = 400  # 4 s: the disturbance scenario's step load (from 2 s) falls inside


@functools.cache  # deterministic: the PID's sinusoid serves two tests
def _rmse_mm(policy: str, reference: str, scenario: str, observation: str = "pose") -> float:
    env = gym.make(
        ENV_ID, reference=reference, scenario=scenario, observation=observation, max_episode_steps=STEPS
    )
    controller = baselines.make(policy, env)
    obs, _ = env.reset(seed=0)
    memory = controller.initial_memory()
    errors = []
    for _ in range(STEPS):
        obs, _, terminated, _, info = env.step(np.asarray(controller.act(obs, memory), dtype=np.float32))
        assert not terminated
        errors.append(np.linalg.norm(info["position_error"]))
    env.close()
    return float(np.sqrt(np.mean(np.square(errors))) * 1e3)


def test_spool_for_force_rate_inverts_the_valve_and_chamber_equations() -> None:
    """The spool the force loop asks for gives, through the model's own orifice and continuity
    equations (:mod:`stewart_gym.models.hydraulic`, leakage off), the force rate it was asked
    for, on both branches of the valve."""
    env = gym.make(ENV_ID, internal_leakage=0.0)
    model = env.unwrapped.model
    leg = model.leg
    rng = np.random.default_rng(0)
    lengths = rng.uniform(0.9, 1.2, 6)
    rates = rng.uniform(-0.1, 0.1, 6)
    p_a, p_b = rng.uniform(2e6, 12e6, 6), rng.uniform(2e6, 12e6, 6)
    wanted = rng.uniform(-2e6, 2e6, 6)
    spool = spool_for_force_rate(model, wanted, lengths, rates, p_a, p_b)
    assert np.any(spool > 0) and np.any(spool < 0)
    q_a, q_b = valve_flows(spool, p_a, p_b, leg.flow_coefficient, leg.supply_pressure, leg.tank_pressure)
    v_a, v_b = model.chamber_volumes(lengths)
    rate_a, rate_b = chamber_pressure_rates(leg, p_a, p_b, v_a, v_b, q_a, q_b, rates)
    np.testing.assert_allclose(leg.cap_area * rate_a - leg.rod_area * rate_b, wanted, rtol=1e-9)
    env.close()


def test_joint_pid_gain_closes_the_leg_loop_at_its_bandwidth() -> None:
    """``k_p K_v = ω_c``: the loop gain of the integrating leg at the hold load pressure."""
    env = gym.make(ENV_ID)
    model = env.unwrapped.model
    pid = baselines.make("joint_pid", env)
    load = float(model.gravity_leg_forces(model.home_position, np.eye(3)).mean()) / model.leg.cap_area
    assert pid.kp * valve_velocity_gain(model.leg, load) == pytest.approx(30.0, rel=1e-12)
    assert pid.kp == pytest.approx(leg_position_gain(model.leg, 30.0, load))
    assert pid.kp == pytest.approx(85.5, abs=0.1)
    with pytest.raises(ConfigurationError, match="bandwidth"):
        baselines.make("joint_pid", env, bandwidth=0.0)
    env.close()


# The figures below are seed 0's, measured when the tests were written; the environment is
# deterministic, so each bound sits a few per cent beyond the worst scenario's figure: room for
# floating-point drift between machines, not for a law that lost that much of its accuracy.


@pytest.mark.parametrize("scenario", SCENARIOS)
def test_backstepping_tracks_the_sinusoid_fifteen_times_closer_than_the_leg_pid(scenario: str) -> None:
    """Sinusoid, 4 s: backstepping 0.239-0.251 mm RMSE in every scenario (asserted within
    0.23-0.26 mm), the leg PID 3.898-3.900 mm (its leg loops lag the moving reference;
    backstepping feeds the reference twist's flow and the platform's dynamics forward): 15.5-16.3
    times closer, asserted as the ratio over 15 (3.5 % under the worst, ``noise``)."""
    pid = _rmse_mm("joint_pid", "sine", scenario)
    stepping = _rmse_mm("backstepping", "sine", scenario)
    assert pid == pytest.approx(3.90, abs=0.05)
    assert 0.23 < stepping < 0.26
    assert pid / stepping > 15.0


@pytest.mark.parametrize("scenario", SCENARIOS)
def test_regulation_both_hold_the_step_and_the_pid_integrator_wins_but_under_noise(scenario: str) -> None:
    """Regulation (the step reference), 4 s. Backstepping holds the platform within 0.045 mm RMS in
    every scenario (4.4-40 µm: without integral action it keeps an offset; the bound is 12 % over
    the worst, ``noise``). The leg PID's integrator leaves none: 1.4-2.0 µm without sensor noise
    (asserted under 2.5 µm), at least three times closer than backstepping (3.1-17 times,
    ``uncertainty`` the closest call: asserted as the ratio over 3). Under sensor noise the PID
    measures 0.079 mm (asserted to 3 %: a 5 % change of its gain moves it by 3.4 %) and
    backstepping's filtered force loop is the quieter, by 1.97 times (0.040 mm; asserted as the
    ratio over 1.9)."""
    pid = _rmse_mm("joint_pid", "step", scenario)
    stepping = _rmse_mm("backstepping", "step", scenario)
    assert stepping < 0.045
    if scenario == "noise":
        assert pid == pytest.approx(0.079, rel=0.03)
        assert pid / stepping > 1.9
    else:
        assert pid < 2.5e-3
        assert stepping / pid > 3.0


@pytest.mark.parametrize("scenario", SCENARIOS)
def test_backstepping_on_the_observer_tracks_from_leg_lengths_and_pressures(scenario: str) -> None:
    """Output feedback (``observation="leg_lengths"``): the §3.1 observer's pose and twist from the
    six leg lengths, the force loop on the pressures. The sinusoid within 1.1 mm RMS in every
    scenario (0.60-1.02 mm, ``uncertainty`` the worst; the full-state law 0.24-0.25), and still
    3.8-6.5 times closer than the leg PID (asserted as the ratio over 3.7, 3 % under the worst)."""
    observer = _rmse_mm("backstepping_observer", "sine", scenario, "leg_lengths")
    assert observer < 1.1
    assert _rmse_mm("joint_pid", "sine", scenario) / observer > 3.7


def test_backstepping_on_the_observer_reads_no_leg_rates() -> None:
    """Seed 001's LVDTs measure lengths only: the measured leg rates do not move the command."""
    env = gym.make(ENV_ID, observation="leg_lengths", reference="sine")
    layout = env.unwrapped.observation_layout
    controller = baselines.make("backstepping_observer", env)
    obs, _ = env.reset(seed=0)
    memories = (controller.initial_memory(), controller.initial_memory())
    for _ in range(30):
        altered = obs.copy()
        altered[layout["leg_rates"]] += 0.05
        first = controller.act(obs, memories[0])
        np.testing.assert_array_equal(controller.act(altered, memories[1]), first)
        obs, *_ = env.step(np.asarray(first, dtype=np.float32))
    env.close()


def test_backstepping_observer_needs_the_leg_lengths_mode() -> None:
    env = gym.make(ENV_ID)
    with pytest.raises(ConfigurationError, match="observation_mode"):
        baselines.make("backstepping_observer", env)
    env.close()
