"""``stewart_gym/StewartServo-v0``: the 6-RSS rotary-servo Stewart platform of seed 000."""

from __future__ import annotations

import math
from dataclasses import replace
from typing import Any, ClassVar

import numpy as np
from gymnasium.utils import EzPickle

from stewart_gym.actuators.servo import ACTION_MODES, ServoActuator
from stewart_gym.envs.card import EnvCard
from stewart_gym.envs.checks import non_negative, positive, vector_option
from stewart_gym.envs.doc_blocks import with_doc_blocks
from stewart_gym.envs.keywords import typed_keywords
from stewart_gym.envs.pose_env import POSE_INFO_KEYS, PoseTrackingEnv
from stewart_gym.envs.servo_limits import LinkageLimits
from stewart_gym.models.rotations import matrix_to_quaternion, rpy_to_matrix, so3_exp
from stewart_gym.models.rss_kinematics import ReachError, RSSGeometry
from stewart_gym.models.servo_platform_model import ServoPlatformModel
from stewart_gym.models.servo_spec import ServoSpec
from stewart_gym.scenarios.servo import SERVO_NOISE_BLOCKS, SERVO_NOISE_KEYWORDS, servo_disturbance
from stewart_gym.sim.rss_platform import RSSPlatformSim
from stewart_gym.tasks.learning import LearningDeclaration
from stewart_gym.tasks.pose_layouts import SERVO_BOUNDS, SERVO_JOINT_LAYOUT, SERVO_LAYOUT
from stewart_gym.tasks.pose_learning import constant_hold, servo_learning
from stewart_gym.tasks.pose_tracking import REGULATION, PoseState
from stewart_gym.tasks.references import PoseReference
from stewart_gym.tasks.rewards import DeliveredEffort
from stewart_gym.tasks.servo_workspace import (
    MAX_INITIAL_RATE,
    MAX_INITIAL_SPEED,
    REGULATION_INITIAL_RPY,
    SERVO_REFERENCE_KWARGS,
    SERVO_REFERENCE_NAMES,
)
from stewart_gym.validation import ConfigurationError, one_of


@with_doc_blocks
class StewartServoEnv(PoseTrackingEnv[ServoPlatformModel, RSSPlatformSim], EzPickle):
    """Pose regulation and tracking with a 6-RSS Stewart platform driven by six rotary servos.

    ## Description
    The platform of seed 000: six hobby servos on the base swing 30 mm arms; fixed-length rods
    (159.6 mm) with a universal joint at the arm and a ball joint at the platform carry a 1.26 kg
    top platform of radius 115 mm (seed 000 Table 2), 150 mm above the servo shafts at home. It
    is simulated in PyBullet as a closed chain (servo revolute → arm → universal joint → rod, the
    ball joint a point-to-point constraint). Servos: TowerPro MG996R at 6 V, stall torque
    1.079 N m, no-load speed 7.48 rad/s, torque–speed envelope of a voltage-limited DC motor
    (:mod:`stewart_gym.actuators.servo`). Standard gravity.

    ## Action Space
    ``Box(-1, 1, (6,), float32)``. ``action_mode="torque"`` (default): servo torques,
    ``u = ±1`` is ``±1.079`` N m, clipped further by the speed envelope. ``action_mode="angle"``:
    servo angle targets, ``u = ±1`` is ``±75°``, tracked by each servo's own proportional position
    loop (full duty at 2.9° error). Out-of-range actions are clipped; NaN/inf or a wrong shape
    raise ``ValueError``.

    ## Observation Space
    44 float32 values (``env.unwrapped.observation_layout``), world axes:

    | index | quantity | unit |
    |---|---|---|
    | 0-2 | platform position | m |
    | 3-6 | platform unit quaternion, scalar first (seed 000), scalar ≥ 0 | - |
    | 7-9 | platform velocity | m/s |
    | 10-12 | platform angular velocity (world axes) | rad/s |
    | 13-15 | reference position | m |
    | 16-19 | reference quaternion | - |
    | 20-22, 23-25 | reference velocity, angular velocity | m/s, rad/s |
    | 26-28, 29-31 | reference acceleration, angular acceleration | m/s², rad/s² |
    | 32-37 | servo angles (0 = arm horizontal, + lifts) | rad |
    | 38-43 | servo rates | rad/s |

    In the ``noise`` scenario every measured quantity carries Gaussian noise (position 0.2 mm,
    orientation 0.2°, velocity 5 mm/s, angular velocity 0.02 rad/s, servo angle 0.2°, servo rate
    0.05 rad/s).

    ## Rewards
    ``r = reward_alive + reward_position + reward_orientation + reward_effort``, each term in
    ``info`` (:mod:`stewart_gym.tasks.rewards`): ``reward_alive = 1``,
    ``reward_position = K(|e_p|; 20 mm, 0.2 mm)``, ``reward_orientation = K(|e_R|; 10°, 0.1°)`` with
    ``K(e; w, n) = 0.5 exp(-e/w) + 0.5 exp(-e/n)`` (true pose errors), and
    ``reward_effort = -0.05 mean((τ/τ_s)²)`` on the delivered servo torques. Every step earns at
    least 0.95, so ending an episode early always lowers the return.

    ## Starting State
    At rest at the reference's pose at t = 0, except the ``regulation`` task, which starts at
    home tilted by roll, pitch, yaw = (5°, -5°, 5°) and regulates to home (seed 000's case).
    ``reset(options=...)``: ``reference`` (a name or a ``PoseReference``), ``initial_position``
    (m), ``initial_rpy`` (rad), ``initial_velocity`` (m/s, at most 2), ``initial_angular_velocity``
    (rad/s, at most 50). A pose out of reach raises ``ValueError``.

    ## Episode End
    Terminated, with ``info["termination"]``: ``"stroke_limit"`` (a servo leaves its ±75° range),
    ``"joint_limit"`` (a rod tilts more than 40° from the platform normal at its ball joint),
    ``"singularity"`` (arm and rod within 5° of collinear), ``"loop_closure"`` (gap above
    ``gap_tolerance``), ``"divergence"`` (pose error above 50 mm or 30°, or non-finite values).
    Truncated at 1000 steps (10 s).

    ## Evaluation protocols

    {{POSE_PROTOCOLS}}

    ## Arguments
    | parameter | type | default | description |
    |---|---|---|---|
    | ``reference`` | str or PoseReference | "circle" | regulation, step, sine, circle, rotation or random |
    | ``action_mode`` | str | "torque" | "torque" or "angle" (servo angle targets) |
    | ``platform_mass`` | float | 1.26 | moving platform, kg |
    | ``platform_inertia`` | tuple[float, float, float] | (0.0001705, 0.0001705, 0.0003408) | kg m² |
    | ``stall_torque`` | float | 1.079 | servo stall torque, N m |
    | ``no_load_speed`` | float | 7.48 | servo no-load speed, rad/s |
    | ``servo_armature`` | float | 0.0002 | servo rotor inertia at the horn, kg m² |
    | ``solver_iterations`` | int | 50 | PyBullet constraint solver iterations |
    | ``gap_tolerance`` | float | 0.0005 | loop-closure gap that ends the episode, m |
    | ``position_noise`` | float | 0.0002 | ``noise``: platform position sigma, m |
    | ``orientation_noise`` | float | 0.003491 | ``noise``: orientation sigma (0.2°, rotation vector), rad |
    | ``velocity_noise`` | float | 0.005 | ``noise``: platform velocity sigma, m/s |
    | ``angular_velocity_noise`` | float | 0.02 | ``noise``: angular velocity sigma, rad/s |
    | ``servo_angle_noise`` | float | 0.003491 | ``noise``: servo angle sigma (0.2°), rad |
    | ``servo_rate_noise`` | float | 0.05 | ``noise``: servo rate sigma, rad/s |
    | ``observation`` | str | "pose" | "pose" or "servo_angles" (below) |
    {{SHARED_ARGUMENTS}}
    | ``control_dt`` | float | 0.01 | control step (seed 000's T), s |
    | ``physics_dt`` | float | 0.001 | physics step, s; divides ``control_dt`` |
    | ``mass_error`` | float | 0.2 | ``uncertainty``: payload this fraction heavier, inertia alike |
    | ``actuator_lag`` | float | 0.0 | robustness: first-order lag on the command, s |

    ``observation="servo_angles"``: joint-space sensors only, 31 values = servo angles 0-5, servo
    rates 6-11, then the reference block, named like StewartPosture-v0's output-feedback mode.

    ## Robustness keywords
    Those of every env (:mod:`stewart_gym.envs.perturbations`, swept by ``stewart-gym
    robustness``): ``mass_scale``, ``noise_scale``, ``disturbance_scale``, ``actuator_lag``,
    ``control_delay``. Every default leaves the env as it was.

    ## Version History
    - v0: first release.
    - v0 (learning update): an alive bonus and wide + narrow kernels (was ``exp(-|e_p|/5 mm) +
      exp(-|e_R|/2°) + effort``, flat at the 20-30 mm errors an agent sees); ``failure_bounds``.
    - v0 (recomposition): the clock is ``step_count * control_dt`` (a drifting sum fired the 6 s
      knock one step late; the ``disturbance`` figures move under 2 %); ``render_fps`` follows the
      control rate; bad keywords and options raise ``ConfigurationError``; the ``noise`` levels are
      keywords (defaults: the former fixed values).
    - v0 (robustness): the robustness keywords; at their defaults no figure moves.
    - v0 (info vocabulary): ``info["servo_torques"]`` is gone; ``joint_torques`` holds the same values.
    """

    info_keys = (*POSE_INFO_KEYS, "quaternion", "servo_angles", "joint_torques")
    failure_bounds = {"position_error": 0.05, "orientation_error": math.radians(30)}
    card: ClassVar[EnvCard] = replace(
        PoseTrackingEnv.card,
        common_defaults={"observation": "pose", "mass_error": 0.2},
        mode_keywords={"observation": ("pose", "servo_angles"), "action_mode": ACTION_MODES},
    )

    @typed_keywords
    def __init__(
        self,
        reference: str | PoseReference = "circle",
        action_mode: str = "torque",
        platform_mass: float = 1.26,
        platform_inertia: tuple[float, float, float] = (1.705e-4, 1.705e-4, 3.408e-4),
        stall_torque: float = ServoSpec.stall_torque,
        no_load_speed: float = math.radians(60.0) / 0.14,
        servo_armature: float = 2.0e-4,
        solver_iterations: int = 50,
        gap_tolerance: float = 5e-4,
        position_noise: float = 2e-4,
        orientation_noise: float = math.radians(0.2),
        velocity_noise: float = 5e-3,
        angular_velocity_noise: float = 0.02,
        servo_angle_noise: float = math.radians(0.2),
        servo_rate_noise: float = 0.05,
        **common: Any,
    ) -> None:
        shared = self._take_keywords(locals())
        self._check_choices(
            self.card.mode_keywords["observation"], reference, SERVO_REFERENCE_NAMES, solver_iterations
        )
        one_of("action_mode", action_mode, self.card.mode_keywords["action_mode"])
        positive("gap_tolerance", gap_tolerance)
        arguments = locals()
        for name in ("servo_armature", *(f"{block}_noise" for block in SERVO_NOISE_KEYWORDS)):
            non_negative(name, arguments[name])
        servo = ServoSpec(stall_torque=stall_torque, no_load_speed=no_load_speed, armature=servo_armature)
        model = ServoPlatformModel(
            geometry=RSSGeometry.seed000_hobby(),
            platform_mass=platform_mass,
            platform_inertia=np.asarray(platform_inertia, dtype=float),
            servo=servo,
            control_dt=shared.control_dt,
            physics_dt=shared.physics_dt,
        )
        self.action_mode = action_mode
        pose = shared.observation == "pose"
        self._spaces(SERVO_LAYOUT if pose else SERVO_JOINT_LAYOUT, SERVO_BOUNDS)
        self._pick = None
        if not pose:  # the joint-sensor layout is a pick of the pose one
            self._pick = np.concatenate([np.arange(44)[SERVO_LAYOUT[name]] for name in SERVO_JOINT_LAYOUT])
        self.gap_tolerance = float(gap_tolerance)
        references = (reference, SERVO_REFERENCE_NAMES, SERVO_REFERENCE_KWARGS)
        effort = DeliveredEffort(0.05, servo.stall_torque)  # on the delivered torques
        self._pose_task(model.home_position, *references, (0.02, 2e-4), effort=effort)
        sigmas: tuple[float, ...] = (position_noise, orientation_noise, velocity_noise)
        sigmas += (angular_velocity_noise, servo_angle_noise, servo_rate_noise)
        noise = tuple((name, s, size) for (name, size), s in zip(SERVO_NOISE_BLOCKS, sigmas, strict=True))
        radius = float(np.linalg.norm(model.geometry.platform_points[0, :2]))
        loads = servo_disturbance(platform_mass * model.gravity, radius)
        chosen, truth = self._platform_scenario(loads, noise)
        self.actuator = ServoActuator(servo, action_mode)
        sim = RSSPlatformSim(model, self.actuator, **self._sim_keywords(model, truth, solver_iterations))
        self._compose(model, sim, chosen, shared.perturbations.action_channel(model.control_dt))
        self._limits = LinkageLimits(model)

    # ------------------------------------------------------------------ SimEnv hooks
    def _begin_episode(self, options: dict[str, Any]) -> None:
        reference = self.task.reference
        assert reference is not None, "the task begins the episode"
        start = reference.evaluate(0.0)
        regulation = options.get("reference", self.task.default_reference) == REGULATION
        position = vector_option(options, "initial_position", start.position)
        rpy = np.array(REGULATION_INITIAL_RPY) if regulation else start.rpy
        rpy = vector_option(options, "initial_rpy", rpy)
        velocity = vector_option(options, "initial_velocity", np.zeros(3), max_norm=MAX_INITIAL_SPEED)
        angular_velocity = vector_option(
            options, "initial_angular_velocity", np.zeros(3), max_norm=MAX_INITIAL_RATE
        )
        try:
            self.sim.reset(position, rpy_to_matrix(*rpy), velocity, angular_velocity)  # clears the wrench
        except ReachError as error:
            raise ConfigurationError(
                f"initial pose (initial_position, initial_rpy) is out of reach: {error}"
            ) from None

    def hold_action(self) -> np.ndarray:
        """The normalised action that holds the nominal platform still at home (for benchmarks)."""
        home = self.model.home_position
        torques = self.model.gravity_servo_torques(home, np.eye(3))
        return self.actuator.hold_command(torques, self.model.geometry.home_angles).astype(np.float32)

    def learning_declaration(self) -> LearningDeclaration:
        """What a learner sees (:mod:`stewart_gym.tasks.pose_learning`) in this observation mode,
        with the holding command as the prior."""
        hold = constant_hold(self.hold_action())
        return servo_learning(self.model, self.observation_layout, self.observation_mode, hold)

    def _platform_limit(self) -> str | None:
        return self._limits.violated(self.sim.state, self.sim.rod_vectors())

    def _sense(self) -> PoseState:
        state = self.sim.state
        p, R = state.position, state.rotation
        sensors = {
            "position": p,
            "quaternion": matrix_to_quaternion(R),
            "velocity": state.velocity,
            "angular_velocity": state.angular_velocity,
            "servo_angles": state.drive_positions,
            "servo_rates": state.drive_rates,
        }
        if self.scenario.noise is not None:
            noise = self.scenario.noise.draw(self.np_random)
            sensors["quaternion"] = matrix_to_quaternion(so3_exp(noise["orientation"]) @ R)
            for name in ("position", "velocity", "angular_velocity", "servo_angles", "servo_rates"):
                sensors[name] = sensors[name] + noise[name]
        gap = float(self.sim.loop_closure_gaps().max())
        return self.task.state_at(self.time, p, R, sensors, state.efforts, gap)

    def _observation(self, state: PoseState) -> np.ndarray:
        """The pose layout's 44 values (the ``servo_angles`` observation is a pick of them)."""
        obs = np.empty(44, dtype=np.float64)
        self.task.write_observation(obs, SERVO_LAYOUT, state)
        return obs

    def _mechanism_info(self, info: dict[str, Any], state: Any) -> None:
        info["quaternion"] = matrix_to_quaternion(state.rotation)
        info["servo_angles"], info["joint_torques"] = state.drive_positions.copy(), state.efforts.copy()

    def _finish(self, obs: np.ndarray, termination: str | None) -> np.ndarray:
        return super()._finish(obs if self._pick is None else obs[self._pick], termination)
