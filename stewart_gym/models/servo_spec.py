"""Constants of the rotary servo a controller designer knows (datasheet values).

The servo's dynamics live in :mod:`stewart_gym.actuators.servo`; this spec is part of the nominal
model (:class:`~stewart_gym.models.servo_platform_model.ServoPlatformModel`), so it sits with the
models, which import nothing above them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from stewart_gym.models.nominal import STANDARD_GRAVITY
from stewart_gym.validation import ConfigurationError, non_negative, positive


@dataclass(frozen=True)
class ServoSpec:
    """Constants of one servo (all six are identical).

    Attributes
    ----------
    stall_torque : float
        τ_s, N m (MG996R at 6 V: 1.079).
    no_load_speed : float
        ω_0, rad/s (MG996R at 6 V: 0.14 s/60° = 7.48).
    position_gain : float
        k_p of the built-in position loop, 1/rad: full duty at 1/k_p rad of error (20 → 2.9°).
    angle_range : float
        θ_max, rad: the angle command ``u = ±1`` is ``±θ_max``, and the mechanical range.
    armature : float
        Reflected rotor and gear inertia at the output shaft, kg m². Not on the datasheet: our
        estimate for a ~1:200 train on a micro motor of ~5e-9 kg m².
    """

    stall_torque: float = 11.0 * STANDARD_GRAVITY * 1e-2
    no_load_speed: float = math.radians(60.0) / 0.14
    position_gain: float = 20.0
    angle_range: float = math.radians(75.0)
    armature: float = 2.0e-4

    def __post_init__(self) -> None:
        for name in ("stall_torque", "no_load_speed", "position_gain", "angle_range"):
            positive(name, getattr(self, name))
        non_negative("armature", self.armature)
        if self.angle_range >= math.pi / 2:
            raise ConfigurationError(f"angle_range must be below pi/2 (arm vertical), got {self.angle_range}")

    @property
    def back_emf(self) -> float:
        """k_e = τ_s / ω_0, N m s/rad."""
        return self.stall_torque / self.no_load_speed
