"""``stewart_gym/Puma560Tracking-v0``: joint regulation and tracking with a torque-driven PUMA 560."""

from __future__ import annotations

import math
from typing import Any, ClassVar

import numpy as np
from gymnasium import spaces
from gymnasium.utils import EzPickle

from stewart_gym.envs.base import SimEnv, constructor_keywords
from stewart_gym.envs.checks import non_negative, one_of, positive
from stewart_gym.envs.keywords import typed_keywords
from stewart_gym.envs.perturbations import Perturbations
from stewart_gym.models.puma560 import TORQUE_LIMITS, Puma560Model
from stewart_gym.scenarios import (
    JointTorqueDisturbance,
    LinkMassError,
    SensorNoise,
    check_scenario,
    select_scenario,
)
from stewart_gym.sim.puma_sim import Puma560Sim
from stewart_gym.tasks.joint_references import (
    JOINT_REFERENCE_NAMES,
    JointReference,
    SetPoint,
    make_joint_reference,
)
from stewart_gym.tasks.layout import observation_box
from stewart_gym.tasks.rewards import ALIVE_BONUS, two_kernel
from stewart_gym.validation import ConfigurationError

_REFERENCE_BLOCK = {
    "reference_positions": slice(12, 18),
    "reference_velocities": slice(18, 24),
    "reference_accelerations": slice(24, 30),
    "position_error": slice(30, 36),
    "velocity_error": slice(36, 42),
}
STATE_LAYOUT: dict[str, slice] = {"positions": slice(0, 6), "velocities": slice(6, 12), **_REFERENCE_BLOCK}
POSITIONS_LAYOUT: dict[str, slice] = {
    "positions": slice(0, 6),
    "reference_positions": slice(6, 12),
    "reference_velocities": slice(12, 18),
    "reference_accelerations": slice(18, 24),
    "position_error": slice(24, 30),
}
_BOUNDS = {
    "positions": 5.0,
    "velocities": 20.0,
    "reference_positions": 5.0,
    "reference_velocities": 10.0,
    "reference_accelerations": 100.0,
    "position_error": 10.0,
    "velocity_error": 30.0,
}
#: Observation modes: full measured state, or encoders only (output feedback).
OBSERVATION_MODES = ("state", "positions")
#: The ``disturbance`` scenario: joint torques (N m) as (start s, duration s, torques).
DISTURBANCE_EVENTS: tuple[tuple[float, float, tuple[float, ...]], ...] = (
    (1.5, 1.0, (4.0, 8.0, 4.0, 0.3, 0.3, 0.3)),  # a load step, about 8 % of the arm's limits
    (3.0, 0.02, (30.0, 50.0, 25.0, 3.0, 3.0, 3.0)),  # a knock: 20 ms impulse
)
_LIMIT_MARGIN = 0.01  # rad: closer than this to a joint stop ends the episode


def disturbance_torques(t: float) -> np.ndarray:
    """Total ``disturbance``-scenario joint torque at time ``t``, N m."""
    total = np.zeros(6)
    for start, duration, torques in DISTURBANCE_EVENTS:
        if start <= t < start + duration:
            total += torques
    return total


class Puma560TrackingEnv(SimEnv, EzPickle):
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

    ## Arguments
    ``reference`` ("regulation"; or "quintic", "sine", "random"), ``scenario`` ("nominal",
    "disturbance": joint torque step 1.5-2.5 s of (4, 8, 4, 0.3, 0.3, 0.3) N m and a 20 ms knock of
    (30, 50, 25, 3, 3, 3) N m at 3 s; "uncertainty": true link 2-6 masses and inertias off by
    (+, -, +, -, +) ``mass_error`` and a ``payload_mass`` kg point payload 0.05 m out on the
    flange; "noise"), ``observation`` ("state", "positions"), ``control_dt`` (0.01 s),
    ``physics_dt`` (0.001 s, must divide control_dt), ``mass_error`` (0.10), ``payload_mass``
    (1.0 kg), ``position_noise`` (1e-3 rad), ``velocity_noise`` (None: √2·position_noise/control_dt),
    ``max_joint_velocity`` (10 rad/s), ``max_joint_error`` (1 rad), ``render_mode``.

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
    """

    env_name = "Puma560Tracking-v0"
    #: the failure-aware metric a robustness sweep reports (and its label)
    main_metric: ClassVar[tuple[str, str]] = ("rmse_joint_mrad", "joint RMSE, mrad")
    reset_option_names = ("reference", "initial_position", "initial_velocity")
    reward_terms = ("reward_alive", "reward_tracking", "reward_effort")
    #: constructor keywords that make every episode a seeded random task (used for training)
    randomized_task_kwargs: ClassVar[dict[str, Any]] = {"reference": "random"}
    table_metrics: tuple[str, ...] = (
        "rmse_joint_mrad",
        "max_joint_error_mrad",
        "rmse_q1_mrad",
        "rmse_q2_mrad",
        "rmse_q3_mrad",
        "rms_torque_nm",
        "peak_torque_nm",
        "failure_rate",
        "return",
    )

    @typed_keywords
    def __init__(
        self,
        reference: str | JointReference = "regulation",
        scenario: str = "nominal",
        observation: str = "state",
        control_dt: float = 0.01,
        physics_dt: float = 0.001,
        mass_error: float = 0.10,
        payload_mass: float = 1.0,
        position_noise: float = 1e-3,
        velocity_noise: float | None = None,
        max_joint_velocity: float = 10.0,
        max_joint_error: float = 1.0,
        render_mode: str | None = None,
        mass_scale: float = 1.0,
        noise_scale: float | None = None,
        disturbance_scale: float | None = None,
        actuator_lag: float = 0.0,
        control_delay: int = 0,
    ) -> None:
        EzPickle.__init__(self, **constructor_keywords(locals()))
        check_scenario(scenario)
        if observation not in OBSERVATION_MODES:
            raise ConfigurationError(
                f"observation must be one of {', '.join(OBSERVATION_MODES)}; got {observation!r}"
            )
        one_of("render_mode", render_mode, (None, "rgb_array", "human"))
        if isinstance(reference, str) and reference not in JOINT_REFERENCE_NAMES:
            raise ConfigurationError(
                f"reference must be one of {', '.join(JOINT_REFERENCE_NAMES)}; got {reference!r}"
            )
        if velocity_noise is None:
            velocity_noise = math.sqrt(2.0) * position_noise / control_dt if control_dt > 0 else 0.0
        for name, value, low in (
            ("mass_error", mass_error, -0.9),
            ("payload_mass", payload_mass, 0.0),
            ("position_noise", position_noise, 0.0),
            ("velocity_noise", velocity_noise, 0.0),
        ):
            non_negative(name, value, low)
        positive("max_joint_velocity", max_joint_velocity)
        positive("max_joint_error", max_joint_error)
        perturbations = Perturbations(mass_scale, noise_scale, disturbance_scale, actuator_lag, control_delay)
        model = Puma560Model(control_dt=control_dt, physics_dt=physics_dt)
        self.observation_mode = observation
        self.observation_layout = STATE_LAYOUT if self.observation_mode == "state" else POSITIONS_LAYOUT
        self.observation_space = observation_box(self.observation_layout, _BOUNDS)
        self.action_space = spaces.Box(-1.0, 1.0, shape=(6,), dtype=np.float32)
        self.render_mode = render_mode
        self.position_noise = float(position_noise)  # the sensors' standard deviations (baselines
        self.velocity_noise = float(velocity_noise)  # size their filters from them)
        self.max_joint_velocity = float(max_joint_velocity)
        self.max_joint_error = float(max_joint_error)
        self._default_reference = reference
        chosen = select_scenario(
            scenario,
            disturbance=JointTorqueDisturbance(disturbance_torques),
            truth=LinkMassError(mass_error, payload_mass, scale=perturbations.mass_scale),
            noise=SensorNoise((("positions", position_noise, 6), ("velocities", velocity_noise, 6))),
            **perturbations.scenario_levels(),
        )
        truth = chosen.truth
        if truth is None and perturbations.mass_scale != 1.0:  # the nominal arm, scaled, no payload
            truth = LinkMassError(0.0, 0.0, scale=perturbations.mass_scale)
        urdf = None if truth is None else truth.urdf()
        sim = Puma560Sim(model, urdf, gui=render_mode == "human")
        self._compose(model, sim, chosen, perturbations.action_channel(model.control_dt))
        self._limit = model.torque_limit
        #: info key -> the error norm at which an episode terminates (failure-aware metrics)
        self.failure_bounds = {"joint_error": self.max_joint_error}
        self._low = model.joint_limits[:, 0] + _LIMIT_MARGIN
        self._high = model.joint_limits[:, 1] - _LIMIT_MARGIN
        self._obs_low = self.observation_space.low
        self._obs_high = self.observation_space.high
        self.reference: JointReference | None = None

    # ------------------------------------------------------------------ SimEnv hooks
    def _begin_episode(self, options: dict[str, Any]) -> None:
        reference = options.get("reference", self._default_reference)
        home = self.model.home_position
        if isinstance(reference, JointReference):
            self.reference = reference
        elif isinstance(reference, str) and reference in JOINT_REFERENCE_NAMES:
            self.reference = make_joint_reference(reference, home, self.model.joint_limits, self.np_random)
        else:
            raise ConfigurationError(
                f"reference must be one of {', '.join(JOINT_REFERENCE_NAMES)}; got {reference!r}"
            )
        q_d, qd_d, _ = self.reference.evaluate(0.0)
        default_q, default_qd = (home, np.zeros(6)) if isinstance(self.reference, SetPoint) else (q_d, qd_d)
        q = self._option(options, "initial_position", default_q)
        qd = self._option(options, "initial_velocity", default_qd)
        if np.any(q <= self._low) or np.any(q >= self._high):
            raise ConfigurationError(f"initial_position {np.round(q, 4)} is outside the joint limits")
        if np.any(np.abs(qd) > self.max_joint_velocity):
            raise ConfigurationError(
                f"initial_velocity {qd} exceeds max_joint_velocity {self.max_joint_velocity}"
            )
        self.sim.reset(q, qd)

    @staticmethod
    def _option(options: dict[str, Any], name: str, default: np.ndarray) -> np.ndarray:
        if name not in options:
            return np.array(default, dtype=float)
        value = np.asarray(options[name], dtype=float)
        if value.shape != (6,) or not np.all(np.isfinite(value)):
            raise ConfigurationError(f"{name} must be 6 finite values, got {options[name]!r}")
        return value.copy()

    def _advance(self, u: np.ndarray) -> None:
        self.sim.step(u * self._limit, self.substeps)

    def hold_action(self) -> np.ndarray:
        """The normalised action that holds the nominal arm still at qz against gravity (benchmarks)."""
        return (self.model.gravity_torques(self.model.home_position) / self._limit).astype(np.float32)

    # ------------------------------------------------------------------ internals
    def _observe(self, u: np.ndarray) -> tuple[np.ndarray, dict[str, Any]]:
        assert self.reference is not None
        q_d, qd_d, qdd_d = self.reference.evaluate(self.time)
        state = self.sim.state
        q, qd = state.joint_positions, state.joint_velocities
        q_meas, qd_meas = q, qd
        if self.scenario.noise is not None:
            noise = self.scenario.noise.draw(self.np_random)
            q_meas = q + noise["positions"]
            qd_meas = qd + noise["velocities"]
        layout = self.observation_layout
        obs = np.empty(self._observation_size, dtype=np.float64)
        obs[layout["positions"]] = q_meas
        obs[layout["reference_positions"]] = q_d
        obs[layout["reference_velocities"]] = qd_d
        obs[layout["reference_accelerations"]] = qdd_d
        obs[layout["position_error"]] = q_d - q_meas
        if self.observation_mode == "state":
            obs[layout["velocities"]] = qd_meas
            obs[layout["velocity_error"]] = qd_d - qd_meas
        error = q - q_d
        error_norm = math.sqrt(float(error @ error))
        termination = None
        if not (
            math.isfinite(float(obs.sum())) and math.isfinite(error_norm) and math.isfinite(float(qd.sum()))
        ):
            termination = "divergence"
        elif (
            float(np.abs(qd).max()) > self.max_joint_velocity
            or float(np.abs(error).max()) > self.max_joint_error
        ):
            termination = "divergence"
        elif np.any(q <= self._low) or np.any(q >= self._high):
            termination = "joint_limit"
        obs = np.clip(obs, self._obs_low, self._obs_high).astype(np.float32)
        info = {
            "time": self.time,
            "reward_alive": ALIVE_BONUS,
            "reward_tracking": two_kernel(error_norm, 0.5, 0.02),
            "reward_effort": -0.05 * float(u @ u) / 6.0,
            "termination": termination,
            "joint_error": error,
            "joint_torques": u * self._limit,
            "joint_positions": q.copy(),
            "joint_velocities": qd.copy(),
            "measured_positions": np.array(q_meas, dtype=float),
            "reference_positions": q_d,
            "reference_velocities": qd_d,
        }
        return obs, info


__all__ = ["DISTURBANCE_EVENTS", "TORQUE_LIMITS", "Puma560TrackingEnv", "disturbance_torques"]
