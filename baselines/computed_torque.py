"""Seed 004: feedback linearization (computed torque) of the PUMA 560, with and without a Kalman filter.

With E = X_d - X (Eq. 25) the law makes every joint's error obey seed 004 Eq. (21),
``ë = -K_p e - K_d ė``, an A matrix of ``[[0, 1], [-K_p, -K_d]]`` blocks (Eq. 22 is the case
K_p = K_d = 1, too slow for the paper's set points in 2 s; the defaults here are critically damped
at ω_n = 5 rad/s). Solving the even rows of Eq. (27) for the torque:

    τ = (M(q) + J_a)(q̈_d + K_d ė + K_p e) + C(q, q̇)q̇ + G(q) - τ_f(v)

with the nominal model's friction τ_f compensated in the direction ``v = q̇ + dt·a`` the joint is
commanded to move (a joint held by stiction is pushed out of it), then saturated at the limits.
``computed_torque_kf`` feeds the law the estimate of the per-joint Kalman filter of
:mod:`baselines.joint_kalman` (Eqs. 28-35).
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np

from baselines.joint_kalman import JointKalmanFilter, design_joint_kalman
from baselines.policy import BaselinePolicy
from stewart_gym.models.puma560 import Puma560Model
from stewart_gym.validation import ConfigurationError

VELOCITY_SOURCES = ("measured", "finite_difference")


def error_dynamics_matrix(kp: np.ndarray, kd: np.ndarray) -> np.ndarray:
    """Seed 004 Eq. (22) for gains ``kp``, ``kd``: the 12x12 block-diagonal closed-loop error matrix
    with ``[[0, 1], [-kp_i, -kd_i]]`` blocks (state ordered e_1, ė_1, ..., e_6, ė_6)."""
    A = np.zeros((12, 12))
    for i in range(6):
        A[2 * i, 2 * i + 1] = 1.0
        A[2 * i + 1, 2 * i] = -kp[i]
        A[2 * i + 1, 2 * i + 1] = -kd[i]
    return A


class ComputedTorque(BaselinePolicy):
    """Computed torque from the measured state (or, without rate sensing, differenced angles).

    Parameters
    ----------
    env
        A ``Puma560Tracking-v0`` env.
    natural_frequency, damping_ratio
        Error dynamics ``s² + 2ζω_n s + ω_n²`` (``K_p = ω_n²``, ``K_d = 2ζω_n``) unless ``kp``/``kd``
        are given; seed 004's Eq. (22) is ``kp = kd = 1``.
    kp, kd
        Explicit gains, 1/s² and 1/s (scalars or 6 values).
    velocity
        ``"measured"`` uses the observed rates; ``"finite_difference"`` differences the observed
        angles over one control step (forced in the ``positions`` observation).
    compensate_friction
        Add the nominal model's viscous and Coulomb friction.
    """

    name = "computed_torque"
    model_types = (Puma560Model,)
    observation_blocks = (
        "positions",
        "reference_positions",
        "reference_velocities",
        "reference_accelerations",
    )

    def __init__(
        self,
        env: gym.Env,
        natural_frequency: float = 5.0,
        damping_ratio: float = 1.0,
        kp: float | np.ndarray | None = None,
        kd: float | np.ndarray | None = None,
        velocity: str = "measured",
        compensate_friction: bool = True,
    ) -> None:
        super().__init__(env)
        if not (np.isfinite(natural_frequency) and natural_frequency > 0):
            raise ConfigurationError(f"natural_frequency must be > 0 rad/s, got {natural_frequency}")
        if not (np.isfinite(damping_ratio) and damping_ratio > 0):
            raise ConfigurationError(f"damping_ratio must be > 0, got {damping_ratio}")
        if velocity not in VELOCITY_SOURCES:
            raise ConfigurationError(
                f"velocity must be one of {', '.join(VELOCITY_SOURCES)}; got {velocity!r}"
            )
        for name, value in (("kp", kp), ("kd", kd)):
            if value is not None and not np.all(np.asarray(value, dtype=float) > 0):
                raise ConfigurationError(f"{name} must be > 0, got {value!r}")
        self.kp = np.broadcast_to(np.asarray(natural_frequency**2 if kp is None else kp, float), (6,)).copy()
        self.kd = np.broadcast_to(
            np.asarray(2 * damping_ratio * natural_frequency if kd is None else kd, float), (6,)
        ).copy()
        self.has_rates = "velocities" in self.observation_layout
        self.velocity = velocity if self.has_rates else "finite_difference"
        self.compensate_friction = bool(compensate_friction)
        self.limits = np.asarray(self.model.torque_limit, dtype=float)
        self.last_estimate: tuple[np.ndarray, np.ndarray] | None = None

    def error_dynamics(self) -> np.ndarray:
        """The closed-loop error matrix A of Eq. (22) for this policy's gains."""
        return error_dynamics_matrix(self.kp, self.kd)

    def initial_memory(self) -> dict[str, Any]:
        return {"previous_q": None}

    def _measure(self, obs: np.ndarray) -> tuple[np.ndarray, np.ndarray | None]:
        layout = self.observation_layout
        q = obs[layout["positions"]].astype(float)
        qd = obs[layout["velocities"]].astype(float) if self.has_rates else None
        return q, qd

    def _state(self, obs: np.ndarray, memory: dict[str, Any]) -> tuple[np.ndarray, np.ndarray]:
        q, qd = self._measure(obs)
        if self.velocity == "finite_difference":
            previous = memory["previous_q"]
            qd = np.zeros(6) if previous is None else (q - previous) / self.dt
            memory["previous_q"] = q
        assert qd is not None
        return q, qd

    def torques(
        self, obs: np.ndarray, q: np.ndarray, qd: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Unsaturated torque, commanded acceleration and total inertia for a state estimate."""
        layout = self.observation_layout
        q_d = obs[layout["reference_positions"]].astype(float)
        qd_d = obs[layout["reference_velocities"]].astype(float)
        qdd_d = obs[layout["reference_accelerations"]].astype(float)
        acceleration = qdd_d + self.kd * (qd_d - qd) + self.kp * (q_d - q)
        M, h = self.model.mass_and_bias(q, qd)
        M[np.diag_indices(6)] += self.model.armature
        tau = M @ acceleration + h
        if self.compensate_friction:
            tau -= self.model.friction(qd + self.dt * acceleration)
        return tau, acceleration, M

    def act(self, observation: np.ndarray, memory: dict[str, Any]) -> np.ndarray:
        q, qd = self._state(observation, memory)
        self.last_estimate = (q, qd)
        tau, _, _ = self.torques(observation, q, qd)
        return np.clip(tau / self.limits, -1.0, 1.0)

    def diagnostics(self) -> dict[str, np.ndarray]:
        """The state estimate the last action was computed from (for plots)."""
        if self.last_estimate is None:
            return {}
        return {
            "estimated_positions": self.last_estimate[0].copy(),
            "estimated_velocities": self.last_estimate[1].copy(),
        }


class ComputedTorqueKF(ComputedTorque):
    """Computed torque fed by a per-joint steady-state Kalman filter (seed 004 Eqs. 28-35).

    Parameters
    ----------
    env
        The env to drive: an arm (``Puma560Model``) observing joint angles and the reference.
    **kwargs
        :class:`ComputedTorque`'s gains and options (its velocity source is the filter's estimate).
    acceleration_noise
        Process noise, rad/s² (model error and loads the filter must follow).
    position_noise, velocity_noise
        Measurement noise the filter is designed for, rad and rad/s (default: the env's sensors,
        1 mrad and √2·1 mrad / dt).
    """

    name = "computed_torque_kf"

    def __init__(
        self,
        env: gym.Env,
        acceleration_noise: float = 3.0,
        position_noise: float | None = None,
        velocity_noise: float | None = None,
        **kwargs: Any,
    ) -> None:
        super().__init__(env, **kwargs)
        base = env.unwrapped
        position_noise = (
            float(getattr(base, "position_noise", 1e-3)) if position_noise is None else position_noise
        )
        if velocity_noise is None:
            velocity_noise = float(getattr(base, "velocity_noise", np.sqrt(2) * position_noise / self.dt))
        self.design = design_joint_kalman(
            self.dt, acceleration_noise, position_noise, velocity_noise if self.has_rates else None
        )

    def initial_memory(self) -> dict[str, Any]:
        return {"filter": JointKalmanFilter(self.design), "applied_acceleration": np.zeros(6)}

    def act(self, observation: np.ndarray, memory: dict[str, Any]) -> np.ndarray:
        q_meas, qd_meas = self._measure(observation)
        kf: JointKalmanFilter = memory["filter"]
        kf.update(q_meas, qd_meas, memory["applied_acceleration"])
        q, qd = kf.q.copy(), kf.qd.copy()
        self.last_estimate = (q, qd)
        tau, acceleration, M = self.torques(observation, q, qd)
        saturated = np.clip(tau, -self.limits, self.limits)
        # what the saturated torque does to the nominal linearized joints: a + M⁻¹(τ_sat - τ)
        applied = acceleration
        if np.any(saturated != tau):
            applied = acceleration + np.linalg.solve(M, saturated - tau)
        memory["applied_acceleration"] = applied
        return saturated / self.limits
