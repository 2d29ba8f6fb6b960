"""StewartServo-v0: servo model, PyBullet closed chain, env specifics (the contract is elsewhere)."""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np
import pytest

import stewart_gym  # noqa: F401
from stewart_gym.actuators.servo import ServoActuator, ServoSpec

ENV_ID = "stewart_gym/StewartServo-v0"
SPEC = ServoSpec()


def test_mg996r_datasheet_constants() -> None:
    assert SPEC.stall_torque == pytest.approx(1.0787, abs=1e-4)  # 11 kgf cm
    assert SPEC.no_load_speed == pytest.approx(7.480, abs=1e-3)  # 0.14 s / 60 deg
    assert SPEC.back_emf == pytest.approx(SPEC.stall_torque / SPEC.no_load_speed)


def test_torque_mode_envelope() -> None:
    servo = ServoActuator(SPEC, "torque")
    servo.set_command(np.array([1.0, 1.0, -1.0, 0.5, 1.0, -1.0]))
    rates = np.array([0.0, SPEC.no_load_speed, SPEC.no_load_speed, 0.5 * SPEC.no_load_speed, -5.0, -20.0])
    torques = servo.step(1e-3, np.zeros(6), rates)
    stall = SPEC.stall_torque
    # stall at rest; nothing left at no-load speed; braking capped by the current limit; half
    # speed leaves half the torque; back-driven past no-load speed the motor brakes whatever it is told
    np.testing.assert_allclose(torques, [stall, 0.0, -stall, 0.5 * stall, stall, stall])
    assert np.all(np.abs(torques) <= stall + 1e-12)


def test_angle_mode_is_a_saturated_proportional_loop_with_back_emf() -> None:
    servo = ServoActuator(SPEC, "angle")
    target = 0.01 / SPEC.angle_range  # 10 mrad target
    servo.set_command(np.full(6, target))
    torques = servo.step(1e-3, np.array([0.0, 0.01, 0.02, -1.0, 0.0, 0.0]), np.array([0, 0, 0, 0, 1.0, 0]))
    k = SPEC.stall_torque * SPEC.position_gain
    assert torques[0] == pytest.approx(k * 0.01)
    assert torques[1] == pytest.approx(0.0)
    assert torques[2] == pytest.approx(-k * 0.01)
    assert torques[3] == pytest.approx(SPEC.stall_torque)  # saturated duty
    assert torques[4] == pytest.approx(k * 0.01 - SPEC.back_emf)


def test_bad_keywords_name_the_parameter() -> None:
    with pytest.raises(ValueError, match="action_mode"):
        gym.make(ENV_ID, action_mode="velocity")
    with pytest.raises(ValueError, match="stall_torque"):
        gym.make(ENV_ID, stall_torque=0.0)
    with pytest.raises(ValueError, match="initial_rpy"):
        env = gym.make(ENV_ID)
        env.reset(seed=0, options={"initial_rpy": [0.0, 0.0, 1.0]})  # 57 deg of yaw is out of reach


@pytest.mark.parametrize("mode", ["torque", "angle"])
def test_hold_action_holds_the_platform_at_home(mode: str) -> None:
    env = gym.make(ENV_ID, action_mode=mode, reference="step")
    env.reset(seed=0, options={"reference": "regulation", "initial_rpy": [0.0, 0.0, 0.0]})
    action = env.unwrapped.hold_action()
    for _ in range(5):
        _, _, terminated, _, info = env.step(action)
    assert not terminated
    # measured after 50 ms: torque mode 5 um (its constant-torque equilibrium is neutral and
    # drifts later), angle mode 35 um (the proportional loops settle onto their static error)
    assert np.linalg.norm(info["position_error"]) < 6e-5
    assert info["loop_closure_gap"] < 5e-5  # measured 1.5e-5 m
    env.close()


def test_zero_torque_falls_at_the_rate_the_armature_allows() -> None:
    """Unpowered, the platform falls slower than g: the reflected rotor inertia of the arms
    counts. Energy balance at the start (arms horizontal, J = ∂θ/∂z = 1/h each):
    a = M g / (M + 6 J_a / h²) with M the moving mass of platform and half rods."""
    env = gym.make(ENV_ID, reference="regulation")
    env.reset(seed=0, options={"initial_rpy": [0.0, 0.0, 0.0]})
    _, _, _, _, info = env.step(np.zeros(6, dtype=np.float32))
    model = env.unwrapped.model
    h = model.geometry.arm_length
    rod_n = model.geometry.rod_jacobian(model.home_position, np.eye(3))[:, 2]
    lever = model.geometry.lever_arms(model.home_position, np.eye(3))
    dz_dtheta = lever / rod_n  # servo rate per unit heave is rod_n / lever
    mass = model.platform_mass + 6 * 0.5 * model.legs.rod_mass
    inertia = np.sum(model.arm_inertia / dz_dtheta**2)
    expected = mass * model.gravity / (mass + inertia)
    drop = -info["position_error"][2]
    measured = 2.0 * drop / env.unwrapped.dt**2
    # measured 5.53 m/s² vs 4.78 expected (+16 %); with servo_armature=0, 10.85 vs 9.5 m/s²:
    # the constraint solver adds about 1 m/s² in the first step of a free fall (see report)
    assert measured == pytest.approx(expected, rel=0.2)
    assert h > 0
    env.close()


def test_servo_speed_stays_under_no_load_speed_in_a_big_angle_step() -> None:
    env = gym.make(ENV_ID, action_mode="angle", reference="regulation")
    env.reset(seed=0, options={"initial_rpy": [0.0, 0.0, 0.0]})
    rates = []
    for _ in range(15):
        obs, _, terminated, _, info = env.step(np.full(6, 0.3, dtype=np.float32))
        rates.append(np.abs(obs[env.unwrapped.observation_layout["servo_rates"]]).max())
        if terminated:
            break
    assert max(rates) <= SPEC.no_load_speed * 1.02  # measured 7.4 rad/s
    assert max(rates) > 0.8 * SPEC.no_load_speed
    env.close()


def test_observed_servo_angles_match_the_inverse_kinematics_of_the_platform() -> None:
    """The PyBullet chain stays closed: measured servo angles equal the closed-form IK of the
    measured platform pose (an independent check of the loop closure)."""
    env = gym.make(ENV_ID, reference="rotation")
    obs, _ = env.reset(seed=0)
    layout = env.unwrapped.observation_layout
    rng = np.random.default_rng(0)
    hold = env.unwrapped.hold_action()
    geometry = env.unwrapped.model.geometry
    for _ in range(20):
        obs, _, terminated, _, info = env.step(
            np.clip(hold + 0.02 * rng.normal(size=6), -1, 1).astype(np.float32)
        )
        if terminated:
            break
        p, R = (env.unwrapped.sim.state.position, env.unwrapped.sim.state.rotation)
        ik = geometry.servo_angles(p, R)
        assert np.abs(ik - obs[layout["servo_angles"]]).max() < 2e-3  # measured < 5e-4 rad
    env.close()


def test_uncertainty_keeps_the_model_nominal_and_sinks_the_heavier_payload() -> None:
    nominal, heavy = (
        gym.make(ENV_ID, action_mode="angle"),
        gym.make(ENV_ID, action_mode="angle", scenario="uncertainty"),
    )
    assert heavy.unwrapped.model.platform_mass == nominal.unwrapped.model.platform_mass == 1.26
    sink = {}
    for name, env in (("nominal", nominal), ("heavy", heavy)):
        env.reset(seed=0, options={"reference": "regulation", "initial_rpy": [0.0, 0.0, 0.0]})
        action = env.unwrapped.hold_action()
        for _ in range(50):
            _, _, _, _, info = env.step(action)
        sink[name] = info["position_error"][2]
        env.close()
    assert abs(sink["nominal"]) < 2e-5
    assert sink["heavy"] < sink["nominal"] - 5e-6  # the servo loops sag under 20 % more payload


def test_regulation_starts_at_seed000_style_tilt() -> None:
    env = gym.make(ENV_ID, reference="regulation")
    _, info = env.reset(seed=0)
    np.testing.assert_allclose(np.degrees(info["rpy"]), [5.0, -5.0, 5.0], atol=1e-9)
    np.testing.assert_allclose(info["reference_position"], [0.0, 0.0, 0.15])
    assert math.isclose(np.linalg.norm(info["quaternion"]), 1.0)
    env.close()
