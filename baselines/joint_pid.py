"""Conventional joint-space control (seed 001 §2.3, Fig. 2.4): inverse kinematics of the reference
pose, then one PID per leg on its length."""

from __future__ import annotations

from typing import Any

import control
import gymnasium as gym
import numpy as np

from baselines.platform_state import REFERENCE_BLOCKS, read_platform_state
from baselines.policy import BaselinePolicy
from stewart_gym.models.platform_model import StewartPlatformModel
from stewart_gym.models.rotations import rpy_to_matrix
from stewart_gym.validation import ConfigurationError


def leg_pid_gains(effective_mass: float, bandwidth: float) -> tuple[float, float, float, np.ndarray]:
    """PID gains that put the three closed-loop poles of ``m l̈ = f`` at ``-bandwidth``.

    Parameters
    ----------
    effective_mass : float
        Mass the leg's actuator accelerates, kg (positive).
    bandwidth : float
        Magnitude of the triple closed-loop pole, rad/s (positive).

    Returns
    -------
    kp : float
        Proportional gain, N/m.
    ki : float
        Integral gain, N/(m s).
    kd : float
        Derivative gain, N s/m.
    poles : ndarray
        Closed-loop poles of ``m s³ + kd s² + kp s + ki`` computed by python-control.

    Raises
    ------
    ValueError
        If ``effective_mass`` or ``bandwidth`` is not positive and finite.

    Notes
    -----
    Matching ``m s³ + kd s² + kp s + ki = m (s + ω)³`` gives ``kd = 3mω``, ``kp = 3mω²``,
    ``ki = mω³``: a critically damped loop with no overshoot from the integrator.
    """
    for name, value in (("effective_mass", effective_mass), ("bandwidth", bandwidth)):
        if not (np.isfinite(value) and value > 0.0):
            raise ConfigurationError(f"{name} must be positive and finite, got {value}")
    m, w = float(effective_mass), float(bandwidth)
    kp, ki, kd = 3.0 * m * w**2, m * w**3, 3.0 * m * w
    plant = control.tf([1.0], [m, 0.0, 0.0])
    pid = control.tf([kd, kp, ki], [1.0, 0.0])
    poles = control.poles(control.feedback(plant * pid, 1))
    return kp, ki, kd, poles


def leg_effective_mass(model: Any) -> float:
    """Largest diagonal entry of the leg-space inertia ``J⁻ᵀ M J⁻¹`` at home, plus one rod, kg."""
    return float(np.max(np.diag(model.leg_space_inertia(model.home_position, np.eye(3)))))


class JointPID(BaselinePolicy):
    """Independent leg-length PID with the reference's static leg forces as feed-forward.

    ``f = f_g(pose_ref) + kp e + ki ∫e + kd ė`` with ``e = l_d - l``, ``l_d`` the inverse kinematics
    of the reference pose and ``ė = J(pose_ref) twist_ref - l̇``. The gravity feed-forward is an
    addition to seed 001's scheme: without it the integrator alone must build up ~400 N per leg,
    which costs a large transient at every start. Gains: :func:`leg_pid_gains` with the leg-space
    effective mass at home and a 15 rad/s triple pole (at the 100 Hz control rate, 20 rad/s
    already rings into saturation: the sample-and-hold delay eats the phase margin).

    Parameters
    ----------
    env
        The env to drive: a force-leg platform (``StewartPlatformModel``) observing leg lengths
        and the reference pose.
    bandwidth
        The PID's triple closed-loop pole, rad/s (default 15).
    """

    name = "joint_pid"
    model_types = (StewartPlatformModel,)
    effort_units = ("N",)
    observation_blocks = ("leg_lengths", *REFERENCE_BLOCKS)

    def __init__(self, env: gym.Env, bandwidth: float = 15.0) -> None:
        super().__init__(env)
        self.kp, self.ki, self.kd, self.poles = leg_pid_gains(leg_effective_mass(self.model), bandwidth)

    def initial_memory(self) -> dict[str, Any]:
        return {"integral": np.zeros(6)}

    def act(self, observation: np.ndarray, memory: dict[str, Any]) -> np.ndarray:
        layout, model = self.observation_layout, self.model
        lengths = observation[layout["leg_lengths"]]
        ref_p = observation[layout["reference_position"]]
        ref_r = rpy_to_matrix(*observation[layout["reference_rpy"]])
        J_ref = model.geometry.jacobian(ref_p, ref_r)
        ref_twist = np.concatenate(
            (observation[layout["reference_velocity"]], observation[layout["reference_angular_velocity"]])
        )
        if "leg_rates" in layout:
            rates = observation[layout["leg_rates"]]
        else:
            rates = read_platform_state(observation, layout, model, memory).leg_rates
        error = model.geometry.leg_lengths(ref_p, ref_r) - lengths
        memory["integral"] = memory["integral"] + error * self.dt
        force = (
            model.gravity_leg_forces(ref_p, ref_r)
            + self.kp * error
            + self.ki * memory["integral"]
            + self.kd * (J_ref @ ref_twist - rates)
        )
        return force / model.force_limit
