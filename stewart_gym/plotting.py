"""Plots of reference vs response and videos of episodes (needs the ``plot`` extra)."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from stewart_gym.evaluation import Trajectory


def _pyplot():
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as error:
        raise ValueError("plotting needs matplotlib: pip install 'stewart-gym[plot]'") from error
    return plt


def plot_tracking(trajectory: Trajectory, path: str, title: str = "") -> None:
    """Six panels (x, y, z in mm; roll, pitch, yaw in deg): reference and measured response."""
    plt = _pyplot()
    t = np.asarray(trajectory.time)
    ref = np.hstack(
        (trajectory.stack("reference_position") * 1e3, np.degrees(trajectory.stack("reference_rpy")))
    )
    actual = np.hstack((trajectory.stack("position") * 1e3, np.degrees(trajectory.stack("rpy"))))
    labels = ("x [mm]", "y [mm]", "z [mm]", "roll [deg]", "pitch [deg]", "yaw [deg]")
    fig, axes = plt.subplots(3, 2, figsize=(10, 7), sharex=True)
    for k, ax in enumerate(axes.T.flat):
        ax.plot(t, ref[:, k], "k-", lw=1.2, label="reference")
        ax.plot(t, actual[:, k], "--", color="tab:orange", lw=1.2, label="response")
        ax.set_ylabel(labels[k])
        ax.grid(alpha=0.3)
    for ax in axes[-1]:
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
        raise ValueError("videos need imageio: pip install 'stewart-gym[plot]'") from error
    chosen = [f for f in frames[::every] if f is not None]
    if not chosen:
        raise ValueError("no frames to write (was the env created with render_mode='rgb_array'?)")
    rate = max(1, round(fps / every))
    if path.lower().endswith(".gif"):
        imageio.mimsave(path, chosen, duration=1.0 / rate, loop=0)
    else:
        try:
            imageio.mimsave(path, chosen, fps=rate)
        except (ValueError, RuntimeError, ImportError) as error:
            raise ValueError(
                f"cannot write {path}: {error}; use a .gif name or install imageio-ffmpeg"
            ) from error
