"""Scenario names shared by every env, and the platform disturbance schedule."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from stewart_gym.models.rotations import FloatArray
from stewart_gym.validation import ConfigurationError

SCENARIOS: tuple[str, ...] = ("nominal", "disturbance", "uncertainty", "noise")


def check_scenario(scenario: str) -> str:
    """Return ``scenario`` if it is a known scenario name, else raise ``ValueError``."""
    if scenario not in SCENARIOS:
        raise ConfigurationError(f"scenario must be one of {', '.join(SCENARIOS)}; got {scenario!r}")
    return scenario


@dataclass(frozen=True)
class WrenchEvent:
    """A force (N) and torque (N m) in world axes, applied at the platform's centre of mass from
    ``start`` for ``duration`` seconds."""

    start: float
    duration: float
    force: tuple[float, float, float]
    torque: tuple[float, float, float]


@dataclass(frozen=True)
class WrenchSchedule:
    """A sum of wrench events; :meth:`wrench` gives the total at a time."""

    events: tuple[WrenchEvent, ...]

    def wrench(self, t: float) -> FloatArray:
        total = np.zeros(6)
        for event in self.events:
            if event.start <= t < event.start + event.duration:
                total[:3] += event.force
                total[3:] += event.torque
        return total

    def change_times(self) -> list[float]:
        """Times at which the total wrench changes."""
        times = {e.start for e in self.events} | {e.start + e.duration for e in self.events}
        return sorted(times)


def platform_disturbance(platform_weight: float) -> WrenchSchedule:
    """The ``disturbance`` scenario of the Stewart platform envs, scaled by the platform weight W.

    - a step load from 2 s to 5 s: force (0.10 W, -0.05 W, -0.20 W) and torque (0, 0.05 W m, 0),
      like a passenger shifting and leaning;
    - an impulse at 6 s: a lateral force of 2 W for 20 ms (a knock of 0.04 W N s);
    - a yaw torque impulse at 8 s: 0.5 W N m for 50 ms.
    """
    w = platform_weight
    return WrenchSchedule(
        (
            WrenchEvent(2.0, 3.0, (0.10 * w, -0.05 * w, -0.20 * w), (0.0, 0.05 * w, 0.0)),
            WrenchEvent(6.0, 0.02, (0.0, 2.0 * w, 0.0), (0.0, 0.0, 0.0)),
            WrenchEvent(8.0, 0.05, (0.0, 0.0, 0.0), (0.0, 0.0, 0.5 * w)),
        )
    )
