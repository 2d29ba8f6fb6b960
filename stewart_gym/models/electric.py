"""An electric linear actuator: a DC motor turning a ball screw, the leg of most commercial hexapods.

The motor's armature obeys ``L di/dt = V - R i - k_e ω`` and its torque is ``k_t i``; the screw
of lead ``p`` turns the rotor speed into the leg rate, ``ω = (2π/p) ẋ``, and the torque into the
axial force ``F = η (2π/p) k_t i`` (``η`` the screw's efficiency), and reflects the rotor's
inertia ``J`` into the leg as the mass ``J (2π/p)²``. The closed forms a test checks the
simulated leg against are the properties of :class:`ElectricLegSpec`.

Default figures: the class of a 400 W brushless servo motor on a 48 V DC bus driving a
10 mm-lead ball screw (electric cylinders of 3-4 kN peak thrust such as those of small motion
platforms). Per-phase-equivalent DC constants chosen consistent with one another and with that
class [knowledge: catalogue ranges of 60 mm-frame 400 W servo motors: rotor inertia 0.2-0.4
kg cm², torque constant 0.1-0.5 N m/A depending on the winding, electrical time constant 1-3 ms;
ground-ball-screw efficiency about 0.9]: ``k_t = k_e = 0.1`` N m/A (one constant, in SI units,
for a DC machine), ``R = 0.75`` Ω, ``L = 1.5`` mH (``τ = 2`` ms), ``J = 0.3`` kg cm², which give a
stall thrust of 3.62 kN at 48 V, a no-load leg speed of 0.76 m/s and 11.8 kg of reflected mass
per leg.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from stewart_gym.models.rotations import FloatArray
from stewart_gym.validation import ConfigurationError, positive


@dataclass(frozen=True)
class ElectricLegSpec:
    """The motor, drive and screw of one electric leg (SI units throughout).

    ``supply_voltage`` is the drive's bus voltage, the armature voltage of ``u = ±1`` (V);
    ``resistance`` (Ω) and ``inductance`` (H) the armature's; ``torque_constant`` (N m/A, equal
    to the back-EMF constant in V s/rad for a DC machine); ``rotor_inertia`` (kg m²);
    ``screw_lead`` the leg travel per rotor turn (m); ``screw_efficiency`` the share of the
    motor's power the screw passes on, in (0, 1].
    """

    supply_voltage: float = 48.0
    resistance: float = 0.75
    inductance: float = 1.5e-3
    torque_constant: float = 0.1
    rotor_inertia: float = 3.0e-5
    screw_lead: float = 0.01
    screw_efficiency: float = 0.9

    def __post_init__(self) -> None:
        for name in ("supply_voltage", "resistance", "inductance", "torque_constant", "screw_lead"):
            positive(name, getattr(self, name))
        if not (math.isfinite(self.rotor_inertia) and self.rotor_inertia >= 0.0):
            raise ConfigurationError(f"rotor_inertia must be finite and >= 0, got {self.rotor_inertia}")
        if not (0.0 < self.screw_efficiency <= 1.0):
            raise ConfigurationError(f"screw_efficiency must be in (0, 1], got {self.screw_efficiency}")

    @property
    def screw_ratio(self) -> float:
        """Rotor angle per leg travel, ``2π/p``, rad/m."""
        return 2.0 * math.pi / self.screw_lead

    @property
    def force_per_amp(self) -> float:
        """Axial force per armature ampere, ``η (2π/p) k_t``, N/A."""
        return self.screw_efficiency * self.screw_ratio * self.torque_constant

    @property
    def back_emf_per_rate(self) -> float:
        """Back-EMF per leg rate, ``k_e (2π/p)``, V s/m."""
        return self.torque_constant * self.screw_ratio

    @property
    def reflected_mass(self) -> float:
        """The rotor's inertia seen at the leg, ``J (2π/p)²``, kg."""
        return self.rotor_inertia * self.screw_ratio**2

    @property
    def electrical_time_constant(self) -> float:
        """``L / R``, s."""
        return self.inductance / self.resistance

    @property
    def stall_current(self) -> float:
        """Armature current at full voltage and standstill, ``V / R``, A."""
        return self.supply_voltage / self.resistance

    @property
    def stall_force(self) -> float:
        """Axial force at full voltage and standstill, N."""
        return self.force_per_amp * self.stall_current

    @property
    def no_load_rate(self) -> float:
        """Leg rate at full voltage with no load, where the back-EMF meets the supply, m/s."""
        return self.supply_voltage / self.back_emf_per_rate

    @property
    def short_circuit_damping(self) -> float:
        """The viscous coefficient of a leg whose winding is shorted (``V = 0``) in steady state,
        ``η (2π/p)² k_t k_e / R``, N s/m."""
        return self.force_per_amp * self.back_emf_per_rate / self.resistance

    def holding_voltage(self, force: npt.ArrayLike) -> FloatArray:
        """The steady armature voltage that holds ``force`` (N, per leg) at standstill, V."""
        return np.asarray(self.resistance * np.asarray(force, dtype=float) / self.force_per_amp)
