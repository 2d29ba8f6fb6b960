"""Offline design of the optimal washout (Sivan, Ish-Shalom & Huang 1982) with python-control.

Sivan, R., Ish-Shalom, J. and Huang, J.-K., "An optimal control approach to the design of moving
flight simulators", *IEEE Trans. Systems, Man, and Cybernetics* 12(6):818-827, 1982 (seed 001's
ref. [35], applied there in §5.2 to a driving simulator); the formulation follows the shape of
NOTES-actuators-cueing §3.3 and Telban & Cardullo (NASA CR-2005-213747). The numbers are ours:
seed 001's chapter 5 is not in the stored text.

Per channel (surge + pitch, sway + roll, heave, yaw) the design state is::

    X = [x_n, x_vv, x_vs, x_d]

- ``x_n``: the vehicle input (specific force and/or angular velocity), white noise through the
  first-order shaping filter ``ẋ_n = -ω_n x_n + w``;
- ``x_vv`` / ``x_vs``: the same vestibular model (:mod:`stewart_gym.models.vestibular`) driven by
  the vehicle and by the simulator;
- ``x_d``: the platform states integrated from the simulator input ``u_s``: for translation
  ``[∫p, p, v]`` (``v̇ = a``), for the tilt channels also the tilt angle (``θ̇ = ω``), for yaw
  ``[∫ψ, ψ]``. The integral of displacement (and of yaw) is what makes the platform come back to
  neutral: in any stable steady state ``d/dt ∫p = p = 0``.

The simulator's otolith feels its acceleration plus the tilt through gravity, linearised per
:mod:`stewart_gym.tasks.cueing_frames` (``f = Rᵀ(0, 0, g₀)``): ``f_x = a_x - g θ`` (a nose-up pitch
``θ < 0`` feels like accelerating) and ``f_y = a_y + g φ``. The head is taken at the centre of
rotation (no lever-arm terms); heave uses the specific force minus its rest value ``g₀``.

The cost ``J = E ∫ (eᵀ Q e + x_dᵀ R_d x_d + u_sᵀ R u_s) dt``, ``e = ŷ_vehicle - ŷ_simulator``,
is an LQR on ``(A, B)`` with state weight ``Eᵀ Q E + diag(0, 0, 0, R_d)``; the optimal
``u_s = -K X`` splits into a feed-forward of the vehicle input (``x_n`` *is* that input) and a
feedback of the filter's own states, which gives the fixed linear filter ``W`` from the vehicle
signals to the platform input and states (:func:`design_channel`).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import control
import numpy as np
import scipy.linalg
from numpy.typing import NDArray

from stewart_gym.models.nominal import STANDARD_GRAVITY
from stewart_gym.models.vestibular import (
    REID_NAHON_1985,
    VestibularParameters,
    canal_state_space,
    otolith_state_space,
)
from stewart_gym.validation import ConfigurationError

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class ChannelSpec:
    """Which vestibular axes a channel uses and how tilt enters its otolith.

    ``otolith_axis`` / ``canal_axis`` index the specific-force and angular-velocity vectors (None:
    the channel lacks that part); ``tilt_sign`` is ``s`` in ``f = a + s g angle`` (0: no tilt).
    """

    otolith_axis: int | None
    canal_axis: int | None
    tilt_sign: float


#: the four channels: surge + pitch, sway + roll, heave, yaw
CHANNELS: dict[str, ChannelSpec] = {
    "surge_pitch": ChannelSpec(0, 1, -1.0),
    "sway_roll": ChannelSpec(1, 0, +1.0),
    "heave": ChannelSpec(2, None, 0.0),
    "yaw": ChannelSpec(None, 2, 0.0),
}


@dataclass(frozen=True)
class ChannelWeights:
    """Weights of one channel's cost, diagonal entries.

    Attributes
    ----------
    error : tuple of float
        ``Q`` on the sensation error, ``(specific force (m/s²)⁻², angular velocity (rad/s)⁻²)``
        for the tilt channels, one entry for heave and yaw.
    platform : tuple of float
        ``R_d`` on ``x_d``: ``(∫p, p, v, θ)`` for the tilt channels, ``(∫p, p, v)`` for heave,
        ``(∫ψ, ψ)`` for yaw (SI units).
    effort : tuple of float
        ``R`` on the simulator input, ``(a (m/s²)⁻², ω (rad/s)⁻²)`` or one entry.
    noise_bandwidth : float
        ``ω_n`` of the first-order shaping filter of the vehicle input, rad/s.
    """

    error: tuple[float, ...]
    platform: tuple[float, ...]
    effort: tuple[float, ...]
    noise_bandwidth: float = 1.0

    def scaled_platform(self, factor: float, entries: tuple[int, ...] | None = None) -> ChannelWeights:
        """These weights with the ``R_d`` entries ``entries`` (default all) multiplied by ``factor``."""
        chosen = range(len(self.platform)) if entries is None else entries
        return replace(
            self, platform=tuple(factor * w if i in chosen else w for i, w in enumerate(self.platform))
        )


@dataclass(frozen=True)
class ChannelDesign:
    """Result of :func:`design_channel`.

    ``K`` (LQR gain on ``X``), ``S`` (Riccati solution), ``E`` (closed-loop eigenvalues of the
    controllable design, ``A - B K``), ``A``, ``B``, ``Q`` (state weight), ``R`` of the design
    problem, ``C_e`` (sensation error ``e = C_e X``), and ``filter``: the washout ``W`` as a
    :class:`control.StateSpace` from the vehicle inputs of the channel to the outputs
    ``[u_s, x_d]`` (``output_names`` names them).
    """

    K: FloatArray
    S: FloatArray
    E: FloatArray
    A: FloatArray
    B: FloatArray
    Q: FloatArray
    R: FloatArray
    C_e: FloatArray
    filter: control.StateSpace
    output_names: tuple[str, ...]


def _vestibular_block(
    spec: ChannelSpec, parameters: VestibularParameters
) -> tuple[FloatArray, FloatArray, FloatArray]:
    systems = []
    if spec.otolith_axis is not None:
        systems.append(otolith_state_space(parameters, spec.otolith_axis))
    if spec.canal_axis is not None:
        systems.append(canal_state_space(parameters, spec.canal_axis))
    a = scipy.linalg.block_diag(*(np.asarray(s.A) for s in systems))
    b = scipy.linalg.block_diag(*(np.asarray(s.B) for s in systems))
    c = scipy.linalg.block_diag(*(np.asarray(s.C) for s in systems))
    return a, b, c


def _platform_block(
    spec: ChannelSpec, gravity: float
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray, list[str]]:
    """``A_d, B_d`` of ``x_d`` and the simulator's vestibular input ``M_x x_d + M_u u_s``."""
    names: list[str] = []
    m = int(spec.otolith_axis is not None) + int(spec.canal_axis is not None)
    if spec.otolith_axis is not None:
        names += ["integral_position", "position", "velocity"]
    if spec.canal_axis is not None:
        names += ["angle"] if spec.otolith_axis is not None else ["integral_angle", "angle"]
    n = len(names)
    a_d, b_d = np.zeros((n, n)), np.zeros((n, m))
    m_x, m_u = np.zeros((m, n)), np.eye(m)
    col = 0
    if spec.otolith_axis is not None:
        a_d[0, 1] = a_d[1, 2] = 1.0
        b_d[2, 0] = 1.0
        col = 1
    if spec.canal_axis is not None:
        i_angle = names.index("angle")
        b_d[i_angle, col] = 1.0
        if "integral_angle" in names:
            a_d[names.index("integral_angle"), i_angle] = 1.0
        if spec.otolith_axis is not None:
            m_x[0, i_angle] = spec.tilt_sign * gravity
    return a_d, b_d, m_x, m_u, names


def design_channel(
    channel: str,
    weights: ChannelWeights,
    parameters: VestibularParameters = REID_NAHON_1985,
    gravity: float = STANDARD_GRAVITY,
) -> ChannelDesign:
    """Solve one channel's optimal-washout Riccati equation and build its filter ``W``.

    Parameters
    ----------
    channel : {"surge_pitch", "sway_roll", "heave", "yaw"}
        The channel (:data:`CHANNELS`).
    weights : ChannelWeights
        ``Q``, ``R_d``, ``R`` and the shaping filter's bandwidth.
    parameters : VestibularParameters
        The vestibular model of vehicle and simulator occupant.
    gravity : float
        ``g₀`` in the tilt coordination term, m/s².

    Returns
    -------
    ChannelDesign
        ``K, S, E`` of :func:`control.lqr` on the design state ``[x_n, x_vv, x_vs, x_d]``, the
        design matrices, the sensation-error map ``C_e`` (``e = C_e X``), and the filter ``W``:
        inputs the channel's vehicle signals (``[f, ω]``, ``[f_z - g₀]`` or ``[ω_z]``), outputs
        ``[u_s, x_d]`` (simulator acceleration and/or angular velocity, then the platform states).

    Raises
    ------
    ConfigurationError
        For an unknown channel, weights of the wrong length, a non-positive ``R`` or
        ``noise_bandwidth``, or negative ``Q`` / ``R_d`` entries.
    """
    if channel not in CHANNELS:
        raise ConfigurationError(f"channel must be one of {sorted(CHANNELS)}, got {channel!r}")
    spec = CHANNELS[channel]
    a_v, b_v, c_v = _vestibular_block(spec, parameters)
    a_d, b_d, m_x, m_u, names = _platform_block(spec, gravity)
    m, n_v, n_d = b_v.shape[1], a_v.shape[0], a_d.shape[0]
    _check_weights(weights, m, n_d)
    n = m + 2 * n_v + n_d
    iv, isim, idd = slice(m, m + n_v), slice(m + n_v, m + 2 * n_v), slice(m + 2 * n_v, n)
    a = np.zeros((n, n))
    a[:m, :m] = -weights.noise_bandwidth * np.eye(m)
    a[iv, iv], a[iv, :m] = a_v, b_v
    a[isim, isim], a[isim, idd] = a_v, b_v @ m_x
    a[idd, idd] = a_d
    b = np.zeros((n, m))
    b[isim], b[idd] = b_v @ m_u, b_d
    err = np.zeros((m, n))
    err[:, iv], err[:, isim] = c_v, -c_v
    q = err.T @ np.diag(weights.error) @ err
    q[idd, idd] += np.diag(weights.platform)
    r = np.diag(weights.effort).astype(float)
    k, s, e = control.lqr(a, b, q, r)
    k = np.asarray(k)
    # the filter: state ξ = [x_vv, x_vs, x_d], input u_v = x_n, u_s = -K_n u_v - K_ξ ξ
    k_n, k_xi = k[:, :m], k[:, m:]
    a_xi, b_xi_v, b_xi_s = a[m:, m:], a[m:, :m], b[m:]
    a_w = a_xi - b_xi_s @ k_xi
    b_w = b_xi_v - b_xi_s @ k_n
    select = np.zeros((n_d, n - m))
    select[:, 2 * n_v :] = np.eye(n_d)
    c_w = np.vstack([-k_xi, select])
    d_w = np.vstack([-k_n, np.zeros((n_d, m))])
    inputs = (
        ["acceleration", "angular_velocity"][:m] if spec.otolith_axis is not None else ["angular_velocity"]
    )
    output_names = tuple(inputs + names)
    w = control.ss(a_w, b_w, c_w, d_w)
    return ChannelDesign(k, np.asarray(s), np.asarray(e), a, b, q, r, err, w, output_names)


def sensation_error_covariance(design: ChannelDesign) -> FloatArray:
    """Stationary covariance of the sensation error ``e`` of the closed-loop design when the
    shaping filters are driven by unit-intensity white noise: ``C_e X C_eᵀ`` with
    ``(A - B K) X + X (A - B K)ᵀ + G Gᵀ = 0``, ``G`` feeding the noise into ``x_n``. Its diagonal is
    the error variance the optimisation trades against platform motion and effort."""
    m = design.B.shape[1]
    a_cl = design.A - design.B @ design.K
    g = np.zeros((design.A.shape[0], m))
    g[:m] = np.eye(m)
    x = scipy.linalg.solve_continuous_lyapunov(a_cl, -g @ g.T)
    return np.asarray(design.C_e @ x @ design.C_e.T)


def _check_weights(weights: ChannelWeights, m: int, n_d: int) -> None:
    if len(weights.error) != m or len(weights.effort) != m or len(weights.platform) != n_d:
        raise ConfigurationError(
            f"weights need {m} error, {n_d} platform and {m} effort entries, got {weights}"
        )
    if min(weights.error) < 0.0 or min(weights.platform) < 0.0:
        raise ConfigurationError(f"error and platform weights must be >= 0, got {weights}")
    if min(weights.effort) <= 0.0 or weights.noise_bandwidth <= 0.0:
        raise ConfigurationError(f"effort weights and noise_bandwidth must be > 0, got {weights}")
