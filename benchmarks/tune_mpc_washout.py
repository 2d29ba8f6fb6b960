"""Tune the MPC washout as the classical one was tuned (:mod:`benchmarks.tune_classical_washout`):
a small grid search on the default maneuvers of :data:`MANEUVER_NAMES` (``random_drive`` with
seed 0), subject to the workspace (no episode ends at a stroke limit, the largest leg excursion
at most 95 % of half the stroke).

Two differences, both from issue 29: the cost is the cueing env's main metric, the combined
perceived-motion error over both senses in perception thresholds
(:func:`stewart_gym.cueing_metrics.cueing_metrics`), so that a specific-force gain bought with a
false rotation cue counts; and each point is run through the env itself (the pose servo and the
legs included), not open loop, since the MPC's tilt-rate limit is one of the parameters and its
cost is felt only through the vestibular model. Two grids:

1. the tilt-rate limit in {3, 4.5, 6} °/s (the canals' thresholds are 3.0 and 3.6 °/s; 3 is
   the default), the angular-velocity weight in {5, 10, 20} (the default 10 is the ratio of
   the squared thresholds, ``(0.17 m/s²)² / (3 °/s)²``, within 10 %), the displacement weight
   in {1, 2, 4} (the workspace's spring; default 2);
2. since the first grid's best lay on its edge in all three (6 °/s, 5, 1: 4.029 thresholds
   against the defaults' 4.812), the corner beyond it: the tilt rate in {6, 8} °/s, the
   angular-velocity weight in {2.5, 5}, the displacement weight in {0.5, 1}. Its best (8 °/s,
   5, 0.5: 3.853) lies on the tilt rate's edge again; the search stops there (a 20 s maneuver
   set costs a minute a point).

Run: ``python -m benchmarks.tune_mpc_washout`` (about 35 minutes of one core: 35 points × 7
maneuvers of 20 s; ``--refine`` runs the second grid only); prints every point and the best
feasible one, which is :data:`baselines.mpc_washout.TUNED_SETTINGS`.
"""

from __future__ import annotations

import itertools
import math
import sys
import time
from dataclasses import replace

import gymnasium as gym

import stewart_gym  # noqa: F401  (registers the envs)
from baselines.mpc_washout import DEFAULT_WEIGHTS, TUNED_SETTINGS, MPCSettings
from baselines.washout_policies import MPCWashoutPolicy
from stewart_gym.evaluation import run_episode
from stewart_gym.tasks.maneuvers import MANEUVER_NAMES

#: (tilt rates °/s, angular-velocity weights, displacement weights) of each grid
GRIDS = (
    ((3.0, 4.5, 6.0), (5.0, 10.0, 20.0), (1.0, 2.0, 4.0)),
    ((6.0, 8.0), (2.5, 5.0), (0.5, 1.0)),
)
MAX_STROKE_USE = 0.95
ENV_ID = "stewart_gym/StewartMotionCueing-v0"


def evaluate(settings: MPCSettings, envs: dict[str, gym.Env]) -> tuple[float, float, bool]:
    """Mean combined perceived error over the maneuvers, the largest stroke use, and whether an
    episode failed."""
    errors, use, failed = [], 0.0, False
    for env in envs.values():
        policy = MPCWashoutPolicy(env, **settings.keywords())
        metrics = run_episode(env, policy, seed=0).metrics
        errors.append(metrics["rms_perceived_motion_error"])
        use = max(use, metrics["max_stroke_use"])
        failed = failed or metrics["failure_rate"] > 0.0
    return sum(errors) / len(errors), use, failed


def main(argv: list[str] | None = None) -> None:
    args = sys.argv[1:] if argv is None else argv
    envs = {name: gym.make(ENV_ID, maneuver=name) for name in MANEUVER_NAMES}
    start = time.perf_counter()
    rows = []
    grids = GRIDS[1:] if "--refine" in args else GRIDS
    grid = list(dict.fromkeys(point for g in grids for point in itertools.product(*g)))
    for k, (tilt, angular, displacement) in enumerate(grid, 1):
        weights = replace(DEFAULT_WEIGHTS, angular_velocity=angular, displacement=displacement)
        settings = MPCSettings(weights=weights, tilt_rate=math.radians(tilt))
        error, use, failed = evaluate(settings, envs)
        rows.append((settings, error, use, failed))
        print(
            f"[{k}/{len(grid)}] tilt {tilt:.1f} deg/s  w_omega {angular:4.1f}  w_x {displacement:.1f}  "
            f"perceived {error:.4f}  stroke {use:.3f}{'  FAILED' if failed else ''}  "
            f"({time.perf_counter() - start:.0f} s)",
            flush=True,
        )
    feasible = [row for row in rows if not row[3] and row[2] <= MAX_STROKE_USE]
    best = min(feasible, key=lambda row: row[1])
    default = evaluate(MPCSettings(), envs)
    print(f"best: {best[0]}: perceived {best[1]:.4f}, stroke {best[2]:.3f}")
    print(f"defaults: perceived {default[0]:.4f}, stroke {default[1]:.3f}")
    verdict = "the best" if best[0] == TUNED_SETTINGS else "NOT the best"
    print(f"shipped TUNED_SETTINGS: {TUNED_SETTINGS} ({verdict})")


if __name__ == "__main__":
    main()
