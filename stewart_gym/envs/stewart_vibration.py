"""``stewart_gym/StewartVibration-v0``: active vibration isolation with a hexapod on a shaking base."""

from __future__ import annotations

import math
from dataclasses import replace
from typing import Any, ClassVar

import numpy as np
from gymnasium import spaces
from gymnasium.utils import EzPickle

from stewart_gym.envs.base import SimEnv, constructor_keywords
from stewart_gym.envs.checks import (
    common_keywords,
    non_negative,
    one_of,
    positive,
    vector_option,
)
from stewart_gym.envs.keywords import typed_keywords
from stewart_gym.envs.perturbations import Perturbations
from stewart_gym.models.isolator import IsolatorModel
from stewart_gym.models.rotations import matrix_to_rpy, rpy_to_matrix
from stewart_gym.scenarios import (
    MassScale,
    SensorNoise,
    WrenchDisturbance,
    WrenchEvent,
    WrenchSchedule,
    check_scenario,
    select_scenario,
)
from stewart_gym.sim.isolator_sim import IsolatorSim
from stewart_gym.tasks.excitation import AXIS_NAMES, EXCITATION_NAMES, BaseExcitation, make_excitation
from stewart_gym.tasks.layout import observation_box
from stewart_gym.tasks.rewards import ALIVE_BONUS, two_kernel
from stewart_gym.validation import ConfigurationError

_BOUNDS = {
    "leg_forces": 5000.0,
    "payload_acceleration": 2000.0,
    "payload_angular_velocity": 100.0,
    "leg_deformations": 0.05,
}
_LAYOUTS = {
    "forces": {
        "leg_forces": slice(0, 6),
        "payload_acceleration": slice(6, 9),
        "payload_angular_velocity": slice(9, 12),
    },
}
_LAYOUTS["forces_deformations"] = {**_LAYOUTS["forces"], "leg_deformations": slice(12, 18)}
_OPTION_LIMITS = {
    "initial_position": 0.005,
    "initial_rpy": 0.05,
    "initial_velocity": 1.0,
    "initial_angular_velocity": 10.0,
}


def payload_pulses(weight: float) -> WrenchSchedule:
    """``disturbance`` scenario: force pulses on the payload, scaled by its weight W: 2 W up for
    5 ms at 0.1 s, 1 W along x for 5 ms at 0.25 s, 0.05 W m about z for 10 ms at 0.35 s."""
    return WrenchSchedule(
        (
            WrenchEvent(0.1, 0.005, (0.0, 0.0, 2.0 * weight), (0.0, 0.0, 0.0)),
            WrenchEvent(0.25, 0.005, (weight, 0.0, 0.0), (0.0, 0.0, 0.0)),
            WrenchEvent(0.35, 0.01, (0.0, 0.0, 0.0), (0.0, 0.0, 0.05 * weight)),
        )
    )


class StewartVibrationEnv(SimEnv, EzPickle):
    """Active vibration isolation of a payload on a hexapod whose base shakes (seed 003).

    ## Description
    The parametric isolator of seed 003 (joint radii 0.18 / 0.17 m, height 0.12 m, pair angles
    0.3 / 0.5 rad read as full separations, :meth:`StewartGeometry.seed003_isolator`) carries a
    15.4 kg payload on six legs. Each leg is a spring (1e5 N/m) and a structural damper (2 % of
    critical on the plunge mode) in parallel with a force actuator, with a collocated force sensor;
    spherical joints at both ends, the leg's axial spin locked. The 1000 kg base follows a
    prescribed acceleration (the excitation); the controller must keep the payload still. Passive
    modes (linear model, ``env.unwrapped.model.modes()``): bending 15.13 / 15.13 Hz, plunge
    23.0 Hz, shear 33.25 / 33.65 Hz, torsion 38.2 Hz. PyBullet physics step 0.25 ms.

    ## Action Space
    ``Box(-1, 1, (6,), float32)``: actuator forces, ``±1`` = ``±force_limit`` (500 N), positive
    extends the leg (pushes the payload away from the base). Clipped; NaN/inf or a wrong shape
    raises ``ValueError``.

    ## Observation Space
    ``observation="forces"`` (default), 12 float32 values; ``"forces_deformations"`` adds the 6
    leg deformation sensors (e.g. LVDTs across each spring):

    | index | quantity | unit | bound |
    |---|---|---|---|
    | 0-5 | leg force sensors (on the payload along the leg, compression +, 34.4 N preload in) | N | ±5000 |
    | 6-8 | payload IMU acceleration (COM, world axes, no gravity, control-step mean) | m/s² | ±2000 |
    | 9-11 | payload IMU angular rate (world axes) | rad/s | ±100 |
    | 12-17 | leg deformations, length minus home length | m | ±0.05 |

    The layout is ``env.unwrapped.observation_layout``.

    ## Rewards
    ``r = reward_alive + reward_linear + reward_angular + reward_effort``, each term in ``info``
    (:mod:`stewart_gym.tasks.rewards`): ``reward_alive = 1``, ``reward_linear = K(|a|; 1, 0.1 m/s²)``
    and ``reward_angular = 0.5 K(0.1 m |α|; 1, 0.1 m/s²)`` (a and α the payload's linear and
    angular acceleration; α enters at a 0.1 m lever arm, as in the first release, and weighs half,
    since the paper's figure of merit is the linear isolation) with
    ``K(e; w, n) = 0.5 exp(-e/w) + 0.5 exp(-e/n)``, and ``reward_effort = -0.01 mean(u²)``.
    Every step earns at least 0.99, so ending an episode early always lowers the return.

    ## Starting State
    Payload at rest at home on a still base. ``reset(options=...)``: ``excitation`` (a name or a
    :class:`BaseExcitation`), ``axis`` (x, y, z, xyz), ``initial_position`` (centre of mass, m,
    within 5 mm of home), ``initial_rpy`` (rad, within 0.05), ``initial_velocity`` (m/s, within 1),
    ``initial_angular_velocity`` (rad/s, within 10).

    ## Episode End
    Terminated when a leg deforms beyond ``leg_stroke`` (``"stroke_limit"``), a payload joint opens
    by more than 1 mm (``"loop_closure"``), or a value is non-finite or the payload moves more than
    5 cm from home (``"divergence"``). Truncated after 500 steps (0.5 s).

    ## Arguments
    ``excitation`` ("random": band-limited random, ``excitation_level`` m/s² RMS, 5-200 Hz; "sweep":
    25 milli-g log sweep 5-200 Hz in 0.5 s; "stepped_sine"; "sine" (``excitation_level``
    amplitude at ``sine_frequency``); "ramp": 20 g quasi-static ramp; "none"), ``axis`` ("xyz"),
    ``excitation_level`` (0.5 m/s²), ``sine_frequency`` (20 Hz), ``scenario``, ``observation``,
    ``control_dt`` (0.001 s), ``physics_dt`` (0.00025 s, must divide control_dt), ``force_limit``
    (500 N), ``damping_ratio`` (0.02), ``leg_stroke`` (0.025 m), ``mass_error`` (0.2: the
    ``uncertainty`` payload is 20 % heavier, inertia alike), ``force_noise`` (0.5 N),
    ``acceleration_noise`` (0.05 m/s²), ``gyro_noise`` (0.002 rad/s), ``solver_iterations`` (30),
    ``render_mode``. Any other keyword raises ``TypeError``. Scenarios: ``disturbance`` adds force
    pulses on the payload (:func:`payload_pulses`), ``noise`` adds Gaussian sensor noise.

    ## Robustness keywords
    Swept by ``stewart-gym robustness`` (:mod:`stewart_gym.envs.perturbations`); every default
    leaves the env as it was. The reward's effort term and the reported efforts are those of the
    applied (delayed, lagged) action.

    | keyword | default | unit | effect |
    |---|---|---|---|
    | ``mass_scale`` | 1 | × nominal | simulated payload mass and inertia, times the ``uncertainty`` error |
    | ``noise_scale`` | None | × ``noise`` sigmas | sensor noise in any scenario (None: scenario's) |
    | ``disturbance_scale`` | None | × ``disturbance`` loads | the loads in any scenario (None: scenario's) |
    | ``actuator_lag`` | 0 | s | first-order lag on the command (:mod:`~stewart_gym.envs.action_channel`) |
    | ``control_delay`` | 0 | control steps | the action applied is the one sent that many steps before |

    ## Version History
    - v0: first release.
    - v0 (learning update): reward with an alive bonus and wide + narrow kernels (was
      ``-|a| - 0.1 m |α| - 0.01 mean(u²)``, unbounded below, so diverging early paid);
      ``failure_bounds`` published for failure-aware metrics. Physics, observations and actions
      unchanged.
    - v0 (recomposition): the episode clock is ``step_count * control_dt`` (it was a running sum that
      drifted, t = 5.9999999999999 after 600 steps, so an event due at 6 s fired one step late).
      ``metadata["render_fps"]`` follows the control rate (1000 for the default 1 ms); bad keywords and
      options raise ``ConfigurationError`` (a ``ValueError``). Here the clock was already exact, so no
      figure moves.
    - v0 (robustness): the robustness keywords above (``mass_scale``, ``noise_scale``,
      ``disturbance_scale``, ``actuator_lag``, ``control_delay``); at their defaults no figure moves.
    """

    #: info key -> the per-step value at which a failed episode's missing steps are counted
    #: (failure-aware metrics): a payload acceleration of norm 50 m/s², 100x the excitation
    failure_bounds: ClassVar[dict[str, float]] = {"isolation_accelerations": 50.0}

    #: The springs carry the payload: a zero-action episode runs to truncation.
    zero_action_is_stable: ClassVar[bool] = True
    #: Constructor keywords that make each episode a seeded random task (contract tests).
    randomized_task_kwargs: ClassVar[dict[str, Any]] = {"excitation": "random"}
    #: ``stewart-gym compare`` reports ``reduction_vs_passive_db`` = 20 log10(passive / policy) of
    #: this metric, episode by episode (same seeds, same excitation).
    reference_policy: ClassVar[tuple[str, str]] = ("passive", "rms_payload_acceleration_mps2")

    reset_option_names = ("excitation", "axis", *_OPTION_LIMITS)
    reward_terms = ("reward_alive", "reward_linear", "reward_angular", "reward_effort")
    env_name = "StewartVibration-v0"
    #: the failure-aware metric a robustness sweep reports (and its label)
    main_metric: ClassVar[tuple[str, str]] = (
        "rms_payload_acceleration_mps2",
        "RMS payload acceleration, m/s²",
    )
    table_metrics = (
        "rms_payload_acceleration_mps2",
        "reduction_vs_passive_db",
        "isolation_db",
        "peak_force_n",
        "rms_force_n",
        "failure_rate",
    )

    @typed_keywords
    def __init__(
        self,
        excitation: str = "random",
        axis: str = "xyz",
        excitation_level: float = 0.5,
        sine_frequency: float = 20.0,
        scenario: str = "nominal",
        observation: str = "forces",
        control_dt: float = 0.001,
        physics_dt: float = 0.00025,
        force_limit: float = 500.0,
        damping_ratio: float = 0.02,
        leg_stroke: float = 0.025,
        mass_error: float = 0.2,
        force_noise: float = 0.5,
        acceleration_noise: float = 0.05,
        gyro_noise: float = 0.002,
        solver_iterations: int = 30,
        render_mode: str | None = None,
        mass_scale: float = 1.0,
        noise_scale: float | None = None,
        disturbance_scale: float | None = None,
        actuator_lag: float = 0.0,
        control_delay: int = 0,
    ) -> None:
        EzPickle.__init__(self, **constructor_keywords(locals()))
        check_scenario(scenario)
        if observation not in _LAYOUTS:
            raise ConfigurationError(f"observation must be one of {', '.join(_LAYOUTS)}; got {observation!r}")
        one_of("excitation", excitation, EXCITATION_NAMES)
        one_of("axis", axis, AXIS_NAMES)
        for name, value in (
            ("excitation_level", excitation_level),
            ("sine_frequency", sine_frequency),
            ("leg_stroke", leg_stroke),
        ):
            positive(name, value)
        for name, value in (
            ("force_noise", force_noise),
            ("acceleration_noise", acceleration_noise),
            ("gyro_noise", gyro_noise),
        ):
            non_negative(name, value)
        common_keywords(render_mode, mass_error, solver_iterations)
        perturbations = Perturbations(mass_scale, noise_scale, disturbance_scale, actuator_lag, control_delay)
        positive("physics_dt", physics_dt)
        base = IsolatorModel()
        model = IsolatorModel(
            legs=replace(base.legs, damping_ratio=float(damping_ratio)),
            force_limit=float(force_limit),
            control_dt=float(control_dt),
            physics_dt=float(physics_dt),
        )
        self.observation_mode = observation
        self.observation_layout = _LAYOUTS[observation]
        self.observation_space = observation_box(self.observation_layout, _BOUNDS)
        self._obs_low = self.observation_space.low.astype(np.float64)
        self._obs_high = self.observation_space.high.astype(np.float64)
        self.action_space = spaces.Box(-1.0, 1.0, shape=(6,), dtype=np.float32)
        self.render_mode = render_mode
        self._default_excitation, self._default_axis = excitation, axis
        self._level, self._sine_frequency = float(excitation_level), float(sine_frequency)
        self.leg_stroke = float(leg_stroke)
        chosen = select_scenario(
            scenario,
            disturbance=WrenchDisturbance(payload_pulses(model.payload.mass * model.gravity)),
            truth=MassScale(1.0 + mass_error),
            noise=SensorNoise(
                (
                    ("leg_forces", force_noise, 6),
                    ("payload_acceleration", acceleration_noise, 3),
                    ("payload_angular_velocity", gyro_noise, 3),
                )
            ),
            **perturbations.scenario_levels(),
        )
        scale = (1.0 if chosen.truth is None else chosen.truth.scale) * perturbations.mass_scale
        sim = IsolatorSim(
            model,
            payload_mass_scale=scale,
            solver_iterations=int(solver_iterations),
            gui=render_mode == "human",
        )
        self._compose(model, sim, chosen, perturbations.action_channel(model.control_dt))
        self.excitation: BaseExcitation | None = None

    def _make_excitation(self, name: str, axis: str) -> BaseExcitation:
        params: dict[str, float] = {}
        if name == "random":
            params = {"rms": self._level}
        elif name == "sine":
            params = {"amplitude": self._level, "frequency": self._sine_frequency}
        return make_excitation(name, axis, rng=self.np_random, **params)

    # ------------------------------------------------------------------ SimEnv hooks
    def _begin_episode(self, options: dict[str, Any]) -> None:
        chosen = options.get("excitation", self._default_excitation)
        if isinstance(chosen, BaseExcitation):
            excitation = chosen
        else:
            one_of("excitation", chosen, EXCITATION_NAMES)
            axis = one_of("axis", options.get("axis", self._default_axis), AXIS_NAMES)
            excitation = self._make_excitation(str(chosen), str(axis))
        values = {name: vector_option(options, name, None) for name in _OPTION_LIMITS}
        home = self.model.home_position
        if values["initial_position"] is not None:
            values["initial_position"] = values["initial_position"] - home
        for name, limit in _OPTION_LIMITS.items():
            value = values[name]
            if value is not None and np.abs(value).max() > limit:
                raise ConfigurationError(
                    f"{name} must stay within {limit} of home/rest, got {options[name]!r}"
                )
        rpy = values["initial_rpy"]
        self.excitation = excitation
        self.sim.reset(
            excitation,
            values["initial_position"],
            None if rpy is None else rpy_to_matrix(*rpy),
            values["initial_velocity"],
            values["initial_angular_velocity"],
        )
        self.sim.set_external_wrench(np.zeros(3), np.zeros(3))

    def _advance(self, u: np.ndarray) -> None:
        self.sim.step(u * self.model.force_limit, self.substeps)

    def hold_action(self) -> np.ndarray:
        """The passive action (zero actuator force): the springs hold the payload."""
        return np.zeros(6, dtype=np.float32)

    # ------------------------------------------------------------------ internals
    def _observe(self, u: np.ndarray) -> tuple[np.ndarray, dict[str, Any]]:
        sim = self.sim
        state = sim.state
        forces = state.leg_forces
        acceleration = state.payload_acceleration
        rate = state.payload_angular_velocity
        deformation = state.leg_deformations
        angular_acceleration = state.payload_angular_acceleration
        base_acceleration = state.base_acceleration
        measured = [forces, acceleration, rate]
        if self.scenario.noise is not None:
            noise = self.scenario.noise.draw(self.np_random)
            measured = [forces + noise["leg_forces"], acceleration + noise["payload_acceleration"],
                        rate + noise["payload_angular_velocity"]]  # fmt: skip
        obs = np.concatenate(
            [*measured, deformation] if self.observation_mode == "forces_deformations" else measured
        )
        offset, rotation = state.payload_offset, state.payload_rotation
        gap = float(sim.loop_closure_gaps().max())
        finite = bool(np.isfinite(obs).all()) and math.isfinite(gap)
        termination = None
        if not finite or float(offset @ offset) > 0.05**2:
            termination = "divergence"
        elif max(deformation.max(), -deformation.min()) > self.leg_stroke:
            termination = "stroke_limit"
        elif gap > 1e-3:
            termination = "loop_closure"
        if not finite:
            obs = np.nan_to_num(obs)
        obs = np.clip(obs, self._obs_low, self._obs_high).astype(np.float32)
        a_sq = float(acceleration @ acceleration)
        alpha_sq = float(angular_acceleration @ angular_acceleration)
        a_norm = math.sqrt(a_sq) if math.isfinite(a_sq) else 1e6
        alpha = math.sqrt(alpha_sq) if math.isfinite(alpha_sq) else 1e6
        info = {
            "time": self.time,
            "reward_alive": ALIVE_BONUS,
            "reward_linear": two_kernel(a_norm, 1.0, 0.1),
            "reward_angular": 0.5 * two_kernel(0.1 * alpha, 1.0, 0.1),
            "reward_effort": -0.01 * float(u @ u) / 6.0,
            "termination": termination,
            "leg_forces": u * self.model.force_limit,
            "sensor_forces": forces,
            "leg_deformations": deformation,
            "payload_acceleration": acceleration,
            "base_acceleration": base_acceleration,
            "isolation_accelerations": np.concatenate((acceleration, base_acceleration)),
            "payload_angular_velocity": rate,
            "payload_offset": offset,
            "payload_rpy": matrix_to_rpy(rotation),
            "loop_closure_gap": gap,
        }
        return obs, info
