"""Transmissibility |T(f)| and phase measured from the PyBullet simulation (stepped sine).

For each frequency the env runs a fresh episode with a single-sine base excitation along one
axis, driven by a policy; after ``settle`` seconds the payload and base accelerations (both the
mean over each control step, so the averaging cancels in the ratio) are fitted with a sine and a
cosine at that frequency over a whole number of periods, and ``T = payload / base``.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Sequence
from typing import Any

import gymnasium as gym
import numpy as np

from stewart_gym.models.nominal import STANDARD_GRAVITY
from stewart_gym.tasks.excitation import make_excitation
from stewart_gym.validation import ConfigurationError, finite, non_negative

AXIS_INDEX = {"x": 0, "y": 1, "z": 2}


def _fit(signal: np.ndarray, t: np.ndarray, frequency: float) -> complex:
    basis = np.column_stack((np.sin(2 * math.pi * frequency * t), np.cos(2 * math.pi * frequency * t)))
    (a, b), *_ = np.linalg.lstsq(basis, signal, rcond=None)
    return complex(a, b)


def _record(
    base: Any,
    policy: Any,
    excitation: Any,
    seed: int,
    settle_steps: int,
    measure_steps: int,
    k: int,
    label: str,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """One episode under ``excitation``: payload and base acceleration along axis ``k`` and the
    mid-step times (the centre of each control-step mean) over the ``measure_steps`` that follow
    ``settle_steps``."""
    if hasattr(policy, "reset"):
        policy.reset()
    obs, _ = base.reset(seed=seed, options={"excitation": excitation})
    payload, base_acc, times = [], [], []
    start = np.array([True])
    for step in range(settle_steps + measure_steps):
        action, _ = policy.predict(obs, episode_start=start)
        start = np.array([False])
        obs, _, terminated, _, info = base.step(action)
        if terminated:
            raise RuntimeError(f"{label} episode terminated: {info['termination']}")
        if step >= settle_steps:
            payload.append(info["payload_acceleration"][k])
            base_acc.append(info["base_acceleration"][k])
            times.append(info["time"] - 0.5 * base.dt)
    return np.asarray(payload), np.asarray(base_acc), np.asarray(times)


def frequency_grid(
    fmin: float, fmax: float, points: int, names: tuple[str, str, str] = ("fmin", "fmax", "points")
) -> np.ndarray:
    """``points`` log-spaced frequencies from ``fmin`` to ``fmax``, Hz; :class:`ConfigurationError`
    naming the argument (``names``: the CLI passes its options) unless both are finite with
    ``0 < fmin < fmax`` and ``points >= 2``."""
    finite(names[0], fmin)
    finite(names[1], fmax)
    if not (0 < fmin < fmax):
        raise ConfigurationError(f"need 0 < {names[0]} < {names[1]}, got {fmin}, {fmax}")
    if points < 2:
        raise ConfigurationError(f"{names[2]} must be >= 2, got {points}")
    return np.geomspace(fmin, fmax, points)


def measure_transmissibility(
    env: gym.Env,
    policy: Any,
    frequencies_hz: Sequence[float] | np.ndarray,
    axis: str = "z",
    amplitude: float = 0.05 * STANDARD_GRAVITY,
    settle: float = 1.5,
    measure_periods: int = 10,
    min_measure: float = 0.2,
    progress: Callable[[int, int, float, complex], None] | None = None,
) -> dict[str, list[float]]:
    """Stepped-sine transmissibility of ``env`` (StewartVibration-v0) under ``policy``.

    Parameters
    ----------
    env, policy
        The env (its episode length is ignored: the loop steps its unwrapped env) and an object
        with ``predict`` (and ``reset``), e.g. ``baselines.make("iff", env)``.
    frequencies_hz
        Excitation frequencies, Hz, each > 0 and below half the control rate.
    axis
        Base excitation and payload response axis, ``x``, ``y`` or ``z``.
    amplitude
        Base acceleration amplitude, m/s² (default 50 milli-g, the §5.3.1 sweep).
    settle, measure_periods, min_measure
        Seconds discarded, then periods (at least ``min_measure`` s) fitted, per frequency.

    Returns
    -------
    dict
        ``frequency_hz``, ``magnitude`` (|T|), ``magnitude_db`` and ``phase_deg`` lists.
    """
    if axis not in AXIS_INDEX:
        raise ConfigurationError(f"axis must be x, y or z; got {axis!r}")
    base: Any = env.unwrapped  # a stewart_gym env: dt, model
    nyquist = 0.5 / base.dt
    freqs = [float(f) for f in frequencies_hz]
    if not freqs or any(not (math.isfinite(f) and 0.0 < f < nyquist) for f in freqs):
        raise ConfigurationError(f"frequencies must be in (0, {nyquist:g}) Hz, got {frequencies_hz}")
    if not (math.isfinite(amplitude) and amplitude > 0):
        raise ConfigurationError(f"amplitude must be > 0, got {amplitude}")
    non_negative("settle", settle)
    non_negative("min_measure", min_measure)
    if isinstance(measure_periods, bool) or not isinstance(measure_periods, int) or measure_periods < 1:
        raise ConfigurationError(f"measure_periods must be an integer >= 1, got {measure_periods!r}")
    k = AXIS_INDEX[axis]
    result: dict[str, list[float]] = {
        "frequency_hz": [],
        "magnitude": [],
        "magnitude_db": [],
        "phase_deg": [],
    }
    for n, f in enumerate(freqs):
        periods = max(measure_periods, math.ceil(min_measure * f))
        steps_measure = int(round(periods / f / base.dt))
        steps_settle = int(round(settle / base.dt))
        excitation = make_excitation("sine", axis, amplitude=amplitude, frequency=f, fade_cycles=2.0)
        payload, base_acc, t = _record(
            base, policy, excitation, 0, steps_settle, steps_measure, k, f"{f:g} Hz"
        )
        ratio = _fit(payload, t, f) / _fit(base_acc, t, f)
        result["frequency_hz"].append(f)
        result["magnitude"].append(abs(ratio))
        result["magnitude_db"].append(20 * math.log10(abs(ratio)))
        result["phase_deg"].append(math.degrees(math.atan2(ratio.imag, ratio.real)))
        if progress is not None:
            progress(n + 1, len(freqs), f, ratio)
    return result


def measure_transmissibility_multisine(
    env: gym.Env,
    policy: Any,
    frequencies_hz: Sequence[float],
    axis: str = "z",
    amplitude: float = 0.05 * STANDARD_GRAVITY,
    settle: float = 1.5,
    window: float = 2.0,
    seed: int = 0,
) -> dict[str, list[float]]:
    """Transmissibility at many frequencies from ONE episode: the base acceleration is a sum of
    sines (``amplitude`` each, seeded random phases) at ``frequencies_hz``, every one a whole
    number of cycles in the ``window`` (so the sines are orthogonal over it); after ``settle``
    seconds, payload and base accelerations are fitted jointly with a sine and a cosine per
    frequency and ``T = payload / base`` per frequency. Valid because the isolator is linear at
    these amplitudes (``tests/test_force_feedback.py`` checks it against the stepped sine of
    :func:`measure_transmissibility`).

    Parameters
    ----------
    env, policy
        As :func:`measure_transmissibility`.
    frequencies_hz
        Distinct frequencies, Hz, each a multiple of ``1 / window`` and below half the control rate.
    axis, amplitude, settle
        As :func:`measure_transmissibility`.
    window
        Seconds fitted after ``settle``.
    seed
        Seed of the phases and of the env reset.

    Returns
    -------
    dict
        ``frequency_hz``, ``magnitude``, ``magnitude_db`` and ``phase_deg`` lists.
    """
    from stewart_gym.tasks.excitation import RandomExcitation, axis_direction

    if axis not in AXIS_INDEX:
        raise ConfigurationError(f"axis must be x, y or z; got {axis!r}")
    base: Any = env.unwrapped  # a stewart_gym env: dt, model
    nyquist = 0.5 / base.dt
    freqs = np.asarray([float(f) for f in frequencies_hz])
    if freqs.size == 0 or np.any(~np.isfinite(freqs)) or np.any(freqs <= 0) or np.any(freqs >= nyquist):
        raise ConfigurationError(f"frequencies must be in (0, {nyquist:g}) Hz, got {frequencies_hz}")
    if len(set(freqs.tolist())) != freqs.size:
        raise ConfigurationError(f"frequencies must be distinct, got {frequencies_hz}")
    if not (math.isfinite(window) and window > 0) or np.any(
        np.abs(freqs * window - np.round(freqs * window)) > 1e-9
    ):
        raise ConfigurationError(f"each frequency must be a multiple of 1/window = {1 / window:g} Hz")
    if not (math.isfinite(amplitude) and amplitude > 0):
        raise ConfigurationError(f"amplitude must be > 0, got {amplitude}")
    non_negative("settle", settle)
    k = AXIS_INDEX[axis]
    phases = np.random.default_rng(seed).uniform(0.0, 2.0 * math.pi, freqs.size)
    excitation = RandomExcitation(
        "multisine", axis, axis_direction(axis), amplitude * math.sqrt(freqs.size / 2.0),
        float(freqs.min()), float(freqs.max()), 1.0 / window, freqs, phases,
    )  # fmt: skip
    steps_settle, steps_measure = int(round(settle / base.dt)), int(round(window / base.dt))
    payload, base_acc, times = _record(
        base, policy, excitation, seed, steps_settle, steps_measure, k, "multisine"
    )
    t = times[:, None]
    basis = np.hstack((np.sin(2 * math.pi * freqs * t), np.cos(2 * math.pi * freqs * t)))
    coefficients, *_ = np.linalg.lstsq(basis, np.column_stack((payload, base_acc)), rcond=None)
    n = freqs.size
    ratio = (coefficients[:n, 0] + 1j * coefficients[n:, 0]) / (
        coefficients[:n, 1] + 1j * coefficients[n:, 1]
    )
    return {
        "frequency_hz": freqs.tolist(),
        "magnitude": np.abs(ratio).tolist(),
        "magnitude_db": (20 * np.log10(np.abs(ratio))).tolist(),
        "phase_deg": np.degrees(np.angle(ratio)).tolist(),
    }


def plot_bode(
    result: dict[str, list[float]], model_curve: dict[str, np.ndarray], path: str, title: str = ""
) -> None:
    """Bode magnitude (dB) and phase (deg): simulation points and the linear model's curve."""
    from stewart_gym.plotting import _pyplot

    plt = _pyplot()
    fig, (ax_m, ax_p) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    ax_m.semilogx(
        model_curve["frequency_hz"], 20 * np.log10(np.abs(model_curve["T"])), "k-", lw=1, label="linear model"
    )
    ax_m.semilogx(
        result["frequency_hz"], result["magnitude_db"], "o", color="tab:orange", ms=4, label="PyBullet"
    )
    ax_p.semilogx(model_curve["frequency_hz"], np.degrees(np.angle(model_curve["T"])), "k-", lw=1)
    ax_p.semilogx(result["frequency_hz"], result["phase_deg"], "o", color="tab:orange", ms=4)
    ax_m.set_ylabel("|T| [dB]")
    ax_p.set_ylabel("phase [deg]")
    ax_p.set_xlabel("frequency [Hz]")
    for ax in (ax_m, ax_p):
        ax.grid(alpha=0.3, which="both")
    ax_m.legend(fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def model_feedback(policy: Any) -> Callable[[np.ndarray], np.ndarray] | None:
    """``H(s)`` of a force-feedback baseline for the linear model (None: passive/unknown)."""
    tf = getattr(policy, "tf", None)
    if tf is None:
        return None
    return lambda s: np.asarray(tf(s), dtype=complex)


def write_json(path: str, env_id: str, policy: str, axis: str, result: dict[str, list[float]]) -> None:
    """A measurement (:func:`measure_transmissibility`'s ``result``) as JSON, with what was measured."""
    with open(path, "w", encoding="utf-8") as fh:
        json.dump({"env": env_id, "policy": policy, "axis": axis, **result}, fh, indent=2)
