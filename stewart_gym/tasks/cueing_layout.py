"""The motion-cueing env's observation layout and bounds (``StewartMotionCueing-v0``)."""

from __future__ import annotations

import math

from stewart_gym.layout import stacked_layout

#: observation bounds per block (the float32 box; values beyond are clipped)
CUEING_BOUNDS: dict[str, float] = {
    "vehicle_specific_force": 30.0,
    "vehicle_angular_velocity": 5.0,
    "preview": 30.0,
    "perceived_vehicle": 30.0,
    "perceived_simulator": 30.0,
    "platform_offset": 1.0,
    "platform_rpy": math.pi,
    "platform_velocity": 5.0,
    "platform_angular_velocity": 10.0,
    "stroke_use": 2.0,
    "command": 1.0,
    "command_rates": 10.0,
}


def cueing_layout(preview_steps: int, rates: bool) -> dict[str, slice]:
    """The layout: the vehicle's motion (with ``preview_steps`` future samples of it where
    asked), the perceived motions, the platform's pose and twist, the stroke use and the last
    command, and the rate command's state (9) where the action is rates."""
    sizes: dict[str, int] = {"vehicle_specific_force": 3, "vehicle_angular_velocity": 3}
    if preview_steps:
        sizes["preview"] = 6 * preview_steps
    sizes.update(
        {
            "perceived_vehicle": 6,
            "perceived_simulator": 6,
            "platform_offset": 3,
            "platform_rpy": 3,
            "platform_velocity": 3,
            "platform_angular_velocity": 3,
            "stroke_use": 6,
            "command": 6,
        }
    )
    if rates:
        sizes["command_rates"] = 9
    return stacked_layout(sizes)
