"""Base-acceleration excitations of the vibration isolator (seed 003 §5).

Every excitation is a function of time giving the base's translational acceleration (m/s², world
axes, gravity excluded) along a unit direction: one axis (``"x"``, ``"y"``, ``"z"``) or all three
at once (``"xyz"``, direction (1, 1, 1)/√3 scaled so each axis gets the full amplitude).
Random excitations draw their phases from the generator they are given, so they are seeded.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from stewart_gym.models.nominal import STANDARD_GRAVITY
from stewart_gym.validation import ConfigurationError, one_of, positive

FloatArray = NDArray[np.float64]
G = STANDARD_GRAVITY  # the unit of the amplitudes below (0.05 g, ...)
EXCITATION_NAMES: tuple[str, ...] = ("random", "sweep", "stepped_sine", "sine", "ramp", "none")
AXIS_NAMES: tuple[str, ...] = ("x", "y", "z", "xyz")


def axis_direction(axis: str) -> FloatArray:
    """Per-axis weights of an excitation along ``axis`` (each excited axis gets weight 1)."""
    one_of("axis", axis, AXIS_NAMES)
    if axis == "xyz":
        return np.ones(3)
    out = np.zeros(3)
    out["xyz".index(axis)] = 1.0
    return out


@dataclass(frozen=True)
class BaseExcitation:
    """Base acceleration ``a(t) = signal(t) * weights`` (m/s²)."""

    name: str
    axis: str = "z"
    weights: FloatArray = field(default_factory=lambda: np.array([0.0, 0.0, 1.0]))

    def signal(self, t: float) -> float:  # pragma: no cover - overridden
        return 0.0

    def acceleration(self, t: float) -> FloatArray:
        """Base acceleration at time ``t`` (s), world axes, m/s²."""
        return self.signal(t) * self.weights

    def accelerations(self, times: FloatArray) -> FloatArray:
        """Base accelerations at each of ``times`` (s), ``(len(times), 3)``: :meth:`acceleration`
        sample by sample; subclasses with a closed form vectorise it."""
        return np.array([self.acceleration(float(t)) for t in np.asarray(times, dtype=float)]).reshape(-1, 3)


@dataclass(frozen=True)
class SineExcitation(BaseExcitation):
    """``A sin(2π f t)``, with a raised-cosine fade-in over ``fade_cycles`` periods."""

    amplitude: float = 0.05 * G
    frequency: float = 20.0
    fade_cycles: float = 0.0

    def signal(self, t: float) -> float:
        value = self.amplitude * math.sin(2.0 * math.pi * self.frequency * t)
        if self.fade_cycles > 0.0:
            fade = self.fade_cycles / self.frequency
            if t < fade:
                value *= 0.5 - 0.5 * math.cos(math.pi * t / fade)
        return value


@dataclass(frozen=True)
class SweepExcitation(BaseExcitation):
    """Logarithmic sine sweep of constant acceleration amplitude from ``f0`` to ``f1`` in
    ``duration`` seconds (the paper's 25 and 50 milli-g sweeps), then held at ``f1``."""

    amplitude: float = 0.025 * G
    f0: float = 5.0
    f1: float = 200.0
    duration: float = 0.5

    def signal(self, t: float) -> float:
        rate = math.log(self.f1 / self.f0) / self.duration
        if t <= self.duration:
            phase = 2.0 * math.pi * self.f0 * math.expm1(rate * t) / rate
        else:
            phase = 2.0 * math.pi * (self.f0 * math.expm1(rate * self.duration) / rate)
            phase += 2.0 * math.pi * self.f1 * (t - self.duration)
        return self.amplitude * math.sin(phase)


@dataclass(frozen=True)
class SteppedSineExcitation(BaseExcitation):
    """Sines of constant amplitude at ``frequencies`` (Hz), ``dwell`` seconds each, phase-continuous."""

    amplitude: float = 0.025 * G
    frequencies: tuple[float, ...] = (10.0, 20.0, 40.0, 80.0)
    dwell: float = 0.125

    def signal(self, t: float) -> float:
        index = min(int(t / self.dwell), len(self.frequencies) - 1)
        phase = sum(2.0 * math.pi * f * self.dwell for f in self.frequencies[:index])
        phase += 2.0 * math.pi * self.frequencies[index] * (t - index * self.dwell)
        return self.amplitude * math.sin(phase)


@dataclass(frozen=True)
class RandomExcitation(BaseExcitation):
    """Band-limited random acceleration: a sum of sines on a grid ``df`` apart in
    [``f_low``, ``f_high``] with random phases (flat spectrum), scaled to ``rms`` (m/s²)."""

    rms: float = 0.5
    f_low: float = 5.0
    f_high: float = 200.0
    df: float = 1.0
    frequencies: FloatArray = field(default_factory=lambda: np.zeros(0))
    phases: FloatArray = field(default_factory=lambda: np.zeros(0))

    def signal(self, t: float) -> float:
        amplitude = self.rms * math.sqrt(2.0 / len(self.frequencies))
        return amplitude * float(np.sin(2.0 * math.pi * self.frequencies * t + self.phases).sum())

    def accelerations(self, times: FloatArray) -> FloatArray:
        t = np.asarray(times, dtype=float)[:, None]
        amplitude = self.rms * math.sqrt(2.0 / len(self.frequencies))
        signal = amplitude * np.sin(2.0 * math.pi * self.frequencies * t + self.phases).sum(axis=1)
        return signal[:, None] * self.weights


@dataclass(frozen=True)
class RampExcitation(BaseExcitation):
    """The quasi-static load of seed 003 §5.2: acceleration ramped linearly from 0 to ``peak``
    (20 g) over ``rise`` seconds, then held."""

    peak: float = 20.0 * G
    rise: float = 0.4

    def signal(self, t: float) -> float:
        return self.peak * min(t / self.rise, 1.0)


@dataclass(frozen=True)
class NoExcitation(BaseExcitation):
    """A still base."""

    def signal(self, t: float) -> float:
        return 0.0


def make_excitation(
    name: str, axis: str = "z", rng: np.random.Generator | None = None, **params: float
) -> BaseExcitation:
    """Build an excitation by name: random, sweep, stepped_sine, sine, ramp or none.

    ``params`` are the dataclass fields of the chosen class (e.g. ``amplitude``, ``frequency``);
    ``rng`` draws the phases of ``random`` (a fresh default generator when None).
    """
    if name not in EXCITATION_NAMES:
        raise ConfigurationError(f"excitation must be one of {', '.join(EXCITATION_NAMES)}; got {name!r}")
    weights = axis_direction(axis)
    if name == "random":
        f_low = positive("f_low", params.pop("f_low", 5.0))
        f_high = positive("f_high", params.pop("f_high", 200.0))
        df = positive("df", params.pop("df", 1.0))
        if f_high <= f_low:
            raise ConfigurationError(f"f_high ({f_high}) must exceed f_low ({f_low})")
        rng = np.random.default_rng() if rng is None else rng
        freqs = np.arange(f_low, f_high + 0.5 * df, df)
        phases = rng.uniform(0.0, 2.0 * math.pi, (3, freqs.size))
        # one independent phase set per axis for "xyz"; the first row otherwise
        return _RandomXYZ(
            name, axis, weights, params.pop("rms", 0.5), f_low, f_high, df, freqs, phases[0], phases
        )
    classes = {
        "sweep": SweepExcitation,
        "stepped_sine": SteppedSineExcitation,
        "sine": SineExcitation,
        "ramp": RampExcitation,
        "none": NoExcitation,
    }
    try:
        return classes[name](name, axis, weights, **params)
    except TypeError as error:
        raise ConfigurationError(f"bad parameter for excitation {name!r}: {error}") from None


@dataclass(frozen=True)
class _RandomXYZ(RandomExcitation):
    all_phases: FloatArray = field(default_factory=lambda: np.zeros((3, 0)))

    def acceleration(self, t: float) -> FloatArray:
        if self.axis != "xyz":
            return self.signal(t) * self.weights
        amplitude = self.rms * math.sqrt(2.0 / len(self.frequencies))
        return amplitude * np.sin(2.0 * math.pi * self.frequencies * t + self.all_phases).sum(axis=1)

    def accelerations(self, times: FloatArray) -> FloatArray:
        if self.axis != "xyz":
            return super().accelerations(times)
        t = np.asarray(times, dtype=float)[:, None, None]
        amplitude = self.rms * math.sqrt(2.0 / len(self.frequencies))
        return amplitude * np.sin(2.0 * math.pi * self.frequencies * t + self.all_phases).sum(axis=2)
