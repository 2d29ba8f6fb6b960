"""What a Stewart-platform controller reads from an observation: measured pose, twist, reference."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from stewart_gym.models.platform_model import StewartPlatformModel
from stewart_gym.models.rotations import rpy_to_matrix, so3_exp

#: the pose reference and its rates: blocks of every pose-tracking observation a platform
#: controller reads (``read_platform_state`` decodes them)
REFERENCE_BLOCKS: tuple[str, ...] = (
    "reference_position",
    "reference_rpy",
    "reference_velocity",
    "reference_angular_velocity",
)
#: the reference with its accelerations, the blocks a controller with feed-forward reads
FEEDFORWARD_BLOCKS: tuple[str, ...] = (
    *REFERENCE_BLOCKS,
    "reference_acceleration",
    "reference_angular_acceleration",
)


@dataclass
class PlatformState:
    """Measured platform state and the reference, world axes, SI units."""

    position: np.ndarray
    rotation: np.ndarray
    velocity: np.ndarray
    angular_velocity: np.ndarray
    leg_lengths: np.ndarray
    leg_rates: np.ndarray
    reference_position: np.ndarray
    reference_rotation: np.ndarray
    reference_velocity: np.ndarray
    reference_angular_velocity: np.ndarray
    reference_acceleration: np.ndarray
    reference_angular_acceleration: np.ndarray


def read_platform_state(
    obs: np.ndarray,
    layout: dict[str, slice],
    model: StewartPlatformModel,
    memory: dict[str, Any],
) -> PlatformState:
    """Decode an observation of either mode.

    With ``observation="leg_lengths"`` the pose comes from forward kinematics of the measured leg
    lengths, warm-started from the previous solution kept in ``memory["pose"]``, and the twist
    from ``J⁻¹ l̇`` — the sensing chain of a platform without external pose sensors.
    """
    ref_p = obs[layout["reference_position"]]
    ref_r = rpy_to_matrix(*obs[layout["reference_rpy"]])
    lengths = obs[layout["leg_lengths"]]
    geometry = model.geometry
    if "position_error" in layout:
        position = ref_p + obs[layout["position_error"]]
        rotation = so3_exp(obs[layout["orientation_error"]]) @ ref_r
        velocity = obs[layout["velocity"]]
        angular_velocity = obs[layout["angular_velocity"]]
        rates = geometry.jacobian(position, rotation) @ np.concatenate((velocity, angular_velocity))
    else:
        guess = memory.get("pose", (ref_p, ref_r))
        position, rotation = geometry.forward_kinematics(lengths, guess[0], guess[1])
        memory["pose"] = (position, rotation)
        rates = obs[layout["leg_rates"]]
        twist = np.linalg.solve(geometry.jacobian(position, rotation), rates)
        velocity, angular_velocity = twist[:3], twist[3:]
    return PlatformState(
        position=position,
        rotation=rotation,
        velocity=velocity,
        angular_velocity=angular_velocity,
        leg_lengths=lengths,
        leg_rates=rates,
        reference_position=ref_p,
        reference_rotation=ref_r,
        reference_velocity=obs[layout["reference_velocity"]],
        reference_angular_velocity=obs[layout["reference_angular_velocity"]],
        reference_acceleration=obs[layout["reference_acceleration"]],
        reference_angular_acceleration=obs[layout["reference_angular_acceleration"]],
    )
