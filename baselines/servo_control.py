"""Baselines of the rotary-servo platform ``StewartServo-v0`` (seed 000).

- :class:`ServoFeedbackLinearizationLQR` (torque mode): seed 000 §4 on this machine. The
  translational and quaternion-attitude subsystems are feedback-linearized into unit double
  integrators and each gets an α-stabilized LQR (:func:`baselines.lqr_design.alpha_lqr`, the
  attitude part through :func:`baselines.fl_lqr.attitude_feedback_linearization`); the wrench goes
  to rod forces through the rod Jacobian (seed 000 Eq. 6, arm tips as base points) and on to servo
  torques through the arm levers. The legs' weight and the arms' (rotor) inertia, which seed 000
  does not model, are fed forward from the published model.
- :class:`ServoInverseKinematics` (angle mode): closed-form inverse kinematics of the reference,
  sent as servo angle targets to the servos' own position loops (what most hobby builds do), plus
  the angle offset that makes each proportional loop deliver its static gravity torque.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np

from baselines.fl_lqr import FeedbackLinearizedPlatform
from baselines.platform_state import PlatformState
from baselines.policy import BaselinePolicy
from stewart_gym.models.rotations import quaternion_to_matrix
from stewart_gym.models.rss_kinematics import ReachError
from stewart_gym.models.servo_platform_model import ServoPlatformModel

#: the state fields whose observation block has the same name
_SAME_NAMED = (
    "position",
    "velocity",
    "angular_velocity",
    "reference_position",
    "reference_velocity",
    "reference_angular_velocity",
    "reference_acceleration",
    "reference_angular_acceleration",
)


def servo_platform_state(observation: np.ndarray, layout: dict[str, slice]) -> PlatformState:
    """Decode a ``StewartServo-v0`` observation; the joint coordinates of this machine, the servo
    angles and rates, fill the ``leg_lengths`` / ``leg_rates`` fields."""
    obs = np.asarray(observation, dtype=float)
    return PlatformState(
        rotation=quaternion_to_matrix(obs[layout["quaternion"]]),
        reference_rotation=quaternion_to_matrix(obs[layout["reference_quaternion"]]),
        leg_lengths=obs[layout["servo_angles"]],
        leg_rates=obs[layout["servo_rates"]],
        **{name: obs[layout[name]] for name in _SAME_NAMED},
    )


class ServoFeedbackLinearizationLQR(FeedbackLinearizedPlatform):
    """Seed 000's feedback linearization + α-LQR for the servo platform (torque mode).

    Parameters
    ----------
    env
        A ``StewartServo-v0`` env with ``action_mode="torque"``.
    alpha, q_weight, r_weight
        As for :class:`~baselines.fl_lqr.FeedbackLinearizedPlatform`.
    compensate_legs
        Feed forward the legs' weight and the arm + rotor inertia ``J_a θ̈`` with
        ``θ̈ ≈ J [a; ω̇]`` (the ``J̇`` term is left out).
    """

    name = "fl_lqr"
    model_types = (ServoPlatformModel,)
    observation_blocks = ("position", "quaternion", "velocity", "angular_velocity", "servo_angles")
    # it feeds back the measured pose and twist, and sets torques
    env_attributes = {"action_mode": "torque", "observation_mode": "pose"}

    def servo_torques(self, observation: np.ndarray) -> np.ndarray:
        """Servo torques (N m) before normalisation and clipping."""
        model = self.model
        state = servo_platform_state(observation, self.observation_layout)
        p, R, inertia = state.position, state.rotation, model.platform_inertia
        acceleration, torque_body, wrench = self.platform_wrench(state)
        geometry = model.geometry
        try:
            torques = geometry.wrench_to_servo_torques(p, R, wrench)
        except (ReachError, np.linalg.LinAlgError):
            return np.zeros(6)  # a measured pose outside the workspace: nothing sensible to send
        if self.compensate_legs:
            omega_body = R.T @ state.angular_velocity
            omega_dot = R @ ((torque_body - np.cross(omega_body, inertia * omega_body)) / inertia)
            servo_acceleration = geometry.jacobian(p, R) @ np.concatenate((acceleration, omega_dot))
            torques = torques + model.leg_gravity_torques(p, R) + model.arm_inertia * servo_acceleration
        return torques

    def act(self, observation: np.ndarray, memory: dict[str, Any]) -> np.ndarray:
        return self.servo_torques(observation) / self.model.servo.stall_torque


class ServoInverseKinematics(BaselinePolicy):
    """Reference pose → closed-form servo angles → each servo's own position loop (angle mode).

    Parameters
    ----------
    env
        A ``StewartServo-v0`` env with ``action_mode="angle"``.
    gravity_offset
        Add to each target the error at which the servo's proportional loop makes the static
        torque that holds the platform there (``τ_g / (τ_s k_p)``, about 0.2° here).
    """

    name = "servo_ik"
    model_types = (ServoPlatformModel,)
    observation_blocks = ("reference_position", "reference_quaternion")
    env_attributes = {"action_mode": "angle"}
    env_kwargs = {"action_mode": "angle"}

    def __init__(self, env: gym.Env, gravity_offset: bool = True) -> None:
        super().__init__(env)
        self.gravity_offset = gravity_offset

    def initial_memory(self) -> dict[str, Any]:
        return {"last": None}

    def act(self, observation: np.ndarray, memory: dict[str, Any]) -> np.ndarray:
        model, layout = self.model, self.observation_layout
        obs = np.asarray(observation, dtype=float)
        p = obs[layout["reference_position"]]
        R = quaternion_to_matrix(obs[layout["reference_quaternion"]])
        try:
            angles = model.geometry.servo_angles(p, R)
        except ReachError:
            angles = memory["last"] if memory["last"] is not None else model.geometry.home_angles
        memory["last"] = angles
        servo = model.servo
        if self.gravity_offset:
            angles = angles + model.gravity_servo_torques(p, R) / (servo.stall_torque * servo.position_gain)
        return angles / servo.angle_range
