"""Sensor noise (the ``noise`` scenario): zero-mean Gaussian noise on named measurements."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from stewart_gym.models.rotations import FloatArray
from stewart_gym.validation import non_negative


@dataclass(frozen=True)
class SensorNoise:
    """Zero-mean Gaussian noise on named measurements.

    ``channels`` holds ``(name, sigma, size)`` triples; :meth:`draw` draws them from ``rng`` in
    that order (the order fixes the noise sequence of a seed), one ``rng.normal(0, sigma, size)``
    each.
    """

    channels: tuple[tuple[str, float, int], ...]

    def __post_init__(self) -> None:
        for name, sigma, _ in self.channels:
            non_negative(f"{name} noise", sigma)

    def scaled(self, factor: float) -> SensorNoise:
        """The same channels with every standard deviation ``factor`` times as large."""
        return SensorNoise(tuple((name, sigma * factor, size) for name, sigma, size in self.channels))

    def draw(self, rng: np.random.Generator) -> dict[str, FloatArray]:
        """One draw of every channel, by name."""
        return {name: rng.normal(0.0, sigma, size) for name, sigma, size in self.channels}
