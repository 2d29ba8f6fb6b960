"""The robustness keywords every env takes: control delay, actuator lag, mass, noise and
disturbance levels (stewart_gym.envs.perturbations, stewart_gym.envs.action_channel)."""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np
import pytest

import baselines
import stewart_gym
from stewart_gym.envs.action_channel import ActionChannel
from stewart_gym.envs.card import env_card
from stewart_gym.envs.perturbations import ROBUSTNESS_PARAMETERS
from stewart_gym.sweep import env_class, robustness_keyword
from stewart_gym.validation import ConfigurationError

#: a policy that keeps every env up for the few steps these tests run
POLICY = {
    "stewart_gym/StewartPosture-v0": "fl_lqr",
    "stewart_gym/StewartServo-v0": "fl_lqr",
    "stewart_gym/Puma560Tracking-v0": "computed_torque",
    "stewart_gym/StewartVibration-v0": "iff",
    "stewart_gym/StewartPneumatic-v0": "smc",
    "stewart_gym/StewartHydraulic-v0": "backstepping",
    "stewart_gym/StewartElectric-v0": "fl_lqr",
    "stewart_gym/StewartMotionCueing-v0": "classical_washout",
}
STEPS = 60


def _rollout(env_id: str, steps: int = STEPS, actions=None, **kwargs) -> tuple[np.ndarray, np.ndarray]:
    """Observations and applied efforts of a short seeded episode, under the env's baseline or
    a given action sequence."""
    env = gym.make(env_id, max_episode_steps=steps, **kwargs)
    policy = baselines.make(POLICY[env_id], env)
    obs, _ = env.reset(seed=3)
    observations, efforts = [obs], []
    for k in range(steps):
        action = actions[k] if actions is not None else policy.predict(obs)[0]
        obs, _, terminated, truncated, info = env.step(action)
        observations.append(obs)
        efforts.append(info.get("leg_forces", info.get("joint_torques")))
        if terminated or truncated:
            break
    env.close()
    return np.array(observations), np.array(efforts)


def test_delay_is_a_fifo_that_starts_at_the_hold_action() -> None:
    channel = ActionChannel(control_delay=2, actuator_lag=0.0, control_dt=0.01)
    hold = np.full(3, 0.5)
    channel.reset(hold)
    out = [channel(np.full(3, float(k))) for k in range(5)]
    np.testing.assert_array_equal(np.array(out)[:, 0], [0.5, 0.5, 0.0, 1.0, 2.0])


def test_lag_delivers_the_impulse_of_the_continuous_first_order_lag() -> None:
    tau, dt = 0.03, 0.01
    channel = ActionChannel(control_delay=0, actuator_lag=tau, control_dt=dt)
    channel.reset(np.zeros(1))
    commands = [1.0, 1.0, -0.5, 0.2, 0.2, 0.2]
    applied = [float(channel(np.array([c]))[0]) for c in commands]
    # the continuous lag, integrated finely with the command held over each step
    y, fine, impulses = 0.0, 10_000, []
    for c in commands:
        total = 0.0
        for _ in range(fine):
            y += (c - y) * (1.0 - math.exp(-dt / fine / tau))
            total += y * dt / fine
        impulses.append(total)
    np.testing.assert_allclose(np.array(applied) * dt, impulses, rtol=2e-4)
    assert applied[0] == pytest.approx(1.0 - tau / dt * (1.0 - math.exp(-dt / tau)))  # 0.1535


@pytest.mark.parametrize("env_id", stewart_gym.ENV_IDS)
def test_every_env_takes_every_parameter_as_a_documented_keyword(env_id: str) -> None:
    cls = env_class(env_id)
    for parameter in ROBUSTNESS_PARAMETERS:
        keyword = robustness_keyword(cls, parameter)
        assert f"``{keyword}``" in cls.__doc__.split("## Robustness keywords")[1], (env_id, keyword)
    assert env_card(cls).main_metric[0] in {
        "rmse_position_mm",
        "rmse_joint_mrad",
        "rms_payload_acceleration_mps2",
        "rms_perceived_motion_error",
    }


def test_the_rl_vs_paper_table_reads_every_env_s_main_metric_from_its_card() -> None:
    pytest.importorskip("stable_baselines3")
    from benchmarks.rl_vs_paper import MAIN_METRIC

    assert set(MAIN_METRIC) == set(stewart_gym.ENV_IDS)
    assert MAIN_METRIC["stewart_gym/StewartMotionCueing-v0"][0] == "rms_perceived_motion_error"
    assert MAIN_METRIC["stewart_gym/Puma560Tracking-v0"] == ("rmse_joint_mrad", "joint RMSE, mrad")


@pytest.mark.parametrize(
    ("keyword", "value"),
    [
        ("mass_scale", 0.0),
        ("mass_scale", -1.0),
        ("noise_scale", -0.1),
        ("disturbance_scale", math.nan),
        ("actuator_lag", -0.01),
        ("control_delay", -1),
        ("control_delay", 1.5),
        ("control_delay", True),
    ],
)
@pytest.mark.parametrize("env_id", stewart_gym.ENV_IDS)
def test_bad_values_raise_configuration_error_naming_the_keyword(env_id: str, keyword: str, value) -> None:
    keyword = robustness_keyword(env_class(env_id), keyword) if keyword == "actuator_lag" else keyword
    with pytest.raises(ConfigurationError, match=keyword):
        gym.make(env_id, **{keyword: value})


@pytest.mark.parametrize("env_id", stewart_gym.ENV_IDS)
def test_noise_and_disturbance_levels_reproduce_their_scenarios(env_id: str) -> None:
    steps = 40
    noisy, _ = _rollout(env_id, steps, scenario="noise")
    np.testing.assert_array_equal(_rollout(env_id, steps, noise_scale=1.0)[0], noisy)
    nominal, _ = _rollout(env_id, steps)
    np.testing.assert_array_equal(_rollout(env_id, steps, scenario="noise", noise_scale=0.0)[0], nominal)
    assert not np.array_equal(noisy, nominal)
    doubled, _ = _rollout(env_id, steps, noise_scale=2.0)
    assert not np.array_equal(doubled, noisy)


def test_disturbance_scale_reproduces_and_scales_the_disturbance_scenario() -> None:
    env_id = "stewart_gym/StewartVibration-v0"  # its pulses come at 0.1 s, within 150 steps
    steps = 150
    disturbed, _ = _rollout(env_id, steps, scenario="disturbance")
    np.testing.assert_array_equal(_rollout(env_id, steps, disturbance_scale=1.0)[0], disturbed)
    nominal, _ = _rollout(env_id, steps)
    np.testing.assert_array_equal(
        _rollout(env_id, steps, scenario="disturbance", disturbance_scale=0.0)[0], nominal
    )
    doubled, _ = _rollout(env_id, steps, disturbance_scale=2.0)
    # the response is nearly linear in the load: twice the pulses, about twice the deviation
    acceleration = slice(6, 9)
    ratio = (
        np.abs(doubled[:, acceleration] - nominal[:, acceleration]).max()
        / np.abs(disturbed[:, acceleration] - nominal[:, acceleration]).max()
    )
    assert ratio == pytest.approx(2.0, rel=0.05)


def test_mass_scale_is_the_uncertainty_scenario_s_truth() -> None:
    env_id = "stewart_gym/StewartPosture-v0"
    uncertain, _ = _rollout(env_id, scenario="uncertainty", mass_error=0.25)
    np.testing.assert_array_equal(_rollout(env_id, mass_error=0.25, mass_scale=1.25)[0], uncertain)
    # and multiplies it there: 1.25 * 1.2 = 1.5
    both, _ = _rollout(env_id, scenario="uncertainty", mass_error=0.2, mass_scale=1.25)
    np.testing.assert_allclose(both, _rollout(env_id, scenario="uncertainty", mass_error=0.5)[0], atol=1e-6)


def test_puma_mass_scale_scales_every_link() -> None:
    env = gym.make("stewart_gym/Puma560Tracking-v0", mass_scale=2.0)
    body = env.unwrapped.sim
    nominal = gym.make("stewart_gym/Puma560Tracking-v0")
    masses = [body.client.getDynamicsInfo(body._body, j)[0] for j in range(6)]
    nominal_masses = [
        nominal.unwrapped.sim.client.getDynamicsInfo(nominal.unwrapped.sim._body, j)[0] for j in range(6)
    ]
    np.testing.assert_allclose(masses, 2.0 * np.array(nominal_masses))
    env.close()
    nominal.close()


@pytest.mark.parametrize("env_id", stewart_gym.ENV_IDS)
def test_control_delay_applies_the_action_sent_that_many_steps_before(env_id: str) -> None:
    delay, steps = 3, 30
    rng = np.random.default_rng(0)
    env = gym.make(env_id)
    hold = env.unwrapped.hold_action().astype(np.float64)
    env.close()
    actions = np.clip(hold + 0.02 * rng.standard_normal((steps, 6)), -1.0, 1.0)
    delayed_obs, delayed_effort = _rollout(env_id, steps, actions=actions, control_delay=delay)
    shifted = np.vstack([np.repeat(hold[None], delay, axis=0), actions[: steps - delay]])
    plain_obs, plain_effort = _rollout(env_id, steps, actions=shifted)
    np.testing.assert_array_equal(delayed_obs, plain_obs)
    np.testing.assert_array_equal(delayed_effort, plain_effort)


@pytest.mark.parametrize("env_id", stewart_gym.ENV_IDS)
def test_actuator_lag_applies_the_lagged_command(env_id: str) -> None:
    tau, steps = 0.02, 25
    rng = np.random.default_rng(1)
    env = gym.make(env_id, actuator_lag=tau)
    base = env.unwrapped
    hold, dt = base.hold_action().astype(np.float64), base.dt
    env.close()
    actions = np.clip(hold + 0.05 * rng.standard_normal((steps, 6)), -1.0, 1.0)
    channel = ActionChannel(0, tau, dt)
    channel.reset(hold)
    lagged = np.array([channel(a) for a in actions])
    np.testing.assert_array_equal(
        _rollout(env_id, steps, actions=actions, actuator_lag=tau)[0],
        _rollout(env_id, steps, actions=lagged)[0],
    )
    assert not np.allclose(lagged, actions)
