"""What a learned policy sees and does on each env: scaled features with memory, and an action prior.

An env's raw observation is in SI units (a servo platform's position moves by 0.0015 m, the
isolator's force sensors carry a 34 N preload) and its zero action is free fall on the platforms.
A learned policy therefore acts through an interface, the same in training and in evaluation:

- **features**: the observation's error blocks and states, each divided by a documented scale so
  that they are of order one (the tables below), clipped to ±10;
- **memory**: leaky integrals of the scaled errors (time constant ``leak_time``), the integral
  action a memoryless policy cannot represent (the platforms' steady offset under a payload error,
  the isolator's integral force feedback); for the isolator, also a 1 Hz high-pass of the force
  sensors that removes the preload, as the IFF baseline does;
- **action**: ``u = clip(prior(obs) + scale · a)`` with ``a`` in [-1, 1] (or, with
  ``task_space=True`` on the platforms, ``a`` a platform wrench in units of ``scale`` times
  ``wrench_scale``,
  turned into leg forces or servo torques through the nominal Jacobian at the measured pose, the
  operational-space action of robot learning). The prior is ``"hold"``
  (the holding effort: gravity compensation at home on the platforms, g(q) of the measured pose on
  the PUMA, zero on the isolator, whose springs carry the payload) for a pure-RL agent, or a
  baseline's action for a residual agent. ``scale`` is a fraction of the env's action range.

The interface is deterministic given the observations, so an agent's actions depend only on the
episode's observations and its network.
"""

from __future__ import annotations

import functools
import math
from typing import Any

import gymnasium as gym
import numpy as np

from stewart_gym.models.rotations import quaternion_to_matrix, so3_log
from stewart_gym.validation import ConfigurationError

FEATURE_CLIP = 10.0


def _block(obs: np.ndarray, layout: dict[str, slice], name: str) -> np.ndarray:
    return np.asarray(obs[layout[name]], dtype=np.float64)


class Interface:
    """Features, memory and action mapping of one env family (subclasses give the features).

    Parameters
    ----------
    env : gymnasium.Env
        The env the policy drives (its unwrapped model, layout and ``dt`` are read).
    prior : str
        ``"hold"`` or the name of a baseline that drives ``env`` (a residual agent).
    action_scale : float
        Fraction of the action range the learned correction may span, in (0, 2].
    leak_time : float
        Time constant of the leaky error integrals, s.
    task_space : bool
        Read the correction as a platform wrench (platform interfaces only).
    """

    #: (block, scale) pairs of the memoryless features; a subclass documents each scale's unit
    scales: dict[str, float] = {}
    #: observation modes this interface reads
    observation_modes: tuple[str, ...] = ()
    #: the integral features are the leaky integrals divided by this time, s (None: ``leak_time``,
    #: which makes them the errors' recent mean)
    integral_time: float | None = None

    #: force (N) and torque (N m) of a unit task-space correction (platform interfaces)
    wrench_scale: tuple[float, float] | None = None

    def __init__(
        self,
        env: gym.Env,
        prior: str = "hold",
        action_scale: float = 0.1,
        leak_time: float = 2.0,
        task_space: bool = False,
    ):
        base: Any = env.unwrapped  # a stewart_gym env: model, layout, dt, hold_action
        mode = getattr(base, "observation_mode", None)
        if self.observation_modes and mode not in self.observation_modes:
            raise ConfigurationError(
                f"{type(self).__name__} reads observation={'/'.join(self.observation_modes)}, "
                f"the env has observation={mode!r}"
            )
        if not (math.isfinite(action_scale) and 0.0 < action_scale <= 2.0):
            raise ConfigurationError(f"action_scale must be in (0, 2], got {action_scale}")
        if not (math.isfinite(leak_time) and leak_time > 0.0):
            raise ConfigurationError(f"leak_time must be positive, got {leak_time}")
        if task_space and self.wrench_scale is None:
            raise ConfigurationError(f"{type(self).__name__} has no task-space (wrench) actions")
        self.task_space = bool(task_space)
        self.env = env
        self.base = base
        self.model = base.model
        self.layout: dict[str, slice] = dict(base.observation_layout)
        self.dt = float(base.dt)
        self.prior_name = prior
        self.action_scale = float(action_scale)
        self.leak_time = float(leak_time)
        self._leak = math.exp(-self.dt / self.leak_time)
        self.action_size = int(np.prod(env.action_space.shape or (0,)))
        self._baseline: Any = None
        if prior != "hold":
            import baselines

            self._baseline = baselines.make(prior, env)
        self._memory: dict[str, np.ndarray] = {}
        #: the scaled errors of the latest observation (before clipping)
        self.last_errors = np.zeros(0)
        self.size = int(
            self.observe(np.zeros(base.observation_space.shape or (0,), dtype=np.float32)).shape[0]
        )
        self.reset()

    # -------------------------------------------------------------- what subclasses provide
    def errors(self, obs: np.ndarray) -> np.ndarray:
        """The scaled error vector that the memory integrates."""
        raise NotImplementedError

    def states(self, obs: np.ndarray) -> np.ndarray:
        """The memoryless scaled features besides the errors."""
        raise NotImplementedError

    @functools.cached_property
    def _env_hold_action(self) -> np.ndarray:
        """The env's own constant holding action (``hold_action()``), read once."""
        return np.asarray(self.base.hold_action(), dtype=np.float64)

    @functools.cached_property
    def _home(self) -> np.ndarray:
        """The nominal home position (constant: read once, not every step)."""
        return np.asarray(self.model.home_position, dtype=np.float64)

    def hold(self, obs: np.ndarray) -> np.ndarray:
        """The normalised holding action for this observation."""
        return np.zeros(self.action_size)

    def wrench_action(self, obs: np.ndarray, wrench: np.ndarray) -> np.ndarray:
        """The normalised action that puts ``wrench`` (N, N m, world) on the platform."""
        raise NotImplementedError

    # -------------------------------------------------------------- the interface
    def reset(self) -> None:
        """Forget the memory (call at every episode start)."""
        self._memory = {}
        if self._baseline is not None:
            self._baseline.reset()

    def observe(self, obs: np.ndarray) -> np.ndarray:
        """Features of one raw observation; advances the memory by one control step."""
        obs = np.asarray(obs, dtype=np.float64)
        errors = self.errors(obs)
        self.last_errors = errors
        integral = self._memory.get("integral")
        integral = np.zeros_like(errors) if integral is None else self._leak * integral + self.dt * errors
        self._memory["integral"] = integral
        per = self.integral_time if self.integral_time is not None else self.leak_time
        features = np.concatenate((errors, self.states(obs), self._declared_states(obs), integral / per))
        return np.clip(features, -FEATURE_CLIP, FEATURE_CLIP).astype(np.float32)

    def _declared_states(self, obs: np.ndarray) -> np.ndarray:
        """The actuator state blocks the env declares in its observation
        (``observation_state_blocks``: chamber pressures, say), each read as
        ``(value - offset) / scale`` with the scale and offset the block declares."""
        blocks = getattr(self.base, "observation_state_blocks", ())
        if not blocks:
            return np.zeros(0)
        return np.concatenate([(_block(obs, self.layout, b.name) - b.offset) / b.scale for b in blocks])

    def prior(self, obs: np.ndarray) -> np.ndarray:
        """The prior's normalised action for one raw observation."""
        if self._baseline is None:
            return self.hold(np.asarray(obs, dtype=np.float64))
        action, _ = self._baseline.predict(obs, deterministic=True)
        return np.asarray(action, dtype=np.float64)

    def action(self, obs: np.ndarray, correction: np.ndarray) -> np.ndarray:
        """``clip(prior(obs) + scale · correction)``, the env action."""
        a = np.clip(np.asarray(correction, dtype=np.float64), -1.0, 1.0)
        if self.task_space:
            assert self.wrench_scale is not None
            force, torque = self.wrench_scale
            wrench = self.action_scale * np.concatenate((force * a[:3], torque * a[3:]))
            delta = self.wrench_action(np.asarray(obs, dtype=np.float64), wrench)
        else:
            delta = self.action_scale * a
        return np.clip(self.prior(obs) + delta, -1.0, 1.0).astype(np.float32)


class PostureInterface(Interface):
    """``StewartPosture-v0`` (``observation="pose"``). Scales: position error 10 mm, orientation
    error 0.01 rad, velocity 0.1 m/s, angular velocity 0.1 rad/s, reference position about home
    50 mm, reference roll/pitch/yaw 0.05 rad, reference velocity 0.1 m/s and angular velocity
    0.1 rad/s, reference accelerations 1 m/s² and 1 rad/s², leg lengths about home 50 mm. Memory:
    the position and orientation errors. Hold: the statics leg forces at home. Task-space unit:
    600 N and 100 N m (4 m/s² and 8 rad/s² on the nominal platform)."""

    observation_modes = ("pose",)
    wrench_scale: tuple[float, float] | None = (600.0, 100.0)

    def wrench_action(self, obs: np.ndarray, wrench: np.ndarray) -> np.ndarray:
        from stewart_gym.tasks.pose_tracking import pose_from_observation

        position, rotation = pose_from_observation(obs, self.layout)
        jacobian = self.model.geometry.jacobian(position, rotation)
        return np.linalg.solve(jacobian.T, wrench) / self.model.force_limit

    def errors(self, obs: np.ndarray) -> np.ndarray:
        return np.concatenate(
            (
                _block(obs, self.layout, "position_error") / 0.01,
                _block(obs, self.layout, "orientation_error") / 0.01,
            )
        )

    @functools.cached_property
    def _home_lengths(self) -> np.ndarray:
        return self.model.geometry.leg_lengths(self._home, np.eye(3))

    def states(self, obs: np.ndarray) -> np.ndarray:
        b = lambda name: _block(obs, self.layout, name)  # noqa: E731
        home, home_lengths = self._home, self._home_lengths
        return np.concatenate(
            (
                b("velocity") / 0.1,
                b("angular_velocity") / 0.1,
                (b("reference_position") - home) / 0.05,
                b("reference_rpy") / 0.05,
                b("reference_velocity") / 0.1,
                b("reference_angular_velocity") / 0.1,
                b("reference_acceleration") / 1.0,
                b("reference_angular_acceleration") / 1.0,
                (b("leg_lengths") - home_lengths) / 0.05,
            )
        )

    def hold(self, obs: np.ndarray) -> np.ndarray:
        return self._env_hold_action


class PneumaticInterface(PostureInterface):
    """``StewartPneumatic-v0`` (``observation="pose"``): the posture features (scales as
    :class:`PostureInterface`), the leg rates at 0.1 m/s, and the chamber pressures the env
    declares (their own scale and offset: 2.5 bar about the 3.5 bar rest pressure). Memory: the
    pose errors. Hold: valves at null (the trapped air holds the platform). No task-space
    action (the legs take valve commands, not forces)."""

    wrench_scale = None

    def states(self, obs: np.ndarray) -> np.ndarray:
        return np.concatenate((super().states(obs), _block(obs, self.layout, "leg_rates") / 0.1))


class ServoInterface(Interface):
    """``StewartServo-v0`` (``observation="pose"``). Scales: position error p - p_ref 5 mm,
    orientation error (rotation vector of R R_refᵀ, from the quaternions) 0.05 rad, velocity
    0.05 m/s, angular velocity 0.5 rad/s, reference position about home 10 mm, reference velocity
    0.05 m/s and angular velocity 0.5 rad/s, reference accelerations 0.5 m/s² and 5 rad/s², servo
    angles about home 0.3 rad, servo rates 3 rad/s. Memory: the pose errors. Hold: the servo
    command that holds the platform at home. Task-space unit: 6 N and 0.01 N m (5 m/s² and
    30 rad/s² on the nominal platform)."""

    observation_modes = ("pose",)
    wrench_scale = (6.0, 0.01)

    def wrench_action(self, obs: np.ndarray, wrench: np.ndarray) -> np.ndarray:
        position = _block(obs, self.layout, "position")
        rotation = quaternion_to_matrix(_unit(_block(obs, self.layout, "quaternion")))
        torques = self.model.geometry.wrench_to_servo_torques(position, rotation, wrench)
        return torques / self.model.servo.stall_torque

    def errors(self, obs: np.ndarray) -> np.ndarray:
        b = lambda name: _block(obs, self.layout, name)  # noqa: E731
        rotation = quaternion_to_matrix(_unit(b("quaternion")))
        reference = quaternion_to_matrix(_unit(b("reference_quaternion")))
        return np.concatenate(
            ((b("position") - b("reference_position")) / 0.005, so3_log(rotation @ reference.T) / 0.05)
        )

    def states(self, obs: np.ndarray) -> np.ndarray:
        b = lambda name: _block(obs, self.layout, name)  # noqa: E731
        home = self._home
        return np.concatenate(
            (
                b("velocity") / 0.05,
                b("angular_velocity") / 0.5,
                (b("reference_position") - home) / 0.01,
                b("reference_velocity") / 0.05,
                b("reference_angular_velocity") / 0.5,
                b("reference_acceleration") / 0.5,
                b("reference_angular_acceleration") / 5.0,
                (b("servo_angles") - self.model.geometry.home_angles) / 0.3,
                b("servo_rates") / 3.0,
            )
        )

    def hold(self, obs: np.ndarray) -> np.ndarray:
        return self._env_hold_action


class PumaInterface(Interface):
    """``Puma560Tracking-v0`` (``observation="state"``). Scales: joint error q_d - q 0.2 rad, rate
    error 1 rad/s, joint angles 1 rad, joint rates 1 rad/s, reference accelerations 5 rad/s².
    Memory: the joint errors. Hold: gravity torques g(q) of the measured angles (nominal model)."""

    observation_modes = ("state",)

    def errors(self, obs: np.ndarray) -> np.ndarray:
        return _block(obs, self.layout, "position_error") / 0.2

    def states(self, obs: np.ndarray) -> np.ndarray:
        b = lambda name: _block(obs, self.layout, name)  # noqa: E731
        return np.concatenate(
            (
                b("velocity_error") / 1.0,
                b("positions") / 1.0,
                b("velocities") / 1.0,
                b("reference_accelerations") / 5.0,
            )
        )

    def hold(self, obs: np.ndarray) -> np.ndarray:
        q = _block(obs, self.layout, "positions")
        return self.model.gravity_torques(q) / self.model.torque_limit


class VibrationInterface(Interface):
    """``StewartVibration-v0`` (``observation="forces"``). Scales: leg forces high-passed at 1 Hz
    (preload removed, filter started at the first reading) 10 N, payload acceleration 1 m/s²,
    payload angular rate 0.01 rad/s. Memory: the high-passed forces (a leaky integral divided by
    5 ms, the integral force feedback of seed 003). Hold: zero (the springs carry the payload)."""

    observation_modes = ("forces",)
    integral_time = 0.005
    corner_hz = 1.0

    def _highpassed(self, forces: np.ndarray) -> np.ndarray:
        low = self._memory.get("lowpass")
        alpha = 1.0 - math.exp(-2.0 * math.pi * self.corner_hz * self.dt)
        low = forces.copy() if low is None else low + alpha * (forces - low)
        self._memory["lowpass"] = low
        return forces - low

    def errors(self, obs: np.ndarray) -> np.ndarray:
        return self._highpassed(_block(obs, self.layout, "leg_forces")) / 10.0

    def states(self, obs: np.ndarray) -> np.ndarray:
        return np.concatenate(
            (
                _block(obs, self.layout, "payload_acceleration") / 1.0,
                _block(obs, self.layout, "payload_angular_velocity") / 0.01,
            )
        )


def _unit(q: np.ndarray) -> np.ndarray:
    norm = float(np.linalg.norm(q))
    return q / norm if norm > 1e-9 else np.array([1.0, 0.0, 0.0, 0.0])


#: env name -> its interface class
INTERFACES: dict[str, type[Interface]] = {
    "StewartPosture-v0": PostureInterface,
    "StewartServo-v0": ServoInterface,
    "Puma560Tracking-v0": PumaInterface,
    "StewartVibration-v0": VibrationInterface,
    "StewartPneumatic-v0": PneumaticInterface,
}


def feature_space(interface: Interface) -> gym.spaces.Box:
    """The network's observation space: ``interface.size`` features clipped to ±FEATURE_CLIP."""
    return gym.spaces.Box(-FEATURE_CLIP, FEATURE_CLIP, (interface.size,), np.float32)


def correction_space(env: gym.Env) -> gym.spaces.Box:
    """The network's action space: a correction in [-1, 1] per action of ``env``."""
    return gym.spaces.Box(-1.0, 1.0, env.action_space.shape, np.float32)


def env_name(env: gym.Env) -> str:
    """The registered name (without namespace) of ``env``."""
    base = env.unwrapped
    spec_id = base.spec.id if base.spec is not None else getattr(base, "env_name", type(base).__name__)
    return spec_id.split("/", 1)[-1]


def make_interface(
    env: gym.Env,
    prior: str = "hold",
    action_scale: float = 0.1,
    leak_time: float = 2.0,
    task_space: bool = False,
) -> Interface:
    """The interface of ``env``'s family; ``ConfigurationError`` for an env without one."""
    name = env_name(env)
    if name not in INTERFACES:
        raise ConfigurationError(f"no learning interface for {name}; known: {', '.join(INTERFACES)}")
    return INTERFACES[name](env, prior, action_scale, leak_time, task_space)
