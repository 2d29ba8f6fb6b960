"""``LegPlatformEnv``: a pose-tracking U-P-S platform whose legs are driven axially.

What the U-P-S platforms share above their leg actuators (force legs, electric, pneumatic and
hydraulic cylinders): the composition from a platform and a leg part
(:mod:`stewart_gym.envs.platform_parts`), the episode's start on a pose inside the stroke, the
sensors (leg lengths and rates; the pose and twist from them by forward kinematics when the
sensors are noisy) that the pose task writes into the observation block by block (the leg's
observed state blocks included, by name), and the stroke limit. Its effort term is the pose
task's default, ``-0.05 mean(u²)``.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import replace
from typing import Any, ClassVar

import numpy as np

from stewart_gym.actuators.blocks import pick_blocks, with_state_blocks
from stewart_gym.envs.base import CommonKeywords, SimEnv
from stewart_gym.envs.card import EnvCard
from stewart_gym.envs.checks import vector_option
from stewart_gym.envs.keywords import typed_keywords
from stewart_gym.envs.leg_sensing import LegSensorPose
from stewart_gym.envs.platform_parts import Leg, Platform
from stewart_gym.envs.pose_env import ORIENTATION_KERNEL, PoseTrackingEnv
from stewart_gym.models.platform_model import StewartPlatformModel
from stewart_gym.models.rotations import rpy_to_matrix
from stewart_gym.scenarios import WrenchSchedule, platform_disturbance
from stewart_gym.sim.ups_platform import UPSPlatformSim
from stewart_gym.tasks.learning import LearningDeclaration, PoseStartSpread, state_block_features
from stewart_gym.tasks.pose_layouts import LEG_LAYOUT, POSE_BOUNDS
from stewart_gym.tasks.pose_learning import UPS_TRAINING_STARTS, constant_hold, ups_learning
from stewart_gym.tasks.pose_tracking import PoseState
from stewart_gym.tasks.references import REFERENCE_NAMES, PoseReference
from stewart_gym.validation import ConfigurationError


class LegPlatformEnv(PoseTrackingEnv[StewartPlatformModel, UPSPlatformSim]):
    """Base of the U-P-S leg envs (see the module docstring): a leg env's constructor declares its
    leg's keywords only (the platform's are declared here, the common ones by ``SimEnv``), takes
    them all with ``shared = self._take_keywords(locals())``, builds its
    :class:`~stewart_gym.envs.platform_parts.Leg` on ``self.platform`` and calls :meth:`_assemble`."""

    #: an episode ends beyond 0.3 m or 30° of pose error (``"divergence"``)
    failure_bounds: ClassVar[dict[str, float]] = {
        "position_error": 0.3,
        "orientation_error": math.radians(30),
    }
    card: ClassVar[EnvCard] = replace(
        PoseTrackingEnv.card,
        common_defaults={"observation": "pose"},
        mode_keywords={"observation": ("pose", "leg_lengths")},
    )
    _leg_pose: LegSensorPose
    #: the platform this env was built on (its keywords)
    platform: Platform
    #: the legs this env was assembled from
    leg: Leg
    #: the training tasks a learner draws (:class:`~stewart_gym.tasks.learning.PoseStartSpread`;
    #: None: the env's own task only)
    training_starts: ClassVar[PoseStartSpread | None] = UPS_TRAINING_STARTS

    @typed_keywords
    def __init__(
        self,
        *,
        platform_mass: float = 150.0,
        platform_inertia: tuple[float, float, float] = (13.0, 13.0, 11.0),
        stroke: tuple[float, float] = (0.8, 1.3),
        solver_iterations: int = 50,
        gap_tolerance: float = 0.002,
        leg_length_noise: float = 1e-4,
        leg_rate_noise: float = 2e-3,
        **common: Any,
    ) -> None:
        """Take the keywords every leg platform has, declared once here (its
        :class:`~stewart_gym.envs.platform_parts.Platform`, checked, in ``self.platform``), then
        those every env has (:meth:`SimEnv.__init__ <stewart_gym.envs.base.SimEnv.__init__>`). A
        leg env's constructor passes its ``**common`` here first (:meth:`_take_keywords`)."""
        self.platform = Platform(
            platform_mass, platform_inertia, stroke, solver_iterations, gap_tolerance,
            leg_length_noise, leg_rate_noise,
        )  # fmt: skip
        SimEnv.__init__(self, **common)

    def _take_keywords(self, arguments: dict[str, Any]) -> CommonKeywords:
        """As :meth:`SimEnv._take_keywords <stewart_gym.envs.base.SimEnv._take_keywords>`, the
        platform keywords taken too (into ``self.platform``), and the observation mode and the
        ``reference`` keyword (a name of :data:`~stewart_gym.tasks.references.REFERENCE_NAMES`, or
        a ``PoseReference``) checked before anything is built."""
        shared = super()._take_keywords(arguments)
        modes = self.card.mode_keywords["observation"]
        self._check_choices(modes, arguments["reference"], REFERENCE_NAMES, self.platform.solver_iterations)
        return shared

    def _take_common(self, keywords: dict[str, Any]) -> None:
        LegPlatformEnv.__init__(self, **keywords)

    def _assemble(
        self,
        platform: Platform,
        leg: Leg,
        reference: str | PoseReference,
        reference_kwargs: dict[str, Any] | None,
        loads: WrenchSchedule | None = None,
        position_kernel: tuple[float, float] = (0.1, 0.001),
        orientation_kernel: tuple[float, float] = ORIENTATION_KERNEL,
    ) -> None:
        """Compose the env from its parts (after ``_take_keywords``): the observation (the
        leg's pose layout, or the leg-sensor layout, ended by the leg's observed state blocks),
        the pose task on the named references with the reward kernels (m and rad, wide and
        narrow), the scenario (``loads`` for ``disturbance``, by default a step of the
        platform's weight, the payload error, the leg sensors' and the observed blocks' noise),
        the simulator and the leg sensing."""
        shared, model = self.common, leg.model
        if loads is None:
            loads = platform_disturbance(platform.mass * model.gravity)
        layout = leg.pose_layout if shared.observation == "pose" else LEG_LAYOUT
        blocks = leg.actuator.state_blocks
        self._spaces(*with_state_blocks(layout, POSE_BOUNDS, ("leg_lengths",), blocks, leg.observed_blocks))
        #: the actuator state blocks in the observation, with their units and learning scales
        self.observation_state_blocks = pick_blocks(blocks, leg.observed_blocks)
        self.leg, self.gap_tolerance = leg, platform.gap_tolerance
        sizes = {reference: dict(reference_kwargs or {})} if isinstance(reference, str) else {}
        self._pose_task(
            model.home_position, reference, REFERENCE_NAMES, sizes, position_kernel, orientation_kernel
        )
        noise = (
            ("leg_lengths", platform.leg_length_noise, 6),
            ("leg_rates", platform.leg_rate_noise, 6),
            *((name, leg.block_noise, 6) for name in leg.observed_blocks),
        )
        chosen, truth = self._platform_scenario(loads, noise)
        simulated = model
        if leg.rod_mass_follows_payload:
            rod_truth = 1.0 if chosen.truth is None else float(chosen.truth.scale)
            legs = dataclasses.replace(model.legs, rod_mass=model.legs.rod_mass * rod_truth)
            simulated = dataclasses.replace(model, legs=legs)
        keywords = self._sim_keywords(model, truth, platform.solver_iterations)
        sim = UPSPlatformSim(simulated, leg.actuator, **keywords)
        self._compose(model, sim, chosen, shared.perturbations.action_channel(model.control_dt))
        self._leg_pose = LegSensorPose(model.geometry)

    def _begin_episode(self, options: dict[str, Any]) -> None:
        reference = self.task.reference
        assert reference is not None, "the task begins the episode"
        start = reference.evaluate(0.0)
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
        self.sim.reset(position, rotation, velocity, angular_velocity)  # also clears the wrench
        self._start_actuators()
        self._leg_pose.reset(position, rotation)

    def _start_actuators(self) -> None:
        """Put the actuators in their state at the start of an episode (after the mechanism is
        placed; the sim's reset has cleared them): holding the static leg forces of the initial
        pose where the leg ``starts_loaded``."""
        if self.leg.starts_loaded:
            state = self.sim.state
            self.sim.reset_actuator(self.model.gravity_leg_forces(state.position, state.rotation))

    def _mechanism_info(self, info: dict[str, Any], state: Any) -> None:
        """Add the leg env's own ``info`` entries from the simulator ``state``: the leg forces and
        the observed actuator state blocks."""
        info["leg_forces"] = state.efforts.copy()
        for name in self.leg.observed_blocks:
            info[name] = state.actuator_state[name].copy()

    def _sense(self) -> PoseState:
        state = self.sim.state
        lengths, rates = state.drive_positions, state.drive_rates
        velocity, angular_velocity = state.velocity, state.angular_velocity
        actuator_state = state.actuator_state
        measured_pose = None
        if self.scenario.noise is not None:  # the pose and twist a platform computes from its legs
            draws = self.scenario.noise.draw(self.np_random)
            lengths, rates = lengths + draws["leg_lengths"], rates + draws["leg_rates"]
            actuator_state = {
                name: value + draws[name] if name in draws else value
                for name, value in actuator_state.items()
            }
            position, rotation, twist = self._leg_pose.estimate(
                lengths, rates, state.position, state.rotation
            )
            measured_pose = (position, rotation)
            velocity, angular_velocity = twist[:3], twist[3:]
        sensors = {
            "velocity": velocity,
            "angular_velocity": angular_velocity,
            "leg_lengths": lengths,
            "leg_rates": rates,
            **actuator_state,
        }
        gap = self.sim.largest_loop_closure_gap()
        return self.task.state_at(
            self.time, state.position, state.rotation, sensors, state.efforts, gap, measured_pose
        )

    def learning_declaration(self) -> LearningDeclaration:
        """What a learner sees (:mod:`stewart_gym.tasks.pose_learning`): the U-P-S platform's
        features in this observation mode, the leg rates where the pose layout has them, the
        actuator's state blocks in the observation, the holding action as the prior, and the
        task-space action where the legs take forces."""
        layout = self.observation_layout
        return ups_learning(
            self.model,
            layout,
            self.observation_mode,
            constant_hold(self.hold_action()),
            leg_rates_in_pose="leg_rates" in layout,
            wrench=self.model.effort_unit == "N",
            extra_states=state_block_features(getattr(self, "observation_state_blocks", ())),
            training_starts=self.training_starts,
        )

    def _platform_limit(self) -> str | None:
        return self._stroke_limit()
