"""The scenarios of ``StewartServo-v0``, sized for seed 000's desk-size servo platform: its
disturbance loads and the blocks its sensor noise perturbs."""

from __future__ import annotations

from stewart_gym.scenarios.disturbances import WrenchEvent, WrenchSchedule

#: the blocks the ``noise`` scenario perturbs and their sizes, in the order it draws them (the
#: order fixes a seed's noise sequence)
SERVO_NOISE_BLOCKS: tuple[tuple[str, int], ...] = (
    ("position", 3),
    ("orientation", 3),
    ("velocity", 3),
    ("angular_velocity", 3),
    ("servo_angles", 6),
    ("servo_rates", 6),
)
#: the noise keywords' stems (``position_noise``, ...), in the order of ``SERVO_NOISE_BLOCKS``
SERVO_NOISE_KEYWORDS = (
    "position",
    "orientation",
    "velocity",
    "angular_velocity",
    "servo_angle",
    "servo_rate",
)


def servo_disturbance(weight: float, radius: float) -> WrenchSchedule:
    """The ``disturbance`` scenario sized for a desk platform of weight ``W`` and radius ``r``.

    - a step load from 2 s to 5 s: force (0.05 W, -0.025 W, -0.04 W) and torque (0, 0.003 W r, 0)
      (a 50 g weight set 12 mm off centre, and a light sideways push);
    - a lateral knock at 6 s: 0.5 W for 20 ms (0.12 N s);
    - a yaw torque impulse at 8 s: 0.007 W r for 50 ms.
    """
    w, wr = weight, weight * radius
    return WrenchSchedule(
        (
            WrenchEvent(2.0, 3.0, (0.05 * w, -0.025 * w, -0.04 * w), (0.0, 0.003 * wr, 0.0)),
            WrenchEvent(6.0, 0.02, (0.0, 0.5 * w, 0.0), (0.0, 0.0, 0.0)),
            WrenchEvent(8.0, 0.05, (0.0, 0.0, 0.0), (0.0, 0.0, 0.007 * wr)),
        )
    )
