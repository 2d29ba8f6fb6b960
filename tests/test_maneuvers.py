"""Vehicle maneuvers (stewart_gym.tasks.maneuvers): levels, timing, integrals, track geometry."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import quad

from stewart_gym.models.nominal import STANDARD_GRAVITY
from stewart_gym.tasks.cueing import MotionCueingTask
from stewart_gym.tasks.maneuvers import (
    ISO_3888_1_SECTIONS,
    MANEUVER_NAMES,
    acceleration_trapezoid,
    braking_step,
    braking_trapezoid,
    double_lane_change,
    make_maneuver,
    random_drive,
    slalom,
)
from stewart_gym.validation import ConfigurationError

DT = 0.001


def _times(maneuver, dt=DT):
    return np.arange(0.0, maneuver.duration + dt / 2, dt)


def test_registry_names_and_errors():
    assert MANEUVER_NAMES == (
        "acceleration_step",
        "braking_step",
        "acceleration_trapezoid",
        "braking_trapezoid",
        "double_lane_change",
        "slalom",
        "random_drive",
    )
    with pytest.raises(ConfigurationError, match="unknown maneuver"):
        make_maneuver("drift")
    with pytest.raises(ConfigurationError, match="bogus"):
        make_maneuver("slalom", bogus=1.0)
    with pytest.raises(ConfigurationError, match="initial_speed"):
        braking_step(deceleration=3.0, hold=10.0, initial_speed=10.0)  # would reverse


@pytest.mark.parametrize("name", MANEUVER_NAMES)
def test_at_rest_and_level_the_specific_force_is_plus_g(name):
    maneuver = make_maneuver(name)
    motion = maneuver.evaluate(0.0)
    np.testing.assert_allclose(motion.specific_force, [0.0, 0.0, STANDARD_GRAVITY], atol=1e-12)
    np.testing.assert_allclose(motion.angular_velocity, 0.0, atol=1e-12)
    assert motion.specific_force.shape == (3,) and motion.position.shape == (2,)
    # evaluate and sample agree
    t = 0.37 * maneuver.duration
    np.testing.assert_allclose(maneuver.sample([t]).specific_force[0], maneuver.evaluate(t).specific_force)


def test_acceleration_step_level_and_timing():
    m = make_maneuver("acceleration_step")  # 2 m/s² from 1 s for 5 s
    f = m.sample([0.0, 0.999, 1.0, 3.0, 5.999, 6.0, 19.0]).specific_force[:, 0]
    np.testing.assert_array_equal(f, [0.0, 0.0, 2.0, 2.0, 2.0, 0.0, 0.0])
    assert m.evaluate(19.0).speed == pytest.approx(10.0, abs=1e-12)
    assert m.evaluate(19.0).position[0] == pytest.approx(0.5 * 2.0 * 25.0 + 10.0 * 13.0, abs=1e-9)


def test_braking_step_level_and_timing():
    m = braking_step()  # -3 m/s² from 1 s for 4 s, from 80 km/h
    f = m.sample([0.5, 1.0, 4.999, 5.0]).specific_force[:, 0]
    np.testing.assert_array_equal(f, [0.0, -3.0, -3.0, 0.0])
    assert m.evaluate(10.0).speed == pytest.approx(80.0 / 3.6 - 12.0, abs=1e-12)


def test_trapezoid_ramps_at_the_documented_jerk():
    m = acceleration_trapezoid()  # 2 m/s² at 2 m/s³ (1 s ramps), 4 s hold, from 1 s
    f = m.sample([1.0, 1.5, 2.0, 4.0, 6.0, 6.5, 7.0, 8.0]).specific_force[:, 0]
    np.testing.assert_allclose(f, [0.0, 1.0, 2.0, 2.0, 2.0, 1.0, 0.0, 0.0], atol=1e-12)
    b = braking_trapezoid()  # -3 m/s² at 3 m/s³
    np.testing.assert_allclose(b.sample([1.5, 3.0, 5.5]).specific_force[:, 0], [-1.5, -3.0, -1.5], atol=1e-12)
    assert b.final_speed == pytest.approx(80.0 / 3.6 - 3.0 * 4.0)


@pytest.mark.parametrize("name", MANEUVER_NAMES)
def test_speed_change_is_the_integral_of_the_longitudinal_acceleration(name):
    m = make_maneuver(name)
    t = _times(m)
    s = m.sample(t)
    integral = np.trapezoid(s.specific_force[:, 0], t)
    assert s.speed[-1] - s.speed[0] == pytest.approx(integral, abs=2e-3)
    # and the distance the integral of the speed along the heading
    x = np.trapezoid(s.speed * np.cos(s.yaw), t)
    assert s.position[-1, 0] - s.position[0, 0] == pytest.approx(x, rel=1e-4, abs=1e-2)


def _lateral_check(m, t, s):
    """a_y = v r, and both agree with the path differentiated numerically in the world frame."""
    np.testing.assert_allclose(s.specific_force[:, 1], s.speed * s.angular_velocity[:, 2], rtol=1e-12)
    yaw_rate = np.gradient(s.yaw, t)
    np.testing.assert_allclose(yaw_rate[2:-2], s.angular_velocity[2:-2, 2], atol=2e-3)
    velocity = np.gradient(s.position, t, axis=0)
    acceleration = np.gradient(velocity, t, axis=0)
    lateral = -np.sin(s.yaw) * acceleration[:, 0] + np.cos(s.yaw) * acceleration[:, 1]
    np.testing.assert_allclose(lateral[5:-5], s.specific_force[5:-5, 1], atol=0.05)


def test_double_lane_change_gates_and_lateral_acceleration():
    m = double_lane_change()  # 60 km/h, 3.5 m
    t = _times(m)
    s = m.sample(t)
    x, y = s.position[:, 0], s.position[:, 1]
    starts = m.landmarks
    lengths = [length for length, _ in ISO_3888_1_SECTIONS]
    assert lengths == [15.0, 30.0, 25.0, 25.0, 15.0, 15.0]
    for section, (_, offset) in enumerate(ISO_3888_1_SECTIONS):
        if offset is None:
            continue
        inside = (x >= starts[section]) & (x <= starts[section + 1])
        assert inside.sum() > 100
        np.testing.assert_allclose(y[inside], offset, atol=1e-6)
    assert y[-1] == pytest.approx(0.0, abs=1e-9) and abs(s.yaw[-1]) < 1e-9
    assert np.all(s.speed == pytest.approx(60.0 / 3.6))
    _lateral_check(m, t, s)
    # peak lateral acceleration of the quintic lane change ≈ 5.77 h v² / L² (slope neglected)
    v = 60.0 / 3.6
    for section, length in ((1, 30.0), (3, 25.0)):
        inside = (x >= starts[section]) & (x <= starts[section + 1])
        peak = np.max(np.abs(s.specific_force[inside, 1]))
        assert peak == pytest.approx(10 / math.sqrt(3) * 3.5 * v**2 / length**2, rel=0.03)


def test_slalom_cones_and_period():
    m = slalom()  # 50 km/h, 18 m, 1 m, 8 cones
    v = 50.0 / 3.6
    t = _times(m)
    s = m.sample(t)
    _lateral_check(m, t, s)
    cone_y = np.interp(m.landmarks, s.position[:, 0], s.position[:, 1])
    np.testing.assert_allclose(cone_y, [(-1.0) ** i for i in range(8)], atol=1e-4)
    # zero crossings of the lateral acceleration between the cones: one per spacing / speed
    a_y = s.specific_force[:, 1]
    between = (s.position[:, 0] > m.landmarks[0]) & (s.position[:, 0] < m.landmarks[-1])
    index = np.nonzero(between[:-1] & (np.sign(a_y[:-1]) != np.sign(a_y[1:])))[0]
    crossings = t[index] - a_y[index] * DT / (a_y[index + 1] - a_y[index])
    # the speed is along the path, so a spacing takes its arc length ∫ √(1 + (A k sin kX)²) dX / v
    k = math.pi / 18.0
    arc = quad(lambda x: math.sqrt(1.0 + (k * math.sin(k * x)) ** 2), 0.0, 18.0)[0]
    assert arc == pytest.approx(18.0 * 1.0076, rel=1e-4)
    np.testing.assert_allclose(np.diff(crossings), arc / v, rtol=1e-5)
    np.testing.assert_allclose(np.diff(crossings), 18.0 / v, rtol=0.008)
    assert len(crossings) == 7
    # lateral acceleration at a cone: amplitude (π v / spacing)²
    at_cones = np.interp(m.landmarks[2:-2], s.position[:, 0], np.abs(a_y))
    np.testing.assert_allclose(at_cones, (math.pi * v / 18.0) ** 2, rtol=0.03)


def test_random_drive_reproducible_and_bounded():
    a, b, c = random_drive(seed=3), random_drive(seed=3), random_drive(seed=4)
    t = np.arange(0.0, a.duration, 0.01)
    sa, sb, sc = a.sample(t), b.sample(t), c.sample(t)
    np.testing.assert_array_equal(sa.specific_force, sb.specific_force)
    np.testing.assert_array_equal(sa.position, sb.position)
    assert not np.allclose(sa.specific_force, sc.specific_force)
    peaks = []
    for seed in range(10):
        m = random_drive(seed=seed)
        s = m.sample(t)
        peak = np.max(np.abs(s.specific_force[:, :2]), axis=0)
        assert peak[0] <= 3.0 and peak[1] <= 6.0
        assert np.all(np.abs(s.speed - 15.0) <= 5.0)
        np.testing.assert_allclose(s.specific_force[:, 1], s.speed * s.angular_velocity[:, 2], rtol=1e-12)
        peaks.append(peak)
    # the drives use their range: over ten seeds, peaks of 0.5-1.7 m/s² and 2.1-3.9 m/s²
    peaks = np.array(peaks)
    assert np.all(peaks.min(axis=0) > [0.4, 1.5]) and np.all(peaks.max(axis=0) > [1.5, 3.0])


@pytest.mark.parametrize("name", list(MANEUVER_NAMES))
def test_the_cueing_task_reads_each_control_step_as_the_maneuver_evaluates_it(name):
    """The task's block table (the maneuver's vectorised sample) gives each control step's
    signals as ``evaluate`` does, across block ends, and a time between steps is evaluated alone."""
    task = MotionCueingTask(0.01, name)
    task.begin_episode({}, np.random.default_rng(1))
    for time in [k * 0.01 for k in (0, 1, 255, 256, 257, 1000, 2999)] + [0.123456, 3.0e-3]:
        force, rate = task.vehicle_at(time)
        motion = task.maneuver.evaluate(time)
        np.testing.assert_allclose(force, motion.specific_force, rtol=1e-13, atol=1e-13)
        np.testing.assert_allclose(rate, motion.angular_velocity, rtol=1e-13, atol=1e-13)
