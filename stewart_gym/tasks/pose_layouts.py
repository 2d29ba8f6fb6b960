"""Observation layouts of the pose-tracking envs: block name -> slice, and each block's bound.

``env.unwrapped.observation_layout`` is one of these; the envs write their observations through
it and build their observation space from it with :func:`stewart_gym.layout.observation_box`.
"""

from __future__ import annotations

import math

from stewart_gym.layout import stacked_layout

#: the reference blocks of both StewartPosture-v0 layouts
_REFERENCE_SIZES = {
    "reference_position": 3,
    "reference_rpy": 3,
    "reference_velocity": 3,
    "reference_angular_velocity": 3,
    "reference_acceleration": 3,
    "reference_angular_acceleration": 3,
}
_ERROR_SIZES = {"position_error": 3, "orientation_error": 3, "velocity": 3, "angular_velocity": 3}
#: StewartPosture-v0, ``observation="pose"``
POSE_LAYOUT: dict[str, slice] = stacked_layout(_ERROR_SIZES, _REFERENCE_SIZES, {"leg_lengths": 6})
#: ``observation="pose"`` with the leg rates after the leg lengths (the fluid legs' envs, before
#: their pressure blocks; the electric legs' env, before its currents)
POSE_RATES_LAYOUT: dict[str, slice] = stacked_layout(
    _ERROR_SIZES, _REFERENCE_SIZES, {"leg_lengths": 6}, {"leg_rates": 6}
)
#: StewartPosture-v0, ``observation="leg_lengths"``
LEG_LAYOUT: dict[str, slice] = stacked_layout({"leg_lengths": 6, "leg_rates": 6}, _REFERENCE_SIZES)
POSE_BOUNDS: dict[str, float] = {
    "position_error": 1.0,
    "orientation_error": math.pi,
    "velocity": 5.0,
    "angular_velocity": 10.0,
    "reference_position": 3.0,
    "reference_rpy": math.pi,
    "reference_velocity": 5.0,
    "reference_angular_velocity": 10.0,
    "reference_acceleration": 50.0,
    "reference_angular_acceleration": 100.0,
    "leg_lengths": 3.0,
    "leg_rates": 5.0,
}

_SERVO_REFERENCE_SIZES = {
    "reference_position": 3,
    "reference_quaternion": 4,
    "reference_velocity": 3,
    "reference_angular_velocity": 3,
    "reference_acceleration": 3,
    "reference_angular_acceleration": 3,
}
_SERVO_SIZES = {"servo_angles": 6, "servo_rates": 6}
_PLATFORM_SIZES = {"position": 3, "quaternion": 4, "velocity": 3, "angular_velocity": 3}
#: StewartServo-v0, ``observation="pose"``
SERVO_LAYOUT: dict[str, slice] = stacked_layout(_PLATFORM_SIZES, _SERVO_REFERENCE_SIZES, _SERVO_SIZES)
#: ``observation="servo_angles"``: joint-space sensors only (what the servos' potentiometers give).
SERVO_JOINT_LAYOUT: dict[str, slice] = stacked_layout(_SERVO_SIZES, _SERVO_REFERENCE_SIZES)
SERVO_BOUNDS: dict[str, float] = {
    "position": 1.0,
    "quaternion": 1.0,
    "velocity": 5.0,
    "angular_velocity": 50.0,
    "reference_position": 1.0,
    "reference_quaternion": 1.0,
    "reference_velocity": 5.0,
    "reference_angular_velocity": 50.0,
    "reference_acceleration": 50.0,
    "reference_angular_acceleration": 500.0,
    "servo_angles": math.pi,
    "servo_rates": 100.0,
}
