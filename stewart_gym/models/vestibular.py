"""Human vestibular model: otoliths (specific force) and semicircular canals (angular velocity).

No PyBullet. The models and parameters are seed 001 §2.4, Table 2.1 (Chen, NTU PhD thesis 2011,
after its ref. [45]; the same values as Reid & Nahon 1985, UTIAS Report 296, and Telban &
Cardullo, NASA CR-2005-213747):

- **otolith** (Young & Meiry form), per axis surge, sway, heave::

      f̂/f = K (τ_a s + 1) / ((τ_L s + 1)(τ_s s + 1)),   τ_L 5.33 s, τ_s 0.66 s, τ_a 13.2 s, K 0.4

  DC gain 0.4, mid-band gain ``K τ_a / τ_L ≈ 0.99``; unit step peak 0.8116 at 1.92 s.
- **semicircular canal**, per axis roll, pitch, yaw::

      ω̂/ω = T_L T_a s² / ((T_L s + 1)(T_s s + 1)(T_a s + 1)),
      T_L 6.1 / 5.3 / 10.2 s, T_s 0.1 s, T_a 30 s (adaptation)

  zero DC gain, mid-band gain ≈ 1.
- **thresholds** 0.17 / 0.17 / 0.28 m/s² (surge, sway, heave) and 3.0 / 3.6 / 2.6 °/s (roll,
  pitch, yaw). These are the *table's* values; the prose beside Table 2.1 says "1.6 to 2.0
  deg/s" for angular velocity, which matches neither its own table nor Reid & Nahon; we use the
  table.

Signals and frames follow :mod:`stewart_gym.tasks.cueing_frames` (head frame x forward, y left,
z up). **What the otolith's input is:** the whole specific force ``f = a - g``, gravity included,
so at rest and level it reads ``(0, 0, g₀)`` and perceives ``(0, 0, 0.4 g₀)`` in steady state
(:func:`perceived_rest_specific_force`). The model is linear, so the sensation error between a
vehicle and a simulator (the quantity a washout minimises) depends only on the difference of their
specific forces; :meth:`VestibularFilterBank.reset` starts the filters at the steady state of the
rest input, so a simulator at rest perceives no transient.

The discrete :class:`VestibularFilterBank` is the exact zero-order-hold discretisation of the six
channels stacked (15 states), one matrix-vector product per step.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import control
import numpy as np
import scipy.linalg
from numpy.typing import ArrayLike, NDArray

from stewart_gym.models.nominal import STANDARD_GRAVITY
from stewart_gym.validation import ConfigurationError, finite_vector, positive

FloatArray = NDArray[np.float64]

#: otolith axes, in the order of the specific-force vector
OTOLITH_AXES = ("surge", "sway", "heave")
#: canal axes, in the order of the angular-velocity vector
CANAL_AXES = ("roll", "pitch", "yaw")
OTOLITH_ORDER = 2
CANAL_ORDER = 3


@dataclass(frozen=True)
class VestibularParameters:
    """Parameters of the otolith and canal models, per axis (seconds, m/s², rad/s).

    Otolith entries are ordered surge, sway, heave; canal entries roll, pitch, yaw.
    ``canal_threshold`` is in rad/s (the table gives °/s).
    """

    name: str
    otolith_tau_l: tuple[float, float, float]
    otolith_tau_s: tuple[float, float, float]
    otolith_tau_a: tuple[float, float, float]
    otolith_gain: tuple[float, float, float]
    otolith_threshold: tuple[float, float, float]
    canal_t_l: tuple[float, float, float]
    canal_t_s: tuple[float, float, float]
    canal_t_a: tuple[float, float, float]
    canal_threshold: tuple[float, float, float]

    def __post_init__(self) -> None:
        for field_name in (
            "otolith_tau_l",
            "otolith_tau_s",
            "otolith_tau_a",
            "otolith_gain",
            "otolith_threshold",
            "canal_t_l",
            "canal_t_s",
            "canal_t_a",
            "canal_threshold",
        ):
            values = getattr(self, field_name)
            if len(values) != 3:
                raise ConfigurationError(f"{field_name} needs 3 entries, got {values}")
            for value in values:
                positive(field_name, value)


#: seed 001 Table 2.1 (after Reid & Nahon 1985); canal thresholds converted from °/s
REID_NAHON_1985 = VestibularParameters(
    name="reid_nahon_1985",
    otolith_tau_l=(5.33, 5.33, 5.33),
    otolith_tau_s=(0.66, 0.66, 0.66),
    otolith_tau_a=(13.2, 13.2, 13.2),
    otolith_gain=(0.4, 0.4, 0.4),
    otolith_threshold=(0.17, 0.17, 0.28),
    canal_t_l=(6.1, 5.3, 10.2),
    canal_t_s=(0.1, 0.1, 0.1),
    canal_t_a=(30.0, 30.0, 30.0),
    canal_threshold=(math.radians(3.0), math.radians(3.6), math.radians(2.6)),
)

#: the named parameter sets
PARAMETER_SETS: dict[str, VestibularParameters] = {REID_NAHON_1985.name: REID_NAHON_1985}


def vestibular_parameters(name: str) -> VestibularParameters:
    """The parameter set called ``name`` (see :data:`PARAMETER_SETS`)."""
    try:
        return PARAMETER_SETS[name]
    except KeyError:
        raise ConfigurationError(
            f"unknown vestibular parameter set {name!r}; known: {sorted(PARAMETER_SETS)}"
        ) from None


def _axis(axis: int | str, names: tuple[str, ...]) -> int:
    if isinstance(axis, str):
        if axis not in names:
            raise ConfigurationError(f"axis must be one of {names}, got {axis!r}")
        return names.index(axis)
    if axis not in (0, 1, 2):
        raise ConfigurationError(f"axis must be 0, 1 or 2, got {axis!r}")
    return int(axis)


def otolith_coefficients(parameters: VestibularParameters, axis: int | str) -> tuple[FloatArray, FloatArray]:
    """Numerator and denominator (descending powers of s) of the otolith of ``axis``."""
    i = _axis(axis, OTOLITH_AXES)
    tau_l, tau_s = parameters.otolith_tau_l[i], parameters.otolith_tau_s[i]
    k, tau_a = parameters.otolith_gain[i], parameters.otolith_tau_a[i]
    return np.array([k * tau_a, k]), np.asarray(np.polymul([tau_l, 1.0], [tau_s, 1.0]), dtype=float)


def canal_coefficients(parameters: VestibularParameters, axis: int | str) -> tuple[FloatArray, FloatArray]:
    """Numerator and denominator (descending powers of s) of the canal of ``axis``."""
    i = _axis(axis, CANAL_AXES)
    t_l, t_s, t_a = parameters.canal_t_l[i], parameters.canal_t_s[i], parameters.canal_t_a[i]
    den = np.polymul(np.polymul([t_l, 1.0], [t_s, 1.0]), [t_a, 1.0])
    return np.array([t_l * t_a, 0.0, 0.0]), np.asarray(den, dtype=float)


def otolith_transfer_function(parameters: VestibularParameters, axis: int | str) -> control.TransferFunction:
    """Otolith ``f̂/f`` of ``axis`` (``"surge"``, ``"sway"``, ``"heave"`` or 0-2) as a python-control TF."""
    return control.tf(*otolith_coefficients(parameters, axis))


def canal_transfer_function(parameters: VestibularParameters, axis: int | str) -> control.TransferFunction:
    """Canal ``ω̂/ω`` of ``axis`` (``"roll"``, ``"pitch"``, ``"yaw"`` or 0-2) as a python-control TF."""
    return control.tf(*canal_coefficients(parameters, axis))


def _companion(num: FloatArray, den: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Controllable canonical realisation of the strictly proper ``num/den`` (any leading coefficient)."""
    num = np.asarray(num, float) / den[0]
    den = np.asarray(den, float) / den[0]
    n = len(den) - 1
    num = np.concatenate([np.zeros(n - len(num)), num])  # n coefficients: strictly proper
    a = np.zeros((n, n))
    a[:-1, 1:] = np.eye(n - 1)
    a[-1, :] = -den[1:][::-1]
    b = np.zeros((n, 1))
    b[-1, 0] = 1.0
    c = num[::-1].reshape(1, n)
    return a, b, c


def _otolith_abc(
    parameters: VestibularParameters, axis: int | str
) -> tuple[FloatArray, FloatArray, FloatArray]:
    num, den = otolith_coefficients(parameters, axis)
    return _companion(num, den)


def _canal_abc(
    parameters: VestibularParameters, axis: int | str
) -> tuple[FloatArray, FloatArray, FloatArray]:
    num, den = canal_coefficients(parameters, axis)
    return _companion(num, den)


def otolith_state_space(parameters: VestibularParameters, axis: int | str) -> control.StateSpace:
    """Otolith of ``axis`` in controllable canonical form (2 states, no feedthrough)."""
    a, b, c = _otolith_abc(parameters, axis)
    return control.ss(a, b, c, np.zeros((1, 1)))


def canal_state_space(parameters: VestibularParameters, axis: int | str) -> control.StateSpace:
    """Canal of ``axis`` in controllable canonical form (3 states, no feedthrough)."""
    a, b, c = _canal_abc(parameters, axis)
    return control.ss(a, b, c, np.zeros((1, 1)))


def vestibular_state_space(parameters: VestibularParameters) -> control.StateSpace:
    """All six channels stacked block-diagonally: inputs and outputs ``(f_x, f_y, f_z, ω_x, ω_y, ω_z)``.

    The state is the three otolith states (2 each) then the three canal states (3 each), 15 in all.
    """
    blocks = [_otolith_abc(parameters, i) for i in range(3)] + [_canal_abc(parameters, i) for i in range(3)]
    a = scipy.linalg.block_diag(*(blk[0] for blk in blocks))
    b = scipy.linalg.block_diag(*(blk[1] for blk in blocks))
    c = scipy.linalg.block_diag(*(blk[2] for blk in blocks))
    return control.ss(a, b, c, np.zeros((6, 6)))


def perceived_rest_specific_force(
    parameters: VestibularParameters = REID_NAHON_1985, gravity: float = STANDARD_GRAVITY
) -> FloatArray:
    """Steady-state otolith output at rest and level, ``(0, 0, K_heave g)`` (m/s²): the value the
    bank's perceived specific force returns to when nothing moves."""
    return np.array([0.0, 0.0, parameters.otolith_gain[2] * gravity])


def zoh(a: FloatArray, b: FloatArray, dt: float) -> tuple[FloatArray, FloatArray]:
    """Exact zero-order-hold discretisation ``(exp(A dt), ∫₀^dt exp(A t) dt B)``."""
    n, m = b.shape
    block = np.zeros((n + m, n + m))
    block[:n, :n] = a * dt
    block[:n, n:] = b * dt
    phi = scipy.linalg.expm(block)
    return phi[:n, :n], phi[:n, n:]


class VestibularFilterBank:
    """Discrete otolith and canal filters for every env step (exact ZOH of all six channels).

    :meth:`step` holds its inputs over one step of ``dt`` and returns the perception at the *end*
    of that step: after ``n`` calls with a constant input the output is the continuous step
    response at ``n dt``, i.e. python-control's ``forced_response`` of the ZOH-sampled system at
    sample ``n`` (its ``y[n]`` for the inputs ``u[0..n-1]``).

    Parameters
    ----------
    parameters : VestibularParameters
        The model (default :data:`REID_NAHON_1985`).
    dt : float
        Step, s.
    gravity : float
        ``g₀`` of the rest specific force :meth:`reset` starts from, m/s².
    """

    def __init__(
        self,
        parameters: VestibularParameters = REID_NAHON_1985,
        dt: float = 0.01,
        gravity: float = STANDARD_GRAVITY,
    ) -> None:
        self.parameters = parameters
        self.dt = positive("dt", dt)
        self.gravity = positive("gravity", gravity)
        system = vestibular_state_space(parameters)
        self._a_cont = np.asarray(system.A)
        self._b_cont = np.asarray(system.B)
        self._ad, self._bd = zoh(self._a_cont, self._b_cont, self.dt)
        self._c = np.asarray(system.C)
        self._x = np.zeros(self._ad.shape[0])
        #: [x'; y'] = [[Ad, Bd], [C Ad, C Bd]] [x; u]: a step and its output in one product
        self._step_and_output = np.block([[self._ad, self._bd], [self._c @ self._ad, self._c @ self._bd]])
        self.reset()

    @property
    def n_states(self) -> int:
        """Number of filter states (15)."""
        return int(self._x.shape[0])

    def steady_state(self, specific_force: ArrayLike, angular_velocity: ArrayLike) -> FloatArray:
        """The filter state at equilibrium under constant inputs."""
        u = np.concatenate(
            [
                finite_vector("specific_force", specific_force, 3),
                finite_vector("angular_velocity", angular_velocity, 3),
            ]
        )
        return np.asarray(np.linalg.solve(self._a_cont, -self._b_cont @ u), dtype=float)

    def reset(
        self, specific_force: ArrayLike | None = None, angular_velocity: ArrayLike | None = None
    ) -> None:
        """Start at the equilibrium of ``specific_force`` (default rest, ``(0, 0, g₀)``) and
        ``angular_velocity`` (default zero)."""
        f = np.array([0.0, 0.0, self.gravity]) if specific_force is None else specific_force
        w = np.zeros(3) if angular_velocity is None else angular_velocity
        self._x = self.steady_state(f, w)

    def step(self, specific_force: ArrayLike, angular_velocity: ArrayLike) -> tuple[FloatArray, FloatArray]:
        """Advance one step; return ``(perceived_specific_force (3,), perceived_angular_velocity (3,))``."""
        u = np.concatenate(
            [np.asarray(specific_force, dtype=float), np.asarray(angular_velocity, dtype=float)]
        )
        if u.shape != (6,):
            raise ConfigurationError(
                f"specific_force and angular_velocity must have 3 entries each, got {u.shape}"
            )
        return self.step_stacked(u)

    def step_stacked(self, u: FloatArray) -> tuple[FloatArray, FloatArray]:
        """:meth:`step` of the stacked input ``[specific_force, angular_velocity]``, a float (6,)
        array taken as it is (a simulator's own signals, every control step)."""
        self._x = self._ad @ self._x + self._bd @ u
        y = self._c @ self._x
        return y[:3], y[3:]

    def step_columns(self, states: FloatArray, inputs: FloatArray) -> tuple[FloatArray, FloatArray]:
        """The bank's step for several signals at once, each its own column: ``states`` (15, k)
        and the stacked inputs ``inputs`` (6, k); returns the new states and the outputs (6, k).
        The bank's own state is not read or changed (one matrix product for k signals and their
        outputs, where :meth:`step_stacked` takes three per signal; the outputs agree with its
        to rounding)."""
        n = self._ad.shape[0]
        stepped = self._step_and_output @ np.concatenate((states, inputs))
        return stepped[:n], stepped[n:]

    def output(self) -> tuple[FloatArray, FloatArray]:
        """The current perception, without stepping."""
        y = self._c @ self._x
        return y[:3], y[3:]

    @property
    def state(self) -> FloatArray:
        """A copy of the filter state (otolith x, y, z then canal x, y, z)."""
        return self._x.copy()

    def set_state(self, state: ArrayLike) -> None:
        """Restore a state from :attr:`state`."""
        self._x = finite_vector("state", state, self.n_states).astype(float, copy=True)


def thresholds(parameters: VestibularParameters = REID_NAHON_1985) -> tuple[FloatArray, FloatArray]:
    """``(specific-force thresholds (3,) m/s², angular-velocity thresholds (3,) rad/s)``."""
    return np.array(parameters.otolith_threshold), np.array(parameters.canal_threshold)


def sensed(
    specific_force: ArrayLike, angular_velocity: ArrayLike, parameters: VestibularParameters = REID_NAHON_1985
) -> tuple[NDArray[np.bool_], NDArray[np.bool_]]:
    """Which components are perceived: ``|signal| >= threshold``, per axis (any leading shape).

    The arguments are *perceived signals that are zero at rest*: the bank's output minus
    :func:`perceived_rest_specific_force` (specific force; angular velocity is zero at rest anyway),
    or a vehicle-minus-simulator sensation error. The thresholds are compared with the model's
    output (mid-band gain ≈ 1, so they read as stimulus thresholds in the band where a washout
    acts).
    """
    f_th, w_th = thresholds(parameters)
    return np.abs(np.asarray(specific_force)) >= f_th, np.abs(np.asarray(angular_velocity)) >= w_th


def dead_zone(signal: FloatArray, threshold: FloatArray) -> FloatArray:
    """The continuous dead zone ``sign(y) max(|y| - th, 0)``, per component."""
    return np.sign(signal) * np.maximum(np.abs(signal) - threshold, 0.0)


def apply_thresholds(
    specific_force: ArrayLike,
    angular_velocity: ArrayLike,
    parameters: VestibularParameters = REID_NAHON_1985,
    shift: bool = False,
) -> tuple[FloatArray, FloatArray]:
    """Perception after the thresholds, for the false-cue and detection metrics.

    A component below its threshold (see :func:`sensed`; same arguments) counts as not sensed and
    becomes 0. Above it the component is kept as it is (``shift=False``, a gate: a sensed cue keeps
    its full size) or reduced by the threshold towards zero (``shift=True``, the continuous dead
    zone ``sign(y) max(|y| - th, 0)``). The filters themselves are never thresholded: this is
    applied to their outputs only.
    """
    f = np.asarray(specific_force, dtype=float)
    w = np.asarray(angular_velocity, dtype=float)
    f_th, w_th = thresholds(parameters)
    if shift:
        return dead_zone(f, f_th), dead_zone(w, w_th)
    f_on, w_on = sensed(f, w, parameters)
    return np.where(f_on, f, 0.0), np.where(w_on, w, 0.0)
