"""Observation layouts of the joint-tracking envs: block name -> slice, and each block's bound.

``env.unwrapped.observation_layout`` is one of these; the env writes its measurement blocks
(``positions``, ``velocities``) and the :class:`~stewart_gym.tasks.joint_tracking.JointTrackingTask`
the reference and error blocks, all through the layout. The baselines read the blocks by name.
"""

from __future__ import annotations

_REFERENCE_BLOCK = {
    "reference_positions": slice(12, 18),
    "reference_velocities": slice(18, 24),
    "reference_accelerations": slice(24, 30),
    "position_error": slice(30, 36),
    "velocity_error": slice(36, 42),
}
#: Puma560Tracking-v0, ``observation="state"``: the full measured joint state
STATE_LAYOUT: dict[str, slice] = {"positions": slice(0, 6), "velocities": slice(6, 12), **_REFERENCE_BLOCK}
#: ``observation="positions"``: encoders only (output feedback)
POSITIONS_LAYOUT: dict[str, slice] = {
    "positions": slice(0, 6),
    "reference_positions": slice(6, 12),
    "reference_velocities": slice(12, 18),
    "reference_accelerations": slice(18, 24),
    "position_error": slice(24, 30),
}
JOINT_BOUNDS: dict[str, float] = {
    "positions": 5.0,
    "velocities": 20.0,
    "reference_positions": 5.0,
    "reference_velocities": 10.0,
    "reference_accelerations": 100.0,
    "position_error": 10.0,
    "velocity_error": 30.0,
}
#: the observation modes and their layouts
JOINT_LAYOUTS: dict[str, dict[str, slice]] = {"state": STATE_LAYOUT, "positions": POSITIONS_LAYOUT}
