"""Disturbances: loads that act on the simulator before each control step, and the wrench
schedules they are made of (the platform envs' ``disturbance`` scenario)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Any, Protocol

import numpy as np

from stewart_gym.models.rotations import FloatArray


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

    def scaled(self, factor: float) -> WrenchSchedule:
        """The schedule with every force and torque ``factor`` times as large (same timing)."""
        return WrenchSchedule(
            tuple(
                replace(
                    e,
                    force=(e.force[0] * factor, e.force[1] * factor, e.force[2] * factor),
                    torque=(e.torque[0] * factor, e.torque[1] * factor, e.torque[2] * factor),
                )
                for e in self.events
            )
        )

    def delayed(self, seconds: float) -> WrenchSchedule:
        """The schedule with every event ``seconds`` later (same loads)."""
        return WrenchSchedule(tuple(replace(e, start=e.start + seconds) for e in self.events))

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


class Disturbance(Protocol):
    """What acts on the simulator before each control step."""

    def apply(self, sim: Any, t: float) -> None:
        """Set the load the simulator holds during the control step that starts at ``t`` (s)."""

    def scaled(self, factor: float) -> Disturbance:
        """The same disturbance with every load ``factor`` times as large."""

    def delayed(self, seconds: float) -> Disturbance:
        """The same disturbance ``seconds`` later."""


@dataclass(frozen=True)
class WrenchDisturbance:
    """A wrench schedule on the moving body, through ``sim.set_external_wrench(force, torque)``."""

    schedule: WrenchSchedule

    def apply(self, sim: Any, t: float) -> None:
        wrench = self.schedule.wrench(t)
        sim.set_external_wrench(wrench[:3], wrench[3:])

    def scaled(self, factor: float) -> WrenchDisturbance:
        return WrenchDisturbance(self.schedule.scaled(factor))

    def delayed(self, seconds: float) -> WrenchDisturbance:
        return WrenchDisturbance(self.schedule.delayed(seconds))


@dataclass(frozen=True)
class JointTorqueDisturbance:
    """Joint torques ``torques(t)`` (N m) through ``sim.set_disturbance``."""

    torques: Callable[[float], FloatArray]
    #: multiplies ``torques(t)``
    factor: float = 1.0
    #: the torques act ``delay`` seconds late: ``torques(t - delay)``, none before
    delay: float = 0.0

    def apply(self, sim: Any, t: float) -> None:
        torques = self.torques(t - self.delay) if t >= self.delay else np.zeros_like(self.torques(0.0))
        sim.set_disturbance(torques if self.factor == 1.0 else self.factor * torques)

    def scaled(self, factor: float) -> JointTorqueDisturbance:
        return replace(self, factor=self.factor * factor)

    def delayed(self, seconds: float) -> JointTorqueDisturbance:
        return replace(self, delay=self.delay + seconds)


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
