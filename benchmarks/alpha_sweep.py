"""Seed 000 §5 in this simulator: sweep the prescribed degree of stability α from 1 to 100.

For each α the α-LQR of the unit double integrator (Eq. 29) is designed with two weight sets:

- ``first``: ``Q = I₆, R = I₃`` (the design of Eq. 31);
- ``corrected``: ``Q = 62500 I₆, R = I₃``. Seed 000's printed "corrected" weights (Eq. 32,
  ``Q = [[0, 312500 I], [312500 I, 0]], R = 5 I``) are indefinite and have no LQR solution
  (see :mod:`baselines.lqr_design`); we keep their scale, ``312500 / 5``, on a PSD diagonal.

Reported per α: the largest gain entry of K (seed 000 Fig. 6), and the largest and smallest
overshoot of the platform's attitude states (Figs. 7–10), for the ``regulation`` task of
``StewartServo-v0`` (start tilted by (5°, -5°, 5°), regulate to home) driven by the torque-mode
``fl_lqr`` baseline. The overshoot of a state is its excursion past its target on the side
opposite to its initial error, in percent of the initial error; "max"/"min" are over the three
quaternion vector components. Episodes that end early (servo limit, divergence) are flagged.

Run: ``python -m benchmarks.alpha_sweep [OUT_DIR]`` (writes ``alpha_sweep.json`` and
``alpha_sweep.png``).
"""

from __future__ import annotations

import json
import os
import sys
from typing import Any

import gymnasium as gym
import numpy as np

import stewart_gym  # noqa: F401  (registers the envs)
from baselines.lqr_design import alpha_lqr, double_integrator
from baselines.servo_control import ServoFeedbackLinearizationLQR
from stewart_gym.models.rotations import matrix_to_quaternion, rpy_to_matrix

DESIGNS: dict[str, tuple[float, float]] = {"first": (1.0, 1.0), "corrected": (62500.0, 1.0)}
DEFAULT_ALPHAS: tuple[float, ...] = (1, 2, 5, 10, 20, 30, 40, 50, 60, 70, 80, 90, 100)


def max_gain(alpha: float, q_weight: float, r_weight: float) -> float:
    """Largest entry of the α-LQR gain of the unit double integrator (seed 000 Fig. 6)."""
    A, B = double_integrator(3)
    K, _, _ = alpha_lqr(A, B, q_weight * np.eye(6), r_weight * np.eye(3), alpha)
    return float(np.abs(K).max())


def overshoots(errors: np.ndarray) -> np.ndarray:
    """Overshoot (%) of each column of ``errors`` past zero, opposite to its initial sign."""
    initial = errors[0]
    past = -np.sign(initial) * errors
    return 100.0 * np.maximum(past.max(axis=0), 0.0) / np.abs(initial)


def run_case(alpha: float, q_weight: float, r_weight: float, duration: float = 3.0) -> dict[str, Any]:
    """One regulation episode of the servo platform with ``fl_lqr`` at this α and weights."""
    env = gym.make("stewart_gym/StewartServo-v0", reference="regulation")
    try:
        policy = ServoFeedbackLinearizationLQR(env, alpha=alpha, q_weight=q_weight, r_weight=r_weight)
        obs, info = env.reset(seed=0)
        rho = [matrix_to_quaternion(rpy_to_matrix(*info["rpy"]))[1:]]
        peak_torque, termination = 0.0, None
        for _ in range(int(round(duration / env.unwrapped.dt))):
            action, _ = policy.predict(obs)
            obs, _, terminated, _, info = env.step(action)
            rho.append(matrix_to_quaternion(rpy_to_matrix(*info["rpy"]))[1:])
            peak_torque = max(peak_torque, float(np.abs(info["joint_torques"]).max()))
            if terminated:
                termination = info["termination"]
                break
    finally:
        env.close()
    values = overshoots(np.array(rho))
    return {
        "alpha": alpha,
        "max_overshoot_pct": float(values.max()),
        "min_overshoot_pct": float(values.min()),
        "peak_torque_nm": peak_torque,
        "termination": termination,
    }


def sweep(alphas: tuple[float, ...] = DEFAULT_ALPHAS) -> dict[str, Any]:
    """Gains and simulated overshoots for both designs."""
    result: dict[str, Any] = {"alphas": list(alphas), "designs": {}}
    for name, (q, r) in DESIGNS.items():
        gains = [max_gain(a, q, r) for a in alphas]
        cases = [run_case(a, q, r) for a in alphas]
        result["designs"][name] = {"q_weight": q, "r_weight": r, "max_gain": gains, "cases": cases}
    return result


def plot(result: dict[str, Any], path: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    alphas = result["alphas"]
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
    for name, design in result["designs"].items():
        axes[0].semilogy(alphas, design["max_gain"], "o-", label=name)
        cases = design["cases"]
        ok = [c["termination"] is None for c in cases]
        for ax, key in ((axes[1], "max_overshoot_pct"), (axes[2], "min_overshoot_pct")):
            ax.plot(alphas, [c[key] for c in cases], "o-", label=name)
            ax.plot(
                [a for a, k in zip(alphas, ok, strict=True) if not k],
                [c[key] for c, k in zip(cases, ok, strict=True) if not k],
                "rx",
                ms=10,
            )
    axes[0].set_title("max gain of K (Fig. 6)")
    axes[1].set_title("max overshoot, % (Figs. 7, 9)")
    axes[2].set_title("min overshoot, % (Figs. 8, 10)")
    for ax in axes:
        ax.set_xlabel("alpha [1/s]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle("StewartServo-v0, fl_lqr, regulation from (5°, -5°, 5°); x: episode ended early")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    out = args[0] if args else "."
    os.makedirs(out, exist_ok=True)
    result = sweep()
    with open(os.path.join(out, "alpha_sweep.json"), "w", encoding="utf-8") as f:
        json.dump(result, f, indent=2)
    plot(result, os.path.join(out, "alpha_sweep.png"))
    for name, design in result["designs"].items():
        print(f"design {name}: Q = {design['q_weight']} I, R = {design['r_weight']} I")
        print("  alpha  max_gain  max_os%  min_os%  peak_tau  end")
        for a, g, c in zip(result["alphas"], design["max_gain"], design["cases"], strict=True):
            print(
                f"  {a:5g}  {g:8.4g}  {c['max_overshoot_pct']:7.2f}  {c['min_overshoot_pct']:7.2f}"
                f"  {c['peak_torque_nm']:8.3f}  {c['termination']}"
            )
    return 0


if __name__ == "__main__":
    sys.exit(main())
