"""The pose-tracking task shared by every Stewart-platform env that follows a pose reference.

The task knows what is being asked of the platform, not how the mechanism does it: which
references an episode may follow and how large they are for this workspace, the pose errors, the
tracking and effort reward terms, the error bounds past which an episode has diverged, and the
blocks of the observation (the sensed errors, the env's sensor blocks and the reference, written
through the env's observation layout). Mechanism limits (leg stroke, servo range, loop closure)
stay with the env. :class:`PoseTrackingTask` is a :class:`~stewart_gym.tasks.task.Task` on the
:class:`PoseState` of a step.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, ClassVar

import numpy as np

from stewart_gym.models.rotations import (
    FloatArray,
    matrix_to_quaternion,
    rpy_to_matrix,
    so3_exp,
    so3_log,
    tilted_rpy,
)
from stewart_gym.tasks.distributions import pose_options
from stewart_gym.tasks.references import PoseReference, PoseSample, StepReference, make_reference
from stewart_gym.tasks.rewards import ACTION_EFFORT, ALIVE_BONUS, EffortTerm, two_kernel
from stewart_gym.tasks.task import Task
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
#: The ``info`` keys that :meth:`PoseTrackingTask.info` writes (:mod:`stewart_gym.info_keys`).
POSE_TASK_INFO_KEYS: tuple[str, ...] = (
    "position_error",
    "orientation_error",
    "reference_position",
    "reference_rpy",
    "position",
    "rpy",
    "loop_closure_gap",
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
class PoseState:
    """The pose task's state of one step (:meth:`PoseTrackingTask.state_at`).

    Attributes
    ----------
    reference
        The reference at this step's time.
    position, rotation
        True platform position (m) and rotation matrix.
    errors
        True pose errors against ``reference`` (rewards, termination, ``info``).
    measured
        Errors of the sensed pose (the observation's error blocks); ``errors`` itself where the
        pose is read exactly.
    sensors
        The env's measured observation blocks by layout name (velocities, leg lengths, actuator
        state, noise included).
    efforts
        What the actuators delivered during the last step (leg forces N, servo torques N m).
    loop_closure_gap
        The largest loop-closure gap, m.
    """

    reference: PoseSample
    position: FloatArray
    rotation: FloatArray
    errors: PoseErrors
    measured: PoseErrors
    sensors: Mapping[str, FloatArray]
    efforts: FloatArray
    loop_closure_gap: float


@dataclass
class PoseTrackingTask(Task[PoseState]):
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
    default_reference
        The reference of an episode whose reset options name none (a name or an object).
    effort
        ``reward_effort`` of a step (default ``-0.05 mean(u²)`` on the normalised action).

    After :meth:`begin_episode`, ``reference`` is the episode's reference.
    """

    reset_option_names: ClassVar[tuple[str, ...]] = POSE_RESET_OPTIONS
    reward_names: ClassVar[tuple[str, ...]] = POSE_REWARD_TERMS
    info_keys: ClassVar[tuple[str, ...]] = POSE_TASK_INFO_KEYS

    home: FloatArray
    reference_names: tuple[str, ...]
    position_kernel: tuple[float, float]
    orientation_kernel: tuple[float, float]
    failure_bounds: Mapping[str, float]
    reference_sizes: Mapping[str, Mapping[str, Any]] = field(default_factory=dict)
    default_reference: str | PoseReference = REGULATION
    effort: EffortTerm = ACTION_EFFORT
    reference: PoseReference | None = field(default=None, init=False)

    def choose_reference(self, choice: str | PoseReference, rng: np.random.Generator) -> PoseReference:
        """``choice`` itself if it is a reference object, else the named reference sized for the
        workspace, drawn from ``rng`` where it is random."""
        if isinstance(choice, PoseReference):
            return choice
        one_of("reference", choice, self.reference_names)
        if choice == REGULATION:
            return StepReference(self.home)
        return make_reference(choice, self.home, rng=rng, **self.reference_sizes.get(choice, {}))

    def draw_options(self, rng: np.random.Generator, split: str) -> dict[str, Any]:
        """A reference of the benchmark's pose families sized about this task's
        (:func:`~stewart_gym.tasks.distributions.pose_options`)."""
        return pose_options(self.home, self.reference_sizes, self.reference_names, rng, split)

    def begin_episode(self, options: Mapping[str, Any], rng: np.random.Generator) -> None:
        """The episode's ``reference``: the one the reset options name, else the default."""
        self.reference = self.choose_reference(options.get("reference", self.default_reference), rng)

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

    def state_at(
        self,
        time: float,
        position: FloatArray,
        rotation: FloatArray,
        sensors: Mapping[str, FloatArray],
        efforts: FloatArray,
        loop_closure_gap: float,
        measured_pose: tuple[FloatArray, FloatArray] | None = None,
    ) -> PoseState:
        """The state at ``time`` of a platform at the true ``position`` and ``rotation``, sensed as
        ``measured_pose`` (position, rotation; None: exactly) and ``sensors``."""
        assert self.reference is not None, "begin_episode() chooses the reference"
        ref = self.reference.evaluate(time)
        errors = self.errors(position, rotation, ref)
        measured = errors if measured_pose is None else self.errors(*measured_pose, ref)
        return PoseState(ref, position, rotation, errors, measured, sensors, efforts, loop_closure_gap)

    def write_observation(self, obs: np.ndarray, layout: Mapping[str, slice], state: PoseState) -> None:
        """The sensed error blocks (``position_error``, ``orientation_error``), the env's sensor
        blocks and the reference blocks that ``layout`` holds."""
        sensors, measured = state.sensors, state.measured
        for name, part in layout.items():
            if name in sensors:
                obs[part] = sensors[name]
            elif name == "position_error":
                obs[part] = measured.position
            elif name == "orientation_error":
                obs[part] = measured.orientation
        self.write_reference(obs, layout, state.reference)

    @staticmethod
    def write_reference(obs: np.ndarray, layout: Mapping[str, slice], ref: PoseSample) -> None:
        """Write the reference blocks that ``layout`` holds into ``obs``."""
        for name, value in _REFERENCE_BLOCKS.items():
            part = layout.get(name)
            if part is not None:
                obs[part] = value(ref)

    def diverged(self, position_norm: float, orientation_norm: float) -> bool:
        """True when an error norm is past its failure bound."""
        bounds = self.failure_bounds
        return position_norm > bounds["position_error"] or orientation_norm > bounds["orientation_error"]

    def failure(self, state: PoseState, observation: np.ndarray) -> str | None:
        """``"divergence"`` for a non-finite observation or loop-closure gap, or a true pose error
        past :attr:`failure_bounds`; else None."""
        if not (math.isfinite(float(observation.sum())) and math.isfinite(state.loop_closure_gap)):
            return "divergence"
        if self.diverged(state.errors.position_norm, state.errors.orientation_norm):
            return "divergence"
        return None

    def reward_terms(self, state: PoseState, action: np.ndarray, termination: str | None) -> dict[str, float]:
        """``reward_alive``, the two-kernel scores of the true error norms (a diverged step's
        non-finite norm scores as a unit error) and ``reward_effort``."""
        position_norm, orientation_norm = state.errors.position_norm, state.errors.orientation_norm
        if termination == "divergence":
            position_norm = position_norm if math.isfinite(position_norm) else 1.0
            orientation_norm = orientation_norm if math.isfinite(orientation_norm) else 1.0
        return {
            "reward_alive": ALIVE_BONUS,
            "reward_position": two_kernel(position_norm, *self.position_kernel),
            "reward_orientation": two_kernel(orientation_norm, *self.orientation_kernel),
            "reward_effort": self.effort(action, state.efforts),
        }

    def info(self, state: PoseState) -> dict[str, Any]:
        """True pose errors, reference and pose, and the loop-closure gap (:attr:`info_keys`)."""
        ref, errors = state.reference, state.errors
        return {
            "position_error": errors.position,
            "orientation_error": errors.orientation,
            "reference_position": ref.position,
            "reference_rpy": ref.rpy,
            "position": state.position.copy(),
            "rpy": tilted_rpy(state.rotation),
            "loop_closure_gap": state.loop_closure_gap,
        }


def pose_from_observation(obs: np.ndarray, layout: Mapping[str, slice]) -> tuple[np.ndarray, np.ndarray]:
    """Measured platform position and rotation recovered from an observation with error and
    reference blocks (``StewartPosture-v0``'s ``pose``)."""
    ref_p = obs[layout["reference_position"]].astype(float)
    ref_r = rpy_to_matrix(*obs[layout["reference_rpy"]].astype(float))
    position = ref_p + obs[layout["position_error"]]
    rotation = so3_exp(obs[layout["orientation_error"]].astype(float)) @ ref_r
    return position, rotation
