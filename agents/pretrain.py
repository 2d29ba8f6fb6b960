"""Recipes of the shipped agents: ``python -m agents.pretrain [NAME ...]`` retrains them into
``agents/pretrained/<env>/<agent>/`` (one after the other, one core each; run two processes with
different names to use both cores). ``NAME`` is ``<env>/<agent>``, e.g.
``StewartPosture-v0/residual_sac``; no name trains every recipe.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass

from agents.loading import PRETRAINED_DIR


@dataclass(frozen=True)
class Recipe:
    env: str
    agent: str
    algorithm: str
    timesteps: int
    residual: str | None = None
    scenarios: tuple[str, ...] = ("nominal",)
    seed: int = 0


ALL_SCENARIOS = ("nominal", "disturbance", "uncertainty", "noise")

RECIPES: tuple[Recipe, ...] = (
    Recipe("StewartPosture-v0", "ppo", "PPO", 1_000_000),
    Recipe("StewartPosture-v0", "residual_ppo", "PPO", 200_000, "fl_lqr", ALL_SCENARIOS),
    Recipe("StewartServo-v0", "ppo", "PPO", 700_000),
    Recipe("StewartServo-v0", "residual_sac", "SAC", 80_000, "fl_lqr", ALL_SCENARIOS),
    Recipe("Puma560Tracking-v0", "sac", "SAC", 120_000),
    Recipe("Puma560Tracking-v0", "residual_sac", "SAC", 80_000, "computed_torque", ALL_SCENARIOS),
    Recipe("StewartVibration-v0", "sac", "SAC", 120_000),
    Recipe("StewartVibration-v0", "residual_sac", "SAC", 80_000, "iff", ALL_SCENARIOS),
)


def command(recipe: Recipe) -> list[str]:
    """The ``stewart-gym train`` arguments of a recipe."""
    args = [
        "train", recipe.env, "--algo", recipe.algorithm, "--timesteps", str(recipe.timesteps),
        "--seed", str(recipe.seed), "--out", str(PRETRAINED_DIR / recipe.env / recipe.agent),
        "--scenarios", ",".join(recipe.scenarios), "--eval-every", "10000",
    ]  # fmt: skip
    if recipe.residual:
        args += ["--residual", recipe.residual]
    return args


def main(argv: list[str] | None = None) -> int:
    from stewart_gym.cli import main as cli

    names = argv if argv is not None else sys.argv[1:]
    known = {f"{r.env}/{r.agent}": r for r in RECIPES}
    unknown = [n for n in names if n not in known]
    if unknown:
        print(f"unknown recipes {unknown}; known: {', '.join(known)}", file=sys.stderr)
        return 2
    for recipe in [known[n] for n in names] if names else RECIPES:
        print(f"[pretrain] stewart-gym {' '.join(command(recipe))}", file=sys.stderr, flush=True)
        code = cli(command(recipe))
        if code:
            return code
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
