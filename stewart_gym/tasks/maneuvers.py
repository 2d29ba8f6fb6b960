"""Vehicle maneuvers for motion cueing: what the driver of a car feels, as functions of time.

A :class:`Maneuver` gives, at time ``t``, a :class:`VehicleMotion`: the specific force and the
angular velocity in the vehicle frame (the inputs of a washout filter), and for reference the
vehicle's speed, yaw angle and planar position. Frames and signs follow
:mod:`stewart_gym.tasks.cueing_frames` (ISO 8855: x forward, y left, z up; ``f = a - g``, so a car
at rest reads ``f = (0, 0, +g₀)``).

Vehicle model (every maneuver): a point on a flat road whose velocity points along the vehicle's
x axis (no side slip, a kinematic bicycle's reference point), moving with speed ``v(t)`` along a
path of curvature ``κ``. In the vehicle frame its acceleration is ``(v̇, v r, 0)`` with yaw rate
``r = v κ``, so

    f = (v̇, v r, g₀),   ω = (0, 0, r).

The body's roll and pitch on its suspension are ignored (a rigid, level body), and so are the
road's grade and bank; a kinematic bicycle of wheelbase ``L`` would steer ``δ = atan(L κ)``.

Maneuvers (:data:`MANEUVERS`, built by :func:`make_maneuver`):

- ``acceleration_step`` / ``braking_step``: a longitudinal acceleration held for a while, on a
  straight road;
- ``acceleration_trapezoid`` / ``braking_trapezoid``: the same with ramps at a stated jerk;
- ``double_lane_change``: the gate centre line of the ISO 3888-1 track, at constant speed;
- ``slalom``: a sinusoidal weave through cones on a straight line, at constant speed;
- ``random_drive``: band-limited random speed and curvature, bounded, reproducible by seed.

The path maneuvers evaluate their path analytically in the road coordinate ``X`` and invert the
arc length by interpolation in a table (5 cm steps); ``random_drive`` integrates its yaw and
position on a 10 ms grid (trapezoid rule) and interpolates them, while its specific force and yaw
rate are analytic. One :meth:`Maneuver.evaluate` costs 50-200 µs (measured on this project's
CPU), small beside a 10 ms control step; :meth:`Maneuver.sample` evaluates many times at once.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from stewart_gym.models.nominal import STANDARD_GRAVITY
from stewart_gym.validation import ConfigurationError, finite, non_negative, positive

__all__ = [
    "MANEUVERS",
    "MANEUVER_NAMES",
    "ISO_3888_1_SECTIONS",
    "LongitudinalManeuver",
    "Maneuver",
    "PathManeuver",
    "RandomDrive",
    "VehicleMotion",
    "acceleration_step",
    "acceleration_trapezoid",
    "braking_step",
    "braking_trapezoid",
    "double_lane_change",
    "make_maneuver",
    "random_drive",
    "slalom",
]

FloatArray = np.ndarray


@dataclass(frozen=True)
class VehicleMotion:
    """What the vehicle does at one instant (or, from :meth:`Maneuver.sample`, at many: every
    field then gains a leading time axis).

    Attributes
    ----------
    specific_force : numpy.ndarray, shape (3,)
        ``a - g`` in the vehicle frame (m/s²); ``(0, 0, g₀)`` at rest.
    angular_velocity : numpy.ndarray, shape (3,)
        Vehicle-frame angular velocity (rad/s).
    speed : float
        Forward speed (m/s).
    yaw : float
        Heading from the road's X axis (rad), positive to the left.
    position : numpy.ndarray, shape (2,)
        Planar position (X, Y) on the road (m), Y to the left.
    """

    specific_force: FloatArray
    angular_velocity: FloatArray
    speed: float | FloatArray
    yaw: float | FloatArray
    position: FloatArray


class Maneuver(ABC):
    """A vehicle maneuver: :meth:`evaluate` gives the :class:`VehicleMotion` at time ``t``.

    Subclasses implement :meth:`_kinematics`, vectorised over an array of times; before ``t = 0``
    and after :attr:`duration` every field holds its value at that end (position included).

    Attributes
    ----------
    duration : float
        Length of the maneuver (s), the episode length an env would use.
    gravity : float
        Standard gravity ``g₀`` (m/s²) in the specific force.
    """

    name: str = "maneuver"

    def __init__(self, duration: float, gravity: float = STANDARD_GRAVITY) -> None:
        self.duration = positive("duration", duration)
        self.gravity = positive("gravity", gravity)

    @abstractmethod
    def _kinematics(self, t: FloatArray) -> tuple[FloatArray, ...]:
        """``(v̇, v, κ, ψ, X, Y)`` at the times ``t`` (each of the shape of ``t``)."""

    def _motion(self, t: FloatArray) -> VehicleMotion:
        acc, speed, curvature, yaw, x, y = self._kinematics(np.clip(t, 0.0, self.duration))
        rate = speed * curvature
        zeros = np.zeros_like(acc)
        force = np.stack([acc, speed * rate, np.full_like(acc, self.gravity)], axis=-1)
        omega = np.stack([zeros, zeros, rate], axis=-1)
        return VehicleMotion(force, omega, speed, yaw, np.stack([x, y], axis=-1))

    def evaluate(self, t: float) -> VehicleMotion:
        """The vehicle motion at time ``t`` (s); fields of shapes (3,), (3,), (), (), (2,)."""
        # _motion's arithmetic on the one time, without its stacking
        acc, speed, curvature, yaw, x, y = self._kinematics(np.clip(np.array([float(t)]), 0.0, self.duration))
        v = float(speed[0])
        rate = v * float(curvature[0])
        force = np.array([float(acc[0]), v * rate, self.gravity])
        position = np.array([float(x[0]), float(y[0])])
        return VehicleMotion(force, np.array([0.0, 0.0, rate]), v, float(yaw[0]), position)

    def sample(self, times: ArrayLike) -> VehicleMotion:
        """The vehicle motion at each of ``times`` (shape (n,)); fields of shapes (n, 3), (n, 3),
        (n,), (n,), (n, 2)."""
        return self._motion(np.asarray(times, dtype=float).reshape(-1))


# ---------------------------------------------------------------------------------------------
# Straight-line maneuvers
# ---------------------------------------------------------------------------------------------


class LongitudinalManeuver(Maneuver):
    """A trapezoid of longitudinal acceleration on a straight road, a step when the jerk is infinite.

    ``v̇`` rises from 0 at ``start`` to ``acceleration`` at jerk ``jerk`` (rise time
    ``|acceleration| / jerk``, zero for ``jerk = inf``), holds for ``hold`` seconds, and falls back to
    0 at the same jerk. Speed and distance are its exact integrals from ``initial_speed``.

    Parameters
    ----------
    acceleration : float
        Plateau of ``v̇`` (m/s²); negative for braking.
    hold : float
        Time at the plateau (s).
    jerk : float
        Ramp rate (m/s³), ``math.inf`` for a step.
    start : float
        Time the ramp begins (s).
    initial_speed : float
        Speed at ``t = 0`` (m/s); the speed must stay >= 0 (a braking car stops, it does not reverse).
    duration : float
        Length of the maneuver (s); the ramps and the plateau must fit in it.
    """

    def __init__(
        self,
        acceleration: float,
        hold: float,
        jerk: float = math.inf,
        start: float = 1.0,
        initial_speed: float = 0.0,
        duration: float = 20.0,
        gravity: float = STANDARD_GRAVITY,
    ) -> None:
        super().__init__(duration, gravity)
        self.acceleration = finite("acceleration", acceleration)
        self.hold = non_negative("hold", hold)
        self.jerk = positive("jerk", jerk) if not math.isinf(jerk) else math.inf
        self.start = non_negative("start", start)
        self.initial_speed = non_negative("initial_speed", initial_speed)
        self.ramp_time = abs(self.acceleration) / self.jerk
        self.end = self.start + 2.0 * self.ramp_time + self.hold
        if self.end > self.duration:
            raise ConfigurationError(f"duration {duration} s is shorter than the maneuver ({self.end} s)")
        if self.final_speed < 0.0:
            raise ConfigurationError(
                f"initial_speed {initial_speed} m/s is too low for {acceleration} m/s² over {hold} s"
            )

    @property
    def final_speed(self) -> float:
        """Speed after the maneuver (m/s): ``v₀ + a (hold + ramp_time)``."""
        return self.initial_speed + self.acceleration * (self.hold + self.ramp_time)

    def _shape(self, t: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
        """Unit trapezoid ``u(t)``, its integral and its double integral (time offsets from start)."""
        tau = t - self.start
        t1, t2 = self.ramp_time, self.ramp_time + self.hold
        t3 = t2 + self.ramp_time

        # ∫∫ of the unit trapezoid: a sum of shifted ramps-squared-cubed (each piece exact).
        def ramp3(s: FloatArray) -> FloatArray:  # ∫∫ of a unit-slope ramp from 0: s³/6
            s = np.maximum(s, 0.0)
            return s**3 / 6.0

        def ramp2(s: FloatArray) -> FloatArray:
            s = np.maximum(s, 0.0)
            return s**2 / 2.0

        if t1 == 0.0:
            u = ((tau >= 0.0) & (tau < t2)).astype(float)
            integral = np.clip(tau, 0.0, t2)
            double = ramp2(tau) - ramp2(tau - t2)
            return u, integral, double
        u = (np.clip(tau, 0.0, t1) - np.clip(tau - t2, 0.0, t1)) / t1
        integral = (ramp2(tau) - ramp2(tau - t1) - ramp2(tau - t2) + ramp2(tau - t3)) / t1
        double = (ramp3(tau) - ramp3(tau - t1) - ramp3(tau - t2) + ramp3(tau - t3)) / t1
        return u, integral, double

    def _kinematics(self, t: FloatArray) -> tuple[FloatArray, ...]:
        u, integral, double = self._shape(t)
        acc = self.acceleration * u
        speed = self.initial_speed + self.acceleration * integral
        x = self.initial_speed * t + self.acceleration * double
        zeros = np.zeros_like(t)
        return acc, speed, zeros, zeros, x, zeros


def acceleration_step(
    acceleration: float = 2.0, hold: float = 5.0, start: float = 1.0, duration: float = 20.0
) -> LongitudinalManeuver:
    """Standing start: ``v̇`` steps to ``acceleration`` (m/s², default 2) at ``start`` (1 s) and holds
    for ``hold`` (5 s, reaching 36 km/h); 20 s in all, so the washout's return is seen."""
    return LongitudinalManeuver(acceleration, hold, math.inf, start, 0.0, duration)


def braking_step(
    deceleration: float = 3.0,
    hold: float = 4.0,
    initial_speed: float = 80.0 / 3.6,
    start: float = 1.0,
    duration: float = 20.0,
) -> LongitudinalManeuver:
    """Braking from 80 km/h: ``v̇`` steps to ``-deceleration`` (m/s², default 3, a firm stop) for
    ``hold`` (4 s, down to 36.8 km/h); 20 s in all."""
    return LongitudinalManeuver(
        -positive("deceleration", deceleration), hold, math.inf, start, initial_speed, duration
    )


def acceleration_trapezoid(
    acceleration: float = 2.0,
    jerk: float = 2.0,
    hold: float = 4.0,
    start: float = 1.0,
    duration: float = 20.0,
) -> LongitudinalManeuver:
    """Standing start with ramps: ``v̇`` rises to ``acceleration`` (2 m/s²) at ``jerk`` (2 m/s³, a 1 s
    ramp, comfortable driving), holds ``hold`` (4 s) and ramps back; 20 s in all."""
    return LongitudinalManeuver(acceleration, hold, jerk, start, 0.0, duration)


def braking_trapezoid(
    deceleration: float = 3.0,
    jerk: float = 3.0,
    hold: float = 3.0,
    initial_speed: float = 80.0 / 3.6,
    start: float = 1.0,
    duration: float = 20.0,
) -> LongitudinalManeuver:
    """Braking from 80 km/h with ramps: ``v̇`` falls to ``-deceleration`` (3 m/s²) at ``jerk``
    (3 m/s³, a 1 s ramp), holds ``hold`` (3 s) and ramps back; 20 s in all."""
    return LongitudinalManeuver(
        -positive("deceleration", deceleration), hold, jerk, start, initial_speed, duration
    )


# ---------------------------------------------------------------------------------------------
# Path maneuvers at constant speed
# ---------------------------------------------------------------------------------------------


class PathManeuver(Maneuver):
    """Constant speed along a planar path ``Y = y(X)`` given with its first two derivatives.

    Curvature ``κ = y'' / (1 + y'²)^{3/2}``, heading ``ψ = atan(y')``, arc length
    ``s(X) = ∫ √(1 + y'²) dX`` (table at 5 cm, trapezoid rule), and ``s = v t``.

    Parameters
    ----------
    path : callable
        ``X (array) -> (y, y', y'')`` arrays of the same shape.
    length : float
        Road length ``X`` covered by the path (m); the maneuver lasts ``s(length) / v``.
    speed : float
        Constant forward speed (m/s).
    name : str
        Name of the maneuver.
    landmarks : array_like
        Road coordinates ``X`` (m) of the track's features: section starts, cones.
    """

    def __init__(
        self,
        path: Callable[[FloatArray], tuple[FloatArray, FloatArray, FloatArray]],
        length: float,
        speed: float,
        name: str = "path",
        landmarks: ArrayLike = (),
        gravity: float = STANDARD_GRAVITY,
    ) -> None:
        self.name = name
        self.landmarks = np.asarray(landmarks, dtype=float)
        self.speed = positive("speed", speed)
        self.length = positive("length", length)
        self._path = path
        self._x_table = np.linspace(0.0, self.length, int(math.ceil(self.length / 0.05)) + 1)
        slope = path(self._x_table)[1]
        ds = np.sqrt(1.0 + slope**2)
        self._s_table = np.concatenate(([0.0], np.cumsum(0.5 * (ds[1:] + ds[:-1]) * np.diff(self._x_table))))
        super().__init__(float(self._s_table[-1]) / self.speed, gravity)

    def _kinematics(self, t: FloatArray) -> tuple[FloatArray, ...]:
        x = np.interp(self.speed * t, self._s_table, self._x_table)
        y, slope, second = self._path(x)
        curvature = second / (1.0 + slope**2) ** 1.5
        speed = np.full_like(t, self.speed)
        return np.zeros_like(t), speed, curvature, np.arctan(slope), x, y


def _smoothstep(u: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Quintic ``10u³ - 15u⁴ + 6u⁵`` on [0, 1] (0 before, 1 after) with its first two derivatives:
    a lane change with continuous curvature (no step in steering or lateral acceleration)."""
    u = np.clip(u, 0.0, 1.0)
    value = u**3 * (10.0 + u * (-15.0 + 6.0 * u))
    first = 30.0 * u**2 * (1.0 - u) ** 2
    second = 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u)
    return value, first, second


#: ISO 3888-1 double lane change: (length m, lane-centre offset m) of its sections 1-6; the lane
#: widths (1.1 b + 0.25, -, b + 1, -, 1.3 b + 0.25, 1.3 b + 0.25 for vehicle width b) do not enter
#: the centre-line path
ISO_3888_1_SECTIONS: tuple[tuple[float, float | None], ...] = (
    (15.0, 0.0),
    (30.0, None),
    (25.0, 3.5),
    (25.0, None),
    (15.0, 0.0),
    (15.0, 0.0),
)


def double_lane_change(
    speed_kmh: float = 60.0, offset: float = 3.5, lead_in: float = 10.0, lead_out: float = 50.0
) -> PathManeuver:
    """The ISO 3888-1 double lane change, its gate centre line driven at ``speed_kmh`` (60 km/h).

    Track (ISO 3888-1:2018, from the standard's figure as known to the author, not re-read here):
    section lengths 15, 30, 25, 25, 15, 15 m; lane 1 (entry, 15 m) on the centre line, section 2 a
    30 m transition, lane 3 (25 m) offset ``offset`` = 3.5 m to the left, section 4 a 25 m
    transition back, lanes 5 and 6 (15 m each) on the centre line again. The path keeps to the
    lane centres and changes lane with a quintic smoothstep over each whole transition section,
    so its curvature is continuous. ``lead_in`` metres (10) of straight road precede the entry
    gate and ``lead_out`` (50) follow the exit, so that a washout's return is seen.

    Peak lateral acceleration ``5.77 offset v² / L²``: 6.2 m/s² in section 2 and 9.0 m/s² in
    section 4 at 60 km/h. The standard's test is at 80 km/h, where real drivers use the lanes'
    width to cut the corners; the gate-centre path would need 11-16 m/s² there, beyond a car's
    grip, hence the lower default.
    """
    speed = positive("speed_kmh", speed_kmh) / 3.6
    offset = finite("offset", offset)
    lead_in = non_negative("lead_in", lead_in)
    lead_out = non_negative("lead_out", lead_out)
    lengths = [length for length, _ in ISO_3888_1_SECTIONS]
    starts = lead_in + np.concatenate(([0.0], np.cumsum(lengths)))
    first, second = (starts[1], lengths[1]), (starts[3], lengths[3])

    def path(x: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
        up, up1, up2 = _smoothstep((x - first[0]) / first[1])
        down, down1, down2 = _smoothstep((x - second[0]) / second[1])
        y = offset * (up - down)
        return (
            y,
            offset * (up1 / first[1] - down1 / second[1]),
            offset * (up2 / first[1] ** 2 - down2 / second[1] ** 2),
        )

    return PathManeuver(path, float(starts[-1]) + lead_out, speed, "double_lane_change", starts)


def slalom(
    speed_kmh: float = 50.0,
    spacing: float = 18.0,
    amplitude: float = 1.0,
    cones: int = 8,
    lead_in: float = 18.0,
) -> PathManeuver:
    """A slalom through ``cones`` cones ``spacing`` m apart (18 m, the spacing of the usual
    German VDA/ADAC handling slalom), at ``speed_kmh`` (50 km/h).

    Path ``Y = amplitude · e(X) · cos(π (X - X₁) / spacing)`` (``X₁`` the first cone): the car
    passes each cone ``amplitude`` m (1 m) to its side, alternating (left of the first), so one
    full left-right cycle takes two cone spacings: the lateral acceleration has period
    ``2 · spacing / v`` (2.59 s at 50 km/h) and changes sign once per ``spacing / v`` (times the
    ratio of arc length to road length, 1.0076 at the defaults, as ``v`` is the speed along the
    path). The
    envelope ``e`` rises from 0 to 1 over the two spacings before the
    first cone and falls over the two after the last (a quintic smoothstep), so the car enters
    and leaves straight. Lateral acceleration between the cones ``amplitude (π v / spacing)²``:
    5.9 m/s² at the defaults (6.5 m/s² at most, where the envelope changes).
    """
    speed = positive("speed_kmh", speed_kmh) / 3.6
    spacing = positive("spacing", spacing)
    amplitude = finite("amplitude", amplitude)
    lead_in = non_negative("lead_in", lead_in)
    if isinstance(cones, bool) or not isinstance(cones, (int, np.integer)) or cones < 2:
        raise ConfigurationError(f"cones must be an integer >= 2, got {cones!r}")
    ramp = 2.0 * spacing
    first_cone = lead_in + ramp
    last_cone = first_cone + (cones - 1) * spacing
    k = math.pi / spacing

    def path(x: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
        rise, rise1, rise2 = _smoothstep((x - lead_in) / ramp)
        fall, fall1, fall2 = _smoothstep((x - last_cone) / ramp)
        e, e1, e2 = rise - fall, (rise1 - fall1) / ramp, (rise2 - fall2) / ramp**2
        c, s = np.cos(k * (x - first_cone)), np.sin(k * (x - first_cone))
        y = amplitude * e * c
        y1 = amplitude * (e1 * c - e * k * s)
        y2 = amplitude * (e2 * c - 2.0 * e1 * k * s - e * k * k * c)
        return y, y1, y2

    cone_positions = first_cone + spacing * np.arange(cones)
    return PathManeuver(path, last_cone + ramp + lead_in, speed, "slalom", cone_positions)


# ---------------------------------------------------------------------------------------------
# Random drive (training)
# ---------------------------------------------------------------------------------------------


class RandomDrive(Maneuver):
    """Band-limited random driving: speed and path curvature are sums of sines, bounded.

    ``v(t) = v̄ + e(t) Σ Aᵢ sin(ωᵢ t + φᵢ)`` and ``κ(t) = e(t) Σ Bⱼ sin(νⱼ t + χⱼ)``, where ``e``
    rises from 0 to 1 over ``ramp_time`` (quintic smoothstep), so the drive starts at ``v̄`` on a
    straight line with ``v̇ = 0``. Frequencies are drawn uniformly in
    ``[0.1, 1] · max_frequency_hz``, phases uniformly, amplitude weights uniformly, and the sums
    are then scaled so that, for every ``t``,

    - ``|v - v̄| <= speed_variation``,
    - ``|v̇| <= max_acceleration`` (bound ``Σ Aᵢ (ωᵢ + 1.875 / ramp_time)``; 1.875 is the largest
      slope of the smoothstep),
    - ``|a_y| = v² |κ| <= max_lateral_acceleration`` (bound ``(v̄ + speed_variation)² Σ |Bⱼ|``).

    The defaults (15 m/s ± 5 m/s, 3 m/s², 6 m/s², 0.2 Hz) bound the drive by a car's ordinary
    limits; as the sines seldom add up in phase, typical peaks are about half the bounds. Yaw and
    position are integrated on a 10 ms grid (trapezoid rule) and interpolated.

    Parameters
    ----------
    seed : int
        Seed of :func:`numpy.random.default_rng`; the same seed gives the same drive.
    duration : float
        Length (s).
    mean_speed, speed_variation : float
        ``v̄`` and the bound on ``|v - v̄|`` (m/s); ``v̄ > speed_variation``.
    max_acceleration, max_lateral_acceleration : float
        Bounds on ``|v̇|`` and ``|v r|`` (m/s²).
    max_frequency_hz : float
        Highest frequency of the sines (Hz).
    n_components : int
        Sines per signal.
    ramp_time : float
        Rise time of the envelope (s).
    """

    name = "random_drive"

    def __init__(
        self,
        seed: int = 0,
        duration: float = 60.0,
        mean_speed: float = 15.0,
        speed_variation: float = 5.0,
        max_acceleration: float = 3.0,
        max_lateral_acceleration: float = 6.0,
        max_frequency_hz: float = 0.2,
        n_components: int = 4,
        ramp_time: float = 3.0,
        gravity: float = STANDARD_GRAVITY,
    ) -> None:
        super().__init__(duration, gravity)
        if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)):
            raise ConfigurationError(f"seed must be an integer, got {seed!r}")
        if (
            isinstance(n_components, bool)
            or not isinstance(n_components, (int, np.integer))
            or n_components < 1
        ):
            raise ConfigurationError(f"n_components must be an integer >= 1, got {n_components!r}")
        self.seed = int(seed)
        self.mean_speed = positive("mean_speed", mean_speed)
        self.speed_variation = non_negative("speed_variation", speed_variation)
        if self.speed_variation >= self.mean_speed:
            raise ConfigurationError("speed_variation must be below mean_speed (the car never stops)")
        self.max_acceleration = positive("max_acceleration", max_acceleration)
        self.max_lateral_acceleration = positive("max_lateral_acceleration", max_lateral_acceleration)
        self.max_frequency_hz = positive("max_frequency_hz", max_frequency_hz)
        self.ramp_time = positive("ramp_time", ramp_time)
        rng = np.random.default_rng(self.seed)
        n = int(n_components)
        w_speed = 2.0 * math.pi * self.max_frequency_hz * rng.uniform(0.1, 1.0, n)
        w_curve = 2.0 * math.pi * self.max_frequency_hz * rng.uniform(0.1, 1.0, n)
        self._speed_phases, self._curve_phases = rng.uniform(0.0, 2.0 * math.pi, (2, n))
        a, b = rng.uniform(0.2, 1.0, (2, n))
        slope = 1.875 / self.ramp_time
        scale = min(self.speed_variation / a.sum(), self.max_acceleration / float(a @ (w_speed + slope)))
        self._speed_amplitudes, self._speed_omegas = a * scale, w_speed
        v_max = self.mean_speed + self.speed_variation
        self._curve_amplitudes = b * self.max_lateral_acceleration / (v_max**2 * b.sum())
        self._curve_omegas = w_curve
        grid = np.arange(0.0, self.duration + 0.01, 0.01)
        speed, curvature = self._speed_curvature(grid)[1:]
        yaw = _cumulative_trapezoid(speed * curvature, grid)
        self._grid, self._yaw = grid, yaw
        self._x = _cumulative_trapezoid(speed * np.cos(yaw), grid)
        self._y = _cumulative_trapezoid(speed * np.sin(yaw), grid)

    def _speed_curvature(self, t: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
        e, e1, _ = _smoothstep(t / self.ramp_time)
        e1 = e1 / self.ramp_time
        phase = np.multiply.outer(t, self._speed_omegas) + self._speed_phases
        sines = np.sin(phase) @ self._speed_amplitudes
        rates = np.cos(phase) @ (self._speed_amplitudes * self._speed_omegas)
        curve = np.sin(np.multiply.outer(t, self._curve_omegas) + self._curve_phases) @ self._curve_amplitudes
        return e1 * sines + e * rates, self.mean_speed + e * sines, e * curve

    def _kinematics(self, t: FloatArray) -> tuple[FloatArray, ...]:
        acc, speed, curvature = self._speed_curvature(t)
        yaw = np.interp(t, self._grid, self._yaw)
        return (
            acc,
            speed,
            curvature,
            yaw,
            np.interp(t, self._grid, self._x),
            np.interp(t, self._grid, self._y),
        )


def _cumulative_trapezoid(values: FloatArray, grid: FloatArray) -> FloatArray:
    return np.concatenate(([0.0], np.cumsum(0.5 * (values[1:] + values[:-1]) * np.diff(grid))))


def random_drive(seed: int = 0, duration: float = 60.0, **kwargs: Any) -> RandomDrive:
    """A :class:`RandomDrive` of ``duration`` (60 s) drawn from ``seed``; ``kwargs`` are its bounds."""
    return RandomDrive(seed, duration, **kwargs)


#: maneuver name -> factory; each factory's keywords (amplitudes, durations, speeds) are documented
#: in its docstring, and calling it with none gives the default maneuver
MANEUVERS: dict[str, Callable[..., Maneuver]] = {
    "acceleration_step": acceleration_step,
    "braking_step": braking_step,
    "acceleration_trapezoid": acceleration_trapezoid,
    "braking_trapezoid": braking_trapezoid,
    "double_lane_change": double_lane_change,
    "slalom": slalom,
    "random_drive": random_drive,
}

#: names accepted by :func:`make_maneuver`
MANEUVER_NAMES: tuple[str, ...] = tuple(MANEUVERS)


def make_maneuver(name: str, **kwargs: Any) -> Maneuver:
    """The maneuver ``name`` of :data:`MANEUVERS`, its factory called with ``kwargs``.

    Raises
    ------
    ConfigurationError
        If ``name`` is unknown or a keyword is invalid.
    """
    if name not in MANEUVERS:
        raise ConfigurationError(f"unknown maneuver {name!r}; valid names are {MANEUVER_NAMES}")
    try:
        maneuver = MANEUVERS[name](**kwargs)
    except TypeError as error:
        raise ConfigurationError(f"maneuver {name!r}: {error}") from None
    maneuver.name = name
    return maneuver
