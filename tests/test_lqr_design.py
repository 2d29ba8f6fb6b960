"""Tests of the alpha-stabilized LQR and of the inverse-LQR reading of seed 000's gains."""

from __future__ import annotations

import math
from collections.abc import Callable

import control
import numpy as np
import pytest
import scipy.linalg

from baselines.lqr_design import (
    SEED000_GAINS,
    SEED000_PLATFORM_MASS,
    alpha_lqr,
    double_integrator,
    identify_double_integrator_weights,
)

I3, I6 = np.eye(3), np.eye(6)


def _per_axis_gains(K: np.ndarray) -> tuple[float, float]:
    """(kp, kd) of a gain ``[kp I, kd I]``, checking that it has that structure."""
    n = K.shape[0]
    kp, kd = K[0, 0], K[0, n]
    np.testing.assert_allclose(K, np.hstack((kp * np.eye(n), kd * np.eye(n))), atol=1e-9 * kp)
    return float(kp), float(kd)


def _assert_solves_shifted_riccati(A, B, Q, R, alpha, S) -> None:
    shifted = A + alpha * np.eye(A.shape[0])
    gain_term = S @ B @ np.linalg.solve(R, B.T) @ S
    residual = shifted.T @ S + S @ shifted - gain_term + Q
    scale = 2.0 * np.linalg.norm(shifted) * np.linalg.norm(S) + np.linalg.norm(gain_term)
    assert np.linalg.norm(residual) <= 1e-10 * (scale + np.linalg.norm(Q))


def _paper(key: str) -> tuple[float, float, float]:
    return SEED000_GAINS[key]


# ---------------------------------------------------------------------------------------------
# alpha_lqr
# ---------------------------------------------------------------------------------------------


def test_eq31_unit_double_integrator_with_identity_weights() -> None:
    A, B = double_integrator(n_axes=3)
    K, S, E = alpha_lqr(A, B, I6, I3, alpha=10.0)
    kp, kd = _per_axis_gains(K)
    assert kp == pytest.approx(401.00497, abs=1e-5)
    assert kd == pytest.approx(40.05012, abs=1e-5)
    paper_kp, paper_kd, _ = _paper("eq31")
    assert kp == pytest.approx(paper_kp, rel=0.005)
    assert kd == pytest.approx(paper_kd, rel=0.005)
    assert np.all(E.real < -10.0)
    expected = np.repeat([-20.025062 - 0.043193j, -20.025062 + 0.043193j], 3)
    np.testing.assert_allclose(np.sort_complex(E), expected, atol=1e-6)
    _assert_solves_shifted_riccati(A, B, I6, I3, 10.0, S)
    assert np.all(np.linalg.eigvalsh(S) > 0.0)


def test_returned_poles_are_those_of_the_unshifted_closed_loop() -> None:
    A, B = double_integrator(n_axes=2, mass=1.7)
    K, _, E = alpha_lqr(A, B, np.diag([3.0, 1.0, 0.5, 2.0]), np.diag([0.2, 1.0]), alpha=4.0)
    np.testing.assert_allclose(np.sort_complex(E), np.sort_complex(np.linalg.eigvals(A - B @ K)))
    assert np.all(np.diff(E.real) >= 0.0)  # sorted by real part


def test_alpha_zero_is_the_ordinary_lqr() -> None:
    A, B = double_integrator(n_axes=1)
    K, S, _ = alpha_lqr(A, B, np.eye(2), 1.0)
    K_ref, S_ref, _ = control.lqr(A, B, np.eye(2), np.eye(1))
    np.testing.assert_allclose(K, K_ref)
    np.testing.assert_allclose(S, S_ref)
    np.testing.assert_allclose(K, [[1.0, math.sqrt(3.0)]])


def test_alpha_sweep_keeps_every_pole_left_of_minus_alpha() -> None:
    A, B = double_integrator(n_axes=3)
    largest_gain = []
    for alpha in np.arange(1.0, 101.0):
        K, _, E = alpha_lqr(A, B, I6, I3, alpha=alpha)
        assert np.all(E.real < -alpha), alpha
        largest_gain.append(np.max(np.abs(K)))
    # Seed 000 Fig. 6: the largest gain grows with alpha.
    assert np.all(np.diff(largest_gain) > 0.0)


@pytest.mark.parametrize("seed", range(6))
@pytest.mark.parametrize("alpha", [0.0, 0.5, 3.0])
def test_random_weights_keep_poles_left_of_minus_alpha(seed: int, alpha: float) -> None:
    rng = np.random.default_rng(seed)
    n, m = 4, 2
    A, B = rng.normal(size=(n, n)), rng.normal(size=(n, m))
    L, P = rng.normal(size=(n, n)), rng.normal(size=(m, m))
    Q, R = L @ L.T, P @ P.T + 0.1 * np.eye(m)
    K, S, E = alpha_lqr(A, B, Q, R, alpha=alpha)
    assert np.all(E.real < -alpha)
    _assert_solves_shifted_riccati(A, B, Q, R, alpha, S)
    np.testing.assert_allclose(K, np.linalg.solve(R, B.T @ S), atol=1e-9)


@pytest.mark.parametrize("seed", range(4))
def test_cross_weight_with_psd_joint_weight(seed: int) -> None:
    rng = np.random.default_rng(100 + seed)
    n, m, alpha = 4, 2, 1.5
    A, B = rng.normal(size=(n, n)), rng.normal(size=(n, m))
    L = rng.normal(size=(n + m, n + m))
    W = L @ L.T + 0.05 * np.eye(n + m)
    Q, N, R = W[:n, :n], W[:n, n:], W[n:, n:]
    K, S, E = alpha_lqr(A, B, Q, R, alpha=alpha, N=N)
    assert np.all(E.real < -alpha)
    np.testing.assert_allclose(K, np.linalg.solve(R, B.T @ S + N.T), atol=1e-9)


def test_cross_weight_allows_an_indefinite_q_when_the_joint_weight_is_psd() -> None:
    A, B = double_integrator()
    # [[Q, N], [N^T, R]] = v v^T + diag(0, 0, 1) with v = (1, 0, -2): Q = diag(1, 0) is fine, and
    # Q - N R^-1 N^T = diag(1, 0) - 4/5 diag(1, 0) >= 0.
    Q, N, R = np.diag([1.0, 0.0]), np.array([[-2.0], [0.0]]), np.array([[5.0]])
    _, _, E = alpha_lqr(A, B, Q, R, alpha=1.0, N=N)
    assert np.all(E.real < -1.0)


# ---------------------------------------------------------------------------------------------
# double_integrator
# ---------------------------------------------------------------------------------------------


def test_double_integrator_matches_seed000_s1_and_eq29() -> None:
    A, B = double_integrator(n_axes=3, mass=SEED000_PLATFORM_MASS)
    np.testing.assert_array_equal(A, np.block([[np.zeros((3, 3)), I3], [np.zeros((3, 3))] * 2]))
    np.testing.assert_allclose(B, np.vstack((np.zeros((3, 3)), I3 / 1.26)))
    A1, B1 = double_integrator()
    np.testing.assert_array_equal(A1, [[0.0, 1.0], [0.0, 0.0]])
    np.testing.assert_array_equal(B1, [[0.0], [1.0]])


# ---------------------------------------------------------------------------------------------
# identify_double_integrator_weights
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("seed", range(8))
def test_identification_inverts_alpha_lqr(seed: int) -> None:
    rng = np.random.default_rng(seed)
    q1, q2 = rng.uniform(0.01, 1000.0, size=2)
    alpha, mass, r = rng.uniform(0.0, 20.0), rng.uniform(0.2, 5.0), rng.uniform(0.1, 10.0)
    K, S, E = alpha_lqr(*double_integrator(1, mass), np.diag([q1, q2]), r, alpha)
    found = identify_double_integrator_weights(K[0, 0], K[0, 1], alpha, mass, r)
    assert found["q1"] == pytest.approx(q1, rel=1e-6)
    assert found["q2"] == pytest.approx(q2, rel=1e-6)
    np.testing.assert_allclose(found["S"], S, rtol=1e-8)
    np.testing.assert_allclose(np.sort_complex(found["poles"]), np.sort_complex(E), rtol=1e-8)
    assert found["lqr_optimal"] and found["psd_weight_exists"]


def test_section41_first_gain_is_not_identity_weighted() -> None:
    kp, kd, alpha = _paper("sec4.1")
    # The alpha = 0 LQR with Q = I, R = I: [1, sqrt(3)] at unit mass, [1, sqrt(1 + 2 m)] at 1.26 kg.
    K_unit, _, _ = alpha_lqr(*double_integrator(), np.eye(2), 1.0, alpha)
    np.testing.assert_allclose(K_unit, [[1.0, 1.7320508]], atol=1e-7)
    K_heavy, _, _ = alpha_lqr(*double_integrator(1, SEED000_PLATFORM_MASS), np.eye(2), 1.0)
    np.testing.assert_allclose(K_heavy, [[1.0, 1.8761663]], atol=1e-7)
    # What it is: Q = diag(1, 0.7192) at unit mass, diag(1, 0.1992) at 1.26 kg (R = 1) ...
    unit = identify_double_integrator_weights(kp, kd, alpha)
    assert (unit["q1"], unit["q2"]) == pytest.approx((1.0, 0.7192), abs=1e-4)
    assert unit["lqr_optimal"]
    heavy = identify_double_integrator_weights(kp, kd, alpha, mass=SEED000_PLATFORM_MASS)
    assert (heavy["q1"], heavy["q2"]) == pytest.approx((1.0, 0.1992), abs=1e-4)
    # ... or Q = I with a mass of 0.860 kg.
    mass = (kd**2 - 1.0) / 2.0
    assert mass == pytest.approx(0.8596, abs=1e-4)
    K_fit, _, _ = alpha_lqr(*double_integrator(1, mass), np.eye(2), 1.0)
    np.testing.assert_allclose(K_fit, [[kp, kd]], rtol=1e-9)
    # The alpha = 0 design is already stable, contrary to the paper's text.
    np.testing.assert_allclose(unit["poles"], [-0.8245 + 0.565862j, -0.8245 - 0.565862j], atol=1e-6)


def test_eq31_printed_gain_is_the_rounded_identity_design() -> None:
    kp, kd, alpha = _paper("eq31")
    printed = identify_double_integrator_weights(kp, kd, alpha)
    assert (printed["q1"], printed["q2"]) == pytest.approx((160.16, -0.8), abs=1e-9)
    assert not printed["psd_weight_exists"]  # only because kd = 40.05 was printed as 40
    np.testing.assert_allclose(printed["poles"], [-20.0 + 0.632456j, -20.0 - 0.632456j], atol=1e-6)
    K, _, _ = alpha_lqr(*double_integrator(), np.eye(2), 1.0, alpha)
    exact = identify_double_integrator_weights(K[0, 0], K[0, 1], alpha)
    assert (exact["q1"], exact["q2"]) == pytest.approx((1.0, 1.0), rel=1e-8)
    # At the platform mass the identity weights give a clearly different gain.
    K_heavy, _, _ = alpha_lqr(*double_integrator(1, SEED000_PLATFORM_MASS), np.eye(2), 1.0, alpha)
    np.testing.assert_allclose(K_heavy, [[504.79834, 50.43982]], atol=1e-5)


def test_eq18_needs_an_indefinite_diagonal_or_a_coupled_psd_weight() -> None:
    kp, kd, alpha = _paper("eq18")
    unit = identify_double_integrator_weights(kp, kd, alpha)
    assert unit["q1"] == pytest.approx(-125000.0, abs=0.2)
    assert unit["q2"] == pytest.approx(62186.0, abs=0.05)
    assert unit["alpha_stable"] and not unit["diagonal_psd"] and not unit["lqr_optimal"]
    np.testing.assert_allclose(unit["poles"], [-251.38324, -3.41066], atol=1e-5)
    heavy = identify_double_integrator_weights(kp, kd, alpha, mass=SEED000_PLATFORM_MASS)
    assert (heavy["q1"], heavy["q2"]) == pytest.approx((-121433.2, 61475.2), abs=0.1)
    assert not heavy["diagonal_psd"]
    # A non-diagonal positive definite weight does give it: Eq. 18 is an alpha-LQR design.
    assert unit["psd_weight_exists"]
    Q = unit["Q_psd"]
    np.testing.assert_allclose(Q, [[372488.0, 124372.0], [124372.0, 62186.0]], atol=1.0)
    assert np.all(np.linalg.eigvalsh(Q) > 0.0)
    K, _, _ = alpha_lqr(*double_integrator(), Q, 1.0, alpha)
    np.testing.assert_allclose(K, [[kp, kd]], rtol=1e-9)


def test_eq32_poles_and_the_printed_weights() -> None:
    kp, kd, alpha = _paper("eq32")
    A, B = double_integrator(n_axes=3)
    K = np.hstack((kp * I3, kd * I3))
    poles = np.linalg.eigvals(A - B @ K)
    assert np.all(poles.real < -alpha)
    np.testing.assert_allclose(np.sort(poles.real)[::3], [-259.07836, -19.48214], atol=1e-5)
    # The printed Q is indefinite: no LQR problem, alpha_lqr refuses it ...
    Q_printed = np.block([[np.zeros((3, 3)), 312500.0 * I3], [312500.0 * I3, np.zeros((3, 3))]])
    np.testing.assert_allclose(np.linalg.eigvalsh(Q_printed)[[0, -1]], [-312500.0, 312500.0])
    with pytest.raises(ValueError, match="Q is indefinite"):
        alpha_lqr(A, B, Q_printed, 5.0 * I3, alpha=alpha)
    # ... and its Riccati equation has no stabilizing solution: the Hamiltonian has imaginary
    # eigenvalues (for both the unit and the platform mass).
    for mass in (1.0, SEED000_PLATFORM_MASS):
        A1, B1 = double_integrator(1, mass)
        shifted, Q1 = A1 + alpha * np.eye(2), Q_printed[np.ix_([0, 3], [0, 3])]
        hamiltonian = np.block([[shifted, -B1 @ B1.T / 5.0], [-Q1, -shifted.T]])
        assert np.min(np.abs(np.linalg.eigvals(hamiltonian).real)) < 1e-9
    # Every symmetric Q giving this K has Q22 / R = 61930, not the printed 0.
    unit = identify_double_integrator_weights(kp, kd, alpha)
    assert unit["q2"] == pytest.approx(61929.94, abs=0.2)
    assert unit["q1"] == pytest.approx(-624918.6, abs=0.1)
    assert not unit["diagonal_psd"]
    heavy = identify_double_integrator_weights(kp, kd, alpha, mass=SEED000_PLATFORM_MASS)
    assert (heavy["q1"], heavy["q2"]) == pytest.approx((-99989.0, 57856.8), abs=0.1)
    # Like Eq. 18 it is the alpha-LQR of a coupled positive definite weight.
    np.testing.assert_allclose(unit["Q_psd"], [[11761070, 619299], [619299, 61930]], atol=1.0)
    K1, _, _ = alpha_lqr(*double_integrator(), unit["Q_psd"], 1.0, alpha)
    np.testing.assert_allclose(K1, [[kp, kd]], rtol=1e-9)


@pytest.mark.parametrize("key", ["eq18", "eq32"])
def test_eq18_and_eq32_share_a_zero_position_weight_with_q12_31250(key: str) -> None:
    kp, kd, alpha = _paper(key)
    found = identify_double_integrator_weights(kp, kd, alpha)
    # Rounding of the printed kp (0.05) moves this by up to 12.3 for Eq. 32, by 0.04 for Eq. 18.
    assert found["q12_if_q11_zero"] == pytest.approx(31250.0, abs=0.05 if key == "eq18" else 12.5)
    Q = np.array([[0.0, 31250.0], [31250.0, found["q2"]]])
    assert np.linalg.eigvalsh(Q)[0] < 0.0  # indefinite: alpha_lqr rejects it ...
    with pytest.raises(ValueError, match="Q is indefinite"):
        alpha_lqr(*double_integrator(), Q, 1.0, alpha)
    # ... but a bare Riccati solver returns a positive definite stabilizing S and the paper's K.
    A, B = double_integrator()
    S = scipy.linalg.solve_continuous_are(A + alpha * np.eye(2), B, Q, np.eye(1))
    assert np.all(np.linalg.eigvalsh(S) > 0.0)
    np.testing.assert_allclose((B.T @ S).ravel(), [kp, kd], rtol=5e-6)


# ---------------------------------------------------------------------------------------------
# Errors name the parameter
# ---------------------------------------------------------------------------------------------

A2, B2 = double_integrator()
Q2, R1 = np.eye(2), np.eye(1)
INVALID: list[tuple[str, Callable[[], object]]] = [
    ("A", lambda: alpha_lqr(np.zeros((2, 3)), B2, Q2, R1)),
    ("A", lambda: alpha_lqr([[0.0, math.nan], [0.0, 0.0]], B2, Q2, R1)),
    ("B", lambda: alpha_lqr(A2, np.zeros((3, 1)), Q2, R1)),
    ("B", lambda: alpha_lqr(A2, [[0.0], [math.inf]], Q2, R1)),
    ("Q", lambda: alpha_lqr(A2, B2, np.eye(3), R1)),
    ("Q", lambda: alpha_lqr(A2, B2, [[1.0, 0.5], [0.0, 1.0]], R1)),
    ("Q", lambda: alpha_lqr(A2, B2, np.diag([1.0, -1.0]), R1)),
    ("R", lambda: alpha_lqr(A2, B2, Q2, np.eye(2))),
    ("R", lambda: alpha_lqr(A2, B2, Q2, 0.0)),
    ("R", lambda: alpha_lqr(A2, B2, Q2, -1.0)),
    ("R", lambda: alpha_lqr(*double_integrator(2), np.eye(4), [[1.0, 1.0], [0.0, 1.0]])),
    ("alpha", lambda: alpha_lqr(A2, B2, Q2, R1, alpha=-0.1)),
    ("alpha", lambda: alpha_lqr(A2, B2, Q2, R1, alpha=math.inf)),
    ("alpha", lambda: alpha_lqr(A2, B2, Q2, R1, alpha=math.nan)),
    ("N", lambda: alpha_lqr(A2, B2, Q2, R1, N=np.zeros((2, 2)))),
    ("N", lambda: alpha_lqr(A2, B2, Q2, R1, N=[[2.0], [0.0]])),
    ("kp", lambda: identify_double_integrator_weights(math.nan, 1.0, 0.0)),
    ("kd", lambda: identify_double_integrator_weights(1.0, math.inf, 0.0)),
    ("alpha", lambda: identify_double_integrator_weights(1.0, 1.0, -1.0)),
    ("mass", lambda: identify_double_integrator_weights(1.0, 1.0, 0.0, mass=0.0)),
    ("r", lambda: identify_double_integrator_weights(1.0, 1.0, 0.0, r=-1.0)),
    ("n_axes", lambda: double_integrator(0)),
    ("n_axes", lambda: double_integrator(1.5)),  # type: ignore[arg-type]
    ("mass", lambda: double_integrator(1, mass=-2.0)),
]


@pytest.mark.parametrize(("parameter", "call"), INVALID, ids=[p for p, _ in INVALID])
def test_invalid_arguments_raise_naming_the_parameter(parameter: str, call: Callable[[], object]) -> None:
    with pytest.raises(ValueError, match=rf"^{parameter}\b"):
        call()


def test_stabilizability_is_checked_for_the_shifted_system() -> None:
    A = np.diag([-1.0, 0.0])  # the first mode is stable but not controllable
    B = np.array([[0.0], [1.0]])
    _, _, E = alpha_lqr(A, B, np.eye(2), 1.0, alpha=0.5)
    assert np.all(E.real < -0.5)
    with pytest.raises(ValueError, match=r"\(A \+ alpha\*I, B\) is not stabilizable"):
        alpha_lqr(A, B, np.eye(2), 1.0, alpha=2.0)


def test_unobserved_imaginary_axis_mode_has_no_stabilizing_solution() -> None:
    oscillator = np.array([[0.0, 1.0], [-1.0, 0.0]])
    with pytest.raises(ValueError, match="no stabilizing solution"):
        alpha_lqr(oscillator, B2, np.zeros((2, 2)), 1.0)
    # A damped oscillator (-1 +- j) hits the same problem at alpha = 1, not at alpha = 2, where
    # its shifted modes are unstable and Q = 0 still has a stabilizing (minimum-energy) solution.
    damped = oscillator - np.eye(2)
    with pytest.raises(ValueError, match="no stabilizing solution"):
        alpha_lqr(damped, B2, np.zeros((2, 2)), 1.0, alpha=1.0)
    _, _, E = alpha_lqr(damped, B2, np.zeros((2, 2)), 1.0, alpha=2.0)
    assert np.all(E.real < -2.0)
