"""``stewart_gym/StewartMotionCueing-v0``: motion cueing for a driving simulator on the posture platform."""

from __future__ import annotations

from typing import Any, ClassVar

import numpy as np
from gymnasium.utils import EzPickle

from stewart_gym.actuators.force import IdealForceActuator
from stewart_gym.cueing_metrics import CUEING_TABLE_METRICS
from stewart_gym.envs.card import EnvCard
from stewart_gym.envs.checks import non_negative, positive
from stewart_gym.envs.doc_blocks import with_doc_blocks
from stewart_gym.envs.keywords import typed_keywords
from stewart_gym.envs.platform_env import PLATFORM_INFO_KEYS, PlatformEnv
from stewart_gym.envs.platform_parts import Platform
from stewart_gym.models.platform_model import StewartPlatformModel
from stewart_gym.models.rotations import tilted_rpy_of_rows
from stewart_gym.scenarios import platform_disturbance
from stewart_gym.sim.cueing_platform import CueingPlatformSim, OccupantHead, RateCommand
from stewart_gym.tasks.cueing import CUEING_INFO_KEYS, CUEING_REWARD_TERMS, CueingState, MotionCueingTask
from stewart_gym.tasks.cueing_frames import WORKSPACE
from stewart_gym.tasks.cueing_layout import CUEING_BOUNDS, cueing_layout
from stewart_gym.tasks.cueing_learning import cueing_learning
from stewart_gym.tasks.learning import LearningDeclaration
from stewart_gym.tasks.maneuvers import MANEUVERS, Maneuver
from stewart_gym.validation import ConfigurationError, one_of


@with_doc_blocks
class StewartMotionCueingEnv(PlatformEnv[StewartPlatformModel, CueingPlatformSim], EzPickle):
    """Motion cueing for a driving simulator: the policy is the motion-cueing algorithm.

    ## Description
    Seed 001's second subject (its chapter 5 is missing from our copy): the motion platform of a
    driving simulator must make its occupant *feel* a virtual vehicle's motion within a workspace
    of decimetres and degrees. Each episode drives one vehicle maneuver
    (:mod:`stewart_gym.tasks.maneuvers`). The platform is ``StewartPosture-v0``'s (150 kg, the
    6-6 motion-simulator layout, ideal force legs, PyBullet closed chain); the policy commands its
    pose, which the platform's own controller tracks (:mod:`stewart_gym.sim.cueing_platform`: a
    ``prefilter_bandwidth`` second-order command prefilter, then computed torque with a
    ``tracker_bandwidth`` PD on the nominal model, at the control rate). The simulator's specific
    force and angular velocity are taken at the occupant's head, ``head_height`` above the
    platform's centre of mass, from the *simulated* motion (the head's acceleration is the
    backward difference of its velocity over the control step), in the head frame, so that tilt is
    felt as acceleration. Vehicle and simulator signals pass through the same vestibular model
    (seed 001 §2.4, Table 2.1; :mod:`stewart_gym.models.vestibular`).

    Frames and signs are :mod:`stewart_gym.tasks.cueing_frames`': x forward, y left, z up,
    ``f = a - g`` (``(0, 0, +g₀)`` at rest).

    ## Action Space
    ``Box(-1, 1, (6,), float32)``: the commanded platform pose, normalised to the workspace box
    of :mod:`stewart_gym.tasks.cueing_frames` (±0.20, ±0.20, ±0.10 m; ±15°, ±15°, ±20° roll,
    pitch, yaw), displacement from the neutral pose in world axes and fixed-axis roll-pitch-yaw.
    NaN/inf or a wrong shape raises ``ValueError``; values beyond ±1 are clipped.

    With ``action="rates"`` (Scheidel et al. 2024's action design, for stable exploration) the
    action is instead the rate of change of the command: ``u[:3] · jerk_limit`` is the jerk of the
    commanded translation (m/s³), ``u[3:] · angular_acceleration_limit`` the angular acceleration
    of the commanded rotation (rad/s²), integrated per control step into the pose command
    (:class:`~stewart_gym.sim.cueing_platform.RateCommand`; a coordinate that reaches the box
    stops there; a step that would take a leg past 0.9 of its half stroke is not taken, the
    command's stroke guard; with ``rates_return_bandwidth`` > 0 the integrators leak back to
    neutral, a washout's return stage). The washout baselines command poses and drive the ``pose`` mode only.

    ## Observation Space
    ``42 + 6 k`` float32 values, ``k = preview_steps`` (42 by default), the layout in
    ``env.unwrapped.observation_layout``; at ``k = 0``:

    | index | quantity | unit |
    |---|---|---|
    | 0-2 | the vehicle's specific force less ``(0, 0, g₀)`` | m/s² |
    | 3-5 | the vehicle's angular velocity | rad/s |
    | 6-11 | perceived vehicle: vestibular output of its specific force, then angular velocity | m/s², rad/s |
    | 12-17 | perceived simulator: the same of the platform's motion at the head | m/s², rad/s |
    | 18-20 | platform displacement from neutral | m |
    | 21-23 | platform roll, pitch, yaw | rad |
    | 24-26 | platform velocity | m/s |
    | 27-29 | platform angular velocity | rad/s |
    | 30-35 | each leg's distance from mid-stroke over half the stroke (1: at an end) | - |
    | 36-41 | the normalised command applied last | - |

    With ``action="rates"`` a ``command_rates`` block of 9 values ends the observation: the
    command's acceleration (m/s²), velocity (m/s) and angular velocity (rad/s).
    With ``k > 0`` a ``preview`` block of ``6 k`` values follows index 5: the vehicle's specific
    force (less rest) and angular velocity at ``preview_dt, ..., k preview_dt`` ahead.

    ## Rewards
    ``r = reward_alive + reward_specific_force + reward_angular_velocity + reward_workspace +
    reward_command_rate`` with ``reward_alive = 1``, ``reward_specific_force = K(|e_f|; 1,
    0.17 m/s²)`` and ``reward_angular_velocity = K(|e_ω|; 0.2 rad/s, 3 °/s)`` on the *noticed*
    sensation error ``e``: perceived vehicle minus perceived simulator, each through the
    perception thresholds first (the dead zone ``sgn(y) max(|y| - threshold, 0)`` per channel,
    Table 2.1), so that a tilt perceived below the canal threshold costs nothing, as tilt
    coordination intends (the narrow kernels are the surge and canal thresholds),
    ``K(e; w, n) = 0.5 exp(-e/w) + 0.5 exp(-e/n)``,
    ``reward_workspace = -0.05 mean((pose / workspace)²)`` and ``reward_command_rate = -0.05
    min(1, mean((Δu / 0.1)²))``. Every step earns at least 0.9.

    ## Starting State
    The platform at rest at its neutral pose (home), the command prefilter at rest there, both
    vestibular filter banks at rest. ``reset`` option: ``maneuver`` (a name of
    :data:`~stewart_gym.tasks.maneuvers.MANEUVERS`, with its default sizes, or a ``Maneuver``).

    ## Episode End
    Terminated when a leg leaves its stroke (``"stroke_limit"``), the loop-closure gap exceeds
    ``gap_tolerance`` (``"loop_closure"``) or a value is non-finite (``"divergence"``).
    Truncated at 2000 steps (20 s, the maneuvers' default length; a shorter maneuver holds its last state).

    ## Scenarios
    ``nominal``; ``disturbance`` (``StewartPosture-v0``'s loads on the payload: a passenger's
    step load from 2 s to 5 s, a knock at 6 s, a yaw impulse at 8 s); ``uncertainty`` (the payload
    ``mass_error`` heavier: the inner controller's model stays nominal); ``noise`` (the platform's
    pose and twist in the observation noisy with ``pose_noise`` and ``twist_noise``).

    ## Evaluation protocols

    ``paper`` (``stewart-gym compare --protocol paper``): the task above, the same every episode
    (the seed draws only the sensor noise). ``benchmark`` (the default of ``compare``): each episode
    draws a maneuver of any kind, its acceleration, deceleration or offset 0.6-1.2 x its default
    (the random drive on a fresh seed) from the test distribution; training draws
    (``stewart-gym train --protocol benchmark``) sizes 0.4-1.4 x, from another random stream
    (:mod:`stewart_gym.protocols`, ranges in :mod:`stewart_gym.tasks.distributions`).

    {{SCENARIO_MAGNITUDES}}

    ## Arguments
    | parameter | type | default | description |
    |---|---|---|---|
    | ``maneuver`` | str or Maneuver | "braking_step" | the default maneuver (``MANEUVERS``) |
    | ``maneuver_kwargs`` | dict[str, Any] or None | None | keywords of the named default maneuver |
    | ``preview_steps`` | int | 0 | vehicle samples ahead in the observation |
    | ``preview_dt`` | float | 0.1 | spacing of the preview samples, s |
    | ``head_height`` | float | 0.8 | occupant's head above the platform's centre of mass, m |
    | ``prefilter_bandwidth`` | float | 30.0 | command prefilter ``ω_f``, rad/s |
    | ``tracker_bandwidth`` | float | 20.0 | inner pose controller's PD bandwidth, rad/s |
    | ``platform_mass`` | float | 150.0 | moving platform and payload, kg |
    | ``platform_inertia`` | tuple[float, float, float] | (13.0, 13.0, 11.0) | principal inertia, kg m² |
    | ``force_limit`` | float | 4000.0 | leg force limit, N |
    | ``stroke`` | tuple[float, float] | (0.8, 1.3) | shortest and longest leg, m |
    | ``solver_iterations`` | int | 50 | PyBullet constraint solver iterations |
    | ``gap_tolerance`` | float | 0.002 | loop-closure gap that ends the episode, m |
    | ``pose_noise`` | float | 0.0001 | ``noise``: platform offset (m) and angle (rad) sigma |
    | ``twist_noise`` | float | 0.002 | ``noise``: platform velocity (m/s) and rate (rad/s) sigma |
    | ``action`` | str | "pose" | "pose" or "rates" (the action section) |
    | ``jerk_limit`` | float | 10.0 | ``rates``: command jerk of ``u = 1``, m/s³ |
    | ``angular_acceleration_limit`` | float | 1.0 | ``rates``: angular acceleration of ``u = 1``, rad/s² |
    | ``rates_return_bandwidth`` | float | 0.0 | ``rates``: the integrators' leak to neutral, rad/s |
    | ``observation`` | str | "cueing" | the one observation mode |
    {{SHARED_ARGUMENTS}}
    | ``control_dt`` | float | 0.01 | control step, s |
    | ``physics_dt`` | float | 0.001 | physics step, s; divides ``control_dt`` |
    | ``mass_error`` | float | 0.1 | ``uncertainty``: payload this fraction heavier |
    | ``actuator_lag`` | float | 0.0 | robustness: action-channel command lag, s |

    ## Robustness keywords
    Those of every env (:mod:`stewart_gym.envs.perturbations`): ``mass_scale``, ``noise_scale``,
    ``disturbance_scale``, ``actuator_lag`` (a lag of the pose command) and ``control_delay``.

    ## Version History
    - v0: first release.
    """

    info_keys = ("time", *CUEING_REWARD_TERMS, "termination", *CUEING_INFO_KEYS, *PLATFORM_INFO_KEYS)
    #: failure-aware metrics (:mod:`stewart_gym.cueing_metrics`): a step a failed episode did not
    #: live counts at a 2 m/s² specific-force error, above the 1.64 m/s² RMS that the still platform
    #: leaves on the slalom, the most of any maneuver
    failure_bounds: ClassVar[dict[str, float]] = {"cueing_signals": 2.0}
    randomized_task_kwargs: ClassVar[dict[str, Any]] = {"maneuver": "random_drive"}
    card: ClassVar[EnvCard] = EnvCard(
        main_metric=(
            "rms_perceived_motion_error",
            "RMS perceived-motion error over both senses, in perception thresholds",
        ),
        table_metrics=CUEING_TABLE_METRICS,
        common_defaults={"observation": "cueing"},
        mode_keywords={"observation": ("cueing",), "action": ("pose", "rates")},
        # every value an agent trained on randomized tasks has seen (its training drives every
        # maneuver of the registry, stewart_gym.tasks.cueing_learning): an agent driving another
        # maneuver than its evaluation's is not off its training conditions
        task_keywords_trained_whole=("maneuver",),
    )
    #: the neutral pose command holds the platform still
    zero_action_is_stable = True
    task: MotionCueingTask

    @typed_keywords
    def __init__(
        self,
        maneuver: str | Maneuver = "braking_step",
        maneuver_kwargs: dict[str, Any] | None = None,
        preview_steps: int = 0,
        preview_dt: float = 0.1,
        head_height: float = 0.8,
        prefilter_bandwidth: float = 30.0,
        tracker_bandwidth: float = 20.0,
        platform_mass: float = 150.0,
        platform_inertia: tuple[float, float, float] = (13.0, 13.0, 11.0),
        force_limit: float = 4000.0,
        stroke: tuple[float, float] = (0.8, 1.3),
        solver_iterations: int = 50,
        gap_tolerance: float = 0.002,
        pose_noise: float = 1e-4,
        twist_noise: float = 2e-3,
        action: str = "pose",
        jerk_limit: float = 10.0,
        angular_acceleration_limit: float = 1.0,
        rates_return_bandwidth: float = 0.0,
        **common: Any,
    ) -> None:
        shared = self._take_keywords(locals())
        one_of("observation", shared.observation, self.card.mode_keywords["observation"])
        one_of("action", action, self.card.mode_keywords["action"])
        #: what the action is: the normalised pose ("pose") or its rates of change ("rates")
        self.action_mode = action
        if isinstance(maneuver, str) and maneuver not in MANEUVERS:
            raise ConfigurationError(f"maneuver must be one of {', '.join(MANEUVERS)}, got {maneuver!r}")
        if not (float(preview_steps).is_integer() and preview_steps >= 0):
            raise ConfigurationError(f"preview_steps must be an integer >= 0, got {preview_steps!r}")
        preview_steps = int(preview_steps)
        arguments = locals()
        for name in ("pose_noise", "twist_noise", "head_height", "rates_return_bandwidth"):
            non_negative(name, arguments[name])
        for name in ("preview_dt", "jerk_limit", "angular_acceleration_limit"):
            positive(name, arguments[name])
        platform = Platform(platform_mass, platform_inertia, stroke, solver_iterations, gap_tolerance)
        model = platform.rigid_model(force_limit, shared)
        self._spaces(cueing_layout(preview_steps, action == "rates"), CUEING_BOUNDS, ("stroke_use",))
        self.gap_tolerance = platform.gap_tolerance
        self._head = OccupantHead(head_height, shared.control_dt, model.gravity)
        self.task = MotionCueingTask(
            shared.control_dt, maneuver, maneuver_kwargs, preview_steps, preview_dt, self.failure_bounds
        )
        noise = (
            ("platform_offset", pose_noise, 3),
            ("platform_rpy", pose_noise, 3),
            ("platform_velocity", twist_noise, 3),
            ("platform_angular_velocity", twist_noise, 3),
        )
        chosen, truth = self._platform_scenario(platform_disturbance(platform.mass * model.gravity), noise)
        rates = None
        if action == "rates":
            limits = (jerk_limit, angular_acceleration_limit)
            rates = RateCommand(shared.control_dt, *limits, WORKSPACE, rates_return_bandwidth)
        sim = CueingPlatformSim(
            model,
            IdealForceActuator(force_limit, 0.0),
            workspace=WORKSPACE,
            prefilter_bandwidth=prefilter_bandwidth,
            tracker_bandwidth=tracker_bandwidth,
            rates=rates,
            **self._sim_keywords(model, truth, platform.solver_iterations),
        )
        self._compose(model, sim, chosen, shared.perturbations.action_channel(model.control_dt))
        self._previous_command = np.zeros(6)

    # ------------------------------------------------------------------ hooks
    def _begin_episode(self, options: dict[str, Any]) -> None:
        model = self.model
        self.sim.reset(model.home_position, np.eye(3), None, None)
        self.sim.reset_actuator(model.gravity_leg_forces(model.home_position, np.eye(3)))
        self.sim.reset_tracking(np.zeros(6))
        self._head.reset()
        self._previous_command = np.zeros(6)

    def _sense(self) -> CueingState:
        state, advance = self.sim.state, self._steps > 0
        head = self._head.motion(state, advance)
        offset = state.position - self.model.home_position
        rpy = np.array(tilted_rpy_of_rows(state.floats[3:12]))  # the rotation's rows
        velocity, angular_velocity = state.velocity, state.angular_velocity
        if self.scenario.noise is not None:
            draws = self.scenario.noise.draw(self.np_random)
            offset, rpy = offset + draws["platform_offset"], rpy + draws["platform_rpy"]
            velocity = velocity + draws["platform_velocity"]
            angular_velocity = angular_velocity + draws["platform_angular_velocity"]
        stroke_use = np.array(self.model.stroke_use_of_floats(state.drive_positions.tolist()))
        self._gap = self.sim.largest_loop_closure_gap()
        command, previous = self.sim.last_normalized, self._previous_command  # made anew every step
        self._previous_command = command
        rates = None if self.sim.rates is None else self.sim.rates.state()
        pose = (offset, rpy, velocity, angular_velocity)
        return self.task.state_at(self.time, head, pose, stroke_use, command, previous, advance, rates)

    def _mechanism_limit(self, state: Any) -> str | None:
        gap = "loop_closure" if self._gap > self.gap_tolerance else None
        return self._stroke_limit() or gap

    def _mechanism_info(self, info: dict[str, Any], state: Any) -> None:
        info["leg_forces"] = state.efforts.copy()
        info["loop_closure_gap"] = self._gap

    def learning_declaration(self) -> LearningDeclaration:
        """What a learner sees (:mod:`stewart_gym.tasks.cueing_learning`)."""
        return cueing_learning(self.observation_layout, self.observation_mode)
