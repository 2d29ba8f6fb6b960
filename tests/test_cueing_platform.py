"""The motion platform's own pose loop under the cueing env: the command prefilter against its
closed-form step response, and the tracker against the rigid-body model it inverts."""

from __future__ import annotations

import math

import numpy as np
import pytest

from stewart_gym.models.kinematics import StewartGeometry
from stewart_gym.models.platform_model import LegMassProperties, StewartPlatformModel
from stewart_gym.sim.cueing_platform import CommandPrefilter, PoseCommandTracker, RateCommand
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


def test_tracker_puts_the_model_wrench_on_the_platform() -> None:
    """At rest on target the tracker's forces carry the weight (the model's static forces); with a
    desired acceleration, ``Jᵀ f`` less the legs' weight is ``m (a_d + g)`` and ``I α_d``."""
    model = StewartPlatformModel(
        geometry=StewartGeometry.motion_simulator(),
        platform_mass=150.0,
        platform_inertia=np.array([13.0, 13.0, 11.0]),
        legs=LegMassProperties(),
        stroke=(0.8, 1.3),
        force_limit=4000.0,
        control_dt=0.01,
        physics_dt=0.001,
    )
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
