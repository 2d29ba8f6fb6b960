"""Classical washout (baselines.classical_washout): washout, tilt, rate limit, exact discretisation,
workspace on every maneuver."""

from __future__ import annotations

import math

import control
import numpy as np
import pytest

from baselines.classical_washout import (
    DEFAULT_PARAMETERS,
    TUNED_PARAMETERS,
    ClassicalWashout,
    ClassicalWashoutParameters,
    platform_specific_force,
)
from stewart_gym.models.nominal import STANDARD_GRAVITY
from stewart_gym.tasks.cueing_frames import WORKSPACE_POSITION, WORKSPACE_RPY
from stewart_gym.tasks.maneuvers import MANEUVER_NAMES, make_maneuver
from stewart_gym.validation import ConfigurationError

G = STANDARD_GRAVITY
REST = np.array([0.0, 0.0, G])
ZERO = np.zeros(3)


def _hold(washout, force, rate, seconds):
    return [washout.step(force, rate) for _ in range(round(seconds / washout.dt))]


def test_rest_gives_the_neutral_pose_and_bad_input_raises():
    washout = ClassicalWashout()
    for command in _hold(washout, REST, ZERO, 1.0):
        np.testing.assert_array_equal(command.position, 0.0)
        np.testing.assert_array_equal(command.rpy, 0.0)
    with pytest.raises(ValueError):
        washout.step(np.zeros(2), ZERO)
    with pytest.raises(ConfigurationError, match="translational_omega"):
        ClassicalWashoutParameters(translational_omega=(0.0, 1.0, 1.0))


@pytest.mark.parametrize("axis", [0, 1])
def test_held_step_washes_out_the_displacement_and_leaves_the_tilt(axis):
    """A held 2 m/s² surge (sway) step: |x| < 1 mm after 15 s, pitch -asin(k a / g) (roll asin)."""
    washout = ClassicalWashout()
    force = REST.copy()
    force[axis] = 2.0
    commands = _hold(washout, force, ZERO, 20.0)
    positions = np.array([c.position for c in commands])
    assert np.max(np.abs(positions[1500:, axis])) < 1e-3
    assert 0.02 < np.max(np.abs(positions[:, axis])) < 0.2  # it did move first
    k = DEFAULT_PARAMETERS.specific_force_scale[axis]
    final = commands[-1].rpy
    if axis == 0:
        assert final[1] == pytest.approx(-math.asin(k * 2.0 / G), rel=0.01)
        assert final[1] < 0.0  # nose up for forward acceleration
    else:
        assert final[0] == pytest.approx(math.asin(k * 2.0 / G), rel=0.01)
    # the platform then feels the scaled force by gravity alone
    felt = platform_specific_force(washout.acceleration, final)
    assert felt[axis] == pytest.approx(k * 2.0, rel=0.01)


def test_tilt_rate_never_exceeds_its_limit():
    limit = DEFAULT_PARAMETERS.tilt_rate_limit
    assert limit == pytest.approx(math.radians(3.0))
    for name in [*MANEUVER_NAMES, "big_step"]:
        washout = ClassicalWashout()
        if name == "big_step":
            force = np.array([6.0, -6.0, G])
            tilts = []
            for _ in range(1000):
                washout.step(force, ZERO)
                tilts.append(washout.tilt.copy())
        else:
            maneuver = make_maneuver(name)
            motion = maneuver.sample(np.arange(0.0, maneuver.duration, washout.dt))
            tilts = []
            for f, w in zip(motion.specific_force, motion.angular_velocity, strict=True):
                washout.step(f, w)
                tilts.append(washout.tilt.copy())
        rates = np.abs(np.diff(np.array(tilts), axis=0, prepend=0.0)) / washout.dt
        assert np.max(rates) <= limit * (1.0 + 1e-9)
        if name == "big_step":  # the limit is reached and held
            assert np.max(rates) == pytest.approx(limit)


def test_rotational_channel_washes_a_constant_rate_out():
    """Angle s k / (s² + 2 ζ ω s + ω²) of a constant rate r: peak k r / (e ω) at 1/ω for ζ = 1, then 0."""
    washout = ClassicalWashout()
    rate = np.array([0.0, 0.0, 0.2])
    yaw = np.array([c.rpy[2] for c in _hold(washout, REST, rate, 30.0)])
    k, omega = DEFAULT_PARAMETERS.angular_velocity_scale[2], DEFAULT_PARAMETERS.rotational_omega[2]
    assert np.max(yaw) == pytest.approx(k * 0.2 / (math.e * omega), rel=1e-3)
    assert np.argmax(yaw) * washout.dt == pytest.approx(1.0 / omega, abs=0.02)
    assert abs(yaw[-1]) < 1e-4 and np.max(np.abs(yaw[2000:])) < 1e-3


def _continuous_response(system, times, held, dt):
    """python-control's response of ``system`` to ``held`` (one value per step of ``dt``, held),
    on a 0.25 ms grid, read at the ends of the steps with the step's own input: ``C x + D u_k``
    (the washout's outputs are those at ``t_{k+1}`` under the input held over step ``k``)."""
    sub = 40
    model = control.ss(system)
    fine = np.arange(len(times) * sub + 1) * (dt / sub)
    u = np.repeat(held, sub)
    u = np.append(u, u[-1])
    states = np.asarray(control.forced_response(model, fine, u, return_x=True).states)[:, sub::sub]
    return (np.asarray(model.C) @ states).ravel() + float(np.asarray(model.D).ravel()[0]) * held


def test_discrete_filters_match_the_continuous_ones():
    """ZOH-exact discretisation: the step outputs equal python-control's continuous response to
    the held input within 0.2 % of each output's peak (the residue is forced_response's linear
    interpolation across each 0.25 ms jump)."""
    p = ClassicalWashoutParameters(
        specific_force_scale=(1.0, 1.0, 1.0),
        specific_force_limit=(100.0, 100.0, 100.0),
        angular_velocity_scale=(1.0, 1.0, 1.0),
        angular_velocity_limit=(10.0, 10.0, 10.0),
        translational_omega=(2.5, 3.0, 2.0),
        return_omega=(1.0, 0.5, 1.5),
        translational_damping=(1.0, 0.7, 1.0),
        rotational_omega=(1.0, 1.5, 0.8),
    )
    washout = ClassicalWashout(0.01, p)
    dt, n = washout.dt, 800
    times = np.arange(n) * dt
    rng = np.random.default_rng(0)
    force = np.column_stack([np.interp(times, np.arange(0, 9), rng.normal(0, 2, 9)) for _ in range(3)])
    rate = np.column_stack([np.interp(times, np.arange(0, 9), rng.normal(0, 0.2, 9)) for _ in range(3)])
    force[200:400, 0] += 1.5  # and a step
    outputs = {"position": [], "acceleration": [], "low_passed": [], "rotation": []}
    for f, w in zip(force, rate, strict=True):
        washout.step(f + REST, w)
        for key in outputs:
            outputs[key].append(
                np.array(getattr(washout, key) if key != "position" else washout.unclipped.position)
            )
    s = control.tf("s")
    for axis in range(3):
        omega, zeta, back = p.translational_omega[axis], p.translational_damping[axis], p.return_omega[axis]
        denominator = (s**2 + 2 * zeta * omega * s + omega**2) * (s + back)
        for key, system in (("position", s / denominator), ("acceleration", s**3 / denominator)):
            expected = _continuous_response(system, times, force[:, axis], dt)
            got = np.array(outputs[key])[:, axis]
            error = np.max(np.abs(got - expected)) / np.max(np.abs(expected))
            assert error < 2e-3, (key, axis, error)
        omega_r, zeta_r = p.rotational_omega[axis], p.rotational_damping[axis]
        expected = _continuous_response(
            s / (s**2 + 2 * zeta_r * omega_r * s + omega_r**2), times, rate[:, axis], dt
        )
        got = np.array(outputs["rotation"])[:, axis]
        assert np.max(np.abs(got - expected)) < 2e-3 * np.max(np.abs(expected))
    for axis in range(2):
        low_pass = p.tilt_omega**2 / (s**2 + 2 * p.tilt_damping * p.tilt_omega * s + p.tilt_omega**2)
        expected = _continuous_response(low_pass, times, force[:, axis], dt)
        got = np.array(outputs["low_passed"])[:, axis]
        assert np.max(np.abs(got - expected)) < 2e-3 * np.max(np.abs(expected))


@pytest.mark.parametrize("parameters", [DEFAULT_PARAMETERS, TUNED_PARAMETERS], ids=["default", "tuned"])
@pytest.mark.parametrize("name", MANEUVER_NAMES)
def test_every_maneuver_stays_inside_the_workspace_without_the_clip(parameters, name):
    washout = ClassicalWashout(0.01, parameters)
    maneuver = make_maneuver(name)
    motion = maneuver.sample(np.arange(0.0, maneuver.duration + 5.0, washout.dt))
    positions, rpys = [], []
    for f, w in zip(motion.specific_force, motion.angular_velocity, strict=True):
        command = washout.step(f, w)
        np.testing.assert_array_equal(command.position, washout.unclipped.position)  # no clip acted
        positions.append(washout.unclipped.position)
        rpys.append(washout.unclipped.rpy)
    use_position = np.max(np.abs(positions), axis=0) / WORKSPACE_POSITION
    use_rpy = np.max(np.abs(rpys), axis=0) / WORKSPACE_RPY
    assert np.all(use_position < 0.95) and np.all(use_rpy < 0.95), (use_position, use_rpy)
    assert np.max(use_position) > 0.1  # the platform is used
    if name != "random_drive":  # which ends mid-drive, not at rest
        np.testing.assert_allclose(positions[-1], 0.0, atol=2e-3)  # washed back
