"""Gain of seed 001's nonlinear observer (§3.1, Theorem 3.1): the H∞ Riccati-like inequality.

In the coordinates ``z = Φ(x) = [h(x); L_f h(x)]`` (leg lengths and leg rates) the U-P-S
platform is a chain of double integrators plus Lipschitz perturbations (seed 001 Eq. 3.9),

    ż = A z + B L(z) + F H(z) u,    y = C z,

with ``A = [[0, I], [0, 0]]``, ``C = [I, 0]`` and, because ``Q g = [0; J M⁻¹ Jᵀ]``, ``F = B =
[0; I]``. The observer ``ẑ̇ = A ẑ + B L(ẑ) + F H(ẑ) u + K (y - C ẑ)`` (Eq. 3.10) converges as
``|z̃(t)| ≤ µ e^{-αt} |z̃(0)|`` when a symmetric ``P > 0`` satisfies (Theorem 3.1, (A4))

    (A - K C) P + P (A - K C)ᵀ + B Bᵀ + F Fᵀ + γ² P P + 2 α P ≤ 0,    γ² = γ_L² + u_M² γ_H².

What the text gets wrong or leaves out
--------------------------------------
Our copy of seed 001 prints the inequality garbled, ``(A-KC)P + P(A-KC)ᵀ + BBᵀ + FFᵀ + 2αPP ≤ 0``
with a stray "2 2" above it and the definition of γ half-lost (":math:`γ² L² + u_M² γ_H²`"); the
proof sketch is cut off after the Lyapunov function ``ν = z̃ᵀ P⁻¹ z̃`` (its Eq. 3.13). The form
above is the one that proof gives: with ``2 z̃ᵀ P⁻¹ B υ₁ ≤ z̃ᵀ P⁻¹ B Bᵀ P⁻¹ z̃ + γ_L² |z̃|²`` and
likewise for ``F υ₂`` (bound ``u_M γ_H``), ``ν̇ ≤ z̃ᵀ P⁻¹ [(A-KC) P + P (A-KC)ᵀ + BBᵀ + FFᵀ +
γ² P P] P⁻¹ z̃ ≤ -2α ν``. It is the inequality of the observer the thesis cites as [23]
(Ciccarella, Dalla Mora and Germani, "A Luenberger-like observer for nonlinear systems", Int. J.
Control 57(3), 1993, Theorem 3.1, written there with a single perturbation term), and the
Lipschitz/high-gain argument of Gauthier, Hammouri and Othman ("A simple observer for nonlinear
systems, applications to bioreactors", IEEE TAC 37(6), 1992). The theorem is stated for the SISO
case; the MIMO platform (m = 6) uses the same block form, one double integrator per leg.

Gain. With ``K = P Cᵀ / r`` the inequality holds with margin ``δ`` as an equality of the
H∞-type Riccati equation

    (A + αI) P + P (A + αI)ᵀ - P (2 CᵀC / r - γ² I) P + B Bᵀ + F Fᵀ + δ I = 0,

solved with :func:`scipy.linalg.solve_continuous_are` (an indefinite weight; the stabilising
solution is checked, not assumed). A smaller ``r`` is a higher gain (Gauthier et al.'s high-gain
parameter): the inequality has a solution for every γ once ``r`` is small enough.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg

from stewart_gym.validation import ConfigurationError

N_LEGS = 6


def z_coordinates(n_outputs: int = N_LEGS) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The linear part of seed 001 Eq. 3.9: ``A`` (2m×2m), ``B = F`` (2m×m), ``C`` (m×2m)."""
    eye = np.eye(n_outputs)
    zero = np.zeros((n_outputs, n_outputs))
    A = np.block([[zero, eye], [zero, zero]])
    B = np.vstack((zero, eye))
    C = np.hstack((eye, zero))
    return A, B, C


@dataclass(frozen=True)
class InequalityCheck:
    """Theorem 3.1's inequality evaluated for one gain: the largest eigenvalue of its left-hand
    side (negative: satisfied strictly) and the smallest eigenvalue of ``P`` (positive)."""

    max_eigenvalue: float
    min_p_eigenvalue: float

    @property
    def satisfied(self) -> bool:
        """True when ``P > 0`` and the left-hand side is negative definite."""
        return self.min_p_eigenvalue > 0.0 and self.max_eigenvalue < 0.0


def riccati_inequality(
    gain: np.ndarray, P: np.ndarray, alpha: float, gamma: float
) -> tuple[np.ndarray, InequalityCheck]:
    """Left-hand side of Theorem 3.1's inequality for the gain ``K`` and the matrix ``P``.

    Parameters
    ----------
    gain : ndarray, shape (2m, m)
        Observer gain ``K`` in z-coordinates.
    P : ndarray, shape (2m, 2m)
        Symmetric matrix of the Lyapunov function ``z̃ᵀ P⁻¹ z̃``.
    alpha : float
        Claimed exponential decay rate of the estimation error, 1/s.
    gamma : float
        Lipschitz bound ``γ = sqrt(γ_L² + u_M² γ_H²)`` of the perturbations.

    Returns
    -------
    lhs : ndarray, shape (2m, 2m)
        ``(A-KC) P + P (A-KC)ᵀ + BBᵀ + FFᵀ + γ² P P + 2αP`` (symmetrised).
    check : InequalityCheck
        Its largest eigenvalue and the smallest eigenvalue of ``P``.

    Raises
    ------
    ConfigurationError
        If the shapes do not fit a 2m-state, m-output double-integrator chain.
    """
    K = np.asarray(gain, dtype=float)
    P = np.asarray(P, dtype=float)
    m = K.shape[1] if K.ndim == 2 else 0
    if m == 0 or K.shape != (2 * m, m) or P.shape != (2 * m, 2 * m):
        raise ConfigurationError(f"gain must be (2m, m) and P (2m, 2m), got {K.shape} and {P.shape}")
    A, B, C = z_coordinates(m)
    closed = A - K @ C
    P_sym = 0.5 * (P + P.T)
    lhs = closed @ P_sym + P_sym @ closed.T + 2.0 * B @ B.T + gamma**2 * P_sym @ P_sym + 2.0 * alpha * P_sym
    lhs = 0.5 * (lhs + lhs.T)
    check = InequalityCheck(
        max_eigenvalue=float(np.linalg.eigvalsh(lhs).max()),
        min_p_eigenvalue=float(np.linalg.eigvalsh(P_sym).min()),
    )
    return lhs, check


def observer_gain(
    alpha: float = 10.0,
    gamma: float = 10.0,
    r: float = 1e-6,
    margin: float = 1e-6,
    n_outputs: int = N_LEGS,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, InequalityCheck]:
    """Gain of seed 001's observer (Eq. 3.6) from Theorem 3.1's H∞ Riccati-like inequality.

    Parameters
    ----------
    alpha : float
        Prescribed decay rate of the estimation error, 1/s (default 10).
    gamma : float
        Lipschitz bound of the perturbations ``L(z)`` and ``H(z) u`` (default 10 1/s²: gravity
        and the leg forces seen through a Jacobian that turns by about 1/l per metre, with
        l ≈ 1 m and up to about 1 g of leg-force acceleration; an estimate, not a proof).
    r : float
        Measurement weight of the design, ``K = P Cᵀ / r``; smaller is a higher gain (default
        1e-6, poles near -23 ± 32j 1/s per leg).
    margin : float
        ``δ``: the left-hand side is ``-δ I`` at the design point.
    n_outputs : int
        Number of measured leg lengths ``m`` (6).

    Returns
    -------
    K : ndarray, shape (2m, m)
        Gain in z-coordinates: ``K[:m]`` multiplies the leg-length error into the leg-length
        estimates, ``K[m:]`` into the leg rates.
    P : ndarray, shape (2m, 2m)
        Solution of the Riccati equation (positive definite).
    poles : ndarray, shape (2m,)
        Eigenvalues of ``A - K C``, 1/s.
    check : InequalityCheck
        The inequality evaluated for ``K`` and ``P`` (:func:`riccati_inequality`).

    Raises
    ------
    ConfigurationError
        If a parameter is not positive, or no positive definite solution exists (γ too large
        for this ``r``: lower ``r``).

    References
    ----------
    Seed 001 §3.1.2, Eqs. 3.6-3.13 and Theorem 3.1; Ciccarella, Dalla Mora and Germani (1993);
    Gauthier, Hammouri and Othman (1992). See the module docstring for the reconstructed form.

    Examples
    --------
    >>> K, P, poles, check = observer_gain()
    >>> check.satisfied, K.shape
    (True, (12, 6))
    """
    for name, value in (("alpha", alpha), ("gamma", gamma), ("r", r), ("margin", margin)):
        if not (np.isfinite(value) and value > 0.0):
            raise ConfigurationError(f"{name} must be positive and finite, got {value}")
    if n_outputs < 1:
        raise ConfigurationError(f"n_outputs must be at least 1, got {n_outputs}")
    # One leg's 2x2 design; the platform's is its Kronecker product with I_m (the legs decouple).
    A1, B1, C1 = z_coordinates(1)
    a = (A1 + alpha * np.eye(2)).T
    b = np.hstack((C1.T, np.eye(2)))
    weight = np.diag([r / 2.0, -1.0 / gamma**2, -1.0 / gamma**2])
    q = 2.0 * B1 @ B1.T + margin * np.eye(2)
    try:
        P1 = scipy.linalg.solve_continuous_are(a, b, q, weight)
    except (np.linalg.LinAlgError, ValueError) as exc:
        raise ConfigurationError(
            f"no observer gain for alpha={alpha}, gamma={gamma}, r={r}: {exc}; lower r"
        ) from exc
    eye = np.eye(n_outputs)
    P = np.kron(0.5 * (P1 + P1.T), eye)
    K = np.kron(P1 @ C1.T / r, eye)
    _, check = riccati_inequality(K, P, alpha, gamma)
    if not check.satisfied:
        raise ConfigurationError(
            f"no positive definite solution for alpha={alpha}, gamma={gamma}, r={r} "
            f"(min eig P {check.min_p_eigenvalue:.3g}, max eig {check.max_eigenvalue:.3g}); lower r"
        )
    A, _, C = z_coordinates(n_outputs)
    poles = np.linalg.eigvals(A - K @ C)
    return K, P, poles, check
