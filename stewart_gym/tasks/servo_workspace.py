"""The pose-tracking task sized for seed 000's desk-size servo platform.

The reference library's defaults are for ~1 m legs; these sizes keep every built-in reference
inside the 6-RSS platform's reach (about ±15 mm and ±10°), and the ``regulation`` case starts
tilted as seed 000's does.
"""

from __future__ import annotations

import math
from typing import Any

from stewart_gym.tasks.pose_tracking import REGULATION
from stewart_gym.tasks.references import REFERENCE_NAMES

SERVO_REFERENCE_NAMES: tuple[str, ...] = (REGULATION, *REFERENCE_NAMES)

#: Reference sizes for a desk-size platform.
SERVO_REFERENCE_KWARGS: dict[str, dict[str, Any]] = {
    "step": {"position_offset": (0.01, 0.0, 0.01), "rpy_offset": (0.0, math.radians(3.0), 0.0)},
    "sine": {"axis": "z", "amplitude": 0.01, "frequency_hz": 0.5},
    "circle": {"radius": 0.01, "period": 4.0},
    "rotation": {"amplitudes_rad": (math.radians(5.0),) * 3, "frequencies_hz": (0.25, 0.2, 0.15)},
    "random": {"max_translation": 0.006, "max_rotation": math.radians(3.0)},
}

#: Initial orientation of the ``regulation`` task (roll, pitch, yaw), rad. Seed 000's Table 2 row
#: "Initial orientation, top platform" is empty in our copy; this is our stand-in.
REGULATION_INITIAL_RPY = (math.radians(5.0), math.radians(-5.0), math.radians(5.0))

#: The largest initial speed (m/s) and angular rate (rad/s) a reset may ask for.
MAX_INITIAL_SPEED, MAX_INITIAL_RATE = 2.0, 50.0
