"""``stewart_gym/StewartPosture-v0``: pose tracking with a force-driven 6-6 Stewart platform."""

from __future__ import annotations

from dataclasses import replace
from typing import Any, ClassVar

import numpy as np
from gymnasium.utils import EzPickle

from stewart_gym.actuators.force import IdealForceActuator
from stewart_gym.envs.card import EnvCard
from stewart_gym.envs.checks import non_negative
from stewart_gym.envs.doc_blocks import with_doc_blocks
from stewart_gym.envs.keywords import typed_keywords
from stewart_gym.envs.leg_platform import LegPlatformEnv
from stewart_gym.envs.perturbations import DEFAULT_ROBUSTNESS_KEYWORDS
from stewart_gym.envs.platform_parts import Leg
from stewart_gym.envs.pose_env import POSE_INFO_KEYS
from stewart_gym.models.platform_model import StewartPlatformModel
from stewart_gym.tasks.references import PoseReference


@with_doc_blocks
class StewartPostureEnv(LegPlatformEnv, EzPickle):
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
    {{POSE_OBSERVATION_ROWS}}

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

    ## Evaluation protocols

    {{POSE_PROTOCOLS}}

    ## Arguments
    | parameter | type | default | description |
    |---|---|---|---|
    {{LEG_PLATFORM_ARGUMENTS}}
    | ``force_limit`` | float | 4000.0 | leg force at action ±1, N |
    | ``actuator_time_constant`` | float | 0.0 | the legs' first-order force lag, s (0: none) |
    | ``stroke`` | tuple[float, float] | (0.8, 1.3) | shortest and longest leg, m |
    {{SHARED_ARGUMENTS}}
    | ``control_dt`` | float | 0.01 | control step, s |
    | ``physics_dt`` | float | 0.001 | physics step, s; divides ``control_dt`` |
    | ``mass_error`` | float | 0.1 | ``uncertainty``: payload this fraction heavier, inertia alike |
    | ``actuator_lag`` | float | 0.0 | robustness: command lag, s (sets ``actuator_time_constant``) |

    ``reference_kwargs`` (None: the reference's own defaults) are keywords of the named reference,
    e.g. ``{"radius": 0.05}`` for the circle; see :mod:`stewart_gym.tasks.references`.

    ## Robustness keywords
    Those of every env (:mod:`stewart_gym.envs.perturbations`, swept by ``stewart-gym
    robustness``): ``mass_scale``, ``noise_scale``, ``disturbance_scale``, ``actuator_lag``,
    ``control_delay``; here the sweep's actuator lag sets ``actuator_time_constant``, the legs'
    own lag at the physics rate. Every default leaves the env as it was.

    ## Version History
    - v0: first release.
    - v0 (learning update): an alive bonus and wide + narrow kernels (was ``exp(-|e_p|/20 mm) +
      exp(-|e_R|/2°) - 0.05 mean(u²)``, under which dying early cost little); ``failure_bounds``.
    - v0 (recomposition): the clock is ``step_count * control_dt`` (a drifting sum fired the 6 s
      knock one step late; the ``disturbance`` figures move under 2 %); ``render_fps`` follows the
      control rate; bad keywords and options raise ``ConfigurationError`` (a ``ValueError``).
    - v0 (robustness): the robustness keywords; at their defaults no figure moves.
    - v0 (standard gravity): g = 9.80665 m/s² (was 9.81); figures move in their last digit at most.
    """

    info_keys = (*POSE_INFO_KEYS, "leg_forces")
    card: ClassVar[EnvCard] = replace(
        LegPlatformEnv.card,
        # the legs' own lag is the actuator lag here
        robustness_keywords={**DEFAULT_ROBUSTNESS_KEYWORDS, "actuator_lag": "actuator_time_constant"},
    )

    @typed_keywords
    def __init__(
        self,
        reference: str | PoseReference = "circle",
        force_limit: float = 4000.0,
        actuator_time_constant: float = 0.0,
        reference_kwargs: dict[str, Any] | None = None,
        **common: Any,
    ) -> None:
        shared = self._take_keywords(locals())
        platform = self.platform
        non_negative("actuator_time_constant", actuator_time_constant)
        leg = self._leg(platform.rigid_model(force_limit, shared), actuator_time_constant)
        self._assemble(platform, leg, reference, reference_kwargs)

    # ------------------------------------------------------------------ parts
    def _leg(self, model: StewartPlatformModel, time_constant: float) -> Leg:
        """The six force legs on the platform's nominal ``model``: ideal force units behind a
        first-order lag of ``time_constant`` s (an env with other force legs returns its own)."""
        return Leg(IdealForceActuator(model.force_limit, time_constant), model)

    def hold_action(self) -> np.ndarray:
        """The normalised action that holds the nominal platform still at home (for benchmarks)."""
        forces = self.model.gravity_leg_forces(self.model.home_position, np.eye(3))
        return (forces / self.model.force_limit).astype(np.float32)
