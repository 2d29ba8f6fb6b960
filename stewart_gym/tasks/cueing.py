"""The motion-cueing task: make the occupant of a motion platform feel a vehicle's motion.

Each episode drives one vehicle maneuver (:mod:`stewart_gym.tasks.maneuvers`). The vehicle's
specific force and angular velocity at the driver's head, and the simulator's at the occupant's
head (from the simulated platform motion, supplied by the env), both pass through the same
vestibular model (:class:`~stewart_gym.models.vestibular.VestibularFilterBank`); the task scores
the difference of the two *perceived* signals, the sensation error, per channel. Specific forces
enter the vestibular filters relative to rest (``f - (0, 0, g₀)``): the filters are linear, so the
sensation error is the same, and the heave channel starts at its steady state.

:class:`MotionCueingTask` is a :class:`~stewart_gym.tasks.task.Task` on the :class:`CueingState`
of a step; it never reads the simulator.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np

from stewart_gym.models.rotations import FloatArray
from stewart_gym.models.vestibular import VestibularFilterBank, thresholds
from stewart_gym.records import frozen_record
from stewart_gym.tasks.cueing_frames import REST_SPECIFIC_FORCE, WORKSPACE_POSITION, WORKSPACE_RPY
from stewart_gym.tasks.distributions import cueing_options
from stewart_gym.tasks.maneuvers import MANEUVERS, Maneuver
from stewart_gym.tasks.rewards import ALIVE_BONUS, two_kernel
from stewart_gym.tasks.task import Task
from stewart_gym.validation import ConfigurationError, all_finite, one_of

#: the reward terms, in the order they are summed
CUEING_REWARD_TERMS: tuple[str, ...] = (
    "reward_alive",
    "reward_specific_force",
    "reward_angular_velocity",
    "reward_workspace",
    "reward_command_rate",
)
#: the ``info`` keys the task writes (:mod:`stewart_gym.info_keys`)
CUEING_INFO_KEYS: tuple[str, ...] = (
    "vehicle_specific_force",
    "vehicle_angular_velocity",
    "simulator_specific_force",
    "simulator_angular_velocity",
    "sensation_error",
    "cueing_signals",
    "platform_offset",
    "platform_rpy",
    "stroke_use",
)
#: specific-force (m/s²) and angular-velocity (rad/s) kernels, wide and narrow: the narrow ones
#: are the otolith's surge threshold and about the canals' (Table 2.1, 0.17 m/s², 3 °/s)
SPECIFIC_FORCE_KERNEL = (1.0, 0.17)
ANGULAR_VELOCITY_KERNEL = (0.2, math.radians(3.0))
#: the perception thresholds of the perceived vector (vehicle force, rate, simulator force, rate)
_PERCEIVED_THRESHOLDS: list[float] = np.concatenate(2 * thresholds()).tolist()
_WORKSPACE_FLOATS = np.concatenate((WORKSPACE_POSITION, WORKSPACE_RPY)).tolist()
#: the vestibular filters' inputs at rest, a row per signal (specific force then angular velocity)
_REST_INPUTS = np.tile(np.concatenate((REST_SPECIFIC_FORCE, np.zeros(3))), (2, 1))
#: the preview of a task without one
_NO_PREVIEW = np.zeros((0, 6))
_NO_PREVIEW.flags.writeable = False
#: control steps of the vehicle's signals evaluated at once
VEHICLE_BLOCK = 256


def _sum_of_squares(values: list[float]) -> float:
    """``np.add.reduce(values**2)`` of a few floats, in numpy's order (sequential; not ``sum``,
    which Python 3.12 compensates)."""
    total = 0.0
    for value in values:
        total += value * value
    return total


@dataclass(frozen=True)
class CueingState:
    """The cueing task's state of one step (:meth:`MotionCueingTask.state_at`).

    Attributes
    ----------
    time
        Time since the episode began, s.
    vehicle_force, vehicle_rate
        The vehicle's specific force (m/s², gravity included) and angular velocity (rad/s),
        vehicle axes.
    simulator_force, simulator_rate
        The same at the occupant's head on the platform, head axes.
    perceived
        ``[f̂_vehicle, ω̂_vehicle, f̂_simulator, ω̂_simulator]`` (12,), the vestibular outputs.
    preview
        The vehicle's specific force and angular velocity at the preview times (k, 6).
    offset, rpy, velocity, angular_velocity
        The platform's displacement from neutral (m), roll-pitch-yaw (rad) and twist.
    stroke_use
        Each leg's distance from its mid-stroke over its half stroke, in [0, 1] inside the stroke.
    command
        The normalised command applied this step (6,).
    previous_command
        The one before it.
    """

    time: float
    vehicle_force: FloatArray
    vehicle_rate: FloatArray
    simulator_force: FloatArray
    simulator_rate: FloatArray
    perceived: FloatArray
    preview: FloatArray
    offset: FloatArray
    rpy: FloatArray
    velocity: FloatArray
    angular_velocity: FloatArray
    stroke_use: FloatArray
    command: FloatArray
    previous_command: FloatArray
    command_rates: FloatArray | None = None

    @property
    def noticed_error(self) -> list[float]:
        """The sensation error of what the occupant notices, specific force (3) then angular
        velocity (3): each perceived signal through the perception thresholds
        (:func:`~stewart_gym.models.vestibular.dead_zone`, ``sign(y) max(|y| - th, 0)``) before
        the difference, so that a tilt whose perceived rotation stays below the canal threshold
        costs nothing, as tilt coordination intends. On Python floats: the reward asks at every
        control step."""
        noticed = [
            math.copysign(max(abs(y) - threshold, 0.0), y)
            for y, threshold in zip(self.perceived.tolist(), _PERCEIVED_THRESHOLDS, strict=True)
        ]
        return [v - s for v, s in zip(noticed[:6], noticed[6:], strict=True)]

    @property
    def sensation_error(self) -> FloatArray:
        """Perceived vehicle minus perceived simulator: specific force (3, m/s²) then angular
        velocity (3, rad/s)."""
        return self.perceived[:6] - self.perceived[6:]


class MotionCueingTask(Task[CueingState]):
    """Motion cueing of one maneuver per episode (see the module docstring).

    Parameters
    ----------
    dt
        Control step, s (the vestibular filters' step).
    default_maneuver
        The maneuver of an episode whose reset names none.
    maneuver_kwargs
        Keywords of the named default maneuver.
    preview_steps, preview_dt
        Preview window: the vehicle signals at ``preview_dt, 2 preview_dt, ...`` ahead.
    failure_bounds
        The env's bounds (none of the task's own but non-finite values).
    """

    reset_option_names: ClassVar[tuple[str, ...]] = ("maneuver",)
    reward_names = CUEING_REWARD_TERMS
    info_keys = CUEING_INFO_KEYS

    def __init__(
        self,
        dt: float,
        default_maneuver: str | Maneuver,
        maneuver_kwargs: Mapping[str, Any] | None = None,
        preview_steps: int = 0,
        preview_dt: float = 0.1,
        failure_bounds: Mapping[str, float] | None = None,
    ) -> None:
        self.dt = float(dt)
        self.failure_bounds = dict(failure_bounds or {})
        self.default_maneuver = default_maneuver
        self.maneuver_kwargs = dict(maneuver_kwargs or {})
        self.preview_steps, self.preview_dt = int(preview_steps), float(preview_dt)
        #: the vestibular model both signals pass through, and its states: the vehicle's in the
        #: first column, the simulator's in the second (at rest: the filters take specific force
        #: relative to rest, the module docstring)
        self.vestibular = VestibularFilterBank(dt=self.dt)
        self._filter_states = np.zeros((self.vestibular.n_states, 2))
        self.maneuver: Maneuver = self._make(default_maneuver, self.maneuver_kwargs, np.random.default_rng(0))
        #: the maneuver's signals at the control steps, by block (:meth:`vehicle_at`)
        self._vehicle_blocks: dict[int, FloatArray] = {}
        self._perceived = np.zeros(12)

    @staticmethod
    def _make(choice: str | Maneuver, kwargs: Mapping[str, Any], rng: np.random.Generator) -> Maneuver:
        if not isinstance(choice, str):
            return choice
        one_of("maneuver", choice, tuple(MANEUVERS))
        factory: Callable[..., Maneuver] = MANEUVERS[choice]
        keywords = dict(kwargs)
        if choice == "random_drive" and "seed" not in keywords:
            keywords["seed"] = int(rng.integers(2**31))
        try:
            return factory(**keywords)
        except TypeError as error:
            raise ConfigurationError(f"maneuver_kwargs do not fit the {choice!r} maneuver: {error}") from None

    # ------------------------------------------------------------------ Task
    def draw_options(self, rng: np.random.Generator, split: str) -> dict[str, Any]:
        """A maneuver of any kind, sized about its default
        (:func:`~stewart_gym.tasks.distributions.cueing_options`)."""
        return cueing_options(rng, split)

    def begin_episode(self, options: Mapping[str, Any], rng: np.random.Generator) -> None:
        choice = options.get("maneuver", self.default_maneuver)
        kwargs = self.maneuver_kwargs if choice == self.default_maneuver else {}
        self.maneuver = self._make(choice, kwargs, rng)
        self._vehicle_blocks = {}
        self._filter_states = np.zeros((self.vestibular.n_states, 2))

    def vehicle_at(self, time: float) -> tuple[FloatArray, FloatArray]:
        """The vehicle's specific force and angular velocity at ``time``: at a control step's
        time from blocks of :data:`VEHICLE_BLOCK` steps that the maneuver evaluates at once
        (vectorised), at any other time evaluated alone."""
        step = round(time / self.dt)
        if step >= 0 and time == step * self.dt:
            block, row = divmod(step, VEHICLE_BLOCK)
            rows = self._vehicle_blocks.get(block)
            if rows is None:
                times = np.arange(block * VEHICLE_BLOCK, (block + 1) * VEHICLE_BLOCK) * self.dt
                motion = self.maneuver.sample(times)
                rows = np.concatenate((motion.specific_force, motion.angular_velocity), axis=1)
                rows.flags.writeable = False  # handed out as views
                self._vehicle_blocks[block] = rows
            values = rows[row]
            return values[:3], values[3:]
        motion = self.maneuver.evaluate(time)
        return np.asarray(motion.specific_force, dtype=float), np.asarray(
            motion.angular_velocity, dtype=float
        )

    def state_at(
        self,
        time: float,
        simulator_motion: Sequence[float],
        platform: tuple[FloatArray, FloatArray, FloatArray, FloatArray],
        stroke_use: FloatArray,
        command: FloatArray,
        previous_command: FloatArray,
        advance: bool,
        command_rates: FloatArray | None = None,
    ) -> CueingState:
        """The step's state: the vehicle at ``time`` and the simulator's ``simulator_motion`` (the
        specific force then the angular velocity at the occupant's head, head axes), both through
        the vestibular filters (advanced by one step when ``advance``; at reset they are read at
        rest), the preview window."""
        vehicle_force, vehicle_rate = self.vehicle_at(time)
        simulator = np.array(simulator_motion, dtype=float)
        if advance:
            signals = np.concatenate((vehicle_force, vehicle_rate, simulator))
            inputs = signals.reshape(2, 6) - _REST_INPUTS  # a row per signal
            self._filter_states, outputs = self.vestibular.step_columns(self._filter_states, inputs.T)
            self._perceived = outputs.T.ravel()  # [f̂_vehicle, ω̂_vehicle, f̂_simulator, ω̂_simulator]
        elif time == 0.0:
            self._perceived = np.zeros(12)
        if self.preview_steps:
            preview = np.array(
                [
                    np.concatenate(self.vehicle_at(time + k * self.preview_dt))
                    for k in range(1, self.preview_steps + 1)
                ]
            )
        else:
            preview = _NO_PREVIEW
        offset, rpy, velocity, angular_velocity = platform
        return frozen_record(
            CueingState,
            time=time,
            vehicle_force=vehicle_force,
            vehicle_rate=vehicle_rate,
            simulator_force=simulator[:3],
            simulator_rate=simulator[3:],
            perceived=self._perceived,  # made anew at every step and reset
            preview=preview,
            offset=offset,
            rpy=rpy,
            velocity=velocity,
            angular_velocity=angular_velocity,
            stroke_use=np.asarray(stroke_use, dtype=float),
            command=np.asarray(command, dtype=float),
            previous_command=np.asarray(previous_command, dtype=float),
            command_rates=None if command_rates is None else np.asarray(command_rates, dtype=float),
        )

    def write_observation(self, obs: np.ndarray, layout: Mapping[str, slice], state: CueingState) -> None:
        perceived = state.perceived
        blocks = {
            "vehicle_specific_force": state.vehicle_force - REST_SPECIFIC_FORCE,
            "vehicle_angular_velocity": state.vehicle_rate,
            "perceived_vehicle": perceived[:6],
            "perceived_simulator": perceived[6:],
            "platform_offset": state.offset,
            "platform_rpy": state.rpy,
            "platform_velocity": state.velocity,
            "platform_angular_velocity": state.angular_velocity,
            "stroke_use": state.stroke_use,
            "command": state.command,
        }
        if state.command_rates is not None:
            blocks["command_rates"] = state.command_rates
        if "preview" in layout:
            preview = state.preview.copy()
            preview[:, :3] -= REST_SPECIFIC_FORCE
            blocks["preview"] = preview.ravel()
        # a stacked layout (cueing_layout): its blocks end to end, in order, written in place
        np.concatenate([blocks[name] for name in layout], out=obs)

    def failure(self, state: CueingState, observation: np.ndarray) -> str | None:
        if not all_finite(observation.tolist() + state.perceived.tolist()):
            return "divergence"
        return None

    def reward_terms(
        self, state: CueingState, action: np.ndarray, termination: str | None
    ) -> dict[str, float]:
        # on Python floats (every control step asks, on six-element vectors): the means are those
        # of np.mean
        fx, fy, fz, wx, wy, wz = state.noticed_error
        pose = [
            x / size
            for x, size in zip(state.offset.tolist() + state.rpy.tolist(), _WORKSPACE_FLOATS, strict=True)
        ]
        commands = zip(state.command.tolist(), state.previous_command.tolist(), strict=True)
        change = [(c - p) / 0.1 for c, p in commands]
        force_error = math.sqrt(fx * fx + fy * fy + fz * fz)
        rate_error = math.sqrt(wx * wx + wy * wy + wz * wz)
        return {
            "reward_alive": ALIVE_BONUS,
            "reward_specific_force": two_kernel(force_error, *SPECIFIC_FORCE_KERNEL),
            "reward_angular_velocity": two_kernel(rate_error, *ANGULAR_VELOCITY_KERNEL),
            "reward_workspace": -0.05 * (_sum_of_squares(pose) / 6),
            "reward_command_rate": -0.05 * min(1.0, _sum_of_squares(change) / 6),
        }

    def info(self, state: CueingState) -> dict[str, Any]:
        # a state's arrays are its own, made anew at every step (state_at): no copies needed
        signals = np.array([state.time, *state.perceived.tolist(), state.stroke_use.max()])
        return {
            "vehicle_specific_force": state.vehicle_force,
            "vehicle_angular_velocity": state.vehicle_rate,
            "simulator_specific_force": state.simulator_force,
            "simulator_angular_velocity": state.simulator_rate,
            "sensation_error": state.sensation_error,
            "cueing_signals": signals,
            "platform_offset": state.offset,
            "platform_rpy": state.rpy,
            "stroke_use": state.stroke_use,
        }
