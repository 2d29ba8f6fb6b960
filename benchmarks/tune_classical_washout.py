"""Tune the classical washout on the maneuver registry: a small grid search (fairness, NOTES §3.2).

Nahon & Reid (1990) found that "with enough effort, most algorithms can be massaged to perform
reasonably well", so a comparison of washouts is fair only when the classical one is tuned on the
same cost. This script searches, per translational axis (surge, sway; the axes are independent
in :class:`baselines.classical_washout.ClassicalWashout` but for the shared tilt low pass, which is
held at its default), over

- the specific-force scale ``k_f`` in {0.3, 0.4, 0.5, 0.6, 0.7},
- the high-pass ``ω_n`` in {2.0, 2.5, 3.0, 3.5, 4.0} rad/s (``ζ = 1``),
- the return-to-zero ``ω_b`` in {0.5, 1.0, 1.5} rad/s,

the parameters that minimise the mean over the default maneuvers of :data:`MANEUVER_NAMES`
(``random_drive`` with seed 0) of the RMS specific-force error ``f_vehicle - f_platform`` on that
axis, where ``f_platform = Rᵀ (a + g)`` from the translational channel's acceleration and the
command's attitude (:func:`baselines.classical_washout.platform_specific_force`), subject to the
unclipped command staying inside 95 % of the workspace box on every maneuver (a 5 % margin for
the discretisation between the 10 ms samples and for the env's tracking). The error is the raw
specific-force error, not the perceived one: the vestibular model is a separate part (issue 21)
and this tuning does not use it. The tilt channel (5 rad/s, 3 °/s) and the rotational channel are
kept at their defaults: the tilt rate limit is a perception bound, and the rotational channel does
not enter this cost (the maneuvers have no body roll or pitch, and yaw does not change ``Rᵀ g``).

Run: ``python -m benchmarks.tune_classical_washout`` (about a minute); prints the best set per axis.
"""

from __future__ import annotations

import itertools

import numpy as np

from baselines.classical_washout import (
    DEFAULT_PARAMETERS,
    ClassicalWashout,
    ClassicalWashoutParameters,
    platform_specific_force,
)
from stewart_gym.tasks.cueing_frames import WORKSPACE_POSITION, WORKSPACE_RPY
from stewart_gym.tasks.maneuvers import MANEUVER_NAMES, Maneuver, make_maneuver

SCALES = (0.3, 0.4, 0.5, 0.6, 0.7)
OMEGAS = (2.0, 2.5, 3.0, 3.5, 4.0)
RETURNS = (0.5, 1.0, 1.5)
MARGIN = 0.95
TAIL = 5.0  # seconds run past each maneuver's end, to see the washout's return


def run(washout: ClassicalWashout, maneuver: Maneuver, tail: float = TAIL) -> tuple[np.ndarray, ...]:
    """Drive ``washout`` through ``maneuver`` at its ``dt``: unclipped positions (n, 3), rpy (n, 3),
    and specific-force errors ``f_vehicle - f_platform`` (n, 3)."""
    times = np.arange(0.0, maneuver.duration + tail, washout.dt)
    motion = maneuver.sample(times)
    washout.reset()
    positions, rpys, errors = (np.zeros((len(times), 3)) for _ in range(3))
    for k in range(len(times)):
        washout.step(motion.specific_force[k], motion.angular_velocity[k])
        command = washout.unclipped
        positions[k], rpys[k] = command.position, command.rpy
        errors[k] = motion.specific_force[k] - platform_specific_force(washout.acceleration, command.rpy)
    return positions, rpys, errors


def evaluate(parameters: ClassicalWashoutParameters) -> tuple[np.ndarray, np.ndarray]:
    """Per axis (x, y, z): mean RMS specific-force error over the maneuvers, and the largest
    fraction of the workspace used (position on that axis, or the attitude that axis tilts)."""
    washout = ClassicalWashout(0.01, parameters)
    rms, use = [], np.zeros(3)
    for name in MANEUVER_NAMES:
        positions, rpys, errors = run(washout, make_maneuver(name))
        rms.append(np.sqrt(np.mean(errors**2, axis=0)))
        rpy_use = np.abs(rpys).max(axis=0) / WORKSPACE_RPY
        use = np.maximum(use, np.abs(positions).max(axis=0) / WORKSPACE_POSITION)
        use = np.maximum(use, [rpy_use[1], rpy_use[0], 0.0])  # surge tilts pitch, sway tilts roll
        use = np.maximum(use, rpy_use[2])  # yaw, from the rotational channel, bounds every set
    return np.mean(rms, axis=0), use


def main() -> None:
    rows = []
    for scale, omega, back in itertools.product(SCALES, OMEGAS, RETURNS):
        parameters = ClassicalWashoutParameters(
            specific_force_scale=(scale, scale, DEFAULT_PARAMETERS.specific_force_scale[2]),
            translational_omega=(omega, omega, DEFAULT_PARAMETERS.translational_omega[2]),
            return_omega=(back, back, DEFAULT_PARAMETERS.return_omega[2]),
        )
        rms, use = evaluate(parameters)
        rows.append((scale, omega, back, rms, use))
        print(
            f"k_f {scale:.1f} w_n {omega:.1f} w_b {back:.1f}  rms {rms[:2].round(3)}  use {use[:2].round(3)}",
            flush=True,
        )
    for axis, label in enumerate(("surge", "sway")):
        feasible = [row for row in rows if row[4][axis] <= MARGIN]
        best = min(feasible, key=lambda row: row[3][axis])
        rms, use = best[3][axis], best[4][axis]
        print(f"best {label}: k_f {best[0]}, w_n {best[1]}, w_b {best[2]}: rms {rms:.4f} m/s², use {use:.3f}")
    default_rms, default_use = evaluate(DEFAULT_PARAMETERS)
    print(f"defaults: rms {default_rms[:2].round(4)} use {default_use[:2].round(3)}")


if __name__ == "__main__":
    main()
