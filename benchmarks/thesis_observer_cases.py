"""Seed 001's output-feedback simulation cases (Tables 3.2-3.6, Figs. 3.3-3.7) on StewartPosture-v0.

Every policy runs with ``observation="leg_lengths"`` (leg lengths and rates, the reference):
``smc_observer`` (the §3.1 observer + task-space sliding mode), and for comparison ``fl_lqr`` and
``joint_pid`` (forward kinematics by Newton-Raphson, or none). The tables' trajectories are
missing from our copy of seed 001; each case is a design equivalent made with the env's own
references and keywords:

| case | seed 001 | reference |
|---|---|---|
| 1 translation | Table 3.2, Fig. 3.3 (x, y, z, x-y) | ``random``, translation only (≤ 50 mm per axis) |
| 2 rotation | Table 3.3, Fig. 3.4 (roll, pitch, yaw) | ``rotation``, 5° at 0.25/0.2/0.15 Hz |
| 3 circle | Table 3.4, Fig. 3.5 (x-y circle, z) | ``circle``, r = 100 mm, 4 s, 50 mm heave |
| 4 rotations | Table 3.5, Fig. 3.6 | ``rotation``, 3° at 0.5/0.4/0.3 Hz |
| 5 mass uncertainty | Table 3.6, Fig. 3.7 | case 3 under ``uncertainty`` (+10 % payload) |

Run ``python -m benchmarks.thesis_observer_cases`` (about a minute); ``--steps N`` shortens the
episodes.
"""

from __future__ import annotations

import argparse
import math
from typing import Any

import gymnasium as gym
import numpy as np

import baselines
import stewart_gym  # noqa: F401  (registers the envs)
from stewart_gym.evaluation import EpisodeResult, run_episode
from stewart_gym.models.rotations import rpy_to_matrix, so3_log

ENV_ID = "stewart_gym/StewartPosture-v0"
POLICIES = ("smc_observer", "fl_lqr", "joint_pid")
_HEAVE_CIRCLE = {"reference": "circle", "reference_kwargs": {"heave_amplitude": 0.05}}
#: case name -> StewartPosture-v0 keywords (all in ``observation="leg_lengths"``)
CASES: dict[str, dict[str, Any]] = {
    "1 translation": {
        "reference": "random",
        "reference_kwargs": {"max_translation": 0.05, "max_rotation": 0.0},
    },
    "2 rotation": {"reference": "rotation"},
    "3 circle": _HEAVE_CIRCLE,
    "4 rotations": {
        "reference": "rotation",
        "reference_kwargs": {
            "amplitudes_rad": (math.radians(3.0),) * 3,
            "frequencies_hz": (0.5, 0.4, 0.3),
        },
    },
    "5 mass uncertainty": {**_HEAVE_CIRCLE, "scenario": "uncertainty"},
}


def run_case(policy: str, case: str, steps: int | None = None, seed: int = 0) -> EpisodeResult:
    """One episode of ``policy`` on ``case`` (``steps``: a shorter episode)."""
    env = gym.make(ENV_ID, max_episode_steps=steps, observation="leg_lengths", **CASES[case])
    try:
        return run_episode(env, baselines.make(policy, env), seed=seed)
    finally:
        env.close()


def estimation_errors(result: EpisodeResult) -> tuple[np.ndarray, np.ndarray] | None:
    """Per step, the observer's position error (m) and rotation error (rad) against the
    simulated truth, or None for a policy that reports no estimate.

    ``policy_info[k]`` is the estimate at the observation step ``k`` was taken from, which is the
    truth in ``info[k - 1]`` (the state after the step before)."""
    infos = result.trajectory.policy_info
    if not infos or "estimated_position" not in infos[0]:
        return None
    position = np.array([i["estimated_position"] for i in infos[1:]])
    rpy = [i["estimated_rpy"] for i in infos[1:]]
    true_position = result.trajectory.stack("position")[:-1]
    true_rpy = result.trajectory.stack("rpy")[:-1]
    position_error = np.linalg.norm(position - true_position, axis=1)
    rotation_error = np.array(
        [
            np.linalg.norm(so3_log(rpy_to_matrix(*a) @ rpy_to_matrix(*b).T))
            for a, b in zip(rpy, true_rpy, strict=True)
        ]
    )
    return position_error, rotation_error


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=None, help="episode length (default 1000)")
    args = parser.parse_args(argv)
    header = (
        f"{'case':<20}{'policy':<14}{'end':<8}{'pos RMSE mm':>12}{'pos max mm':>12}"
        f"{'ori RMSE deg':>14}{'obs pos mm':>12}{'obs ori deg':>13}"
    )
    print(header)
    print("-" * len(header))
    for case in CASES:
        for policy in POLICIES:
            result = run_case(policy, case, args.steps)
            m = result.metrics
            errors = estimation_errors(result)
            if errors is None:
                observed = f"{'-':>12}{'-':>13}"
            else:
                pos_rms = math.sqrt(float(np.mean(errors[0] ** 2))) * 1e3
                ori_rms = math.degrees(math.sqrt(float(np.mean(errors[1] ** 2))))
                observed = f"{pos_rms:>12.4f}{ori_rms:>13.5f}"
            end = result.termination or "ok"
            print(
                f"{case:<20}{policy:<14}{end:<8}{m['rmse_position_mm']:>12.4f}"
                f"{m['max_position_error_mm']:>12.4f}{m['rmse_orientation_deg']:>14.5f}{observed}"
            )
    print("obs: RMS of the observer's estimation error against the simulated truth (smc_observer)")


if __name__ == "__main__":
    main()
