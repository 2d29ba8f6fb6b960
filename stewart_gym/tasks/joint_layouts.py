"""Observation layouts of the joint-tracking envs: block name -> slice, and each block's bound.

``env.unwrapped.observation_layout`` is one of these; the env writes its measurement blocks
(``positions``, ``velocities``) and the :class:`~stewart_gym.tasks.joint_tracking.JointTrackingTask`
the reference and error blocks, all through the layout. The baselines read the blocks by name.
"""

from __future__ import annotations

from stewart_gym.layout import stacked_layout

_REFERENCE_SIZES = {"reference_positions": 6, "reference_velocities": 6, "reference_accelerations": 6}
_JOINTS = {"positions": 6}
#: Puma560Tracking-v0, ``observation="state"``: the full measured joint state
STATE_LAYOUT: dict[str, slice] = stacked_layout(
    {**_JOINTS, "velocities": 6}, _REFERENCE_SIZES, {"position_error": 6, "velocity_error": 6}
)
#: ``observation="positions"``: encoders only (output feedback)
POSITIONS_LAYOUT: dict[str, slice] = stacked_layout(_JOINTS, _REFERENCE_SIZES, {"position_error": 6})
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
