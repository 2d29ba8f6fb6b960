"""The nominal model of the pneumatic Stewart platform: the platform's as for force legs, plus
seed 002's leg model (:class:`~stewart_gym.models.pneumatic.Seed002LegModel`)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from stewart_gym.models.platform_model import StewartPlatformModel
from stewart_gym.models.pneumatic import Seed002LegModel
from stewart_gym.models.rotations import FloatArray
from stewart_gym.validation import ConfigurationError


@dataclass(frozen=True)
class PneumaticPlatformModel(StewartPlatformModel):
    """A :class:`~stewart_gym.models.platform_model.StewartPlatformModel` whose legs are
    pneumatic cylinders: ``force_limit`` is a leg's largest static force (N), the action is the
    valve command (``effort_unit`` "V", ``effort_limits`` the valve's ±volts), and ``pneumatic``
    holds seed 002's linear leg model at home, the constants a controller designer derives."""

    pneumatic: Seed002LegModel | None = None

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.pneumatic is None:
            raise ConfigurationError("a pneumatic platform model needs its seed 002 leg model")

    @property
    def leg(self) -> Seed002LegModel:
        """Seed 002's leg model (never None once built)."""
        assert self.pneumatic is not None
        return self.pneumatic

    @property
    def effort_limits(self) -> FloatArray:
        """Valve voltage of ``u = ±1`` per leg, V (about the valve's null)."""
        return np.full(6, float(self.leg.valve_voltage))

    effort_unit = "V"
