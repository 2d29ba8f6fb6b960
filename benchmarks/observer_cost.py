"""Cost per control step of seed 001's observer against Newton-Raphson forward kinematics.

Both run on the same recorded leg lengths (fl_lqr driving the circle on StewartPosture-v0 in
``observation="leg_lengths"``): the observer's update (Runge-Kutta 4, its default one sub-step,
:class:`~baselines.leg_observer.LegLengthObserver`) and ``StewartGeometry.forward_kinematics``
warm-started from the previous pose (to 1e-12 m, the project's default), plus the ``J⁻¹ l̇``
twist solve that NR FK needs to match the observer's output. Reported: µs per call of each and
their ratio, measured in one run. ``python -m benchmarks.observer_cost``.
"""

from __future__ import annotations

import argparse
import time
from typing import Any

import gymnasium as gym
import numpy as np

import baselines
import stewart_gym  # noqa: F401  (registers the envs)
from baselines.leg_observer import LegLengthObserver, PlatformEstimate
from stewart_gym.models.platform_model import StewartPlatformModel


def record(steps: int) -> tuple[StewartPlatformModel, np.ndarray, np.ndarray, np.ndarray]:
    """The model, and per step the leg lengths, leg rates and commanded leg forces."""
    env = gym.make("stewart_gym/StewartPosture-v0", observation="leg_lengths", reference="circle")
    base: Any = env.unwrapped  # a stewart_gym env: model and layout
    model, layout = base.model, base.observation_layout
    policy = baselines.make("fl_lqr", env)
    policy.reset()
    obs, _ = env.reset(seed=0)
    lengths, rates, forces = [obs[layout["leg_lengths"]]], [obs[layout["leg_rates"]]], []
    for k in range(steps):
        action, _ = policy.predict(obs, episode_start=np.array([k == 0]))
        forces.append(np.asarray(action, dtype=float) * model.force_limit)
        obs, *_ = env.step(action)
        lengths.append(obs[layout["leg_lengths"]])
        rates.append(obs[layout["leg_rates"]])
    env.close()
    return model, np.array(lengths, dtype=float), np.array(rates, dtype=float), np.array(forces)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=1000)
    parser.add_argument("--repeats", type=int, default=3, help="best of this many passes")
    args = parser.parse_args(argv)
    model, lengths, rates, forces = record(args.steps)
    observer = LegLengthObserver(model)
    geometry = model.geometry
    dt = model.control_dt
    start = PlatformEstimate(model.home_position, np.eye(3), np.zeros(3), np.zeros(3))
    best_obs = best_fk = float("inf")
    for _ in range(args.repeats):
        estimate = start
        t0 = time.perf_counter()
        for k in range(args.steps):
            estimate = observer.update(estimate, forces[k], lengths[k], lengths[k + 1], dt)
        best_obs = min(best_obs, (time.perf_counter() - t0) / args.steps)
        pose = (start.position, start.rotation)
        t0 = time.perf_counter()
        for k in range(args.steps):
            pose = geometry.forward_kinematics(lengths[k + 1], *pose)
            np.linalg.solve(geometry.jacobian(*pose), rates[k + 1])
        best_fk = min(best_fk, (time.perf_counter() - t0) / args.steps)
    print(f"steps: {args.steps}, best of {args.repeats} passes, one process")
    print(f"observer update (RK4, {observer.substeps} sub-step): {best_obs * 1e6:8.1f} µs per step")
    print(f"Newton-Raphson FK + J⁻¹ l̇ (warm start):   {best_fk * 1e6:8.1f} µs per step")
    print(f"ratio observer / NR FK: {best_obs / best_fk:.2f}")


if __name__ == "__main__":
    main()
