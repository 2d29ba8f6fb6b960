"""The public parts a U-P-S leg-platform env is composed from: a :class:`Platform` and a :class:`Leg`.

A leg-platform env (:class:`~stewart_gym.envs.leg_platform.LegPlatformEnv`) is the platform (the
6-6 geometry, the payload, the stroke, the leg sensors and the solver), six legs of one kind (the
actuator, the nominal model the controllers see, the state blocks it observes and their noise, how
an episode starts them), a pose task with its reference family and the scenario parts, put
together by :meth:`~stewart_gym.envs.leg_platform.LegPlatformEnv._assemble`. A new actuator is a
new :class:`Leg` (built by a factory beside its env: ``hydraulic_leg``, ``electric_leg``), not a
copied constructor.
Both parts are plain values: the arithmetic they carry (the platform's model, the leg's nominal
model) is on arrays, never on simulator handles.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field, fields
from typing import Any, TypeVar

import numpy as np

from stewart_gym.actuators.base import LegActuator
from stewart_gym.envs.checks import check_solver_iterations, non_negative
from stewart_gym.models.kinematics import StewartGeometry
from stewart_gym.models.platform_model import LegMassProperties, StewartPlatformModel
from stewart_gym.tasks.pose_layouts import POSE_LAYOUT


@dataclass(frozen=True)
class Platform:
    """The moving platform and what every leg kind shares: the 6-6 ``geometry`` (seed 001's
    motion-simulator layout by default), the payload ``mass`` (kg) and principal ``inertia``
    (kg m²), the legs' ``stroke`` (shortest and longest length, m) and mass properties, the leg
    sensors' noise sigmas in the ``noise`` scenario (m, m/s), the loop-closure gap that ends an
    episode (m) and the PyBullet solver iterations."""

    mass: float = 150.0
    inertia: tuple[float, float, float] = (13.0, 13.0, 11.0)
    stroke: tuple[float, float] = (0.8, 1.3)
    solver_iterations: int = 50
    gap_tolerance: float = 0.002
    leg_length_noise: float = 1e-4
    leg_rate_noise: float = 2e-3
    geometry: StewartGeometry = field(default_factory=StewartGeometry.motion_simulator)
    legs: LegMassProperties = field(default_factory=LegMassProperties)

    def __post_init__(self) -> None:
        check_solver_iterations(self.solver_iterations)
        for name in ("gap_tolerance", "leg_length_noise", "leg_rate_noise"):
            non_negative(name, getattr(self, name))
        object.__setattr__(self, "stroke", (float(self.stroke[0]), float(self.stroke[1])))

    def model_keywords(self, force_limit: float, timing: Any) -> dict[str, Any]:
        """The keywords of a :class:`~stewart_gym.models.platform_model.StewartPlatformModel` (or
        a subclass carrying a leg model) of this platform, with the legs' ``force_limit`` (N) and
        the ``control_dt`` and ``physics_dt`` of ``timing``."""
        return dict(
            geometry=self.geometry,
            platform_mass=self.mass,
            platform_inertia=np.asarray(self.inertia, dtype=float),
            legs=self.legs,
            stroke=self.stroke,
            force_limit=force_limit,
            control_dt=timing.control_dt,
            physics_dt=timing.physics_dt,
        )

    def rigid_model(self, force_limit: float, timing: Any) -> StewartPlatformModel:
        """This platform's nominal model on force legs of ``force_limit`` N."""
        return StewartPlatformModel(**self.model_keywords(force_limit, timing))


@dataclass(frozen=True)
class Leg:
    """Six legs of one kind: everything actuator-specific about a leg-platform env.

    ``actuator`` turns the normalised command into axial forces; ``model`` is the nominal
    platform model the controllers see (its ``effort_unit`` and leg model included); the
    actuator's state blocks named in ``observed_blocks`` end the observation, each with noise
    sigma ``block_noise`` in the ``noise`` scenario, and go into ``info``; ``pose_layout`` is the
    ``observation="pose"`` layout before those blocks; ``starts_loaded`` starts every episode
    with the actuators holding the static leg forces of the initial pose (fluid legs, lagged
    legs); ``rod_mass_follows_payload`` scales the simulated rod mass with the payload error (the
    pneumatic cylinders' piston rods are part of seed 002's moving mass).
    """

    actuator: LegActuator
    model: StewartPlatformModel
    observed_blocks: tuple[str, ...] = ()
    block_noise: float = 0.0
    pose_layout: Mapping[str, slice] = field(default_factory=lambda: dict(POSE_LAYOUT))
    starts_loaded: bool = False
    rod_mass_follows_payload: bool = False

    def __post_init__(self) -> None:
        non_negative("block_noise", self.block_noise)


SpecT = TypeVar("SpecT")


def leg_spec(spec_class: type[SpecT], arguments: Mapping[str, Any], **converted: Any) -> SpecT:
    """A leg's spec dataclass from an env constructor's ``locals()``: every field of
    ``spec_class`` the constructor takes, by name, ``converted`` replacing some (a unit change);
    the fields it does not take keep their defaults."""
    names = {f.name for f in fields(spec_class)}  # type: ignore[arg-type]
    chosen = {name: arguments[name] for name in names if name in arguments}
    return spec_class(**{**chosen, **converted})
