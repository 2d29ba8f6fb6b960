"""The pneumatic leg against closed forms: the orifice law's constants and a published flow, the
choked fill time, independent integrations of the fill and of the mass and energy balances of
a valve-driven cycle, the isentropic closed form with the valves shut, and the seed 002
constants derived from the truth."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from stewart_gym.actuators.pneumatic import PneumaticActuator
from stewart_gym.models.pneumatic import (
    AIR,
    ANR_DENSITY,
    ATMOSPHERE,
    PneumaticLegSpec,
    Seed002LegModel,
    choked_fill_time,
    flow_constants,
    orifice_mass_flow,
)
from stewart_gym.validation import ConfigurationError

STROKE = (0.8, 1.3)
MID = 1.05
DT = 1e-3


def _blocked(
    spec: PneumaticLegSpec, pressures: tuple[float, float], length: float = MID
) -> PneumaticActuator:
    """An actuator with every piston at ``length`` and the chambers at ``pressures`` (p, n)."""
    actuator = PneumaticActuator(spec, STROKE)
    actuator.place(np.full(6, length))
    actuator.reset()
    actuator.set_chambers(np.repeat(np.array(pressures, dtype=float), 6), np.full(6, length))
    return actuator


def test_orifice_constants_match_richer_hurmuzlu() -> None:
    """R&H 2000 print C1 = 0.040418, C2 = 0.156174 and P_cr = 0.528 for air (k 1.4, R 287)."""
    gas = flow_constants(1.4, 287.0)
    assert gas.c1 == pytest.approx(0.040418, rel=2e-5)
    assert gas.c2 == pytest.approx(0.156174, rel=2e-5)
    assert gas.critical_ratio == pytest.approx(0.5283, abs=1e-4)
    with pytest.raises(ConfigurationError, match="heat_ratio"):
        flow_constants(1.0)


def test_orifice_law_is_continuous_at_the_critical_ratio_and_zero_without_a_drop() -> None:
    r = AIR.critical_ratio
    below = orifice_mass_flow(1.0, 1.0, r * (1 - 1e-9), 1.0)
    above = orifice_mass_flow(1.0, 1.0, r * (1 + 1e-9), 1.0)
    assert float(above) == pytest.approx(float(below), rel=1e-6)
    assert float(orifice_mass_flow(1.0, 5e5, 5e5, 293.15)) == 0.0


def test_published_valve_flow_richer_hurmuzlu() -> None:
    """R&H's valve fully open (14 holes of 0.8 mm radius, C_f 0.25) from 5 bar at 293.15 K chokes
    at 8.31 g/s (the figure of Alek-A/PneumAct's plant with their constants)."""
    area = 0.25 * 14 * math.pi * 0.8e-3**2
    flow = orifice_mass_flow(area, 5e5, ATMOSPHERE, 293.15, flow_constants(1.4, 287.06))
    assert float(flow) == pytest.approx(8.31e-3, rel=2e-3)


def test_default_valve_is_a_700_l_per_min_valve() -> None:
    spec = PneumaticLegSpec()
    assert spec.choked_flow() / ANR_DENSITY * 60_000 == pytest.approx(706, rel=0.01)


def test_choked_fill_time_of_richer_hurmuzlus_chamber() -> None:
    """The notes' figure: their 19 mm cylinder blocked at mid-stroke (11.0 cm³) fills from 1 bar
    to the choke limit 0.528 P_s of a 5 bar supply in 1.85 ms."""
    spec = PneumaticLegSpec(supply_pressure=5e5, valve_area=0.25 * 14 * math.pi * 0.8e-3**2)
    assert choked_fill_time(11.0e-6, 1e5, spec, flow_constants(1.4, 287.06)) == pytest.approx(
        1.85e-3, rel=0.01
    )


def test_blocked_piston_fill_against_the_closed_form_and_an_independent_integrator() -> None:
    """The extend chamber of a blocked leg, valve fully open, from atmospheric pressure: it
    crosses the critical pressure at the closed-form choked time (within one step) and follows
    scipy's adaptive integration of the same adiabatic filling ODE to within 0.3 %."""
    spec = PneumaticLegSpec(null_leak=0.0, valve_time_constant=0.0)  # the spool opens at once
    actuator = _blocked(spec, (ATMOSPHERE, ATMOSPHERE))
    volume = float(actuator.chamber_volumes(np.full(6, MID))[0])
    actuator.set_command(np.ones(6))
    still = np.zeros(6)
    times, pressures = [0.0], [ATMOSPHERE]
    for k in range(1, 401):
        actuator.step(DT, np.full(6, MID), still)
        times.append(k * DT)
        pressures.append(float(actuator.pressures[0]))
    trace = np.array(pressures)
    crossing = float(np.interp(AIR.critical_ratio * spec.supply_pressure, trace, times))
    assert crossing == pytest.approx(choked_fill_time(volume, ATMOSPHERE, spec), abs=DT)

    def rate(_t: float, p: np.ndarray) -> np.ndarray:
        flow = orifice_mass_flow(
            spec.valve_area, spec.supply_pressure, min(p[0], spec.supply_pressure), 293.15
        )
        return np.array([AIR.heat_ratio * AIR.gas_constant * 293.15 * float(flow) / volume])

    reference = solve_ivp(rate, (0.0, 0.4), [ATMOSPHERE], t_eval=times, rtol=1e-9, atol=1.0, max_step=1e-3)
    assert np.max(np.abs(trace - reference.y[0]) / reference.y[0]) < 3e-3
    assert trace[-1] <= spec.supply_pressure and trace[-1] > 0.99 * spec.supply_pressure


def _hand_volumes(spec: PneumaticLegSpec, length: float) -> tuple[float, float]:
    """Extend and retract chamber volumes at ``length`` from the cylinder's data, by hand (the
    through-rod piston's annulus on both sides), m³."""
    annulus = math.pi / 4 * (spec.bore**2 - spec.rod_diameter**2)
    return (
        spec.dead_volume + annulus * (length - STROKE[0]),
        spec.dead_volume + annulus * (STROKE[1] - length),
    )


def _reference_chamber(
    spec: PneumaticLegSpec, p: float, volume: float, mass: float, supply_area: float, exhaust_area: float
) -> tuple[float, float]:
    """Net mass flow (kg/s) and enthalpy flow over c_p (kg K/s) into one chamber through its supply
    and exhaust orifices (R&H's orifice law, each oriented by its pressures: inflow at the supply
    temperature, outflow at the chamber's own ``T = p V / (m R)``)."""
    T, T_s = p * volume / (mass * AIR.gas_constant), spec.supply_temperature
    flow = heat = 0.0
    for area, reservoir in ((supply_area, spec.supply_pressure), (exhaust_area, spec.exhaust_pressure)):
        if area == 0.0:
            continue
        if p <= reservoir:
            q = float(orifice_mass_flow(area, reservoir, p, T_s))
            flow, heat = flow + q, heat + q * T_s
        else:
            q = float(orifice_mass_flow(area, p, reservoir, T))
            flow, heat = flow - q, heat - q * T
    return flow, heat


def _valve_cycle(dt: float) -> tuple[np.ndarray, np.ndarray]:
    """One leg's two chambers over a 0.5 s cycle: the piston on ``MID + 60 mm sin ωt``, the valve
    commanded ``0.3 sin 3ωt`` (held over each step), from 4 and 3 bar. Returns, per step, the
    actuator's (m_p, U_p, m_n, U_n, H) with ``U = pV/(k-1)`` at the hand volumes and ``H`` the
    enthalpy it booked in, summed; and the same from scipy's integration, at rtol 1e-10, of the
    conservation laws in their own form: ``ṁ = Σ ṁ_o``, ``U̇ = c_p Σ ṁ_o T_o - p V̇``, and the
    spool's lag ``ẋ = (u - x) / τ``."""
    spec = PneumaticLegSpec()
    actuator = _blocked(spec, (4.0e5, 3.0e5))
    k, R, tau = AIR.heat_ratio, AIR.gas_constant, spec.valve_time_constant
    cp = k * R / (k - 1)
    period, amplitude = 0.5, 0.06
    omega = 2 * math.pi / period
    annulus = math.pi / 4 * (spec.bore**2 - spec.rod_diameter**2)

    def rhs(t: float, y: np.ndarray, command: float) -> list[float]:
        spool, m_p, u_p, m_n, u_n, _ = y
        v_p, v_n = _hand_volumes(spec, MID + amplitude * math.sin(omega * t))
        dv = annulus * amplitude * omega * math.cos(omega * t)  # dV_p/dt = -dV_n/dt
        p_p, p_n = (k - 1) * u_p / v_p, (k - 1) * u_n / v_n
        opening = spec.valve_area * abs(spool)
        to_supply, to_exhaust = (opening, 0.0) if spool > 0.0 else (0.0, opening)
        flow_p, heat_p = _reference_chamber(spec, p_p, v_p, m_p, to_supply, to_exhaust)
        flow_n, heat_n = _reference_chamber(spec, p_n, v_n, m_n, to_exhaust, to_supply)
        return [
            (command - spool) / tau,
            flow_p,
            cp * heat_p - p_p * dv,
            flow_n,
            cp * heat_n + p_n * dv,
            cp * (heat_p + heat_n),
        ]

    v_p, v_n = _hand_volumes(spec, MID)
    T_s = spec.supply_temperature
    y = np.array([0.0, 4.0e5 * v_p / (R * T_s), 4.0e5 * v_p / (k - 1), 3.0e5 * v_n / (R * T_s)])
    y = np.append(y, [3.0e5 * v_n / (k - 1), 0.0])
    ours, reference, enthalpy = [], [], 0.0
    for step in range(1, round(period / dt) + 1):
        t = step * dt
        command = 0.3 * math.sin(3 * omega * t)
        length = MID + amplitude * math.sin(omega * t)
        actuator.set_command(np.full(6, command))
        actuator.step(dt, np.full(6, length), np.zeros(6))
        enthalpy += float(actuator.last_enthalpy_flows[[0, 6]].sum()) * dt
        tolerance = 1e-14 * np.abs(y) + 1e-15
        y = solve_ivp(rhs, (t - dt, t), y, args=(command,), rtol=1e-10, atol=tolerance).y[:, -1]
        v_p, v_n = _hand_volumes(spec, length)
        p, m = actuator.pressures, actuator.masses
        ours.append([m[0], p[0] * v_p / (k - 1), m[6], p[6] * v_n / (k - 1), enthalpy])
        reference.append(y[1:])
    return np.array(ours), np.array(reference)


def test_valve_cycle_keeps_mass_and_energy_as_an_independent_integration_of_the_balances() -> None:
    """A valve-driven cycle of a moving piston (chambers filling choked and subsonic, venting
    choked, the extend chamber pushed briefly past the supply and flowing back): each chamber's
    gas mass and internal energy pV/(k-1), and the enthalpy the actuator books in, follow
    scipy's tight integration of the mass and energy balances written in conservation form (the
    actuator steps pressure and mass instead, split into a closed-form piston stroke and an
    explicit flow step). At 1 ms the largest error is under 1 % of each quantity's swing over the
    cycle (measured 0.37-0.55 %; 0.05-0.10 % of the values themselves: the bound is twice the
    worst, and a flow, heat or pressure-rate term 5 % off makes 2-6 %), and halving the step
    halves it (measured ratios 0.51-0.53, asserted 0.5 ± 0.1: the split is first order)."""
    errors = []
    for dt in (1e-3, 5e-4):
        ours, reference = _valve_cycle(dt)
        swing = np.ptp(reference, axis=0)
        assert swing[0] > 0.05 * reference[0, 0] and swing[2] > 0.05 * reference[0, 2]  # air did move
        errors.append(np.max(np.abs(ours - reference), axis=0) / swing)
    coarse, fine = errors
    assert np.all(coarse < 1e-2), coarse
    np.testing.assert_allclose(fine / coarse, 0.5, atol=0.1)


def test_shut_valves_follow_the_isentropic_closed_form_along_a_piston_path() -> None:
    """Valves shut, no leak: each chamber is a closed adiabatic gas spring, so at every step of
    an aperiodic piston path (up to 150 mm either way of mid-stroke: the extend chamber's volume
    swings 3.3:1, its pressure from 2.4 to 12.6 bar) its pressure is ``p₀ (V₀/V)^k`` and its
    temperature ``T₀ (V₀/V)^(k-1)``, with the volumes from the cylinder's data, to 1e-12
    (measured 4e-15, rounding); no mass moves; and the frictionless leg force is the closed
    form's pressure force. (A whole cycle back to the start, the old form of this test, cannot
    tell: any per-step pressure ratio that depends on the volumes alone comes back.)"""
    spec = PneumaticLegSpec(null_leak=0.0, viscous_friction=0.0, coulomb_friction=0.0)
    actuator = _blocked(spec, (4.0e5, 3.0e5))
    k, T_s = AIR.heat_ratio, spec.supply_temperature
    start_p, start_v = np.array([4.0e5, 3.0e5]), np.array(_hand_volumes(spec, MID))
    mass = actuator.masses
    annulus = math.pi / 4 * (spec.bore**2 - spec.rod_diameter**2)
    ratios = []
    for step in range(1, 801):
        t = step * DT
        length = MID + 0.11 * math.sin(2 * math.pi * 1.3 * t) + 0.04 * math.sin(2 * math.pi * 3.1 * t)
        force = actuator.step(DT, np.full(6, length), np.full(6, 0.1))[0]
        ratio = start_v / np.array(_hand_volumes(spec, length))
        ratios.append(ratio)
        p = actuator.pressures[[0, 6]]
        np.testing.assert_allclose(p, start_p * ratio**k, rtol=1e-12)
        np.testing.assert_allclose(actuator.temperatures()[[0, 6]], T_s * ratio ** (k - 1), rtol=1e-12)
        assert force == pytest.approx(annulus * (p[0] - p[1]), rel=1e-9)
    np.testing.assert_array_equal(actuator.masses, mass)
    extend = np.array(ratios)[:, 0]
    assert extend.max() / extend.min() > 3.2  # the path did squeeze the gas


def test_no_nan_or_negative_pressure_over_the_command_range() -> None:
    """Random full-range valve commands while the pistons slam between 2 mm from either end at
    up to 1 m/s: pressures stay finite, positive and within what the sources and the
    compression can make."""
    rng = np.random.default_rng(0)
    actuator = _blocked(PneumaticLegSpec(), (3.5e5, 3.5e5))
    lengths = np.full(6, MID)
    volumes = actuator.chamber_volumes(np.array([STROKE[0] + 0.002] * 3 + [STROKE[1] - 0.002] * 3))
    ceiling = (
        6e5 * (volumes.max() / volumes.min()) ** AIR.heat_ratio
    )  # supply air squeezed to the dead volume
    for k in range(5000):
        if k % 50 == 0:
            actuator.set_command(rng.choice([-1.0, 1.0, 0.0], 6) * rng.uniform(0.5, 1.0, 6))
        rates = np.sin(0.01 * k + np.arange(6)) * 1.0
        forces = actuator.step(DT, lengths, rates)
        lengths = np.clip(lengths + rates * DT, STROKE[0] + 0.002, STROKE[1] - 0.002)
        p = actuator.pressures
        assert np.all(np.isfinite(p)) and np.all(np.isfinite(forces))
        assert p.min() > 0.2 * ATMOSPHERE and p.max() < ceiling
        assert np.all(actuator.temperatures() > 100.0)


def test_halving_the_step_changes_the_response_by_under_half_a_percent() -> None:
    """A valve step on a blocked leg then a shut valve while the piston moves: the chamber
    pressures at 1 ms and at 0.5 ms steps agree (the explicit flow step is converged)."""

    def run(dt: float) -> np.ndarray:
        actuator = _blocked(PneumaticLegSpec(), (4.0e5, 3.0e5))
        samples = []
        for k in range(round(0.4 / dt)):
            t = k * dt
            actuator.set_command(np.full(6, 0.5 if t < 0.2 else -0.3))
            length, rate = MID + 0.02 * math.sin(10 * t), 0.2 * math.cos(10 * t)
            actuator.step(dt, np.full(6, length), np.full(6, rate))
            if round(t / 0.01) * 0.01 == pytest.approx(t, abs=dt / 4):
                samples.append(actuator.pressures[[0, 6]])
        return np.array(samples)

    coarse, fine = run(1e-3), run(5e-4)
    assert np.max(np.abs(coarse - fine) / fine) < 5e-3


def test_seed002_constants_from_the_truth_at_home() -> None:
    """Seed 002's Eq. 20 coefficients by hand, and their prediction against the truth: the
    pressure-difference rate of a small valve opening on a blocked leg, and the gas stiffness of
    a small piston displacement with the valve shut (both within 3 %)."""
    spec = PneumaticLegSpec()
    leg = Seed002LegModel.at_operating_point(spec, MID, STROKE, 300.0)
    p_p, p_n = leg.pressures
    v_p, v_n = leg.volumes
    A, k = spec.extend_area, 1.4
    assert p_p - p_n == pytest.approx(300.0 / A)
    assert leg.a == pytest.approx(-k * A * p_p / v_p)
    assert leg.b == pytest.approx(k * A * p_n / v_n)
    assert leg.c == pytest.approx(leg.flow_gain * k * AIR.gas_constant * 293.15 / v_p)
    assert leg.d == pytest.approx(-leg.flow_gain * k * AIR.gas_constant * 293.15 / v_n)
    # valve: ṗ_d = (c - d) V at rest
    actuator = _blocked(PneumaticLegSpec(valve_time_constant=0.0), (p_p, p_n))
    actuator.set_command(np.full(6, 0.05))
    actuator.step(1e-4, np.full(6, MID), np.zeros(6))
    measured = (actuator.pressures[0] - actuator.pressures[6] - (p_p - p_n)) / 1e-4
    assert measured == pytest.approx(leg.pressure_rate_gain * 0.05, rel=0.03)
    # air spring: A ṗ_d = A (a - b) ẋ with the valve shut (friction off to see the gas alone)
    frictionless = PneumaticLegSpec(viscous_friction=0.0, coulomb_friction=0.0)
    actuator = _blocked(frictionless, (p_p, p_n))
    force0 = actuator.step(1e-3, np.full(6, MID), np.zeros(6))[0]
    force1 = actuator.step(1e-3, np.full(6, MID + 1e-4), np.zeros(6))[0]  # 0.1 mm extension
    assert -(force1 - force0) / 1e-4 == pytest.approx(leg.gas_stiffness, rel=0.03)


def test_the_leg_spec_refuses_impossible_data() -> None:
    with pytest.raises(ConfigurationError, match="rod_diameter"):
        PneumaticLegSpec(rod_diameter=0.07)
    with pytest.raises(ConfigurationError, match="supply_pressure"):
        PneumaticLegSpec(supply_pressure=0.5e5)
    with pytest.raises(ConfigurationError, match="valve_area"):
        PneumaticLegSpec(valve_area=-1.0)
    with pytest.raises(ConfigurationError, match="rest_pressure"):
        PneumaticActuator(PneumaticLegSpec(), STROKE, rest_pressure=7e5)
    with pytest.raises(ConfigurationError, match="equal piston areas"):
        Seed002LegModel.at_operating_point(PneumaticLegSpec(through_rod=False), MID, STROKE, 0.0)
