"""What a learner sees of an env: the learning declaration each env gives per observation mode.

An env's raw observation is in SI units (a servo platform's position moves by 0.0015 m, the
isolator's force sensors carry a 34 N preload), so a learned policy reads it through features of
order one. An env declares them here, beside its observation layout, and the one learning
interface (:class:`agents.interface.Interface`) reads the declaration for any env and any
observation mode: a new env, or a new mode, is learnable without code in ``agents/``.

A :class:`LearningDeclaration` lists

- **errors**: the features the learner's memory integrates (leaky integrals);
- **states**: the memoryless features;
- each as a :class:`LearnedFeature`, ``(value - offset) / scale``, whose value is an observation
  block or a :class:`Derivation` of several (the rotation-vector error of two quaternions, a
  high-pass that removes a sensor's preload, a finite-difference rate where a mode has no
  velocity sensor);
- **hold**: the normalised holding action of an observation (a pure agent's prior);
- **task_space**: the platform wrench an action may be given as, where the platform has one.

An actuator's published state blocks (:class:`~stewart_gym.actuators.blocks.StateBlock`) become
states with :func:`state_block_features`.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from stewart_gym.models.rotations import quaternion_to_matrix, rpy_to_matrix, so3_log

#: reads one observation block by name, as float64
BlockReader = Callable[[str], np.ndarray]
#: a derivation's value function for one episode (it may keep memory between calls)
DerivedValue = Callable[[BlockReader], np.ndarray]


class Derivation:
    """A feature computed from observation blocks. :meth:`start` returns a fresh value function
    for one episode (a derivation with memory keeps it in that function); ``blocks`` names the
    observation blocks it reads, which the layout must hold."""

    blocks: tuple[str, ...] = ()

    def start(self, dt: float) -> DerivedValue:
        raise NotImplementedError


@dataclass(frozen=True)
class Difference(Derivation):
    """``minuend - subtrahend``, two blocks of one size (a position error from the measured and
    the reference position)."""

    minuend: str
    subtrahend: str

    @property
    def blocks(self) -> tuple[str, ...]:  # type: ignore[override]
        return (self.minuend, self.subtrahend)

    def start(self, dt: float) -> DerivedValue:
        return lambda read: read(self.minuend) - read(self.subtrahend)


def unit_quaternion(q: np.ndarray) -> np.ndarray:
    """``q`` normalised; a (near) zero quaternion reads as the identity."""
    norm = float(np.linalg.norm(q))
    return q / norm if norm > 1e-9 else np.array([1.0, 0.0, 0.0, 0.0])


@dataclass(frozen=True)
class QuaternionError(Derivation):
    """The rotation vector of ``R Rᵣᵀ`` (rad) from a measured and a reference quaternion block
    (w, x, y, z; each normalised first, a zero quaternion read as identity)."""

    quaternion: str
    reference: str

    @property
    def blocks(self) -> tuple[str, ...]:  # type: ignore[override]
        return (self.quaternion, self.reference)

    def start(self, dt: float) -> DerivedValue:
        def value(read: BlockReader) -> np.ndarray:
            rotation = quaternion_to_matrix(unit_quaternion(read(self.quaternion)))
            reference = quaternion_to_matrix(unit_quaternion(read(self.reference)))
            return so3_log(rotation @ reference.T)

        return value


@dataclass(frozen=True)
class HighPass(Derivation):
    """A block high-passed by a first-order filter of corner ``corner_hz``, started at the
    episode's first reading (so a constant preload reads zero from the start)."""

    block: str
    corner_hz: float

    @property
    def blocks(self) -> tuple[str, ...]:  # type: ignore[override]
        return (self.block,)

    def start(self, dt: float) -> DerivedValue:
        alpha = 1.0 - math.exp(-2.0 * math.pi * self.corner_hz * dt)
        low: list[np.ndarray] = []

        def value(read: BlockReader) -> np.ndarray:
            reading = read(self.block)
            if not low:
                low.append(reading.copy())
            else:
                low[0] = low[0] + alpha * (reading - low[0])
            return reading - low[0]

        return value


@dataclass(frozen=True)
class FiniteDifference(Derivation):
    """The rate of a block from two frames, ``(x_k - x_{k-1}) / dt`` (zero at the episode's
    first reading): the frame history a sensor-only mode gives a memoryless learner in place of
    a velocity sensor. ``minus``, when given, is a reference rate block subtracted from it
    (``minus - rate``: a rate error)."""

    block: str
    minus: str | None = None

    @property
    def blocks(self) -> tuple[str, ...]:  # type: ignore[override]
        return (self.block,) if self.minus is None else (self.block, self.minus)

    def start(self, dt: float) -> DerivedValue:
        previous: list[np.ndarray] = []

        def value(read: BlockReader) -> np.ndarray:
            reading = read(self.block)
            rate = np.zeros_like(reading) if not previous else (reading - previous[0]) / dt
            previous[:] = [reading]
            return rate if self.minus is None else read(self.minus) - rate

        return value


@dataclass(frozen=True)
class ReferenceLegError(Derivation):
    """Leg-length error ``l - l(p_r, R_r)`` (m) of a U-P-S platform from its leg-length block and
    the reference pose's blocks (``reference_position``, ``reference_rpy``), through the
    geometry's inverse kinematics; with ``rates=True`` the leg-rate error ``l̇ - J(p_r, R_r)
    [v_r; ω_r]`` (m/s) instead. What a learner that has only leg sensors tracks."""

    geometry: object
    rates: bool = False

    @property
    def blocks(self) -> tuple[str, ...]:  # type: ignore[override]
        twist = ("reference_velocity", "reference_angular_velocity") if self.rates else ()
        return ("leg_rates" if self.rates else "leg_lengths", "reference_position", "reference_rpy", *twist)

    def start(self, dt: float) -> DerivedValue:
        geometry = self.geometry

        def value(read: BlockReader) -> np.ndarray:
            position, rotation = read("reference_position"), rpy_to_matrix(*read("reference_rpy"))
            if not self.rates:
                return read("leg_lengths") - geometry.leg_lengths(position, rotation)  # type: ignore[attr-defined]
            twist = np.concatenate((read("reference_velocity"), read("reference_angular_velocity")))
            return read("leg_rates") - geometry.jacobian(position, rotation) @ twist  # type: ignore[attr-defined]

        return value


@dataclass(frozen=True)
class ReferenceServoError(Derivation):
    """Servo-angle error ``θ - θ(p_r, R_r)`` (rad) of a rotary-servo platform from its
    ``servo_angles`` block and the reference pose (``reference_position``,
    ``reference_quaternion``), through the closed-form inverse kinematics (an unreachable
    reference reads zero error)."""

    geometry: object

    @property
    def blocks(self) -> tuple[str, ...]:  # type: ignore[override]
        return ("servo_angles", "reference_position", "reference_quaternion")

    def start(self, dt: float) -> DerivedValue:
        geometry = self.geometry

        def value(read: BlockReader) -> np.ndarray:
            angles = read("servo_angles")
            rotation = quaternion_to_matrix(unit_quaternion(read("reference_quaternion")))
            try:
                reference = geometry.servo_angles(read("reference_position"), rotation)  # type: ignore[attr-defined]
            except ValueError:
                return np.zeros_like(angles)
            return (angles - reference + math.pi) % (2.0 * math.pi) - math.pi

        return value


@dataclass(frozen=True)
class LearnedFeature:
    """One feature block: ``(value - offset) / scale``, where the value is the observation block
    ``name`` or, with ``derive``, the derivation's (``name`` then names the feature)."""

    name: str
    scale: float
    offset: float | np.ndarray = 0.0
    derive: Derivation | None = None

    @property
    def reads(self) -> tuple[str, ...]:
        """The observation blocks this feature reads."""
        return (self.name,) if self.derive is None else tuple(self.derive.blocks)


@dataclass(frozen=True)
class TaskSpaceAction:
    """A platform's wrench as an action: a unit correction is ``force`` N and ``torque`` N m;
    ``to_action(obs, wrench)`` is the normalised action that applies ``wrench`` (world, about
    the platform reference point) at the measured pose."""

    force: float
    torque: float
    to_action: Callable[[np.ndarray, np.ndarray], np.ndarray]


@dataclass(frozen=True)
class PoseStartSpread:
    """Training starts of a pose-tracking platform: half the episodes on the env's default
    reference, half on ``random``, each started up to ``reach`` (m, per axis) and ``tilt`` (rad,
    per angle) off the reference's pose at t = 0, so that a learner meets the large initial
    errors of evaluation."""

    reach: float
    tilt: float


@dataclass(frozen=True)
class TaskOptionMix:
    """Training starts drawn from a list of reset options: each episode one of ``choices`` (a
    reset ``option`` value, e.g. a maneuver's name), uniformly, so that a learner meets every
    evaluated task and the seeded random ones."""

    option: str
    choices: tuple[str, ...]


@dataclass(frozen=True)
class JointSetPointSpread:
    """Training starts of a joint-tracking arm: half the episodes on the env's own task, half a
    set point drawn within ``spread`` (rad, per joint) of home, started up to ``start`` (rad)
    from home."""

    spread: tuple[float, ...]
    start: float


@dataclass(frozen=True)
class LearningDeclaration:
    """What a learner sees of one env in one observation mode (the module docstring)."""

    errors: tuple[LearnedFeature, ...]
    states: tuple[LearnedFeature, ...]
    #: the normalised holding action of a raw observation; None: zero
    hold: Callable[[np.ndarray], np.ndarray] | None = None
    #: the integral features are the leaky integrals divided by this time, s (None: the leak
    #: time, which makes them the errors' recent mean)
    integral_time: float | None = None
    task_space: TaskSpaceAction | None = None
    #: how the learner gets the rates a memoryless policy needs, for the docs and errors
    velocities: str = "measured"
    #: the training tasks that cover the evaluated ones (None: the env's own draws)
    training_starts: PoseStartSpread | JointSetPointSpread | TaskOptionMix | None = None

    def check(self, layout: Mapping[str, slice], owner: str) -> None:
        """``ValueError`` naming ``owner`` if a feature reads a block the layout lacks."""
        for feature in (*self.errors, *self.states):
            missing = [name for name in feature.reads if name not in layout]
            if missing:
                raise ValueError(
                    f"{owner}: learned feature {feature.name!r} reads missing block(s) {missing}"
                )


def state_block_features(blocks: Sequence[object]) -> tuple[LearnedFeature, ...]:
    """The learned features of an actuator's published state blocks (their own scale and
    offset)."""
    return tuple(
        LearnedFeature(block.name, block.scale, block.offset)  # type: ignore[attr-defined]
        for block in blocks
    )


def features(*specs: tuple[str, float] | tuple[str, float, float | np.ndarray]) -> tuple[LearnedFeature, ...]:
    """Plain block features from ``(name, scale[, offset])`` tuples."""
    return tuple(LearnedFeature(*spec) for spec in specs)
