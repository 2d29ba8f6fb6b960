"""Feedback linearization + α-stabilized LQR (seed 000 §4) for a force-driven Stewart platform.

The platform's Newton–Euler dynamics split into a translational subsystem (S̄1, ``m p̈ = F + m g``)
and a quaternion attitude subsystem (S̄2, ``q̇ = ½ [-ρᵀ; aI + S(ρ)] ω``, ``I ω̇ = τ - ω × Iω``).
Feedback linearization turns both into unit double integrators: ``p̈ = v_p`` and, with the vector
part ``ρ_e`` of the error quaternion as output (relative degree 2, decoupling matrix
``½ (a_e I + S(ρ_e)) I⁻¹`` of determinant ∝ ``a_e``, seed 000 §4.4), ``ρ̈_e = v_R``. An α-stabilized
LQR (:func:`baselines.lqr_design.alpha_lqr`) designed on each double integrator gives ``v``; the
resulting wrench is mapped to leg forces through the Jacobian transpose, ``f = J⁻ᵀ [F; τ]``.

Seed 000 writes the regulation problem; this is its tracking form: the error quaternion is
``q_e = quat(R_dᵀ R)`` and the desired trajectory's acceleration is fed forward.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np

from baselines.lqr_design import three_axis_alpha_lqr
from baselines.platform_state import FEEDFORWARD_BLOCKS, PlatformState, read_platform_state
from baselines.policy import BaselinePolicy
from stewart_gym.models.platform_model import StewartPlatformModel
from stewart_gym.models.rotations import matrix_to_quaternion, skew


def attitude_feedback_linearization(
    state: PlatformState, inertia_body: np.ndarray, gain: np.ndarray
) -> np.ndarray:
    """Body-frame torque that makes the error-quaternion vector part obey ``ρ̈_e = -K [ρ_e; ρ̇_e]``.

    Parameters
    ----------
    state : PlatformState
        Measured pose and twist and the reference (world axes).
    inertia_body : ndarray, shape (3,)
        Principal moments of inertia in the platform frame, kg m².
    gain : ndarray, shape (3, 6)
        LQR gain on ``[ρ_e, ρ̇_e]``.

    Returns
    -------
    ndarray, shape (3,)
        Torque in the platform frame, N m.
    """
    R, R_d = state.rotation, state.reference_rotation
    R_e = R_d.T @ R
    q_e = matrix_to_quaternion(R_e)  # scalar part >= 0: the short way round
    a_e, rho_e = q_e[0], q_e[1:]
    omega = R.T @ state.angular_velocity
    omega_d = R_d.T @ state.reference_angular_velocity
    omega_d_dot = R_d.T @ state.reference_angular_acceleration
    omega_d_in_body = R_e.T @ omega_d
    omega_e = omega - omega_d_in_body
    coupling = a_e * np.eye(3) + skew(rho_e)
    rho_e_dot = 0.5 * coupling @ omega_e
    a_e_dot = -0.5 * rho_e @ omega_e
    v = -gain @ np.concatenate((rho_e, rho_e_dot))
    drift = (a_e_dot * np.eye(3) + skew(rho_e_dot)) @ omega_e
    omega_e_dot = np.linalg.solve(coupling, 2.0 * v - drift)
    omega_dot = omega_e_dot - np.cross(omega_e, omega_d_in_body) + R_e.T @ omega_d_dot
    return inertia_body * omega_dot + np.cross(omega, inertia_body * omega)


class FeedbackLinearizedPlatform(BaselinePolicy):
    """Base of seed 000's controller on any platform: the α-LQR gains (one design for the
    translation and attitude double integrators, as seed 000 uses one Q, R for both) and the
    feedback-linearised platform wrench. A subclass maps the wrench to its actuators.

    Parameters
    ----------
    env
        The env to drive; its nominal model supplies mass, inertia and geometry.
    alpha
        Prescribed degree of stability, 1/s (default 10, seed 000 Eq. 31).
    q_weight, r_weight
        LQR weights ``Q = q I₆``, ``R = r I₃`` on each unit double integrator (default 1 and 1,
        seed 000 Eq. 31).
    compensate_legs
        Also compensate the legs' own dynamics (each subclass says how).
    """

    def __init__(
        self,
        env: gym.Env,
        alpha: float = 10.0,
        q_weight: float = 1.0,
        r_weight: float = 1.0,
        compensate_legs: bool = True,
    ) -> None:
        super().__init__(env)
        gain, poles = three_axis_alpha_lqr(alpha, q_weight, r_weight)
        self.translation_gain, self.translation_poles = gain, poles
        self.attitude_gain, self.attitude_poles = gain, poles
        self.alpha = float(alpha)
        self.compensate_legs = compensate_legs

    def initial_memory(self) -> dict[str, Any]:
        return {}

    def platform_wrench(self, state: PlatformState) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Commanded linear acceleration, body torque and world wrench ``[F; R τ]`` for ``state``."""
        model = self.model
        error = np.concatenate(
            (state.position - state.reference_position, state.velocity - state.reference_velocity)
        )
        acceleration = state.reference_acceleration - self.translation_gain @ error
        force = model.platform_mass * (acceleration + np.array([0.0, 0.0, model.gravity]))
        torque_body = attitude_feedback_linearization(state, model.platform_inertia, self.attitude_gain)
        return acceleration, torque_body, np.concatenate((force, state.rotation @ torque_body))


class FeedbackLinearizationLQR(FeedbackLinearizedPlatform):
    """Seed 000's controller: feedback linearization plus α-LQR on both subsystems.

    Parameters
    ----------
    env, alpha, q_weight, r_weight
        As for :class:`FeedbackLinearizedPlatform`.
    compensate_legs
        Add the legs' own weight to the force mapping
        (:meth:`~stewart_gym.models.platform_model.StewartPlatformModel.wrench_to_leg_forces_with_legs`).
        Seed 000 models the platform only; without this the 11.5 kg legs sag the platform by
        about 1.5 mm.
    """

    name = "fl_lqr"
    model_types = (StewartPlatformModel,)
    effort_units = ("N",)
    observation_blocks = (
        "leg_lengths",
        *FEEDFORWARD_BLOCKS,
    )

    def act(self, observation: np.ndarray, memory: dict[str, Any]) -> np.ndarray:
        model = self.model
        state = read_platform_state(observation, self.observation_layout, model, memory)
        _, _, wrench = self.platform_wrench(state)
        if self.compensate_legs:
            leg_forces = model.wrench_to_leg_forces_with_legs(state.position, state.rotation, wrench)
        else:
            leg_forces = model.wrench_to_leg_forces(state.position, state.rotation, wrench)
        return leg_forces / model.force_limit
