"""Pose references for the moving platform, with analytic first and second derivatives.

Every reference is a smooth (or, for the step, piecewise constant) function of time that returns
the desired platform pose together with its velocity and acceleration, so that a controller can
use feed-forward terms without numerical differentiation. They are evaluated at the control rate
(100 Hz) inside an environment step and are therefore written with plain ``math``/``numpy``.

Conventions
-----------
- Positions are world-frame coordinates of the platform reference point, in metres. Each reference
  is an *offset* from its ``home_position``; the home orientation is the identity.
- Orientation is fixed-axis roll-pitch-yaw, ``R = Rz(yaw) Ry(pitch) Rx(roll)``
  (:func:`stewart_gym.models.rotations.rpy_to_matrix`), in radians.
- Angular velocity and acceleration are world-frame vectors,
  ``omega = E(rpy) rpy_dot`` and ``omega_dot = E rpy_ddot + E_dot rpy_dot``.

The circular and rotational references reproduce the *kind* of motion of seed 001 (Fig. 3.5 and
Fig. 3.6); the trajectory tables of that thesis (Table 3.4, Table 3.5) are missing from our copy,
so the shapes and numbers here are a design equivalent, not the thesis' values.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np
from numpy.typing import ArrayLike

from stewart_gym.models.rotations import (
    FloatArray,
    rpy_rate_matrix,
    rpy_rate_matrix_derivative,
    rpy_to_matrix,
)
from stewart_gym.validation import ConfigurationError, finite, non_negative, positive

__all__ = [
    "AXES",
    "REFERENCE_NAMES",
    "CircleReference",
    "PoseReference",
    "PoseSample",
    "QuinticReference",
    "RandomReference",
    "RotationReference",
    "SineReference",
    "StepReference",
    "make_reference",
]

AXES: tuple[str, ...] = ("x", "y", "z", "roll", "pitch", "yaw")
"""Names of the six pose coordinates, in the order translation then roll-pitch-yaw."""

REFERENCE_NAMES: tuple[str, ...] = ("step", "sine", "circle", "rotation", "random")
"""Names accepted by :func:`make_reference`."""

# (offset, rate, acceleration) of the translation and of roll-pitch-yaw, all relative to home.
_Motion = tuple[FloatArray, FloatArray, FloatArray, FloatArray, FloatArray, FloatArray]

_FIVE_DEG = math.radians(5.0)
_SIX_DEG = math.radians(6.0)


@dataclass(frozen=True)
class PoseSample:
    """Desired platform pose and its time derivatives at one instant.

    Attributes
    ----------
    position, velocity, acceleration : numpy.ndarray, shape (3,)
        World-frame position of the platform reference point (m) and its derivatives.
    rpy, rpy_rate, rpy_acceleration : numpy.ndarray, shape (3,)
        Fixed-axis roll, pitch, yaw (rad) and their first and second time derivatives.
    rotation : numpy.ndarray, shape (3, 3)
        ``Rz(yaw) Ry(pitch) Rx(roll)``, mapping platform (body) to world coordinates.
    angular_velocity : numpy.ndarray, shape (3,)
        World-frame angular velocity ``E(rpy) @ rpy_rate`` (rad/s).
    angular_acceleration : numpy.ndarray, shape (3,)
        World-frame angular acceleration ``E @ rpy_acceleration + E_dot @ rpy_rate`` (rad/s^2).
    """

    position: FloatArray
    velocity: FloatArray
    acceleration: FloatArray
    rpy: FloatArray
    rpy_rate: FloatArray
    rpy_acceleration: FloatArray
    rotation: FloatArray
    angular_velocity: FloatArray
    angular_acceleration: FloatArray


# ---------------------------------------------------------------------------------------------
# Validation and blending helpers
# ---------------------------------------------------------------------------------------------


def _vector3(value: ArrayLike, name: str) -> FloatArray:
    try:
        vector = np.array(value, dtype=float)
    except (TypeError, ValueError):
        raise ConfigurationError(f"{name} must be a sequence of 3 real numbers, got {value!r}") from None
    if vector.shape != (3,):
        raise ConfigurationError(f"{name} must have shape (3,), got shape {vector.shape}")
    if not np.all(np.isfinite(vector)):
        raise ConfigurationError(f"{name} must be finite, got {value!r}")
    return vector


def _smoothstep(u: float) -> tuple[float, float, float]:
    """Quintic smoothstep ``6u^5 - 15u^4 + 10u^3`` clamped to [0, 1], with d/du and d2/du2.

    Its first and second derivatives vanish at both ends, so a quantity blended with it starts and
    stops with zero rate and zero acceleration.
    """
    if u <= 0.0:
        return 0.0, 0.0, 0.0
    if u >= 1.0:
        return 1.0, 0.0, 0.0
    u2 = u * u
    value = u2 * u * (10.0 + u * (-15.0 + 6.0 * u))
    first = 30.0 * u2 * (1.0 - u) ** 2
    second = 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u)
    return value, first, second


def _envelope(t: float, ramp_time: float) -> tuple[float, float, float]:
    """Amplitude envelope rising smoothly from 0 at ``t = 0`` to 1 at ``t = ramp_time``.

    Returns the envelope and its first and second time derivatives; ``ramp_time = 0`` means no
    ramp (the envelope is 1 for ``t >= 0``).
    """
    if ramp_time == 0.0:
        return (1.0, 0.0, 0.0) if t >= 0.0 else (0.0, 0.0, 0.0)
    value, first, second = _smoothstep(t / ramp_time)
    return value, first / ramp_time, second / ramp_time**2


class _SineSum:
    """``s(t) * sum_j a_j sin(w_j t + phi_j)`` per coordinate, with its first two time derivatives.

    The parameter arrays are all of shape (k,) (one sine per coordinate) or all of shape (k, n)
    (``n`` sines summed per coordinate); ``s`` is :func:`_envelope` with the given ramp time.
    """

    def __init__(
        self, amplitudes: FloatArray, omegas: FloatArray, phases: FloatArray, ramp_time: float
    ) -> None:
        k = amplitudes.shape[0]
        a, w = amplitudes.reshape(k, -1), omegas.reshape(k, -1)
        self._omegas, self._phases = w.ravel(), phases.reshape(k, -1).ravel()
        self._ramp_time, self._size = ramp_time, k
        # The per-coordinate sums sum(a sin), sum(a w cos), -sum(a w^2 sin) as one matrix product
        # with [sin, cos]: this runs at the control rate, and reductions are slow on tiny arrays.
        n = a.shape[1]
        self._sums = np.zeros((3 * k, 2 * k * n))
        for j in range(k):
            columns = slice(j * n, (j + 1) * n)
            self._sums[j, columns] = a[j]
            self._sums[k + j, k * n + j * n : k * n + (j + 1) * n] = a[j] * w[j]
            self._sums[2 * k + j, columns] = -a[j] * w[j] ** 2

    def __call__(self, t: float) -> tuple[FloatArray, FloatArray, FloatArray]:
        s, s_dot, s_ddot = _envelope(t, self._ramp_time)
        if s == 0.0 and s_dot == 0.0 and s_ddot == 0.0:
            return np.zeros(self._size), np.zeros(self._size), np.zeros(self._size)
        angle = self._omegas * t + self._phases
        sums = self._sums @ np.concatenate((np.sin(angle), np.cos(angle)))
        k = self._size
        a_sin, aw_cos, minus_aw2_sin = sums[:k], sums[k : 2 * k], sums[2 * k :]
        if s == 1.0 and s_dot == 0.0 and s_ddot == 0.0:
            return a_sin, aw_cos, minus_aw2_sin
        value = s * a_sin
        rate = s_dot * a_sin + s * aw_cos
        acc = s_ddot * a_sin + 2.0 * s_dot * aw_cos + s * minus_aw2_sin
        return value, rate, acc


# ---------------------------------------------------------------------------------------------
# Base class
# ---------------------------------------------------------------------------------------------


class PoseReference(ABC):
    """A time-parametrised platform pose with analytic derivatives.

    Subclasses implement :meth:`_position_rpy`; :meth:`evaluate` adds the home position and derives
    the rotation matrix and the world-frame angular velocity and acceleration.

    Parameters
    ----------
    home_position : array_like, shape (3,)
        World-frame position of the home pose (identity orientation), in metres.

    Attributes
    ----------
    name : str
        Short name of the reference type (one of :data:`REFERENCE_NAMES`, or ``"quintic"``).
    home_position : numpy.ndarray, shape (3,)
        The home position.
    """

    name: ClassVar[str] = "reference"
    #: False for a reference that only translates (its roll, pitch and yaw stay zero): evaluate
    #: then skips the rotation algebra, which is most of its cost at the control rate
    rotates: ClassVar[bool] = True

    def __init__(self, home_position: ArrayLike) -> None:
        self.home_position = _vector3(home_position, "home_position")

    def evaluate(self, t: float) -> PoseSample:
        """Return the desired pose and its derivatives at time ``t`` (s).

        Parameters
        ----------
        t : float
            Time in seconds. Times before the start of the motion give the starting pose.

        Returns
        -------
        PoseSample
            Position, orientation and their first and second derivatives.
        """
        t = float(t)
        if not math.isfinite(t):
            raise ValueError(f"t must be finite, got {t!r}")
        offset, velocity, acceleration, rpy, rpy_rate, rpy_acc = self._position_rpy(t)
        if self.rotates:
            E = rpy_rate_matrix(rpy)
            rotation = rpy_to_matrix(rpy[0], rpy[1], rpy[2])
            angular_velocity = E @ rpy_rate
            angular_acceleration = E @ rpy_acc + rpy_rate_matrix_derivative(rpy, rpy_rate) @ rpy_rate
        else:
            rotation, angular_velocity, angular_acceleration = np.eye(3), np.zeros(3), np.zeros(3)
        return PoseSample(
            position=self.home_position + offset,
            velocity=velocity,
            acceleration=acceleration,
            rpy=rpy,
            rpy_rate=rpy_rate,
            rpy_acceleration=rpy_acc,
            rotation=rotation,
            angular_velocity=angular_velocity,
            angular_acceleration=angular_acceleration,
        )

    @abstractmethod
    def _position_rpy(self, t: float) -> _Motion:
        """Translation offset from home and roll-pitch-yaw, each with two time derivatives.

        Returns
        -------
        tuple of numpy.ndarray
            ``(offset, velocity, acceleration, rpy, rpy_rate, rpy_acceleration)``, each of shape
            (3,) and not shared with the reference's own state (they go into a
            :class:`PoseSample`).
        """

    def __repr__(self) -> str:
        return f"{type(self).__name__}(home_position={self.home_position.tolist()})"


# ---------------------------------------------------------------------------------------------
# Concrete references
# ---------------------------------------------------------------------------------------------


class StepReference(PoseReference):
    """Regulation step: home before ``step_time``, home plus a constant offset from then on.

    Parameters
    ----------
    home_position : array_like, shape (3,)
        Home position (m).
    position_offset : array_like, shape (3,), optional
        Translation of the target from home (m).
    rpy_offset : array_like, shape (3,), optional
        Roll, pitch, yaw of the target (rad).
    step_time : float, optional
        Time of the step (s). All derivatives are reported as zero, also at the step.
    """

    name: ClassVar[str] = "step"

    def __init__(
        self,
        home_position: ArrayLike,
        position_offset: ArrayLike = (0.0, 0.0, 0.0),
        rpy_offset: ArrayLike = (0.0, 0.0, 0.0),
        step_time: float = 0.0,
    ) -> None:
        super().__init__(home_position)
        self.position_offset = _vector3(position_offset, "position_offset")
        self.rpy_offset = _vector3(rpy_offset, "rpy_offset")
        self.step_time = finite("step_time", step_time)

    def _position_rpy(self, t: float) -> _Motion:
        after = t >= self.step_time
        offset = self.position_offset.copy() if after else np.zeros(3)
        rpy = self.rpy_offset.copy() if after else np.zeros(3)
        return offset, np.zeros(3), np.zeros(3), rpy, np.zeros(3), np.zeros(3)


class SineReference(PoseReference):
    """Single-axis sinusoid ``amplitude * sin(2 pi frequency_hz t + phase)`` about home.

    Parameters
    ----------
    home_position : array_like, shape (3,)
        Home position (m).
    axis : {"x", "y", "z", "roll", "pitch", "yaw"}
        The pose coordinate that moves.
    amplitude : float
        Amplitude, in metres for a translation axis and radians for a rotation axis.
    frequency_hz : float
        Frequency (Hz), positive.
    phase : float, optional
        Phase (rad). With the default 0 the offset is zero at ``t = 0``.
    """

    name: ClassVar[str] = "sine"

    def __init__(
        self,
        home_position: ArrayLike,
        axis: str,
        amplitude: float,
        frequency_hz: float,
        phase: float = 0.0,
    ) -> None:
        super().__init__(home_position)
        if axis not in AXES:
            raise ConfigurationError(f"axis must be one of {AXES}, got {axis!r}")
        self.axis = axis
        self.amplitude = finite("amplitude", amplitude)
        self.frequency_hz = positive("frequency_hz", frequency_hz)
        self.phase = finite("phase", phase)
        self._index = AXES.index(axis)
        self._omega = 2.0 * math.pi * self.frequency_hz

    def _position_rpy(self, t: float) -> _Motion:
        angle = self._omega * t + self.phase
        s, c = math.sin(angle), math.cos(angle)
        a, w = self.amplitude, self._omega
        motion = np.zeros((3, 6))  # rows: value, rate, acceleration; columns: AXES
        motion[0, self._index] = a * s
        motion[1, self._index] = a * w * c
        motion[2, self._index] = -a * w * w * s
        return (
            motion[0, :3],
            motion[1, :3],
            motion[2, :3],
            motion[0, 3:],
            motion[1, 3:],
            motion[2, 3:],
        )


class CircleReference(PoseReference):
    """Horizontal circle through home, after seed 001 Fig. 3.5 (design equivalent).

    The platform moves on ``x = r sin(theta)``, ``y = r (1 - cos(theta))`` (offsets from home), a
    circle of radius ``r`` centred at ``(0, r)`` that passes through home at ``theta = 0``, with an
    optional heave ``z = heave_amplitude (1 - cos(theta)) / 2``. The angular rate ``theta_dot``
    ramps from 0 to ``2 pi / period`` over ``ramp_time`` with a quintic smoothstep, so velocity
    and acceleration (and jerk) are zero at ``t = 0``; ``theta`` is the exact integral of that rate.

    Seed 001 shows the circle (Fig. 3.5) but its trajectory table (Table 3.4) is missing from our
    copy; radius, period and ramp are our choices, sized for a motion-simulator platform.

    Parameters
    ----------
    home_position : array_like, shape (3,)
        Home position (m).
    radius : float, optional
        Circle radius (m), positive.
    period : float, optional
        Period of one revolution once the ramp is over (s), positive.
    ramp_time : float, optional
        Duration of the speed ramp (s), non-negative; 0 starts at full speed.
    heave_amplitude : float, optional
        Peak-to-peak vertical excursion over one revolution (m).
    """

    name: ClassVar[str] = "circle"
    rotates: ClassVar[bool] = False

    def __init__(
        self,
        home_position: ArrayLike,
        radius: float = 0.1,
        period: float = 4.0,
        ramp_time: float = 1.0,
        heave_amplitude: float = 0.0,
    ) -> None:
        super().__init__(home_position)
        self.radius = positive("radius", radius)
        self.period = positive("period", period)
        self.ramp_time = non_negative("ramp_time", ramp_time)
        self.heave_amplitude = finite("heave_amplitude", heave_amplitude)
        self._rate = 2.0 * math.pi / self.period

    def angle(self, t: float) -> tuple[float, float, float]:
        """Return the circle angle ``theta`` (rad) and its first two time derivatives at ``t``."""
        if t <= 0.0:
            return 0.0, 0.0, 0.0
        T, rate = self.ramp_time, self._rate
        if t >= T:
            # The ramp covers half the angle it would at full speed (the smoothstep's mean is 1/2).
            return rate * (t - 0.5 * T), rate, 0.0
        u = t / T
        # Integral of the quintic smoothstep: u^6 - 3 u^5 + 5/2 u^4.
        integral = u**4 * (2.5 + u * (-3.0 + u))
        blend, blend_rate, _ = _smoothstep(u)
        return rate * T * integral, rate * blend, rate * blend_rate / T

    def _position_rpy(self, t: float) -> _Motion:
        theta, rate, rate_dot = self.angle(t)
        s, c = math.sin(theta), math.cos(theta)
        r, h = self.radius, 0.5 * self.heave_amplitude
        offset = np.array([r * s, r * (1.0 - c), h * (1.0 - c)])
        # d/dt of (s, 1 - c) is (c, s) theta_dot; d/dt of (c, s) is (-s, c) theta_dot.
        velocity = np.array([r * c, r * s, h * s]) * rate
        acceleration = np.array([r * c, r * s, h * s]) * rate_dot + np.array([-r * s, r * c, h * c]) * (
            rate * rate
        )
        return offset, velocity, acceleration, np.zeros(3), np.zeros(3), np.zeros(3)


class RotationReference(PoseReference):
    """Roll, pitch and yaw sinusoids under a smooth envelope, after seed 001 Fig. 3.6.

    Each angle is ``A_k s(t) sin(2 pi f_k t)`` where the envelope ``s`` rises from 0 to 1 over
    ``ramp_time`` with a quintic smoothstep, so the motion starts at the identity rotation with
    zero rates and zero angular acceleration. The position stays at home.

    Seed 001's rotational trajectory (Table 3.5) is missing from our copy: amplitudes and
    frequencies are our design equivalent.

    Parameters
    ----------
    home_position : array_like, shape (3,)
        Home position (m).
    amplitudes_rad : array_like, shape (3,), optional
        Roll, pitch, yaw amplitudes (rad).
    frequencies_hz : array_like, shape (3,), optional
        Roll, pitch, yaw frequencies (Hz), positive.
    ramp_time : float, optional
        Duration of the envelope ramp (s), non-negative; 0 means no envelope.
    """

    name: ClassVar[str] = "rotation"

    def __init__(
        self,
        home_position: ArrayLike,
        amplitudes_rad: ArrayLike = (_FIVE_DEG, _FIVE_DEG, _FIVE_DEG),
        frequencies_hz: ArrayLike = (0.25, 0.25, 0.25),
        ramp_time: float = 1.0,
    ) -> None:
        super().__init__(home_position)
        self.amplitudes_rad = _vector3(amplitudes_rad, "amplitudes_rad")
        self.frequencies_hz = _vector3(frequencies_hz, "frequencies_hz")
        if np.any(self.frequencies_hz <= 0.0):
            raise ConfigurationError(f"frequencies_hz must be positive, got {self.frequencies_hz}")
        self.ramp_time = non_negative("ramp_time", ramp_time)
        self._angles = _SineSum(
            self.amplitudes_rad, 2.0 * math.pi * self.frequencies_hz, np.zeros(3), self.ramp_time
        )

    def _position_rpy(self, t: float) -> _Motion:
        rpy, rate, acc = self._angles(t)
        return np.zeros(3), np.zeros(3), np.zeros(3), rpy, rate, acc


class QuinticReference(PoseReference):
    """Point-to-point move from home to home + offset along a quintic blend.

    The blend ``6u^5 - 15u^4 + 10u^3`` with ``u = (t - start_time) / duration`` gives zero velocity
    and acceleration at both ends of the move.

    Parameters
    ----------
    home_position : array_like, shape (3,)
        Home position (m), the start of the move.
    position_offset : array_like, shape (3,)
        Translation of the end pose from home (m).
    rpy_offset : array_like, shape (3,)
        Roll, pitch, yaw of the end pose (rad).
    duration : float
        Duration of the move (s), positive.
    start_time : float, optional
        Start of the move (s).
    """

    name: ClassVar[str] = "quintic"

    def __init__(
        self,
        home_position: ArrayLike,
        position_offset: ArrayLike,
        rpy_offset: ArrayLike,
        duration: float,
        start_time: float = 0.0,
    ) -> None:
        super().__init__(home_position)
        self.position_offset = _vector3(position_offset, "position_offset")
        self.rpy_offset = _vector3(rpy_offset, "rpy_offset")
        self.duration = positive("duration", duration)
        self.start_time = finite("start_time", start_time)

    def _position_rpy(self, t: float) -> _Motion:
        blend, first, second = _smoothstep((t - self.start_time) / self.duration)
        rate, acc = first / self.duration, second / self.duration**2
        p, a = self.position_offset, self.rpy_offset
        return p * blend, p * rate, p * acc, a * blend, a * rate, a * acc


class RandomReference(PoseReference):
    """Seeded random multi-sine pose reference for reinforcement-learning training.

    Each of the six pose coordinates is a sum of ``n_components`` sines with random amplitudes,
    frequencies and phases, multiplied by a quintic envelope that rises from 0 to 1 over
    ``ramp_time``; the motion therefore starts at home with zero velocity and acceleration. The
    amplitudes of one coordinate sum to at most ``max_translation`` (x, y, z) or ``max_rotation``
    (roll, pitch, yaw), which bounds the offset at all times.

    Parameters
    ----------
    home_position : array_like, shape (3,)
        Home position (m).
    rng : numpy.random.Generator
        Source of all randomness; the reference is fully determined by its state.
    max_translation : float, optional
        Bound on each translation offset (m), non-negative.
    max_rotation : float, optional
        Bound on each of roll, pitch, yaw (rad), non-negative.
    n_components : int, optional
        Number of sines per coordinate, at least 1.
    max_frequency_hz : float, optional
        Highest component frequency (Hz), positive; frequencies are drawn from
        ``[0.1, 1] * max_frequency_hz``.
    ramp_time : float, optional
        Duration of the envelope ramp (s), positive (the random phases make the sum non-zero at
        ``t = 0``, so the envelope is what brings the reference to home there).
    """

    name: ClassVar[str] = "random"
    _MIN_FREQUENCY_FRACTION: ClassVar[float] = 0.1
    # Each axis uses between half and all of its bound, so draws differ in size as well as shape.
    _MIN_AMPLITUDE_FRACTION: ClassVar[float] = 0.5

    def __init__(
        self,
        home_position: ArrayLike,
        rng: np.random.Generator,
        max_translation: float = 0.08,
        max_rotation: float = _SIX_DEG,
        n_components: int = 3,
        max_frequency_hz: float = 0.5,
        ramp_time: float = 1.0,
    ) -> None:
        super().__init__(home_position)
        if not isinstance(rng, np.random.Generator):
            raise ConfigurationError(f"rng must be a numpy.random.Generator, got {type(rng).__name__}")
        self.max_translation = non_negative("max_translation", max_translation)
        self.max_rotation = non_negative("max_rotation", max_rotation)
        if isinstance(n_components, bool) or not isinstance(n_components, (int, np.integer)):
            raise ConfigurationError(f"n_components must be an integer, got {n_components!r}")
        if n_components < 1:
            raise ConfigurationError(f"n_components must be at least 1, got {n_components}")
        self.n_components = int(n_components)
        self.max_frequency_hz = positive("max_frequency_hz", max_frequency_hz)
        self.ramp_time = positive("ramp_time", ramp_time)
        self.amplitudes, self.frequencies_hz, self.phases = self._draw(rng)
        self._offsets = _SineSum(
            self.amplitudes, 2.0 * math.pi * self.frequencies_hz, self.phases, self.ramp_time
        )

    def _draw(self, rng: np.random.Generator) -> tuple[FloatArray, FloatArray, FloatArray]:
        """Draw amplitudes, frequencies (Hz) and phases, each of shape (6, n_components)."""
        shape = (len(AXES), self.n_components)
        weights = rng.uniform(0.05, 1.0, size=shape)
        fraction = rng.uniform(self._MIN_AMPLITUDE_FRACTION, 1.0, size=(len(AXES), 1))
        bounds = np.repeat([self.max_translation, self.max_rotation], 3)[:, None]
        amplitudes = bounds * fraction * weights / weights.sum(axis=1, keepdims=True)
        frequencies = self.max_frequency_hz * rng.uniform(self._MIN_FREQUENCY_FRACTION, 1.0, size=shape)
        phases = rng.uniform(0.0, 2.0 * math.pi, size=shape)
        return amplitudes, frequencies, phases

    @property
    def bounds(self) -> FloatArray:
        """Bound on each offset (sum of its amplitudes), shape (6,), ordered as :data:`AXES`."""
        return self.amplitudes.sum(axis=1)

    def _position_rpy(self, t: float) -> _Motion:
        value, rate, acc = self._offsets(t)
        return value[:3], rate[:3], acc[:3], value[3:], rate[3:], acc[3:]


# ---------------------------------------------------------------------------------------------
# Factory
# ---------------------------------------------------------------------------------------------


def _default_kwargs(name: str) -> dict[str, Any]:
    """Defaults of :func:`make_reference` for a platform with ~1 m legs and +-0.25 m stroke."""
    defaults: dict[str, dict[str, Any]] = {
        "step": {"position_offset": (0.05, 0.0, 0.05), "rpy_offset": (0.0, math.radians(3.0), 0.0)},
        "sine": {"axis": "z", "amplitude": 0.05, "frequency_hz": 0.5},
        "circle": {"radius": 0.1, "period": 4.0},
        "rotation": {
            "amplitudes_rad": (_FIVE_DEG, _FIVE_DEG, _FIVE_DEG),
            "frequencies_hz": (0.25, 0.2, 0.15),
        },
        "random": {},
    }
    return dict(defaults[name])


_CLASSES: dict[str, type[PoseReference]] = {
    "step": StepReference,
    "sine": SineReference,
    "circle": CircleReference,
    "rotation": RotationReference,
    "random": RandomReference,
}


def make_reference(
    name: str,
    home_position: ArrayLike,
    rng: np.random.Generator | None = None,
    **kwargs: Any,
) -> PoseReference:
    """Build a reference by name, with defaults sized for a motion-simulator platform.

    The defaults assume legs of about 1 m with a stroke of about +-0.25 m:

    - ``"step"``: offset (0.05, 0, 0.05) m and pitch 3 deg at ``t = 0``;
    - ``"sine"``: heave (z) of 0.05 m at 0.5 Hz;
    - ``"circle"``: radius 0.1 m, period 4 s, 1 s ramp;
    - ``"rotation"``: 5 deg roll, pitch, yaw at 0.25, 0.2, 0.15 Hz, 1 s ramp;
    - ``"random"``: :class:`RandomReference` defaults; needs ``rng``.

    Parameters
    ----------
    name : str
        One of :data:`REFERENCE_NAMES`.
    home_position : array_like, shape (3,)
        Home position (m).
    rng : numpy.random.Generator, optional
        Required for ``"random"``, ignored by the deterministic references.
    **kwargs
        Constructor arguments overriding the defaults.

    Returns
    -------
    PoseReference
        The reference.

    Raises
    ------
    ValueError
        If ``name`` is unknown, ``rng`` is missing for ``"random"``, or a parameter is invalid.

    Examples
    --------
    >>> ref = make_reference("circle", home_position=(0.0, 0.0, 1.0))
    >>> ref.evaluate(0.0).position
    array([0., 0., 1.])
    """
    if name not in _CLASSES:
        raise ConfigurationError(f"unknown reference name {name!r}; valid names are {REFERENCE_NAMES}")
    arguments = _default_kwargs(name)
    arguments.update(kwargs)
    if name == "random":
        if rng is None:
            raise ConfigurationError("rng must be a numpy.random.Generator for the 'random' reference")
        arguments["rng"] = rng
    return _CLASSES[name](home_position, **arguments)
