"""``stewart_gym/Puma560Tracking-v0``: joint regulation and tracking with a torque-driven PUMA 560."""

from __future__ import annotations

from dataclasses import replace
from typing import Any, ClassVar

import numpy as np
from gymnasium.utils import EzPickle

from stewart_gym.envs.card import EnvCard
from stewart_gym.envs.checks import one_of, positive
from stewart_gym.envs.doc_blocks import with_doc_blocks
from stewart_gym.envs.joint_env import JointTrackingEnv
from stewart_gym.envs.keywords import typed_keywords
from stewart_gym.models.puma560 import TORQUE_LIMITS, Puma560Model
from stewart_gym.scenarios.puma import (
    DISTURBANCE_EVENTS,
    disturbance_torques,
    puma_scenario,
    scenario_keywords,
)
from stewart_gym.sim.puma_sim import Puma560Sim
from stewart_gym.tasks.joint_layouts import JOINT_BOUNDS, JOINT_LAYOUTS
from stewart_gym.tasks.joint_learning import joint_learning
from stewart_gym.tasks.joint_references import JointReference
from stewart_gym.tasks.joint_tracking import JointState, JointTrackingTask, check_reference
from stewart_gym.tasks.learning import LearningDeclaration
from stewart_gym.validation import ConfigurationError

_LIMIT_MARGIN = 0.01  # rad: closer than this to a joint stop ends the episode


@with_doc_blocks
class Puma560TrackingEnv(JointTrackingEnv[Puma560Model, Puma560Sim], EzPickle):
    """Joint regulation and tracking with a PUMA 560 driven by its six joint torques (seed 004).

    ## Description
    The PUMA 560 of Corke & Armstrong-Hélouvry (1994), standard DH with q = 0 at ``qz``, simulated
    in PyBullet from the shipped URDF (``stewart_gym.assets.puma560_urdf()``), with the motors'
    reflected inertia (armature G²·Jm, emulated exactly every physics step) and viscous + Coulomb
    joint friction (with stiction). The arm must reach a set point (seed 004 Table 2: θ1 = θ2 =
    θ3 = 0.5 rad from qz) or follow a joint trajectory. ``env.unwrapped.model`` is the nominal
    :class:`~stewart_gym.models.puma560.Puma560Model` (M(q), bias, gravity, friction, armature).

    ## Action Space
    ``Box(-1, 1, (6,), float32)``: joint torques; ``u_i = ±1`` is ``±`` the limit
    (56, 97, 52, 10, 10, 10) N m. Out-of-range actions are clipped; NaN/inf or a wrong shape
    raises ``ValueError``.

    ## Observation Space
    ``observation="state"`` (default), 42 float32 values:

    | index | quantity | unit | bound |
    |---|---|---|---|
    | 0-5 | measured joint angles q | rad | ±5 |
    | 6-11 | measured joint rates q̇ | rad/s | ±20 |
    | 12-17 | reference q_d | rad | ±5 |
    | 18-23 | reference rates q̇_d | rad/s | ±10 |
    | 24-29 | reference accelerations q̈_d | rad/s² | ±100 |
    | 30-35 | position error q_d - q (measured) | rad | ±10 |
    | 36-41 | velocity error q̇_d - q̇ (measured) | rad/s | ±30 |

    ``observation="positions"`` (encoders only, output feedback),
    30 values: q, then q_d, q̇_d, q̈_d and q_d - q. The layout is ``env.unwrapped.observation_layout``.
    In the ``noise`` scenario the angles carry Gaussian noise of ``position_noise`` rad and the rates
    of ``velocity_noise`` rad/s (default √2·position_noise/control_dt, the noise of a rate
    differenced from two encoder readings one control step apart).

    ## Rewards
    ``r = reward_alive + reward_tracking + reward_effort``, each term in ``info``
    (:mod:`stewart_gym.tasks.rewards`): ``reward_alive = 1``,
    ``reward_tracking = K(|q - q_d|; 0.5 rad, 0.02 rad)`` with ``K(e; w, n) = 0.5 exp(-e/w) +
    0.5 exp(-e/n)`` (true angles; the wide kernel still has a slope at the 0.87 rad start of the
    set-point task) and ``reward_effort = -0.05 mean(u²)``. Every step earns at least 0.95, so
    ending an episode early always lowers the return (in the first release a falling arm out-scored
    ``pd_gravity``).

    ## Starting State
    At rest at qz for a set point (``regulation``); at the reference's state at t = 0 otherwise
    (qz for ``quintic``, a seeded random pose within 0.3 rad of qz for ``random``).
    ``reset(options=...)`` accepts ``reference`` (a name or a ``JointReference``),
    ``initial_position`` (6 joint angles, rad) and ``initial_velocity`` (6 rates, rad/s).

    ## Episode End
    Terminated, with ``info["termination"]``, when a joint comes within 0.01 rad of its stop
    (``"joint_limit"``), or a joint rate exceeds ``max_joint_velocity``, a joint error exceeds
    ``max_joint_error`` or a value is non-finite (``"divergence"``). Truncated by the registered
    ``max_episode_steps`` (500 steps, 5 s).

    ## Evaluation protocols

    ``paper`` (``stewart-gym compare --protocol paper``): the task above, the same every episode
    (the seed draws only the sensor noise). ``benchmark`` (the default of ``compare``): each episode
    draws a joint trajectory: a random quintic move (span 0.3-0.8 rad) or multi-joint sines (0.5-1 x
    the default amplitudes, 0.7-1.4 x its frequencies) from the test distribution; training draws
    (``stewart-gym train --protocol benchmark``) wider spans and sizes from another random stream
    (:mod:`stewart_gym.protocols`, ranges in :mod:`stewart_gym.tasks.distributions`).

    {{SCENARIO_MAGNITUDES}}

    ## Arguments
    | parameter | type | default | description |
    |---|---|---|---|
    | ``reference`` | str or JointReference | "regulation" | regulation, quintic, sine or random |
    | ``payload_mass`` | float | 1.0 | ``uncertainty``: point payload 0.05 m out on the flange, kg |
    | ``position_noise`` | float | 0.001 | ``noise``: joint angle sigma, rad |
    | ``velocity_noise`` | float or None | None | ``noise``: joint rate sigma, rad/s (None: see below) |
    | ``max_joint_velocity`` | float | 10.0 | joint rate that ends the episode, rad/s |
    | ``max_joint_error`` | float | 1.0 | joint tracking error that ends the episode, rad |
    | ``observation`` | str | "state" | "state" or "positions" |
    | ``scenario`` | str | "nominal" | "nominal", "disturbance", "uncertainty" or "noise" (below) |
    | ``control_dt`` | float | 0.01 | control step, s |
    | ``physics_dt`` | float | 0.001 | physics step, s; divides ``control_dt`` |
    | ``mass_error`` | float | 0.1 | ``uncertainty``: fraction the link 2-6 masses and inertias are off |
    {{ROBUSTNESS_TABLE_ARGUMENTS}}

    Scenarios: "disturbance" is a joint torque step 1.5-2.5 s of (4, 8, 4, 0.3, 0.3, 0.3) N m and a
    20 ms knock of (30, 50, 25, 3, 3, 3) N m at 3 s; "uncertainty" makes the true link 2-6 masses and
    inertias off by (+, -, +, -, +) ``mass_error`` and adds the ``payload_mass`` point payload.
    ``velocity_noise`` None means √2·position_noise/control_dt.

    ## Robustness keywords
    Swept by ``stewart-gym robustness`` (:mod:`stewart_gym.envs.perturbations`); every default
    leaves the env as it was. The reward's effort term and the reported efforts are those of the
    applied (delayed, lagged) action.

    | keyword | default | unit | effect |
    |---|---|---|---|
    | ``mass_scale`` | 1 | × nominal | simulated link and payload mass and inertia (× ``uncertainty``) |
    | ``noise_scale`` | None | × ``noise`` sigmas | sensor noise in any scenario (None: scenario's) |
    | ``disturbance_scale`` | None | × ``disturbance`` loads | the loads in any scenario (None: scenario's) |
    | ``actuator_lag`` | 0 | s | first-order lag on the command (:mod:`~stewart_gym.envs.action_channel`) |
    | ``control_delay`` | 0 | control steps | the action applied is the one sent that many steps before |

    ## Version History
    - v0: first release.
    - v0 (learning update): reward with an alive bonus and a wide + narrow kernel (was
      ``exp(-|e|/0.02 rad) - 0.05 mean(u²)``, about e^-43 at the start); ``failure_bounds``
      published for failure-aware metrics. Physics, observations and actions unchanged.
    - v0 (recomposition): the episode clock is ``step_count * control_dt`` (it was a running sum that
      drifted, t = 5.9999999999999 after 600 steps, so an event due at 6 s fired one step late); only the
      ``disturbance`` figures move, by under 2 %. ``metadata["render_fps"]`` follows the control rate (100
      for the default 10 ms); bad keywords and options raise ``ConfigurationError`` (a ``ValueError``).
    - v0 (robustness): the robustness keywords above (``mass_scale``, ``noise_scale``,
      ``disturbance_scale``, ``actuator_lag``, ``control_delay``); at their defaults no figure moves.
    - v0 (info vocabulary): the info keys of :mod:`stewart_gym.info_keys` (``measured_positions``,
      ``reference_positions``, ``reference_velocities`` are now ``measured_joint_positions``,
      ``reference_joint_positions``, ``reference_joint_velocities``); observation blocks unchanged.
    - v0 (standard gravity): g = 9.80665 m/s², the package's one gravity (was 9.81); the figures
      move in their last printed digit at most.
    """

    info_keys: ClassVar[tuple[str, ...]] = (
        *JointTrackingEnv.info_keys,
        "joint_torques",
        "joint_positions",
        "joint_velocities",
    )

    card: ClassVar[EnvCard] = replace(
        JointTrackingEnv.card,
        common_defaults={"observation": "state"},
        mode_keywords={"observation": tuple(JOINT_LAYOUTS)},
    )

    @typed_keywords
    def __init__(
        self,
        reference: str | JointReference = "regulation",
        payload_mass: float = 1.0,
        position_noise: float = 1e-3,
        velocity_noise: float | None = None,
        max_joint_velocity: float = 10.0,
        max_joint_error: float = 1.0,
        **common: Any,
    ) -> None:
        shared = self._take_keywords(locals())
        one_of("observation", shared.observation, self.card.mode_keywords["observation"])
        check_reference(reference)
        velocity_noise = scenario_keywords(
            shared.mass_error, payload_mass, position_noise, velocity_noise, shared.control_dt
        )
        positive("max_joint_velocity", max_joint_velocity)
        positive("max_joint_error", max_joint_error)
        model = Puma560Model(control_dt=shared.control_dt, physics_dt=shared.physics_dt)
        self._spaces(JOINT_LAYOUTS[shared.observation], JOINT_BOUNDS)
        self.position_noise = float(position_noise)  # the sensors' standard deviations (baselines
        self.velocity_noise = float(velocity_noise)  # size their filters from them)
        self.max_joint_velocity = float(max_joint_velocity)
        self.max_joint_error = float(max_joint_error)
        self.task = JointTrackingTask(
            model.home_position,
            model.joint_limits,
            self.max_joint_error,
            self.max_joint_velocity,
            default_reference=reference,
        )
        chosen, urdf = puma_scenario(shared, payload_mass, position_noise, velocity_noise)
        sim = Puma560Sim(model, urdf, gui=shared.render_mode == "human")
        self._compose(model, sim, chosen, shared.perturbations.action_channel(model.control_dt))
        self.failure_bounds = self.task.failure_bounds
        self._low = model.joint_limits[:, 0] + _LIMIT_MARGIN
        self._high = model.joint_limits[:, 1] - _LIMIT_MARGIN

    # ------------------------------------------------------------------ SimEnv hooks
    def _begin_episode(self, options: dict[str, Any]) -> None:
        q, qd = self.task.initial_state(options)
        if np.any(q <= self._low) or np.any(q >= self._high):
            raise ConfigurationError(f"initial_position {np.round(q, 4)} is outside the joint limits")
        if np.any(np.abs(qd) > self.max_joint_velocity):
            raise ConfigurationError(
                f"initial_velocity {qd} exceeds max_joint_velocity {self.max_joint_velocity}"
            )
        self.sim.reset(q, qd)

    def hold_action(self) -> np.ndarray:
        """The normalised action that holds the nominal arm still at qz against gravity (benchmarks)."""
        torques = self.model.gravity_torques(self.model.home_position)
        return (torques / self.model.torque_limit).astype(np.float32)

    def learning_declaration(self) -> LearningDeclaration:
        """What a learner sees (:mod:`stewart_gym.tasks.joint_learning`) in this observation
        mode, with the gravity torques of the measured angles as the prior."""
        return joint_learning(self.model, self.observation_layout, self.observation_mode)

    # ------------------------------------------------------------------ sensors and limits
    def _sense(self) -> JointState:
        state = self.sim.state
        q, qd = state.joint_positions, state.joint_velocities
        q_meas, qd_meas = q, qd
        if self.scenario.noise is not None:
            noise = self.scenario.noise.draw(self.np_random)
            q_meas, qd_meas = q + noise["positions"], qd + noise["velocities"]
        return self.task.state_at(self.time, q, qd, q_meas, qd_meas)

    def _mechanism_limit(self, state: JointState) -> str | None:
        q = state.positions
        return "joint_limit" if np.any(q <= self._low) or np.any(q >= self._high) else None

    def _mechanism_info(self, info: dict[str, Any], state: Any) -> None:
        info["joint_torques"] = state.joint_torques.copy()
        info["joint_positions"] = state.joint_positions.copy()
        info["joint_velocities"] = state.joint_velocities.copy()


__all__ = ["DISTURBANCE_EVENTS", "TORQUE_LIMITS", "Puma560TrackingEnv", "disturbance_torques"]
