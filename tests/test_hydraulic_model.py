"""The hydraulic leg against closed forms: the valve's orifice flows and its rating, the blocked
piston's pressure build-up, the hydraulic natural frequency of a mass on the leg, an independent
integration of the whole leg, and the actuator's bounds, books and reset."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from stewart_gym.actuators.hydraulic import HydraulicActuator
from stewart_gym.models.hydraulic import (
    LITRE_PER_MINUTE,
    VACUUM_GAUGE,
    HydraulicLegSpec,
    blocked_fill_time,
    chamber_pressure_rates,
    hydraulic_natural_frequency,
    orifice_flow,
    valve_flows,
)
from stewart_gym.validation import ConfigurationError

STROKE = (0.8, 1.3)
MID = 1.05
DT = 1e-3
IDEAL = {"internal_leakage": 0.0, "viscous_friction": 0.0, "coulomb_friction": 0.0}


def _actuator(spec: HydraulicLegSpec, length: float = MID, **kwargs: int) -> HydraulicActuator:
    actuator = HydraulicActuator(spec, STROKE, **kwargs)
    actuator.place(np.full(6, length))
    actuator.reset()
    return actuator


def test_valve_flow_at_its_rating_and_against_the_orifice_law() -> None:
    """A 38 l/min valve passes 38 l/min fully open at 35 bar per land (70 bar total), in both spool
    directions; at 30 % opening and a 9 MPa drop it passes 38 · 0.3 · √(90/35) = 18.28 l/min,
    which is also C_d A √(2Δp/ρ) of the land's area."""
    spec = HydraulicLegSpec()
    ps, k = spec.supply_pressure, spec.flow_coefficient
    q_a, q_b = valve_flows(1.0, ps - 3.5e6, 3.5e6, k, ps, 0.0)
    assert float(q_a) / LITRE_PER_MINUTE == pytest.approx(38.0, rel=1e-12)
    assert float(q_b) / LITRE_PER_MINUTE == pytest.approx(-38.0, rel=1e-12)
    q_a, q_b = valve_flows(-1.0, 3.5e6, ps - 3.5e6, k, ps, 0.0)
    assert float(q_a) / LITRE_PER_MINUTE == pytest.approx(-38.0, rel=1e-12)
    assert float(q_b) / LITRE_PER_MINUTE == pytest.approx(38.0, rel=1e-12)
    q_a, _ = valve_flows(0.3, 5.0e6, 2.0e6, k, ps, 0.0)
    assert float(q_a) / LITRE_PER_MINUTE == pytest.approx(18.28, abs=0.01)
    land = orifice_flow(spec.discharge_coefficient, 0.3 * spec.opening_area, ps - 5.0e6, spec.density)
    assert float(q_a) == pytest.approx(float(land), rel=1e-12)
    assert spec.opening_area == pytest.approx(11.57e-6, rel=1e-3)  # 11.6 mm² per land


def test_valve_flows_reverse_through_an_open_land_and_stop_at_null() -> None:
    """A chamber above supply pushes oil back into the supply; a chamber below tank draws from it;
    a shut spool passes nothing."""
    spec = HydraulicLegSpec()
    ps, k = spec.supply_pressure, spec.flow_coefficient
    q_a, q_b = valve_flows(0.5, ps + 1e6, -0.05e6, k, ps, 0.0)
    assert float(q_a) == pytest.approx(-0.5 * k * 1e3) and float(q_b) == pytest.approx(
        0.5 * k * math.sqrt(5e4)
    )
    q_a, q_b = valve_flows(-0.5, -0.05e6, ps + 1e6, k, ps, 0.0)
    assert float(q_a) == pytest.approx(0.5 * k * math.sqrt(5e4)) and float(q_b) == pytest.approx(
        -0.5 * k * 1e3
    )
    assert np.all(np.array(valve_flows(0.0, 3e6, 9e6, k, ps, 0.0)) == 0.0)


def test_the_actuator_books_the_valve_flow_of_the_closed_form() -> None:
    """A blocked leg, spool held at +0.2 for one 0.1 ms step: the mean valve flow it books equals
    the closed form at the mid-step pressures (to the flow's change over the step)."""
    spec = HydraulicLegSpec(spool_time_constant=0.0, **IDEAL)
    actuator = _actuator(spec)
    actuator.set_chambers(np.repeat([4.0e6, 9.0e6], 6), np.full(6, MID))
    actuator.set_command(np.full(6, 0.2))
    actuator.step(1e-4, np.full(6, MID), np.zeros(6))
    mid = 0.5 * (np.repeat([4.0e6, 9.0e6], 6) + actuator.pressures)
    q_a, q_b = valve_flows(0.2, mid[0], mid[6], spec.flow_coefficient, spec.supply_pressure, 0.0)
    assert actuator.last_valve_flows[0] == pytest.approx(float(q_a), rel=1e-4)
    assert actuator.last_valve_flows[6] == pytest.approx(float(q_b), rel=1e-4)


def test_blocked_fill_time_of_the_notes_example() -> None:
    """The notes' figure: C_d 0.61, a 20 mm land opened 0.1 mm, ρ 870, 0.5 l, β 1 GPa, from 0 to
    a 14 MPa supply: 64.0 ms."""
    conductance = 0.61 * 0.02 * 1e-4 * math.sqrt(2.0 / 870.0)
    assert blocked_fill_time(0.5e-3, 0.0, 14e6, conductance, 14e6, 1e9) == pytest.approx(64.0e-3, abs=0.05e-3)
    with pytest.raises(ConfigurationError, match="blocked_fill_time"):
        blocked_fill_time(0.5e-3, 0.0, 15e6, conductance, 14e6, 1e9)


@pytest.mark.parametrize("opening", [1.0, 0.2])
def test_blocked_piston_pressure_build_up_against_the_analytic_time(opening: float) -> None:
    """A blocked leg at mid-stroke, chambers from tank (A) and supply (B), spool stepped to
    ``opening``: A reaches 90 % of supply, and B falls to 10 %, at the analytic times (16.3 ms
    fully open) to 1e-6: the trapezoidal orifice step is exact for this case, at any step. Then A
    sits at supply without overshoot."""
    spec = HydraulicLegSpec(spool_time_constant=0.0, **IDEAL)
    ps = spec.supply_pressure
    actuator = _actuator(spec)
    actuator.set_chambers(np.repeat([0.0, ps], 6), np.full(6, MID))
    volume_a, volume_b = actuator.chamber_volumes(np.full(6, MID))[[0, 6]]
    conductance = spec.flow_coefficient * opening
    rise = blocked_fill_time(volume_a, 0.0, 0.9 * ps, conductance, ps, spec.bulk_modulus)
    fall = blocked_fill_time(volume_b, 0.0, 0.9 * ps, conductance, ps, spec.bulk_modulus)  # mirror image
    if opening == 1.0:
        assert rise == pytest.approx(16.3e-3, abs=0.05e-3)
    actuator.set_command(np.full(6, opening))
    times, p_a, p_b = [0.0], [0.0], [ps]
    for k in range(1, round(4 * rise / DT) + 1):
        actuator.step(DT, np.full(6, MID), np.zeros(6))
        times.append(k * DT)
        p_a.append(float(actuator.pressures[0]))
        p_b.append(float(actuator.pressures[6]))
    # √(P_s - p_A) and √(p_B) fall linearly in time: interpolate the crossing in them
    root_a = np.sqrt(np.maximum(ps - np.array(p_a), 0.0))
    root_b = np.sqrt(np.maximum(p_b, 0.0))
    crossing_a = float(np.interp(-math.sqrt(0.1 * ps), -root_a, times))
    crossing_b = float(np.interp(-math.sqrt(0.1 * ps), -root_b, times))
    assert crossing_a == pytest.approx(rise, rel=1e-6)
    assert crossing_b == pytest.approx(fall, rel=1e-6)
    assert max(p_a) <= ps and p_a[-1] == pytest.approx(ps, abs=1.0)
    assert min(p_b) > -1e-6  # nor under the tank


@pytest.mark.parametrize(("substeps", "tolerance"), [(1, 0.08), (10, 0.01)])
def test_leaking_leg_against_an_open_valve_settles_at_the_closed_form(
    substeps: int, tolerance: float
) -> None:
    """Blocked leg, valve fully open, internal leakage 1e-11 (m³/s)/Pa: the leak through the piston
    equals the flow through each land, ``K √(P_s - p_A) = C_ip (p_A - p_B) = K √p_B``, so both
    chambers sit ``d`` from their reservoirs with ``K √d + 2 C_ip d = C_ip P_s`` (d = 163 kPa).
    The split step reaches it to 8 % of d with one step per ms (measured 6 %, under 0.1 % of supply:
    the half leak step after the stiff orifice shifts the snapshot), to 1 % with ten."""
    spec = HydraulicLegSpec(internal_leakage=1e-11, spool_time_constant=0.0, viscous_friction=0.0)
    k, c, ps = spec.flow_coefficient, spec.internal_leakage, spec.supply_pressure
    root = (-k + math.sqrt(k * k + 8.0 * c * c * ps)) / (4.0 * c)
    gap = root * root
    assert gap == pytest.approx(163.3e3, rel=1e-3)
    actuator = _actuator(spec, substeps=substeps)
    actuator.set_command(np.ones(6))
    for _ in range(2000):
        actuator.step(DT, np.full(6, MID), np.zeros(6))
    p = actuator.pressures
    assert ps - p[0] == pytest.approx(gap, rel=tolerance)
    assert p[6] == pytest.approx(gap, rel=tolerance)
    assert actuator.last_internal_leakage[0] == pytest.approx(k * root, rel=tolerance)


def test_hydraulic_natural_frequency_of_the_notes_leg() -> None:
    """The notes' simulator-size leg (63/35 mm, 0.4 m stroke at mid, 0.3 l dead) at 100 kg: 411
    rad/s; ω_h falls as 1/√m."""
    spec = HydraulicLegSpec()
    assert hydraulic_natural_frequency(spec, 0.2, (0.0, 0.4), 100.0) == pytest.approx(410.8, abs=0.1)
    assert hydraulic_natural_frequency(spec, 0.2, (0.0, 0.4), 400.0) == pytest.approx(205.4, abs=0.1)


def _oscillate(spec: HydraulicLegSpec, length: float, mass: float, dt: float, periods: float) -> float:
    """The angular frequency of a mass on the leg, valve shut, nudged at 1 mm/s: a 1-DOF
    symplectic-Euler mechanics (the simulator's ordering) against the actuator, from the mean
    period between upward zero crossings of the displacement."""
    actuator = _actuator(spec, length)
    x, v = length, 1e-3
    crossings, last = [], 0.0
    omega = hydraulic_natural_frequency(spec, length, STROKE, mass)
    for k in range(round(periods * 2 * math.pi / omega / dt)):
        force = actuator.step(dt, np.full(6, x), np.full(6, v))[0]
        v += force / mass * dt
        x += v * dt
        offset = x - length
        if last < 0.0 <= offset:
            crossings.append((k + 1) * dt - offset / v)  # back to the crossing within the step
        last = offset
    return 2 * math.pi / float(np.mean(np.diff(crossings)))


@pytest.mark.parametrize(
    ("length", "mass", "dt"), [(MID, 300.0, 1e-3), (0.9, 1000.0, 1e-3), (1.2, 100.0, 2e-4)]
)
def test_small_signal_oscillation_matches_the_hydraulic_natural_frequency(
    length: float, mass: float, dt: float
) -> None:
    """The mass rings at ω_h of the formula to within 1 % (the symplectic step's own error in
    frequency is ``(ω_h dt)² / 24``: 0.2 % at 300 kg and 1 ms; measured 0.20, 0.08 and 0.03 %)."""
    spec = HydraulicLegSpec(**IDEAL)
    omega = hydraulic_natural_frequency(spec, length, STROKE, mass)
    assert 100.0 < omega < 800.0
    assert _oscillate(spec, length, mass, dt, periods=20) == pytest.approx(omega, rel=0.01)


def _mass_rhs(spec: HydraulicLegSpec, mass: float, command: float):  # type: ignore[no-untyped-def]
    def rhs(_t: float, y: np.ndarray) -> np.ndarray:
        x, v, p_a, p_b, spool = y
        q_a, q_b = valve_flows(
            spool, p_a, p_b, spec.flow_coefficient, spec.supply_pressure, spec.tank_pressure
        )
        v_a, v_b = spec.volumes(x, STROKE)
        rate_a, rate_b = chamber_pressure_rates(spec, p_a, p_b, v_a, v_b, q_a, q_b, v)
        force = float(spec.pressure_force(p_a, p_b)) - spec.viscous_friction * v
        return np.array(
            [v, force / mass, float(rate_a), float(rate_b), (command - spool) / spec.spool_time_constant]
        )

    return rhs


def _drive(spec: HydraulicLegSpec, mass: float, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """Positions and chamber pressures of the actuator at ``dt`` under symplectic-Euler mechanics,
    and of scipy's adaptive integration of the model's ODEs, the valve at +0.3 for 60 ms then
    -0.5 for 100 ms."""
    actuator = _actuator(spec)
    y = np.array([MID, 0.0, *actuator.pressures[[0, 6]], 0.0])
    trace, reference = [], []
    x, v = MID, 0.0
    for t0, t1, command in ((0.0, 0.06, 0.3), (0.06, 0.16, -0.5)):
        steps = round((t1 - t0) / dt)
        times = np.minimum(t0 + dt * np.arange(1, steps + 1), t1)
        solution = solve_ivp(
            _mass_rhs(spec, mass, command), (t0, t1), y, t_eval=times, rtol=1e-9, atol=1e-9, method="LSODA"
        )
        y = solution.y[:, -1]
        reference.append(solution.y[[0, 2, 3]].T)
        actuator.set_command(np.full(6, command))
        for _ in range(steps):
            force = actuator.step(dt, np.full(6, x), np.full(6, v))[0]
            v += force / mass * dt
            x += v * dt
            trace.append([x, *actuator.pressures[[0, 6]]])
    return np.array(trace), np.concatenate(reference)


def test_valve_driven_mass_follows_an_independent_integration_of_the_model() -> None:
    """A 300 kg mass on a leaking leg with viscous friction, the valve stepped: against scipy's
    adaptive integration of the same ODEs (Merritt's continuity and orifice closed forms), at
    1 ms the actuator is within 3 % of the 14 mm travel in position and 1 % of supply in
    pressure, and the error falls with the step as a first-order method's (the pairing with
    the mechanics is first order)."""
    spec = HydraulicLegSpec(internal_leakage=1e-12, external_leakage=1e-13, coulomb_friction=0.0)
    errors = []
    for dt in (1e-3, 2.5e-4):
        ours, truth = _drive(spec, 300.0, dt)
        travel = np.ptp(truth[:, 0])
        assert travel > 0.01  # the mass did move
        errors.append(
            (
                np.max(np.abs(ours[:, 0] - truth[:, 0])) / travel,
                np.max(np.abs(ours[:, 1:] - truth[:, 1:])) / spec.supply_pressure,
            )
        )
    (position, pressure), (fine_position, fine_pressure) = errors
    assert position < 0.03 and pressure < 0.01
    assert fine_position < 0.3 * position and fine_pressure < 0.3 * pressure


def test_random_commands_and_loads_keep_pressures_finite_and_bounded() -> None:
    """Six 300 kg masses under random full-range valve steps and random loads up to half the force
    limit, hitting the stroke ends, for 10 s at 1 ms: nothing non-finite, every pressure within
    [vacuum, relief]. (A mass moving at 0.3 m/s into a valve that has just reversed does drive
    its chambers past supply and to vacuum: the relief and the floor take that oil, booked.)"""
    rng = np.random.default_rng(0)
    spec = HydraulicLegSpec()
    actuator = _actuator(spec)
    low, high = spec.pressure_bounds
    mass = 300.0
    x, v = np.full(6, MID), np.zeros(6)
    load = np.zeros(6)
    valve_oil = relief_oil = 0.0
    for k in range(10_000):
        if k % 40 == 0:
            actuator.set_command(rng.choice([-1.0, 1.0, 0.0, 0.3, -0.3], 6) * rng.uniform(0.5, 1.0, 6))
            load = rng.uniform(-0.5, 0.5, 6) * spec.force_limit
        force = actuator.step(DT, x, v)
        v = v + (force + load) / mass * DT
        x = x + v * DT
        ends = (x < STROKE[0] + 0.005) | (x > STROKE[1] - 0.005)
        x, v = np.clip(x, STROKE[0] + 0.005, STROKE[1] - 0.005), np.where(ends, 0.0, v)
        p = actuator.pressures
        assert np.all(np.isfinite(p)) and np.all(np.isfinite(force)) and np.all(np.isfinite(v))
        assert p.min() >= low and p.max() <= high
        valve_oil += float(np.abs(actuator.last_valve_flows).sum()) * DT
        relief_oil += float(np.abs(actuator.last_relief_flows).sum()) * DT
    assert valve_oil > 0.03  # thirty litres and more went through the valves
    assert relief_oil < 0.1 * valve_oil


@pytest.mark.parametrize("dt", [1e-4, 1e-3, 1e-2])
def test_blocked_legs_stay_between_tank_and_supply_at_any_step(dt: float) -> None:
    """Pistons blocked, pressures drawn in [tank, supply], random commands, leakage 100 times the
    default: the valve and leakage update never carries a chamber past tank or supply, even
    at a 10 ms step where the orifice's rate near zero drop is far beyond explicit stability."""
    rng = np.random.default_rng(1)
    spec = HydraulicLegSpec(spool_time_constant=0.0, internal_leakage=1e-11, external_leakage=1e-12)
    actuator = _actuator(spec)
    for _ in range(300):
        actuator.set_chambers(rng.uniform(0.0, spec.supply_pressure, 12), np.full(6, MID))
        actuator.set_command(rng.uniform(-1.0, 1.0, 6))
        for _ in range(3):
            actuator.step(dt, np.full(6, MID), np.zeros(6))
            p = actuator.pressures
            assert p.min() >= spec.tank_pressure - 1e-6 and p.max() <= spec.supply_pressure + 1e-6
            assert np.all(actuator.last_relief_flows == 0.0)


def _hand_volumes(spec: HydraulicLegSpec, length: float) -> np.ndarray:
    """Cap and rod chamber volumes at ``length`` from the cylinder's data, by hand, m³."""
    cap, annulus = math.pi / 4 * spec.bore**2, math.pi / 4 * (spec.bore**2 - spec.rod_diameter**2)
    return np.array(
        [spec.dead_volume + cap * (length - STROKE[0]), spec.dead_volume + annulus * (STROKE[1] - length)]
    )


def test_shut_leg_follows_the_closed_form_oil_spring_along_a_piston_path() -> None:
    """Valve shut, no leakage: each chamber is a sealed oil spring, ``ṗ = -β V̇ / V`` at constant
    β, whose closed form is ``p = p₀ + β ln(V₀/V)``. Along an aperiodic piston path (0.8 mm in to
    0.7 mm out of mid-stroke, the chambers swinging by about ±2 MPa) the actuator's pressures,
    with the volumes from the cylinder's data, are that closed form to 1 mPa at every step
    (measured 4 µPa, rounding): tight enough to tell it from the linearised ``β ΔV / V``, 2.7 kPa
    off at the path's ends (asserted over 2 kPa). The frictionless leg force is the closed
    form's pressure force."""
    spec = HydraulicLegSpec(**IDEAL)
    actuator = _actuator(spec)
    beta, start = spec.bulk_modulus, actuator.pressures[[0, 6]]
    start_volumes = _hand_volumes(spec, MID)
    worst_linear, pressure_swing = 0.0, []
    for k in range(1, 1201):
        t = k * DT
        length = MID + 0.6e-3 * math.sin(2 * math.pi * 1.3 * t) + 0.2e-3 * math.sin(2 * math.pi * 3.1 * t)
        force = actuator.step(DT, np.full(6, length), np.zeros(6))[0]
        volumes = _hand_volumes(spec, length)
        closed_form = start + beta * np.log(start_volumes / volumes)
        p = actuator.pressures[[0, 6]]
        np.testing.assert_allclose(p, closed_form, rtol=0.0, atol=1e-3)
        assert force == pytest.approx(float(spec.pressure_force(*closed_form)), abs=1e-2)
        linear = start + beta * (start_volumes - volumes) / volumes
        worst_linear = max(worst_linear, float(np.max(np.abs(linear - closed_form))))
        pressure_swing.extend(p - start)
    assert worst_linear > 2e3  # the log and the linear law are told apart
    assert np.min(pressure_swing) < -1.9e6 and np.max(pressure_swing) > 1.7e6  # the path did squeeze


def test_internal_leakage_decays_the_pressure_difference_at_the_closed_form_rate() -> None:
    """Valve shut, piston still, internal leakage 1e-11 (m³/s)/Pa: Merritt's continuity,
    ``(V_A/β) ṗ_A = -C_ip (p_A - p_B) = -(V_B/β) ṗ_B``, makes the difference decay as
    ``e^(-λ t)`` with ``λ = β C_ip (1/V_A + 1/V_B)`` (21.2 1/s at mid-stroke) about the
    volume-weighted mean, which stays put. The actuator's pressures are that closed form at every
    step to 1e-9 of the starting difference, and the leakage it books over a step is the closed
    form's mean flow over that step, ``C_ip Δ(t-dt) (1 - e^(-λ dt)) / (λ dt)``, to 1e-9."""
    c_ip = 1e-11
    spec = HydraulicLegSpec(internal_leakage=c_ip)
    leaky = _actuator(spec)
    leaky.set_chambers(np.repeat([10e6, 2e6], 6), np.full(6, MID))
    v_a, v_b = _hand_volumes(spec, MID)
    rate = spec.bulk_modulus * c_ip * (1 / v_a + 1 / v_b)
    assert rate == pytest.approx(21.19, abs=0.01)
    mean, gap = (v_a * 10e6 + v_b * 2e6) / (v_a + v_b), 8e6
    for k in range(1, 501):
        leaky.step(DT, np.full(6, MID), np.zeros(6))
        difference = gap * math.exp(-rate * k * DT)
        expected = [mean + v_b / (v_a + v_b) * difference, mean - v_a / (v_a + v_b) * difference]
        np.testing.assert_allclose(leaky.pressures[[0, 6]], expected, rtol=0.0, atol=1e-9 * gap)
        before = gap * math.exp(-rate * (k - 1) * DT)
        booked = c_ip * before * (1 - math.exp(-rate * DT)) / (rate * DT)
        assert leaky.last_internal_leakage[0] == pytest.approx(booked, rel=1e-9)
    assert difference < 1e-4 * gap  # 0.5 s is ten time constants: the pressures have met


def test_reset_makes_the_requested_forces_at_the_mean_pressure() -> None:
    spec = HydraulicLegSpec(**IDEAL)
    actuator = HydraulicActuator(spec, STROKE)
    actuator.place(np.full(6, MID))
    forces = np.array([-20e3, -5e3, 0.0, 1e3, 15e3, 30e3])
    actuator.reset(forces)
    np.testing.assert_allclose(actuator.pressure_forces(), forces, rtol=1e-12, atol=1e-9)
    p = actuator.pressures
    np.testing.assert_allclose(0.5 * (p[:6] + p[6:]), spec.mean_pressure, rtol=1e-12)
    np.testing.assert_allclose(actuator.step(DT, np.full(6, MID), np.zeros(6)), forces, rtol=1e-9, atol=1e-6)
    actuator.reset(np.full(6, 2 * spec.force_limit))  # beyond reach: the chambers stop at the supply
    assert np.all(actuator.pressures[:6] == spec.supply_pressure)
    np.testing.assert_allclose(actuator.pressure_forces(), spec.force_limit, rtol=1e-12)


def test_published_state_blocks() -> None:
    """The four blocks, their units and bounds; the load pressure is the force over A_A; a
    learner's view of a leg at rest is zero."""
    spec = HydraulicLegSpec()
    actuator = _actuator(spec)
    actuator.reset(np.full(6, 8e3))
    blocks = {block.name: block for block in actuator.state_blocks}
    assert list(blocks) == ["chamber_pressures_a", "chamber_pressures_b", "load_pressures", "spool_positions"]
    state = actuator.published_state()
    np.testing.assert_allclose(state["load_pressures"] * spec.cap_area, 8e3, rtol=1e-9)
    for name, block in blocks.items():
        assert state[name].shape == (block.size,) and np.all(np.abs(state[name]) <= block.bound)
    a = blocks["chamber_pressures_a"]
    assert a.unit == "Pa" and a.bound > spec.pressure_bounds[1] and -a.bound < VACUUM_GAUGE
    assert abs((state["chamber_pressures_a"][0] - a.offset) / a.scale) < 0.2
    restored = _actuator(spec)
    restored.set_state(actuator.get_state())
    assert all(np.array_equal(restored.published_state()[n], state[n]) for n in state)


def test_the_leg_spec_refuses_impossible_data() -> None:
    with pytest.raises(ConfigurationError, match="rod_diameter"):
        HydraulicLegSpec(rod_diameter=0.07)
    with pytest.raises(ConfigurationError, match="supply_pressure"):
        HydraulicLegSpec(supply_pressure=0.0)
    with pytest.raises(ConfigurationError, match="bulk_modulus"):
        HydraulicLegSpec(bulk_modulus=-1.0)
    with pytest.raises(ConfigurationError, match="substeps"):
        HydraulicActuator(HydraulicLegSpec(), STROKE, substeps=0)
    with pytest.raises(ConfigurationError, match="chamber pressures"):
        _actuator(HydraulicLegSpec()).set_chambers(np.full(12, 20e6), np.full(6, MID))
