"""Scenarios as objects: one interface for every env.

A scenario is a name (``nominal``, ``disturbance``, ``uncertainty``, ``noise``, the same in every
env) and up to three parts, each None unless the scenario has it:

- ``disturbance``: acts on the simulator before each control step, at the env's time
  (:class:`WrenchDisturbance` on a platform, :class:`JointTorqueDisturbance` on an arm);
- ``truth``: how the simulated truth differs from the nominal model (:class:`MassScale`, or an
  env's own perturbation object); ``env.unwrapped.model`` stays nominal;
- ``noise``: :class:`SensorNoise`, Gaussian noise on named measurements, drawn from the env's
  ``np_random`` in a fixed order.

An env describes its three parts once and :func:`select_scenario` keeps the one its scenario
name asks for, so no env branches on the name.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Any, Protocol

import numpy as np

from stewart_gym.models.puma560 import VALID_LINKS
from stewart_gym.models.puma560_urdf import puma560_urdf_text
from stewart_gym.models.rotations import FloatArray
from stewart_gym.validation import ConfigurationError, non_negative, positive

__all__ = [
    "SCENARIOS",
    "Disturbance",
    "JointTorqueDisturbance",
    "LinkMassError",
    "MassScale",
    "Scenario",
    "SensorNoise",
    "WrenchDisturbance",
    "WrenchEvent",
    "WrenchSchedule",
    "check_scenario",
    "platform_disturbance",
    "select_scenario",
]

SCENARIOS: tuple[str, ...] = ("nominal", "disturbance", "uncertainty", "noise")


def check_scenario(scenario: str) -> str:
    """Return ``scenario`` if it is a known scenario name, else raise ``ConfigurationError``."""
    if scenario not in SCENARIOS:
        raise ConfigurationError(f"scenario must be one of {', '.join(SCENARIOS)}; got {scenario!r}")
    return scenario


# ----------------------------------------------------------------------------- disturbances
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


@dataclass(frozen=True)
class WrenchDisturbance:
    """A wrench schedule on the moving body, through ``sim.set_external_wrench(force, torque)``."""

    schedule: WrenchSchedule

    def apply(self, sim: Any, t: float) -> None:
        wrench = self.schedule.wrench(t)
        sim.set_external_wrench(wrench[:3], wrench[3:])

    def scaled(self, factor: float) -> WrenchDisturbance:
        return WrenchDisturbance(self.schedule.scaled(factor))


@dataclass(frozen=True)
class JointTorqueDisturbance:
    """Joint torques ``torques(t)`` (N m) through ``sim.set_disturbance``."""

    torques: Callable[[float], FloatArray]
    #: multiplies ``torques(t)``
    factor: float = 1.0

    def apply(self, sim: Any, t: float) -> None:
        torques = self.torques(t)
        sim.set_disturbance(torques if self.factor == 1.0 else self.factor * torques)

    def scaled(self, factor: float) -> JointTorqueDisturbance:
        return replace(self, factor=self.factor * factor)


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


# ----------------------------------------------------------------------------- truth, noise
@dataclass(frozen=True)
class MassScale:
    """The simulated moving body's mass and inertia are ``scale`` times the nominal ones."""

    scale: float

    def __post_init__(self) -> None:
        positive("mass scale", self.scale)


def _scaled(inertia: tuple[float, float, float], factor: float) -> tuple[float, float, float]:
    return (inertia[0] * factor, inertia[1] * factor, inertia[2] * factor)


@dataclass(frozen=True)
class LinkMassError:
    """A serial arm whose links 2-6 have masses and inertias off by (+, -, +, -, +) ``mass_error``
    (link 1 only turns about its fixed axis), carrying a ``payload_mass`` kg point payload 0.05 m
    out on the flange; then every link's mass and inertia, and the payload, are ``scale`` times
    that (the ``mass_scale`` keyword)."""

    mass_error: float
    payload_mass: float
    signs: tuple[float, ...] = (0.0, 1.0, -1.0, 1.0, -1.0, 1.0)
    scale: float = 1.0

    def __post_init__(self) -> None:
        positive("mass scale", self.scale)

    def links(self) -> tuple[Any, ...]:
        """The perturbed PUMA 560 links."""
        e, k = self.mass_error, self.scale
        return tuple(
            replace(link, mass=link.mass * (1 + s * e) * k, inertia=_scaled(link.inertia, (1 + s * e) * k))
            for link, s in zip(VALID_LINKS, self.signs, strict=True)
        )

    def urdf(self) -> str:
        """URDF text of the perturbed arm and its payload."""
        payload = self.payload_mass * self.scale
        return puma560_urdf_text(self.links(), payload_mass=payload, payload_com=(0.0, 0.0, 0.05))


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


# ----------------------------------------------------------------------------- the scenario
@dataclass(frozen=True)
class Scenario:
    """A scenario name and the parts it has (see the module docstring)."""

    name: str
    disturbance: Disturbance | None = None
    truth: Any = None
    noise: SensorNoise | None = None


def select_scenario(
    name: str,
    *,
    disturbance: Disturbance | None = None,
    truth: Any = None,
    noise: SensorNoise | None = None,
    disturbance_scale: float | None = None,
    noise_scale: float | None = None,
) -> Scenario:
    """The scenario ``name`` of an env whose parts are ``disturbance`` (used by ``disturbance``),
    ``truth`` (by ``uncertainty``) and ``noise`` (by ``noise``); ``ConfigurationError`` on an
    unknown name.

    ``disturbance_scale`` and ``noise_scale`` (the robustness keywords), when not None, set the
    level of the disturbance and of the sensor noise in any scenario, as a multiple of the parts
    given here (0: none); None leaves the choice to the scenario name (1 in its own scenario, 0
    elsewhere).
    """
    check_scenario(name)
    chosen_disturbance = disturbance if name == "disturbance" else None
    if disturbance_scale is not None and disturbance is not None:
        scale = non_negative("disturbance_scale", disturbance_scale)
        chosen_disturbance = None if scale == 0.0 else disturbance.scaled(scale)
    chosen_noise = noise if name == "noise" else None
    if noise_scale is not None and noise is not None:
        scale = non_negative("noise_scale", noise_scale)
        chosen_noise = None if scale == 0.0 else noise.scaled(scale)
    return Scenario(
        name,
        disturbance=chosen_disturbance,
        truth=truth if name == "uncertainty" else None,
        noise=chosen_noise,
    )
