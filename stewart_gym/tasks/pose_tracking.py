"""The pose-tracking task shared by every Stewart-platform env that follows a pose reference.

The task knows what is being asked of the platform, not how the mechanism does it: which
references an episode may follow and how large they are for this workspace, the pose errors, the
tracking reward terms, the error bounds past which an episode has diverged, and the reference
block of the observation (written through the env's observation layout). Mechanism limits (leg
stroke, servo range, loop closure) stay with the env.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from stewart_gym.models.rotations import FloatArray, matrix_to_quaternion, rpy_to_matrix, so3_exp, so3_log
from stewart_gym.tasks.references import PoseReference, PoseSample, StepReference, make_reference
from stewart_gym.tasks.rewards import two_kernel
from stewart_gym.validation import one_of

#: Name of the reference that holds the home pose (a step of zero size).
REGULATION = "regulation"
#: The reset options of a pose-tracking env: the reference (a name or a ``PoseReference``) and the
#: initial pose and twist.
POSE_RESET_OPTIONS: tuple[str, ...] = (
    "reference",
    "initial_position",
    "initial_rpy",
    "initial_velocity",
    "initial_angular_velocity",
)
#: The reward terms of a pose-tracking env, in the order they are summed.
POSE_REWARD_TERMS: tuple[str, ...] = (
    "reward_alive",
    "reward_position",
    "reward_orientation",
    "reward_effort",
)

#: Reference-block names an observation layout may hold, and what each one writes.
_REFERENCE_BLOCKS = {
    "reference_position": lambda ref: ref.position,
    "reference_rpy": lambda ref: ref.rpy,
    "reference_quaternion": lambda ref: matrix_to_quaternion(ref.rotation),
    "reference_velocity": lambda ref: ref.velocity,
    "reference_angular_velocity": lambda ref: ref.angular_velocity,
    "reference_acceleration": lambda ref: ref.acceleration,
    "reference_angular_acceleration": lambda ref: ref.angular_acceleration,
}


@dataclass(frozen=True)
class PoseErrors:
    """The platform's pose errors against the reference: ``position`` = p - p_ref (m),
    ``orientation`` = rotation vector of R R_refᵀ (rad), and their norms."""

    position: FloatArray
    orientation: FloatArray
    position_norm: float
    orientation_norm: float


@dataclass(frozen=True)
class PoseTrackingTask:
    """Follow a pose reference with the platform (see the module docstring).

    Parameters
    ----------
    home
        Home position of the platform's centre of mass, m; built-in references start there.
    reference_names
        The reference names an episode may ask for (``"regulation"`` holds home).
    reference_sizes
        Keywords of :func:`~stewart_gym.tasks.references.make_reference` per name, sized for the
        workspace (a name without an entry gets the library defaults).
    position_kernel, orientation_kernel
        Wide and narrow scales of the tracking reward kernels, m and rad.
    failure_bounds
        ``{"position_error": m, "orientation_error": rad}``: the error norms past which the
        episode has diverged.
    """

    home: FloatArray
    reference_names: tuple[str, ...]
    position_kernel: tuple[float, float]
    orientation_kernel: tuple[float, float]
    failure_bounds: Mapping[str, float]
    reference_sizes: Mapping[str, Mapping[str, Any]] = field(default_factory=dict)

    def reference(self, choice: str | PoseReference, rng: np.random.Generator) -> PoseReference:
        """The episode's reference: ``choice`` itself if it is a reference object, else the named
        one sized for the workspace, drawn from ``rng`` where it is random."""
        if isinstance(choice, PoseReference):
            return choice
        one_of("reference", choice, self.reference_names)
        if choice == REGULATION:
            return StepReference(self.home)
        return make_reference(choice, self.home, rng=rng, **self.reference_sizes.get(choice, {}))

    @staticmethod
    def errors(position: FloatArray, rotation: FloatArray, ref: PoseSample) -> PoseErrors:
        """Pose errors of a platform at ``position``, ``rotation`` against the sample ``ref``."""
        position_error = position - ref.position
        orientation_error = so3_log(rotation @ ref.rotation.T)
        return PoseErrors(
            position_error,
            orientation_error,
            math.sqrt(float(position_error @ position_error)),
            math.sqrt(float(orientation_error @ orientation_error)),
        )

    def diverged(self, position_norm: float, orientation_norm: float) -> bool:
        """True when an error norm is past its failure bound."""
        bounds = self.failure_bounds
        return position_norm > bounds["position_error"] or orientation_norm > bounds["orientation_error"]

    def reward_terms(self, position_norm: float, orientation_norm: float) -> dict[str, float]:
        """``reward_position`` and ``reward_orientation``: the two-kernel scores of the norms."""
        return {
            "reward_position": two_kernel(position_norm, *self.position_kernel),
            "reward_orientation": two_kernel(orientation_norm, *self.orientation_kernel),
        }

    @staticmethod
    def write_reference(obs: np.ndarray, layout: Mapping[str, slice], ref: PoseSample) -> None:
        """Write the reference blocks that ``layout`` holds into ``obs``."""
        for name, value in _REFERENCE_BLOCKS.items():
            part = layout.get(name)
            if part is not None:
                obs[part] = value(ref)


def pose_from_observation(obs: np.ndarray, layout: Mapping[str, slice]) -> tuple[np.ndarray, np.ndarray]:
    """Measured platform position and rotation recovered from an observation with error and
    reference blocks (``StewartPosture-v0``'s ``pose``)."""
    ref_p = obs[layout["reference_position"]].astype(float)
    ref_r = rpy_to_matrix(*obs[layout["reference_rpy"]].astype(float))
    position = ref_p + obs[layout["position_error"]]
    rotation = so3_exp(obs[layout["orientation_error"]].astype(float)) @ ref_r
    return position, rotation
