"""The joint-tracking task of the arm envs: follow a joint-space reference with the joints.

The task knows what is being asked of the arm, not how the mechanism does it: which references
an episode may follow (:mod:`stewart_gym.tasks.joint_references`) and where the arm starts for
each, the joint errors, the reward terms, the error and rate bounds past which an episode has
diverged, and the blocks of the observation (the measured joint state the env senses, the
reference and the errors, written through the env's observation layout,
:mod:`stewart_gym.tasks.joint_layouts`). Mechanism limits (joint stops, torque limits) stay with
the env. :class:`JointTrackingTask` is a :class:`~stewart_gym.tasks.task.Task` on the
:class:`JointState` of a step.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, ClassVar

import numpy as np

from stewart_gym.tasks.distributions import joint_options
from stewart_gym.tasks.joint_references import (
    JOINT_REFERENCE_NAMES,
    FloatArray,
    JointReference,
    SetPoint,
    make_joint_reference,
)
from stewart_gym.tasks.rewards import ALIVE_BONUS, two_kernel
from stewart_gym.tasks.task import Task
from stewart_gym.validation import ConfigurationError, finite_vector

#: The reset options of a joint-tracking env: the reference (a name or a ``JointReference``) and
#: the initial joint angles and rates.
JOINT_RESET_OPTIONS: tuple[str, ...] = ("reference", "initial_position", "initial_velocity")
#: The reward terms of a joint-tracking env, in the order they are summed.
JOINT_REWARD_TERMS: tuple[str, ...] = ("reward_alive", "reward_tracking", "reward_effort")
#: The ``info`` keys that :meth:`JointTrackingTask.info` writes (:mod:`stewart_gym.info_keys`).
JOINT_INFO_KEYS: tuple[str, ...] = (
    "joint_error",
    "measured_joint_positions",
    "reference_joint_positions",
    "reference_joint_velocities",
)

#: A reference sample: ``(q_d, qd_d, qdd_d)``, rad, rad/s, rad/s².
JointSample = tuple[FloatArray, FloatArray, FloatArray]


def check_reference(choice: object, names: tuple[str, ...] = JOINT_REFERENCE_NAMES) -> None:
    """:class:`ConfigurationError` unless ``choice`` is a ``JointReference`` or one of ``names``."""
    if not isinstance(choice, JointReference) and not (isinstance(choice, str) and choice in names):
        raise ConfigurationError(f"reference must be one of {', '.join(names)}; got {choice!r}")


def _vector_option(options: Mapping[str, Any], name: str, default: FloatArray) -> FloatArray:
    if name not in options:
        return np.array(default, dtype=float)
    return finite_vector(name, options[name], 6)


@dataclass(frozen=True)
class JointErrors:
    """The arm's joint error against the reference: ``error`` = q - q_d (rad) and its norm."""

    error: FloatArray
    norm: float


@dataclass(frozen=True)
class JointState:
    """The joint task's state of one step (:meth:`JointTrackingTask.state_at`).

    Attributes
    ----------
    reference
        The reference sample ``(q_d, qd_d, qdd_d)`` at this step's time.
    errors
        True joint error ``q - q_d`` and its norm.
    positions, velocities
        True joint angles q (rad) and rates q̇ (rad/s).
    sensors
        The measured blocks by layout name: ``positions`` (rad) and ``velocities`` (rad/s).
    """

    reference: JointSample
    errors: JointErrors
    positions: FloatArray
    velocities: FloatArray
    sensors: Mapping[str, FloatArray]


@dataclass
class JointTrackingTask(Task[JointState]):
    """Follow a joint reference with the arm (see the module docstring).

    Parameters
    ----------
    home
        Home joint angles, rad: where a set point starts and built-in references start from.
    joint_limits
        ``(6, 2)`` joint stops, rad; the random reference keeps inside them.
    max_joint_error
        Joint error (largest joint), rad, past which the episode has diverged.
    max_joint_velocity
        Joint rate (largest joint), rad/s, past which the episode has diverged.
    tracking_kernel
        Wide and narrow scales of the tracking reward kernel, rad.
    effort_weight
        ``c`` of ``reward_effort = -c mean(u²)`` on the normalised action.
    reference_names
        The reference names an episode may ask for.
    default_reference
        The reference of an episode whose reset options name none (a name or an object).

    After :meth:`begin_episode`, ``reference`` is the episode's reference.
    """

    reset_option_names: ClassVar[tuple[str, ...]] = JOINT_RESET_OPTIONS
    reward_names: ClassVar[tuple[str, ...]] = JOINT_REWARD_TERMS
    info_keys: ClassVar[tuple[str, ...]] = JOINT_INFO_KEYS

    home: FloatArray
    joint_limits: FloatArray
    max_joint_error: float
    max_joint_velocity: float
    tracking_kernel: tuple[float, float] = (0.5, 0.02)
    effort_weight: float = 0.05
    reference_names: tuple[str, ...] = JOINT_REFERENCE_NAMES
    default_reference: str | JointReference = "regulation"
    reference: JointReference | None = field(default=None, init=False)
    #: info key -> the error norm at which an episode terminates (failure-aware metrics)
    failure_bounds: dict[str, float] = field(init=False)

    def __post_init__(self) -> None:
        self.failure_bounds = {"joint_error": self.max_joint_error}

    def choose_reference(self, choice: str | JointReference, rng: np.random.Generator) -> JointReference:
        """``choice`` itself if it is a reference object, else the named one from
        :func:`~stewart_gym.tasks.joint_references.make_joint_reference` around ``home``, drawn
        from ``rng`` where it is random."""
        check_reference(choice, self.reference_names)
        if isinstance(choice, JointReference):
            return choice
        return make_joint_reference(choice, self.home, self.joint_limits, rng)

    def draw_options(self, rng: np.random.Generator, split: str) -> dict[str, Any]:
        """A random move or multi-joint sines about ``home``
        (:func:`~stewart_gym.tasks.distributions.joint_options`)."""
        return joint_options(self.home, self.joint_limits, rng, split)

    def begin_episode(self, options: Mapping[str, Any], rng: np.random.Generator) -> None:
        """The episode's ``reference``: the one the reset options name, else the default."""
        self.reference = self.choose_reference(options.get("reference", self.default_reference), rng)

    def initial_state(self, options: Mapping[str, Any]) -> tuple[FloatArray, FloatArray]:
        """Start ``(q, q̇)`` of the episode: the reset options ``initial_position`` and
        ``initial_velocity`` (6 finite values each, else ``ConfigurationError``) where given; by
        default at rest at home for a set point, else the reference's state at t = 0."""
        reference = self.reference
        assert reference is not None, "begin_episode() chooses the reference"
        if isinstance(reference, SetPoint):
            q, qd = self.home, np.zeros(6)
        else:
            q, qd, _ = reference.evaluate(0.0)
        return _vector_option(options, "initial_position", q), _vector_option(options, "initial_velocity", qd)

    @staticmethod
    def errors(q: FloatArray, q_d: FloatArray) -> JointErrors:
        """The joint error of true angles ``q`` against ``q_d``."""
        error = q - q_d
        return JointErrors(error, math.sqrt(float(error @ error)))

    def state_at(
        self, time: float, q: FloatArray, qd: FloatArray, q_measured: FloatArray, qd_measured: FloatArray
    ) -> JointState:
        """The state at ``time`` of an arm at true ``q``, ``qd`` measured as ``q_measured``,
        ``qd_measured``."""
        assert self.reference is not None, "begin_episode() chooses the reference"
        sample = self.reference.evaluate(time)
        sensors = {"positions": q_measured, "velocities": qd_measured}
        return JointState(sample, self.errors(q, sample[0]), q, qd, sensors)

    def write_observation(self, obs: np.ndarray, layout: Mapping[str, slice], state: JointState) -> None:
        """The measured blocks, the reference blocks and the error blocks (``q_d - q`` and, where
        the layout holds it, ``q̇_d - q̇``, of the measured state)."""
        q_d, qd_d, qdd_d = state.reference
        q_measured, qd_measured = state.sensors["positions"], state.sensors["velocities"]
        obs[layout["positions"]] = q_measured
        if "velocities" in layout:
            obs[layout["velocities"]] = qd_measured
        obs[layout["reference_positions"]] = q_d
        obs[layout["reference_velocities"]] = qd_d
        obs[layout["reference_accelerations"]] = qdd_d
        obs[layout["position_error"]] = q_d - q_measured
        velocity_error = layout.get("velocity_error")
        if velocity_error is not None:
            obs[velocity_error] = qd_d - qd_measured

    def failure(self, state: JointState, observation: np.ndarray) -> str | None:
        """``"divergence"`` when a value is non-finite, or a joint rate or joint error is past its
        bound; else None."""
        errors, qd = state.errors, state.velocities
        if not (
            math.isfinite(float(observation.sum()))
            and math.isfinite(errors.norm)
            and math.isfinite(float(qd.sum()))
        ):
            return "divergence"
        if (
            float(np.abs(qd).max()) > self.max_joint_velocity
            or float(np.abs(errors.error).max()) > self.max_joint_error
        ):
            return "divergence"
        return None

    def reward_terms(
        self, state: JointState, action: np.ndarray, termination: str | None
    ) -> dict[str, float]:
        """The reward terms of :data:`JOINT_REWARD_TERMS`: the alive bonus, the two-kernel score of
        the true joint error norm (rad) and the effort of the normalised ``action``."""
        return {
            "reward_alive": ALIVE_BONUS,
            "reward_tracking": two_kernel(state.errors.norm, *self.tracking_kernel),
            "reward_effort": -self.effort_weight * float(action @ action) / len(action),
        }

    def info(self, state: JointState) -> dict[str, Any]:
        """The :data:`JOINT_INFO_KEYS` entries of ``info``."""
        sample = state.reference
        return {
            "joint_error": state.errors.error,
            "measured_joint_positions": np.array(state.sensors["positions"], dtype=float),
            "reference_joint_positions": sample[0],
            "reference_joint_velocities": sample[1],
        }
