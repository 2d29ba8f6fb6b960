"""The training view of an env: its learning interface, and training tasks that cover the evaluated
ones.

``LearningWrapper`` is what SB3 (and ``python -m rl_zoo3.train``, through ``env_wrapper`` in
``agents/hyperparams/*.yml``) trains on. Its observation is the interface's features and its action
the interface's correction, so an agent trained on it runs unchanged on the bare env through
:class:`agents.policy.AgentPolicy`.

Training tasks (``randomize_task=True``): half the episodes are the env's own evaluated task, the
other half a seeded variant, each started off the reference, so a trained agent has seen the
large initial errors it meets in evaluation:

- posture and servo platforms: the default reference or ``random``, started up to 20 mm / 2°
  (posture) or 4 mm / 2° (servo) off its pose at t = 0;
- PUMA 560: the seed 004 set point from qz, or a random set point within 0.6 rad (arm) / 0.3 rad
  (wrist) of qz started up to 0.2 rad from qz;
- isolator: the env's seeded random excitation (every episode differs already);
- motion cueing: each episode one maneuver of the registry, uniformly (the random drive seeded by
  the env).
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np

from agents.interface import FEATURE_CLIP, correction_space, feature_space, make_interface
from agents.training_config import InterfaceSettings
from stewart_gym.protocols import drawn_scenario_keywords, task_rng
from stewart_gym.tasks.joint_references import SetPoint
from stewart_gym.tasks.learning import JointSetPointSpread, PoseStartSpread, TaskOptionMix
from stewart_gym.validation import ConfigurationError, non_negative

#: Training and model-selection envs are made without Gymnasium's passive env checker, which the
#: contract suite (:mod:`stewart_gym.testing`) runs on every env: in Gymnasium 1.4 it marks an
#: env's reset checked before that reset runs, so an env whose first reset rejects a drawn task
#: (a servo step beyond the linkage's reach, which the training wrapper draws again) keeps no
#: reset data, and its first step raises ``TypeError: cannot unpack non-iterable NoneType``
#: (one servo seed of five died so, 2145 s into its run). The checker only warns; without it the
#: training is the same.
TRAINING_ENV_CHECKER = False

#: the largest ``error_cost``: with errors clipped at FEATURE_CLIP, a step still earns 0.9 - 0.9 > 0
MAX_ERROR_COST = 0.09


def _platform_options(rng: np.random.Generator, reach: float, tilt: float) -> dict[str, Any]:
    options: dict[str, Any] = {}
    if rng.random() < 0.5:
        options["reference"] = "random"
    options["initial_offset"] = (rng.uniform(-reach, reach, 3), rng.uniform(-tilt, tilt, 3))
    return options


def _joint_options(rng: np.random.Generator, starts: JointSetPointSpread) -> dict[str, Any]:
    if rng.random() < 0.5:
        return {}
    spread = np.array(starts.spread)
    target = rng.uniform(-spread, spread)
    start = rng.uniform(-starts.start, starts.start, spread.size)
    return {"reference": SetPoint(tuple(target)), "initial_position": start}


def teacher_correction(interface: Any, teacher: Any, raw: np.ndarray) -> np.ndarray:
    """``teacher``'s action on the raw observation ``raw`` as a correction through ``interface``:
    ``clip((u_teacher - prior) / scale, -1, 1)``, the prior a pure agent's holding action or a
    residual's baseline (its action on ``raw``, which the step's own action then reuses)."""
    action, _ = teacher.predict(raw, deterministic=True)
    prior = interface.prior(raw)
    return np.clip((np.asarray(action, dtype=np.float64) - prior) / interface.action_scale, -1.0, 1.0)


def _checked_weights(env: gym.Env, weights: dict[str, float]) -> dict[str, float]:
    terms = tuple(getattr(env.unwrapped, "reward_terms", ()))
    checked: dict[str, float] = {}
    for term, weight in weights.items():
        if term not in terms or term == "reward_alive":
            known = ", ".join(t for t in terms if t != "reward_alive")
            raise ConfigurationError(f"reward_weights: {term!r} is not a weighable reward term ({known})")
        checked[term] = non_negative(f"reward_weights[{term!r}]", weight)
    return checked


def _spec_parts(env: gym.Env) -> tuple[str, dict[str, Any], str]:
    """The env id, the keywords (its scenario apart, its episode length in) and the scenario of
    the spec ``env`` was made from; :class:`ConfigurationError` for an env without one."""
    spec = env.spec
    if spec is None:
        raise ConfigurationError("task_draws: the env has no spec to rebuild it from (make it with gym.make)")
    kwargs = {k: v for k, v in spec.kwargs.items() if k != "scenario"}
    if spec.max_episode_steps is not None:
        kwargs["max_episode_steps"] = spec.max_episode_steps
    return spec.id, kwargs, str(spec.kwargs.get("scenario", "nominal"))


#: how often a drawn training task the env cannot start from is drawn again before its error stands
MAX_REDRAWS = 10


class LearningWrapper(gym.Wrapper):
    """An env seen through its :class:`agents.interface.Interface`.

    Parameters
    ----------
    env : gymnasium.Env
        A stewart_gym env.
    prior, action_scale, leak_time, task_space
        The interface's :class:`~agents.training_config.InterfaceSettings`, as separate keywords
        because rl-zoo3's ``env_wrapper`` entries name them so; a caller that holds the settings
        uses :meth:`from_settings`.
    randomize_task : bool
        Draw the training tasks described in the module docstring at every reset.
    correction_cost : float
        Training only: subtract ``correction_cost · mean(a²)`` of the correction ``a`` from each
        step's reward, an exactly known cost of moving away from the prior that a critic learns
        at once and that holds a residual near its baseline until the task's reward pays for the
        move (evaluation scores the env's own reward).
    error_cost : float
        Training only: subtract ``error_cost · mean(|e|)`` of the interface's scaled errors ``e``
        (each clipped at ``FEATURE_CLIP``) from each step's reward, a slope that reaches the
        errors where the env's kernels are flat (a PUMA start 0.87 rad off the set point sits on
        the wide kernel's tail). At most ``MAX_ERROR_COST`` = 0.09, so that every step still pays
        (the envs' step rewards exceed 0.9) and surviving still beats terminating.
    reward_weights : dict of str to float, optional
        Training only: weigh the env's reward terms (``env.unwrapped.reward_terms``, read from
        ``info``) by these factors instead of 1, e.g. ``{"reward_angular": 0.1}`` on the isolator,
        whose angular kernel punishes any leg-force variation far more than the linear payload
        acceleration that its metric scores. Weights are finite and >= 0, and ``reward_alive``
        keeps its weight of 1, so surviving still beats terminating.
    teacher : str, optional
        Training only: a baseline (not the residual's prior) whose action, as a correction, each step's
        reward holds the agent near: it pays ``imitation_cost · mean((a - a*)²)`` for the distance
        of the correction ``a`` from the teacher's action as a correction, ``a*``
        (:meth:`teacher_correction`),
        which holds an imitation-started actor near its teacher until the task's reward pays for
        moving away (the residual's ``correction_cost``, for a network that carries the whole
        controller).
    imitation_cost : float
        Weight of that cost (needs ``teacher``).
    task_draws : str, optional
        ``"training"`` (or ``"test"``): every episode reset without options is drawn from that
        split as a benchmark episode is (:func:`stewart_gym.protocols.draw_episode`): first the
        scenario's magnitudes (the payload error's sign and size, the disturbance's size and
        time, the noise level), for which the wrapper rebuilds its env from the env's spec with
        the drawn keywords, then the task from the env's task distribution; a seeded reset
        restarts the draws from ``task_rng(split, seed)``. This replaces ``randomize_task``. A
        task the platform cannot start from (a step whose first pose is out of a linkage's
        reach: 1 of 3000 training draws of the servo platform) is drawn again, at most
        :data:`MAX_REDRAWS` times.
    """

    def __init__(
        self,
        env: gym.Env,
        prior: str = "hold",
        action_scale: float = 0.1,
        leak_time: float = 2.0,
        randomize_task: bool = False,
        task_space: bool = False,
        correction_cost: float = 0.0,
        error_cost: float = 0.0,
        reward_weights: dict[str, float] | None = None,
        teacher: str | None = None,
        imitation_cost: float = 0.0,
        task_draws: str | None = None,
    ) -> None:
        super().__init__(env)
        #: the split of the env's task distribution each episode is drawn from (None: not drawn)
        self.task_draws = task_draws
        self.reward_weights = _checked_weights(env, reward_weights or {})
        self.imitation_cost = non_negative("imitation_cost", imitation_cost)
        if self.imitation_cost and (teacher is None or teacher == prior):
            raise ConfigurationError("imitation_cost needs a teacher other than the prior")
        self.correction_cost = non_negative("correction_cost", correction_cost)
        self.error_cost = non_negative("error_cost", error_cost)
        if self.error_cost > MAX_ERROR_COST:
            raise ConfigurationError(
                f"error_cost must be at most {MAX_ERROR_COST} (every step must still pay), got {error_cost}"
            )
        #: (env id, keywords, scenario) of the env's spec, which each drawn episode rebuilds with
        #: its magnitudes (None: no draws)
        self._rebuilt_from = _spec_parts(env) if task_draws is not None else None
        self._settings = InterfaceSettings(prior, action_scale, leak_time, task_space)
        self._teacher_name = teacher
        self._bind(env)
        self.observation_space = feature_space(self.interface)
        self.action_space = correction_space(env)
        self.randomize_task = bool(randomize_task)
        self._task_rng = np.random.default_rng()
        self._obs: np.ndarray | None = None

    def _bind(self, env: gym.Env) -> None:
        """Read ``env`` through the interface (and the teacher, if any): at construction, and
        again when a drawn episode rebuilds the env."""
        self.interface = make_interface(env, self._settings)
        self._teacher: Any = None
        if self._teacher_name is not None:
            import baselines

            self._teacher = baselines.make(self._teacher_name, env)

    @classmethod
    def from_settings(cls, env: gym.Env, settings: InterfaceSettings, **training: Any) -> LearningWrapper:
        """``env`` through the interface ``settings``; ``training``: the other keywords (task
        draws, costs, teacher)."""
        return cls(env, **settings.as_dict(), **training)

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        drawn = False
        if self.task_draws is not None:
            if seed is not None:
                self._task_rng = task_rng(self.task_draws, seed)
            drawn = options is None
        elif seed is not None:
            self._task_rng = np.random.default_rng(seed)
        if options is None and self.randomize_task and self.task_draws is None:
            options = self._training_options(seed)
            seed = None if options is not None and "initial_rpy" in options else seed  # already seeded
        obs, info = self._reset_drawn(seed) if drawn else self.env.reset(seed=seed, options=options)
        self.interface.reset()
        if self._teacher is not None:
            self._teacher.reset()
        self._obs = obs
        return self.interface.observe(obs), info

    def _reset_drawn(self, seed: int | None) -> tuple[np.ndarray, dict[str, Any]]:
        """Reset on the scenario magnitudes and a task drawn from the split, drawing the task again
        where the env rejects it."""
        if self._rebuild_with_drawn_scenario() and seed is None:
            seed = int(self._task_rng.integers(2**31))  # the new env's noise, from the same stream
        task = self.env.unwrapped.task  # type: ignore[attr-defined]
        for _ in range(MAX_REDRAWS):
            try:
                return self.env.reset(seed=seed, options=task.draw_options(self._task_rng, self.task_draws))
            except ConfigurationError:
                continue
        return self.env.reset(seed=seed, options=task.draw_options(self._task_rng, self.task_draws))

    def _rebuild_with_drawn_scenario(self) -> bool:
        """Replace the env by one built with this episode's drawn scenario magnitudes; False (and
        nothing drawn) for a scenario without any (``nominal``)."""
        from stewart_gym.envs.keywords import make_env

        assert self._rebuilt_from is not None  # set wherever task_draws is
        env_id, kwargs, scenario = self._rebuilt_from
        extra = drawn_scenario_keywords(env_id, kwargs, scenario, self._task_rng)
        if not extra:
            return False
        rebuilt = make_env(env_id, {**kwargs, **extra}, scenario=scenario, env_checker=TRAINING_ENV_CHECKER)
        self.env.close()
        self.env = rebuilt
        self._bind(rebuilt)
        return True

    def step(self, action: np.ndarray) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        if self._obs is None:
            raise RuntimeError("call reset() before step()")
        label = self.teacher_correction() if self.imitation_cost else None
        u = self.interface.action(self._obs, action)
        obs, reward, terminated, truncated, info = self.env.step(u)
        self._obs = obs
        for term, weight in self.reward_weights.items():
            reward = float(reward) + (weight - 1.0) * float(info[term])
        if self.correction_cost or label is not None:
            a = np.clip(np.asarray(action, dtype=np.float64), -1.0, 1.0)
            if self.correction_cost:
                reward = float(reward) - self.correction_cost * float(np.mean(a * a))
            if label is not None:
                reward = float(reward) - self.imitation_cost * float(np.mean((a - label) ** 2))
        features = self.interface.observe(obs)
        if self.error_cost:
            errors = np.minimum(np.abs(self.interface.last_errors), FEATURE_CLIP)
            reward = float(reward) - self.error_cost * float(np.mean(errors))
        return features, float(reward), terminated, truncated, info

    def teacher_correction(self) -> np.ndarray:
        """The teacher's action on the current observation as this agent's correction,
        ``clip((u_teacher - prior) / scale, -1, 1)``; call it once per step (a teacher may carry
        state from step to step)."""
        if self._teacher is None:
            raise ConfigurationError("this wrapper has no teacher")
        return teacher_correction(self.interface, self._teacher, self.raw_observation)

    @property
    def raw_observation(self) -> np.ndarray:
        """The env's own observation after the last reset or step (what a baseline reads)."""
        if self._obs is None:
            raise RuntimeError("call reset() before reading the observation")
        return self._obs

    def _training_options(self, seed: int | None) -> dict[str, Any] | None:
        rng = self._task_rng
        starts = self.interface.declaration.training_starts
        if isinstance(starts, JointSetPointSpread):
            options = _joint_options(rng, starts)
            if "initial_position" in options:
                options["initial_position"] = self.interface.model.home_position + options["initial_position"]
            return options or None
        if isinstance(starts, PoseStartSpread):
            return self._offset_start(_platform_options(rng, starts.reach, starts.tilt), seed)
        if isinstance(starts, TaskOptionMix):
            return {starts.option: starts.choices[int(rng.integers(len(starts.choices)))]}
        return None

    def _offset_start(self, options: dict[str, Any], seed: int | None) -> dict[str, Any]:
        """Turn an ``initial_offset`` draw into initial pose options about the pose at t = 0 of the
        episode's reference, which a first reset draws (the env's public ``reference``)."""
        from stewart_gym.models.rotations import matrix_to_rpy

        offset, tilt = options.pop("initial_offset")
        self.env.reset(seed=seed, options=options)
        reference = self.interface.base.reference
        start = reference.evaluate(0.0)
        return {
            "reference": reference,
            "initial_position": start.position + offset,
            "initial_rpy": matrix_to_rpy(start.rotation) + tilt,
        }
