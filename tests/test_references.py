"""Tests of the pose references: analytic derivatives, shapes of the motions, seeding, errors."""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable

import numpy as np
import pytest

from stewart_gym.models.rotations import rpy_to_matrix
from stewart_gym.tasks.references import (
    AXES,
    REFERENCE_NAMES,
    CircleReference,
    PoseReference,
    PoseSample,
    QuinticReference,
    RandomReference,
    RotationReference,
    SineReference,
    StepReference,
    make_reference,
)

HOME = np.array([0.1, -0.2, 1.05])

# Times for the derivative checks, away from the breakpoints (0, ramp ends, step, quintic ends).
TIMES = np.linspace(0.0371, 7.93, 23)


def _references() -> dict[str, PoseReference]:
    return {
        "step": StepReference(HOME, (0.05, 0.0, 0.05), (0.0, math.radians(3.0), 0.0), 0.5),
        **{
            f"sine-{axis}": SineReference(HOME, axis, 0.05 if i < 3 else 0.1, 0.7, phase=0.3)
            for i, axis in enumerate(AXES)
        },
        "circle": CircleReference(HOME, radius=0.1, period=4.0, ramp_time=1.0, heave_amplitude=0.04),
        "rotation": RotationReference(
            HOME, (math.radians(8.0), math.radians(6.0), math.radians(10.0)), (0.3, 0.2, 0.45)
        ),
        "quintic": QuinticReference(HOME, (0.05, -0.03, 0.08), (0.05, -0.08, 0.1), 2.0, 0.3),
        "random": RandomReference(HOME, np.random.default_rng(7), max_translation=0.1),
    }


REFERENCES = _references()


def _vee(skew_matrix: np.ndarray) -> np.ndarray:
    antisymmetric = 0.5 * (skew_matrix - skew_matrix.T)
    return np.array([antisymmetric[2, 1], antisymmetric[0, 2], antisymmetric[1, 0]])


def _central_difference(f: Callable[[float], np.ndarray], t: float, h: float) -> np.ndarray:
    return (f(t + h) - f(t - h)) / (2.0 * h)


def _field(reference: PoseReference, name: str) -> Callable[[float], np.ndarray]:
    return lambda t: getattr(reference.evaluate(t), name)


# ---------------------------------------------------------------------------------------------
# Analytic derivatives against finite differences, for every reference type
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("key", list(REFERENCES))
@pytest.mark.parametrize(
    ("value", "rate"),
    [
        ("position", "velocity"),
        ("velocity", "acceleration"),
        ("rpy", "rpy_rate"),
        ("rpy_rate", "rpy_acceleration"),
        ("angular_velocity", "angular_acceleration"),
    ],
)
def test_first_derivatives_match_central_differences(key: str, value: str, rate: str) -> None:
    reference = REFERENCES[key]
    for t in TIMES:
        numeric = _central_difference(_field(reference, value), t, 1e-5)
        np.testing.assert_allclose(getattr(reference.evaluate(t), rate), numeric, atol=1e-8)


@pytest.mark.parametrize("key", list(REFERENCES))
@pytest.mark.parametrize(
    ("value", "acceleration"), [("position", "acceleration"), ("rpy", "rpy_acceleration")]
)
def test_second_derivatives_match_second_differences(key: str, value: str, acceleration: str) -> None:
    reference = REFERENCES[key]
    h = 1e-4
    for t in TIMES:
        f = _field(reference, value)
        numeric = (f(t + h) - 2.0 * f(t) + f(t - h)) / h**2
        np.testing.assert_allclose(getattr(reference.evaluate(t), acceleration), numeric, atol=1e-6)


@pytest.mark.parametrize("key", list(REFERENCES))
def test_angular_velocity_matches_rotation_matrix_derivative(key: str) -> None:
    reference = REFERENCES[key]
    for t in TIMES:
        rotation_rate = _central_difference(_field(reference, "rotation"), t, 1e-5)
        omega = _vee(rotation_rate @ reference.evaluate(t).rotation.T)
        np.testing.assert_allclose(reference.evaluate(t).angular_velocity, omega, atol=1e-8)


@pytest.mark.parametrize("key", list(REFERENCES))
def test_sample_fields_are_consistent_float_arrays(key: str) -> None:
    sample = REFERENCES[key].evaluate(1.7)
    for field in dataclasses.fields(PoseSample):
        array = getattr(sample, field.name)
        assert array.dtype == np.float64
        assert array.shape == ((3, 3) if field.name == "rotation" else (3,))
    np.testing.assert_allclose(sample.rotation, rpy_to_matrix(*sample.rpy), atol=1e-15)
    with pytest.raises(dataclasses.FrozenInstanceError):
        sample.position = np.zeros(3)  # type: ignore[misc]


@pytest.mark.parametrize("key", list(REFERENCES))
def test_evaluate_does_not_mutate_the_reference(key: str) -> None:
    reference = REFERENCES[key]
    first = reference.evaluate(2.2)
    first.position[:] = 99.0
    first.rpy[:] = 99.0
    second = reference.evaluate(2.2)
    assert np.all(second.position < 50.0) and np.all(second.rpy < 50.0)


# ---------------------------------------------------------------------------------------------
# Step, sine, quintic
# ---------------------------------------------------------------------------------------------


def test_step_is_home_before_and_offset_after_the_step() -> None:
    reference = StepReference(HOME, (0.05, 0.0, 0.05), (0.0, 0.05, 0.0), step_time=0.5)
    before, after = reference.evaluate(0.49), reference.evaluate(0.5)
    np.testing.assert_array_equal(before.position, HOME)
    np.testing.assert_array_equal(before.rotation, np.eye(3))
    np.testing.assert_allclose(after.position, HOME + [0.05, 0.0, 0.05])
    np.testing.assert_allclose(after.rotation, rpy_to_matrix(0.0, 0.05, 0.0))
    for sample in (before, after):
        for name in ("velocity", "acceleration", "rpy_rate", "angular_acceleration"):
            np.testing.assert_array_equal(getattr(sample, name), np.zeros(3))


@pytest.mark.parametrize("axis", AXES)
def test_sine_moves_only_its_axis(axis: str) -> None:
    reference = SineReference(HOME, axis, amplitude=0.04, frequency_hz=0.5)

    def pose(t: float) -> np.ndarray:
        sample = reference.evaluate(t)
        return np.concatenate((sample.position - HOME, sample.rpy))

    np.testing.assert_allclose(pose(0.0), np.zeros(6), atol=1e-15)
    expected = np.zeros(6)
    expected[AXES.index(axis)] = 0.04  # peak at a quarter period
    np.testing.assert_allclose(pose(0.5), expected, atol=1e-15)


def test_quintic_moves_between_rest_poses() -> None:
    offset, rpy = np.array([0.05, -0.03, 0.08]), np.array([0.05, -0.08, 0.1])
    reference = QuinticReference(HOME, offset, rpy, duration=2.0, start_time=0.3)
    start, middle, end = reference.evaluate(0.3), reference.evaluate(1.3), reference.evaluate(2.3)
    np.testing.assert_allclose(start.position, HOME)
    np.testing.assert_allclose(middle.position, HOME + 0.5 * offset)
    np.testing.assert_allclose(end.position, HOME + offset)
    np.testing.assert_allclose(end.rpy, rpy)
    for sample in (start, end, reference.evaluate(-1.0), reference.evaluate(9.0)):
        for name in ("velocity", "acceleration", "rpy_rate", "rpy_acceleration"):
            np.testing.assert_allclose(getattr(sample, name), np.zeros(3), atol=1e-15)


# ---------------------------------------------------------------------------------------------
# Circle (seed 001 Fig. 3.5, design equivalent)
# ---------------------------------------------------------------------------------------------


def test_circle_starts_at_home_at_rest() -> None:
    reference = CircleReference(HOME, radius=0.1, period=4.0, ramp_time=1.0, heave_amplitude=0.04)
    for t in (-0.5, 0.0):
        sample = reference.evaluate(t)
        np.testing.assert_array_equal(sample.position, HOME)
        np.testing.assert_array_equal(sample.velocity, np.zeros(3))
        np.testing.assert_array_equal(sample.acceleration, np.zeros(3))
        np.testing.assert_array_equal(sample.rotation, np.eye(3))


def test_translation_only_shortcut_matches_the_rotation_algebra() -> None:
    """The circle skips the roll-pitch-yaw algebra (``rotates = False``); the full algebra on the
    same zero angles gives the same sample."""

    class RotatingCircle(CircleReference):
        rotates = True

    args = (HOME, 0.1, 4.0, 1.0, 0.04)
    short, full = CircleReference(*args), RotatingCircle(*args)
    for t in (0.0, 0.4, 1.0, 2.7, 9.1):
        a, b = short.evaluate(t), full.evaluate(t)
        for field in dataclasses.fields(a):
            np.testing.assert_array_equal(getattr(a, field.name), getattr(b, field.name), err_msg=field.name)


def test_circle_stays_on_its_circle_with_the_right_period() -> None:
    radius, period = 0.1, 4.0
    reference = CircleReference(HOME, radius=radius, period=period, ramp_time=1.0)
    centre = HOME[:2] + [0.0, radius]
    for t in np.linspace(0.0, 20.0, 401):
        sample = reference.evaluate(t)
        assert np.linalg.norm(sample.position[:2] - centre) == pytest.approx(radius, abs=1e-12)
        assert sample.position[2] == HOME[2]
    for t in np.linspace(1.0, 9.0, 33):  # steady part: periodic, constant speed
        later = reference.evaluate(t + period)
        np.testing.assert_allclose(later.position, reference.evaluate(t).position, atol=1e-12)
        speed = np.linalg.norm(reference.evaluate(t).velocity)
        assert speed == pytest.approx(2.0 * math.pi * radius / period, rel=1e-12)
    # One steady revolution covers the whole circle.
    xy = np.array([reference.evaluate(t).position[:2] for t in np.linspace(2.0, 6.0, 801)])
    np.testing.assert_allclose(xy.min(axis=0), HOME[:2] + [-radius, 0.0], atol=1e-5)
    np.testing.assert_allclose(xy.max(axis=0), HOME[:2] + [radius, 2.0 * radius], atol=1e-5)


def test_circle_speed_ramps_smoothly() -> None:
    reference = CircleReference(HOME, radius=0.1, period=4.0, ramp_time=1.0)
    speeds = [np.linalg.norm(reference.evaluate(t).velocity) for t in np.linspace(0.0, 1.0, 51)]
    assert np.all(np.diff(speeds) >= 0.0)
    assert speeds[-1] == pytest.approx(2.0 * math.pi * 0.1 / 4.0)
    # theta is the integral of the rate: half the ramp time is lost to the ramp.
    assert reference.angle(3.0)[0] == pytest.approx(2.0 * math.pi / 4.0 * 2.5)


def test_circle_heave_spans_its_amplitude() -> None:
    reference = CircleReference(HOME, radius=0.1, period=4.0, ramp_time=0.0, heave_amplitude=0.04)
    z = np.array([reference.evaluate(t).position[2] for t in np.linspace(0.0, 4.0, 401)])
    assert z.min() == pytest.approx(HOME[2])
    assert z.max() == pytest.approx(HOME[2] + 0.04)


# ---------------------------------------------------------------------------------------------
# Rotation (seed 001 Fig. 3.6, design equivalent)
# ---------------------------------------------------------------------------------------------


def test_rotation_starts_at_identity_at_rest() -> None:
    reference = RotationReference(HOME)
    for t in (-1.0, 0.0):
        sample = reference.evaluate(t)
        np.testing.assert_array_equal(sample.rotation, np.eye(3))
        np.testing.assert_array_equal(sample.rpy_rate, np.zeros(3))
        np.testing.assert_array_equal(sample.angular_velocity, np.zeros(3))
        np.testing.assert_array_equal(sample.angular_acceleration, np.zeros(3))
        np.testing.assert_array_equal(sample.position, HOME)


def test_rotation_follows_the_sines_after_the_ramp() -> None:
    amplitudes, frequencies = np.radians([5.0, 4.0, 3.0]), np.array([0.25, 0.2, 0.15])
    reference = RotationReference(HOME, amplitudes, frequencies, ramp_time=1.0)
    for t in np.linspace(1.0, 12.0, 45):
        expected = amplitudes * np.sin(2.0 * math.pi * frequencies * t)
        np.testing.assert_allclose(reference.evaluate(t).rpy, expected, atol=1e-15)
    for t in np.linspace(0.0, 1.0, 21):
        assert np.all(np.abs(reference.evaluate(t).rpy) <= amplitudes)


# ---------------------------------------------------------------------------------------------
# Random
# ---------------------------------------------------------------------------------------------


def _trajectory(reference: PoseReference, times: np.ndarray) -> np.ndarray:
    samples = [reference.evaluate(t) for t in times]
    return np.array([np.concatenate((s.position, s.rpy, s.velocity, s.rpy_rate)) for s in samples])


def test_random_is_reproducible_from_its_seed() -> None:
    times = np.linspace(0.0, 10.0, 101)
    first = _trajectory(RandomReference(HOME, np.random.default_rng(123)), times)
    again = _trajectory(RandomReference(HOME, np.random.default_rng(123)), times)
    other = _trajectory(RandomReference(HOME, np.random.default_rng(124)), times)
    np.testing.assert_array_equal(first, again)
    assert np.max(np.abs(first - other)) > 1e-3


def test_random_draws_from_the_given_generator_only_at_construction() -> None:
    rng = np.random.default_rng(9)
    untouched = np.random.default_rng(9).bit_generator.state
    reference = RandomReference(HOME, rng)
    drawn = rng.bit_generator.state
    assert drawn != untouched
    reference.evaluate(3.0)
    assert rng.bit_generator.state == drawn


@pytest.mark.parametrize("seed", range(5))
def test_random_stays_within_bounds_and_starts_at_home(seed: int) -> None:
    max_translation, max_rotation = 0.08, math.radians(6.0)
    reference = RandomReference(
        HOME, np.random.default_rng(seed), max_translation, max_rotation, n_components=4
    )
    assert np.all(reference.bounds <= np.repeat([max_translation, max_rotation], 3) + 1e-15)
    trajectory = _trajectory(reference, np.arange(0.0, 60.0, 0.01))
    assert np.all(np.abs(trajectory[:, :3] - HOME) <= max_translation)
    assert np.all(np.abs(trajectory[:, 3:6]) <= max_rotation)
    # Uses a good part of its range, not a degenerate near-zero motion.
    assert np.all(np.ptp(trajectory[:, :3], axis=0) > 0.2 * max_translation)
    start = reference.evaluate(0.0)
    np.testing.assert_array_equal(start.position, HOME)
    np.testing.assert_array_equal(start.velocity, np.zeros(3))
    np.testing.assert_array_equal(start.rpy_rate, np.zeros(3))


# ---------------------------------------------------------------------------------------------
# Factory
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("name", REFERENCE_NAMES)
def test_make_reference_builds_every_name(name: str) -> None:
    reference = make_reference(name, HOME, rng=np.random.default_rng(0))
    assert reference.name == name
    np.testing.assert_array_equal(reference.home_position, HOME)
    sample = reference.evaluate(2.5)
    assert np.all(np.abs(sample.position - HOME) <= 0.25)  # within the leg stroke
    assert np.all(np.abs(sample.rpy) <= math.radians(10.0))


def test_make_reference_defaults() -> None:
    step = make_reference("step", HOME)
    assert isinstance(step, StepReference)
    np.testing.assert_allclose(step.position_offset, [0.05, 0.0, 0.05])
    np.testing.assert_allclose(step.rpy_offset, [0.0, math.radians(3.0), 0.0])
    sine = make_reference("sine", HOME)
    assert isinstance(sine, SineReference)
    assert (sine.axis, sine.amplitude, sine.frequency_hz) == ("z", 0.05, 0.5)
    circle = make_reference("circle", HOME)
    assert isinstance(circle, CircleReference)
    assert (circle.radius, circle.period) == (0.1, 4.0)
    rotation = make_reference("rotation", HOME)
    assert isinstance(rotation, RotationReference)
    np.testing.assert_allclose(rotation.amplitudes_rad, np.radians([5.0, 5.0, 5.0]))
    np.testing.assert_allclose(rotation.frequencies_hz, [0.25, 0.2, 0.15])


def test_make_reference_keyword_overrides() -> None:
    sine = make_reference("sine", HOME, axis="pitch", amplitude=0.02)
    assert isinstance(sine, SineReference)
    assert (sine.axis, sine.amplitude, sine.frequency_hz) == ("pitch", 0.02, 0.5)


def test_make_reference_random_needs_rng() -> None:
    with pytest.raises(ValueError, match="rng"):
        make_reference("random", HOME)


def test_make_reference_unknown_name_lists_valid_names() -> None:
    with pytest.raises(ValueError, match="valid names") as info:
        make_reference("helix", HOME)
    for name in REFERENCE_NAMES:
        assert name in str(info.value)


# ---------------------------------------------------------------------------------------------
# Parameter validation
# ---------------------------------------------------------------------------------------------

RNG = np.random.default_rng(0)
INVALID: list[tuple[str, Callable[[], object]]] = [
    ("home_position", lambda: StepReference((0.0, 1.0))),
    ("home_position", lambda: CircleReference((0.0, math.nan, 1.0))),
    ("position_offset", lambda: StepReference(HOME, position_offset=(0.0, math.inf, 0.0))),
    ("step_time", lambda: StepReference(HOME, step_time=math.nan)),
    ("axis", lambda: SineReference(HOME, "w", 0.01, 1.0)),
    ("amplitude", lambda: SineReference(HOME, "x", math.nan, 1.0)),
    ("frequency_hz", lambda: SineReference(HOME, "x", 0.01, 0.0)),
    ("phase", lambda: SineReference(HOME, "x", 0.01, 1.0, phase=math.inf)),
    ("radius", lambda: CircleReference(HOME, radius=-0.1)),
    ("period", lambda: CircleReference(HOME, period=0.0)),
    ("ramp_time", lambda: CircleReference(HOME, ramp_time=-1.0)),
    ("heave_amplitude", lambda: CircleReference(HOME, heave_amplitude=math.nan)),
    ("amplitudes_rad", lambda: RotationReference(HOME, amplitudes_rad=(0.1, 0.1))),
    ("frequencies_hz", lambda: RotationReference(HOME, frequencies_hz=(0.1, 0.0, 0.1))),
    ("ramp_time", lambda: RotationReference(HOME, ramp_time=math.inf)),
    ("rpy_offset", lambda: QuinticReference(HOME, (0.0, 0.0, 0.0), (0.0, math.nan, 0.0), 1.0)),
    ("duration", lambda: QuinticReference(HOME, (0.0, 0.0, 0.1), (0.0, 0.0, 0.0), 0.0)),
    ("start_time", lambda: QuinticReference(HOME, (0, 0, 0.1), (0, 0, 0), 1.0, math.nan)),
    ("rng", lambda: RandomReference(HOME, 42)),  # type: ignore[arg-type]
    ("max_translation", lambda: RandomReference(HOME, RNG, max_translation=-0.1)),
    ("max_rotation", lambda: RandomReference(HOME, RNG, max_rotation=math.inf)),
    ("n_components", lambda: RandomReference(HOME, RNG, n_components=0)),
    ("n_components", lambda: RandomReference(HOME, RNG, n_components=2.5)),  # type: ignore[arg-type]
    ("max_frequency_hz", lambda: RandomReference(HOME, RNG, max_frequency_hz=0.0)),
    ("ramp_time", lambda: RandomReference(HOME, RNG, ramp_time=0.0)),
    ("t", lambda: CircleReference(HOME).evaluate(math.nan)),
]


@pytest.mark.parametrize(("parameter", "build"), INVALID, ids=[p for p, _ in INVALID])
def test_invalid_parameters_raise_naming_the_parameter(parameter: str, build: Callable[[], object]) -> None:
    with pytest.raises(ValueError, match=rf"^{parameter}\b"):
        build()
