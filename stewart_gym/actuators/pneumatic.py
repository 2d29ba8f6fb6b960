"""Six double-acting pneumatic cylinders behind proportional 5/3 valves: the truth of
``StewartPneumatic-v0`` (sources and parameters in :mod:`stewart_gym.models.pneumatic`).

Per leg, the normalised command ``u`` sets the spool through a first-order lag ``τ_v`` (exact
zero-order-hold update); a spool at ``x_v > 0`` opens the extend chamber ``p`` to supply and the
retract chamber ``n`` to exhaust through ``x_v`` times the full effective area (mirrored for
``x_v < 0``; an optional null leak opens every chamber to both a little). Each chamber is an
adiabatic control volume of ideal gas with state ``(pressure, mass)``:

- ``ṁ = Σ ṁ_o`` over its two orifices, each by the compressible orifice law
  (:func:`~stewart_gym.models.pneumatic.orifice_mass_flow`), oriented by the pressures (back
  flow into the supply or in from the exhaust is allowed);
- ``ṗ = (k R / V) Σ ṁ_o T_o - k p V̇ / V``: inflow carries the source temperature ``T_s``, outflow
  the chamber's own ``T = p V / (m R)`` (the energy balance ``d(pV/(k-1))/dt = c_p Σ ṁ_o T_o -
  p V̇``).

Integration, once per physics step ``dt`` for each of the twelve chambers, splits the two terms:

1. the piston's volume change since the last step, from the last leg length to the present one,
   in closed form (isentropic, ``p V^k = const``): it can never make a pressure negative, and a
   closed chamber taken round a cycle comes back exactly;
2. the valve flows at the present volume by explicit Euler, each chamber's step scaled down
   where it would carry the pressure past the reservoir it flows from (flows move a pressure
   towards their source, never beyond: this keeps a nearly full small chamber from
   overshooting), the same scale applied to its mass flow, so that mass and energy stay exactly
   in balance with the flows reported in :attr:`PneumaticActuator.last_mass_flows`.

At the default 1 ms step and the default leg, the stiffest rate is the subsonic flow of a nearly
full chamber (about 300 1/s at the 50 cm³ dead volume, 25 1/s at mid-stroke), inside explicit
Euler's stability (``|λ dt| < 2``); the tests halve the step and compare.

Forces: ``A_p p_p - A_n p_n - p_atm (A_p - A_n)`` minus viscous and smoothed Coulomb friction, at
the pressures reached at the end of the step; the chamber volumes follow the measured leg lengths,
so the simulated piston path is the gas's.
"""

from __future__ import annotations

import math

import numpy as np

from stewart_gym.actuators.base import FloatArray, LegActuator
from stewart_gym.actuators.blocks import StateBlock
from stewart_gym.models.pneumatic import AIR, ATMOSPHERE, FlowConstants, PneumaticLegSpec
from stewart_gym.validation import ConfigurationError

#: the blocks of state a pneumatic leg publishes (names of :attr:`PneumaticActuator.state_blocks`)
PRESSURE_BLOCKS: tuple[str, ...] = ("chamber_pressures_p", "chamber_pressures_n")


class PneumaticActuator(LegActuator):
    """The six pneumatic legs (see the module docstring).

    Parameters
    ----------
    spec
        The leg's data (cylinder, valve, supply, friction).
    stroke
        ``(l_min, l_max)``, the leg lengths of the piston's two ends, m.
    rest_pressure
        Mean chamber pressure of a leg at reset, Pa (default midway between supply and exhaust).
    gas
        The gas's orifice-law constants (air).
    """

    needs_leg_state = True

    def __init__(
        self,
        spec: PneumaticLegSpec,
        stroke: tuple[float, float],
        rest_pressure: float | None = None,
        gas: FlowConstants = AIR,
    ) -> None:
        self.spec, self.gas = spec, gas
        self.stroke = (float(stroke[0]), float(stroke[1]))
        mean = spec.mid_pressure if rest_pressure is None else rest_pressure
        if not (spec.exhaust_pressure < mean < spec.supply_pressure):
            raise ConfigurationError(
                f"rest_pressure must lie between exhaust and supply pressure, got {mean} Pa"
            )
        self.rest_pressure = float(mean)
        self.force_limit = spec.peak_force
        self._force_offset = -(spec.extend_area - spec.retract_area) * ATMOSPHERE
        self._cp = gas.heat_ratio * gas.gas_constant / (gas.heat_ratio - 1.0)
        self._constants = (
            spec.null_leak,
            spec.extend_area,
            spec.retract_area,
            self.stroke[0],
            self.stroke[1],
            spec.dead_volume,
            0.1 * spec.dead_volume,  # a leg past its stroke ends the episode: this only keeps V > 0
            gas.gas_constant,
            gas.heat_ratio,
            spec.supply_temperature,
            spec.supply_pressure,
            spec.exhaust_pressure,
            spec.valve_area,
            self._force_offset,
            spec.viscous_friction,
            spec.coulomb_friction,
            spec.friction_velocity,
            gas.critical_ratio,
            gas.c1,
            gas.c2,
            1.0 / gas.heat_ratio,
            (gas.heat_ratio - 1.0) / gas.heat_ratio,
            spec.valve_area * spec.supply_pressure / math.sqrt(spec.supply_temperature),
            spec.valve_area * spec.exhaust_pressure / math.sqrt(spec.supply_temperature),
        )
        self._command = np.zeros(6)
        self._spool = np.zeros(6)
        self._pressures = np.full(12, self.rest_pressure)
        self._masses = np.zeros(12)
        self._blend_dt, self._blend = -1.0, 1.0
        #: signed net mass flow into each chamber over the last step (p chambers then n), kg/s
        self.last_mass_flows = np.zeros(12)
        #: enthalpy flow into each chamber over the last step, W
        self.last_enthalpy_flows = np.zeros(12)
        self._lengths = np.full(6, 0.5 * (self.stroke[0] + self.stroke[1]))

    # ------------------------------------------------------------------ declarations
    @property
    def state_blocks(self) -> tuple[StateBlock, ...]:
        bound = 2.0 * self.spec.supply_pressure
        scale = 0.5 * (self.spec.supply_pressure - self.spec.exhaust_pressure)
        pressures = tuple(
            StateBlock(name, 6, "Pa", bound, True, scale, self.rest_pressure, text)
            for name, text in (
                ("chamber_pressures_p", "extend-chamber pressures p_p (absolute)"),
                ("chamber_pressures_n", "retract-chamber pressures p_n (absolute)"),
            )
        )
        return (
            *pressures,
            StateBlock("spool_positions", 6, "-", 1.0, False, 1.0, 0.0, "valve spools, ±1 full open"),
        )

    def published_state(self) -> dict[str, FloatArray]:
        p = self._pressures
        return {
            "chamber_pressures_p": p[:6].copy(),
            "chamber_pressures_n": p[6:].copy(),
            "spool_positions": self._spool.copy(),
        }

    # ------------------------------------------------------------------ chamber state
    def chamber_volumes(self, lengths: FloatArray) -> FloatArray:
        """The twelve chamber volumes (p then n) at leg ``lengths``, m³."""
        extend, retract = self.spec.volumes(np.asarray(lengths, dtype=float), self.stroke)
        return np.concatenate((extend, retract))

    @property
    def pressures(self) -> FloatArray:
        """The twelve chamber pressures (p then n), Pa (a copy)."""
        return self._pressures.copy()

    @property
    def masses(self) -> FloatArray:
        """The twelve chamber gas masses (p then n), kg (a copy)."""
        return self._masses.copy()

    def temperatures(self) -> FloatArray:
        """Chamber gas temperatures ``p V / (m R)`` at the last leg lengths, K."""
        return self._pressures * self.chamber_volumes(self._lengths) / (self._masses * self.gas.gas_constant)

    def set_chambers(self, pressures: FloatArray, lengths: FloatArray) -> None:
        """Put the chambers (p then n) at ``pressures`` (Pa) and the supply temperature, the legs
        at ``lengths`` (m)."""
        pressures = np.asarray(pressures, dtype=float)
        if pressures.shape != (12,) or not np.all(np.isfinite(pressures)) or np.any(pressures <= 0.0):
            raise ConfigurationError("chamber pressures must be 12 positive finite values in Pa")
        self._lengths = np.asarray(lengths, dtype=float).copy()
        self._pressures = pressures.copy()
        volumes = self.chamber_volumes(self._lengths)
        self._masses = pressures * volumes / (self.gas.gas_constant * self.spec.supply_temperature)

    def hold_pressures(self, forces: FloatArray) -> FloatArray:
        """Chamber pressures (p then n) about ``rest_pressure`` that make the leg ``forces`` (N),
        clipped 1 kPa inside (exhaust, supply)."""
        spec = self.spec
        a_p, a_n = spec.extend_area, spec.retract_area
        half = (np.asarray(forces, dtype=float) - (a_p - a_n) * (self.rest_pressure - ATMOSPHERE)) / (
            a_p + a_n
        )
        low, high = spec.exhaust_pressure + 1e3, spec.supply_pressure - 1e3
        return np.clip(np.concatenate((self.rest_pressure + half, self.rest_pressure - half)), low, high)

    # ------------------------------------------------------------------ LegActuator
    def place(self, leg_lengths: FloatArray) -> None:
        self._lengths = np.asarray(leg_lengths, dtype=float).copy()

    def reset(self, initial_force: FloatArray | None = None) -> None:
        """Valves shut; the chambers at :meth:`hold_pressures` of ``initial_force`` (zero if
        None) and the supply temperature, at the leg lengths of the last step."""
        self._command = np.zeros(6)
        self._spool = np.zeros(6)
        self.set_chambers(
            self.hold_pressures(np.zeros(6) if initial_force is None else initial_force), self._lengths
        )
        self.last_mass_flows = np.zeros(12)
        self.last_enthalpy_flows = np.zeros(12)

    def set_command(self, command: FloatArray) -> None:
        self._command = np.asarray(command, dtype=float)

    def step(self, dt: float, leg_lengths: FloatArray, leg_rates: FloatArray) -> FloatArray:
        # Scalar arithmetic, the chamber law written out once for both chambers of a leg: on
        # twelve chambers it is several times faster than numpy, whose per-call overhead
        # dominates arrays this small (the benchmark: benchmarks/leg_actuator_speed.py).
        if self._blend_dt != dt:
            tau = self.spec.valve_time_constant
            self._blend_dt, self._blend = dt, 1.0 if tau == 0.0 else 1.0 - math.exp(-dt / tau)
        blend = self._blend
        (
            leak,
            area_p,
            area_n,
            low,
            high,
            dead,
            floor,
            R,
            k,
            T_s,
            P_s,
            P_e,
            valve,
            offset,
            viscous,
            coulomb,
            slip,
            critical,
            c1,
            c2,
            inverse_k,
            exponent,
            supply_gain,
            exhaust_gain,
        ) = self._constants
        rise_factor, cp = k * R * dt, self._cp
        sqrt = math.sqrt
        lengths, rates = np.asarray(leg_lengths, dtype=float), np.asarray(leg_rates, dtype=float)
        length_list, rate_list, before = lengths.tolist(), rates.tolist(), self._lengths.tolist()
        command, spool = self._command.tolist(), self._spool.tolist()
        pressures, masses = self._pressures.tolist(), self._masses.tolist()
        flows, heats, forces = [0.0] * 12, [0.0] * 12, [0.0] * 6
        for i in range(6):
            x = spool[i] = spool[i] + blend * (command[i] - spool[i])
            extending, retracting = (x + leak, leak) if x > 0.0 else (leak, leak - x)
            length, was = length_list[i], before[i]
            for c, last_volume, volume, supply_open, exhaust_open in (
                (i, dead + area_p * (was - low), dead + area_p * (length - low), extending, retracting),
                (i + 6, dead + area_n * (high - was), dead + area_n * (high - length), retracting, extending),
            ):
                volume = volume if volume > floor else floor
                last_volume = last_volume if last_volume > floor else floor
                m = masses[c]
                p = pressures[c] * (last_volume / volume) ** k  # isentropic, closed form
                T = p * volume / (m * R)
                # supply orifice: in at T_s, or back out at T above the supply pressure (a shut
                # orifice, the other side of the spool, passes nothing: skip it)
                if supply_open == 0.0:
                    supply = supply_heat = 0.0
                else:
                    filling = p <= P_s
                    r = p / P_s if filling else P_s / p
                    psi = c1 if r <= critical else c2 * r**inverse_k * sqrt(1.0 - r**exponent)
                    if filling:
                        supply = supply_gain * supply_open * psi
                        supply_heat = supply * T_s
                    else:
                        supply = -valve * supply_open * p / sqrt(T) * psi
                        supply_heat = supply * T
                # exhaust orifice: out at T, or in from the exhaust at T_s below it
                if exhaust_open == 0.0:
                    exhaust = exhaust_heat = 0.0
                else:
                    venting = p >= P_e
                    r = P_e / p if venting else p / P_e
                    psi = c1 if r <= critical else c2 * r**inverse_k * sqrt(1.0 - r**exponent)
                    if venting:
                        exhaust = valve * exhaust_open * p / sqrt(T) * psi
                        exhaust_heat = exhaust * T
                    else:
                        exhaust = -exhaust_gain * exhaust_open * psi
                        exhaust_heat = exhaust * T_s
                flow, heat = supply - exhaust, supply_heat - exhaust_heat
                rise = rise_factor * heat / volume
                top = p if p > P_s else P_s
                bottom = p if p < P_e else P_e
                if p + rise > top:  # flows move a pressure towards their source, never beyond
                    scale = (top - p) / rise
                    flow, heat, rise = scale * flow, scale * heat, top - p
                elif p + rise < bottom:
                    scale = (bottom - p) / rise
                    flow, heat, rise = scale * flow, scale * heat, bottom - p
                pressures[c], masses[c], flows[c], heats[c] = p + rise, m + dt * flow, flow, cp * heat
            rate = rate_list[i]
            friction = viscous * rate + coulomb * math.tanh(rate / slip)
            forces[i] = area_p * pressures[i] - area_n * pressures[i + 6] + offset - friction
        self._spool = np.array(spool)
        self._pressures, self._masses = np.array(pressures), np.array(masses)
        self.last_mass_flows, self.last_enthalpy_flows = np.array(flows), np.array(heats)
        self._lengths = lengths
        return np.array(forces)

    def get_state(self) -> FloatArray:
        return np.concatenate((self._command, self._spool, self._pressures, self._masses, self._lengths))

    def set_state(self, state: FloatArray) -> None:
        state = np.asarray(state, dtype=float)
        self._command, self._spool = state[:6].copy(), state[6:12].copy()
        self._pressures, self._masses = state[12:24].copy(), state[24:36].copy()
        self._lengths = state[36:42].copy()
