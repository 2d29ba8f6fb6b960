"""Seed 003 force-feedback baselines in the PyBullet simulation (stepped sine, short dwell)."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

import baselines
import stewart_gym  # noqa: F401
from stewart_gym.transmissibility import measure_transmissibility

ENV = "stewart_gym/StewartVibration-v0"


def _peak(policy_name: str, axis: str, freqs, settle: float = 1.0, **kwargs) -> tuple[float, float]:
    env = gym.make(ENV)
    try:
        policy = baselines.make(policy_name, env, **kwargs)
        r = measure_transmissibility(env, policy, freqs, axis=axis, settle=settle, measure_periods=6)
    finally:
        env.close()
    k = int(np.argmax(r["magnitude_db"]))
    return r["magnitude_db"][k], r["frequency_hz"][k]


def test_passive_z_resonance_matches_linear_plunge() -> None:
    env = gym.make(ENV)
    f0 = env.unwrapped.model.plunge_frequency()
    freqs = f0 * np.array([0.1, 0.97, 1.0, 1.03, 5.0, 10.0])
    r = measure_transmissibility(env, baselines.make("passive", env), freqs, axis="z", settle=2.0)
    env.close()
    db = np.array(r["magnitude_db"])
    assert abs(db[0]) < 0.3  # ~0 dB well below resonance
    assert np.argmax(db) == 2  # the peak is within 3 % of the linear plunge frequency
    slope = (db[5] - db[4]) / np.log10(2.0)
    assert -43.0 < slope < -33.0, slope  # ~-40 dB/decade above


def test_iff_cuts_z_peak_by_15_db_and_keeps_roll_off() -> None:
    freqs = [15.0, 20.0, 23.0, 26.0, 30.0, 115.0, 230.0 / 1.0 if False else 200.0]
    env = gym.make(ENV)
    out = {}
    for name in ("passive", "iff"):
        out[name] = measure_transmissibility(env, baselines.make(name, env), freqs, axis="z", settle=1.5)
    env.close()
    passive, iff = np.array(out["passive"]["magnitude_db"]), np.array(out["iff"]["magnitude_db"])
    assert passive[:5].max() - iff[:5].max() >= 15.0, (passive, iff)
    assert abs(passive[-1] - iff[-1]) < 1.5 and abs(passive[-2] - iff[-2]) < 1.5


def test_pid_lowers_z_and_x_resonance() -> None:
    env = gym.make(ENV)
    out = {}
    for axis, freqs in (("z", [10.0, 12.0, 16.0, 23.0]), ("x", [6.0, 10.0, 15.0, 33.0])):
        for name in ("passive", "pid_force"):
            r = measure_transmissibility(env, baselines.make(name, env), freqs, axis=axis, settle=1.2)
            out[(axis, name)] = max(r["magnitude_db"])
    env.close()
    assert out[("z", "pid_force")] < out[("z", "passive")] - 10.0, out
    assert out[("x", "pid_force")] < out[("x", "passive")] - 10.0, out


@pytest.mark.slow
def test_p_and_d_shift_the_resonance() -> None:
    from baselines.force_feedback import DecentralizedForceFeedback

    env = gym.make(ENV)
    freqs = np.linspace(14, 34, 11)
    peaks = {}
    for label, kw in (("passive", {}), ("p", {"p": 0.4}), ("d", {"d_ms": -1.0})):
        r = measure_transmissibility(env, DecentralizedForceFeedback(env, **kw), freqs, axis="z", settle=2.0)
        peaks[label] = r["frequency_hz"][int(np.argmax(r["magnitude"]))]
    env.close()
    assert peaks["p"] > peaks["passive"] > peaks["d"], peaks
