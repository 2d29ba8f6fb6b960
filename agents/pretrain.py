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
    actor_warmup: int = 0


WARMUP = 10_000

RECIPES: tuple[Recipe, ...] = (
    Recipe("StewartPosture-v0", "sac", "SAC", 150_000, actor_warmup=WARMUP),
    Recipe(
        "StewartPosture-v0", "residual_sac", "SAC", 60_000, "fl_lqr", ("uncertainty",), actor_warmup=10_000
    ),
    Recipe("StewartServo-v0", "sac", "SAC", 150_000, actor_warmup=WARMUP),
    Recipe("StewartServo-v0", "residual_sac", "SAC", 60_000, "fl_lqr", ("uncertainty",), actor_warmup=WARMUP),
    Recipe("Puma560Tracking-v0", "sac", "SAC", 120_000, actor_warmup=WARMUP),
    Recipe("Puma560Tracking-v0", "residual_sac", "SAC", 60_000, "computed_torque", ("uncertainty",)),
    Recipe("StewartVibration-v0", "sac", "SAC", 150_000, actor_warmup=WARMUP),
    Recipe(
        "StewartVibration-v0", "residual_sac", "SAC", 150_000, "iff", ("disturbance",), actor_warmup=10_000
    ),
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
    if recipe.actor_warmup:
        args += ["--actor-warmup", str(recipe.actor_warmup)]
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
