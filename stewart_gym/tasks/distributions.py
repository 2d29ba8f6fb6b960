"""The task distributions of the benchmark protocol: each episode's task drawn from a declared
range, so that every seed is another episode (:mod:`stewart_gym.protocols` draws the scenario's
magnitudes beside it).

Each function returns the reset options of one episode (reference, excitation or maneuver
objects, which the tasks take as options) drawn from ``rng``, for a split:

- ``"test"``: the distribution the tables are judged on;
- ``"training"``: the one agents train on, the same families over wider ranges (so that a
  test task lies inside what training covered), drawn from another random stream
  (:func:`stewart_gym.protocols.task_rng`).

The ranges, per family (``U(a, b)``: uniform; sizes are multiples of the env's own default, so
one declaration fits the motion-simulator platform and the hobby-servo one alike):

==========  ==============================================  =============================
family      test                                            training
==========  ==============================================  =============================
pose        sine (axis x, y or z), circle, rotation or      the same and the step, sizes
            random multi-sine, equally likely; size         U(0.3, 1.1), rates U(0.6, 1.6)
            U(0.5, 1) x default, rates U(0.7, 1.4) x
            default
joint       a random quintic move (span U(0.3, 0.8) rad)    span U(0.2, 0.9) rad; sines
            or multi-joint sines (amplitudes U(0.5, 1) x    U(0.3, 1.1), U(0.6, 1.5)
            default, frequencies U(0.7, 1.4) x default)
isolation   broadband random excitation, rms U(0.5, 1.5)    rms U(0.3, 1.8), or a sine of
            x the level, fresh phases, on x, y, z or xyz    5-100 Hz at that level
cueing      any maneuver, its acceleration or offset        U(0.4, 1.4); the random drive
            U(0.6, 1.2) x default; the random drive a       on another seed stream
            fresh seed
==========  ==============================================  =============================
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from stewart_gym.tasks.excitation import make_excitation
from stewart_gym.tasks.joint_references import JointSines, default_sines, random_move
from stewart_gym.tasks.maneuvers import MANEUVERS
from stewart_gym.tasks.references import (
    CircleReference,
    PoseReference,
    RandomReference,
    RotationReference,
    SineReference,
    StepReference,
    make_reference,
)
from stewart_gym.validation import one_of

__all__ = ["SPLITS", "cueing_options", "isolation_options", "joint_options", "pose_options"]

#: the two distributions a task declares
SPLITS = ("test", "training")

#: per split: (size range, rate range) as multiples of the default
_POSE_RANGES = {"test": ((0.5, 1.0), (0.7, 1.4)), "training": ((0.3, 1.1), (0.6, 1.6))}


def _split(split: str) -> str:
    return one_of("split", split, SPLITS)


def pose_options(
    home: np.ndarray,
    sizes: Mapping[str, Mapping[str, Any]],
    names: tuple[str, ...],
    rng: np.random.Generator,
    split: str,
) -> dict[str, Any]:
    """A pose reference of the split's families (those of ``names``), sized about the env's
    defaults (``sizes``: its overrides of :func:`make_reference`'s defaults)."""
    size_range, rate_range = _POSE_RANGES[_split(split)]
    families: list[str] = [name for name in ("sine", "circle", "rotation", "random") if name in names]
    if split == "training" and "step" in names:
        families.append("step")
    family = families[int(rng.integers(len(families)))]
    size, rate = rng.uniform(*size_range), rng.uniform(*rate_range)
    default = make_reference(family, home, rng=np.random.default_rng(0), **sizes.get(family, {}))
    reference: PoseReference
    if isinstance(default, SineReference):
        axis = ("x", "y", "z")[int(rng.integers(3))]
        amplitude = default.amplitude if default.axis in ("x", "y", "z") else 0.05
        reference = SineReference(home, axis, size * amplitude, rate * default.frequency_hz)
    elif isinstance(default, CircleReference):
        radius, heave = size * default.radius, size * default.heave_amplitude
        reference = CircleReference(home, radius, default.period / rate, default.ramp_time, heave)
    elif isinstance(default, RotationReference):
        amplitudes = rng.uniform(*size_range, 3) * np.asarray(default.amplitudes_rad)
        frequencies = rng.uniform(*rate_range, 3) * np.asarray(default.frequencies_hz)
        reference = RotationReference(home, tuple(amplitudes), tuple(frequencies), default.ramp_time)
    elif isinstance(default, RandomReference):
        reference = RandomReference(
            home,
            rng,
            max_translation=size * default.max_translation,
            max_rotation=size * default.max_rotation,
            n_components=default.n_components,
            max_frequency_hz=rate * default.max_frequency_hz,
            ramp_time=default.ramp_time,
        )
    else:
        assert isinstance(default, StepReference)
        reference = StepReference(
            home,
            position_offset=size * rng.choice([-1.0, 1.0], 3) * np.abs(default.position_offset),
            rpy_offset=size * rng.choice([-1.0, 1.0], 3) * np.abs(default.rpy_offset),
            step_time=default.step_time,
        )
    return {"reference": reference}


def joint_options(
    home: np.ndarray, limits: np.ndarray, rng: np.random.Generator, split: str
) -> dict[str, Any]:
    """A joint trajectory: a random quintic move about ``home`` or multi-joint sines."""
    test = _split(split) == "test"
    if rng.uniform() < 0.5:
        span = rng.uniform(0.3, 0.8) if test else rng.uniform(0.2, 0.9)
        return {"reference": random_move(home, limits, rng, span=span)}
    base = default_sines()
    size, rate = ((0.5, 1.0), (0.7, 1.4)) if test else ((0.3, 1.1), (0.6, 1.5))
    amplitude = rng.uniform(*size, 6) * np.asarray(base.amplitude)
    frequency = rng.uniform(*rate, 6) * np.asarray(base.frequency)
    return {"reference": JointSines(base.center, tuple(amplitude), tuple(frequency))}


def isolation_options(level: float, rng: np.random.Generator, split: str) -> dict[str, Any]:
    """A base excitation: broadband random at a drawn level along a drawn axis (training also
    single sines)."""
    test = _split(split) == "test"
    axis = ("x", "y", "z", "xyz")[int(rng.integers(4))]
    scale = rng.uniform(0.5, 1.5) if test else rng.uniform(0.3, 1.8)
    if not test and rng.uniform() < 0.25:
        frequency = float(rng.uniform(5.0, 100.0))
        return {"excitation": make_excitation("sine", axis, amplitude=scale * level, frequency=frequency)}
    return {"excitation": make_excitation("random", axis, rng=rng, rms=scale * level)}


#: the keyword that sizes each maneuver (its acceleration, deceleration or lateral offset)
_MANEUVER_SIZE = {
    "acceleration_step": "acceleration",
    "braking_step": "deceleration",
    "acceleration_trapezoid": "acceleration",
    "braking_trapezoid": "deceleration",
    "double_lane_change": "offset",
    "slalom": "amplitude",
}
#: the defaults of those keywords (m/s² or m), as the maneuvers' signatures give them
_MANEUVER_DEFAULT = {
    "acceleration": 2.0,
    "deceleration": 3.0,
    "offset": 3.5,
    "amplitude": 1.0,
}


def cueing_options(rng: np.random.Generator, split: str) -> dict[str, Any]:
    """A vehicle maneuver: any of :data:`~stewart_gym.tasks.maneuvers.MANEUVERS`, sized about
    its default; the random drive on a fresh seed."""
    test = _split(split) == "test"
    names = list(MANEUVERS)
    name = names[int(rng.integers(len(names)))]
    if name == "random_drive":
        return {"maneuver": MANEUVERS[name](seed=int(rng.integers(2**31)))}
    keyword = _MANEUVER_SIZE[name]
    scale = rng.uniform(0.6, 1.2) if test else rng.uniform(0.4, 1.4)
    value = scale * _MANEUVER_DEFAULT[keyword]
    return {"maneuver": MANEUVERS[name](**{keyword: value})}
