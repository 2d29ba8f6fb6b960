"""The nominal model of the hydraulic Stewart platform: the platform's as for force legs, plus the
legs' valve-cylinder data (:class:`~stewart_gym.models.hydraulic.HydraulicLegSpec`), the constants a
controller designer reads off the data sheets."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from stewart_gym.models.hydraulic import HydraulicLegSpec
from stewart_gym.models.platform_model import StewartPlatformModel
from stewart_gym.models.rotations import FloatArray
from stewart_gym.validation import ConfigurationError


@dataclass(frozen=True)
class HydraulicPlatformModel(StewartPlatformModel):
    """A :class:`~stewart_gym.models.platform_model.StewartPlatformModel` whose legs are
    valve-controlled cylinders: ``force_limit`` is a leg's largest static force (N), the action is
    the servovalve's command, the torque-motor current as a fraction of ``rated_current``
    (``effort_unit`` "mA"; ``±1`` sets the spool to full opening), and ``hydraulic`` holds the
    leg's data (the nominal values: the simulated legs are the same).

    ``rated_current`` is 15 mA, the rated current of a Moog G761-series servovalve with its coils
    in parallel [knowledge]; it only scales the reported effort."""

    hydraulic: HydraulicLegSpec | None = None
    rated_current: float = 15.0

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.hydraulic is None:
            raise ConfigurationError("a hydraulic platform model needs its leg data")

    @property
    def leg(self) -> HydraulicLegSpec:
        """The legs' data (never None once built)."""
        assert self.hydraulic is not None
        return self.hydraulic

    @property
    def effort_limits(self) -> FloatArray:
        """Valve current of ``u = ±1`` per leg (the spool fully open), mA."""
        return np.full(6, float(self.rated_current))

    effort_unit = "mA"

    def chamber_volumes(self, lengths: FloatArray) -> tuple[FloatArray, FloatArray]:
        """Chamber volumes ``(V_A, V_B)`` at leg ``lengths``, m³."""
        return self.leg.volumes(lengths, self.stroke)
