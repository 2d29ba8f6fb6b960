"""``SimEnv``: the one reset/step loop of every env of the package.

An env composes a simulator (``self.sim``, a :class:`~stewart_gym.sim.protocol.Simulator`
publishing ``sim.state`` and taking the normalised action), a nominal model (``self.model``, a
:class:`~stewart_gym.models.nominal.NominalModel`), a task (``self.task``, a
:class:`~stewart_gym.tasks.task.Task`: reference choice, observation blocks, reward terms,
termination, ``info``) and a scenario (:mod:`stewart_gym.scenarios`). The subclass supplies those
parts, its sensors and its mechanism's limits; this class runs the episode:

- ``reset``: seeds ``np_random``, checks the options against the task's ``reset_option_names``,
  lets the task begin the episode (``task.begin_episode``) and the env place its mechanism
  (:meth:`SimEnv._begin_episode`), restarts the clock and returns :meth:`SimEnv._observe` of a
  zero action;
- ``step``: refuses to run before ``reset``, checks and clips the action, passes it through the
  env's :class:`~stewart_gym.envs.action_channel.ActionChannel` (control delay and actuator lag;
  the identity by default), lets the scenario's disturbance act at the current time, sends the
  applied action to the simulator for one control period, moves the clock, calls
  :meth:`SimEnv._observe` and returns the reward as the sum of the task's reward terms, in the
  order of its ``reward_names``;
- :meth:`SimEnv._observe`: the env's sensors make the task's state of this step
  (:meth:`SimEnv._sense`); the observation is written (:meth:`SimEnv._observation`); the task
  names the termination (its own bounds, then the env's :meth:`SimEnv._mechanism_limit`), its
  reward terms and its ``info``; the env adds its mechanism's ``info`` entries
  (:meth:`SimEnv._mechanism_info`) and finishes the float32 observation (:meth:`SimEnv._finish`).

Time is ``step_count * control_dt``: a product, so it does not drift (a running sum ``t += dt``
reaches 5.9999999999999 after 600 steps of 10 ms, and an event due at 6 s fires a step late).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, ClassVar, Generic, TypeVar

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from gymnasium.utils import EzPickle

from stewart_gym.envs.action_channel import ActionChannel
from stewart_gym.envs.card import DEFAULT_CARD, EnvCard
from stewart_gym.envs.checks import check_mass_error, check_open, normalized_action, reset_options
from stewart_gym.envs.common_keywords import CommonKeywords, constructor_keywords
from stewart_gym.envs.keywords import typed_keywords
from stewart_gym.envs.perturbations import Perturbations
from stewart_gym.layout import observation_box
from stewart_gym.models.nominal import NominalModel
from stewart_gym.scenarios import Scenario, check_scenario
from stewart_gym.sim.protocol import Simulator
from stewart_gym.tasks.task import Task
from stewart_gym.validation import one_of

Observation = tuple[np.ndarray, dict[str, Any]]
#: the type of an env's nominal model and of its simulator
ModelT = TypeVar("ModelT", bound=NominalModel)
SimT = TypeVar("SimT", bound=Simulator)


class SimEnv(gym.Env, Generic[ModelT, SimT]):
    """Base of the envs (see the module docstring).

    A subclass's constructor sets ``self.task``, the spaces (:meth:`_spaces`) and then calls
    :meth:`_compose` with its model, simulator and scenario; it implements
    :meth:`_begin_episode` (placing the mechanism), :meth:`_sense` (its sensors, as the task's
    state) and, where its mechanism has limits, :meth:`_mechanism_limit`.
    """

    metadata: dict[str, Any] = {"render_modes": ["rgb_array", "human"], "render_fps": 100}
    #: what the tools read of this env (:mod:`stewart_gym.envs.card`): its metrics, modes, the
    #: defaults of the keywords of :meth:`SimEnv.__init__` (``observation`` at least)
    card: ClassVar[EnvCard] = DEFAULT_CARD

    model: ModelT
    sim: SimT
    task: Task[Any]
    scenario: Scenario
    render_mode: str | None
    _steps: int = 0
    _action_size: int = 0
    _running: bool = False
    _channel: ActionChannel | None = None
    _closed: bool = False
    observation_mode: str
    observation_layout: dict[str, slice]
    _obs_low: np.ndarray
    _obs_high: np.ndarray

    @typed_keywords
    def __init__(
        self,
        *,
        observation: str,
        scenario: str = "nominal",
        control_dt: float = 0.01,
        physics_dt: float = 0.001,
        mass_error: float = 0.1,
        render_mode: str | None = None,
        mass_scale: float = 1.0,
        noise_scale: float | None = None,
        disturbance_scale: float | None = None,
        actuator_lag: float = 0.0,
        control_delay: int = 0,
        disturbance_delay: float = 0.0,
    ) -> None:
        """Take the keywords every env has, declared once here (each env's Arguments section gives
        them; the robustness ones: :mod:`stewart_gym.envs.perturbations`). An env
        whose defaults differ names them in its card's ``common_defaults``; its constructor passes
        its ``**common`` here first (:meth:`_take_keywords`), checked before anything is built."""
        check_scenario(scenario)
        one_of("render_mode", render_mode, (None, "rgb_array", "human"))
        check_mass_error(mass_error)
        perturbations = Perturbations(
            mass_scale, noise_scale, disturbance_scale, actuator_lag, control_delay, disturbance_delay
        )
        self.common = CommonKeywords(
            scenario,
            observation,
            float(control_dt),
            float(physics_dt),
            float(mass_error),
            render_mode,
            perturbations,
        )

    def _take_keywords(self, arguments: dict[str, Any]) -> CommonKeywords:
        """The first line of an env's constructor, ``shared = self._take_keywords(locals())``:
        record the keywords given for pickling (``EzPickle``), check the ``**common`` ones with
        the card's ``common_defaults`` filled in (:meth:`SimEnv.__init__`), and return them."""
        if isinstance(self, EzPickle):
            EzPickle.__init__(self, **constructor_keywords(arguments))
        self._take_common({**type(self).card.common_defaults, **arguments.get("common", {})})
        return self.common

    def _take_common(self, keywords: dict[str, Any]) -> None:
        """Check and take the ``**common`` keywords: :meth:`SimEnv.__init__`'s (a family base that
        declares keywords of its own takes those first)."""
        SimEnv.__init__(self, **keywords)

    @property
    def env_name(self) -> str:
        """The registered name (``StewartPosture-v0``, without namespace): the registration names
        an env and its version, not the class, so several versions of one class stand side by
        side; an env built without ``gymnasium.make`` is named after its class."""
        spec = self.spec
        return spec.id.split("/", 1)[-1] if spec is not None else type(self).__name__

    # ------------------------------------------------------------------ the task's names
    @property
    def reset_option_names(self) -> tuple[str, ...]:
        """The options ``reset(options=...)`` accepts (the task's)."""
        return self.task.reset_option_names

    @property
    def reward_terms(self) -> tuple[str, ...]:
        """The ``info`` keys whose sum is the reward, in the order they are added (the task's)."""
        return self.task.reward_names

    # ------------------------------------------------------------------ hooks
    def _begin_episode(self, options: dict[str, Any]) -> None:
        """Put the simulator in the initial state of the episode the task has begun (its
        reference or excitation chosen); ``options`` holds only known keys."""
        raise NotImplementedError

    def _sense(self) -> Any:
        """The task's state of this step, from the simulator's state and the env's sensors (the
        scenario's sensor noise drawn from ``self.np_random``)."""
        raise NotImplementedError

    def _observation(self, state: Any) -> np.ndarray:
        """The float64 observation the task's blocks and the sensors are written into (through
        ``observation_layout``), before :meth:`_finish`; the task's termination reads it."""
        obs = np.empty(self._observation_size, dtype=np.float64)
        self.task.write_observation(obs, self.observation_layout, state)
        return obs

    def _mechanism_limit(self, state: Any) -> str | None:
        """The name of the mechanism limit the step is past (stroke, joint stops, loop closure),
        asked once the task's own bounds hold; None for none."""
        return None

    def _mechanism_info(self, info: dict[str, Any], state: Any) -> None:
        """Add the mechanism's own ``info`` entries (its efforts) from the simulator ``state``."""

    def _finish(self, obs: np.ndarray, termination: str | None) -> np.ndarray:
        """The float32 observation from the float64 ``obs``, clipped to the space."""
        return np.clip(obs, self._obs_low, self._obs_high).astype(np.float32)

    def _observe(self, u: np.ndarray) -> Observation:
        """Observation and ``info`` after the last reset or step, ``u`` the normalised action
        applied; ``info`` holds ``time``, the reward terms, ``termination`` (None, or the name of
        the failure that ends the episode), the task's entries and the mechanism's."""
        task = self.task
        state = self._sense()
        obs = self._observation(state)
        termination = task.termination(state, obs, lambda: self._mechanism_limit(state))
        info = {
            "time": self.time,
            **task.reward_terms(state, u, termination),
            "termination": termination,
            **task.info(state),
        }
        self._mechanism_info(info, self.sim.state)
        return self._finish(obs, termination), info

    # ------------------------------------------------------------------ composition
    def _spaces(
        self, layout: Mapping[str, slice], bounds: Mapping[str, float], non_negative: tuple[str, ...] = ()
    ) -> None:
        """Set the observation mode, layout (a copy) and space, the six-channel action space,
        the render mode and ``_obs_low``/``_obs_high``, the space's bounds in float64 for clipping
        the float64 observation before it is cast (call before :meth:`_compose`)."""
        self.observation_mode, self.observation_layout = self.common.observation, dict(layout)
        self.observation_space = box = observation_box(layout, bounds, non_negative)
        self._obs_low, self._obs_high = box.low.astype(np.float64), box.high.astype(np.float64)
        self.action_space = spaces.Box(-1.0, 1.0, shape=(6,), dtype=np.float32)
        self.render_mode = self.common.render_mode

    def _compose(
        self, model: ModelT, sim: SimT, scenario: Scenario, channel: ActionChannel | None = None
    ) -> None:
        """Set the env's parts (after ``action_space``); ``metadata["render_fps"]`` follows the
        control rate. ``channel`` (None: the identity) delays and lags actions; it starts each
        episode at the env's ``hold_action()``."""
        self.model, self.sim, self.scenario = model, sim, scenario
        self._channel = None if channel is None or channel.identity else channel
        shape = self.action_space.shape
        assert shape is not None and len(shape) == 1, "SimEnv actions are one vector"
        self._action_size = shape[0]
        #: physics steps per control step (the model checks the ratio once, here)
        self.substeps: int = model.substeps
        self.metadata = {**type(self).metadata, "render_fps": round(1.0 / model.control_dt)}

    # ------------------------------------------------------------------ the loop
    @property
    def dt(self) -> float:
        """Control period, s."""
        return self.model.control_dt

    @property
    def _observation_size(self) -> int:
        shape = self.observation_space.shape
        assert shape is not None  # every env's observation is a Box
        return int(shape[0])

    @property
    def time(self) -> float:
        """Time since the last reset, ``step_count * control_dt``, s."""
        return self._steps * self.model.control_dt

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> Observation:
        check_open(self._closed, type(self).__name__)
        super().reset(seed=seed)
        known = reset_options(options, self.task.reset_option_names)
        self.task.begin_episode(known, self.np_random)
        self._begin_episode(known)
        self._steps = 0
        self._running = True
        if self._channel is not None:
            self._channel.reset(self.hold_action())
        return self._observe(np.zeros(self._action_size))

    def step(self, action: Any) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        check_open(self._closed, type(self).__name__)
        if not self._running:
            raise RuntimeError("call reset() before step()")
        u = normalized_action(action, self._action_size)
        if self._channel is not None:
            u = self._channel(u)
        disturbance = self.scenario.disturbance
        if disturbance is not None:
            disturbance.apply(self.sim, self.time)
        self.sim.step(u, self.substeps)
        self._steps += 1
        obs, info = self._observe(u)
        reward = 0.0
        for term in self.task.reward_names:
            reward += info[term]
        if self.render_mode == "human":
            self.render()
        return obs, float(reward), info["termination"] is not None, False, info

    def hold_action(self) -> np.ndarray:
        """The normalised action that holds the machine still at home (where a delayed or lagged
        action channel starts); zero unless the env says otherwise."""
        return np.zeros(self._action_size, dtype=np.float32)

    def render(self) -> np.ndarray | None:
        """The ``rgb_array`` image (uint8, H x W x 3); None otherwise. ``human`` draws in the
        PyBullet GUI opened at construction, which raises
        :class:`~stewart_gym.validation.DisplayError` where no display can be reached."""
        check_open(self._closed, type(self).__name__)
        if self.render_mode == "rgb_array":
            return self.sim.render_rgb()
        return None

    def close(self) -> None:
        self.sim.close()
        self._closed, self._running = True, False
