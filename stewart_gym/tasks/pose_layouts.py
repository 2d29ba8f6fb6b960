"""Observation layouts of the pose-tracking envs: block name -> slice, and each block's bound.

``env.unwrapped.observation_layout`` is one of these; the envs write their observations through
it and build their observation space from it with :func:`stewart_gym.tasks.layout.observation_box`.
"""

from __future__ import annotations

import math

#: StewartPosture-v0, ``observation="pose"``
#: the reference block of both StewartPosture-v0 layouts, at indices 12-29
_REFERENCE_BLOCK: dict[str, slice] = {
    "reference_position": slice(12, 15),
    "reference_rpy": slice(15, 18),
    "reference_velocity": slice(18, 21),
    "reference_angular_velocity": slice(21, 24),
    "reference_acceleration": slice(24, 27),
    "reference_angular_acceleration": slice(27, 30),
}
POSE_LAYOUT: dict[str, slice] = {
    "position_error": slice(0, 3),
    "orientation_error": slice(3, 6),
    "velocity": slice(6, 9),
    "angular_velocity": slice(9, 12),
    **_REFERENCE_BLOCK,
    "leg_lengths": slice(30, 36),
}
#: StewartPosture-v0, ``observation="leg_lengths"``
LEG_LAYOUT: dict[str, slice] = {"leg_lengths": slice(0, 6), "leg_rates": slice(6, 12), **_REFERENCE_BLOCK}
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

#: StewartServo-v0, ``observation="pose"``
SERVO_LAYOUT: dict[str, slice] = {
    "position": slice(0, 3),
    "quaternion": slice(3, 7),
    "velocity": slice(7, 10),
    "angular_velocity": slice(10, 13),
    "reference_position": slice(13, 16),
    "reference_quaternion": slice(16, 20),
    "reference_velocity": slice(20, 23),
    "reference_angular_velocity": slice(23, 26),
    "reference_acceleration": slice(26, 29),
    "reference_angular_acceleration": slice(29, 32),
    "servo_angles": slice(32, 38),
    "servo_rates": slice(38, 44),
}
#: ``observation="servo_angles"``: joint-space sensors only (what the servos' potentiometers give).
SERVO_JOINT_LAYOUT: dict[str, slice] = {
    "servo_angles": slice(0, 6),
    "servo_rates": slice(6, 12),
    "reference_position": slice(12, 15),
    "reference_quaternion": slice(15, 19),
    "reference_velocity": slice(19, 22),
    "reference_angular_velocity": slice(22, 25),
    "reference_acceleration": slice(25, 28),
    "reference_angular_acceleration": slice(28, 31),
}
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
