"""Pneumatic cylinder legs: the gas, the valve's orifice law, the leg's data and seed 002's model.

Two models of the same leg live here, as in seed 002 (its §2.2 and §3.2):

- the **truth** physics the simulator integrates (:class:`~stewart_gym.actuators.pneumatic.
  PneumaticActuator`): adiabatic chambers whose volumes follow the piston, valve mass flow by the
  standard compressible orifice law (Richer & Hurmuzlu 2000, Eqs. 39-40: choked below the
  critical pressure ratio 0.528, subsonic above), a spool lag, piston friction;
- the **nominal** model a controller designer has (:class:`Seed002LegModel`): seed 002's Eqs.
  12-24 with mass flow linear in the valve command, ``ṁ = k_v V``, equal piston areas, and the
  coefficients ``a, b, c, d`` of its Eq. 20 frozen at an operating point (the paper treats them
  as constants), derived here from the truth at home.

Units: SI throughout (Pa absolute, m³, kg/s, K).

Sources of the defaults (:class:`PneumaticLegSpec`):

- gas constants: dry air, ``R = 287.058 J/(kg K)``, ``k = 1.4``; ``C₁``, ``C₂`` and ``P_cr`` of the
  orifice law from their closed forms (:func:`flow_constants`), which give R&H's published
  ``C₁ = 0.040418``, ``C₂ = 0.156174``, ``P_cr = 0.5283`` for those constants;
- cylinder: 63 mm bore with a 20 mm through rod (equal areas, as seed 002's Eq. 19 assumes),
  0.5 m stroke: an ISO 15552 size (Festo DSBC-63-500-PPVA-N3 class [knowledge]); 50 cm³ dead
  volume per chamber (end cap, port and a short hose: our estimate);
- supply 6 bar absolute (5 bar gauge) and atmosphere 101325 Pa (seed 002 gives no pressure;
  R&H's test bench ran at 5 bar absolute);
- valve: an effective orifice area ``C_f A = 1.0e-5 m²`` at full opening, which makes a choked
  flow of 14.2 g/s = 708 standard l/min from 6 bar, the rating of a Festo MPYE-5-1/8-HF
  proportional valve (700 l/min [knowledge]); spool lag 1.6 ms, a 100 Hz corner (that valve's
  quoted critical frequency is about 100 Hz [knowledge]); command ±1 is ±5 V about the 5 V null;
- friction: viscous 50 N s/m and Coulomb 20 N per cylinder (R&H's 19 mm cylinder has 4.47 N s/m
  and 0.486 N; scaled by piston area that is 49 N s/m and 5.3 N, and the Coulomb figure is raised
  to a seal friction more usual at 63 mm: our choice). The Coulomb term is smoothed by
  ``tanh(v / 5 mm/s)`` so that it does not chatter at the physics rate.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from stewart_gym.models.rotations import FloatArray
from stewart_gym.validation import ConfigurationError, non_negative, positive

#: specific gas constant of dry air, J/(kg K)
AIR_GAS_CONSTANT = 287.058
#: ratio of specific heats of air
AIR_HEAT_RATIO = 1.4
#: standard atmosphere, Pa
ATMOSPHERE = 101325.0
#: density of air at standard conditions (ISO 8778 ANR: 20 °C, 1 atm), kg/m³, for l/min figures
ANR_DENSITY = ATMOSPHERE / (AIR_GAS_CONSTANT * 293.15)


@dataclass(frozen=True)
class FlowConstants:
    """Constants of the compressible orifice law for one gas (Richer & Hurmuzlu 2000, Eq. 39-40).

    ``ṁ = A P_u / √T_u · ψ(P_d / P_u)`` with ``ψ = C₁`` for ``P_d / P_u ≤ P_cr`` (choked) and
    ``ψ = C₂ r^(1/k) √(1 - r^((k-1)/k))`` above, ``A`` the effective area (discharge coefficient
    times geometric area).
    """

    c1: float
    c2: float
    critical_ratio: float
    heat_ratio: float
    gas_constant: float


def flow_constants(
    heat_ratio: float = AIR_HEAT_RATIO, gas_constant: float = AIR_GAS_CONSTANT
) -> FlowConstants:
    """``C₁ = √(k/R (2/(k+1))^((k+1)/(k-1)))``, ``C₂ = √(2k/(R(k-1)))`` and
    ``P_cr = (2/(k+1))^(k/(k-1))``, the isentropic nozzle's closed forms."""
    k, R = positive("heat_ratio", heat_ratio), positive("gas_constant", gas_constant)
    if k <= 1.0:
        raise ConfigurationError(f"heat_ratio must be > 1, got {k}")
    c1 = math.sqrt(k / R * (2.0 / (k + 1.0)) ** ((k + 1.0) / (k - 1.0)))
    c2 = math.sqrt(2.0 * k / (R * (k - 1.0)))
    return FlowConstants(c1, c2, (2.0 / (k + 1.0)) ** (k / (k - 1.0)), k, R)


AIR = flow_constants()


def orifice_mass_flow(
    area: FloatArray | float,
    upstream: FloatArray | float,
    downstream: FloatArray | float,
    upstream_temperature: FloatArray | float,
    gas: FlowConstants = AIR,
) -> FloatArray:
    """Mass flow, kg/s, through orifices of effective ``area`` (m²) from ``upstream`` to
    ``downstream`` pressure (Pa); it must be ``upstream >= downstream`` (the caller orients the
    flow). Vectorised."""
    upstream = np.asarray(upstream, dtype=float)
    ratio = np.minimum(np.asarray(downstream, dtype=float) / upstream, 1.0)
    k = gas.heat_ratio
    subsonic = gas.c2 * ratio ** (1.0 / k) * np.sqrt(np.maximum(1.0 - ratio ** ((k - 1.0) / k), 0.0))
    psi = np.where(ratio <= gas.critical_ratio, gas.c1, subsonic)
    return np.asarray(area * upstream / np.sqrt(upstream_temperature) * psi, dtype=float)


@dataclass(frozen=True)
class PneumaticLegSpec:
    """Data of one pneumatic leg (all six are identical); the module docstring gives the sources.

    The leg length ``l`` moves the piston: the extend chamber ``p`` (seed 002's ``p_p``) holds
    ``V_p = V_dead + A_p (l - l_min)`` and the retract chamber ``n`` holds
    ``V_n = V_dead + A_n (l_max - l)``, with ``(l_min, l_max)`` the platform's stroke.
    """

    bore: float = 0.063
    rod_diameter: float = 0.020
    through_rod: bool = True
    dead_volume: float = 50e-6
    supply_pressure: float = 6.0e5
    exhaust_pressure: float = ATMOSPHERE
    supply_temperature: float = 293.15
    valve_area: float = 1.0e-5
    valve_time_constant: float = 1.6e-3
    valve_voltage: float = 5.0
    null_leak: float = 0.0
    viscous_friction: float = 50.0
    coulomb_friction: float = 20.0
    friction_velocity: float = 0.005

    def __post_init__(self) -> None:
        for name in ("bore", "dead_volume", "supply_temperature", "valve_area", "valve_voltage"):
            positive(name, getattr(self, name))
        for name in (
            "rod_diameter",
            "valve_time_constant",
            "null_leak",
            "viscous_friction",
            "coulomb_friction",
        ):
            non_negative(name, getattr(self, name))
        positive("friction_velocity", self.friction_velocity)
        if self.rod_diameter >= self.bore:
            raise ConfigurationError(
                f"rod_diameter {self.rod_diameter} m must be below the bore {self.bore} m"
            )
        if not (0.0 < self.exhaust_pressure < self.supply_pressure and math.isfinite(self.supply_pressure)):
            raise ConfigurationError(
                "supply_pressure must exceed exhaust_pressure > 0 (Pa absolute), got "
                f"{self.supply_pressure} and {self.exhaust_pressure}"
            )

    @property
    def extend_area(self) -> float:
        """Piston area of the extend chamber, m² (annular too when the rod passes through)."""
        rod = self.rod_diameter if self.through_rod else 0.0
        return math.pi / 4.0 * (self.bore**2 - rod**2)

    @property
    def retract_area(self) -> float:
        """Piston area of the retract (rod-side) chamber, m²."""
        return math.pi / 4.0 * (self.bore**2 - self.rod_diameter**2)

    @property
    def mid_pressure(self) -> float:
        """Midway between supply and exhaust, Pa: the default mean chamber pressure at rest."""
        return 0.5 * (self.supply_pressure + self.exhaust_pressure)

    @property
    def peak_force(self) -> float:
        """Largest static extending force, extend chamber at supply and retract at exhaust, N."""
        return float(self.leg_force(self.supply_pressure, self.exhaust_pressure))

    def leg_force(
        self, extend_pressure: FloatArray | float, retract_pressure: FloatArray | float
    ) -> FloatArray:
        """Pressure force on the piston (N, positive extends), friction excluded; the atmosphere
        acts on the rod ends outside."""
        atmosphere_area = self.extend_area - self.retract_area
        return np.asarray(
            self.extend_area * np.asarray(extend_pressure)
            - self.retract_area * np.asarray(retract_pressure)
            - ATMOSPHERE * atmosphere_area,
            dtype=float,
        )

    def volumes(self, lengths: FloatArray, stroke: tuple[float, float]) -> tuple[FloatArray, FloatArray]:
        """Extend and retract chamber volumes at leg ``lengths``, m³."""
        low, high = stroke
        return (
            self.dead_volume + self.extend_area * (lengths - low),
            self.dead_volume + self.retract_area * (high - lengths),
        )

    def choked_flow(self) -> float:
        """Mass flow of the fully open valve from supply into a chamber below the critical ratio,
        kg/s."""
        return float(orifice_mass_flow(self.valve_area, self.supply_pressure, 0.0, self.supply_temperature))


def choked_fill_time(
    volume: float, start_pressure: float, spec: PneumaticLegSpec, gas: FlowConstants = AIR
) -> float:
    """Time for a closed chamber of ``volume`` (m³) fed by the fully open valve to rise from
    ``start_pressure`` to the critical pressure ``P_cr P_s``, s: in the choked regime the inflow
    is the constant :meth:`PneumaticLegSpec.choked_flow`, and an adiabatic chamber fed at the
    supply temperature rises at ``dp/dt = k R T_s ṁ / V``."""
    rate = gas.heat_ratio * gas.gas_constant * spec.supply_temperature * spec.choked_flow() / volume
    return (gas.critical_ratio * spec.supply_pressure - start_pressure) / rate


@dataclass(frozen=True)
class Seed002LegModel:
    """Seed 002's leg model (its Eqs. 12-24) with its constants at an operating point.

    ``ṗ_d = (a - b) ẋ + (c - d) V`` and ``M_p ẍ = A p_d - F_fr ẋ``, with ``p_d = p_p - p_n``, ``V``
    the normalised valve command and

    ``a = -γ A p_p / v_p``, ``b = γ A p_n / v_n``, ``c = k_v γ R T_s / v_p``,
    ``d = -k_v γ R T_s / v_n`` (Eq. 20),

    evaluated at :attr:`pressures` and :attr:`volumes`. Seed 002's Eq. 14 prints ẍ on its
    right-hand side where ẋ is meant (friction is viscous); it is read as ẋ here.

    Attributes
    ----------
    area
        Piston area ``A_pn``, m² (equal areas, Eq. 19).
    polytropic_index
        ``γ₁``: 1.4, the adiabatic chambers of the truth.
    flow_gain
        ``k_v``, kg/s per unit command: the truth's orifice flow per unit spool opening at the
        operating point, the mean of the extend chamber's supply inflow and the retract
        chamber's exhaust outflow.
    pressures, volumes
        ``(p_p, p_n)`` (Pa) and ``(v_p, v_n)`` (m³) of the operating point.
    gas_constant, supply_temperature
        ``R_g`` (J/(kg K)) and ``T_s`` (K).
    friction
        ``F_fr``, the viscous coefficient, N s/m (Coulomb friction is not in the paper's model).
    rest_pressure
        The mean chamber pressure the legs start an episode at, Pa.
    valve_voltage
        Volts of a unit command (the action's physical unit).
    """

    area: float
    polytropic_index: float
    flow_gain: float
    pressures: tuple[float, float]
    volumes: tuple[float, float]
    gas_constant: float
    supply_temperature: float
    friction: float
    rest_pressure: float
    valve_voltage: float

    @property
    def a(self) -> float:
        return -self.polytropic_index * self.area * self.pressures[0] / self.volumes[0]

    @property
    def b(self) -> float:
        return self.polytropic_index * self.area * self.pressures[1] / self.volumes[1]

    @property
    def c(self) -> float:
        return (
            self.flow_gain
            * self.polytropic_index
            * self.gas_constant
            * self.supply_temperature
            / self.volumes[0]
        )

    @property
    def d(self) -> float:
        return (
            -self.flow_gain
            * self.polytropic_index
            * self.gas_constant
            * self.supply_temperature
            / self.volumes[1]
        )

    @property
    def pressure_rate_gain(self) -> float:
        """``c - d``: Pa/s of ``ṗ_d`` per unit command."""
        return self.c - self.d

    @property
    def gas_stiffness(self) -> float:
        """``-A (a - b)``, N/m: the stiffness of the trapped air, ``A ṗ_d = -k ẋ`` with the valve shut."""
        return -self.area * (self.a - self.b)

    @classmethod
    def at_operating_point(
        cls,
        spec: PneumaticLegSpec,
        length: float,
        stroke: tuple[float, float],
        force: float,
        rest_pressure: float | None = None,
        gas: FlowConstants = AIR,
    ) -> Seed002LegModel:
        """The constants at leg ``length`` (m) holding ``force`` (N): chambers at
        ``rest_pressure ± force / (2 A)`` (default: midway between supply and exhaust)."""
        if not spec.through_rod:
            raise ConfigurationError("seed 002's model assumes equal piston areas (through_rod=True)")
        area = spec.extend_area
        mean = spec.mid_pressure if rest_pressure is None else rest_pressure
        p_p, p_n = mean + force / (2.0 * area), mean - force / (2.0 * area)
        if not (spec.exhaust_pressure < p_n < p_p < spec.supply_pressure):
            raise ConfigurationError(
                f"a leg force of {force:.0f} N at a mean pressure of {mean:.0f} Pa needs chamber "
                f"pressures {p_p:.0f} and {p_n:.0f} Pa outside (exhaust, supply)"
            )
        v_p, v_n = spec.volumes(np.array([length]), stroke)
        inflow = orifice_mass_flow(spec.valve_area, spec.supply_pressure, p_p, spec.supply_temperature)
        outflow = orifice_mass_flow(spec.valve_area, p_n, spec.exhaust_pressure, spec.supply_temperature)
        return cls(
            area=area,
            polytropic_index=gas.heat_ratio,
            flow_gain=float(0.5 * (inflow + outflow)),
            pressures=(float(p_p), float(p_n)),
            volumes=(float(v_p[0]), float(v_n[0])),
            gas_constant=gas.gas_constant,
            supply_temperature=spec.supply_temperature,
            friction=spec.viscous_friction,
            rest_pressure=float(mean),
            valve_voltage=spec.valve_voltage,
        )
