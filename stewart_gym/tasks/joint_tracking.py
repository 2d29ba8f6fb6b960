"""The joint-tracking task of the arm envs: follow a joint-space reference with the joints.

The task knows what is being asked of the arm, not how the mechanism does it: which references
an episode may follow (:mod:`stewart_gym.tasks.joint_references`) and where the arm starts for
each, the joint errors, the reward terms, the error and rate bounds past which an episode has
diverged, and the reference and error blocks of the observation (written through the env's
observation layout, :mod:`stewart_gym.tasks.joint_layouts`). Mechanism limits (joint stops,
torque limits) stay with the env.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from stewart_gym.tasks.joint_references import (
    JOINT_REFERENCE_NAMES,
    FloatArray,
    JointReference,
    SetPoint,
    make_joint_reference,
)
from stewart_gym.tasks.rewards import ALIVE_BONUS, two_kernel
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
class JointTrackingTask:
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
    """

    home: FloatArray
    joint_limits: FloatArray
    max_joint_error: float
    max_joint_velocity: float
    tracking_kernel: tuple[float, float] = (0.5, 0.02)
    effort_weight: float = 0.05
    reference_names: tuple[str, ...] = JOINT_REFERENCE_NAMES

    @property
    def failure_bounds(self) -> dict[str, float]:
        """info key -> the error norm at which an episode terminates (failure-aware metrics)."""
        return {"joint_error": self.max_joint_error}

    def reference(self, choice: str | JointReference, rng: np.random.Generator) -> JointReference:
        """The episode's reference: ``choice`` itself if it is a reference object, else the named
        one from :func:`~stewart_gym.tasks.joint_references.make_joint_reference` around ``home``,
        drawn from ``rng`` where it is random."""
        check_reference(choice, self.reference_names)
        if isinstance(choice, JointReference):
            return choice
        return make_joint_reference(choice, self.home, self.joint_limits, rng)

    def initial_state(
        self, reference: JointReference, options: Mapping[str, Any]
    ) -> tuple[FloatArray, FloatArray]:
        """Start ``(q, q̇)``: the reset options ``initial_position`` and ``initial_velocity`` (6
        finite values each, else ``ConfigurationError``) where given; by default at rest at home
        for a set point, else the reference's state at t = 0."""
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

    def diverged(self, errors: JointErrors, qd: FloatArray, observation: np.ndarray) -> bool:
        """True when a value is non-finite, or a joint rate or joint error is past its bound."""
        if not (
            math.isfinite(float(observation.sum()))
            and math.isfinite(errors.norm)
            and math.isfinite(float(qd.sum()))
        ):
            return True
        return (
            float(np.abs(qd).max()) > self.max_joint_velocity
            or float(np.abs(errors.error).max()) > self.max_joint_error
        )

    def reward_terms(self, error_norm: float, u: np.ndarray) -> dict[str, float]:
        """The reward terms of :data:`JOINT_REWARD_TERMS` for the joint error norm (rad) and the
        normalised action ``u``."""
        return {
            "reward_alive": ALIVE_BONUS,
            "reward_tracking": two_kernel(error_norm, *self.tracking_kernel),
            "reward_effort": -self.effort_weight * float(u @ u) / len(u),
        }

    @staticmethod
    def info(errors: JointErrors, sample: JointSample, q_measured: FloatArray) -> dict[str, Any]:
        """The :data:`JOINT_INFO_KEYS` entries of ``info``."""
        return {
            "joint_error": errors.error,
            "measured_joint_positions": np.array(q_measured, dtype=float),
            "reference_joint_positions": sample[0],
            "reference_joint_velocities": sample[1],
        }

    @staticmethod
    def write_observation(
        obs: np.ndarray,
        layout: Mapping[str, slice],
        sample: JointSample,
        q_measured: FloatArray,
        qd_measured: FloatArray,
    ) -> None:
        """Write the reference blocks and the error blocks (``q_d - q`` and, where the layout holds
        it, ``q̇_d - q̇``, of the measured state) into ``obs``."""
        q_d, qd_d, qdd_d = sample
        obs[layout["reference_positions"]] = q_d
        obs[layout["reference_velocities"]] = qd_d
        obs[layout["reference_accelerations"]] = qdd_d
        obs[layout["position_error"]] = q_d - q_measured
        velocity_error = layout.get("velocity_error")
        if velocity_error is not None:
            obs[velocity_error] = qd_d - qd_measured
