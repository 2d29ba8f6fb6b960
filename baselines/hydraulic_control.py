"""Controllers of the hydraulic Stewart platform (``StewartHydraulic-v0``): the conventional
valve-command leg PID and backstepping through the hydraulic force dynamics.

The leg model both designs read (:class:`~stewart_gym.models.hydraulic.HydraulicLegSpec`; Merritt
1967 ch. 5-6), chamber A the cap side, B the rod side, ``x_v`` the spool (``> 0``: A to supply,
B to tank), ``K`` the flow of a fully open land per root of its drop:

``ṗ_A = β/V_A (Q_A - A_A l̇)``, ``ṗ_B = β/V_B (Q_B + A_B l̇)``, so the pressure force
``f = A_A p_A - A_B p_B`` obeys

``ḟ = β K x_v g(x_v, p) - k_h l̇``,  ``k_h = β (A_A²/V_A + A_B²/V_B)``,

``g = A_A/V_A √(P_s - p_A) + A_B/V_B √(p_B - P_T)`` for ``x_v ≥ 0`` and ``A_A/V_A √(p_A - P_T) +
A_B/V_B √(P_s - p_B)`` for ``x_v < 0`` (Sirouspour & Salcudean 2001, *Nonlinear control of
hydraulic robots*, IEEE T-RA 17(2), eqs. 5-8, in this project's notation; leakage, below 0.1 % of
the valve's flow, is left out of the design). Seed 001's §4.1-4.2 (its hydraulic equations and its
backstepping design) are missing from our copy of the thesis; these are the designs it follows.
"""

from __future__ import annotations

import math
from typing import Any, ClassVar

import gymnasium as gym
import numpy as np

from baselines.platform_state import REFERENCE_BLOCKS, read_platform_state
from baselines.pneumatic_control import leg_reference
from baselines.policy import BaselinePolicy
from stewart_gym.models.hydraulic import HydraulicLegSpec
from stewart_gym.models.hydraulic_platform import HydraulicPlatformModel
from stewart_gym.validation import ConfigurationError, non_negative, positive

#: the pressure blocks the backstepping's force loop reads
HYDRAULIC_PRESSURE_BLOCKS: tuple[str, ...] = ("chamber_pressures_a", "chamber_pressures_b")


def valve_velocity_gain(spec: HydraulicLegSpec, load_pressure: float = 0.0, extending: bool = True) -> float:
    """Speed of a leg per unit spool opening at a load pressure, (m/s) per unit.

    Parameters
    ----------
    spec
        The leg.
    load_pressure
        ``p_L = p_A - α p_B``, Pa, the pressure the load needs (``α = A_B/A_A``).
    extending
        The direction: extending (A fed from supply) or retracting (B fed from supply).

    Returns
    -------
    float
        ``K_v = K √(ΔP) / A_A`` (a speed, positive either way), from the steady flows
        ``Q_A = A_A l̇`` and ``Q_B = A_B l̇`` through the two open lands (Jelali & Kroll 2003,
        §4.4, the single-rod cylinder's steady-state velocity): ``ΔP = (P_s - α P_T - p_L) /
        (1 + α³)`` extending and ``(α P_s - P_T + p_L) / (1 + α³)`` retracting, the drop across
        the A land.
    """
    alpha = spec.area_ratio
    supply, tank = spec.supply_pressure, spec.tank_pressure
    if extending:
        drop = (supply - alpha * tank - load_pressure) / (1.0 + alpha**3)
    else:
        drop = (alpha * supply - tank + load_pressure) / (1.0 + alpha**3)
    if drop <= 0.0:
        raise ConfigurationError(f"load pressure {load_pressure} Pa leaves no drop across the valve")
    return spec.flow_coefficient * math.sqrt(drop) / spec.cap_area


def leg_position_gain(spec: HydraulicLegSpec, bandwidth: float, load_pressure: float = 0.0) -> float:
    """Proportional gain of a valve-controlled leg's position loop for a crossover frequency.

    Parameters
    ----------
    spec
        The leg.
    bandwidth
        ``ω_c``, rad/s: the loop's crossover (the closed loop's pole of the integrating leg).
    load_pressure
        As :func:`valve_velocity_gain`.

    Returns
    -------
    float
        ``k_p = ω_c / K_v``, 1/m: the valve-cylinder is an integrator ``l/x_v = K_v / s`` below the
        hydraulic and spool modes (Merritt 1967, §7.2), so ``x_v = k_p e`` closes the loop at
        ``s = -k_p K_v``. Merritt's rule keeps ``ω_c`` well below ``2 ζ_h ω_h``.
    """
    return positive("bandwidth", bandwidth) / valve_velocity_gain(spec, load_pressure)


def _hold_load_pressure(model: HydraulicPlatformModel) -> float:
    """The mean leg's load pressure that carries the nominal platform at home, Pa."""
    forces = model.gravity_leg_forces(model.home_position, np.eye(3))
    return float(forces.mean()) / model.leg.cap_area


#: the leg sensors every hydraulic controller reads
LEG_SENSORS = ("leg_lengths", "leg_rates")


class HydraulicValvePolicy(BaselinePolicy):
    """A controller of the hydraulic platform: it reads its nominal
    :class:`~stewart_gym.models.hydraulic_platform.HydraulicPlatformModel` and commands the six
    servo-valves in mA."""

    model_types = (HydraulicPlatformModel,)
    effort_units = ("mA",)
    model: HydraulicPlatformModel


class HydraulicJointPID(HydraulicValvePolicy):
    """The conventional reference (seed 001 §2.3, Fig. 2.4): inverse kinematics of the reference
    pose and one PID per leg from its length error to its valve command,
    ``x_v = k_p e + k_i ∫e + k_d ė``.

    Parameters
    ----------
    env
        ``StewartHydraulic-v0`` (it reads leg lengths, leg rates and the reference).
    bandwidth
        Crossover of each leg's position loop, rad/s (default 30: ``k_p`` from
        :func:`leg_position_gain` at the hold load pressure; well below the platform's lowest
        hydraulic mode, about 260 rad/s, and the 100 Hz control rate's 314 rad/s Nyquist
        frequency).
    integral_time
        ``T_i`` of ``k_i = k_p / T_i``, s (default 1; the integrator removes the offset that the
        valve's null and the Coulomb friction leave).
    derivative_time
        ``T_d`` of ``k_d = k_p T_d``, s (default 0: the leg is already an integrator; a rate term
        feeds the lightly damped oil mode).
    """

    name = "joint_pid"
    observation_blocks: ClassVar[tuple[str, ...]] = (*LEG_SENSORS, *REFERENCE_BLOCKS)

    def __init__(
        self,
        env: gym.Env,
        bandwidth: float = 30.0,
        integral_time: float = 1.0,
        derivative_time: float = 0.0,
    ) -> None:
        super().__init__(env)
        integral_time = positive("integral_time", integral_time)
        derivative_time = non_negative("derivative_time", derivative_time)
        self.kp = leg_position_gain(self.model.leg, bandwidth, _hold_load_pressure(self.model))
        self.ki, self.kd = self.kp / integral_time, self.kp * derivative_time

    def initial_memory(self) -> dict[str, Any]:
        return {"integral": np.zeros(6)}

    def act(self, observation: np.ndarray, memory: dict[str, Any]) -> np.ndarray:
        state = read_platform_state(observation, self.observation_layout, self.model, memory)
        reference = leg_reference(self.model, state)
        error = reference.lengths - state.leg_lengths
        memory["integral"] = memory["integral"] + error * self.dt
        rate_error = reference.rates - state.leg_rates
        return self.kp * error + self.ki * memory["integral"] + self.kd * rate_error
