"""Joint-space references for the arm envs: set points, quintic point-to-point moves, sines.

Every reference gives the desired joint angles q_d (rad), rates q̇_d (rad/s) and accelerations
q̈_d (rad/s²) at a time t >= 0 through :meth:`JointReference.evaluate`.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from stewart_gym.validation import ConfigurationError

FloatArray = np.ndarray

#: names accepted by :func:`make_joint_reference`
JOINT_REFERENCE_NAMES: tuple[str, ...] = ("regulation", "quintic", "sine", "random")

#: Seed 004 Table 2: θ1 = θ2 = θ3 = 0.5 rad (the wrist stays at 0), reached from qz.
TABLE2_SET_POINT = np.array([0.5, 0.5, 0.5, 0.0, 0.0, 0.0])


def _vector(value: ArrayLike, name: str) -> FloatArray:
    array = np.asarray(value, dtype=float)
    if array.shape != (6,) or not np.all(np.isfinite(array)):
        raise ConfigurationError(f"{name} must be 6 finite values, got {value!r}")
    return array.copy()


class JointReference(ABC):
    """A desired joint motion."""

    name: str = ""

    @abstractmethod
    def evaluate(self, t: float) -> tuple[FloatArray, FloatArray, FloatArray]:
        """``(q_d, qd_d, qdd_d)`` at time ``t`` (s)."""


@dataclass(frozen=True)
class SetPoint(JointReference):
    """A constant target: regulation (the arm starts wherever the env puts it)."""

    target: tuple[float, ...]
    name: str = "regulation"

    def __post_init__(self) -> None:
        _vector(self.target, "target")

    def evaluate(self, t: float) -> tuple[FloatArray, FloatArray, FloatArray]:
        return np.array(self.target, dtype=float), np.zeros(6), np.zeros(6)


@dataclass(frozen=True)
class QuinticMove(JointReference):
    """Rest-to-rest move from ``start`` to ``goal`` along the quintic ``10s³ - 15s⁴ + 6s⁵``,
    beginning at ``t0`` and lasting ``duration`` s; holds ``start`` before and ``goal`` after."""

    start: tuple[float, ...]
    goal: tuple[float, ...]
    t0: float = 0.5
    duration: float = 2.0
    name: str = "quintic"

    def __post_init__(self) -> None:
        _vector(self.start, "start")
        _vector(self.goal, "goal")
        if not (math.isfinite(self.duration) and self.duration > 0):
            raise ConfigurationError(f"duration must be > 0 s, got {self.duration}")
        if not (math.isfinite(self.t0) and self.t0 >= 0):
            raise ConfigurationError(f"t0 must be >= 0 s, got {self.t0}")

    def evaluate(self, t: float) -> tuple[FloatArray, FloatArray, FloatArray]:
        start, goal = np.array(self.start, dtype=float), np.array(self.goal, dtype=float)
        s = min(max((t - self.t0) / self.duration, 0.0), 1.0)
        inside = 0.0 < s < 1.0
        p = s**3 * (10 - 15 * s + 6 * s * s)
        dp = 30 * s * s * (1 - s) ** 2 / self.duration if inside else 0.0
        ddp = 60 * s * (1 - s) * (1 - 2 * s) / self.duration**2 if inside else 0.0
        delta = goal - start
        return start + p * delta, dp * delta, ddp * delta


@dataclass(frozen=True)
class JointSines(JointReference):
    """``q_d = center + amplitude · sin(2π f t)`` per joint."""

    center: tuple[float, ...]
    amplitude: tuple[float, ...]
    frequency: tuple[float, ...]
    name: str = "sine"

    def __post_init__(self) -> None:
        for field_name in ("center", "amplitude", "frequency"):
            _vector(getattr(self, field_name), field_name)

    def evaluate(self, t: float) -> tuple[FloatArray, FloatArray, FloatArray]:
        c, a = np.array(self.center, dtype=float), np.array(self.amplitude, dtype=float)
        w = 2 * math.pi * np.array(self.frequency, dtype=float)
        s, co = np.sin(w * t), np.cos(w * t)
        return c + a * s, a * w * co, -a * w * w * s


def default_sines() -> JointSines:
    """Multi-joint sines about qz, well inside the joint limits: 0.3 rad on the arm joints and
    0.5 rad on the wrist, 0.25-0.5 Hz (peak rates 0.5-1.6 rad/s)."""
    return JointSines(
        center=(0.0,) * 6,
        amplitude=(0.3, 0.3, 0.3, 0.5, 0.5, 0.5),
        frequency=(0.25, 0.3, 0.35, 0.4, 0.45, 0.5),
    )


def random_move(
    home: FloatArray, limits: FloatArray, rng: np.random.Generator, span: float = 0.6
) -> QuinticMove:
    """A seeded random quintic move: from a start uniform within 0.3 rad of ``home`` to a target
    uniform within ``span`` rad of that start, both kept 0.2 rad inside the joint limits, beginning
    at 0.2-0.8 s and lasting 1-2 s."""
    home = _vector(home, "home")
    start = np.clip(home + rng.uniform(-0.3, 0.3, 6), limits[:, 0] + 0.2, limits[:, 1] - 0.2)
    low = np.maximum(start - span, limits[:, 0] + 0.2)
    high = np.minimum(start + span, limits[:, 1] - 0.2)
    goal = rng.uniform(low, high)
    return QuinticMove(tuple(start), tuple(goal), float(rng.uniform(0.2, 0.8)), float(rng.uniform(1.0, 2.0)))


def make_joint_reference(
    name: str, start: FloatArray, limits: FloatArray, rng: np.random.Generator | None = None
) -> JointReference:
    """A named reference from the arm's start configuration ``start`` (rad).

    ``regulation``: seed 004 Table 2 set point; ``quintic``: from ``start`` to the Table 2 set point
    (wrist to 0.3 rad) in 2 s from t = 0.5 s; ``sine``: :func:`default_sines`; ``random``:
    :func:`random_move` around ``start``, drawn from ``rng``.
    """
    if name == "regulation":
        return SetPoint(tuple(TABLE2_SET_POINT))
    if name == "quintic":
        goal = TABLE2_SET_POINT + np.array([0.0, 0.0, 0.0, 0.3, 0.3, 0.3])
        return QuinticMove(tuple(_vector(start, "start")), tuple(goal))
    if name == "sine":
        return default_sines()
    if name == "random":
        if rng is None:
            raise ConfigurationError("reference 'random' needs a random generator")
        return random_move(start, np.asarray(limits, dtype=float), rng)
    raise ConfigurationError(f"reference must be one of {', '.join(JOINT_REFERENCE_NAMES)}; got {name!r}")
