"""Six single-rod hydraulic cylinders behind critical-centre servovalves: the truth of a hydraulic
platform (model, parameters and sources in :mod:`stewart_gym.models.hydraulic`).

Per leg, the normalised command ``u`` sets the spool through a first-order lag ``τ_v`` (exact
zero-order-hold update; the valve passes the flow of the spool's mean over the step); the spool
opens chamber A (cap side) to supply and B to tank for ``x_v > 0``, mirrored for ``x_v < 0``.
The twelve chamber pressures obey Merritt's continuity ``(V/β) ṗ = Q_valve - A ẋ - leakage``,
integrated once per physics step ``dt`` (optionally in ``substeps``) by splitting it into parts
that each have an exact or unconditionally stable update (written out per leg in scalar
arithmetic: see :meth:`HydraulicActuator.step`):

1. **piston motion**, from the last leg length to the present one: ``dp = -β dV / V`` in closed
   form, ``p += β ln(V_old / V_new)``. It keeps the oil mass ``V e^(p/β)`` of a closed chamber
   exactly, so a shut leg taken round a cycle comes back to its pressures;
2. **internal leakage** ``C_ip (p_A - p_B)`` between the two chambers at fixed volumes: the
   pressure difference decays as ``e^(-β C_ip (1/V_A + 1/V_B) t)``, exactly, and the oil that
   leaves A arrives in B; taken for half a (sub-)step before and after step 3 (Strang
   splitting, so that the steady state of a leaking leg against an open valve carries an
   O(dt²) error, not O(dt));
3. **valve orifice and external leakage** of each chamber: the trapezoidal rule for the orifice,
   ``√`` law and all, with external leakage implicit, solved exactly (a quadratic in ``√|P_r - p|``,
   ``P_r`` the reservoir the open land connects to). For a blocked chamber fed by a constant
   opening, ``√(P_s - p)`` falls linearly and the rule is exact; where the trapezoidal step would
   carry a chamber past its reservoir (the exact solution reaches it inside the step) the step is
   taken by backward Euler instead, which never crosses it. Both are A-stable, so the stiffness of
   the orifice near zero drop (its rate ``β K x_v / (2 V √Δp)`` grows without bound) cannot make
   the step unstable;
4. **relief and vacuum**: a pressure beyond :attr:`~stewart_gym.models.hydraulic.HydraulicLegSpec.
   pressure_bounds` is set to the bound and the oil that takes is booked in
   :attr:`HydraulicActuator.last_relief_flows`, so the continuity books still balance.

The stiff coupling the issue names, the hydraulic natural frequency ``ω_h`` of a few hundred rad/s,
is the oil spring against the platform's mass: it closes through the simulator's mechanics, which
hand the actuator the leg lengths once per physics step (a symplectic pairing, stable for
``ω_h dt < 2``: at the default leg and 1 ms, ``ω_h dt ≈ 0.4``). Within the actuator the valve and
leakage terms are the stiff ones, and the scheme above takes them without sub-steps.

Forces: ``p_A A_A - p_B A_B`` (gauge pressures) minus viscous and smoothed Coulomb friction, at the
pressures reached at the end of the step.
"""

from __future__ import annotations

import math

import numpy as np

from stewart_gym.actuators.base import FloatArray, LegActuator
from stewart_gym.actuators.blocks import StateBlock
from stewart_gym.models.hydraulic import VACUUM_GAUGE, HydraulicLegSpec
from stewart_gym.validation import ConfigurationError

_sqrt = math.sqrt

#: the chamber-pressure blocks a hydraulic leg publishes (names of :attr:`HydraulicActuator.state_blocks`)
PRESSURE_BLOCKS: tuple[str, ...] = ("chamber_pressures_a", "chamber_pressures_b")


class HydraulicActuator(LegActuator):
    """The six hydraulic legs (see the module docstring).

    Parameters
    ----------
    spec
        The leg's data (cylinder, valve, oil, supply, leakage, friction).
    stroke
        ``(l_min, l_max)``, the leg lengths at the piston's two ends, m.
    substeps
        Sub-steps of the valve and leakage update per physics step (the piston's volume change is
        exact whatever the count).
    """

    needs_leg_state = True
    reads_lists = True

    def __init__(self, spec: HydraulicLegSpec, stroke: tuple[float, float], substeps: int = 1) -> None:
        if not (isinstance(substeps, int) and substeps >= 1):
            raise ConfigurationError(f"substeps must be an integer >= 1, got {substeps!r}")
        low, high = float(stroke[0]), float(stroke[1])
        if not 0.0 <= low < high:
            raise ConfigurationError(f"stroke must be (min, max) leg lengths with min < max, got {stroke}")
        self.spec, self.stroke, self.substeps = spec, (low, high), substeps
        self.force_limit = spec.force_limit
        self._floor = 0.1 * spec.dead_volume  # a leg past its stroke ends the episode: this keeps V > 0
        self._bounds = spec.pressure_bounds
        # the step's constants, looked up once
        self._constants = (
            spec.bulk_modulus,
            spec.supply_pressure,
            spec.tank_pressure,
            spec.flow_coefficient,
            spec.cap_area,
            spec.rod_area,
            spec.dead_volume,
            self._floor,
            low,
            high,
            spec.internal_leakage,
            spec.external_leakage,
            *self._bounds,
        )
        self._blend_dt, self._blend, self._mean_blend = -1.0, 1.0, 1.0
        # the state as Python lists: the step's scalar arithmetic reads and writes them without
        # converting six- and twelve-element arrays every physics step
        self._command = [0.0] * 6
        self._spool = [0.0] * 6
        self._lengths: list[float] = []
        self._volumes: list[float] = []
        self._set_lengths(np.full(6, 0.5 * (low + high)))
        self._pressures = [spec.mean_pressure] * 12
        self._raw_books: list[tuple[float, ...]] = []
        self._books_dt = 1.0

    # ------------------------------------------------------------------ the last step's oil books
    def _books(self) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
        """Valve, internal-leakage, external-leakage and relief flows of the last step, from the
        pressures it passed through (zeros before the first step)."""
        valve, internal, external, relief = np.zeros(12), np.zeros(6), np.zeros(12), np.zeros(12)
        spec, dt = self.spec, self._books_dt
        scale = 1.0 / (spec.bulk_modulus * dt)
        c_ex, tank = spec.external_leakage, spec.tank_pressure
        for i, (v_a, v_b, start_a, start_b, p_a, p_b, bound_a, bound_b, moved) in enumerate(self._raw_books):
            internal[i] = moved * v_a * scale
            external[i], external[i + 6] = c_ex * (p_a - tank), c_ex * (p_b - tank)
            valve[i] = (p_a - start_a) * v_a * scale + external[i] + internal[i]
            valve[i + 6] = (p_b - start_b) * v_b * scale + external[i + 6] - internal[i]
            relief[i], relief[i + 6] = (bound_a - p_a) * v_a * scale, (bound_b - p_b) * v_b * scale
        return valve, internal, external, relief

    @property
    def last_valve_flows(self) -> FloatArray:
        """Mean valve flow into each chamber over the last step (A chambers then B), m³/s."""
        return self._books()[0]

    @property
    def last_internal_leakage(self) -> FloatArray:
        """Mean internal leakage flow from A to B of each leg over the last step, m³/s."""
        return self._books()[1]

    @property
    def last_external_leakage(self) -> FloatArray:
        """Mean external leakage out of each chamber over the last step, m³/s."""
        return self._books()[2]

    @property
    def last_relief_flows(self) -> FloatArray:
        """Mean flow the relief (or the vacuum floor) put into each chamber over the last step, m³/s."""
        return self._books()[3]

    # ------------------------------------------------------------------ declarations
    @property
    def state_blocks(self) -> tuple[StateBlock, ...]:
        spec = self.spec
        bound = 2.0 * spec.supply_pressure - VACUUM_GAUGE  # beyond the relief and the vacuum floor
        span = spec.supply_pressure - spec.tank_pressure
        chambers = tuple(
            StateBlock(name, 6, "Pa", bound, False, 0.5 * span, spec.mean_pressure, text)
            for name, text in (
                ("chamber_pressures_a", "cap-chamber pressures p_A (gauge)"),
                ("chamber_pressures_b", "rod-chamber pressures p_B (gauge)"),
            )
        )
        return (
            *chambers,
            StateBlock(
                "load_pressures", 6, "Pa", bound, False, span, 0.0, "load pressures p_A - (A_B/A_A) p_B"
            ),
            StateBlock("spool_positions", 6, "-", 1.0, False, 1.0, 0.0, "valve spools, ±1 full open"),
        )

    def published_state(self) -> dict[str, FloatArray]:
        p = np.array(self._pressures)
        return {
            "chamber_pressures_a": p[:6],
            "chamber_pressures_b": p[6:],
            "load_pressures": p[:6] - self.spec.area_ratio * p[6:],
            "spool_positions": np.array(self._spool),
        }

    # ------------------------------------------------------------------ chamber state
    def chamber_volumes(self, lengths: FloatArray) -> FloatArray:
        """The twelve chamber volumes (A then B) at leg ``lengths``, m³, floored at a tenth of the
        dead volume."""
        cap, rod = self.spec.volumes(np.asarray(lengths, dtype=float), self.stroke)
        return np.maximum(np.concatenate((cap, rod)), self._floor)

    @property
    def pressures(self) -> FloatArray:
        """The twelve chamber pressures (A then B), Pa gauge (a copy)."""
        return np.array(self._pressures)

    @property
    def spool(self) -> FloatArray:
        """The six normalised spool positions (a copy)."""
        return np.array(self._spool)

    def pressure_forces(self) -> FloatArray:
        """``p_A A_A - p_B A_B`` of each leg now, N (friction excluded)."""
        p = np.array(self._pressures)
        return np.asarray(self.spec.pressure_force(p[:6], p[6:]))

    def set_chambers(self, pressures: FloatArray, lengths: FloatArray) -> None:
        """Put the chambers (A then B) at ``pressures`` (Pa gauge) and the legs at ``lengths`` (m)."""
        pressures = np.asarray(pressures, dtype=float)
        low, high = self._bounds
        if pressures.shape != (12,) or not np.all(np.isfinite(pressures)):
            raise ConfigurationError("chamber pressures must be 12 finite values in Pa")
        if np.any(pressures < low) or np.any(pressures > high):
            raise ConfigurationError(f"chamber pressures must lie within [{low}, {high}] Pa")
        self._pressures = pressures.tolist()
        self._set_lengths(lengths)

    def _set_lengths(self, lengths: FloatArray) -> None:
        """The legs' lengths and the chamber volumes there (the next step's starting volumes)."""
        lengths = np.asarray(lengths, dtype=float)
        self._lengths, self._volumes = lengths.tolist(), self.chamber_volumes(lengths).tolist()

    # ------------------------------------------------------------------ LegActuator
    def place(self, leg_lengths: FloatArray) -> None:
        self._set_lengths(leg_lengths)

    def reset(self, initial_force: FloatArray | None = None) -> None:
        """Valves shut; the chambers at :meth:`~stewart_gym.models.hydraulic.HydraulicLegSpec.
        hold_pressures` of ``initial_force`` (zero if None): mean pressure midway between supply
        and tank, pressure force equal to the requested force (clipped where it cannot be met)."""
        self._command = [0.0] * 6
        self._spool = [0.0] * 6
        forces = np.zeros(6) if initial_force is None else np.asarray(initial_force, dtype=float)
        p_a, p_b = self.spec.hold_pressures(np.broadcast_to(forces, (6,)))
        self._pressures = np.concatenate((p_a, p_b)).tolist()
        self._raw_books = []

    def set_command(self, command: FloatArray) -> None:
        self._command = np.asarray(command, dtype=float).tolist()

    def step(self, dt: float, leg_lengths: FloatArray, leg_rates: FloatArray) -> FloatArray:
        # Scalar arithmetic, the two chambers of a leg written out: on twelve chambers it is about
        # three times faster than the same scheme in numpy, whose per-call overhead dominates
        # arrays this small (about 35 against 100 µs per step when this was written).
        spec = self.spec
        if self._blend_dt != dt:
            tau = spec.spool_time_constant
            self._blend_dt, self._blend = dt, 1.0 if tau == 0.0 else 1.0 - math.exp(-dt / tau)
            self._mean_blend = 1.0 - self._blend * tau / dt  # the spool's mean over the step
        blend, mean_blend, substeps = self._blend, self._mean_blend, self.substeps
        log, exp, tanh = math.log, math.exp, math.tanh
        (beta, supply, tank, gain_k, area_a, area_b, dead, floor, low, high, c_in, c_ex, bottom, top) = (
            self._constants
        )
        viscous, coulomb, slip = spec.viscous_friction, spec.coulomb_friction, spec.friction_velocity
        h = dt / substeps
        length_list = leg_lengths.tolist() if isinstance(leg_lengths, np.ndarray) else list(leg_lengths)
        rate_list = leg_rates.tolist() if isinstance(leg_rates, np.ndarray) else list(leg_rates)
        before, command, spool = self._volumes, self._command, list(self._spool)
        volumes = [0.0] * 12
        pressures = list(self._pressures)
        forces: list[float] = [0.0] * 6
        raw: list[tuple[float, ...]] = []
        orifice = _orifice_step
        leak_rate = 0.5 * h * beta * c_in
        c_h = h * beta
        for i in range(6):
            x = spool[i] + mean_blend * (command[i] - spool[i])
            spool[i] += blend * (command[i] - spool[i])
            opening = gain_k * abs(x)
            res_a, res_b = (supply, tank) if x >= 0.0 else (tank, supply)
            now = length_list[i]
            v_a, v_b = dead + area_a * (now - low), dead + area_b * (high - now)
            v_a, v_b = (v_a if v_a > floor else floor), (v_b if v_b > floor else floor)
            volumes[i], volumes[i + 6] = v_a, v_b
            # 1. piston motion, exact
            p_a = pressures[i] + beta * log(before[i] / v_a)
            p_b = pressures[i + 6] + beta * log(before[i + 6] / v_b)
            start_a, start_b = p_a, p_b
            share = v_b / (v_a + v_b)
            exchange = 1.0 - exp(-leak_rate * (1.0 / v_a + 1.0 / v_b))
            c_a, c_b = c_h / v_a, c_h / v_b
            flow_a, flow_b, leak_a, leak_b = c_a * opening, c_b * opening, c_a * c_ex, c_b * c_ex
            moved_total = 0.0
            for _ in range(substeps):
                # 2. internal leakage, exact at fixed volumes (V_A p_A + V_B p_B is kept), half a
                #    step either side of the orifice step (Strang splitting)
                moved = exchange * (p_a - p_b)
                p_a, p_b = p_a - moved * share, p_b + moved * (1.0 - share)
                # 3. orifice by the trapezoidal rule (backward Euler where it would cross the
                #    reservoir), external leakage implicit; solved in y = P_r - p
                p_a = orifice(p_a, res_a, flow_a, leak_a, tank)
                p_b = orifice(p_b, res_b, flow_b, leak_b, tank)
                later = exchange * (p_a - p_b)
                p_a, p_b = p_a - later * share, p_b + later * (1.0 - share)
                moved_total += (moved + later) * share
            # 4. relief and vacuum floor
            bound_a = bottom if p_a < bottom else (top if p_a > top else p_a)
            bound_b = bottom if p_b < bottom else (top if p_b > top else p_b)
            pressures[i], pressures[i + 6] = bound_a, bound_b
            # what the books need (turned into flows only when they are read)
            raw.append((v_a, v_b, start_a, start_b, p_a, p_b, bound_a, bound_b, moved_total))
            rate = rate_list[i]
            forces[i] = area_a * bound_a - area_b * bound_b - (viscous * rate + coulomb * tanh(rate / slip))
        self._spool, self._pressures, self._lengths, self._volumes = spool, pressures, length_list, volumes
        self._raw_books, self._books_dt = raw, dt
        return np.array(forces)

    def get_state(self) -> FloatArray:
        return np.array((*self._command, *self._spool, *self._pressures, *self._lengths))

    def set_state(self, state: FloatArray) -> None:
        state = np.asarray(state, dtype=float)
        self._command, self._spool = state[:6].tolist(), state[6:12].tolist()
        self._pressures = state[12:24].tolist()
        self._set_lengths(state[24:30])


def _orifice_step(
    pressure: float, reservoir: float, flow_gain: float, leak_gain: float, tank: float
) -> float:
    """One chamber's pressure after a step of its open land and its external leakage.

    ``flow_gain = h β K |x_v| / V`` and ``leak_gain = h β C_ep / V``. The trapezoidal rule for the
    orifice with the leakage implicit is, in ``y = P_r - p``, ``y (1 + c_e) + (c_q/2) σ(y) = y_0 -
    (c_q/2) σ(y_0) + c_e (P_r - P_T)`` with ``σ = sgn √|·|``; its left side increases with ``y``,
    so it has one root, ``y = sgn(r) s²`` with ``s² + b s = |r|``. Where ``r`` and ``y_0`` differ in
    sign the trapezoidal step would cross the reservoir, and backward Euler (``c_q`` for
    ``c_q/2`` on the left, nothing of ``y_0``'s flow on the right) is taken instead.
    """
    y0 = reservoir - pressure
    half = 0.5 * flow_gain
    root = _sqrt(y0) if y0 >= 0.0 else -_sqrt(-y0)
    if leak_gain == 0.0:  # the sealed chamber (the default): no leakage terms
        r, b = y0 - half * root, half
        if r * y0 < 0.0:
            r, b = y0, flow_gain
    else:
        scale = 1.0 + leak_gain
        drive = leak_gain * (reservoir - tank)
        r, b = (y0 - half * root + drive) / scale, half / scale
        if r * y0 < 0.0:
            r, b = (y0 + drive) / scale, flow_gain / scale
    if r == 0.0:
        return reservoir
    size = r if r > 0.0 else -r
    s = 2.0 * size / (b + _sqrt(b * b + 4.0 * size))
    return reservoir - s * s if r > 0.0 else reservoir + s * s
