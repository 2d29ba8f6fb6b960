"""Output-feedback sliding mode control of a force-driven Stewart platform (seed 001 §3.2).

Seed 001 closes a task-space sliding mode controller around its nonlinear observer (§3.1, here
:class:`~baselines.leg_observer.LegLengthObserver`): the pose and twist come from the six leg
lengths alone, with no forward-kinematics iteration. Our copy of seed 001 stops in §3.1.2, so the
sliding mode design (§3.2) and its parameter tables (Tables 3.4-3.6) are missing; this is the
standard task-space design on the rigid-body model ``M(q) q̈ + C(q, q̇) q̇ + G = Jᵀ u`` of
Slotine and Li, *Applied Nonlinear Control* (1991), ch. 7 (§7.1.3 for the integral term):

- pose error ``e = [p - p_d; log(R R_dᵀ)]`` (world axes), ``ė = [v - v_d; ω - ω_d]``;
- sliding surface ``s = ė + 2Λe + Λ² ∫e`` (Slotine & Li's integral form, ``(d/dt + λ)² ∫e``:
  a constant model error, such as the ``uncertainty`` scenario's heavier payload, leaves no
  steady offset) or ``s = ė + Λe`` with ``integral=False``;
- wrench ``W = M̂ (q̈_d - 2Λė - Λ²e - η sat(s/φ)) + Ĉ q̇ + Ĝ``: the equivalent control of the
  nominal model plus a switching term smoothed in a boundary layer of width ``φ``;
- leg forces ``u = J⁻ᵀ (W - W_legs) + m_rod g n_z``
  (:meth:`~stewart_gym.models.platform_model.StewartPlatformModel.wrench_to_leg_forces_with_legs`).

With ``observation="pose"`` the same law runs on the measured pose and twist (state feedback, no
observer): seed 001's controller with the observer taken out, for comparison.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np

from baselines.leg_observer import LegLengthObserver, PlatformEstimate
from baselines.platform_state import FEEDFORWARD_BLOCKS, read_platform_state
from baselines.policy import BaselinePolicy
from stewart_gym.models.platform_model import StewartPlatformModel
from stewart_gym.models.rotations import matrix_to_rpy, rpy_to_matrix, skew, so3_log
from stewart_gym.validation import ConfigurationError


def sliding_mode_wrench(
    model: StewartPlatformModel,
    estimate: PlatformEstimate,
    error: np.ndarray,
    error_rate: np.ndarray,
    integral: np.ndarray | None,
    desired_acceleration: np.ndarray,
    bandwidth: np.ndarray,
    switching_gain: np.ndarray,
    boundary_layer: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """Task-space sliding mode wrench (Slotine & Li 1991, §7.1-7.2) on the nominal model.

    Parameters
    ----------
    model : StewartPlatformModel
        Nominal platform mass and inertia (``M̂``, ``Ĉ``, ``Ĝ``).
    estimate : PlatformEstimate
        Pose and twist the law acts on (observer estimate or measurement).
    error, error_rate : ndarray, shape (6,)
        ``e = [p - p_d; log(R R_dᵀ)]`` (m, rad) and ``ė = [v - v_d; ω - ω_d]`` (m/s, rad/s).
    integral : ndarray, shape (6,) or None
        ``∫e`` (m s, rad s) for the integral surface ``s = ė + 2Λe + Λ²∫e``; None for
        ``s = ė + Λe``.
    desired_acceleration : ndarray, shape (6,)
        ``[p̈_d; ω̇_d]``, m/s² and rad/s².
    bandwidth, switching_gain, boundary_layer : ndarray, shape (6,)
        ``Λ`` (1/s), ``η`` (m/s², rad/s²) and ``φ`` (m/s, rad/s) per pose axis.

    Returns
    -------
    wrench : ndarray, shape (6,)
        ``[F; τ]`` on the platform's centre of mass, world axes, N and N m.
    s : ndarray, shape (6,)
        The sliding variable.

    Raises
    ------
    ConfigurationError
        If a gain is not positive.
    """
    for name, value in (("bandwidth", bandwidth), ("switching_gain", switching_gain)):
        if np.any(np.asarray(value) <= 0.0):
            raise ConfigurationError(f"{name} must be positive, got {value}")
    if np.any(np.asarray(boundary_layer) <= 0.0):
        raise ConfigurationError(f"boundary_layer must be positive, got {boundary_layer}")
    lam = np.asarray(bandwidth, dtype=float)
    if integral is None:
        s = error_rate + lam * error
        reference = desired_acceleration - lam * error_rate
    else:
        s = error_rate + 2.0 * lam * error + lam**2 * integral
        reference = desired_acceleration - 2.0 * lam * error_rate - lam**2 * error
    command = reference - switching_gain * np.clip(s / boundary_layer, -1.0, 1.0)
    R, w = estimate.rotation, estimate.angular_velocity
    inertia = model.inertia_world(R)
    force = model.platform_mass * (command[:3] + np.array([0.0, 0.0, model.gravity]))
    torque = inertia @ command[3:] + skew(w) @ (inertia @ w)
    return np.concatenate((force, torque)), s


class ObserverSlidingMode(BaselinePolicy):
    """Seed 001 §3: task-space sliding mode control on the §3.1 observer's pose and twist.

    Parameters
    ----------
    env
        A force-driven platform env with a :class:`StewartPlatformModel` (effort unit N). With
        ``observation="leg_lengths"`` (what the registry builds) the controller reads the leg
        lengths only, through :class:`~baselines.leg_observer.LegLengthObserver` (the leg rates
        in the observation go unused: seed 001's LVDTs measure lengths); with ``"pose"`` it
        reads the measured pose and twist.
    bandwidth : tuple[float, float]
        ``Λ`` for translation and rotation, 1/s (default 10, 10).
    switching_gain : tuple[float, float]
        ``η``, m/s² and rad/s² (default 2, 2: above the ``uncertainty`` scenario's 10 % payload
        error, about 0.1 g / 1.1 ≈ 0.9 m/s²).
    boundary_layer : tuple[float, float]
        ``φ``, m/s and rad/s (default 0.05, 0.05: ``η / φ = 40`` 1/s, 0.4 per control step).
    integral : bool
        Use the integral sliding surface (default True).
    observer_gain : ndarray, shape (12, 6), optional
        The observer's gain (default :func:`~baselines.observer_design.observer_gain`'s).
    """

    name = "smc_observer"
    model_types = (StewartPlatformModel,)
    effort_units = ("N",)
    observation_blocks = (
        "leg_lengths",
        *FEEDFORWARD_BLOCKS,
    )
    #: the registry's default mode: output feedback from the leg lengths
    env_kwargs = {"observation": "leg_lengths"}

    def __init__(
        self,
        env: gym.Env,
        bandwidth: tuple[float, float] = (10.0, 10.0),
        switching_gain: tuple[float, float] = (2.0, 2.0),
        boundary_layer: tuple[float, float] = (0.05, 0.05),
        integral: bool = True,
        observer_gain: np.ndarray | None = None,
    ) -> None:
        super().__init__(env)
        self.bandwidth = np.repeat(np.asarray(bandwidth, dtype=float), 3)
        self.switching_gain = np.repeat(np.asarray(switching_gain, dtype=float), 3)
        self.boundary_layer = np.repeat(np.asarray(boundary_layer, dtype=float), 3)
        self.integral = bool(integral)
        self.uses_observer = "position_error" not in self.observation_layout
        self.observer = LegLengthObserver(self.model, observer_gain)
        self.last_estimate: PlatformEstimate | None = None

    def initial_memory(self) -> dict[str, Any]:
        return {"estimate": None, "lengths": None, "forces": None, "integral": np.zeros(6)}

    def _estimate(self, observation: np.ndarray, memory: dict[str, Any]) -> PlatformEstimate:
        layout = self.observation_layout
        if not self.uses_observer:
            state = read_platform_state(observation, layout, self.model, memory)
            return PlatformEstimate(state.position, state.rotation, state.velocity, state.angular_velocity)
        lengths = observation[layout["leg_lengths"]]
        if memory["estimate"] is None:  # the episode starts at the reference's pose, at rest
            estimate = PlatformEstimate(
                observation[layout["reference_position"]].copy(),
                rpy_to_matrix(*observation[layout["reference_rpy"]]),
                observation[layout["reference_velocity"]].copy(),
                observation[layout["reference_angular_velocity"]].copy(),
            )
        else:
            estimate = self.observer.update(
                memory["estimate"], memory["forces"], memory["lengths"], lengths, self.dt
            )
        memory["estimate"], memory["lengths"] = estimate, lengths.copy()
        return estimate

    def act(self, observation: np.ndarray, memory: dict[str, Any]) -> np.ndarray:
        model, layout = self.model, self.observation_layout
        estimate = self._estimate(observation, memory)
        ref_p = observation[layout["reference_position"]]
        ref_r = rpy_to_matrix(*observation[layout["reference_rpy"]])
        error = np.concatenate((estimate.position - ref_p, so3_log(estimate.rotation @ ref_r.T)))
        ref_twist = np.concatenate(
            (observation[layout["reference_velocity"]], observation[layout["reference_angular_velocity"]])
        )
        ref_acc = np.concatenate(
            (
                observation[layout["reference_acceleration"]],
                observation[layout["reference_angular_acceleration"]],
            )
        )
        integral = memory["integral"] if self.integral else None
        wrench, _ = sliding_mode_wrench(
            model,
            estimate,
            error,
            estimate.twist - ref_twist,
            integral,
            ref_acc,
            self.bandwidth,
            self.switching_gain,
            self.boundary_layer,
        )
        memory["integral"] = memory["integral"] + self.dt * error
        forces = model.wrench_to_leg_forces_with_legs(estimate.position, estimate.rotation, wrench)
        forces = np.clip(forces, -model.force_limit, model.force_limit)
        memory["forces"] = forces
        self.last_estimate = estimate
        return forces / model.force_limit

    def diagnostics(self) -> dict[str, np.ndarray]:
        """The estimate the last action was computed from: position (m), roll-pitch-yaw (rad),
        velocity (m/s) and angular velocity (rad/s)."""
        if self.last_estimate is None:
            return {}
        e = self.last_estimate
        return {
            "estimated_position": e.position.copy(),
            "estimated_rpy": matrix_to_rpy(e.rotation),
            "estimated_velocity": e.velocity.copy(),
            "estimated_angular_velocity": e.angular_velocity.copy(),
        }
