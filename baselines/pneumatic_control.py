"""Seed 002's controllers of the pneumatic Stewart platform, and the conventional leg PID.

All three work in leg space on seed 002's nominal model (``env.unwrapped.model.leg``, a
:class:`~stewart_gym.models.pneumatic.Seed002LegModel`): per leg ``ṗ_d = (a - b) ḋ + (c - d) V``
and the platform's joint-space dynamics ``M* d̈ + n* = F`` with ``F = A p_d - F_fr ḋ`` (seed 002
Eq. 8; ``M* = J⁻ᵀ M J⁻¹``, ``n*`` the static leg forces of the measured pose: its Coriolis and
``J̇`` terms are dropped, below 1 % of the static load on the built-in references).

Differentiating once with ``M*`` and ``n*`` frozen over a control step (as seed 002 does from its
Eq. 35 on) gives the third-order leg dynamics ``M* d⃛ = A ṗ_d - F_fr d̈``; the leg acceleration
``d̈`` is seed 002's state ``x₄``, computed from the measured pressures through the model,
``d̈ = M*⁻¹ (A p_d - F_fr ḋ - n*)``. A desired jerk ``v`` then gives the valve command

``V = (A⁻¹ (M* v + F_fr d̈) - (a - b) ḋ) / (c - d)``   (seed 002 Eq. 38, rederived: the printed
equation mixes the platform's and the cylinder's mass matrices).

- ``fl`` (seed 002 §5.1, Eqs. 35-42): ``v = d⃛_ref + K₁ ë + K₂ ė + K₃ e``, ``e = d_ref - d``, the
  error dynamics ``e⃛ + K₁ ë + K₂ ė + K₃ e = 0`` with poles placed by
  :func:`third_order_gains`.
- ``smc`` (seed 002 §4.2, Eqs. 43-47): ``s = (d/dt + λ)² e``, ``v = d⃛_ref + 2λ ë + λ² ė + η
  sat(s / φ)``: the equivalent control keeps ``ṡ = 0``, the switching term drives ``ṡ = -η
  sgn(s)``. Seed 002's Eq. 47 defines ``sgn(0)`` as both ±1 and 0; here ``sgn`` is replaced by
  the saturation ``sat(s/φ)`` of a boundary layer ``φ`` (Slotine & Li 1991, §7.2), which is 0 at
  ``s = 0`` and ±1 outside the layer.
- ``joint_pid``: the valve command from the leg-length error alone, ``V = k_p e + k_i ∫e + k_d
  ė``, the conventional reference (:class:`ValveJointPID` says why its gains are tuned, not
  placed).

The reference's leg lengths and their first two derivatives come from inverse kinematics of the
reference pose propagated ``±h`` along its twist and acceleration (a central difference of the
exact kinematics); the reference jerk from the change of ``d̈_ref`` over the control step.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, ClassVar

import control
import gymnasium as gym
import numpy as np

from baselines.platform_state import FEEDFORWARD_BLOCKS, REFERENCE_BLOCKS, PlatformState, read_platform_state
from baselines.policy import BaselinePolicy
from stewart_gym.models.platform_model import StewartPlatformModel
from stewart_gym.models.pneumatic_platform import PneumaticPlatformModel
from stewart_gym.models.rotations import so3_exp
from stewart_gym.validation import ConfigurationError

#: the observation blocks every pneumatic controller reads
PNEUMATIC_BLOCKS: tuple[str, ...] = (
    "leg_lengths",
    "leg_rates",
    "chamber_pressures_p",
    "chamber_pressures_n",
    *FEEDFORWARD_BLOCKS,
)


def third_order_gains(poles: tuple[float, float, float]) -> tuple[float, float, float, np.ndarray]:
    """Gains ``K₁, K₂, K₃`` of ``e⃛ + K₁ ë + K₂ ė + K₃ e = 0`` with the given closed-loop poles.

    Parameters
    ----------
    poles : tuple of three floats
        Closed-loop poles, rad/s, each real and negative (repeated poles allowed).

    Returns
    -------
    k1, k2, k3 : float
        The gains (1/s, 1/s², 1/s³).
    placed : ndarray
        Eigenvalues of the closed loop ``A - B K`` of the triple integrator, by python-control.

    Raises
    ------
    ValueError
        If a pole is not negative and finite.

    Notes
    -----
    The error of a jerk-controlled chain is the triple integrator ``A = [[0,1,0],[0,0,1],[0,0,0]]``,
    ``B = [0,0,1]ᵀ``; Ackermann's formula (``control.acker``, which admits repeated poles where
    ``control.place`` does not) gives ``K = [K₃, K₂, K₁]``. For ``(s + ω)³``: ``K₁ = 3ω``,
    ``K₂ = 3ω²``, ``K₃ = ω³``.
    """
    values = np.asarray(poles, dtype=float)
    if values.shape != (3,) or not np.all(np.isfinite(values)) or np.any(values >= 0.0):
        raise ConfigurationError(f"poles must be three negative finite values, got {poles}")
    A = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, 0.0]])
    B = np.array([[0.0], [0.0], [1.0]])
    K = np.asarray(control.acker(A, B, values), dtype=float).ravel()
    placed = np.linalg.eigvals(A - B @ K[None, :])
    return float(K[2]), float(K[1]), float(K[0]), placed


@dataclass
class LegReference:
    """The reference's leg lengths and their rates and accelerations, m, m/s, m/s²."""

    lengths: np.ndarray
    rates: np.ndarray
    accelerations: np.ndarray


def leg_reference(model: StewartPlatformModel, state: PlatformState, h: float = 1e-3) -> LegReference:
    """Leg lengths of the reference pose and their first two time derivatives, by inverse
    kinematics of the pose carried ``±h`` s along the reference's twist and acceleration."""
    geometry = model.geometry
    p, R = state.reference_position, state.reference_rotation
    v, w = state.reference_velocity, state.reference_angular_velocity
    a, alpha = state.reference_acceleration, state.reference_angular_acceleration
    here = geometry.leg_lengths(p, R)
    ahead = geometry.leg_lengths(p + h * v + 0.5 * h * h * a, so3_exp(h * w + 0.5 * h * h * alpha) @ R)
    behind = geometry.leg_lengths(p - h * v + 0.5 * h * h * a, so3_exp(-h * w + 0.5 * h * h * alpha) @ R)
    return LegReference(here, (ahead - behind) / (2.0 * h), (ahead - 2.0 * here + behind) / (h * h))


class PneumaticLegControl(BaselinePolicy):
    """What ``fl`` and ``smc`` share: the measured leg state, the reference in leg space, the
    model's leg acceleration, and the valve command of a desired jerk (module docstring)."""

    model_types = (PneumaticPlatformModel,)
    effort_units = ("V",)
    observation_blocks = PNEUMATIC_BLOCKS
    model: PneumaticPlatformModel

    def initial_memory(self) -> dict[str, Any]:
        return {}

    def act(self, observation: np.ndarray, memory: dict[str, Any]) -> np.ndarray:
        model, leg, layout = self.model, self.model.leg, self.observation_layout
        state = read_platform_state(observation, layout, model, memory)
        reference = leg_reference(model, state)
        lengths, rates = state.leg_lengths, state.leg_rates
        p_d = observation[layout["chamber_pressures_p"]] - observation[layout["chamber_pressures_n"]]
        inertia = model.leg_space_inertia(state.position, state.rotation)
        static = model.gravity_leg_forces(state.position, state.rotation)
        acceleration = np.linalg.solve(inertia, leg.area * p_d - leg.friction * rates - static)
        previous = memory.get("reference_accelerations")
        jerk = np.zeros(6) if previous is None else (reference.accelerations - previous) / self.dt
        memory["reference_accelerations"] = reference.accelerations
        e = reference.lengths - lengths
        e_dot = reference.rates - rates
        e_ddot = reference.accelerations - acceleration
        desired = jerk + self.error_jerk(e, e_dot, e_ddot)
        pressure_rate = (inertia @ desired + leg.friction * acceleration) / leg.area
        return (pressure_rate - (leg.a - leg.b) * rates) / leg.pressure_rate_gain

    def error_jerk(self, e: np.ndarray, e_dot: np.ndarray, e_ddot: np.ndarray) -> np.ndarray:
        """The controller's part of the desired jerk from the leg errors."""
        raise NotImplementedError


class PneumaticFeedbackLinearization(PneumaticLegControl):
    """Seed 002 §5.1: feedback linearization with third-order error dynamics.

    Parameters
    ----------
    env
        ``StewartPneumatic-v0`` (a :class:`PneumaticPlatformModel` and its pressure blocks).
    poles
        The error dynamics' closed-loop poles, rad/s (default a triple pole at -12: the leg's
        air-spring mode is at about 20 rad/s, and the 100 Hz control rate with the valve's lag
        leaves this much phase margin; seed 002 gives no gains).
    """

    name = "fl"

    def __init__(self, env: gym.Env, poles: tuple[float, float, float] = (-12.0, -12.0, -12.0)) -> None:
        super().__init__(env)
        self.k1, self.k2, self.k3, self.poles = third_order_gains(poles)

    def error_jerk(self, e: np.ndarray, e_dot: np.ndarray, e_ddot: np.ndarray) -> np.ndarray:
        return self.k1 * e_ddot + self.k2 * e_dot + self.k3 * e


class PneumaticSlidingMode(PneumaticLegControl):
    """Seed 002 §4.2: sliding mode on ``s = (d/dt + λ)² e`` with a boundary layer.

    Parameters
    ----------
    env
        ``StewartPneumatic-v0``.
    slope
        ``λ``, rad/s (default 12, the ``fl`` poles': the two differ by the switching term only).
    switching_gain
        ``η``, m/s³: the reaching rate of ``|s|`` outside the layer (default 30).
    boundary_layer
        ``φ``, m/s²: inside ``|s| < φ`` the switch is linear, ``ṡ = -(η/φ) s`` (default 0.5,
        a 60 rad/s pole inside the layer).
    """

    name = "smc"

    def __init__(
        self, env: gym.Env, slope: float = 12.0, switching_gain: float = 30.0, boundary_layer: float = 0.5
    ) -> None:
        super().__init__(env)
        for name, value in (
            ("slope", slope),
            ("switching_gain", switching_gain),
            ("boundary_layer", boundary_layer),
        ):
            if not (np.isfinite(value) and value > 0.0):
                raise ConfigurationError(f"{name} must be positive, got {value}")
        self.slope, self.switching_gain, self.boundary_layer = (
            float(slope),
            float(switching_gain),
            float(boundary_layer),
        )

    def sliding_variable(self, e: np.ndarray, e_dot: np.ndarray, e_ddot: np.ndarray) -> np.ndarray:
        """``s = ë + 2λ ė + λ² e`` per leg, m/s²."""
        lam = self.slope
        return e_ddot + 2.0 * lam * e_dot + lam * lam * e

    def error_jerk(self, e: np.ndarray, e_dot: np.ndarray, e_ddot: np.ndarray) -> np.ndarray:
        lam = self.slope
        s = self.sliding_variable(e, e_dot, e_ddot)
        switch = np.clip(s / self.boundary_layer, -1.0, 1.0)
        return 2.0 * lam * e_ddot + lam * lam * e_dot + self.switching_gain * switch


class ValveJointPID(BaselinePolicy):
    """The conventional reference on pneumatic legs: one PID per leg from its length error to its
    valve command, ``V = k_p e + k_i ∫e + k_d ė``.

    On seed 002's linear leg, ``D/V = A (c-d) / (s (M s² + F_fr s + k_g))`` (``k_g = -A (a - b)``
    the trapped air's stiffness), a PID on length alone cannot damp the air-spring mode: the
    closed-loop poles sum to ``-F_fr / M`` whatever the gains, so the nominal model offers no
    design to place; ``k_d`` stiffens the mode (``k_g + A (c-d) k_d``) and the damping that keeps
    the loop stable comes from what the linear model leaves out (the orifices' flow-pressure
    slope, Coulomb friction). The defaults were therefore tuned on this simulator, as such a loop
    is tuned on the machine: the best RMS error over 6 s of the nominal circle on a grid of
    ``k_p`` in {0.5, 1, 2, 3, 5, 10} 1/m, ``k_d`` in {0, 0.05, 0.2, 1, 2, 5, 8, 10, 20} s/m and
    ``k_i`` in {0, 0.5, 1} 1/(m s) (17-18 mm at ``k_d = 5``; ``k_d ≥ 8`` or ``k_p ≥ 5`` with
    small ``k_d`` diverge).

    Parameters
    ----------
    env
        ``StewartPneumatic-v0`` (it reads leg lengths, leg rates and the reference pose).
    kp, ki, kd
        Gains on the normalised command: 1/m, 1/(m s), s/m.
    """

    name = "joint_pid"
    model_types = (PneumaticPlatformModel,)
    effort_units = ("V",)
    observation_blocks: ClassVar[tuple[str, ...]] = ("leg_lengths", "leg_rates", *REFERENCE_BLOCKS)
    model: PneumaticPlatformModel

    def __init__(self, env: gym.Env, kp: float = 3.0, ki: float = 0.5, kd: float = 5.0) -> None:
        super().__init__(env)
        for name, value in (("kp", kp), ("ki", ki), ("kd", kd)):
            if not (np.isfinite(value) and value >= 0.0):
                raise ConfigurationError(f"{name} must be >= 0, got {value}")
        self.kp, self.ki, self.kd = float(kp), float(ki), float(kd)

    def initial_memory(self) -> dict[str, Any]:
        return {"integral": np.zeros(6)}

    def act(self, observation: np.ndarray, memory: dict[str, Any]) -> np.ndarray:
        layout, model = self.observation_layout, self.model
        state = read_platform_state(observation, layout, model, memory)
        reference = leg_reference(model, state)
        error = reference.lengths - state.leg_lengths
        memory["integral"] = memory["integral"] + error * self.dt
        return self.kp * error + self.ki * memory["integral"] + self.kd * (reference.rates - state.leg_rates)
