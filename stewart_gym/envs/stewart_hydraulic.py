"""``stewart_gym/StewartHydraulic-v0``: pose tracking with a 6-6 Stewart platform on electrohydraulic legs."""

from __future__ import annotations

from typing import Any

from gymnasium.utils import EzPickle

from stewart_gym.actuators.hydraulic import PRESSURE_BLOCKS, HydraulicActuator
from stewart_gym.envs.checks import non_negative
from stewart_gym.envs.doc_blocks import with_doc_blocks
from stewart_gym.envs.keywords import typed_keywords
from stewart_gym.envs.leg_platform import LegPlatformEnv
from stewart_gym.envs.platform_parts import Leg, Platform, leg_spec
from stewart_gym.envs.pose_env import POSE_INFO_KEYS
from stewart_gym.models.hydraulic import LITRE_PER_MINUTE, HydraulicLegSpec
from stewart_gym.models.hydraulic_platform import HydraulicPlatformModel
from stewart_gym.tasks.pose_layouts import POSE_RATES_LAYOUT
from stewart_gym.tasks.references import PoseReference


@with_doc_blocks
class StewartHydraulicEnv(LegPlatformEnv, EzPickle):
    """Pose tracking with a 6-6 U-P-S Stewart platform whose legs are valve-controlled cylinders.

    ## Description
    Seed 001's hydraulic platform (chapter 4): a Gough-Stewart platform driven by six single-rod
    cylinders, each behind a critical-centre four-way servovalve. The mechanism, payload, pose
    references, reward and scenarios are those of ``StewartPosture-v0`` (150 kg payload on the
    motion-simulator 6-6 layout, PyBullet closed chain); each leg's axial force is the pressure
    force of its cylinder, integrated at the physics rate by
    :class:`~stewart_gym.actuators.hydraulic.HydraulicActuator`: Merritt's servovalve and
    cylinder equations (turbulent orifices to supply and tank, chamber continuity with a 1 GPa
    bulk modulus and volumes that follow the piston, internal leakage, viscous and Coulomb piston
    friction), a first-order spool. The thesis' §4.1 and its parameter tables are missing from
    our copy, so the leg's data are those of :mod:`stewart_gym.models.hydraulic`, each with its
    source: 63 mm bore, 35 mm rod, 14 MPa supply, a 38 l/min valve (rated at 70 bar), 3 ms
    spool. The oil is a stiff spring: with the valves shut, the platform's hydraulic modes lie
    between 264 and 748 rad/s (the heave mode at 633 rad/s, which the simulation reproduces
    within 2 %), above the Nyquist frequency of the 100 Hz control rate (314 rad/s); the seals'
    friction damps them. A controller at this rate meets them as a fast plant it cannot cancel,
    as the digital controller of a simulator leg does.

    The nominal model ``env.unwrapped.model`` (:class:`~stewart_gym.models.hydraulic_platform.
    HydraulicPlatformModel`) carries the platform's data and the leg's
    (:class:`~stewart_gym.models.hydraulic.HydraulicLegSpec`, the same figures the simulated legs
    use: a controller designer's data sheet).

    ## Action Space
    ``Box(-1, 1, (6,), float32)``: servovalve commands, the spool's set point as a fraction of
    full opening, reported as the valve current (``±1`` is ``±15 mA``; ``+1`` opens the cap
    chamber A to supply and the rod chamber B to tank: the leg extends). Out-of-range actions are clipped;
    NaN/inf or a wrong shape raises ``ValueError``.

    ## Observation Space
    ``observation="pose"`` (default), 54 float32 values, world axes:

    | index | quantity | unit |
    |---|---|---|
    {{POSE_OBSERVATION_ROWS}}
    | 36-41 | measured leg rates | m/s |
    | 42-47 | cap-chamber pressures p_A (gauge) | Pa |
    | 48-53 | rod-chamber pressures p_B (gauge) | Pa |

    ``observation="leg_lengths"`` (output feedback: the LVDTs and the pressure transducers, as
    in the thesis), 42 values: leg lengths (m), leg rates (m/s), the reference block (as indices
    12-29 above), then the two pressure blocks (Pa). The layout is published as
    ``env.unwrapped.observation_layout``; the pressure blocks are the actuator's published state
    blocks (:attr:`HydraulicActuator.state_blocks`, with their learning scales). In the
    ``noise`` scenario the leg and pressure sensors are noisy and the pose and twist come from
    forward kinematics of the leg sensors.

    ## Rewards
    As ``StewartPosture-v0``: ``r = reward_alive + reward_position + reward_orientation +
    reward_effort`` with ``reward_alive = 1``, ``reward_position = K(|e_p|; 100 mm, 1 mm)``,
    ``reward_orientation = K(|e_R|; 10°, 0.1°)``, ``K(e; w, n) = 0.5 exp(-e/w) + 0.5
    exp(-e/n)``, and ``reward_effort = -0.05 mean(u²)`` (valve opening). Every step earns at
    least 0.95, so ending an episode early always lowers the return.

    ## Starting State
    The platform starts at rest at the reference's pose at t = 0 with every valve shut and each
    leg's chambers at the pressures whose force holds the nominal platform there, their mean
    midway between supply and tank. ``reset`` options as ``StewartPosture-v0``:
    ``reference``, ``initial_position``, ``initial_rpy``, ``initial_velocity``,
    ``initial_angular_velocity``.

    ## Episode End
    {{LEG_EPISODE_END}}

    ## Scenarios
    {{POSTURE_SCENARIOS}}
    The pressure transducers have ``pressure_noise`` standard deviation in ``noise``, 0.2 % of a
    250 bar transducer's span (a class-0.5 transducer's accuracy is 0.5 % of span, its noise
    below that).

    ## Evaluation protocols

    {{POSE_PROTOCOLS}}

    ## Arguments
    | parameter | type | default | description |
    |---|---|---|---|
    {{LEG_PLATFORM_ARGUMENTS}}
    | ``stroke`` | tuple[float, float] | (0.8, 1.3) | shortest and longest leg (the piston's ends), m |
    | ``bore`` | float | 0.063 | cylinder bore, m |
    | ``rod_diameter`` | float | 0.035 | piston rod diameter, m |
    | ``supply_pressure`` | float | 14000000.0 | supply, Pa gauge (tank at 0) |
    | ``rated_flow`` | float | 38.0 | valve flow at the 70 bar rated drop, l/min |
    | ``spool_time_constant`` | float | 0.003 | servovalve spool lag, s |
    | ``bulk_modulus`` | float | 1000000000.0 | oil's effective bulk modulus, Pa |
    | ``dead_volume`` | float | 0.0003 | dead volume of each chamber, m³ |
    | ``internal_leakage`` | float | 1e-13 | cross-piston leakage coefficient, (m³/s)/Pa |
    | ``viscous_friction`` | float | 1000.0 | piston viscous friction, N s/m |
    | ``coulomb_friction`` | float | 150.0 | piston Coulomb friction, N |
    | ``pressure_noise`` | float | 50000.0 | ``noise`` scenario: pressure transducer sigma, Pa |
    {{SHARED_ARGUMENTS}}
    | ``control_dt`` | float | 0.01 | control step, s |
    | ``physics_dt`` | float | 0.001 | physics and pressure-integration step, s; divides ``control_dt`` |
    | ``mass_error`` | float | 0.1 | ``uncertainty``: simulated payload this fraction heavier |
    | ``actuator_lag`` | float | 0.0 | robustness: action-channel command lag, s (beside the spool lag) |

    ``reference_kwargs`` (None: the reference's own defaults) are keywords of the named reference,
    e.g. ``{"radius": 0.05}`` for the circle; see :mod:`stewart_gym.tasks.references`.

    ## Robustness keywords
    Those of every env (:mod:`stewart_gym.envs.perturbations`, swept by ``stewart-gym
    robustness``): ``mass_scale``, ``noise_scale``, ``disturbance_scale``, ``actuator_lag`` (a
    first-order lag of the valve command in the action channel, on top of the spool's own) and
    ``control_delay``. Every default leaves the env as it was.

    ## Version History
    - v0: first release.
    """

    info_keys = (*POSE_INFO_KEYS, "leg_forces", *PRESSURE_BLOCKS)
    #: valves at null trap the oil, which holds the platform (the contract suite runs it a whole
    #: episode)
    zero_action_is_stable = True

    @typed_keywords
    def __init__(
        self,
        reference: str | PoseReference = "circle",
        bore: float = 0.063,
        rod_diameter: float = 0.035,
        supply_pressure: float = 14.0e6,
        rated_flow: float = 38.0,
        spool_time_constant: float = 3.0e-3,
        bulk_modulus: float = 1.0e9,
        dead_volume: float = 0.3e-3,
        internal_leakage: float = 1.0e-13,
        viscous_friction: float = 1000.0,
        coulomb_friction: float = 150.0,
        pressure_noise: float = 5.0e4,
        reference_kwargs: dict[str, Any] | None = None,
        **common: Any,
    ) -> None:
        shared = self._take_keywords(locals())
        spec = leg_spec(HydraulicLegSpec, locals(), rated_flow=rated_flow * LITRE_PER_MINUTE)
        leg = hydraulic_leg(self.platform, spec, shared, pressure_noise)
        self._assemble(self.platform, leg, reference, reference_kwargs)


def hydraulic_leg(platform: Platform, spec: HydraulicLegSpec, timing: Any, pressure_noise: float) -> Leg:
    """Six servo-valve cylinders of ``spec`` on ``platform`` (``timing``: its control and physics
    steps), their chamber pressures observed with ``pressure_noise`` Pa in the ``noise``
    scenario and started at the static leg forces."""
    non_negative("pressure_noise", pressure_noise)
    model = HydraulicPlatformModel(**platform.model_keywords(spec.force_limit, timing), hydraulic=spec)
    actuator = HydraulicActuator(spec, platform.stroke)
    return Leg(actuator, model, PRESSURE_BLOCKS, pressure_noise, POSE_RATES_LAYOUT, starts_loaded=True)
