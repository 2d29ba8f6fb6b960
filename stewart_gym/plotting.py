"""Plots of reference vs response and videos of episodes (needs the ``plot`` extra)."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from stewart_gym.evaluation import Trajectory
from stewart_gym.validation import ConfigurationError


def _pyplot():
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as error:
        raise ConfigurationError("plotting needs matplotlib: pip install 'stewart-gym[plot]'") from error
    return plt


def plot_joint_tracking(trajectory: Trajectory, path: str, title: str = "", joints: int = 3) -> None:
    """The first ``joints`` joint angles (deg), like seed 004 Figs. 9-26: reference, measured
    (sensor reading) and, when the policy reports one, estimated."""
    plt = _pyplot()
    t = np.asarray(trajectory.time)
    ref = np.degrees(trajectory.stack("reference_joint_positions"))
    measured = np.degrees(trajectory.stack("measured_joint_positions"))
    estimates = [p.get("estimated_positions") for p in trajectory.policy_info]
    has_estimate = bool(estimates) and all(e is not None for e in estimates)
    dt = t[1] - t[0] if len(t) > 1 else 0.0
    fig, axes = plt.subplots(joints, 1, figsize=(8, 2.4 * joints), sharex=True, squeeze=False)
    for k, ax in enumerate(axes[:, 0]):
        ax.plot(t, ref[:, k], "k-", lw=1.2, label="reference")
        ax.plot(t, measured[:, k], "-", color="tab:blue", lw=0.8, alpha=0.7, label="measured")
        if has_estimate:  # estimate k was made from the observation at t_k - dt
            est = np.degrees(np.array(estimates, dtype=float))
            ax.plot(t - dt, est[:, k], "--", color="tab:orange", lw=1.2, label="estimated")
        ax.set_ylabel(f"θ{k + 1} [deg]")
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("time [s]")
    axes[0, 0].legend(loc="best", fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_isolation(trajectory: Trajectory, path: str, title: str = "") -> None:
    """Payload vs base acceleration (m/s²) along x, y, z, like seed 003's time histories, with the
    RMS of each in the legend (info keys ``payload_acceleration``, ``base_acceleration``)."""
    plt = _pyplot()
    t = np.asarray(trajectory.time)
    payload = trajectory.stack("payload_acceleration")
    base = trajectory.stack("base_acceleration")
    fig, axes = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
    for k, ax in enumerate(axes):
        rms_base, rms_payload = (float(np.sqrt(np.mean(a[:, k] ** 2))) for a in (base, payload))
        ax.plot(t, base[:, k], "k-", lw=0.8, alpha=0.6, label=f"base (RMS {rms_base:.3g})")
        ax.plot(t, payload[:, k], "-", color="tab:orange", lw=1.0, label=f"payload (RMS {rms_payload:.3g})")
        ax.set_ylabel(f"a_{'xyz'[k]} [m/s²]")
        ax.grid(alpha=0.3)
        ax.legend(loc="upper right", fontsize=8)
    axes[-1].set_xlabel("time [s]")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_cueing(trajectory: Trajectory, path: str, title: str = "") -> None:
    """Perceived vehicle against perceived simulator: specific force (m/s², relative to rest) in
    surge, sway, heave and angular velocity (°/s) in roll, pitch, yaw, with each channel's RMS
    sensation error in the legend (info key ``cueing_signals``)."""
    plt = _pyplot()
    signals = trajectory.stack("cueing_signals")
    t = signals[:, 0]
    vehicle, simulator = signals[:, 1:7], signals[:, 7:13]
    names = ("surge [m/s²]", "sway [m/s²]", "heave [m/s²]", "roll [°/s]", "pitch [°/s]", "yaw [°/s]")
    fig, axes = plt.subplots(3, 2, figsize=(10, 7), sharex=True)
    for k, ax in enumerate(axes.T.flat):
        scale = 1.0 if k < 3 else 180.0 / np.pi
        v, s = vehicle[:, k] * scale, simulator[:, k] * scale
        rms = float(np.sqrt(np.mean((v - s) ** 2)))
        ax.plot(t, v, "k-", lw=1.2, label="perceived vehicle")
        ax.plot(t, s, "--", color="tab:orange", lw=1.2, label=f"perceived simulator (RMS error {rms:.3g})")
        ax.set_ylabel(names[k])
        ax.grid(alpha=0.3)
        ax.legend(loc="upper right", fontsize=7)
    for ax in axes[-1]:
        ax.set_xlabel("time [s]")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_tracking(trajectory: Trajectory, path: str, title: str = "") -> None:
    """Six panels (x, y, z in mm; roll, pitch, yaw in deg): reference and measured response; a
    fourth row with the legs' chamber pressures (bar) where ``info`` has them (pneumatic and
    hydraulic legs).
    Joint-space envs (info key ``reference_joint_positions``) get :func:`plot_joint_tracking`, the
    isolator :func:`plot_isolation`, motion cueing :func:`plot_cueing`."""
    if trajectory.info and "reference_joint_positions" in trajectory.info[0]:
        plot_joint_tracking(trajectory, path, title)
        return
    if trajectory.info and "base_acceleration" in trajectory.info[0]:  # vibration isolation
        plot_isolation(trajectory, path, title)
        return
    if trajectory.info and "cueing_signals" in trajectory.info[0]:  # motion cueing
        plot_cueing(trajectory, path, title)
        return
    plt = _pyplot()
    t = np.asarray(trajectory.time)
    ref = np.hstack(
        (trajectory.stack("reference_position") * 1e3, np.degrees(trajectory.stack("reference_rpy")))
    )
    actual = np.hstack((trajectory.stack("position") * 1e3, np.degrees(trajectory.stack("rpy"))))
    labels = ("x [mm]", "y [mm]", "z [mm]", "roll [deg]", "pitch [deg]", "yaw [deg]")
    first = trajectory.info[0] if trajectory.info else {}
    chambers = next(
        (
            rows
            for rows in (
                (("chamber_pressures_p", "p_p [bar abs]"), ("chamber_pressures_n", "p_n [bar abs]")),
                (("chamber_pressures_a", "p_A [bar]"), ("chamber_pressures_b", "p_B [bar]")),
            )
            if rows[0][0] in first
        ),
        None,
    )
    pressures = chambers is not None
    fig, all_axes = plt.subplots(4 if pressures else 3, 2, figsize=(10, 9 if pressures else 7), sharex=True)
    axes = all_axes[:3]
    if chambers is not None:
        for ax, (name, label) in zip(all_axes[3], chambers, strict=True):
            ax.plot(t, trajectory.stack(name) / 1e5, lw=0.9)
            ax.set_ylabel(label)
            ax.grid(alpha=0.3)
    for k, ax in enumerate(axes.T.flat):
        ax.plot(t, ref[:, k], "k-", lw=1.2, label="reference")
        ax.plot(t, actual[:, k], "--", color="tab:orange", lw=1.2, label="response")
        ax.set_ylabel(labels[k])
        ax.grid(alpha=0.3)
    for ax in all_axes[-1]:
        ax.set_xlabel("time [s]")
    axes[0, 0].legend(loc="best", fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def write_video(frames: Sequence[np.ndarray], path: str, fps: int = 30, every: int = 4) -> None:
    """Write every ``every``-th frame as a GIF, or an MP4 when imageio-ffmpeg is installed."""
    try:
        import imageio.v2 as imageio
    except ImportError as error:
        raise ConfigurationError("videos need imageio: pip install 'stewart-gym[plot]'") from error
    chosen: list[Any] = [f for f in frames[::every] if f is not None]
    if not chosen:
        raise ConfigurationError("no frames to write (was the env created with render_mode='rgb_array'?)")
    rate = max(1, round(fps / every))
    if path.lower().endswith(".gif"):
        imageio.mimsave(path, chosen, duration=1.0 / rate, loop=0)
    else:
        try:
            imageio.mimsave(path, chosen, fps=rate)
        except (ValueError, RuntimeError, ImportError) as error:
            raise ConfigurationError(
                f"cannot write {path}: {error}; use a .gif name or install imageio-ffmpeg"
            ) from error


def plot_sweep(
    rows: Sequence[dict],
    parameter: str,
    parameter_label: str,
    metric: str,
    metric_label: str,
    path: str,
    title: str = "",
) -> None:
    """A robustness sweep: the main metric (mean, and a band of ± one std over episodes) and the
    failure rate against the swept parameter, one line per policy."""
    plt = _pyplot()
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7, 6), sharex=True, height_ratios=(2, 1))
    positive = True
    for policy in dict.fromkeys(r["policy"] for r in rows):
        mine = [r for r in rows if r["policy"] == policy]
        x = np.array([r[parameter] for r in mine], dtype=float)
        mean = np.array([r[metric]["mean"] for r in mine], dtype=float)
        std = np.array([r[metric]["std"] for r in mine], dtype=float)
        fail = np.array([r["failure_rate"]["mean"] for r in mine], dtype=float)
        (line,) = top.plot(x, mean, marker="o", label=policy)
        top.fill_between(x, mean - std, mean + std, color=line.get_color(), alpha=0.2)
        bottom.plot(x, 100.0 * fail, marker="o", color=line.get_color())
        positive = positive and bool(np.all(mean - std > 0.0))
    means = [r[metric]["mean"] for r in rows]
    if positive and means and max(means) > 100.0 * max(min(means), 1e-300):
        top.set_yscale("log")
    top.set_ylabel(f"{metric_label}\n(failure-aware)")
    top.legend(fontsize=8)
    top.grid(alpha=0.3)
    bottom.set_ylabel("failure rate, %")
    bottom.set_ylim(-5.0, 105.0)
    bottom.set_xlabel(parameter_label)
    bottom.grid(alpha=0.3)
    if title:
        top.set_title(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
