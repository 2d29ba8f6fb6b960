"""Learning declarations of the pose-tracking platforms (:mod:`stewart_gym.tasks.learning`),
beside their layouts in :mod:`stewart_gym.tasks.pose_layouts`.

Scales, by block (what a learner reads is ``(value - offset) / scale``).

**U-P-S platforms** (StewartPosture-v0, StewartPneumatic-v0 and envs built on them):

- errors (memory): pose mode, position error 10 mm and orientation error 0.01 rad;
  ``leg_lengths`` mode, the leg-length error ``l - l(p_r, R_r)`` 10 mm;
- rates: pose mode, velocity 0.1 m/s and angular velocity 0.1 rad/s; ``leg_lengths`` mode, the
  measured leg rates 0.1 m/s and the leg-rate error ``l̇ - J(p_r, R_r) [v_r; ω_r]`` 0.1 m/s;
- reference (both): position about home 50 mm, roll/pitch/yaw 0.05 rad, velocity 0.1 m/s,
  angular velocity 0.1 rad/s, accelerations 1 m/s² and 1 rad/s²;
- legs (both): leg lengths about home 50 mm; the pneumatic env adds, in pose mode, its leg rates
  at 0.1 m/s; an actuator's state blocks follow with their own scale and offset.

Task-space action (force-leg platforms): a unit is 600 N and 100 N m (4 m/s² and 8 rad/s² on the
nominal platform), turned into leg forces through the nominal Jacobian at the measured pose (in
the ``leg_lengths`` mode, the pose the measured leg lengths give by forward kinematics).

**Rotary-servo platform** (StewartServo-v0):

- errors (memory): pose mode, position error ``p - p_r`` 5 mm and orientation error (rotation
  vector of ``R R_rᵀ``, from the quaternions) 0.05 rad; ``servo_angles`` mode, the servo-angle
  error ``θ - θ(p_r, R_r)`` 0.05 rad;
- rates (pose mode): velocity 0.05 m/s, angular velocity 0.5 rad/s;
- reference (both): position about home 10 mm, velocity 0.05 m/s, angular velocity 0.5 rad/s,
  accelerations 0.5 m/s² and 5 rad/s²;
- servos (both): angles about home 0.3 rad, rates 3 rad/s.

Task-space action: a unit is 6 N and 0.01 N m (5 m/s² and 30 rad/s² on the nominal platform), at
the measured pose (in the ``servo_angles`` mode, the pose the servo angles give by forward
kinematics). Both sensor-only modes measure rates (leg rates, servo rates), so a memoryless policy
needs no frame history there. Hold (all): the env's ``hold_action()``.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from typing import Any

import numpy as np

from stewart_gym.models.rotations import quaternion_to_matrix, rpy_to_matrix
from stewart_gym.tasks.learning import (
    Difference,
    LearnedFeature,
    LearningDeclaration,
    PoseStartSpread,
    QuaternionError,
    ReferenceLegError,
    ReferenceServoError,
    TaskSpaceAction,
    features,
    unit_quaternion,
)
from stewart_gym.tasks.pose_tracking import pose_from_observation

Hold = Callable[[np.ndarray], np.ndarray]
Layout = Mapping[str, slice]

#: training starts: up to 20 mm / 2° off the reference (U-P-S), 4 mm / 2° (servo platform)
UPS_TRAINING_STARTS = PoseStartSpread(0.02, math.radians(2.0))
SERVO_TRAINING_STARTS = PoseStartSpread(0.004, math.radians(2.0))


def constant_hold(action: np.ndarray) -> Hold:
    """A hold prior that returns ``action`` (as float64) whatever the observation."""
    held = np.asarray(action, dtype=np.float64)
    return lambda obs: held


def _ups_reference(home: np.ndarray) -> tuple[LearnedFeature, ...]:
    return features(
        ("reference_position", 0.05, home),
        ("reference_rpy", 0.05),
        ("reference_velocity", 0.1),
        ("reference_angular_velocity", 0.1),
        ("reference_acceleration", 1.0),
        ("reference_angular_acceleration", 1.0),
    )


def _leg_force_wrench(model: object, layout: Layout) -> TaskSpaceAction:
    geometry, force_limit = model.geometry, model.force_limit  # type: ignore[attr-defined]

    def to_action(obs: np.ndarray, wrench: np.ndarray) -> np.ndarray:
        position, rotation = pose_from_observation(obs, layout)
        return np.linalg.solve(geometry.jacobian(position, rotation).T, wrench) / force_limit

    return TaskSpaceAction(600.0, 100.0, to_action)


def _leg_sensor_wrench(model: object, layout: Layout) -> TaskSpaceAction:
    """The task-space action of the ``leg_lengths`` mode: the pose from the measured leg lengths
    by forward kinematics (Newton from the reference pose, a few steps at most), then the same
    Jacobian map as the pose mode."""
    geometry, force_limit = model.geometry, model.force_limit  # type: ignore[attr-defined]

    def to_action(obs: np.ndarray, wrench: np.ndarray) -> np.ndarray:
        guess = np.asarray(obs[layout["reference_position"]], dtype=np.float64)
        rotation_guess = rpy_to_matrix(*np.asarray(obs[layout["reference_rpy"]], dtype=np.float64))
        lengths = np.asarray(obs[layout["leg_lengths"]], dtype=np.float64)
        position, rotation = geometry.forward_kinematics(lengths, guess, rotation_guess, tol=1e-10)
        return np.linalg.solve(geometry.jacobian(position, rotation).T, wrench) / force_limit

    return TaskSpaceAction(600.0, 100.0, to_action)


def ups_learning(
    model: object,
    layout: Layout,
    mode: str,
    hold: Hold,
    *,
    leg_rates_in_pose: bool = False,
    wrench: bool = True,
    extra_states: tuple[LearnedFeature, ...] = (),
    training_starts: PoseStartSpread | None = UPS_TRAINING_STARTS,
) -> LearningDeclaration:
    """The declaration of a U-P-S platform (the module docstring) in ``mode`` (``"pose"`` or
    ``"leg_lengths"``) over ``layout``: ``hold`` the holding prior; ``leg_rates_in_pose`` adds
    the leg rates to the pose mode's states; ``wrench`` offers the task-space action (force legs,
    pose mode); ``extra_states`` are appended (an actuator's state blocks);
    ``training_starts`` the training tasks' spread."""
    home = np.asarray(model.home_position, dtype=np.float64)  # type: ignore[attr-defined]
    geometry = model.geometry  # type: ignore[attr-defined]
    legs = LearnedFeature("leg_lengths", 0.05, geometry.leg_lengths(home, np.eye(3)))

    def pose() -> dict[str, Any]:
        leg_rates = features(("leg_rates", 0.1)) if leg_rates_in_pose else ()
        return {
            "errors": features(("position_error", 0.01), ("orientation_error", 0.01)),
            "states": (
                *features(("velocity", 0.1), ("angular_velocity", 0.1)),
                *_ups_reference(home),
                legs,
                *leg_rates,
                *extra_states,
            ),
            "task_space": _leg_force_wrench(model, layout) if wrench else None,
        }

    def leg_lengths() -> dict[str, Any]:
        return {
            "errors": (LearnedFeature("leg_length_error", 0.01, derive=ReferenceLegError(geometry)),),
            "states": (
                LearnedFeature("leg_rates", 0.1),
                LearnedFeature("leg_rate_error", 0.1, derive=ReferenceLegError(geometry, rates=True)),
                *_ups_reference(home),
                legs,
                *extra_states,
            ),
            "task_space": _leg_sensor_wrench(model, layout) if wrench else None,
            "velocities": "measured leg rates",
        }

    modes = {"pose": pose, "leg_lengths": leg_lengths}
    return _checked_declaration(layout, mode, modes, hold=hold, training_starts=training_starts)


def _checked_declaration(
    layout: Layout, mode: str, modes: dict[str, Callable[[], dict[str, Any]]], **common: Any
) -> LearningDeclaration:
    """The declaration of observation mode ``mode`` (``modes[mode]()`` its own keywords, ``common``
    those of every mode), checked against ``layout``."""
    if mode not in modes:
        raise ValueError(f"no learning declaration for observation mode {mode!r}")
    declaration = LearningDeclaration(**modes[mode](), **common)
    declaration.check(layout, f"observation={mode!r}")
    return declaration


def _servo_wrench(model: object, layout: Layout) -> TaskSpaceAction:
    """Servo torques for a wrench at the measured pose: the pose blocks (pose mode), or the pose
    the servo angles give by forward kinematics from the reference pose (servo_angles mode)."""
    geometry, stall = model.geometry, model.servo.stall_torque  # type: ignore[attr-defined]
    measured = "position" in layout

    def to_action(obs: np.ndarray, wrench: np.ndarray) -> np.ndarray:
        name = "" if measured else "reference_"
        position = np.asarray(obs[layout[f"{name}position"]], dtype=np.float64)
        quaternion = np.asarray(obs[layout[f"{name}quaternion"]], dtype=np.float64)
        rotation = quaternion_to_matrix(unit_quaternion(quaternion))
        if not measured:
            angles = np.asarray(obs[layout["servo_angles"]], dtype=np.float64)
            position, rotation = geometry.forward_kinematics(angles, position, rotation, tol=1e-10)
        return geometry.wrench_to_servo_torques(position, rotation, wrench) / stall

    return TaskSpaceAction(6.0, 0.01, to_action)


def servo_learning(model: object, layout: Layout, mode: str, hold: Hold) -> LearningDeclaration:
    """The declaration of the rotary-servo platform (the module docstring) in ``mode``
    (``"pose"`` or ``"servo_angles"``) over ``layout``."""
    home = np.asarray(model.home_position, dtype=np.float64)  # type: ignore[attr-defined]
    geometry = model.geometry  # type: ignore[attr-defined]
    reference = features(
        ("reference_position", 0.01, home),
        ("reference_velocity", 0.05),
        ("reference_angular_velocity", 0.5),
        ("reference_acceleration", 0.5),
        ("reference_angular_acceleration", 5.0),
    )
    servos = features(("servo_angles", 0.3, geometry.home_angles), ("servo_rates", 3.0))

    def pose() -> dict[str, Any]:
        return {
            "errors": (
                LearnedFeature("position_error", 0.005, derive=Difference("position", "reference_position")),
                LearnedFeature(
                    "orientation_error", 0.05, derive=QuaternionError("quaternion", "reference_quaternion")
                ),
            ),
            "states": (*features(("velocity", 0.05), ("angular_velocity", 0.5)), *reference, *servos),
        }

    def servo_angles() -> dict[str, Any]:
        return {
            "errors": (LearnedFeature("servo_angle_error", 0.05, derive=ReferenceServoError(geometry)),),
            "states": (*reference, *servos),
            "velocities": "measured servo rates",
        }

    modes = {"pose": pose, "servo_angles": servo_angles}
    return _checked_declaration(
        layout,
        mode,
        modes,
        hold=hold,
        task_space=_servo_wrench(model, layout),
        training_starts=SERVO_TRAINING_STARTS,
    )
