"""``stewart_gym/StewartPosture-v0``: pose tracking with a force-driven 6-6 Stewart platform."""

from __future__ import annotations

import math
from typing import Any, ClassVar

import numpy as np
from gymnasium import spaces
from gymnasium.utils import EzPickle

from stewart_gym.actuators.base import LegActuator
from stewart_gym.actuators.force import IdealForceActuator
from stewart_gym.envs.base import constructor_keywords
from stewart_gym.envs.checks import (
    common_keywords,
    non_negative,
    vector_option,
)
from stewart_gym.envs.keywords import typed_keywords
from stewart_gym.envs.perturbations import DEFAULT_ROBUSTNESS_KEYWORDS, Perturbations
from stewart_gym.envs.pose_env import PoseTrackingEnv
from stewart_gym.models.kinematics import ForwardKinematicsError, StewartGeometry
from stewart_gym.models.platform_model import LegMassProperties, StewartPlatformModel
from stewart_gym.models.rotations import rpy_to_matrix, so3_exp
from stewart_gym.scenarios import (
    MassScale,
    SensorNoise,
    WrenchDisturbance,
    check_scenario,
    platform_disturbance,
    select_scenario,
)
from stewart_gym.sim.ups_platform import UPSPlatformSim
from stewart_gym.tasks.layout import observation_box
from stewart_gym.tasks.pose_layouts import LEG_LAYOUT, POSE_BOUNDS, POSE_LAYOUT
from stewart_gym.tasks.pose_tracking import PoseTrackingTask
from stewart_gym.tasks.references import REFERENCE_NAMES, PoseReference
from stewart_gym.tasks.rewards import ALIVE_BONUS
from stewart_gym.validation import ConfigurationError


class StewartPostureEnv(PoseTrackingEnv, EzPickle):
    """Pose tracking with a 6-6 U-P-S Stewart platform driven by six force legs.

    ## Description
    A motion-simulator-sized Stewart platform (the symmetric 6-6 layout of seed 001 §2.1) is
    simulated in PyBullet as a closed chain: each leg is a universal joint, a cylinder and a
    sliding rod, pinned to the free platform by a point-to-point constraint (the spherical joint).
    The controller sets the six axial leg forces; the platform must follow a pose reference.

    Default machine (no published table survives in our copy of seed 001; these are realistic
    figures for a small electric driving-simulator platform): base joint radius 0.8 m, platform
    joint radius 0.5 m, pair angles 20°, home height 0.9 m (home leg length 1.043 m), moving mass
    150 kg (frame, seat and occupant, centre of mass in the plane of the platform joints),
    principal inertia (13, 13, 11) kg m², legs of 8 kg cylinder + 3 kg rod + 0.5 kg joint cross,
    leg stroke 0.80-1.30 m, peak leg force 4 kN.

    ## Action Space
    ``Box(-1, 1, (6,), float32)``: leg force commands; ``u_i = ±1`` is ``±force_limit`` N
    (4000 N by default), positive extends the leg. Out-of-range actions are clipped; NaN/inf or a
    wrong shape raises ``ValueError``.

    ## Observation Space
    ``observation="pose"`` (default), 36 float32 values, world axes:

    | index | quantity | unit |
    |---|---|---|
    | 0-2 | position error p - p_ref | m |
    | 3-5 | orientation error, rotation vector of R R_refᵀ | rad |
    | 6-8 | platform velocity | m/s |
    | 9-11 | platform angular velocity | rad/s |
    | 12-14 | reference position | m |
    | 15-17 | reference roll, pitch, yaw (fixed axes) | rad |
    | 18-20 | reference velocity | m/s |
    | 21-23 | reference angular velocity | rad/s |
    | 24-26 | reference acceleration | m/s² |
    | 27-29 | reference angular acceleration | rad/s² |
    | 30-35 | measured leg lengths | m |

    ``observation="leg_lengths"`` (output feedback), 30 values: leg lengths (m), leg rates (m/s),
    then the reference block (indices 12-29 as above). The index layout is published as
    ``env.unwrapped.observation_layout``. In the ``noise`` scenario the leg sensors are noisy and
    the pose and twist of the ``pose`` observation are computed from them by forward kinematics,
    as a real platform without external sensors would.

    ## Rewards
    ``r = reward_alive + reward_position + reward_orientation + reward_effort``, each term in
    ``info`` (:mod:`stewart_gym.tasks.rewards`): ``reward_alive = 1``,
    ``reward_position = K(|e_p|; 100 mm, 1 mm)``, ``reward_orientation = K(|e_R|; 10°, 0.1°)`` with
    ``K(e; w, n) = 0.5 exp(-e/w) + 0.5 exp(-e/n)`` (true pose errors), and
    ``reward_effort = -0.05 mean(u²)``. Every step earns at least 0.95, so ending an episode early
    always lowers the return: staying alive pays more than terminating.

    ## Starting State
    The platform starts at rest at the reference's pose at t = 0 (home for the built-in
    references). ``reset(options=...)`` accepts ``reference`` (a name or a ``PoseReference``),
    ``initial_position`` (m), ``initial_rpy`` (rad), ``initial_velocity`` (m/s) and
    ``initial_angular_velocity`` (rad/s).

    ## Episode End
    Terminated, with ``info["termination"]`` naming the reason, when a leg leaves its stroke
    (``"stroke_limit"``), the loop-closure gap exceeds ``gap_tolerance`` (``"loop_closure"``), or
    the pose error exceeds 0.3 m or 30° or a value is non-finite (``"divergence"``). Truncated by
    the registered ``max_episode_steps`` (1000 steps, 10 s).

    ## Arguments
    ``reference`` ("circle"; one of step, sine, circle, rotation, random), ``scenario``
    ("nominal", "disturbance", "uncertainty", "noise"), ``observation`` ("pose" or
    "leg_lengths"), ``control_dt`` (0.01 s), ``physics_dt`` (0.001 s, must divide control_dt),
    ``platform_mass`` (150 kg), ``platform_inertia`` ((13, 13, 11) kg m²), ``force_limit``
    (4000 N), ``actuator_time_constant`` (0 s), ``stroke`` ((0.8, 1.3) m), ``solver_iterations``
    (50), ``gap_tolerance`` (0.002 m), ``mass_error`` (0.10: the ``uncertainty`` payload is this
    fraction heavier, with inertia scaled alike), ``leg_length_noise`` (1e-4 m),
    ``leg_rate_noise`` (2e-3 m/s), ``render_mode`` (None, "rgb_array", "human"),
    ``reference_kwargs`` (None: keywords of the default reference, e.g. ``{"radius": 0.05}`` for
    the circle; see :mod:`stewart_gym.tasks.references`).

    ## Robustness keywords
    Swept by ``stewart-gym robustness`` (:mod:`stewart_gym.envs.perturbations`); every default
    leaves the env as it was. The reward's effort term and the reported efforts are those of the
    applied (delayed, lagged) action.

    | keyword | default | unit | effect |
    |---|---|---|---|
    | ``mass_scale`` | 1 | × nominal | simulated platform mass and inertia, times the ``uncertainty`` error |
    | ``noise_scale`` | None | × ``noise`` sigmas | sensor noise in any scenario (None: scenario's) |
    | ``disturbance_scale`` | None | × ``disturbance`` loads | the loads in any scenario (None: scenario's) |
    | ``actuator_time_constant`` | 0 | s | the actuator lag: the force legs' own, at the physics rate |
    | ``control_delay`` | 0 | control steps | the action applied is the one sent that many steps before |

    ## Version History
    - v0: first release.
    - v0 (learning update): reward with an alive bonus and wide + narrow kernels (was
      ``exp(-|e_p|/20 mm) + exp(-|e_R|/2°) - 0.05 mean(u²)``, under which dying early cost little);
      ``failure_bounds`` published for failure-aware metrics. Physics, observations and actions
      unchanged.
    - v0 (recomposition): the episode clock is ``step_count * control_dt`` (it was a running sum that
      drifted, t = 5.9999999999999 after 600 steps, so an event due at 6 s fired one step late); only the
      ``disturbance`` figures move, by under 2 %. ``metadata["render_fps"]`` follows the control rate (100
      for the default 10 ms); bad keywords and options raise ``ConfigurationError`` (a ``ValueError``).
    - v0 (robustness): the robustness keywords above (``mass_scale``, ``noise_scale``,
      ``disturbance_scale``, ``control_delay``); at their defaults no figure moves.
    """

    env_name = "StewartPosture-v0"
    #: the failure-aware metric a robustness sweep reports (and its label)
    main_metric: ClassVar[tuple[str, str]] = ("rmse_position_mm", "position RMSE, mm")
    #: robustness parameter -> keyword (the legs' own lag is the actuator lag here)
    robustness_keywords: ClassVar[dict[str, str]] = {
        **DEFAULT_ROBUSTNESS_KEYWORDS,
        "actuator_lag": "actuator_time_constant",
    }
    failure_bounds: ClassVar[dict[str, float]] = {
        "position_error": 0.3,
        "orientation_error": math.radians(30.0),
    }

    @typed_keywords
    def __init__(
        self,
        reference: str | PoseReference = "circle",
        scenario: str = "nominal",
        observation: str = "pose",
        control_dt: float = 0.01,
        physics_dt: float = 0.001,
        platform_mass: float = 150.0,
        platform_inertia: tuple[float, float, float] = (13.0, 13.0, 11.0),
        force_limit: float = 4000.0,
        actuator_time_constant: float = 0.0,
        stroke: tuple[float, float] = (0.8, 1.3),
        solver_iterations: int = 50,
        gap_tolerance: float = 0.002,
        mass_error: float = 0.10,
        leg_length_noise: float = 1e-4,
        leg_rate_noise: float = 2e-3,
        render_mode: str | None = None,
        reference_kwargs: dict[str, Any] | None = None,
        mass_scale: float = 1.0,
        noise_scale: float | None = None,
        disturbance_scale: float | None = None,
        control_delay: int = 0,
    ) -> None:
        EzPickle.__init__(self, **constructor_keywords(locals()))
        check_scenario(scenario)
        if observation not in ("pose", "leg_lengths"):
            raise ConfigurationError(f"observation must be 'pose' or 'leg_lengths', got {observation!r}")
        if isinstance(reference, str) and reference not in REFERENCE_NAMES:
            raise ConfigurationError(
                f"reference must be one of {', '.join(REFERENCE_NAMES)}; got {reference!r}"
            )
        for name, value in (
            ("gap_tolerance", gap_tolerance),
            ("leg_length_noise", leg_length_noise),
            ("leg_rate_noise", leg_rate_noise),
            ("actuator_time_constant", actuator_time_constant),
        ):
            non_negative(name, value)
        common_keywords(render_mode, mass_error, solver_iterations)
        perturbations = Perturbations(mass_scale, noise_scale, disturbance_scale, 0.0, control_delay)
        model = StewartPlatformModel(
            geometry=StewartGeometry.motion_simulator(),
            platform_mass=platform_mass,
            platform_inertia=np.asarray(platform_inertia, dtype=float),
            legs=LegMassProperties(),
            stroke=(float(stroke[0]), float(stroke[1])),
            force_limit=force_limit,
            control_dt=control_dt,
            physics_dt=physics_dt,
        )
        self.observation_mode = observation
        self.observation_layout = POSE_LAYOUT if observation == "pose" else LEG_LAYOUT
        self.observation_space = observation_box(self.observation_layout, POSE_BOUNDS, ("leg_lengths",))
        self.action_space = spaces.Box(-1.0, 1.0, shape=(6,), dtype=np.float32)
        self.render_mode = render_mode
        self.gap_tolerance = float(gap_tolerance)
        self.leg_length_noise = float(leg_length_noise)
        self.leg_rate_noise = float(leg_rate_noise)
        self._default_reference = reference
        sizes = {reference: dict(reference_kwargs or {})} if isinstance(reference, str) else {}
        self.task = PoseTrackingTask(
            home=model.home_position,
            reference_names=REFERENCE_NAMES,
            reference_sizes=sizes,
            position_kernel=(0.1, 0.001),
            orientation_kernel=(math.radians(10.0), math.radians(0.1)),
            failure_bounds=self.failure_bounds,
        )
        if isinstance(reference, str):  # fail now, not at the first reset, on a bad keyword
            try:
                self.task.reference(reference, np.random.default_rng(0))
            except TypeError as error:
                raise ConfigurationError(
                    f"reference_kwargs do not fit the {reference!r} reference: {error}"
                ) from None
        chosen = select_scenario(
            scenario,
            disturbance=WrenchDisturbance(platform_disturbance(platform_mass * model.gravity)),
            truth=MassScale(1.0 + mass_error),
            noise=SensorNoise((("leg_lengths", leg_length_noise, 6), ("leg_rates", leg_rate_noise, 6))),
            **perturbations.scenario_levels(),
        )
        truth_scale = (1.0 if chosen.truth is None else chosen.truth.scale) * perturbations.mass_scale
        sim = UPSPlatformSim(
            model,
            self._actuator(force_limit, actuator_time_constant),
            platform_mass=platform_mass * truth_scale,
            platform_inertia=model.platform_inertia * truth_scale,
            solver_iterations=int(solver_iterations),
            gui=render_mode == "human",
        )
        self._compose(model, sim, chosen, perturbations.action_channel(model.control_dt))
        self._obs_low = self.observation_space.low
        self._obs_high = self.observation_space.high
        self._estimate: tuple[np.ndarray, np.ndarray] | None = None

    # ------------------------------------------------------------------ SimEnv hooks
    def _begin_episode(self, options: dict[str, Any]) -> None:
        self.reference = self.task.reference(
            options.get("reference", self._default_reference), self.np_random
        )
        start = self.reference.evaluate(0.0)
        position = vector_option(options, "initial_position", start.position)
        rpy = vector_option(options, "initial_rpy", None)
        rotation = start.rotation if rpy is None else rpy_to_matrix(*rpy)
        velocity = vector_option(options, "initial_velocity", None, POSE_BOUNDS["velocity"])
        angular_velocity = vector_option(
            options, "initial_angular_velocity", None, POSE_BOUNDS["angular_velocity"]
        )
        lengths = self.model.geometry.leg_lengths(position, rotation)
        low, high = self.model.stroke
        if not np.all(np.isfinite(lengths)) or np.any(lengths <= low) or np.any(lengths >= high):
            raise ConfigurationError(
                f"initial pose puts leg lengths {np.round(lengths, 4)} outside the stroke {self.model.stroke}"
            )
        self.sim.reset(position, rotation, velocity, angular_velocity)
        self.sim.set_external_wrench(np.zeros(3), np.zeros(3))
        self._estimate = (position.copy(), rotation.copy())

    def _advance(self, u: np.ndarray) -> None:
        self.sim.step(u, self.substeps)

    def _actuator(self, force_limit: float, time_constant: float) -> LegActuator:
        """The six leg actuators (an env with other force legs overrides this)."""
        return IdealForceActuator(force_limit, time_constant)

    def hold_action(self) -> np.ndarray:
        """The normalised action that holds the nominal platform still at home (for benchmarks)."""
        forces = self.model.gravity_leg_forces(self.model.home_position, np.eye(3))
        return (forces / self.model.force_limit).astype(np.float32)

    # ------------------------------------------------------------------ internals
    def _measure(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Measured leg lengths and rates, and the pose and twist a controller would compute."""
        lengths, rates = self.sim.leg_lengths(), self.sim.leg_rates()
        position, rotation = self.sim.platform_pose()
        velocity, angular_velocity = self.sim.platform_twist()
        noise = self.scenario.noise
        if noise is None:
            return lengths, rates, position, rotation, np.concatenate((velocity, angular_velocity))
        draws = noise.draw(self.np_random)
        lengths = lengths + draws["leg_lengths"]
        rates = rates + draws["leg_rates"]
        guess_p, guess_r = self._estimate if self._estimate is not None else (position, rotation)
        try:
            position, rotation = self.model.geometry.forward_kinematics(lengths, guess_p, guess_r)
        except (ForwardKinematicsError, ValueError):
            pass  # keep the true pose; the divergence check below ends such an episode
        self._estimate = (position, rotation)
        twist = np.linalg.solve(self.model.geometry.jacobian(position, rotation), rates)
        return lengths, rates, position, rotation, twist

    def _observe(self, u: np.ndarray) -> tuple[np.ndarray, dict[str, Any]]:
        assert self.reference is not None
        ref = self.reference.evaluate(self.time)
        sim = self.sim
        state = sim.state
        true_p, true_r = state.position, state.rotation
        true = self.task.errors(true_p, true_r, ref)
        if self.scenario.noise is not None:
            lengths, rates, position, rotation, twist = self._measure()
            measured = self.task.errors(position, rotation, ref)
            velocity, angular_velocity = twist[:3], twist[3:]
        else:
            lengths, rates, measured = state.drive_positions, state.drive_rates, true
            velocity, angular_velocity = state.velocity, state.angular_velocity
        blocks = {
            "position_error": measured.position,
            "orientation_error": measured.orientation,
            "velocity": velocity,
            "angular_velocity": angular_velocity,
            "leg_lengths": lengths,
            "leg_rates": rates,
        }
        layout = self.observation_layout
        obs = np.empty(self._observation_size, dtype=np.float64)
        for name, part in layout.items():
            if name in blocks:
                obs[part] = blocks[name]
        self.task.write_reference(obs, layout, ref)
        gap = float(sim.loop_closure_gaps().max())
        position_norm, orientation_norm = true.position_norm, true.orientation_norm
        termination = self._termination(state.drive_positions, gap, position_norm, orientation_norm, obs)
        if termination == "divergence":
            obs = np.nan_to_num(obs, nan=0.0, posinf=0.0, neginf=0.0)
            position_norm = position_norm if math.isfinite(position_norm) else 1.0
            orientation_norm = orientation_norm if math.isfinite(orientation_norm) else 1.0
        obs = np.clip(obs, self._obs_low, self._obs_high).astype(np.float32)
        info = {
            "time": self.time,
            "reward_alive": ALIVE_BONUS,
            **self.task.reward_terms(position_norm, orientation_norm),
            "reward_effort": -0.05 * float(u @ u) / 6.0,
            "termination": termination,
            "position_error": true.position,
            "orientation_error": true.orientation,
            "reference_position": ref.position,
            "reference_rpy": ref.rpy,
            "position": true_p.copy(),
            # the platform never nears gimbal lock (tilt is capped at 30 degrees)
            "rpy": np.array(
                (
                    math.atan2(true_r[2, 1], true_r[2, 2]),
                    -math.asin(max(-1.0, min(1.0, true_r[2, 0]))),
                    math.atan2(true_r[1, 0], true_r[0, 0]),
                )
            ),
            "leg_forces": state.efforts.copy(),
            "loop_closure_gap": gap,
        }
        return obs, info

    def _termination(
        self,
        lengths: np.ndarray,
        gap: float,
        position_error: float,
        orientation_error: float,
        obs: np.ndarray,
    ) -> str | None:
        if not (math.isfinite(float(obs.sum())) and math.isfinite(gap)):
            return "divergence"
        if self.task.diverged(position_error, orientation_error):
            return "divergence"
        low, high = self.model.stroke
        if float(lengths.min()) <= low or float(lengths.max()) >= high:
            return "stroke_limit"
        if gap > self.gap_tolerance:
            return "loop_closure"
        return None


def pose_from_observation(obs: np.ndarray, layout: dict[str, slice]) -> tuple[np.ndarray, np.ndarray]:
    """Measured platform position and rotation recovered from a ``pose`` observation."""
    ref_p = obs[layout["reference_position"]].astype(float)
    ref_r = rpy_to_matrix(*obs[layout["reference_rpy"]].astype(float))
    position = ref_p + obs[layout["position_error"]]
    rotation = so3_exp(obs[layout["orientation_error"]].astype(float)) @ ref_r
    return position, rotation
