"""The vestibular model against the step and frequency values of NOTES-actuators-cueing §3.1
(computed from seed 001 Table 2.1), and the discrete filter bank against python-control."""

from __future__ import annotations

import math

import control
import numpy as np
import pytest

from stewart_gym.models import vestibular as v
from stewart_gym.models.nominal import STANDARD_GRAVITY
from stewart_gym.validation import ConfigurationError

P = v.REID_NAHON_1985
T = np.arange(0.0, 60.0 + 1e-9, 0.001)


def _step(tf: control.TransferFunction) -> np.ndarray:
    return np.asarray(control.step_response(tf, T).outputs)


def test_table_2_1_parameters() -> None:
    assert v.vestibular_parameters("reid_nahon_1985") is P
    assert P.otolith_tau_l == (5.33,) * 3 and P.otolith_tau_s == (0.66,) * 3
    assert P.otolith_tau_a == (13.2,) * 3 and P.otolith_gain == (0.4,) * 3
    assert P.otolith_threshold == (0.17, 0.17, 0.28)
    assert P.canal_t_l == (6.1, 5.3, 10.2) and P.canal_t_s == (0.1,) * 3 and P.canal_t_a == (30.0,) * 3
    assert np.degrees(P.canal_threshold) == pytest.approx([3.0, 3.6, 2.6])
    with pytest.raises(ConfigurationError):
        v.vestibular_parameters("nope")


@pytest.mark.parametrize("axis", v.OTOLITH_AXES)
def test_otolith_step_and_gains(axis: str) -> None:
    tf = v.otolith_transfer_function(P, axis)
    y = _step(tf)
    i = int(np.argmax(y))
    assert y[i] == pytest.approx(0.8116, abs=1e-4)
    assert T[i] == pytest.approx(1.92, abs=0.01)
    assert np.interp([5.0, 10.0, 60.0], T, y) == pytest.approx([0.663, 0.503, 0.400], abs=1e-3)
    assert control.dcgain(tf) == pytest.approx(0.4)
    assert abs(tf(0.5j)) == pytest.approx(0.891, abs=1e-3)
    assert abs(tf(1.0j)) == pytest.approx(0.815, abs=1e-3)
    num, den = tf.num[0][0], tf.den[0][0]  # notes' monic form 1.5009(s + 0.0758)/(s² + 1.7028 s + 0.2843)
    assert num / den[0] == pytest.approx([1.5009, 1.5009 * 0.0758], rel=1e-3)
    assert den / den[0] == pytest.approx([1.0, 1.7028, 0.2843], abs=5e-5)


@pytest.mark.parametrize(
    ("axis", "peak", "t_peak", "y10", "under", "t_under"),
    [
        ("roll", 0.924, 0.40, 0.064, -0.090, 24.5),
        ("pitch", 0.917, 0.39, 0.033, -0.084, 22.4),
        ("yaw", 0.944, 0.44, 0.204, -0.112, 33.5),
    ],
)
def test_canal_step(axis: str, peak: float, t_peak: float, y10: float, under: float, t_under: float) -> None:
    tf = v.canal_transfer_function(P, axis)
    y = _step(tf)
    i, j = int(np.argmax(y)), int(np.argmin(y))
    assert (y[i], T[i]) == (pytest.approx(peak, abs=1e-3), pytest.approx(t_peak, abs=0.01))
    assert np.interp(10.0, T, y) == pytest.approx(y10, abs=1e-3)
    assert (y[j], T[j]) == (pytest.approx(under, abs=1e-3), pytest.approx(t_under, abs=0.1))
    assert control.dcgain(tf) == pytest.approx(0.0, abs=1e-12)


def test_canal_roll_frequency_response() -> None:
    tf = v.canal_transfer_function(P, "roll")
    assert [abs(tf(w * 1j)) for w in (0.5, 1.0, 10.0)] == pytest.approx([0.947, 0.981, 0.707], abs=1e-3)


@pytest.mark.parametrize("axis", [0, 1, 2])
def test_state_space_matches_transfer_function(axis: int) -> None:
    for ss, tf in (
        (v.otolith_state_space(P, axis), v.otolith_transfer_function(P, axis)),
        (v.canal_state_space(P, axis), v.canal_transfer_function(P, axis)),
    ):
        for w in (0.01, 0.3, 1.0, 7.0, 50.0):
            assert complex(ss(w * 1j)) == pytest.approx(complex(tf(w * 1j)), rel=1e-10)


def test_bank_matches_forced_response_on_random_input() -> None:
    dt, n = 0.01, 3000
    rng = np.random.default_rng(0)
    u = rng.normal(size=(6, n))
    bank = v.VestibularFilterBank(P, dt)
    bank.reset(np.zeros(3), np.zeros(3))
    out = np.array([np.concatenate(bank.step(u[:3, k], u[3:, k])) for k in range(n)]).T
    tfs = [v.otolith_transfer_function(P, i) for i in range(3)] + [
        v.canal_transfer_function(P, i) for i in range(3)
    ]
    t = np.arange(n + 1) * dt
    for ch, tf in enumerate(tfs):
        sampled = control.sample_system(tf, dt, method="zoh")
        y = np.asarray(control.forced_response(sampled, t, np.append(u[ch], 0.0)).outputs)
        np.testing.assert_allclose(out[ch], y[1:], atol=1e-6)


def test_bank_steps_columns_of_signals_as_it_steps_one() -> None:
    """``step_columns`` (the cueing task's two signals, one product) against ``step_stacked`` of
    each signal alone, 500 steps of random inputs: the same states, the outputs to rounding."""
    dt, n = 0.01, 500
    rng = np.random.default_rng(1)
    inputs = rng.normal(size=(n, 6, 2))
    banks = [v.VestibularFilterBank(P, dt) for _ in range(2)]
    for bank in banks:
        bank.reset(np.zeros(3), np.zeros(3))
    states = np.zeros((banks[0].n_states, 2))
    for k in range(n):
        states, outputs = banks[0].step_columns(states, inputs[k])
        for column, bank in enumerate(banks):
            np.testing.assert_allclose(
                np.concatenate(bank.step_stacked(inputs[k][:, column])),
                outputs[:, column],
                rtol=1e-12,
                atol=1e-12,
            )
            np.testing.assert_allclose(bank.state, states[:, column], rtol=1e-12, atol=1e-12)


def test_bank_step_matches_continuous_step_response() -> None:
    dt = 0.005
    bank = v.VestibularFilterBank(P, dt)
    rest = np.array([0.0, 0.0, STANDARD_GRAVITY])
    t = np.arange(0, 1001) * dt
    out = np.array([np.concatenate(bank.step(rest + [1.0, 0, 0], [0, 1.0, 0])) for _ in t[1:]])
    ref_f = np.asarray(control.step_response(v.otolith_transfer_function(P, "surge"), t).outputs)[1:]
    ref_w = np.asarray(control.step_response(v.canal_transfer_function(P, "pitch"), t).outputs)[1:]
    np.testing.assert_allclose(out[:, 0], ref_f, atol=1e-6)
    np.testing.assert_allclose(out[:, 4], ref_w, atol=1e-6)
    # heave stays at its rest perception; the other axes at zero
    np.testing.assert_allclose(out[:, 2], v.perceived_rest_specific_force(P)[2], atol=1e-9)
    np.testing.assert_allclose(out[:, [1, 3, 5]], 0.0, atol=1e-12)


def test_bank_rest_state_and_state_roundtrip() -> None:
    bank = v.VestibularFilterBank(P, 0.01)
    f, w = bank.step([0.0, 0.0, STANDARD_GRAVITY], np.zeros(3))
    assert f == pytest.approx([0.0, 0.0, 0.4 * STANDARD_GRAVITY])
    assert w == pytest.approx(np.zeros(3))
    bank.step([1.0, -0.5, 9.0], [0.1, 0.0, -0.2])
    saved = bank.state
    a = bank.step([0.3, 0.2, 9.9], [0.0, 0.1, 0.0])
    bank.set_state(saved)
    b = bank.step([0.3, 0.2, 9.9], [0.0, 0.1, 0.0])
    np.testing.assert_array_equal(np.concatenate(a), np.concatenate(b))
    assert bank.n_states == 15
    with pytest.raises(ConfigurationError):
        bank.set_state(np.zeros(3))
    with pytest.raises(ConfigurationError):
        bank.step([1.0, 2.0], [0.0, 0.0, 0.0])


def test_thresholds() -> None:
    f = np.array([0.16, -0.18, 0.27])
    w = np.radians([3.1, -3.5, -2.7])
    f_on, w_on = v.sensed(f, w, P)
    assert f_on.tolist() == [False, True, False]
    assert w_on.tolist() == [True, False, True]
    gated_f, gated_w = v.apply_thresholds(f, w, P)
    assert gated_f == pytest.approx([0.0, -0.18, 0.0])
    assert gated_w == pytest.approx([math.radians(3.1), 0.0, math.radians(-2.7)])
    shifted_f, shifted_w = v.apply_thresholds(f, w, P, shift=True)
    assert shifted_f == pytest.approx([0.0, -0.01, 0.0])
    assert shifted_w == pytest.approx(np.radians([0.1, 0.0, -0.1]))
    # works on time series too (leading axes)
    series_f, _ = v.apply_thresholds(np.tile(f, (4, 1)), np.tile(w, (4, 1)), P)
    assert series_f.shape == (4, 3)
