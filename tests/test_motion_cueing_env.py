"""StewartMotionCueing-v0 against closed forms: tilt felt as acceleration, the specific force and
angular velocity of a commanded sinusoid at the head, the neutral command that holds; the task's
reward and the washouts against the floor."""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np
import pytest

import stewart_gym  # noqa: F401  (registers the envs)
from stewart_gym.tasks.cueing_frames import REST_SPECIFIC_FORCE, WORKSPACE_POSITION, WORKSPACE_RPY

ENV_ID = "stewart_gym/StewartMotionCueing-v0"
G0 = REST_SPECIFIC_FORCE[2]


def _normalised(position=(0.0, 0.0, 0.0), rpy=(0.0, 0.0, 0.0)) -> np.ndarray:
    return np.concatenate(
        (np.asarray(position) / WORKSPACE_POSITION, np.asarray(rpy) / WORKSPACE_RPY)
    ).astype(np.float32)


def test_the_neutral_command_holds_the_platform_and_the_occupant_feels_rest() -> None:
    env = gym.make(ENV_ID, max_episode_steps=200)
    env.reset(seed=0)
    for _ in range(200):
        _, reward, terminated, _, info = env.step(np.zeros(6, dtype=np.float32))
        assert not terminated and reward >= 0.9
    assert np.linalg.norm(info["platform_offset"]) < 1e-4
    np.testing.assert_allclose(info["simulator_specific_force"], REST_SPECIFIC_FORCE, atol=0.02)
    np.testing.assert_allclose(info["simulator_angular_velocity"], 0.0, atol=1e-3)
    env.close()


def test_a_held_tilt_is_felt_as_the_specific_force_of_gravity_in_the_head_frame() -> None:
    """Pitched nose-up by 5° and held: ``f = Rᵀ (0, 0, g₀) = (g₀ sin 5°, 0, g₀ cos 5°)`` at the
    head, from PyBullet's motion (cueing_frames' signs), within 0.02 m/s²."""
    env = gym.make(ENV_ID, max_episode_steps=300)
    env.reset(seed=0)
    action = _normalised(rpy=(0.0, math.radians(-5.0), 0.0))
    for _ in range(300):
        _, _, terminated, _, info = env.step(action)
        assert not terminated
    expected = G0 * np.array([math.sin(math.radians(5.0)), 0.0, math.cos(math.radians(5.0))])
    np.testing.assert_allclose(info["simulator_specific_force"], expected, atol=0.02)
    assert info["platform_rpy"][1] == pytest.approx(math.radians(-5.0), abs=2e-4)
    env.close()


@pytest.mark.parametrize(("axis", "amplitude", "tolerance"), [(0, 0.05, 0.03), (5, math.radians(5.0), 0.06)])
def test_a_commanded_sinusoid_is_felt_with_the_prefilters_gain(
    axis: int, amplitude: float, tolerance: float
) -> None:
    """A surge displacement ``A sin ωt`` gives the head ``f_x = -A ω² |H| sin(ωt + ∠H)``, a yaw
    angle ``A sin ωt`` the rate ``A ω |H| cos(ωt + ∠H)``, with ``H = ω_f² / (jω + ω_f)²`` the
    command prefilter (30 rad/s): the fitted amplitude within 3 % in surge and 6 % in yaw
    (ω = 2π rad/s, 4 s). The rest is the inner pose loop's own response: measured +1 % in surge
    and +4.6 % in yaw (the 100 Hz computed-torque loop peaks slightly there)."""
    env = gym.make(ENV_ID, max_episode_steps=400)
    env.reset(seed=0)
    w, steps, dt = 2.0 * math.pi, 400, 0.01
    pose = np.zeros(6)
    measured, times = [], []
    for k in range(steps):
        t = (k + 1) * dt
        pose[axis] = amplitude * math.sin(w * k * dt)
        _, _, terminated, _, info = env.step(_normalised(pose[:3], pose[3:]))
        assert not terminated
        times.append(t)
        measured.append(
            info["simulator_specific_force"][0] if axis == 0 else info["simulator_angular_velocity"][2]
        )
    t, y = np.array(times[100:]), np.array(measured[100:])
    basis = np.column_stack((np.sin(w * t), np.cos(w * t), np.ones_like(t)))
    coefficients = np.linalg.lstsq(basis, y, rcond=None)[0]
    fitted = math.hypot(coefficients[0], coefficients[1])
    gain = 30.0**2 / (w**2 + 30.0**2)
    expected = amplitude * w**2 * gain if axis == 0 else amplitude * w * gain
    assert fitted == pytest.approx(expected, rel=tolerance)
    env.close()


@pytest.mark.parametrize(("policy", "ratio"), [("classical_washout", 0.780), ("optimal_washout", 0.412)])
def test_washouts_cut_the_still_platforms_error_by_their_measured_ratio_in_the_workspace(
    policy: str, ratio: float
) -> None:
    """On the braking step (10 s, seed 0), a washout's RMS perceived specific-force error over the
    still platform's (``zero``, 1.433 m/s²: its sensation error is the perceived vehicle itself):
    classical 0.780, optimal 0.412 (the README's 20 s figures give the same, 0.792/1.02 = 0.78 and
    0.418/1.02 = 0.41), each asserted to ±0.005. The env is deterministic, so the tolerance is
    set by what it must catch: a 5 % change of the classical filter's surge scale or tilt-rate
    limit, or of the optimal design's surge error or tilt weight, moves the ratio by 0.0054-0.013
    (measured; the surge high pass's corner and the pitch-rate weight move it by 0.002 and less,
    so this figure does not guard them). No leg reaches a stroke end (the most used stroke 0.28
    and 0.35), and no episode fails."""
    import baselines
    from stewart_gym.evaluation import run_episode

    results = {}
    for name in ("zero", policy):
        env = gym.make(ENV_ID, maneuver="braking_step", max_episode_steps=1000)
        results[name] = run_episode(env, baselines.make(name, env), seed=0).metrics
        env.close()
    floor = results["zero"]["rms_specific_force_error_mps2"]
    assert floor == pytest.approx(1.433, rel=0.01)
    assert results[policy]["failure_rate"] == 0.0
    assert results[policy]["max_stroke_use"] < 1.0
    assert results[policy]["rms_specific_force_error_mps2"] / floor == pytest.approx(ratio, abs=0.005)


def test_the_rates_action_integrates_jerk_into_the_pose_command() -> None:
    """``action="rates"``: a held jerk ``j = u · jerk_limit`` gives after ``n`` steps of ``h`` the
    command ``a = j n h``, ``v = j h² n(n+1)/2``, ``x = j h³ n(n+1)(n+2)/6`` (the explicit sums
    of ``j t``, ``j t²/2``, ``j t³/6``), the platform follows it, and the washouts, which command
    poses, refuse the mode."""
    import baselines

    env = gym.make(ENV_ID, action="rates", max_episode_steps=200)
    layout = env.unwrapped.observation_layout
    assert layout["command_rates"] == slice(42, 51)
    obs, _ = env.reset(seed=0)
    u = np.array([0.2, 0.0, 0.0, 0.0, 0.0, 0.0], dtype=np.float32)
    steps = 50
    for _ in range(steps):
        obs, _, terminated, _, info = env.step(u)
        assert not terminated
    n, h, jerk = steps, 0.01, 0.2 * 10.0
    rates = obs[layout["command_rates"]]
    position = jerk * h**3 * n * (n + 1) * (n + 2) / 6.0
    assert rates[0] == pytest.approx(jerk * n * h, rel=1e-5)
    assert rates[3] == pytest.approx(jerk * h * h * n * (n + 1) / 2.0, rel=1e-5)
    assert obs[layout["command"]][0] * WORKSPACE_POSITION[0] == pytest.approx(position, rel=1e-5)
    assert info["platform_offset"][0] > 0.5 * position
    with pytest.raises(Exception, match="action_mode"):
        baselines.make("classical_washout", env)
    env.close()


def test_the_rates_command_stops_short_of_the_stroke_ends() -> None:
    """A held rate toward a corner of the workspace box, where the legs leave their stroke (the
    pose action's ``-1`` corner ends an episode within 0.2 s), parks the rate command at the stroke
    guard: the episode lives its 20 s and no leg passes 0.92 of its half stroke."""
    for leak in (0.0, 1.0):
        env = gym.make(ENV_ID, action="rates", rates_return_bandwidth=leak)
        layout = env.unwrapped.observation_layout
        env.reset(seed=0)
        worst = 0.0
        for _ in range(2000):
            obs, _, terminated, truncated, _ = env.step(np.full(6, -0.3, dtype=np.float32))
            assert not terminated
            worst = max(worst, float(obs[layout["stroke_use"]].max()))
            if truncated:
                break
        env.close()
        assert 0.85 < worst < 0.92, (leak, worst)


def test_the_noticed_error_is_the_vestibular_dead_zone_of_both_signals() -> None:
    """``CueingState.noticed_error`` (floats, the reward's) against
    :func:`~stewart_gym.models.vestibular.dead_zone` on arrays, at perceived vectors about the
    thresholds, some components below them: the vehicle's noticed signal less the simulator's."""
    from stewart_gym.models.vestibular import dead_zone, thresholds
    from stewart_gym.tasks.cueing import CueingState

    limits = np.concatenate(2 * thresholds())
    rng = np.random.default_rng(5)
    zero = np.zeros(3)
    inside = 0
    for _ in range(200):
        perceived = limits * rng.normal(0.0, 2.0, 12)
        vectors = dict.fromkeys(("vehicle_force", "vehicle_rate", "simulator_force", "simulator_rate"), zero)
        platform = dict.fromkeys(("offset", "rpy", "velocity", "angular_velocity"), zero)
        commands = dict.fromkeys(("stroke_use", "command", "previous_command"), np.zeros(6))
        state = CueingState(
            time=0.0, perceived=perceived, preview=np.zeros((0, 6)), **vectors, **platform, **commands
        )
        noticed = dead_zone(perceived, limits)
        expected = np.concatenate((noticed[0:3] - noticed[6:9], noticed[3:6] - noticed[9:12]))
        np.testing.assert_array_equal(state.noticed_error, expected)
        inside += int(np.sum(noticed == 0.0))
    assert inside > 200  # the draws test the zone as well as the shift beyond it
