"""``stewart_gym/StewartElectric-v0``: pose tracking with a 6-6 Stewart platform on electric legs."""

from __future__ import annotations

from typing import Any

import numpy as np
from gymnasium.utils import EzPickle

from stewart_gym.actuators.electric import CURRENT_BLOCK, ElectricActuator
from stewart_gym.envs.checks import non_negative
from stewart_gym.envs.doc_blocks import with_doc_blocks
from stewart_gym.envs.keywords import typed_keywords
from stewart_gym.envs.leg_platform import LegPlatformEnv
from stewart_gym.envs.platform_parts import Leg, Platform, leg_spec
from stewart_gym.envs.pose_env import POSE_INFO_KEYS
from stewart_gym.models.electric import ElectricLegSpec
from stewart_gym.models.electric_platform import ElectricPlatformModel
from stewart_gym.models.platform_model import StewartPlatformModel
from stewart_gym.tasks.pose_layouts import POSE_RATES_LAYOUT
from stewart_gym.tasks.references import PoseReference
from stewart_gym.validation import ConfigurationError


@with_doc_blocks
class StewartElectricEnv(LegPlatformEnv, EzPickle):
    """Pose tracking with a 6-6 U-P-S Stewart platform on electric linear actuators.

    ## Description
    ``StewartPosture-v0``'s platform, payload, pose references and scenarios (150 kg on seed 001's
    motion-simulator 6-6 layout, a PyBullet closed chain) on the actuator of most commercial
    hexapods: each leg is a DC motor turning a ball screw (:mod:`stewart_gym.models.electric`,
    :mod:`stewart_gym.actuators.electric`). The controller sets the six armature voltages; the
    winding's inductance and resistance, the back-EMF of the leg's rate and the rotor's inertia
    reflected through the screw (11.8 kg per leg by default, beside the 150 kg payload) stand
    between the voltage and the force, which the sim integrates at the physics rate. Default leg:
    a 400 W-class servo motor on a 48 V bus and a 10 mm-lead screw: stall thrust 3.62 kN,
    no-load leg speed 0.76 m/s, electrical time constant 2 ms, a shorted leg's damping 4.74 kN s/m.

    ## Action Space
    ``Box(-1, 1, (6,), float32)``: armature voltages; ``u_i = ±1`` is ``±supply_voltage`` (48 V),
    positive extends the leg. Out-of-range actions are clipped; NaN/inf or a wrong shape raises
    ``ValueError``.

    ## Observation Space
    ``observation="pose"`` (default), 48 float32 values, world axes:

    | index | quantity | unit |
    |---|---|---|
    {{POSE_OBSERVATION_ROWS}}
    | 36-41 | measured leg rates | m/s |
    | 42-47 | measured motor armature currents | A |

    ``observation="leg_lengths"`` (output feedback), 36 values: leg lengths (m), leg rates (m/s),
    the reference block (as indices 12-29 above), then the currents (A). The layout is published
    as ``env.unwrapped.observation_layout``; the current block is the actuator's published state
    block (``ElectricActuator.state_blocks``, with its learning scale). In the ``noise`` scenario
    the leg and current sensors are noisy and the pose and twist come from forward kinematics of
    the leg sensors.

    ## Rewards
    As ``StewartPosture-v0``: ``r = reward_alive + reward_position + reward_orientation +
    reward_effort`` with ``reward_alive = 1``, ``reward_position = K(|e_p|; 100 mm, 1 mm)``,
    ``reward_orientation = K(|e_R|; 10°, 0.1°)``, ``K(e; w, n) = 0.5 exp(-e/w) + 0.5
    exp(-e/n)``, and ``reward_effort = -0.05 mean(u²)`` (voltage). Every step earns at least
    0.95, so ending an episode early always lowers the return.

    ## Starting State
    The platform starts at rest at the reference's pose at t = 0 with each motor carrying the
    current whose thrust holds the nominal platform there (the drives enabled in position hold).
    ``reset`` options as ``StewartPosture-v0``: ``reference``, ``initial_position``,
    ``initial_rpy``, ``initial_velocity``, ``initial_angular_velocity``.

    ## Episode End
    {{LEG_EPISODE_END}}

    ## Scenarios
    {{POSTURE_SCENARIOS}}
    The current sensors have ``current_noise`` standard deviation in ``noise``, 0.1 A: about
    0.2 % of a 50 A Hall sensor's range.

    ## Evaluation protocols
    {{POSE_PROTOCOLS}}

    ## Arguments
    | parameter | type | default | description |
    |---|---|---|---|
    {{LEG_PLATFORM_ARGUMENTS}}
    | ``stroke`` | tuple[float, float] | (0.8, 1.3) | shortest and longest leg, m |
    | ``supply_voltage`` | float | 48.0 | bus voltage, the armature voltage at action ±1, V |
    | ``resistance`` | float | 0.75 | armature resistance, Ω |
    | ``inductance`` | float | 0.0015 | armature inductance, H |
    | ``torque_constant`` | float | 0.1 | torque and back-EMF constant, N m/A = V s/rad |
    | ``rotor_inertia`` | float | 3e-05 | rotor inertia, kg m² |
    | ``screw_lead`` | float | 0.01 | leg travel per rotor turn, m |
    | ``screw_efficiency`` | float | 0.9 | share of the motor's power the screw passes on |
    | ``current_noise`` | float | 0.1 | ``noise`` scenario: current sensor sigma, A |
    {{SHARED_ARGUMENTS}}
    | ``control_dt`` | float | 0.01 | control step, s |
    | ``physics_dt`` | float | 0.001 | physics step, s; divides ``control_dt`` |
    | ``mass_error`` | float | 0.1 | ``uncertainty``: payload this fraction heavier, inertia alike |
    | ``actuator_lag`` | float | 0.0 | robustness: first-order lag of the voltage command, s |

    ## Robustness keywords
    Those of every env (:mod:`stewart_gym.envs.perturbations`): ``mass_scale``, ``noise_scale``,
    ``disturbance_scale``, ``actuator_lag`` (in the action channel, on top of the winding's own
    lag) and ``control_delay``. Every default leaves the env as it was.

    ## Version History
    - v0: first release.
    """

    info_keys = (*POSE_INFO_KEYS, "leg_forces", CURRENT_BLOCK)
    model: ElectricPlatformModel

    @typed_keywords
    def __init__(
        self,
        reference: str | PoseReference = "circle",
        supply_voltage: float = 48.0,
        resistance: float = 0.75,
        inductance: float = 1.5e-3,
        torque_constant: float = 0.1,
        rotor_inertia: float = 3.0e-5,
        screw_lead: float = 0.01,
        screw_efficiency: float = 0.9,
        current_noise: float = 0.1,
        reference_kwargs: dict[str, Any] | None = None,
        **common: Any,
    ) -> None:
        shared = self._take_keywords(locals())
        leg = electric_leg(self.platform, leg_spec(ElectricLegSpec, locals()), shared, current_noise)
        self._assemble(self.platform, leg, reference, reference_kwargs)

    def hold_action(self) -> np.ndarray:
        """The normalised voltages that hold the nominal platform still at home (for benchmarks)."""
        model = self.model
        forces = model.gravity_leg_forces(model.home_position, np.eye(3))
        return (model.leg.holding_voltage(forces) / model.leg.supply_voltage).astype(np.float32)


def electric_leg(platform: Platform, spec: ElectricLegSpec, timing: Any, current_noise: float) -> Leg:
    """Six ball-screw legs of ``spec`` on ``platform`` (``timing``: its control and physics steps),
    their winding currents observed with ``current_noise`` A in the ``noise`` scenario and
    started at the static leg forces."""
    non_negative("current_noise", current_noise)
    model = ElectricPlatformModel(**platform.model_keywords(spec.stall_force, timing), electric=spec)
    _check_reflected_mass(model)
    return Leg(
        ElectricActuator(spec), model, (CURRENT_BLOCK,), current_noise, POSE_RATES_LAYOUT, starts_loaded=True
    )


def _check_reflected_mass(model: ElectricPlatformModel) -> None:
    """Refuse a rotor whose reflected mass the sim cannot carry: the actuator applies it one
    physics step behind (:mod:`stewart_gym.actuators.electric`), which diverges unless it stays
    below the smallest inertia the legs see; 80 % of it at home is allowed."""
    rigid = StewartPlatformModel.leg_space_inertia(model, model.home_position, np.eye(3))
    smallest = float(np.linalg.eigvalsh(rigid)[0])
    if model.leg.reflected_mass >= 0.8 * smallest:
        raise ConfigurationError(
            f"rotor_inertia {model.leg.rotor_inertia} reflects {model.leg.reflected_mass:.1f} kg "
            f"into each leg, above 80 % of the platform's smallest leg-space inertia "
            f"({smallest:.1f} kg at home); use a smaller rotor or a longer screw_lead"
        )
