"""``stewart_gym/StewartVibration-v0``: active vibration isolation with a hexapod on a shaking base."""

from __future__ import annotations

from dataclasses import replace
from typing import Any, ClassVar

from gymnasium.utils import EzPickle

from stewart_gym.envs.card import EnvCard
from stewart_gym.envs.checks import check_solver_iterations, positive, vector_option
from stewart_gym.envs.doc_blocks import with_doc_blocks
from stewart_gym.envs.isolation_env import IsolationEnv
from stewart_gym.envs.keywords import typed_keywords
from stewart_gym.models.isolator import IsolatorModel
from stewart_gym.models.rotations import rpy_to_matrix
from stewart_gym.scenarios.isolator import isolator_scenario, sensor_noise
from stewart_gym.sim.isolator_sim import IsolatorSim
from stewart_gym.tasks.isolation import (
    SENSOR_BOUNDS,
    SENSOR_LAYOUTS,
    START_LIMITS,
    IsolationState,
    IsolationTask,
    sensor_layout,
)
from stewart_gym.tasks.isolation_learning import isolation_learning
from stewart_gym.tasks.learning import LearningDeclaration
from stewart_gym.validation import contains_nan

#: the largest gap of a payload joint before the episode ends (``"loop_closure"``), m
LOOP_CLOSURE_LIMIT = 1e-3


@with_doc_blocks
class StewartVibrationEnv(IsolationEnv[IsolatorModel, IsolatorSim], EzPickle):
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

    ## Evaluation protocols

    ``paper`` (``stewart-gym compare --protocol paper``): the task above, the same every episode
    (the seed draws only the sensor noise). ``benchmark`` (the default of ``compare``): each episode
    draws a broadband base excitation, rms 0.5-1.5 x the level, on x, y, z or xyz, with fresh
    phases, from the test distribution; training draws (``stewart-gym train --protocol benchmark``)
    rms 0.3-1.8 x, a quarter of them single 5-100 Hz sines, from another random stream
    (:mod:`stewart_gym.protocols`, ranges in :mod:`stewart_gym.tasks.distributions`).

    {{SCENARIO_MAGNITUDES}}

    ## Arguments
    | parameter | type | default | description |
    |---|---|---|---|
    | ``excitation`` | str | "random" | random, sweep, stepped_sine, sine, ramp or none (below) |
    | ``axis`` | str | "xyz" | excited axes |
    | ``excitation_level`` | float | 0.5 | "random": RMS, "sine": amplitude, m/s² |
    | ``sine_frequency`` | float | 20.0 | "sine": frequency, Hz |
    | ``force_limit`` | float | 500.0 | leg force at action ±1, N |
    | ``damping_ratio`` | float | 0.02 | the legs' passive damping ratio |
    | ``leg_stroke`` | float | 0.025 | leg deflection that ends the episode, m |
    | ``force_noise`` | float | 0.5 | ``noise``: force sensor sigma, N |
    | ``acceleration_noise`` | float | 0.05 | ``noise``: accelerometer sigma, m/s² |
    | ``gyro_noise`` | float | 0.002 | ``noise``: gyro sigma, rad/s |
    | ``solver_iterations`` | int | 30 | PyBullet constraint solver iterations |
    | ``observation`` | str | "forces" | observation mode (see Observation Space) |
    | ``scenario`` | str | "nominal" | "nominal", "disturbance", "uncertainty" or "noise" (below) |
    | ``control_dt`` | float | 0.001 | control step, s |
    | ``physics_dt`` | float | 0.00025 | physics step, s; divides ``control_dt`` |
    | ``mass_error`` | float | 0.2 | ``uncertainty``: payload this fraction heavier, inertia alike |
    {{ROBUSTNESS_TABLE_ARGUMENTS}}

    Excitations: "random" is band-limited random, ``excitation_level`` m/s² RMS, 5-200 Hz; "sweep" a
    25 milli-g log sweep 5-200 Hz in 0.5 s; "sine" ``excitation_level`` amplitude at
    ``sine_frequency``; "ramp" a 20 g quasi-static ramp. Any other keyword raises ``TypeError``.
    Scenarios: ``disturbance`` adds force pulses on the payload
    (:func:`~stewart_gym.scenarios.isolator.payload_pulses`), ``noise`` adds Gaussian sensor noise.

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
    - v0 (standard gravity): g = 9.80665 m/s², the package's one gravity (was 9.81); the figures
      move in their last printed digit at most.
    """

    #: The springs carry the payload: a zero-action episode runs to truncation.
    zero_action_is_stable: ClassVar[bool] = True
    card: ClassVar[EnvCard] = replace(
        IsolationEnv.card,
        common_defaults={
            "observation": "forces",
            "control_dt": 0.001,
            "physics_dt": 0.00025,
            "mass_error": 0.2,
        },
        mode_keywords={"observation": tuple(SENSOR_LAYOUTS)},
    )
    #: the keys of every ``info`` this env returns (:mod:`stewart_gym.info_keys`)
    info_keys: ClassVar[tuple[str, ...]] = (
        "time", "reward_alive", "reward_linear", "reward_angular", "reward_effort", "termination",
        "leg_forces", "sensor_forces", "leg_deformations", "payload_acceleration", "base_acceleration",
        "isolation_accelerations", "payload_angular_velocity", "payload_offset", "payload_rpy",
        "loop_closure_gap",
    )  # fmt: skip

    @typed_keywords
    def __init__(
        self,
        excitation: str = "random",
        axis: str = "xyz",
        excitation_level: float = 0.5,
        sine_frequency: float = 20.0,
        force_limit: float = 500.0,
        damping_ratio: float = 0.02,
        leg_stroke: float = 0.025,
        force_noise: float = 0.5,
        acceleration_noise: float = 0.05,
        gyro_noise: float = 0.002,
        solver_iterations: int = 30,
        **common: Any,
    ) -> None:
        shared = self._take_keywords(locals())
        self._spaces(sensor_layout(shared.observation), SENSOR_BOUNDS)
        self.task = IsolationTask(excitation, axis, float(excitation_level), float(sine_frequency))
        self.leg_stroke = positive("leg_stroke", leg_stroke)
        noise = sensor_noise(force_noise, acceleration_noise, gyro_noise)
        check_solver_iterations(solver_iterations)
        positive("physics_dt", shared.physics_dt)
        base = IsolatorModel()
        model = IsolatorModel(
            legs=replace(base.legs, damping_ratio=float(damping_ratio)),
            force_limit=float(force_limit),
            control_dt=shared.control_dt,
            physics_dt=shared.physics_dt,
        )
        perturbations = shared.perturbations
        chosen = isolator_scenario(
            shared.scenario, model, shared.mass_error, noise, perturbations.scenario_levels()
        )
        scale = (1.0 if chosen.truth is None else chosen.truth.scale) * perturbations.mass_scale
        sim = IsolatorSim(
            model,
            payload_mass_scale=scale,
            solver_iterations=int(solver_iterations),
            gui=shared.render_mode == "human",
        )
        self._compose(model, sim, chosen, perturbations.action_channel(model.control_dt))

    # ------------------------------------------------------------------ SimEnv hooks
    def _begin_episode(self, options: dict[str, Any]) -> None:
        excitation = self.task.episode_excitation
        start = {name: vector_option(options, name, None) for name in START_LIMITS}
        if start["initial_position"] is not None:
            start["initial_position"] = start["initial_position"] - self.model.home_position
        self.task.check_start(start, options)
        rpy = start["initial_rpy"]
        self.sim.reset(
            excitation,
            start["initial_position"],
            None if rpy is None else rpy_to_matrix(*rpy),
            start["initial_velocity"],
            start["initial_angular_velocity"],
        )  # the reset also clears the external wrench

    def learning_declaration(self) -> LearningDeclaration:
        """What a learner sees (:mod:`stewart_gym.tasks.isolation_learning`) in this observation
        mode: the high-passed forces as errors, no holding effort."""
        return isolation_learning(self.observation_layout, self.observation_mode)

    def _sense(self) -> IsolationState:
        noise = self.scenario.noise
        draw = None if noise is None else noise.draw(self.np_random)
        return IsolationState(self.sim.state, draw, self.sim.loop_closure_gap())

    def _mechanism_limit(self, state: IsolationState) -> str | None:
        deformations = state.sensors.leg_deformations.tolist()
        # on floats, as np.maximum.reduce(np.abs(.)): a NaN among them sets no limit
        if not contains_nan(deformations) and max(abs(d) for d in deformations) > self.leg_stroke:
            return "stroke_limit"
        if state.loop_closure_gap > LOOP_CLOSURE_LIMIT:
            return "loop_closure"
        return None
