"""The nominal model of the electric Stewart platform: the platform's as for force legs, plus the
legs' motor and screw data (:class:`~stewart_gym.models.electric.ElectricLegSpec`), the constants a
drive designer reads off the data sheets."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from stewart_gym.models.electric import ElectricLegSpec
from stewart_gym.models.platform_model import StewartPlatformModel
from stewart_gym.models.rotations import FloatArray
from stewart_gym.validation import ConfigurationError


@dataclass(frozen=True)
class ElectricPlatformModel(StewartPlatformModel):
    """A :class:`~stewart_gym.models.platform_model.StewartPlatformModel` whose legs are DC motors
    on ball screws: ``force_limit`` is a leg's stall thrust at full voltage (N), the action is the
    armature voltage (``effort_unit`` "V", ``effort_limits`` the bus voltage), and ``electric``
    holds the legs' data (the nominal values: the simulated legs are the same)."""

    electric: ElectricLegSpec | None = None

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.electric is None:
            raise ConfigurationError("an electric platform model needs its leg data")

    @property
    def leg(self) -> ElectricLegSpec:
        """The legs' data (never None once built)."""
        assert self.electric is not None
        return self.electric

    @property
    def effort_limits(self) -> FloatArray:
        """Armature voltage of ``u = ±1`` per leg, V."""
        return np.full(6, float(self.leg.supply_voltage))

    effort_unit = "V"

    def leg_space_inertia(self, position: FloatArray, rotation: FloatArray) -> FloatArray:
        """The force legs' leg-space inertia plus each rotor's reflected mass on the diagonal, kg."""
        rigid = super().leg_space_inertia(position, rotation)
        return np.asarray(rigid + self.leg.reflected_mass * np.eye(6), dtype=np.float64)
