"""The vibration-isolation task: keep a payload still while the base under it shakes (seed 003).

The task knows what is asked of the isolator, not how the mechanism does it: which base
excitation an episode follows (:mod:`stewart_gym.tasks.excitation`) and how strong it is, the
sensor blocks of the observation (written through the env's observation layout), the reward terms
on the payload's accelerations and on the effort, how far the starting state may be from rest,
and the payload drift past which an episode has diverged. Mechanism limits (leg stroke, loop
closure) stay with the env. :class:`IsolationTask` is a :class:`~stewart_gym.tasks.task.Task` on
the :class:`IsolationState` of a step.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, ClassVar, Protocol

import numpy as np

from stewart_gym.layout import stacked_layout
from stewart_gym.models.rotations import FloatArray, tilted_rpy
from stewart_gym.tasks.distributions import isolation_options
from stewart_gym.tasks.excitation import AXIS_NAMES, EXCITATION_NAMES, BaseExcitation, make_excitation
from stewart_gym.tasks.rewards import ALIVE_BONUS, two_kernel
from stewart_gym.tasks.task import Task
from stewart_gym.validation import ConfigurationError, all_finite, one_of, positive

#: The reward terms of an isolation env, in the order they are summed.
ISOLATION_REWARD_TERMS: tuple[str, ...] = (
    "reward_alive",
    "reward_linear",
    "reward_angular",
    "reward_effort",
)
#: The largest start offset from rest of each initial-state reset option (m, rad, m/s, rad/s).
START_LIMITS: dict[str, float] = {
    "initial_position": 0.005,
    "initial_rpy": 0.05,
    "initial_velocity": 1.0,
    "initial_angular_velocity": 10.0,
}
#: The reset options of an isolation env: the excitation (a name or a ``BaseExcitation``), its
#: axis, and the initial state.
ISOLATION_RESET_OPTIONS: tuple[str, ...] = ("excitation", "axis", *START_LIMITS)
#: The ``info`` keys that :meth:`IsolationTask.info` writes (:mod:`stewart_gym.info_keys`).
ISOLATION_INFO_KEYS: tuple[str, ...] = (
    "leg_forces",
    "sensor_forces",
    "leg_deformations",
    "payload_acceleration",
    "base_acceleration",
    "isolation_accelerations",
    "payload_angular_velocity",
    "payload_offset",
    "payload_rpy",
    "loop_closure_gap",
)
#: info key -> the per-step value at which a failed episode's missing steps count (a payload
#: acceleration of norm 50 m/s², 100x the excitation)
ISOLATION_FAILURE_BOUNDS: dict[str, float] = {"isolation_accelerations": 50.0}

#: Sensor-block bounds: leg forces N, payload acceleration m/s², angular rate rad/s, deformation m.
SENSOR_BOUNDS: dict[str, float] = {
    "leg_forces": 5000.0,
    "payload_acceleration": 2000.0,
    "payload_angular_velocity": 100.0,
    "leg_deformations": 0.05,
}
_FORCES_SIZES = {"leg_forces": 6, "payload_acceleration": 3, "payload_angular_velocity": 3}
#: Observation layouts by ``observation`` keyword; each block is named after the sensor state
#: field it holds (:class:`~stewart_gym.sim.isolator_sim.IsolatorState`).
SENSOR_LAYOUTS: dict[str, dict[str, slice]] = {
    "forces": stacked_layout(_FORCES_SIZES),
    "forces_deformations": stacked_layout(_FORCES_SIZES, {"leg_deformations": 6}),
}


def sensor_layout(observation: str) -> dict[str, slice]:
    """A copy of the layout of the ``observation`` mode; ``ConfigurationError`` for an unknown one."""
    if observation not in SENSOR_LAYOUTS:
        raise ConfigurationError(
            f"observation must be one of {', '.join(SENSOR_LAYOUTS)}; got {observation!r}"
        )
    return dict(SENSOR_LAYOUTS[observation])


class SensorState(Protocol):
    """What the task reads of the simulator's state (``IsolatorState`` provides it; units there)."""

    @property
    def leg_forces(self) -> FloatArray: ...
    @property
    def leg_deformations(self) -> FloatArray: ...
    @property
    def payload_acceleration(self) -> FloatArray: ...
    @property
    def base_acceleration(self) -> FloatArray: ...
    @property
    def payload_angular_acceleration(self) -> FloatArray: ...
    @property
    def payload_angular_velocity(self) -> FloatArray: ...
    @property
    def payload_offset(self) -> FloatArray: ...
    @property
    def payload_rotation(self) -> FloatArray: ...
    @property
    def actuator_forces(self) -> FloatArray: ...


@dataclass(frozen=True)
class IsolationState:
    """The isolation task's state of one step.

    Attributes
    ----------
    sensors
        The simulator's state: each observation block is the field of its name.
    noise
        The sensor-noise draw of this step by block name (None: exact sensors).
    loop_closure_gap
        The largest gap of a payload joint, m.
    """

    sensors: SensorState
    noise: Mapping[str, FloatArray] | None
    loop_closure_gap: float


@dataclass
class IsolationTask(Task[IsolationState]):
    """Isolate the payload from the base excitation (see the module docstring).

    Parameters
    ----------
    excitation, axis
        The default excitation name (:data:`~stewart_gym.tasks.excitation.EXCITATION_NAMES`) and
        axis (x, y, z, xyz) of an episode; ``reset`` options may choose others.
    level
        ``random``: RMS base acceleration; ``sine``: its amplitude, m/s².
    sine_frequency
        Frequency of ``sine``, Hz.
    divergence_offset
        Payload distance from home past which the episode has diverged, m.
    linear_kernel, angular_kernel
        Wide and narrow scales of the acceleration reward kernels, m/s² (the angular one applies
        to the angular acceleration at ``angular_lever``).
    angular_lever
        Lever arm that turns the angular acceleration into a linear one, m.
    angular_weight
        Weight of ``reward_angular`` against ``reward_linear``.
    effort_weight
        ``reward_effort = -effort_weight mean(u²)`` on the normalised action.

    After :meth:`begin_episode`, ``episode_excitation`` is the episode's excitation.
    """

    reset_option_names: ClassVar[tuple[str, ...]] = ISOLATION_RESET_OPTIONS
    reward_names: ClassVar[tuple[str, ...]] = ISOLATION_REWARD_TERMS
    info_keys: ClassVar[tuple[str, ...]] = ISOLATION_INFO_KEYS

    excitation: str = "random"
    axis: str = "xyz"
    level: float = 0.5
    sine_frequency: float = 20.0
    divergence_offset: float = 0.05
    linear_kernel: tuple[float, float] = (1.0, 0.1)
    angular_kernel: tuple[float, float] = (1.0, 0.1)
    angular_lever: float = 0.1
    angular_weight: float = 0.5
    effort_weight: float = 0.01
    #: info key -> the per-step value at which a failed episode's missing steps are counted
    #: (failure-aware metrics): a payload acceleration of norm 50 m/s², 100x the excitation
    failure_bounds: Mapping[str, float] = field(default_factory=lambda: dict(ISOLATION_FAILURE_BOUNDS))
    episode_excitation: BaseExcitation | None = field(default=None, init=False)

    def __post_init__(self) -> None:
        one_of("excitation", self.excitation, EXCITATION_NAMES)
        one_of("axis", self.axis, AXIS_NAMES)
        positive("excitation_level", self.level)
        positive("sine_frequency", self.sine_frequency)

    def base_excitation(self, options: Mapping[str, Any], rng: np.random.Generator) -> BaseExcitation:
        """The episode's excitation from the reset ``options``: their ``excitation`` itself if it
        is an excitation object, else the named one (default: the task's) along their ``axis``
        (default: the task's), with random phases drawn from ``rng``."""
        choice = options.get("excitation", self.excitation)
        if isinstance(choice, BaseExcitation):
            return choice
        one_of("excitation", choice, EXCITATION_NAMES)
        axis = one_of("axis", options.get("axis", self.axis), AXIS_NAMES)
        params: dict[str, float] = {}
        if choice == "random":
            params = {"rms": self.level}
        elif choice == "sine":
            params = {"amplitude": self.level, "frequency": self.sine_frequency}
        return make_excitation(str(choice), str(axis), rng=rng, **params)

    def draw_options(self, rng: np.random.Generator, split: str) -> dict[str, Any]:
        """A base excitation about this task's level
        (:func:`~stewart_gym.tasks.distributions.isolation_options`)."""
        return isolation_options(self.level, rng, split)

    def begin_episode(self, options: Mapping[str, Any], rng: np.random.Generator) -> None:
        """The episode's ``episode_excitation`` (:meth:`base_excitation`)."""
        self.episode_excitation = self.base_excitation(options, rng)

    @staticmethod
    def check_start(start: Mapping[str, FloatArray | None], given: Mapping[str, Any]) -> None:
        """``ConfigurationError`` unless each initial-state offset from home or rest in ``start``
        (None: not given) is within its :data:`START_LIMITS`; ``given`` holds the options as passed."""
        for name, limit in START_LIMITS.items():
            value = start.get(name)
            if value is not None and np.abs(value).max() > limit:
                raise ConfigurationError(f"{name} must stay within {limit} of home/rest, got {given[name]!r}")

    def write_observation(self, obs: np.ndarray, layout: Mapping[str, slice], state: IsolationState) -> None:
        """The sensor blocks that ``layout`` holds, plus the noise draw of each block it names."""
        sensors, noise = state.sensors, state.noise
        for name, part in layout.items():
            value = getattr(sensors, name)
            if noise is not None and name in noise:
                np.add(value, noise[name], out=obs[part])
            else:
                obs[part] = value

    def failure(self, state: IsolationState, observation: np.ndarray) -> str | None:
        """``"divergence"`` when the observation or the loop-closure gap is non-finite or the payload
        is past ``divergence_offset`` from home; else None."""
        finite = all_finite(observation.tolist()) and math.isfinite(state.loop_closure_gap)
        offset = state.sensors.payload_offset
        if not finite or float(offset @ offset) > self.divergence_offset**2:
            return "divergence"
        return None

    def reward_terms(
        self, state: IsolationState, action: np.ndarray, termination: str | None
    ) -> dict[str, float]:
        """``reward_alive``, ``reward_linear`` and ``reward_angular`` of the payload's linear and
        angular accelerations (a non-finite norm counts as 1e6) and ``reward_effort`` of the
        normalised ``action``."""
        acceleration = state.sensors.payload_acceleration
        angular_acceleration = state.sensors.payload_angular_acceleration
        a_sq = float(acceleration @ acceleration)
        alpha_sq = float(angular_acceleration @ angular_acceleration)
        a_norm = math.sqrt(a_sq) if math.isfinite(a_sq) else 1e6
        alpha = math.sqrt(alpha_sq) if math.isfinite(alpha_sq) else 1e6
        angular = two_kernel(self.angular_lever * alpha, *self.angular_kernel)
        return {
            "reward_alive": ALIVE_BONUS,
            "reward_linear": two_kernel(a_norm, *self.linear_kernel),
            "reward_angular": self.angular_weight * angular,
            "reward_effort": -self.effort_weight * float(action @ action) / len(action),
        }

    def info(self, state: IsolationState) -> dict[str, Any]:
        """The actuator forces, the sensors, the payload's accelerations against the base's, its
        offset and tilt, and the loop-closure gap (:data:`ISOLATION_INFO_KEYS`)."""
        sensors = state.sensors
        acceleration, base_acceleration = sensors.payload_acceleration, sensors.base_acceleration
        return {
            "leg_forces": sensors.actuator_forces,
            "sensor_forces": sensors.leg_forces,
            "leg_deformations": sensors.leg_deformations,
            "payload_acceleration": acceleration,
            "base_acceleration": base_acceleration,
            "isolation_accelerations": np.concatenate((acceleration, base_acceleration)),
            "payload_angular_velocity": sensors.payload_angular_velocity,
            "payload_offset": sensors.payload_offset,
            "payload_rpy": tilted_rpy(sensors.payload_rotation),  # the payload tilts by milliradians
            "loop_closure_gap": state.loop_closure_gap,
        }
