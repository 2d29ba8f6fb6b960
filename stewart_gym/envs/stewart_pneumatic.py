"""``stewart_gym/StewartPneumatic-v0``: pose tracking with a 6-6 Stewart platform on pneumatic legs."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from gymnasium.utils import EzPickle

from stewart_gym.actuators.pneumatic import PRESSURE_BLOCKS, PneumaticActuator
from stewart_gym.envs.checks import non_negative
from stewart_gym.envs.doc_blocks import with_doc_blocks
from stewart_gym.envs.keywords import typed_keywords
from stewart_gym.envs.leg_platform import LegPlatformEnv
from stewart_gym.envs.platform_parts import Leg, Platform, leg_spec
from stewart_gym.envs.pose_env import POSE_INFO_KEYS
from stewart_gym.models.platform_model import StewartPlatformModel
from stewart_gym.models.pneumatic import PneumaticLegSpec, Seed002LegModel
from stewart_gym.models.pneumatic_platform import PneumaticPlatformModel
from stewart_gym.scenarios import WrenchEvent, WrenchSchedule
from stewart_gym.tasks.pose_layouts import POSE_RATES_LAYOUT
from stewart_gym.tasks.references import PoseReference

#: position (m) and orientation (rad) kernels of the reward, wide and narrow: the posture
#: platform's narrow ones (1 mm, 0.1°) are below what pneumatic legs reach, and under them the
#: shut valves (134 mm off the circle, the orientation held exactly) out-earned every tracking
#: controller
REWARD_KERNELS = ((0.1, 0.005), (math.radians(10.0), math.radians(1.0)))

#: ``observation="pose"`` before the pressure blocks: the posture layout with the leg rates
PNEUMATIC_POSE_LAYOUT = POSE_RATES_LAYOUT


@with_doc_blocks
class StewartPneumaticEnv(LegPlatformEnv, EzPickle):
    """Pose tracking with a 6-6 U-P-S Stewart platform whose legs are pneumatic cylinders.

    ## Description
    Seed 002's system: a Gough-Stewart platform driven by six double-acting pneumatic cylinders,
    each fed by a proportional valve. The mechanism, payload, pose references and scenarios are
    those of ``StewartPosture-v0`` (150 kg payload on the motion-simulator 6-6 layout, PyBullet
    closed chain); each leg's axial force is the pressure force of its cylinder, integrated at
    the physics rate by :class:`~stewart_gym.actuators.pneumatic.PneumaticActuator`: adiabatic
    chambers whose volumes follow the piston, valve mass flow by the compressible orifice law
    (Richer & Hurmuzlu 2000, choked below the pressure ratio 0.528), a 1.6 ms spool lag, viscous
    and Coulomb piston friction. Defaults (:mod:`stewart_gym.models.pneumatic`, each with its
    source): 63 mm bore, 20 mm through rod (equal areas, as seed 002 assumes), 0.5 m stroke, 6 bar
    absolute supply, a 700 l/min valve. Air is a soft spring: the leg's natural frequency on this
    payload is about 3 Hz.

    The nominal model ``env.unwrapped.model`` (:class:`~stewart_gym.models.pneumatic_platform.
    PneumaticPlatformModel`) carries the platform's data and seed 002's linear leg model (mass
    flow linear in the valve command, its Eq. 20 coefficients a, b, c, d frozen at home), so
    that the paper's controllers meet a genuinely richer plant.

    ## Action Space
    ``Box(-1, 1, (6,), float32)``: valve commands; ``u_i = ±1`` is ``±5 V`` about the valve's
    null, the spool fully open (``+1`` feeds the extend chamber from supply and vents the
    retract chamber). Out-of-range actions are clipped; NaN/inf or a wrong shape raises
    ``ValueError``.

    ## Observation Space
    ``observation="pose"`` (default), 54 float32 values, world axes:

    | index | quantity | unit |
    |---|---|---|
    {{POSE_OBSERVATION_ROWS}}
    | 36-41 | measured leg rates | m/s |
    | 42-47 | extend-chamber pressures p_p (absolute) | Pa |
    | 48-53 | retract-chamber pressures p_n (absolute) | Pa |

    ``observation="leg_lengths"`` (output feedback), 42 values: leg lengths (m), leg rates (m/s),
    the reference block (as indices 12-29 above), then the two pressure blocks (Pa). The layout
    is published as ``env.unwrapped.observation_layout``; the pressure blocks are the actuator's
    published state blocks (:attr:`PneumaticActuator.state_blocks`, with their learning scales).
    In the ``noise`` scenario the leg and pressure sensors are noisy and the pose and twist come
    from forward kinematics of the leg sensors.

    ## Rewards
    ``r = reward_alive + reward_position + reward_orientation + reward_effort`` with
    ``reward_alive = 1``, ``reward_position = K(|e_p|; 100 mm, 5 mm)``, ``reward_orientation =
    K(|e_R|; 10°, 1°)``, ``K(e; w, n) = 0.5 exp(-e/w) + 0.5 exp(-e/n)``, and ``reward_effort =
    -0.05 mean(u²)`` (valve opening). The narrow kernels are five and ten times
    ``StewartPosture-v0``'s, scaled to the millimetre errors pneumatic legs reach: with the
    posture ones, shut valves (the platform held still, 134 mm off the circle, its orientation
    exact) out-earned every tracking controller. Every step earns at least 0.95, so ending an
    episode early always lowers the return.

    ## Starting State
    The platform starts at rest at the reference's pose at t = 0 with every valve shut and each
    leg's chambers at ``rest_pressure ± Δp/2``, the pressure difference that holds the nominal
    platform there (the valve at null then holds it until the air is disturbed). ``reset``
    options as ``StewartPosture-v0``: ``reference``, ``initial_position``, ``initial_rpy``,
    ``initial_velocity``, ``initial_angular_velocity``.

    ## Episode End
    {{LEG_EPISODE_END}}

    ## Scenarios (seed 002's three phases)
    - ``nominal``: phase I.
    - ``disturbance``: phase II, a vertical (downward) force impulse of ``impulse`` N s delivered
      over one control step at each of ``impulse_times`` (0.2 s and 0.5 s: seed 002 applies its
      "unit impulse" at 0.5 s to FL and at 0.2 s to SMC; here both controllers get both). The
      paper's impulse has no physical unit; 60 N s is the size of ``StewartPosture-v0``'s lateral
      knock (0.04 times the payload's weight, in N s), a 0.4 m/s kick of the 150 kg payload.
    - ``uncertainty``: phase III, the moving masses heavier by ``mass_error`` (0.10): the payload
      (with its inertia) and each leg's piston rod, the cylinder's moving mass of seed 002.
    - ``noise``: leg sensors as ``StewartPosture-v0`` and pressure transducers with
      ``pressure_noise`` (500 Pa) standard deviation.

    ## Evaluation protocols

    {{POSE_PROTOCOLS}}

    ## Arguments
    | parameter | type | default | description |
    |---|---|---|---|
    {{LEG_PLATFORM_ARGUMENTS}}
    | ``stroke`` | tuple[float, float] | (0.8, 1.3) | shortest and longest leg (the piston's ends), m |
    | ``bore`` | float | 0.063 | cylinder bore, m |
    | ``rod_diameter`` | float | 0.02 | through-rod diameter, m |
    | ``supply_pressure`` | float | 600000.0 | supply, Pa absolute (exhaust: the atmosphere) |
    | ``rest_pressure`` | float or None | None | mean chamber pressure at reset, Pa (None: midway, 3.51e5) |
    | ``valve_area`` | float | 1e-05 | valve's effective orifice area at full opening, m² |
    | ``valve_time_constant`` | float | 0.0016 | spool lag, s |
    | ``dead_volume`` | float | 5e-05 | dead volume of each chamber, m³ |
    | ``viscous_friction`` | float | 50.0 | piston viscous friction, N s/m |
    | ``coulomb_friction`` | float | 20.0 | piston Coulomb friction, N |
    | ``impulse`` | float | 60.0 | ``disturbance``: downward impulse at each time, N s |
    | ``impulse_times`` | tuple[float, float] | (0.2, 0.5) | ``disturbance``: the impulses' times, s |
    | ``pressure_noise`` | float | 500.0 | ``noise`` scenario: pressure transducer sigma, Pa |
    {{SHARED_ARGUMENTS}}
    | ``control_dt`` | float | 0.01 | control step, s |
    | ``physics_dt`` | float | 0.001 | physics and pressure-integration step, s; divides ``control_dt`` |
    | ``mass_error`` | float | 0.1 | ``uncertainty``: payload and piston rods this fraction heavier |
    | ``actuator_lag`` | float | 0.0 | robustness: action-channel command lag, s (beside the spool lag) |

    ``reference_kwargs`` (None: the reference's own defaults) are keywords of the named reference,
    e.g. ``{"radius": 0.05}`` for the circle; see :mod:`stewart_gym.tasks.references`. The leg's
    data default to the figures of :mod:`stewart_gym.models.pneumatic`, each with its source.

    ## Robustness keywords
    Those of every env (:mod:`stewart_gym.envs.perturbations`, swept by ``stewart-gym
    robustness``): ``mass_scale`` (the simulated payload), ``noise_scale``, ``disturbance_scale``
    (the impulses), ``actuator_lag`` (a first-order lag of the valve command in the action
    channel, on top of the spool's own) and ``control_delay``. Every default leaves the env as it
    was.

    ## Version History
    - v0: first release.
    """

    info_keys = (*POSE_INFO_KEYS, "leg_forces", *PRESSURE_BLOCKS)
    #: valves at null trap the air, which holds the platform (the contract suite runs it a whole
    #: episode)
    zero_action_is_stable = True
    #: its shipped agents learned on the evaluated task only
    training_starts = None

    @typed_keywords
    def __init__(
        self,
        reference: str | PoseReference = "circle",
        bore: float = 0.063,
        rod_diameter: float = 0.020,
        supply_pressure: float = 6.0e5,
        rest_pressure: float | None = None,
        valve_area: float = 1.0e-5,
        valve_time_constant: float = 1.6e-3,
        dead_volume: float = 50e-6,
        viscous_friction: float = 50.0,
        coulomb_friction: float = 20.0,
        impulse: float = 60.0,
        impulse_times: tuple[float, float] = (0.2, 0.5),
        pressure_noise: float = 500.0,
        reference_kwargs: dict[str, Any] | None = None,
        **common: Any,
    ) -> None:
        shared = self._take_keywords(locals())
        arguments = locals()
        for name in ("pressure_noise", "impulse"):
            non_negative(name, arguments[name])
        for t in impulse_times:
            non_negative("impulse_times", t)
        spec = leg_spec(PneumaticLegSpec, arguments)
        platform = self.platform
        actuator = PneumaticActuator(spec, platform.stroke, rest_pressure)
        model = self._nominal_model(spec, actuator.rest_pressure, platform, shared)
        leg = Leg(
            actuator, model, PRESSURE_BLOCKS, pressure_noise, POSE_RATES_LAYOUT,
            starts_loaded=True, rod_mass_follows_payload=True,
        )  # fmt: skip
        loads = self._impulses(impulse, impulse_times, shared.control_dt)
        self._assemble(platform, leg, reference, reference_kwargs, loads, *REWARD_KERNELS)

    @staticmethod
    def _nominal_model(
        spec: PneumaticLegSpec, rest_pressure: float, platform: Platform, shared: Any
    ) -> PneumaticPlatformModel:
        """The platform's nominal model with seed 002's leg constants at home, where each leg
        holds its share of the static load."""
        keywords = platform.model_keywords(spec.peak_force, shared)
        rigid = StewartPlatformModel(**keywords)
        home = rigid.home_position
        forces = rigid.gravity_leg_forces(home, np.eye(3))
        length = float(rigid.geometry.leg_lengths(home, np.eye(3)).mean())
        leg = Seed002LegModel.at_operating_point(
            spec, length, platform.stroke, float(forces.mean()), rest_pressure
        )
        return PneumaticPlatformModel(**keywords, pneumatic=leg)

    @staticmethod
    def _impulses(impulse: float, times: tuple[float, float], control_dt: float) -> WrenchSchedule:
        """Seed 002's phase II: a downward force of ``impulse / control_dt`` over the one control
        step that starts at each time (the event lasts half a step so that exactly one step's
        clock, ``k · control_dt``, falls in it; the env holds the force for that whole step)."""
        force = (0.0, 0.0, -impulse / control_dt)
        events = tuple(WrenchEvent(float(t), 0.5 * control_dt, force, (0.0, 0.0, 0.0)) for t in times)
        return WrenchSchedule(events)
