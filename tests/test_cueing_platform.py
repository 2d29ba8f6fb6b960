"""The motion platform's own pose loop under the cueing env: the command prefilter against its
closed-form step response, and the tracker against the rigid-body model it inverts."""

from __future__ import annotations

import math

import numpy as np
import pytest

from stewart_gym.models.kinematics import StewartGeometry
from stewart_gym.models.platform_model import LegMassProperties, StewartPlatformModel
from stewart_gym.models.rotations import rpy_to_matrix, so3_log
from stewart_gym.sim.cueing_platform import RateCommand
from stewart_gym.sim.pose_servo import CommandPrefilter, PoseCommandTracker
from stewart_gym.tasks.cueing_frames import WORKSPACE
from stewart_gym.validation import ConfigurationError


def test_prefilter_step_response_is_the_critically_damped_closed_form() -> None:
    """``ω²/(s+ω)²`` to a unit step: ``1 - e^{-ωt}(1 + ωt)``, its rate ``ω² t e^{-ωt}`` and its
    acceleration ``ω² e^{-ωt}(1 - ωt)``, sample for sample (exact discretisation)."""
    w, dt = 30.0, 0.01
    prefilter = CommandPrefilter(w, dt)
    prefilter.reset(np.zeros(6))
    command = np.full(6, 1.0)
    for k in range(40):
        t = k * dt
        pose, rate, acceleration = prefilter.desired(command)
        e = math.exp(-w * t)
        np.testing.assert_allclose(pose, 1.0 - e * (1.0 + w * t), atol=1e-12)
        np.testing.assert_allclose(rate, w * w * t * e, atol=1e-9)
        np.testing.assert_allclose(acceleration, w * w * e * (1.0 - w * t), atol=1e-7)
        prefilter.step(command)
    with pytest.raises(ConfigurationError, match="prefilter_bandwidth"):
        CommandPrefilter(0.0, dt)


def test_the_prefilters_one_pass_is_desired_then_step() -> None:
    """The servo's per-step call gives the same desired trajectory and leaves the same state as
    ``desired`` then ``step``, to the bit, over a random command sequence."""
    one_pass, two_calls = CommandPrefilter(30.0, 0.02), CommandPrefilter(30.0, 0.02)
    for prefilter in (one_pass, two_calls):
        prefilter.reset(np.full(6, 0.1))
    for command in np.random.default_rng(5).uniform(-1.0, 1.0, (50, 6)).tolist():
        expected = two_calls.desired(command)
        two_calls.step(command)
        assert one_pass.desired_then_step(command) == expected
        assert one_pass.desired(command) == two_calls.desired(command)


def _motion_simulator() -> StewartPlatformModel:
    """The cueing env's platform: 150 kg on the motion-simulator geometry."""
    return StewartPlatformModel(
        geometry=StewartGeometry.motion_simulator(),
        platform_mass=150.0,
        platform_inertia=np.array([13.0, 13.0, 11.0]),
        legs=LegMassProperties(),
        stroke=(0.8, 1.3),
        force_limit=4000.0,
        control_dt=0.01,
        physics_dt=0.001,
    )


def test_tracker_puts_the_model_wrench_on_the_platform() -> None:
    """At rest on target the tracker's forces carry the weight (the model's static forces); with a
    desired acceleration, ``Jᵀ f`` less the legs' weight is ``m (a_d + g)`` and ``I α_d``."""
    model = _motion_simulator()
    tracker = PoseCommandTracker(model, 20.0)
    p, R, zero = model.home_position, np.eye(3), np.zeros(3)
    still = (np.zeros(6), np.zeros(6), np.zeros(6))
    np.testing.assert_allclose(
        tracker.leg_forces(p, R, zero, zero, still), model.gravity_leg_forces(p, R), rtol=1e-12
    )
    accelerations = np.array([1.0, -0.5, 0.3, 0.2, -0.1, 0.05])
    forces = tracker.leg_forces(p, R, zero, zero, (np.zeros(6), np.zeros(6), accelerations))
    J = model.geometry.jacobian(p, R)
    wrench = J.T @ (forces - model.legs.rod_mass * model.gravity * J[:, 2]) + model.leg_gravity_wrench(p, R)
    np.testing.assert_allclose(wrench[:3], 150.0 * (accelerations[:3] + [0.0, 0.0, model.gravity]), rtol=1e-9)
    np.testing.assert_allclose(wrench[3:], model.inertia_world(R) @ accelerations[3:], rtol=1e-9, atol=1e-9)


def test_rate_command_return_leaks_to_neutral_on_the_closed_forms() -> None:
    """``rates_return_bandwidth`` ``ω``: from a displaced command at rest a zero action returns the
    translation as ``(s+ω)³``'s free response ``p₀ e^{-ωt}(1 + ωt + (ωt)²/2)`` and the rotation as
    ``(s+ω)²``'s ``θ₀ e^{-ωt}(1 + ωt)`` (within 1 % of the start: the step integration at
    ``ωh = 0.01``); a held action settles at ``u J/ω³`` and ``u A/ω²``."""
    w, dt = 1.0, 0.01
    command = RateCommand(dt, 10.0, 1.0, WORKSPACE, return_bandwidth=w)
    command.pose = np.array([0.1, 0.0, 0.0, 0.0, 0.1, 0.0])
    for k in range(1, 501):
        pose = command.step(np.zeros(6))
        wt = w * k * dt
        assert pose[0] == pytest.approx(0.1 * math.exp(-wt) * (1 + wt + wt * wt / 2), abs=1e-3)
        assert pose[4] == pytest.approx(0.1 * math.exp(-wt) * (1 + wt), abs=1e-3)
    command.reset()
    u = np.array([0.002, 0.0, 0.0, 0.0, 0.05, 0.0])
    for _ in range(3000):
        pose = command.step(u)
    assert pose[0] == pytest.approx(0.002 * 10.0 / w**3, rel=1e-3)
    assert pose[4] == pytest.approx(0.05 * 1.0 / w**2, rel=1e-3)
    with pytest.raises(ConfigurationError, match="rates_return_bandwidth"):
        RateCommand(dt, 10.0, 1.0, WORKSPACE, return_bandwidth=-1.0)


def test_the_legs_weight_on_the_platform_is_each_legs_first_moment_times_gravity_across_it() -> None:
    """The leg-weight wrench and the leg forces, leg by leg on the closed form: a leg hangs
    ``(c / l) g⊥`` on its platform joint, ``g⊥ = g - (n·g) n``, ``c`` its first mass moment about
    the universal joint; the actuator also carries the rod's weight along its axis."""
    model = _motion_simulator()
    legs, g = model.legs, np.array([0.0, 0.0, -model.gravity])
    p = model.home_position + np.array([0.05, -0.03, 0.04])
    R = rpy_to_matrix(0.1, -0.05, 0.2)
    expected = np.zeros(6)
    for base, joint in zip(model.geometry.base_points, model.geometry.platform_points, strict=True):
        arm = R @ np.asarray(joint)
        leg = p + arm - np.asarray(base)
        length = float(np.linalg.norm(leg))
        n = leg / length
        cylinder = legs.cylinder_mass * legs.cylinder_length / 2  # about the universal joint
        rod = legs.rod_mass * (length - legs.rod_length / 2)
        moment = cylinder + rod
        load = moment / length * (g - (n @ g) * n)
        expected += np.concatenate((load, np.cross(arm, load)))
    np.testing.assert_allclose(model.leg_gravity_wrench(p, R), expected, rtol=1e-12, atol=1e-12)
    wrench = np.array([100.0, -50.0, 1500.0, 20.0, -10.0, 5.0])
    J = model.geometry.jacobian(p, R)
    forces = np.linalg.solve(J.T, wrench - expected) + legs.rod_mass * model.gravity * J[:, 2]
    np.testing.assert_allclose(model.wrench_to_leg_forces_with_legs(p, R, wrench), forces, rtol=1e-12)


def test_the_benchmarks_bare_reference_is_the_simulators_own_step() -> None:
    """``step_bare`` (the reference ``stewart-gym bench`` divides by) runs the pose servo every
    control step as ``step`` does, so both leave the platform in the same state; a count of
    physics steps that is no whole number of control steps is refused."""
    import gymnasium as gym

    import stewart_gym  # noqa: F401  (registers the envs)

    command = np.array([0.3, -0.2, 0.1, 0.2, 0.0, -0.1])
    stepped, bare = (gym.make("stewart_gym/StewartMotionCueing-v0").unwrapped for _ in range(2))
    for env in (stepped, bare):
        env.reset(seed=0)
    substeps = stepped.model.substeps
    for _ in range(30):
        stepped.sim.step(command, substeps)
    bare.sim.step_bare(command, 30 * substeps)
    np.testing.assert_array_equal(bare.sim.state.position, stepped.sim.state.position)
    np.testing.assert_array_equal(bare.sim.state.efforts, stepped.sim.state.efforts)
    assert np.linalg.norm(stepped.sim.state.position - stepped.model.home_position) > 1e-3  # it moved
    with pytest.raises(ConfigurationError, match="physics_steps"):
        bare.sim.step_bare(command, substeps + 1)
    stepped.close()
    bare.close()


def test_the_benchmarks_physics_alone_holds_the_legs_at_one_servo_step() -> None:
    """``step_physics_alone`` (the second reference of ``stewart-gym bench``) runs the servo once
    and holds its forces, where ``step_bare`` runs it every control step; ``measure_speed``
    reports the env's time against it for the cueing env and not for an env without a servo."""
    import gymnasium as gym

    import stewart_gym  # noqa: F401  (registers the envs)
    from stewart_gym.bench import measure_speed

    command = np.array([0.3, -0.2, 0.1, 0.2, 0.0, -0.1])
    alone, once = (gym.make("stewart_gym/StewartMotionCueing-v0").unwrapped for _ in range(2))
    for env in (alone, once):
        env.reset(seed=0)
    substeps = alone.model.substeps
    alone.sim.step_physics_alone(command, 30 * substeps)
    once.sim.step(command, substeps)
    np.testing.assert_array_equal(alone.sim.state.efforts, once.sim.state.efforts)
    result = measure_speed(gym.make("stewart_gym/StewartMotionCueing-v0"), steps=20, repeats=1, chunk=10)
    assert result.physics_alone_ratio is not None and result.physics_alone_ratio > 0.0
    assert (
        measure_speed(gym.make("stewart_gym/StewartPosture-v0"), steps=10, repeats=1).physics_alone_ratio
        is None
    )
    alone.close()
    once.close()


def test_the_float_tracker_is_the_models_array_arithmetic_at_random_states() -> None:
    """The tracker's float arithmetic against the same law on the model's arrays: ``so3_log`` of
    ``R_d Rᵀ``, ``R I Rᵀ``, and :meth:`wrench_to_leg_forces_with_legs`, at random tilted states."""
    model = _motion_simulator()
    tracker = PoseCommandTracker(model, 20.0)
    rng = np.random.default_rng(3)
    for _ in range(50):
        p = model.home_position + rng.uniform(-0.1, 0.1, 3)
        R = rpy_to_matrix(*rng.uniform(-0.2, 0.2, 3))
        v, w = rng.normal(0.0, 0.3, 3), rng.normal(0.0, 0.3, 3)
        pose, rates, accelerations = (
            rng.uniform(-0.1, 0.1, 6),
            rng.normal(0.0, 0.5, 6),
            rng.normal(0.0, 2.0, 6),
        )
        error = np.concatenate((model.home_position + pose[:3] - p, so3_log(rpy_to_matrix(*pose[3:]) @ R.T)))
        commanded = accelerations + tracker.kd * (rates - np.concatenate((v, w))) + tracker.kp * error
        inertia = model.inertia_world(R)
        torque = inertia @ commanded[3:] + np.cross(w, inertia @ w)
        wrench = np.concatenate((model.platform_mass * (commanded[:3] + [0.0, 0.0, model.gravity]), torque))
        expected = model.wrench_to_leg_forces_with_legs(p, R, wrench)
        forces = tracker.leg_forces(p, R, v, w, (pose, rates, accelerations))
        np.testing.assert_allclose(forces, expected, rtol=1e-10, atol=1e-9)
