"""Baselines of the electric-leg platform (``StewartElectric-v0``): the industrial drive cascade
and a leg PID on voltage.

- :class:`ElectricFeedbackLinearizationLQR` (``fl_lqr``): seed 000's platform force law, the
  rotors' reflected inertia fed forward, each leg's thrust turned into a current reference and a
  per-leg current PI loop with resistive and back-EMF feed-forward to the armature voltage, the
  structure of a servo drive in torque mode under a motion controller.
- :class:`ElectricJointPID` (``joint_pid``): seed 001 §2.3's inverse kinematics and one PID per
  leg, here straight on the voltage, with the holding and back-EMF voltages of the reference fed
  forward; its gains place the poles of the leg's motor-and-mass plant.
"""

from __future__ import annotations

from typing import Any

import control
import gymnasium as gym
import numpy as np

from baselines.fl_lqr import FeedbackLinearizedPlatform
from baselines.joint_pid import leg_effective_mass
from baselines.platform_state import FEEDFORWARD_BLOCKS, REFERENCE_BLOCKS, read_platform_state
from baselines.policy import BaselinePolicy
from stewart_gym.models.electric_platform import ElectricPlatformModel
from stewart_gym.models.rotations import rpy_to_matrix
from stewart_gym.validation import ConfigurationError, positive


def current_pi_gains(
    resistance: float, inductance: float, dt: float, bandwidth: float
) -> tuple[float, float, np.ndarray]:
    """Gains of a discrete current PI loop ``V = kp e + ki Σ e dt`` on an armature ``1/(L s + R)``.

    Parameters
    ----------
    resistance : float
        Armature resistance, Ω.
    inductance : float
        Armature inductance, H.
    dt : float
        Sample period of the loop (the env's control step), s.
    bandwidth : float
        The loop's crossover, rad/s.

    Returns
    -------
    kp : float
        Proportional gain, V/A (``L ω``: its zero cancels the armature's pole).
    ki : float
        Integral gain, V/(A s) (``R ω``).
    poles : ndarray
        The closed loop's poles in z, from python-control's zero-order-hold model of the armature
        at ``dt`` with the PI's forward-Euler integrator.

    Raises
    ------
    ValueError
        If a value is not positive and finite, or a closed-loop pole lies on or outside the unit
        circle (a crossover too fast for the sample period).

    Notes
    -----
    The continuous design ``C(s) = (L s + R) ω / s`` makes ``i/i* = ω / (s + ω)``; sampled at the
    control rate (10 ms, five electrical time constants of the default winding) the armature is
    nearly a static gain ``1/R`` and the loop a first-order one with pole ``1 - ω dt``, so ``ω``
    must stay below ``2 / dt``.
    """
    for name, value in (
        ("resistance", resistance),
        ("inductance", inductance),
        ("dt", dt),
        ("bandwidth", bandwidth),
    ):
        positive(name, value)
    kp, ki = inductance * bandwidth, resistance * bandwidth
    armature = control.c2d(control.tf([1.0], [inductance, resistance]), dt, "zoh")
    pi = control.tf([kp + ki * dt, -kp], [1.0, -1.0], dt)
    poles = np.asarray(control.poles(control.feedback(armature * pi, 1)))
    if np.any(np.abs(poles) >= 1.0):
        raise ConfigurationError(
            f"a current loop of bandwidth {bandwidth} rad/s is unstable at dt = {dt} s (poles {poles})"
        )
    return kp, ki, poles


def voltage_pid_gains(
    effective_mass: float, damping: float, force_per_volt: float, bandwidth: float
) -> tuple[float, float, float, np.ndarray]:
    """PID gains on a leg's voltage that put the three poles of ``m l̈ + c l̇ = b V`` at ``-bandwidth``.

    Parameters
    ----------
    effective_mass : float
        Mass the leg accelerates, the reflected rotor included, kg.
    damping : float
        The motor's back-EMF damping of the leg, ``η (2π/p)² k_t k_e / R``, N s/m.
    force_per_volt : float
        Standstill thrust per armature volt, ``η (2π/p) k_t / R``, N/V.
    bandwidth : float
        Magnitude of the triple closed-loop pole, rad/s.

    Returns
    -------
    kp, ki, kd : float
        Gains in V/m, V/(m s) and V s/m.
    poles : ndarray
        Closed-loop poles computed by python-control.

    Raises
    ------
    ValueError
        If a value is not positive and finite, or ``bandwidth`` is below ``c / 3m`` (the motor's
        own damping is then more than the poles ask for, and ``kd`` would be negative).

    Notes
    -----
    Matching ``m s³ + (c + b kd) s² + b kp s + b ki = m (s + ω)³``: ``kd = (3mω - c)/b``,
    ``kp = 3mω²/b``, ``ki = mω³/b``.
    """
    m, c = positive("effective_mass", effective_mass), positive("damping", damping)
    b, w = positive("force_per_volt", force_per_volt), positive("bandwidth", bandwidth)
    if 3.0 * m * w < c:
        raise ConfigurationError(
            f"bandwidth must be at least c / 3m = {c / (3.0 * m):.1f} rad/s for this leg, got {w}"
        )
    kp, ki, kd = 3.0 * m * w**2 / b, m * w**3 / b, (3.0 * m * w - c) / b
    plant = control.tf([b], [m, c, 0.0])
    pid = control.tf([kd, kp, ki], [1.0, 0.0])
    return kp, ki, kd, np.asarray(control.poles(control.feedback(plant * pid, 1)))


class ElectricFeedbackLinearizationLQR(FeedbackLinearizedPlatform):
    """Seed 000's controller through an industrial drive cascade on electric legs.

    The platform wrench of :class:`~baselines.fl_lqr.FeedbackLinearizedPlatform` (with the legs'
    weight) becomes leg thrusts, to which the reflected rotor mass times the commanded leg
    acceleration (``J [a; ω̇]``) is added; each thrust is a current reference ``i* = F / (η (2π/p)
    k_t)``, and a per-leg PI on the measured current (:func:`current_pi_gains`) adds to the
    resistive and back-EMF feed-forward ``R i* + k_e (2π/p) l̇``.

    Parameters
    ----------
    env
        A ``StewartElectric-v0`` env (its model an
        :class:`~stewart_gym.models.electric_platform.ElectricPlatformModel`).
    current_bandwidth
        The current loops' crossover, rad/s (default 50: half the 100 Hz control rate's limit).
    **design
        ``alpha``, ``q_weight``, ``r_weight``, as for :class:`~baselines.fl_lqr.FeedbackLinearizedPlatform`.
    """

    name = "fl_lqr"
    model_types = (ElectricPlatformModel,)
    effort_units = ("V",)
    observation_blocks = (
        "leg_lengths",
        "leg_rates",
        "motor_currents",
        *FEEDFORWARD_BLOCKS,
    )

    def __init__(self, env: gym.Env, current_bandwidth: float = 50.0, **design: Any) -> None:
        super().__init__(env, **design)
        leg = self.model.leg
        self.kp, self.ki, self.current_poles = current_pi_gains(
            leg.resistance, leg.inductance, self.dt, current_bandwidth
        )

    def initial_memory(self) -> dict[str, Any]:
        return {"integral": np.zeros(6)}

    def act(self, observation: np.ndarray, memory: dict[str, Any]) -> np.ndarray:
        model, layout = self.model, self.observation_layout
        leg = model.leg
        state = read_platform_state(observation, layout, model, memory)
        acceleration, torque_body, wrench = self.platform_wrench(state)
        forces = model.wrench_to_leg_forces_with_legs(state.position, state.rotation, wrench)
        inertia = model.platform_inertia
        omega_body = state.rotation.T @ state.angular_velocity
        angular_body = (torque_body - np.cross(omega_body, inertia * omega_body)) / inertia
        twist_rate = np.concatenate((acceleration, state.rotation @ angular_body))
        jacobian = model.geometry.jacobian(state.position, state.rotation)
        forces = forces + leg.reflected_mass * (jacobian @ twist_rate)
        target = forces / leg.force_per_amp
        rates = observation[layout["leg_rates"]]
        error = target - observation[layout["motor_currents"]]
        memory["integral"] = memory["integral"] + error * self.dt
        voltage = (
            leg.resistance * target
            + leg.back_emf_per_rate * rates
            + self.kp * error
            + self.ki * memory["integral"]
        )
        return np.asarray(voltage / leg.supply_voltage)


class ElectricJointPID(BaselinePolicy):
    """Inverse kinematics and one PID per leg on the armature voltage.

    ``V = V_hold(pose_ref) + k_e (2π/p) l̇_ref + kp e + ki ∫e + kd ė`` with ``e = l_d - l``,
    ``l_d`` the inverse kinematics of the reference pose, ``l̇_ref = J(pose_ref) twist_ref`` and
    ``ė = l̇_ref - l̇``; ``V_hold`` is the voltage whose stall thrust holds the reference pose's
    static leg forces. Gains: :func:`voltage_pid_gains` for the leg-space effective mass at home
    (the reflected rotor included) and the motor's back-EMF damping.

    Parameters
    ----------
    env
        A ``StewartElectric-v0`` env.
    bandwidth
        The triple closed-loop pole, rad/s (default 40; the motor's own damping already places
        it at ``c / 3m`` = 34 rad/s for the default leg).
    """

    name = "joint_pid"
    model_types = (ElectricPlatformModel,)
    effort_units = ("V",)
    observation_blocks = ("leg_lengths", "leg_rates", *REFERENCE_BLOCKS)

    def __init__(self, env: gym.Env, bandwidth: float = 40.0) -> None:
        super().__init__(env)
        leg = self.model.leg
        self.kp, self.ki, self.kd, self.poles = voltage_pid_gains(
            leg_effective_mass(self.model),
            leg.short_circuit_damping,
            leg.force_per_amp / leg.resistance,
            bandwidth,
        )

    def initial_memory(self) -> dict[str, Any]:
        return {"integral": np.zeros(6)}

    def act(self, observation: np.ndarray, memory: dict[str, Any]) -> np.ndarray:
        layout, model = self.observation_layout, self.model
        leg = model.leg
        ref_p = observation[layout["reference_position"]]
        ref_r = rpy_to_matrix(*observation[layout["reference_rpy"]])
        ref_twist = np.concatenate(
            (observation[layout["reference_velocity"]], observation[layout["reference_angular_velocity"]])
        )
        ref_rates = model.geometry.jacobian(ref_p, ref_r) @ ref_twist
        error = model.geometry.leg_lengths(ref_p, ref_r) - observation[layout["leg_lengths"]]
        memory["integral"] = memory["integral"] + error * self.dt
        voltage = (
            leg.holding_voltage(model.gravity_leg_forces(ref_p, ref_r))
            + leg.back_emf_per_rate * ref_rates
            + self.kp * error
            + self.ki * memory["integral"]
            + self.kd * (ref_rates - observation[layout["leg_rates"]])
        )
        return np.asarray(voltage / leg.supply_voltage)
