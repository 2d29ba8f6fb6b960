"""Seed 003 force-feedback baselines in the PyBullet simulation (§5.3), with measured numbers.

Transmissibility comes from ONE multisine episode per (policy, axis) (``measure_transmissibility_
multisine``: 1.5 s settle, 2 s window, 0.5 Hz grid), shared by the tests through module fixtures;
the first test checks it against the stepped sine. Figures measured (dB at Hz), Z: passive 27.7 at
23.0, IFF gain 25/50/100/200: 13.6/8.7/3.8/0.9, P 0.2/0.4: 25.4 at 26 / 24.8 at 30, D -0.1/-0.2 ms:
30.9/34.5 at 23, PID 4.0 at 10; X: passive 31.3 at 15.0, P 0.4 20.4 at 20, PID 2.7 at 5 (the
lowest grid point). ``python tests/test_force_feedback.py`` prints them all.
Full stepped-sine sweeps are ``slow``.
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

import baselines
import stewart_gym  # noqa: F401
from baselines.force_feedback import DecentralizedForceFeedback
from stewart_gym.transmissibility import measure_transmissibility, measure_transmissibility_multisine

ENV = "stewart_gym/StewartVibration-v0"
Z_GRID = [
    2.5,
    5,
    10,
    14,
    16,
    18,
    19,
    20,
    21,
    22,
    22.5,
    23,
    23.5,
    24,
    25,
    26,
    28,
    30,
    34,
    40,
    50,
    60,
    100,
    200,
]
X_GRID = [5, 10, 12, 13, 14, 14.5, 15, 15.5, 16, 17, 18, 20, 25, 30, 33, 33.5, 34, 35, 38, 45, 60, 100, 200]
IFF_GAINS = (25.0, 50.0, 100.0, 200.0)


@pytest.fixture(scope="module")
def env():
    e = gym.make(ENV)
    yield e
    e.close()


def _policies(env: gym.Env) -> dict:
    out = {"passive": lambda: baselines.make("passive", env), "pid": lambda: baselines.make("pid_force", env)}
    for g in IFF_GAINS:
        out[f"iff{g:g}"] = lambda g=g: baselines.make("iff", env, gain=g)
    for p in (0.2, 0.4):
        out[f"p{p:g}"] = lambda p=p: DecentralizedForceFeedback(env, p=p)
    for d in (-0.1, -0.2):
        out[f"d{d:g}"] = lambda d=d: DecentralizedForceFeedback(env, d_ms=d)
    return out


def _curve(env: gym.Env, name: str, axis: str) -> tuple[np.ndarray, np.ndarray]:
    grid = Z_GRID if axis == "z" else X_GRID
    r = measure_transmissibility_multisine(env, _policies(env)[name](), grid, axis=axis)
    return np.array(r["frequency_hz"]), np.array(r["magnitude_db"])


@pytest.fixture(scope="module")
def z(env) -> dict:
    names = ("passive", "pid", *(f"iff{g:g}" for g in IFF_GAINS), "p0.2", "p0.4", "d-0.1", "d-0.2")
    return {name: _curve(env, name, "z") for name in names}


@pytest.fixture(scope="module")
def x(env) -> dict:
    return {name: _curve(env, name, "x") for name in ("passive", "pid", "p0.4")}


def _peak(curve: tuple[np.ndarray, np.ndarray]) -> tuple[float, float]:
    f, db = curve
    k = int(np.argmax(db))
    return float(db[k]), float(f[k])


def _isolation_starts(curve: tuple[np.ndarray, np.ndarray]) -> float:
    """First grid frequency above the peak where |T| < 1 (0 dB): the start of the isolation region."""
    f, db = curve
    k = int(np.argmax(db))
    return float(f[(f > f[k]) & (db < 0.0)][0])


def test_multisine_agrees_with_stepped_sine(env) -> None:
    freqs = [10.0, 23.0, 100.0]
    stepped = measure_transmissibility(env, baselines.make("passive", env), freqs, axis="z", settle=1.5)
    multi = measure_transmissibility_multisine(env, baselines.make("passive", env), freqs, axis="z")
    # measured: stepped 1.84 / 27.72 / -24.55 dB, multisine 1.84 / 27.76 / -24.61 dB
    assert np.allclose(stepped["magnitude_db"], multi["magnitude_db"], atol=0.3)


def test_passive_z_resonance_matches_linear_plunge(env, z) -> None:
    f, db = z["passive"]
    f0 = env.unwrapped.model.plunge_frequency()  # 22.995 Hz
    assert abs(db[0]) < 0.3  # 2.5 Hz: ~0 dB well below resonance
    assert abs(_peak(z["passive"])[1] / f0 - 1.0) < 0.03  # measured: 27.7 dB at 23.0 Hz
    slope = (db[-1] - db[-2]) / np.log10(2.0)  # 100 -> 200 Hz, measured -36.7 dB/decade
    assert -43.0 < slope < -33.0, slope


def test_iff_cuts_z_peak_by_15_db_and_keeps_roll_off(z) -> None:
    passive, iff = z["passive"][1], z["iff200"][1]
    assert _peak(z["passive"])[0] - _peak(z["iff200"])[0] >= 15.0  # measured 27.7 -> 0.9 dB
    assert np.all(np.abs(passive[-2:] - iff[-2:]) < 1.5)  # 100, 200 Hz: -24.6/-35.7 vs -24.1/-34.8


def test_integral_gain_lowers_the_peak_monotonically(z) -> None:
    """§5.3.1: the resonance peak falls as the integral gain grows (passive, I = -25 ... -200)."""
    peaks = [_peak(z[name])[0] for name in ("passive", *(f"iff{g:g}" for g in IFF_GAINS))]
    assert all(a > b + 2.0 for a, b in zip(peaks, peaks[1:], strict=False)), peaks  # 27.7 13.6 8.7 3.8 0.9
    # small gains leave the resonance where it was (22.5 and 22.0 Hz vs 23.0 Hz)
    assert all(abs(_peak(z[f"iff{g:g}"])[1] / 23.0 - 1) < 0.05 for g in (25.0, 50.0))


def test_proportional_shifts_the_isolation_region_up(z, x) -> None:
    """§5.3.2: P alone barely changes the peak but moves resonance and isolation region up."""
    assert _peak(z["passive"])[1] < _peak(z["p0.2"])[1] < _peak(z["p0.4"])[1]  # 23 < 26 < 30 Hz
    assert _isolation_starts(z["passive"]) < _isolation_starts(z["p0.4"])  # 34 -> 50 Hz
    assert abs(_peak(z["p0.4"])[0] - _peak(z["passive"])[0]) < 6.0  # 27.7 vs 24.8 dB
    assert _peak(x["passive"])[1] < _peak(x["p0.4"])[1]  # bending 15 -> 20 Hz
    assert _isolation_starts(x["passive"]) < _isolation_starts(x["p0.4"])  # 25 -> 30 Hz


def test_derivative_alone_amplifies_without_shifting(z) -> None:
    """§5.3.2 says D alone moves the isolation region DOWN; in this model (convention of
    baselines/force_feedback.py) a negative D only removes damping: the peak grows (27.7 -> 30.9
    -> 34.5 dB for D = -0.1, -0.2 ms) at an unchanged 23 Hz and the 0 dB point stays at 34 Hz;
    from about D = -0.3 ms the loop is unstable. The paper's 'large negative D amplifies' holds,
    its downward shift is not reproduced (see the report)."""
    peaks = [_peak(z[name]) for name in ("passive", "d-0.1", "d-0.2")]
    assert peaks[0][0] < peaks[1][0] < peaks[2][0], peaks
    assert {p[1] for p in peaks} == {23.0}
    assert _isolation_starts(z["d-0.2"]) == _isolation_starts(z["passive"])


def test_pid_lowers_z_and_x_resonance(z, x) -> None:
    """§5.3.3 gains (I = -200, D = -2 ms, P = -2.5): peak and natural frequency both drop."""
    for curves, drop in ((z, 20.0), (x, 20.0)):
        (p_db, p_f), (c_db, c_f) = _peak(curves["passive"]), _peak(curves["pid"])
        assert c_db < p_db - drop and c_f < p_f, (
            p_db,
            p_f,
            c_db,
            c_f,
        )  # Z 27.7@23 -> 4.0@10; X 31.3@15 -> 2.7@5


@pytest.mark.slow
def test_stepped_sine_full_sweeps_passive_iff_pid() -> None:
    """The stepped-sine version of the fast tests (one episode per frequency)."""
    env = gym.make(ENV)
    f0 = env.unwrapped.model.plunge_frequency()
    freqs = f0 * np.array([0.1, 0.97, 1.0, 1.03, 5.0, 10.0])
    r = measure_transmissibility(env, baselines.make("passive", env), freqs, axis="z", settle=2.0)
    db = np.array(r["magnitude_db"])
    assert abs(db[0]) < 0.3 and np.argmax(db) == 2
    assert -43.0 < (db[5] - db[4]) / np.log10(2.0) < -33.0
    grid = [15.0, 20.0, 23.0, 26.0, 30.0, 115.0, 200.0]
    out = {
        n: measure_transmissibility(env, baselines.make(n, env), grid, axis="z") for n in ("passive", "iff")
    }
    passive, iff = np.array(out["passive"]["magnitude_db"]), np.array(out["iff"]["magnitude_db"])
    assert passive[:5].max() - iff[:5].max() >= 15.0
    assert abs(passive[-1] - iff[-1]) < 1.5 and abs(passive[-2] - iff[-2]) < 1.5
    for axis, grid in (("z", [10.0, 12.0, 16.0, 23.0]), ("x", [6.0, 10.0, 15.0, 33.0])):
        peaks = {
            n: max(
                measure_transmissibility(env, baselines.make(n, env), grid, axis=axis, settle=1.2)[
                    "magnitude_db"
                ]
            )
            for n in ("passive", "pid_force")
        }
        assert peaks["pid_force"] < peaks["passive"] - 10.0, peaks
    env.close()


if __name__ == "__main__":  # the figures quoted above, one line per (axis, policy)
    _env = gym.make(ENV)
    for _axis, _names in (("z", list(_policies(_env))), ("x", ["passive", "pid", "p0.4"])):
        for _name in _names:
            _f, _db = _curve(_env, _name, _axis)
            _level, _at = _peak((_f, _db))
            print(
                f"{_axis} {_name:8s} peak {_level:5.1f} dB at {_at:5.1f} Hz, 0 dB from "
                f"{_isolation_starts((_f, _db)):g} Hz, 100/200 Hz {_db[-2]:.1f}/{_db[-1]:.1f} dB",
                flush=True,
            )
    _env.close()
