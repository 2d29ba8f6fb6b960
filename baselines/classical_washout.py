"""Classical washout (Reid & Nahon): vehicle specific force and angular rate to a platform cue.

Sources: L. D. Reid and M. A. Nahon, "Flight simulation motion-base drive algorithms", Parts 1-3,
UTIAS Reports 296, 307, 319 (University of Toronto, 1985-86); M. A. Nahon and L. D. Reid,
"Simulator motion-drive algorithms: a designer's perspective", J. Guidance 13(2):356-362, 1990;
the structure goes back to Conrad & Schmidt's NASA work (1970s). Reid & Nahon's own tuned values
were not available here (``../shared/NOTES-actuators-cueing.md`` §3.2); the defaults below are in
the range published implementations use and are checked against this project's workspace.

Structure (per step of ``dt``, inputs in the vehicle frame of
:mod:`stewart_gym.tasks.cueing_frames`):

1. **Scale and limit**: ``f_s = sat(k_f ⊙ (f - (0, 0, g₀)))``, ``ω_s = sat(k_ω ⊙ ω)``.
2. **Translational channel**: per axis ``s² / (s² + 2ζω_n s + ω_n²) · s / (s + ω_b)`` (high pass,
   then a first-order return-to-zero high pass) on ``f_s``, integrated twice: displacement
   ``X(s) / F_s(s) = s / ((s² + 2ζω_n s + ω_n²)(s + ω_b))``, which returns to zero under a held
   ``f_s``.
3. **Tilt coordination**: ``ω_t² / (s² + 2ζ_t ω_t s + ω_t²)`` on ``f_s`` surge and sway, roll and
   pitch by :func:`~stewart_gym.tasks.cueing_frames.tilt_for_specific_force` (``θ = -asin(f_x/g₀)``),
   then a rate limit (3 °/s: the tilt must stay below the semicircular canals' thresholds of about
   3 °/s, so that it is felt as a force and not as a rotation).
4. **Rotational channel**: ``s² / (s² + 2ζ_r ω_r s + ω_r²)`` on ``ω_s``, integrated: angle
   ``s / (s² + 2ζ_r ω_r s + ω_r²)``, zero in steady state under a constant rate.
5. Output ``position = X``, ``rpy = tilt + rotational angle``, clipped to the workspace box
   (:meth:`~stewart_gym.tasks.cueing_frames.CueCommand.clipped`) unless ``clip=False``.

Simplifications, stated: the translational input is ``f_s`` itself, not Reid & Nahon's
``L_IS(β_s) f_s + g`` (the scaled force rotated to the inertial frame by the simulator's attitude),
and the rotational input is the body rate, not its Euler-angle rate ``T_s(β_s) ω_s``: both
differ from the full form by terms of the order of the platform's tilt (≤ 15°).

Discretisation: the linear part (steps 2-4) is one continuous state-space system, discretised
exactly by zero-order hold (the matrix exponential of the augmented ``[[A, B], [0, 0]] dt``), which
is exact for inputs held over each step, as the env holds them. :meth:`ClassicalWashout.step`
returns the outputs at the *end* of the step (``x_{k+1}``): the pose the platform should reach by
then.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
import scipy.linalg
from numpy.typing import ArrayLike

from stewart_gym.models.nominal import STANDARD_GRAVITY
from stewart_gym.models.rotations import rpy_to_matrix
from stewart_gym.tasks.cueing_frames import REST_SPECIFIC_FORCE, CueCommand, tilt_for_specific_force
from stewart_gym.validation import ConfigurationError, finite_vector, positive

__all__ = [
    "DEFAULT_PARAMETERS",
    "TUNED_PARAMETERS",
    "ClassicalWashout",
    "ClassicalWashoutParameters",
    "platform_specific_force",
]


_VECTOR_FIELDS = (
    "specific_force_scale",
    "specific_force_limit",
    "angular_velocity_scale",
    "angular_velocity_limit",
    "translational_omega",
    "translational_damping",
    "return_omega",
    "rotational_omega",
    "rotational_damping",
)


def _triple(value: float) -> tuple[float, float, float]:
    return (value, value, value)


@dataclass(frozen=True)
class ClassicalWashoutParameters:
    """Gains and corner frequencies of the classical washout; vectors are per axis (x, y, z) or
    (roll, pitch, yaw).

    Attributes
    ----------
    specific_force_scale : (3,) floats
        ``k_f`` on ``f - (0, 0, g₀)``.
    specific_force_limit : (3,) floats
        Saturation of the scaled specific force (m/s²).
    angular_velocity_scale : (3,) floats
        ``k_ω``.
    angular_velocity_limit : (3,) floats
        Saturation of the scaled rate (rad/s).
    translational_omega, translational_damping : (3,) floats
        ``ω_n`` (rad/s) and ``ζ`` of the 2nd-order high pass.
    return_omega : (3,) floats
        ``ω_b`` (rad/s) of the 1st-order return-to-zero high pass.
    tilt_omega, tilt_damping : float
        ``ω_t`` (rad/s) and ``ζ_t`` of the tilt low pass.
    tilt_rate_limit : float
        Largest roll and pitch rate of the tilt (rad/s).
    rotational_omega, rotational_damping : (3,) floats
        ``ω_r`` (rad/s) and ``ζ_r`` of the rotational high pass.
    """

    specific_force_scale: tuple[float, float, float] = (0.5, 0.4, 0.5)
    specific_force_limit: tuple[float, float, float] = _triple(4.0)
    angular_velocity_scale: tuple[float, float, float] = _triple(0.7)
    angular_velocity_limit: tuple[float, float, float] = _triple(0.5)
    translational_omega: tuple[float, float, float] = _triple(3.0)
    translational_damping: tuple[float, float, float] = _triple(1.0)
    return_omega: tuple[float, float, float] = _triple(1.0)
    tilt_omega: float = 5.0
    tilt_damping: float = 1.0
    tilt_rate_limit: float = math.radians(3.0)
    rotational_omega: tuple[float, float, float] = _triple(1.0)
    rotational_damping: tuple[float, float, float] = _triple(1.0)

    def __post_init__(self) -> None:
        for name in _VECTOR_FIELDS:
            vector = finite_vector(name, getattr(self, name), 3)
            if name.endswith("scale") and np.any(vector < 0.0):
                raise ConfigurationError(f"{name} must be >= 0, got {vector}")
            if not name.endswith("scale") and np.any(vector <= 0.0):
                raise ConfigurationError(f"{name} must be > 0, got {vector}")
        for name in ("tilt_omega", "tilt_damping", "tilt_rate_limit"):
            positive(name, getattr(self, name))


#: published-range defaults (NOTES §3.2, the 500 kg cabin spec's translational set): ω_n 3 rad/s,
#: ζ 1, ω_b 1 rad/s; tilt low pass 5 rad/s ζ 1 at 3 °/s; rotational high pass 1 rad/s ζ 1; scales
#: 0.5 surge and heave, 0.4 sway, 0.7 rate. With sway at 0.5 the ISO 3888-1 lane change at 60 km/h
#: takes the platform 0.21 m sideways, past the 0.20 m box; at 0.4, 0.17 m.
DEFAULT_PARAMETERS = ClassicalWashoutParameters()

#: the tuned variant: a grid search per axis (``python -m benchmarks.tune_classical_washout``:
#: k_f 0.3-0.7, ω_n 2-4 rad/s, ω_b 0.5-1.5 rad/s) on the mean RMS of the raw specific-force error
#: ``f_vehicle - f_platform`` over the registry's maneuvers, inside 95 % of the workspace. Surge:
#: k_f 0.6, ω_n 4, ω_b 1.5 (0.445 m/s² against 0.457 at the defaults); sway: k_f 0.3, ω_n 2,
#: ω_b 0.5 (0.926 against 0.989 m/s²). Both surge values and the sway frequencies lie on the
#: grid's edge: this raw-force cost rewards tilt and punishes the high pass's false return cues,
#: so it drives the translational channel towards doing little (no sway cue at all scores 0.960).
#: A perceived-error cost through the vestibular model may well choose differently.
TUNED_PARAMETERS = ClassicalWashoutParameters(
    specific_force_scale=(0.6, 0.3, 0.5),
    translational_omega=(4.0, 2.0, 3.0),
    return_omega=(1.5, 0.5, 1.0),
)


def _high_pass_position(omega: float, damping: float, return_omega: float) -> tuple[np.ndarray, ...]:
    """Controllable canonical form of ``s / ((s² + 2ζω s + ω²)(s + ω_b))`` with outputs
    (displacement, acceleration ``s³ / den``)."""
    a2 = 2.0 * damping * omega + return_omega
    a1 = omega**2 + 2.0 * damping * omega * return_omega
    a0 = omega**2 * return_omega
    a = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [-a0, -a1, -a2]])
    b = np.array([[0.0], [0.0], [1.0]])
    c = np.array([[0.0, 1.0, 0.0], [-a0, -a1, -a2]])
    d = np.array([[0.0], [1.0]])
    return a, b, c, d


def _second_order(omega: float, damping: float, numerator: tuple[float, float]) -> tuple[np.ndarray, ...]:
    """Controllable canonical form of ``(n₁ s + n₀) / (s² + 2ζω s + ω²)``."""
    a = np.array([[0.0, 1.0], [-(omega**2), -2.0 * damping * omega]])
    b = np.array([[0.0], [1.0]])
    c = np.array([[numerator[1], numerator[0]]])
    return a, b, c, np.zeros((1, 1))


def _block_diagonal(blocks: list[tuple[np.ndarray, ...]]) -> tuple[np.ndarray, ...]:
    return tuple(scipy.linalg.block_diag(*(block[i] for block in blocks)) for i in range(4))


class ClassicalWashout:
    """The classical washout of Reid & Nahon as a discrete filter at ``dt``.

    Parameters
    ----------
    dt : float
        Step (s), the env's control step (0.01 s).
    parameters : ClassicalWashoutParameters
        Gains and corner frequencies (:data:`DEFAULT_PARAMETERS`).
    gravity : float
        ``g₀`` (m/s²).
    clip : bool
        Clip the command to the workspace box (the raw one stays in :attr:`unclipped`).

    Attributes
    ----------
    unclipped : CueCommand
        The last command before the workspace clip.
    acceleration : numpy.ndarray, shape (3,)
        The translational channel's platform acceleration at the end of the last step (m/s²).
    low_passed : numpy.ndarray, shape (2,)
        The tilt low pass's surge and sway specific force (m/s²), before the tilt and its rate limit.
    rotation : numpy.ndarray, shape (3,)
        The rotational channel's roll, pitch, yaw (rad), added to the tilt.
    tilt : numpy.ndarray, shape (2,)
        The rate-limited tilt coordination roll and pitch (rad).
    """

    def __init__(
        self,
        dt: float = 0.01,
        parameters: ClassicalWashoutParameters = DEFAULT_PARAMETERS,
        gravity: float = STANDARD_GRAVITY,
        clip: bool = True,
    ) -> None:
        if not isinstance(parameters, ClassicalWashoutParameters):
            raise ConfigurationError(
                f"parameters must be a ClassicalWashoutParameters, got {type(parameters).__name__}"
            )
        self.dt = positive("dt", dt)
        self.parameters = parameters
        self.gravity = positive("gravity", gravity)
        self.clip = bool(clip)
        p = parameters
        blocks = [
            _high_pass_position(p.translational_omega[i], p.translational_damping[i], p.return_omega[i])
            for i in range(3)
        ]
        blocks += [_second_order(p.tilt_omega, p.tilt_damping, (0.0, p.tilt_omega**2)) for _ in range(2)]
        blocks += [
            _second_order(p.rotational_omega[i], p.rotational_damping[i], (1.0, 0.0)) for i in range(3)
        ]
        a, b, c, d = _block_diagonal(blocks)
        # outputs: x, a_x, y, a_y, z, a_z, lp_x, lp_y, angle_roll, angle_pitch, angle_yaw
        # inputs:  f_x, f_y, f_z, f_x, f_y, w_x, w_y, w_z -> map from (f_s, w_s)
        inputs = np.zeros((8, 6))
        for row, column in enumerate((0, 1, 2, 0, 1, 3, 4, 5)):
            inputs[row, column] = 1.0
        b, d = b @ inputs, d @ inputs
        n, m = a.shape[0], b.shape[1]
        augmented = np.zeros((n + m, n + m))
        augmented[:n, :n], augmented[:n, n:] = a * self.dt, b * self.dt
        exponential = scipy.linalg.expm(augmented)
        self._a, self._b = exponential[:n, :n], exponential[:n, n:]
        self._c, self._d = c, d
        self._scale_f = np.asarray(p.specific_force_scale, dtype=float)
        self._limit_f = np.asarray(p.specific_force_limit, dtype=float)
        self._scale_w = np.asarray(p.angular_velocity_scale, dtype=float)
        self._limit_w = np.asarray(p.angular_velocity_limit, dtype=float)
        self._max_tilt_step = p.tilt_rate_limit * self.dt
        self._rest = REST_SPECIFIC_FORCE * (self.gravity / REST_SPECIFIC_FORCE[2])
        self.reset()

    def reset(self) -> None:
        """Back to rest: filter states, tilt and outputs at zero."""
        self._state = np.zeros(self._a.shape[0])
        self.tilt = np.zeros(2)
        self.acceleration = np.zeros(3)
        self.low_passed = np.zeros(2)
        self.rotation = np.zeros(3)
        self.unclipped = CueCommand(np.zeros(3), np.zeros(3))

    def scaled_inputs(self, specific_force: ArrayLike, angular_velocity: ArrayLike) -> np.ndarray:
        """``(f_s, ω_s)``, shape (6,): the scaled, limited inputs of the linear filters."""
        f = np.asarray(specific_force, dtype=float)
        w = np.asarray(angular_velocity, dtype=float)
        if f.shape != (3,) or w.shape != (3,):
            raise ValueError(
                f"specific_force and angular_velocity must have shape (3,), got {f.shape}, {w.shape}"
            )
        f_s = np.clip(self._scale_f * (f - self._rest), -self._limit_f, self._limit_f)
        w_s = np.clip(self._scale_w * w, -self._limit_w, self._limit_w)
        return np.concatenate((f_s, w_s))

    def step(self, specific_force: ArrayLike, angular_velocity: ArrayLike) -> CueCommand:
        """One step: the vehicle's specific force (m/s², ``(0, 0, g₀)`` at rest) and angular
        velocity (rad/s), vehicle frame, held over ``dt``; returns the cue at the end of the step."""
        u = self.scaled_inputs(specific_force, angular_velocity)
        self._state = self._a @ self._state + self._b @ u
        y = self._c @ self._state + self._d @ u
        position, self.acceleration = y[0:6:2].copy(), y[1:6:2].copy()
        self.low_passed, self.rotation = y[6:8].copy(), y[8:11].copy()
        roll, pitch = tilt_for_specific_force(float(y[6]), float(y[7]), self.gravity)
        self.tilt = self.tilt + np.clip(
            np.array([roll, pitch]) - self.tilt, -self._max_tilt_step, self._max_tilt_step
        )
        rpy = self.rotation + np.array([self.tilt[0], self.tilt[1], 0.0])
        self.unclipped = CueCommand(position, rpy)
        return self.unclipped.clipped() if self.clip else self.unclipped

    def with_parameters(self, **changes: object) -> ClassicalWashout:
        """A new washout at the same ``dt`` with some parameters replaced."""
        return ClassicalWashout(self.dt, replace(self.parameters, **changes), self.gravity, self.clip)  # type: ignore[arg-type]


def platform_specific_force(
    acceleration: ArrayLike, rpy: ArrayLike, gravity: float = STANDARD_GRAVITY
) -> np.ndarray:
    """The specific force felt on the platform, platform frame: ``Rᵀ (a + (0, 0, g₀))`` for world
    acceleration ``a`` (m/s²) and attitude ``rpy`` (rad, ``R = Rz Ry Rx``)."""
    a = np.asarray(acceleration, dtype=float)
    rotation = rpy_to_matrix(*np.asarray(rpy, dtype=float))
    return rotation.T @ (a + np.array([0.0, 0.0, gravity]))
