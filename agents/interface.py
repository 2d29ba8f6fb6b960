"""What a learned policy sees and does on any env: scaled features with memory, and an action prior.

An env declares what a learner sees of it, per observation mode, in a
:class:`~stewart_gym.tasks.learning.LearningDeclaration` (``env.unwrapped.learning_declaration()``;
the platforms' in :mod:`stewart_gym.tasks.pose_learning`, the arm's in
:mod:`stewart_gym.tasks.joint_learning`, the isolator's in
:mod:`stewart_gym.tasks.isolation_learning`). The one :class:`Interface` here reads it, the same in
training and in evaluation:

- **features**: the declared errors, then the declared states (an actuator's state blocks
  among them), each ``(value - offset) / scale``, then the memory, all clipped to ±10;
- **memory**: leaky integrals of the scaled errors (time constant ``leak_time``), the integral
  action a memoryless policy cannot represent (the platforms' steady offset under a payload error,
  the isolator's integral force feedback), divided by the declaration's ``integral_time`` (or by
  ``leak_time``: the errors' recent mean);
- **action**: ``u = clip(prior(obs) + scale · a)`` with ``a`` in [-1, 1] (or, with
  ``task_space=True`` where the env declares a task-space action, ``a`` a platform wrench in the
  declared units times ``scale``, turned into leg forces or servo torques through the nominal
  Jacobian at the measured pose, the operational-space action of robot learning). The prior is
  ``"hold"`` (the declared holding effort) for a pure-RL agent, or a baseline's action for a
  residual agent. ``scale`` is a fraction of the env's action range.

The interface is deterministic given the observations, so an agent's actions depend only on the
episode's observations and its network.
"""

from __future__ import annotations

import math
from typing import Any

import gymnasium as gym
import numpy as np

from agents.training_config import InterfaceSettings
from stewart_gym.tasks.learning import DerivedValue, LearnedFeature, LearningDeclaration
from stewart_gym.validation import ConfigurationError

FEATURE_CLIP = 10.0


def learning_declaration(env: gym.Env) -> LearningDeclaration:
    """What ``env`` declares a learner sees in its observation mode; ``ConfigurationError`` for
    an env that declares nothing."""
    base: Any = env.unwrapped
    declare = getattr(base, "learning_declaration", None)
    if declare is None:
        raise ConfigurationError(
            f"{type(base).__name__} declares no learning features (a stewart_gym env's "
            "learning_declaration(), see stewart_gym.tasks.learning)"
        )
    declaration = declare()
    if not isinstance(declaration, LearningDeclaration):
        raise ConfigurationError(f"{type(base).__name__}.learning_declaration() returned {declaration!r}")
    return declaration


class Interface:
    """Features, memory and action mapping of one env, as its learning declaration says.

    Parameters
    ----------
    env : gymnasium.Env
        The env the policy drives (its unwrapped declaration, layout and ``dt`` are read).
    prior : str
        ``"hold"`` or the name of a baseline that drives ``env`` (a residual agent).
    action_scale : float
        Fraction of the action range the learned correction may span, in (0, 2].
    leak_time : float
        Time constant of the leaky error integrals, s.
    task_space : bool
        Read the correction as a platform wrench (envs that declare a task-space action).

    These four are an :class:`~agents.training_config.InterfaceSettings`; callers that hold one
    build the interface with :func:`make_interface`.
    """

    def __init__(
        self,
        env: gym.Env,
        prior: str = "hold",
        action_scale: float = 0.1,
        leak_time: float = 2.0,
        task_space: bool = False,
    ):
        base: Any = env.unwrapped  # a stewart_gym env: layout, dt, learning declaration
        if not (math.isfinite(action_scale) and 0.0 < action_scale <= 2.0):
            raise ConfigurationError(f"action_scale must be in (0, 2], got {action_scale}")
        if not (math.isfinite(leak_time) and leak_time > 0.0):
            raise ConfigurationError(f"leak_time must be positive, got {leak_time}")
        self.declaration = learning_declaration(env)
        if task_space and self.declaration.task_space is None:
            mode = getattr(base, "observation_mode", None)
            raise ConfigurationError(
                f"task_space: {type(base).__name__} (observation={mode!r}) declares no task-space "
                "(wrench) action"
            )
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
        self._integral_time = self.declaration.integral_time or self.leak_time
        self.action_size = int(np.prod(env.action_space.shape or (0,)))
        self._baseline: Any = None
        if prior != "hold":
            import baselines

            self._baseline = baselines.make(prior, env)
        self._integral: np.ndarray | None = None
        self._derived: dict[str, DerivedValue] = self._start_derivations()
        self._last_prior: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None
        #: the scaled errors of the latest observation (before clipping)
        self.last_errors = np.zeros(0)
        self.size = int(
            self.observe(np.zeros(base.observation_space.shape or (0,), dtype=np.float32)).shape[0]
        )
        self.reset()

    # -------------------------------------------------------------- the interface
    def reset(self) -> None:
        """Forget the memory (call at every episode start)."""
        self._integral = None
        self._derived = self._start_derivations()
        self._last_prior = None
        if self._baseline is not None:
            self._baseline.reset()

    def _start_derivations(self) -> dict[str, DerivedValue]:
        return {
            feature.name: feature.derive.start(self.dt)
            for feature in (*self.declaration.errors, *self.declaration.states)
            if feature.derive is not None
        }

    def _scaled(self, features: tuple[LearnedFeature, ...], obs: np.ndarray) -> list[np.ndarray]:
        layout = self.layout

        def read(name: str) -> np.ndarray:
            return obs[layout[name]]

        values = []
        for feature in features:
            value = read(feature.name) if feature.derive is None else self._derived[feature.name](read)
            values.append((value - feature.offset) / feature.scale)
        return values

    def observe(self, obs: np.ndarray) -> np.ndarray:
        """Features of one raw observation; advances the memory by one control step."""
        obs = np.asarray(obs, dtype=np.float64)
        errors = np.concatenate(self._scaled(self.declaration.errors, obs))
        self.last_errors = errors
        integral = self._integral
        integral = np.zeros_like(errors) if integral is None else self._leak * integral + self.dt * errors
        self._integral = integral
        states = self._scaled(self.declaration.states, obs)
        features = np.concatenate((errors, *states, integral / self._integral_time))
        return np.clip(features, -FEATURE_CLIP, FEATURE_CLIP).astype(np.float32)

    def hold(self, obs: np.ndarray) -> np.ndarray:
        """The declared normalised holding action for this observation (zero if none)."""
        if self.declaration.hold is None:
            return np.zeros(self.action_size)
        return self.declaration.hold(obs)

    def prior(self, obs: np.ndarray) -> np.ndarray:
        """The prior's normalised action for one raw observation. A baseline prior acts once per
        observation: asked again for the same one (an imitation label, then the step's action),
        it gives the same action without advancing its memory (a filter, a differenced rate)."""
        if self._baseline is None:
            return self.hold(np.asarray(obs, dtype=np.float64))
        last = self._last_prior
        if last is not None and last[0] is obs and np.array_equal(last[1], obs):
            return last[2].copy()
        action, _ = self._baseline.predict(obs, deterministic=True)
        action = np.asarray(action, dtype=np.float64)
        self._last_prior = (obs, np.array(obs, copy=True), action.copy())
        return action

    def action(self, obs: np.ndarray, correction: np.ndarray) -> np.ndarray:
        """``clip(prior(obs) + scale · correction)``, the env action."""
        a = np.clip(np.asarray(correction, dtype=np.float64), -1.0, 1.0)
        if self.task_space:
            space = self.declaration.task_space
            assert space is not None
            wrench = self.action_scale * np.concatenate((space.force * a[:3], space.torque * a[3:]))
            delta = space.to_action(np.asarray(obs, dtype=np.float64), wrench)
        else:
            delta = self.action_scale * a
        return np.clip(self.prior(obs) + delta, -1.0, 1.0).astype(np.float32)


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


def make_interface(env: gym.Env, settings: InterfaceSettings | None = None) -> Interface:
    """The learning interface of ``env`` (its declaration) with ``settings`` (prior, scale, leak
    time, task space; None: the defaults, a pure agent's); ``ConfigurationError`` for an env that
    declares none."""
    s = settings if settings is not None else InterfaceSettings()
    return Interface(env, s.prior, s.action_scale, s.leak_time, s.task_space)
