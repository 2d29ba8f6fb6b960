"""Backstepping through the hydraulic force dynamics for the Stewart platform (Sirouspour &
Salcudean 2001, *Nonlinear control of hydraulic robots*, IEEE T-RA 17(2), §III-IV; the design
seed 001's chapter 4 follows, whose text is missing from our copy).

Two steps, each with its part of one Lyapunov function
``V = ½ sᵀ M s + (1/(2γ)) f̃ᵀ f̃``:

1. **mechanics** (Slotine & Li 1991, §9.2, in task space): the pose error ``e = [p - p_d;
   log(R R_dᵀ)]``, the reference twist ``ẋ_r = ẋ_d - Λ e``, the sliding variable ``s = ẋ - ẋ_r``
   and the desired wrench ``W_d = M ẍ_r + C ẋ_r + G - K_s s`` on the rigid platform
   (``M = diag(m I, I_world)``, ``C ẋ_r = [0; ω × I ω]``, ``G`` the weight); the leg forces
   that put it on the platform, ``f_d = J⁻ᵀ W_d`` with the legs' own weight
   (:meth:`~stewart_gym.models.platform_model.StewartPlatformModel.wrench_to_leg_forces_with_legs`).
   With ``f = f_d``: ``V̇ = -sᵀ K_s s``;
2. **hydraulics**: the force error ``f̃ = f - f_d`` with ``f = A_A p_A - A_B p_B`` from the
   pressure transducers, and the spool command through the valve-cylinder model
   (:mod:`baselines.hydraulic_control`, ``ḟ = β K x_v g(x_v, p) - K_h l̇``):
   ``x_v = (ḟ_d - k_f f̃ + K_h J ẋ_r) / (β K g(x_v, p))``, the sign of ``x_v`` the sign of the
   numerator (``g > 0`` on both branches). The closed loop is then ``ḟ̃ = -k_f f̃ - K_h J s``:
   this is Sirouspour & Salcudean's step with the cross-term weight ``γ = K_h`` (the legs' oil
   stiffnesses) in ``V = ½ sᵀ M s + ½ f̃ᵀ K_h⁻¹ f̃``, whose derivative is ``-sᵀ K_s s -
   k_f f̃ᵀ K_h⁻¹ f̃``. The term ``-γ J s`` that cancels the cross term ``sᵀ Jᵀ f̃`` needs no
   measured velocity here: the flow ``K_h J ẋ_r`` the valve passes for the reference twist
   leaves the oil's own stiffness to push back on ``J (ẋ - ẋ_r) = J s``, the "desired
   compensation" form (Sadegh & Horowitz 1990, IJRR 9(3)).

   The textbook form with ``K_h l̇`` of the *measured* leg rate and a free ``γ`` does not survive
   the 100 Hz control step on this platform: the leg rate it feeds back carries the oil modes
   (260-750 rad/s, beyond the 314 rad/s Nyquist frequency), and the platform leaves its stroke
   within 4 s on every scenario (measured when this was written).

Discrete implementation at the control rate: ``ḟ_d`` is the backward difference of ``f_d`` over
the control step; the spool's 3 ms lag is left out of the design (a third of the step).
"""

from __future__ import annotations

from typing import Any, ClassVar

import gymnasium as gym
import numpy as np

from baselines.hydraulic_control import HYDRAULIC_PRESSURE_BLOCKS, LEG_SENSORS, HydraulicValvePolicy
from baselines.leg_observer import LegLengthObserver, PlatformEstimate
from baselines.platform_state import FEEDFORWARD_BLOCKS, PlatformState, read_platform_state
from stewart_gym.models.hydraulic_platform import HydraulicPlatformModel
from stewart_gym.models.rotations import rpy_to_matrix, so3_log
from stewart_gym.validation import positive


def spool_for_force_rate(
    model: HydraulicPlatformModel,
    force_rate: np.ndarray,
    lengths: np.ndarray,
    rates: np.ndarray,
    pressure_a: np.ndarray,
    pressure_b: np.ndarray,
) -> np.ndarray:
    """Spool openings that give each leg's pressure force the rate ``force_rate`` (N/s).

    Parameters
    ----------
    model
        The platform with its leg data.
    force_rate
        Desired ``ḟ`` per leg, N/s.
    lengths, rates
        Leg lengths (m), and the extension rates (m/s) whose flow the valve passes besides.
    pressure_a, pressure_b
        Chamber pressures, Pa gauge.

    Returns
    -------
    numpy.ndarray
        ``x_v = (ḟ + k_h l̇) / (β K g)`` per leg (module docstring of
        :mod:`baselines.hydraulic_control`), unclipped; the drops under the roots are floored at
        1 % of the supply so that a chamber at its reservoir's pressure does not ask for an
        infinite opening.
    """
    leg = model.leg
    v_a, v_b = model.chamber_volumes(lengths)
    area_a, area_b = leg.cap_area, leg.rod_area
    stiffness = leg.bulk_modulus * (area_a**2 / v_a + area_b**2 / v_b)
    demand = np.asarray(force_rate, dtype=float) + stiffness * rates
    floor = 0.01 * (leg.supply_pressure - leg.tank_pressure)
    supply, tank = leg.supply_pressure, leg.tank_pressure
    extend = area_a / v_a * np.sqrt(np.maximum(supply - pressure_a, floor)) + area_b / v_b * np.sqrt(
        np.maximum(pressure_b - tank, floor)
    )
    retract = area_a / v_a * np.sqrt(np.maximum(pressure_a - tank, floor)) + area_b / v_b * np.sqrt(
        np.maximum(supply - pressure_b, floor)
    )
    gain = leg.bulk_modulus * leg.flow_coefficient * np.where(demand >= 0.0, extend, retract)
    return np.asarray(demand / gain, dtype=float)


class HydraulicBackstepping(HydraulicValvePolicy):
    """Backstepping through the hydraulic force dynamics (see the module docstring).

    Parameters
    ----------
    env
        ``StewartHydraulic-v0`` in either observation mode (in ``leg_lengths`` mode the pose and
        twist come from the leg sensors).
    slope
        ``Λ = λ I``, rad/s (default 10).
    damping
        ``K_s = k_s M`` with ``k_s`` in rad/s (default 20): the mechanical step's gain, scaled by
        the platform's mass matrix so that translation and rotation get the same rate.
    force_gain
        ``k_f``, 1/s (default 30): the force loop's rate. The loop closes over one control step
        and the spool's lag, so ``k_f dt`` must stay well below 1: on the nominal circle the RMS
        error is 0.18 mm for ``k_f`` from 20 to 40, 0.20 mm at 50 (0.47 mm under
        ``disturbance``) and 4.3 mm at 80, a limit cycle (``slope`` 10, ``damping`` 20).

    Notes
    -----
    The defaults come from a grid on the nominal and ``disturbance`` circles (``slope`` in
    {5, 10, 15, 20}, ``damping`` in {10, 15, 20, 40}, ``force_gain`` in {20, ..., 80}): faster
    mechanical gains (``slope`` 20 or ``damping`` 40) raise the error to 1.7-3.6 mm, the force
    loop then saturating its share of the step; ``slope`` 5 doubles it (0.35 mm).
    coupling
        ``γ``, N s/m per second (default 0: the cross term's cancellation, which the Lyapunov
        argument needs in continuous time, is kept as an option; at this control rate its
        velocity feedback excites the oil modes).
    """

    name = "backstepping"
    observation_blocks: ClassVar[tuple[str, ...]] = (
        *LEG_SENSORS,
        *FEEDFORWARD_BLOCKS,
        *HYDRAULIC_PRESSURE_BLOCKS,
    )

    def __init__(
        self,
        env: gym.Env,
        slope: float = 10.0,
        damping: float = 20.0,
        force_gain: float = 30.0,
    ) -> None:
        super().__init__(env)
        self.slope, self.damping = positive("slope", slope), positive("damping", damping)
        self.force_gain = positive("force_gain", force_gain)

    def initial_memory(self) -> dict[str, Any]:
        return {}

    def desired_leg_forces(self, state: PlatformState) -> tuple[np.ndarray, np.ndarray]:
        """Step 1: the leg forces ``f_d`` and the reference twist ``ẋ_r`` (world axes)."""
        model = self.model
        rotation_error = so3_log(state.rotation @ state.reference_rotation.T)
        error = np.concatenate((state.position - state.reference_position, rotation_error))
        twist = np.concatenate((state.velocity, state.angular_velocity))
        reference_twist = np.concatenate((state.reference_velocity, state.reference_angular_velocity))
        reference_acceleration = np.concatenate(
            (state.reference_acceleration, state.reference_angular_acceleration)
        )
        lam = self.slope
        twist_r = reference_twist - lam * error
        error_rate = twist - reference_twist
        acceleration_r = reference_acceleration - lam * error_rate
        s = twist - twist_r
        inertia = model.inertia_world(state.rotation)
        omega = state.angular_velocity
        mass = model.platform_mass
        force = mass * (acceleration_r[:3] - self.damping * s[:3] + np.array([0.0, 0.0, model.gravity]))
        torque = inertia @ (acceleration_r[3:] - self.damping * s[3:]) + np.cross(omega, inertia @ omega)
        wrench = np.concatenate((force, torque))
        forces = model.wrench_to_leg_forces_with_legs(state.position, state.rotation, wrench)
        return forces, twist_r

    def platform_state(self, observation: np.ndarray, memory: dict[str, Any]) -> PlatformState:
        """The pose and twist the law runs on: measured (``observation="pose"``), or in
        ``leg_lengths`` mode by forward kinematics of the leg lengths and ``J⁻¹ l̇`` of the
        measured leg rates (:func:`~baselines.platform_state.read_platform_state`)."""
        return read_platform_state(observation, self.observation_layout, self.model, memory)

    def act(self, observation: np.ndarray, memory: dict[str, Any]) -> np.ndarray:
        model, layout = self.model, self.observation_layout
        state = self.platform_state(observation, memory)
        desired, twist_r = self.desired_leg_forces(state)
        previous = memory.get("desired_forces")
        desired_rate = np.zeros(6) if previous is None else (desired - previous) / self.dt
        memory["desired_forces"] = desired
        p_a = observation[layout["chamber_pressures_a"]].astype(float)
        p_b = observation[layout["chamber_pressures_b"]].astype(float)
        force = np.asarray(model.leg.pressure_force(p_a, p_b))
        force_rate = desired_rate - self.force_gain * (force - desired)
        reference_rates = model.geometry.jacobian(state.position, state.rotation) @ twist_r
        return spool_for_force_rate(model, force_rate, state.leg_lengths, reference_rates, p_a, p_b)


class ObserverBackstepping(HydraulicBackstepping):
    """Backstepping on the §3.1 observer's states: seed 001 chapter 4's scheme, the platform's pose
    and twist from the six leg lengths alone (:class:`~baselines.leg_observer.LegLengthObserver`),
    the force loop on the pressure transducers. The measured leg rates go unused (the thesis'
    LVDTs measure lengths).

    The observer's input is the force the legs put on the platform: each leg's pressure force,
    the mean of its two samples at the ends of the control step, less the nominal piston friction
    at the estimated leg rate. The first step starts the estimate at the reference's pose, at rest
    (where every episode starts).

    Parameters
    ----------
    env
        ``StewartHydraulic-v0`` with ``observation="leg_lengths"``.
    observer_gain
        The observer's ``K`` (12×6; default :func:`~baselines.observer_design.observer_gain`'s).
    **gains
        ``slope``, ``damping``, ``force_gain``: as :class:`HydraulicBackstepping`.
    """

    name = "backstepping_observer"
    env_attributes: ClassVar[dict[str, Any]] = {"observation_mode": "leg_lengths"}
    env_kwargs: ClassVar[dict[str, Any]] = {"observation": "leg_lengths"}

    def __init__(self, env: gym.Env, observer_gain: np.ndarray | None = None, **gains: float) -> None:
        super().__init__(env, **gains)
        self.observer = LegLengthObserver(self.model, observer_gain)

    def initial_memory(self) -> dict[str, Any]:
        return {"estimate": None, "lengths": None, "forces": None}

    def _applied_forces(self, observation: np.ndarray, estimate: PlatformEstimate) -> np.ndarray:
        layout, leg = self.observation_layout, self.model.leg
        pressure_force = np.asarray(
            leg.pressure_force(
                observation[layout["chamber_pressures_a"]], observation[layout["chamber_pressures_b"]]
            ),
            dtype=float,
        )
        rates = self.observer.outputs(estimate)[1]
        friction = leg.viscous_friction * rates + leg.coulomb_friction * np.tanh(
            rates / leg.friction_velocity
        )
        return pressure_force - friction

    def platform_state(self, observation: np.ndarray, memory: dict[str, Any]) -> PlatformState:
        layout = self.observation_layout
        lengths = observation[layout["leg_lengths"]].astype(float)
        reference_position = observation[layout["reference_position"]].astype(float)
        reference_rotation = rpy_to_matrix(*observation[layout["reference_rpy"]])
        if memory["estimate"] is None:
            estimate = PlatformEstimate(reference_position, reference_rotation, np.zeros(3), np.zeros(3))
            forces = self._applied_forces(observation, estimate)
        else:
            previous = memory["estimate"]
            now = self._applied_forces(observation, previous)
            held = 0.5 * (memory["forces"] + now)
            estimate = self.observer.update(previous, held, memory["lengths"], lengths, self.dt)
            forces = now
        memory["estimate"], memory["lengths"], memory["forces"] = estimate, lengths, forces
        rates = self.observer.outputs(estimate)[1]
        return PlatformState(
            position=estimate.position,
            rotation=estimate.rotation,
            velocity=estimate.velocity,
            angular_velocity=estimate.angular_velocity,
            leg_lengths=lengths,
            leg_rates=rates,
            reference_position=reference_position,
            reference_rotation=reference_rotation,
            reference_velocity=observation[layout["reference_velocity"]].astype(float),
            reference_angular_velocity=observation[layout["reference_angular_velocity"]].astype(float),
            reference_acceleration=observation[layout["reference_acceleration"]].astype(float),
            reference_angular_acceleration=observation[layout["reference_angular_acceleration"]].astype(
                float
            ),
        )
