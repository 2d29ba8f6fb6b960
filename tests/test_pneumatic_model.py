"""The pneumatic leg against closed forms: the orifice law's constants and a published flow, the
choked fill time, an independent integration of the fill, mass and energy balance, the
isentropic cycle, and the seed 002 constants derived from the truth."""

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


def _cycle(actuator: PneumaticActuator, command: float, steps: int, dt: float = DT) -> dict[str, float]:
    """Move every piston through one sine cycle of ±60 mm about mid-stroke over ``steps`` steps
    with a sinusoidal valve command of amplitude ``command``, and book mass, enthalpy and work
    (the work as the test's own trapezoidal sum of p dV over the leg-length path)."""
    omega = 2 * math.pi / (steps * dt)
    last_volumes = actuator.chamber_volumes(np.full(6, MID))
    mass0 = actuator.masses.sum()
    energy0 = float((actuator.pressures * last_volumes).sum()) / (AIR.heat_ratio - 1)
    inflow = enthalpy = work = 0.0
    for k in range(1, steps + 1):
        t = k * dt
        length = MID + 0.06 * math.sin(omega * t)
        rate = 0.06 * omega * math.cos(omega * t)
        before = actuator.pressures
        actuator.set_command(np.full(6, command * math.sin(3 * omega * t)))
        actuator.step(dt, np.full(6, length), np.full(6, rate))
        volumes = actuator.chamber_volumes(np.full(6, length))
        inflow += float(actuator.last_mass_flows.sum()) * dt
        enthalpy += float(actuator.last_enthalpy_flows.sum()) * dt
        work += float((0.5 * (before + actuator.pressures) * (volumes - last_volumes)).sum())
        last_volumes = volumes
    energy = float((actuator.pressures * last_volumes).sum()) / (AIR.heat_ratio - 1)
    return {
        "mass_change": actuator.masses.sum() - mass0,
        "inflow": inflow,
        "energy_change": energy - energy0,
        "enthalpy": enthalpy,
        "work": work,
    }


def test_mass_and_energy_balance_over_a_cycle() -> None:
    """A valve-driven cycle of moving pistons: the gas mass changes by what the orifices passed
    (to rounding), and the internal energy pV/(k-1) by the enthalpy in minus the work on the
    pistons (to 0.2 % of the enthalpy throughput: the work is the test's own trapezoidal sum)."""
    actuator = _blocked(PneumaticLegSpec(), (4.0e5, 3.0e5))
    book = _cycle(actuator, command=0.3, steps=2000)
    assert book["mass_change"] == pytest.approx(book["inflow"], rel=1e-9, abs=1e-12)
    assert abs(book["inflow"]) > 1e-4  # the valve did move air
    balance = book["energy_change"] - (book["enthalpy"] - book["work"])
    assert abs(balance) < 2e-3 * abs(book["enthalpy"])


def test_shut_valves_give_an_isentropic_cycle() -> None:
    """With the valves shut and no leak each chamber is a closed adiabatic gas spring: after a
    whole cycle of the piston its pressure and temperature return to where they started, and
    along the way p V^k stays constant."""
    actuator = _blocked(PneumaticLegSpec(null_leak=0.0), (4.0e5, 3.0e5))
    start_p, start_t = actuator.pressures, actuator.temperatures()
    invariant = start_p * actuator.chamber_volumes(np.full(6, MID)) ** AIR.heat_ratio
    book = _cycle(actuator, command=0.0, steps=1000)
    assert book["inflow"] == 0.0
    np.testing.assert_allclose(actuator.pressures, start_p, rtol=1e-6)
    np.testing.assert_allclose(actuator.temperatures(), start_t, rtol=1e-6)
    now = actuator.pressures * actuator.chamber_volumes(np.full(6, MID)) ** AIR.heat_ratio
    np.testing.assert_allclose(now, invariant, rtol=1e-9)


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
