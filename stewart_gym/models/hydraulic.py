"""Electrohydraulic servo legs: the leg's data and the closed forms of Merritt's valve-cylinder model.

The model (Merritt 1967, *Hydraulic Control Systems*, ch. 5-6; Jelali & Kroll 2003, *Hydraulic
Servo-systems*, §4.2-4.4), per leg, with chamber A the cap side and B the rod side:

- a critical-centre four-way servovalve whose normalised spool ``x_v ∈ [-1, 1]`` opens A to supply
  and B to tank for ``x_v > 0`` (mirrored for ``x_v < 0``), each land a turbulent orifice
  ``Q = K x_v sgn(Δp) √|Δp|`` (:func:`valve_flows`);
- chamber continuity ``(V/β) ṗ = Q - A ẋ - leakage`` with the volumes following the piston
  (:func:`chamber_pressure_rates`);
- the pressure force ``p_A A_A - p_B A_B`` less viscous and Coulomb friction.

Units: SI, pressures gauge (Pa above atmosphere: the atmosphere's push on the rod end is then
already counted), so the tank sits at about 0 Pa and no pressure can fall below ``-101325 Pa``.

Sources of the defaults (:class:`HydraulicLegSpec`); tags as in ``NOTES-actuators-cueing.md``:

- oil: effective bulk modulus ``β = 1.0 GPa`` (Hopsan's ``HydraulicCylinderC`` and marthoch/
  EngineeringTools' default; 0.7-1.4 GPa is the usual range, Merritt's design figure with some
  entrained air is 0.69 GPa [knowledge]), density 870 kg/m³ (mineral ISO VG 32-46 oil
  [knowledge]; Hopsan uses 890);
- valve: critical centre, rated 38 l/min (10 US gpm) at the standard 70 bar total drop, 35 bar
  per land (the rating convention of marthoch/EngineeringTools ``proportionalValve.py``; the flow
  is a Moog G761-3004 class servovalve's [knowledge]); discharge coefficient 0.61, the
  sharp-edged orifice value (Merritt §3 [knowledge]; Hopsan uses 0.67); spool first order,
  ``τ_v = 3 ms`` (a 53 Hz corner: a flapper-nozzle servovalve's bandwidth at full stroke is
  50-100 Hz [knowledge]; Hopsan's valve is second order at 100 rad/s);
- cylinder: 63 mm bore, 35 mm rod (an ISO 6020/2 pair [knowledge]; the notes' simulator-size leg,
  411 rad/s at 100 kg), 0.3 l dead volume per chamber (Hopsan's default, port and hose);
- supply 14 MPa (motion simulators run 14-21 MPa [knowledge]; the KTH exercise in the notes uses
  20 MPa), tank 0 Pa gauge;
- leakage: internal ``C_ip = 1e-13 (m³/s)/Pa``, 0.08 l/min across the full 14 MPa (our choice,
  the order of identified servo-cylinder leakages [knowledge]; Hopsan's default cylinder, 1e-11,
  would pass 8.4 l/min there, a fifth of the valve's rated flow, a worn seal rather than a servo
  leg); external 0 (a servo cylinder is sealed against the outside: the term is kept, off);
- friction: viscous 1000 N s/m (Hopsan's ``B_p``; the KTH exercise uses 200), Coulomb 150 N
  (servo-cylinder seals of this size: our choice), smoothed by ``tanh(v / 5 mm/s)``;
- bounds: a cross-port relief at 10 % above supply and the vacuum floor ``-101325 Pa``; inside
  them no flow passes (our choice; Hopsan clamps its chambers at a cavitation pressure too).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from stewart_gym.models.rotations import FloatArray
from stewart_gym.validation import ConfigurationError, non_negative, positive

#: vacuum in gauge pressure, Pa: no chamber pressure can fall below it
VACUUM_GAUGE = -101325.0
#: the rating convention of servovalves: total drop over both lands at rated flow, Pa (70 bar)
RATED_DROP = 7.0e6
LITRE_PER_MINUTE = 1e-3 / 60.0


def signed_sqrt(value: FloatArray | float) -> FloatArray:
    """``sgn(v) √|v|``, the turbulent orifice's dependence on its pressure drop. Vectorised."""
    value = np.asarray(value, dtype=float)
    return np.asarray(np.sign(value) * np.sqrt(np.abs(value)), dtype=float)


def orifice_flow(
    discharge_coefficient: float, area: FloatArray | float, drop: FloatArray | float, density: float
) -> FloatArray:
    """Volume flow through a sharp-edged orifice, m³/s (Merritt 1967, eq. 3-7).

    Parameters
    ----------
    discharge_coefficient
        ``C_d``, dimensionless.
    area
        Opening area, m².
    drop
        Upstream minus downstream pressure, Pa; a negative drop gives a negative (reverse) flow.
    density
        Oil density, kg/m³.

    Returns
    -------
    numpy.ndarray
        ``C_d A sgn(Δp) √(2|Δp|/ρ)``.
    """
    return np.asarray(
        discharge_coefficient * np.asarray(area) * signed_sqrt(drop) * math.sqrt(2.0 / density),
        dtype=float,
    )


def valve_flows(
    spool: FloatArray | float,
    pressure_a: FloatArray | float,
    pressure_b: FloatArray | float,
    flow_coefficient: float,
    supply: float,
    tank: float,
) -> tuple[FloatArray, FloatArray]:
    """Flows into chambers A and B of a critical-centre four-way valve, m³/s (Merritt 1967, §5.2).

    Parameters
    ----------
    spool
        Normalised spool position, ``±1`` fully open; ``> 0`` connects A to supply and B to tank.
    pressure_a, pressure_b
        Chamber pressures, Pa.
    flow_coefficient
        ``K``, m³/(s √Pa): the flow of one fully open land per square root of its drop.
    supply, tank
        Supply and tank pressures, Pa.

    Returns
    -------
    (numpy.ndarray, numpy.ndarray)
        ``Q_A, Q_B`` (positive into the chamber). For ``x_v ≥ 0``: ``Q_A = K x_v σ(P_s - p_A)``,
        ``Q_B = -K x_v σ(p_B - P_T)``; for ``x_v < 0``: ``Q_A = K x_v σ(p_A - P_T)``,
        ``Q_B = -K x_v σ(P_s - p_B)``, with ``σ = sgn √|·|``, so that a chamber above supply or
        below tank flows back through its open land.
    """
    x = np.asarray(spool, dtype=float)
    p_a, p_b = np.asarray(pressure_a, dtype=float), np.asarray(pressure_b, dtype=float)
    opening = flow_coefficient * np.abs(x)
    forward = x >= 0.0
    q_a = opening * np.where(forward, signed_sqrt(supply - p_a), -signed_sqrt(p_a - tank))
    q_b = opening * np.where(forward, -signed_sqrt(p_b - tank), signed_sqrt(supply - p_b))
    return np.asarray(q_a, dtype=float), np.asarray(q_b, dtype=float)


@dataclass(frozen=True)
class HydraulicLegSpec:
    """Data of one hydraulic leg (all six are identical); the module docstring gives the sources.

    The leg length ``l`` moves the piston: the cap chamber A holds ``V_A = V_0 + A_A (l - l_min)``
    and the rod chamber B ``V_B = V_0 + A_B (l_max - l)``, ``(l_min, l_max)`` the stroke.
    """

    bore: float = 0.063
    rod_diameter: float = 0.035
    dead_volume: float = 0.3e-3
    supply_pressure: float = 14.0e6
    tank_pressure: float = 0.0
    bulk_modulus: float = 1.0e9
    density: float = 870.0
    discharge_coefficient: float = 0.61
    rated_flow: float = 38.0 * LITRE_PER_MINUTE
    rated_drop: float = RATED_DROP
    spool_time_constant: float = 3.0e-3
    internal_leakage: float = 1.0e-13
    external_leakage: float = 0.0
    viscous_friction: float = 1000.0
    coulomb_friction: float = 150.0
    friction_velocity: float = 0.005
    relief_margin: float = 0.1

    def __post_init__(self) -> None:
        for name in (
            "bore",
            "dead_volume",
            "bulk_modulus",
            "density",
            "discharge_coefficient",
            "rated_flow",
            "rated_drop",
            "friction_velocity",
        ):
            positive(name, getattr(self, name))
        for name in (
            "rod_diameter",
            "tank_pressure",
            "spool_time_constant",
            "internal_leakage",
            "external_leakage",
            "viscous_friction",
            "coulomb_friction",
            "relief_margin",
        ):
            non_negative(name, getattr(self, name))
        if self.rod_diameter >= self.bore:
            raise ConfigurationError(
                f"rod_diameter {self.rod_diameter} m must be below the bore {self.bore} m"
            )
        if not (self.supply_pressure > self.tank_pressure and math.isfinite(self.supply_pressure)):
            raise ConfigurationError(
                "supply_pressure must exceed tank_pressure >= 0 (Pa gauge), got "
                f"{self.supply_pressure} and {self.tank_pressure}"
            )

    @property
    def cap_area(self) -> float:
        """Piston area of chamber A, m²."""
        return math.pi / 4.0 * self.bore**2

    @property
    def rod_area(self) -> float:
        """Annular piston area of chamber B, m²."""
        return math.pi / 4.0 * (self.bore**2 - self.rod_diameter**2)

    @property
    def area_ratio(self) -> float:
        """``α = A_B / A_A``."""
        return self.rod_area / self.cap_area

    @property
    def flow_coefficient(self) -> float:
        """``K``, m³/(s √Pa): rated flow over the root of the rated drop of one land (half the total)."""
        return self.rated_flow / math.sqrt(0.5 * self.rated_drop)

    @property
    def opening_area(self) -> float:
        """Area of one land fully open, m²: ``K = C_d A_v √(2/ρ)`` solved for ``A_v`` (the area
        gradient times the spool stroke)."""
        return self.flow_coefficient / (self.discharge_coefficient * math.sqrt(2.0 / self.density))

    @property
    def mean_pressure(self) -> float:
        """Midway between supply and tank, Pa: the mean chamber pressure at rest."""
        return 0.5 * (self.supply_pressure + self.tank_pressure)

    @property
    def pressure_bounds(self) -> tuple[float, float]:
        """``(floor, ceiling)``, Pa: vacuum and the relief's setting above supply."""
        span = self.supply_pressure - self.tank_pressure
        return VACUUM_GAUGE, self.supply_pressure + self.relief_margin * span

    @property
    def force_limit(self) -> float:
        """Largest static force magnitude, N: A at supply and B at tank (extending)."""
        return self.supply_pressure * self.cap_area - self.tank_pressure * self.rod_area

    def pressure_force(self, pressure_a: FloatArray | float, pressure_b: FloatArray | float) -> FloatArray:
        """``p_A A_A - p_B A_B``, N (positive extends), friction excluded."""
        return np.asarray(
            self.cap_area * np.asarray(pressure_a) - self.rod_area * np.asarray(pressure_b), dtype=float
        )

    def hold_pressures(self, forces: FloatArray | float) -> tuple[FloatArray, FloatArray]:
        """Chamber pressures ``(p_A, p_B)`` whose mean is :attr:`mean_pressure` and whose pressure
        force is ``forces`` (N), each clipped to ``[tank, supply]`` (a force beyond that range is
        not met)."""
        mean = self.mean_pressure
        p_a = (np.asarray(forces, dtype=float) + 2.0 * mean * self.rod_area) / (self.cap_area + self.rod_area)
        low, high = self.tank_pressure, self.supply_pressure
        return np.clip(p_a, low, high), np.clip(2.0 * mean - p_a, low, high)

    def volumes(
        self, lengths: FloatArray | float, stroke: tuple[float, float]
    ) -> tuple[FloatArray, FloatArray]:
        """Chamber volumes ``(V_A, V_B)`` at leg ``lengths``, m³."""
        low, high = stroke
        lengths = np.asarray(lengths, dtype=float)
        return (
            self.dead_volume + self.cap_area * (lengths - low),
            self.dead_volume + self.rod_area * (high - lengths),
        )


def chamber_pressure_rates(
    spec: HydraulicLegSpec,
    pressure_a: FloatArray | float,
    pressure_b: FloatArray | float,
    volume_a: FloatArray | float,
    volume_b: FloatArray | float,
    flow_a: FloatArray | float,
    flow_b: FloatArray | float,
    velocity: FloatArray | float,
) -> tuple[FloatArray, FloatArray]:
    """Chamber continuity, Pa/s (Merritt 1967, eq. 6-4; Jelali & Kroll 2003, eq. 4.199).

    Parameters
    ----------
    spec
        The leg (areas, bulk modulus, leakage coefficients, tank pressure).
    pressure_a, pressure_b, volume_a, volume_b
        Chamber pressures (Pa) and volumes (m³).
    flow_a, flow_b
        Valve flows into the chambers, m³/s (:func:`valve_flows`).
    velocity
        Piston (leg extension) velocity, m/s.

    Returns
    -------
    (numpy.ndarray, numpy.ndarray)
        ``ṗ_A = β/V_A (Q_A - A_A ẋ - C_ip (p_A - p_B) - C_ep (p_A - P_T))`` and
        ``ṗ_B = β/V_B (Q_B + A_B ẋ + C_ip (p_A - p_B) - C_ep (p_B - P_T))``.
    """
    p_a, p_b = np.asarray(pressure_a, dtype=float), np.asarray(pressure_b, dtype=float)
    v = np.asarray(velocity, dtype=float)
    internal = spec.internal_leakage * (p_a - p_b)
    tank = spec.tank_pressure
    rate_a = (
        spec.bulk_modulus
        / np.asarray(volume_a)
        * (np.asarray(flow_a) - spec.cap_area * v - internal - spec.external_leakage * (p_a - tank))
    )
    rate_b = (
        spec.bulk_modulus
        / np.asarray(volume_b)
        * (np.asarray(flow_b) + spec.rod_area * v + internal - spec.external_leakage * (p_b - tank))
    )
    return np.asarray(rate_a, dtype=float), np.asarray(rate_b, dtype=float)


def hydraulic_natural_frequency(
    spec: HydraulicLegSpec, length: float, stroke: tuple[float, float], mass: float
) -> float:
    """Hydraulic natural frequency of a mass on the leg with the valve shut, rad/s.

    Parameters
    ----------
    spec
        The leg.
    length
        Leg length (the piston position), m.
    stroke
        ``(l_min, l_max)``, m.
    mass
        Moving mass the leg carries, kg.

    Returns
    -------
    float
        ``ω_h = √(β/m (A_A²/V_A + A_B²/V_B))`` (Jelali & Kroll 2003, eq. 4.247): the two trapped
        oil columns as springs in parallel. With equal areas it is Merritt's
        ``√(β A²/m (1/V_A + 1/V_B))``.
    """
    v_a, v_b = spec.volumes(length, stroke)
    stiffness = spec.bulk_modulus * (spec.cap_area**2 / float(v_a) + spec.rod_area**2 / float(v_b))
    return math.sqrt(stiffness / positive("mass", mass))


def blocked_fill_time(
    volume: float,
    start_pressure: float,
    target_pressure: float,
    conductance: float,
    source_pressure: float,
    bulk_modulus: float,
) -> float:
    """Time for a blocked chamber fed through a fixed orifice to rise from ``start_pressure`` to
    ``target_pressure``, s (no leakage, constant bulk modulus).

    Parameters
    ----------
    volume
        Chamber volume, m³.
    start_pressure, target_pressure
        Pressures, Pa, both below ``source_pressure``.
    conductance
        ``K x_v``, m³/(s √Pa): the open land's flow per root of its drop.
    source_pressure
        Pressure upstream of the orifice (supply), Pa.
    bulk_modulus
        ``β``, Pa.

    Returns
    -------
    float
        From ``ṗ = β K x_v √(P_s - p) / V``: ``√(P_s - p)`` falls linearly at ``β K x_v / (2V)``, so
        ``t = 2V (√(P_s - p_0) - √(P_s - p_1)) / (β K x_v)``; ``p = P_s`` is reached in finite time.
    """
    if not start_pressure <= target_pressure <= source_pressure:
        raise ConfigurationError(
            "blocked_fill_time needs start_pressure <= target_pressure <= source_pressure, got "
            f"{start_pressure}, {target_pressure}, {source_pressure}"
        )
    gap = math.sqrt(source_pressure - start_pressure) - math.sqrt(source_pressure - target_pressure)
    return 2.0 * volume * gap / (bulk_modulus * positive("conductance", conductance))
