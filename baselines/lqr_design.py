"""alpha-stabilized LQR design (seed 000 §4.1) and an inverse-LQR check of the paper's gains.

Seed 000 designs its translational controller on the double integrator ``S1`` (and, after
feedback linearisation, its attitude controller on the unit double integrator of Eq. 29) with an
LQR of *prescribed degree of stability* ``alpha``: every closed-loop pole lies left of
``-alpha``. :func:`alpha_lqr` computes that design with python-control, :func:`double_integrator`
builds the plant, and :func:`identify_double_integrator_weights` runs the design backwards,
recovering the weights that produce a given gain.

Notes on seed 000's printed gains
---------------------------------
All gains are per axis, ``K = [kp I3, kd I3]`` on the state ``[position, velocity]``; "unit
double integrator" is Eq. 29's ``A = [[0, I], [0, 0]], B = [[0], [I]]`` (mass 1). The numbers
below are asserted in ``tests/test_lqr_design.py``.

- **Eq. 16 sign.** The paper's cost is printed with ``e^{-2at}``. Weighting with ``e^{-2 alpha t}``
  would let the closed-loop poles move *right* (to ``Re < +alpha``); the prescribed-degree-of-
  stability design weights with ``e^{+2 alpha t}``, which is the ordinary LQR of
  ``(A + alpha I, B)``. We treat the printed sign as a typo.
- **First gain of §4.1, K = [1, 1.649], alpha = 0.** Not the LQR with ``Q = I, R = I``: that is
  ``K = [1, sqrt(3)] = [1, 1.732]`` for the unit double integrator and ``[1, 1.876]`` for the
  paper's platform mass 1.26 kg (Table 2). ``[1, 1.649]`` is the alpha = 0 LQR of the unit double
  integrator with ``Q = diag(1, 0.7192), R = 1`` (or, with mass 1.26 kg, ``Q = diag(1, 0.1992)``);
  with ``Q = I, R = I`` it would need a mass of 0.860 kg. Its poles are ``-0.8245 +- 0.5659j``:
  contrary to the text, the alpha = 0 LQR is already asymptotically stable (only the open-loop
  poles sit on the imaginary axis), alpha just adds a stability margin.
- **Eq. 31, K = [400.4, 40], alpha = 10.** This is the alpha = 10 LQR of the unit double
  integrator with ``Q = I6, R = I3``, rounded: the exact gain is ``[401.005, 40.050]`` (0.15 % and
  0.13 % above the print), poles ``-20.025 +- 0.043j``. The printed, rounded gain corresponds to
  ``Q = diag(160.2, -0.8)`` (slightly indefinite only because of the rounding of kd); with mass
  1.26 kg, ``Q = I`` would give ``[504.8, 50.44]``, so Eq. 31 is indeed the unit-mass design.
- **Eq. 18, K = [857.3832, 254.7939], alpha = 2.** Poles ``-3.411`` and ``-251.383``, left of -2.
  No *diagonal* positive semidefinite Q gives it: the diagonal Q that reproduces it (unit double
  integrator, R = 1) is ``diag(-125000.0, 62186.0)``, and with mass 1.26 kg
  ``diag(-121433, 61475)``. It is the alpha-LQR of a non-diagonal positive definite weight,
  e.g. ``Q = [[372488, 124372], [124372, 62186]]`` (R = 1, unit mass).
- **Eq. 32, K = [5047.4, 278.5605], alpha = 10.** Poles ``-19.482`` and ``-259.078``, left of -10.
  The printed weights, ``Q = [[0, 312500 I], [312500 I, 0]], R = 5 I``, are indefinite
  (eigenvalues +-312500): :func:`alpha_lqr` rejects them, and their Riccati equation has no
  stabilizing solution anyway (its Hamiltonian has eigenvalues on the imaginary axis, for alpha
  = 2 and 10, mass 1 or 1.26 kg). They cannot produce this gain: for the double integrator every
  symmetric Q yielding a given K has the same ``Q22``, here ``Q22 / R = 61930``, not 0. No
  diagonal PSD Q gives it (the diagonal one is ``diag(-624919, 61930)``, R = 1; with mass
  1.26 kg ``diag(-99989, 57857)``), but a non-diagonal positive definite one does, e.g.
  ``[[11761070, 619299], [619299, 61930]]`` (R = 1, unit mass).
- **What Eq. 18 and Eq. 32 have in common.** Both are reproduced, to the printed digits, by a
  weight with a zero position entry ``Q11`` and ``Q12 / R = 31250`` (unit mass):
  ``Q = [[0, 31250], [31250, Q22]], R = 1`` with ``Q22 = 62186`` (Eq. 18, alpha = 2) or
  ``61930`` (Eq. 32, alpha = 10). With ``R = 5`` that is ``Q12 = 156250``, half the printed
  312500, as if 312500 were the coefficient of ``x1 x2`` in ``x^T Q x`` -- but with a ``Q22``
  block that the print lacks. These Q are indefinite (eigenvalues about -1.3e4 and 7.5e4), yet
  their Riccati equations have positive definite stabilizing solutions, so a Riccati solver that
  does not check the sign of Q (``scipy.linalg.solve_continuous_are``, for one) returns these
  gains. That is our best reading of how the paper's gains were obtained; it is a
  reconstruction, not something the paper states.
"""

from __future__ import annotations

import math
from typing import Any

import control
import numpy as np
from numpy.typing import ArrayLike, NDArray

from stewart_gym.validation import ConfigurationError, finite

__all__ = [
    "SEED000_GAINS",
    "SEED000_PLATFORM_MASS",
    "alpha_lqr",
    "double_integrator",
    "identify_double_integrator_weights",
]

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]

SEED000_PLATFORM_MASS = 1.26
"""Platform mass of seed 000, Table 2 (kg)."""

SEED000_GAINS: dict[str, tuple[float, float, float]] = {
    "sec4.1": (1.0, 1.649, 0.0),
    "eq18": (857.3832, 254.7939, 2.0),
    "eq31": (400.4, 40.0, 10.0),
    "eq32": (5047.4, 278.5605, 10.0),
}
"""Seed 000's printed per-axis gains ``(kp, kd, alpha)``; "sec4.1" is §4.1's unnumbered first."""

# Relative tolerance of the symmetry, definiteness and stability checks.
_TOLERANCE = 1e-10

_NO_STABILIZING_SOLUTION = (
    "the Riccati equation of (A + alpha*I, B, Q, R) has no stabilizing solution: Q must observe "
    "every mode of A + alpha*I on the imaginary axis"
)


# ---------------------------------------------------------------------------------------------
# Validation helpers
# ---------------------------------------------------------------------------------------------


def _matrix(value: ArrayLike, name: str) -> FloatArray:
    try:
        matrix = np.array(value, dtype=float)
    except (TypeError, ValueError):
        raise ConfigurationError(f"{name} must be a real matrix, got {value!r}") from None
    if matrix.ndim > 2:
        raise ConfigurationError(f"{name} must be at most 2-D, got shape {matrix.shape}")
    matrix = np.atleast_2d(matrix)
    if not np.all(np.isfinite(matrix)):
        raise ConfigurationError(f"{name} must be finite")
    return matrix


def _require_shape(matrix: FloatArray, shape: tuple[int, int], name: str) -> None:
    if matrix.shape != shape:
        raise ConfigurationError(f"{name} must have shape {shape}, got {matrix.shape}")


def _scalar(value: float, name: str, *, minimum: float, strict: bool) -> float:
    result = finite(name, value)
    if result < minimum or (strict and result == minimum):
        relation = ">" if strict else ">="
        raise ConfigurationError(f"{name} must be {relation} {minimum:g}, got {value!r}")
    return result


def _symmetric(matrix: FloatArray, name: str) -> FloatArray:
    scale = max(1.0, float(np.max(np.abs(matrix))))
    if not np.allclose(matrix, matrix.T, rtol=0.0, atol=_TOLERANCE * scale):
        raise ConfigurationError(f"{name} must be symmetric")
    return 0.5 * (matrix + matrix.T)


def _min_eigenvalue(matrix: FloatArray) -> tuple[float, float]:
    """Smallest eigenvalue of a symmetric matrix and the tolerance to compare it with zero."""
    eigenvalues = np.linalg.eigvalsh(matrix)
    return float(eigenvalues[0]), _TOLERANCE * max(1.0, float(np.max(np.abs(eigenvalues))))


def _check_stabilizable(A: FloatArray, B: FloatArray) -> None:
    """PBH test of ``(A, B)`` on the closed right half-plane; ``A`` is already shifted."""
    n = A.shape[0]
    scale = max(1.0, float(np.linalg.norm(A, 2)), float(np.linalg.norm(B, 2)))
    for eigenvalue in np.linalg.eigvals(A):
        if eigenvalue.real < -_TOLERANCE * scale:
            continue
        pencil = np.hstack((eigenvalue * np.eye(n) - A, B))
        singular_values = np.linalg.svd(pencil, compute_uv=False)
        if singular_values[-1] <= 1e-9 * scale:
            raise ConfigurationError(
                "(A + alpha*I, B) is not stabilizable: its mode at "
                f"{complex(eigenvalue):.6g} cannot be moved by B, so no gain puts every pole "
                "left of -alpha"
            )


def _validated(
    A: ArrayLike, B: ArrayLike, Q: ArrayLike, R: ArrayLike, alpha: float, N: ArrayLike | None
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray, float, FloatArray | None]:
    """Check the arguments of :func:`alpha_lqr` and return them as float arrays."""
    A_, B_ = _matrix(A, "A"), _matrix(B, "B")
    n = A_.shape[0]
    _require_shape(A_, (n, n), "A")
    if B_.shape[0] != n:
        raise ConfigurationError(f"B must have {n} rows (the size of A), got shape {B_.shape}")
    m = B_.shape[1]
    Q_, R_ = _matrix(Q, "Q"), _matrix(R, "R")
    _require_shape(Q_, (n, n), "Q")
    _require_shape(R_, (m, m), "R")
    Q_, R_ = _symmetric(Q_, "Q"), _symmetric(R_, "R")
    alpha_ = _scalar(alpha, "alpha", minimum=0.0, strict=False)

    smallest, tolerance = _min_eigenvalue(R_)
    if smallest <= tolerance:
        raise ConfigurationError(f"R must be positive definite, its smallest eigenvalue is {smallest:.6g}")
    if N is None:
        smallest, tolerance = _min_eigenvalue(Q_)
        if smallest < -tolerance:
            raise ConfigurationError(
                f"Q is indefinite (smallest eigenvalue {smallest:.6g}): the LQR cost is then not "
                "bounded below and has no solution; Q must be positive semidefinite"
            )
        return A_, B_, Q_, R_, alpha_, None
    N_ = _matrix(N, "N")
    _require_shape(N_, (n, m), "N")
    smallest, tolerance = _min_eigenvalue(np.block([[Q_, N_], [N_.T, R_]]))
    if smallest < -tolerance:
        raise ConfigurationError(
            "N makes the joint weight [[Q, N], [N^T, R]] indefinite (smallest eigenvalue "
            f"{smallest:.6g}); it must be positive semidefinite"
        )
    return A_, B_, Q_, R_, alpha_, N_


# ---------------------------------------------------------------------------------------------
# Design
# ---------------------------------------------------------------------------------------------


def alpha_lqr(
    A: ArrayLike,
    B: ArrayLike,
    Q: ArrayLike,
    R: ArrayLike,
    alpha: float = 0.0,
    N: ArrayLike | None = None,
) -> tuple[FloatArray, FloatArray, ComplexArray]:
    r"""LQR with a prescribed degree of stability ``alpha`` (seed 000 §4.1).

    Minimises

    .. math:: J = \int_0^\infty e^{2 \alpha t} (x^T Q x + u^T R u + 2 x^T N u) \, dt

    for :math:`\dot x = A x + B u` with the state feedback :math:`u = -K x`. Every closed-loop pole
    of :math:`A - B K` then has a real part below :math:`-\alpha`.

    Parameters
    ----------
    A : array_like, shape (n, n)
        State matrix.
    B : array_like, shape (n, m)
        Input matrix.
    Q : array_like, shape (n, n)
        State weight, symmetric positive semidefinite (when ``N`` is given, only the joint weight
        ``[[Q, N], [N^T, R]]`` needs to be).
    R : array_like, shape (m, m)
        Input weight, symmetric positive definite; a scalar is accepted when ``m = 1``.
    alpha : float, optional
        Prescribed degree of stability, finite and ``>= 0``; 0 is the ordinary LQR.
    N : array_like, shape (n, m), optional
        Cross weight between state and input.

    Returns
    -------
    K : numpy.ndarray, shape (m, n)
        Optimal gain, ``u = -K x``.
    S : numpy.ndarray, shape (n, n)
        Stabilizing solution of the Riccati equation of the shifted system ``(A + alpha I, B)``.
    E : numpy.ndarray, shape (n,)
        Closed-loop eigenvalues of ``A - B K`` (of the original, not the shifted, system), sorted
        by real part.

    Raises
    ------
    ValueError
        If a matrix has the wrong shape or is not finite, ``alpha`` is negative or not finite,
        ``R`` is not symmetric positive definite, ``Q`` is not symmetric or is indefinite (or,
        with ``N``, the joint weight is indefinite), or ``(A + alpha I, B)`` is not stabilizable
        or its Riccati equation has no stabilizing solution.

    Notes
    -----
    With :math:`\tilde x = e^{\alpha t} x` and :math:`\tilde u = e^{\alpha t} u` the weighted cost
    becomes the ordinary LQR cost of :math:`\dot{\tilde x} = (A + \alpha I) \tilde x + B \tilde u`,
    so the gain is that of ``control.lqr(A + alpha*I, B, Q, R, N)``. Its closed loop
    :math:`A + \alpha I - B K` is Hurwitz, hence :math:`\mathrm{Re}\,\lambda(A - BK) < -\alpha`
    [Anderson & Moore, *Optimal Control*, §3.5]. Seed 000's Eq. 16 prints the weight as
    :math:`e^{-2 a t}`; with that sign the shift would be :math:`A - \alpha I` and the poles could
    lie right of the imaginary axis, so we read it as a typo.

    Examples
    --------
    Seed 000, Eq. 31: the unit double integrator with ``Q = I, R = I`` and ``alpha = 10``.

    >>> A, B = double_integrator(n_axes=3)
    >>> K, S, E = alpha_lqr(A, B, np.eye(6), np.eye(3), alpha=10.0)
    >>> np.round(K[0, [0, 3]], 3)
    array([401.005,  40.05 ])
    >>> bool(np.all(E.real < -10.0))
    True
    """
    A_, B_, Q_, R_, alpha_, N_ = _validated(A, B, Q, R, alpha, N)
    shifted = A_ + alpha_ * np.eye(A_.shape[0])
    _check_stabilizable(shifted, B_)
    arguments = (shifted, B_, Q_, R_) if N_ is None else (shifted, B_, Q_, R_, N_)
    try:
        K, S, _ = control.lqr(*arguments)
    except (ValueError, np.linalg.LinAlgError, control.ControlArgument) as error:
        raise ValueError(_NO_STABILIZING_SOLUTION + f" ({error})") from error
    K, S = np.asarray(K, dtype=float), np.asarray(S, dtype=float)
    poles = np.linalg.eigvals(A_ - B_ @ K).astype(complex)
    # scipy's solver can return a non-stabilizing solution instead of failing (e.g. a mode of
    # A + alpha*I on the imaginary axis that Q does not see), so check the result.
    scale = max(1.0, alpha_, float(np.max(np.abs(poles))))
    if np.any(poles.real >= -alpha_ - _TOLERANCE * scale):
        raise ValueError(_NO_STABILIZING_SOLUTION)
    return K, S, poles[np.argsort(poles.real, kind="stable")]


def three_axis_alpha_lqr(
    alpha: float, q_weight: float = 1.0, r_weight: float = 1.0
) -> tuple[FloatArray, ComplexArray]:
    """Seed 000's design for one feedback-linearised platform channel (translation or attitude).

    Parameters
    ----------
    alpha : float
        Prescribed degree of stability, 1/s (see :func:`alpha_lqr`).
    q_weight, r_weight : float
        ``Q = q_weight I₆`` on the error and its rate, ``R = r_weight I₃`` on the acceleration.

    Returns
    -------
    K : ndarray, shape (3, 6)
        The gain of three decoupled unit double integrators, ``a = -K [e; ė]``.
    poles : ndarray, shape (6,)
        Closed-loop poles, sorted by real part.
    """
    A, B = double_integrator(3)
    K, _, poles = alpha_lqr(A, B, q_weight * np.eye(6), r_weight * np.eye(3), alpha)
    return K, poles


def double_integrator(n_axes: int = 1, mass: float = 1.0) -> tuple[FloatArray, FloatArray]:
    """State-space model of ``n_axes`` decoupled double integrators ``x'' = u / mass``.

    This is seed 000's translational subsystem ``S1`` (with ``mass`` the platform mass) and, with
    ``mass = 1``, its feedback-linearised attitude system Eq. 29.

    Parameters
    ----------
    n_axes : int, optional
        Number of axes, at least 1.
    mass : float, optional
        Mass (or unit inertia), positive.

    Returns
    -------
    A : numpy.ndarray, shape (2 n_axes, 2 n_axes)
        ``[[0, I], [0, 0]]`` for the state ``[positions, velocities]``.
    B : numpy.ndarray, shape (2 n_axes, n_axes)
        ``[[0], [I / mass]]``.

    Raises
    ------
    ValueError
        If ``n_axes`` is not a positive integer or ``mass`` is not positive and finite.
    """
    if isinstance(n_axes, bool) or not isinstance(n_axes, (int, np.integer)) or n_axes < 1:
        raise ConfigurationError(f"n_axes must be a positive integer, got {n_axes!r}")
    mass_ = _scalar(mass, "mass", minimum=0.0, strict=True)
    identity, zeros = np.eye(n_axes), np.zeros((n_axes, n_axes))
    A = np.block([[zeros, identity], [zeros, zeros]])
    B = np.vstack((zeros, identity / mass_))
    return A, B


# ---------------------------------------------------------------------------------------------
# Inverse LQR of the scalar double integrator
# ---------------------------------------------------------------------------------------------


def _psd_representative(q1: float, q2: float, alpha: float, tolerance: float) -> FloatArray | None:
    """The most positive-definite weight of the family ``[[q1 + 2 alpha c, c], [c, q2]]``.

    Its determinant ``(q1 + 2 alpha c) q2 - c^2`` is largest at ``c = alpha q2``, where it equals
    ``q2 (q1 + alpha^2 q2)``; returns ``None`` when no member of the family is PSD.
    """
    if q2 < -tolerance or q1 + alpha**2 * q2 < -tolerance:
        return None
    c = alpha * q2
    return np.array([[q1 + 2.0 * alpha * c, c], [c, q2]])


def identify_double_integrator_weights(
    kp: float, kd: float, alpha: float, mass: float = 1.0, r: float = 1.0
) -> dict[str, Any]:
    """Inverse alpha-LQR: the weights for which a scalar double-integrator gain is optimal.

    Given ``K = [kp, kd]`` for ``x'' = u / mass``, find ``Q = diag(q1, q2)`` such that
    ``alpha_lqr(*double_integrator(1, mass), Q, r, alpha)`` returns exactly ``K``.

    Parameters
    ----------
    kp, kd : float
        Position and velocity gains, ``u = -(kp x + kd x')``.
    alpha : float
        Degree of stability the gain was designed for, ``>= 0``.
    mass : float, optional
        Mass of the double integrator, positive.
    r : float, optional
        Input weight ``R``, positive; the weights scale with it.

    Returns
    -------
    dict
        ``"q1"``, ``"q2"`` (float) and ``"Q"`` (2x2): the diagonal weight.
        ``"S"`` (2x2): the Riccati matrix ``[[S11, m r kp], [m r kp, m r kd]]``.
        ``"poles"`` (2,): closed-loop poles of ``A - B K``, sorted by real part.
        ``"alpha_stable"`` (bool): every pole has real part below ``-alpha``.
        ``"diagonal_psd"`` (bool): ``q1, q2 >= 0``.
        ``"lqr_optimal"`` (bool): ``diagonal_psd`` and ``alpha_stable``, i.e. ``K`` is the
        alpha-LQR for a diagonal ``Q >= 0``.
        ``"psd_weight_exists"`` (bool) and ``"Q_psd"`` (2x2 or ``None``): whether some symmetric,
        possibly non-diagonal ``Q >= 0`` gives ``K`` (with ``alpha_stable``), and such a ``Q``.
        ``"q12_if_q11_zero"`` (float): the off-diagonal entry of the weight of the same family
        with ``Q11 = 0`` (NaN for ``alpha = 0``, where ``Q11`` is fixed).

    Raises
    ------
    ValueError
        If a gain is not finite, ``alpha < 0``, or ``mass`` or ``r`` is not positive.

    Notes
    -----
    From ``K = R^-1 B^T S`` with ``B = [0, 1/m]^T``: ``S12 = m r kp`` and ``S22 = m r kd``. The
    Riccati equation of the shifted system ``A_a = A + alpha I``,
    ``A_a^T S + S A_a - S B R^-1 B^T S + Q = 0``, has the off-diagonal entry
    ``S11 + 2 alpha S12 - r kp kd + Q12``; ``Q12 = 0`` fixes ``S11 = r kp kd - 2 alpha S12`` and
    the diagonal entries give

    ``q1 = r kp^2 - 2 alpha S11``,  ``q2 = r kd^2 - 2 S12 - 2 alpha S22``.

    Leaving ``S11`` free gives every symmetric weight that yields ``K``:
    ``Q(c) = [[q1 + 2 alpha c, c], [c, q2]]``; ``Q22 = q2`` is the same for all of them. If ``K``
    is alpha-stable and some ``Q(c) >= 0``, ``S`` is the stabilizing Riccati solution and ``K`` is
    that weight's alpha-LQR.
    """
    kp_ = _scalar(kp, "kp", minimum=-math.inf, strict=False)
    kd_ = _scalar(kd, "kd", minimum=-math.inf, strict=False)
    alpha_ = _scalar(alpha, "alpha", minimum=0.0, strict=False)
    m = _scalar(mass, "mass", minimum=0.0, strict=True)
    r_ = _scalar(r, "r", minimum=0.0, strict=True)

    s12, s22 = m * r_ * kp_, m * r_ * kd_
    s11 = r_ * kp_ * kd_ - 2.0 * alpha_ * s12
    q1 = r_ * kp_**2 - 2.0 * alpha_ * s11
    q2 = r_ * kd_**2 - 2.0 * s12 - 2.0 * alpha_ * s22

    poles = np.roots([1.0, kd_ / m, kp_ / m]).astype(complex)
    poles = poles[np.argsort(poles.real, kind="stable")]
    alpha_stable = bool(np.all(poles.real < -alpha_))
    # Round-off of a numerically designed K leaves a q that should be 0 slightly negative.
    tolerance = 1e-9 * max(1.0, r_ * kp_**2, r_ * kd_**2)
    diagonal_psd = q1 >= -tolerance and q2 >= -tolerance
    Q_psd = _psd_representative(q1, q2, alpha_, tolerance) if alpha_stable else None
    return {
        "q1": q1,
        "q2": q2,
        "Q": np.diag([q1, q2]),
        "S": np.array([[s11, s12], [s12, s22]]),
        "poles": poles,
        "alpha_stable": alpha_stable,
        "diagonal_psd": diagonal_psd,
        "lqr_optimal": diagonal_psd and alpha_stable,
        "psd_weight_exists": Q_psd is not None,
        "Q_psd": Q_psd,
        "q12_if_q11_zero": -q1 / (2.0 * alpha_) if alpha_ > 0.0 else math.nan,
    }
