"""Multi-seed training: one agent per seed into ``OUT/seed_<k>``, the seeds fanned out over local
processes or Ray (``stewart-gym train ... --seeds 0,1,2 --workers N``)."""

from __future__ import annotations

from collections.abc import Callable
from functools import partial
from pathlib import Path
from typing import Any

from stewart_gym.cells import report_failures
from stewart_gym.parallel import Executor, ProgressBar, run_cells
from stewart_gym.validation import ConfigurationError


def parse_seeds(text: str) -> list[int]:
    """``"0,1,2"`` as distinct integers >= 0; ``ConfigurationError`` otherwise."""
    try:
        seeds = [int(item) for item in text.split(",") if item.strip()]
    except ValueError:
        raise ConfigurationError(f"--seeds must be comma-separated integers, got {text!r}") from None
    if not seeds or min(seeds) < 0 or len(set(seeds)) != len(seeds):
        raise ConfigurationError(f"--seeds must list distinct integers >= 0, got {text!r}")
    return seeds


def train_seeds(run: Callable[..., Any], seeds_text: str, out: str, executor: Executor) -> int:
    """Train ``run(seed=k, path=OUT/seed_k)`` for every seed; print one line per agent; the exit
    code (1 when a seed failed, the others' agents kept)."""
    seeds = parse_seeds(seeds_text)
    cells = [(f"seed_{k}", partial(run, seed=k, path=str(Path(out) / f"seed_{k}"))) for k in seeds]
    bar = ProgressBar(len(cells), "train")
    outcomes = run_cells(cells, executor, progress=bar.update)
    for outcome in outcomes:
        result = outcome.result
        if result is not None and result.interrupted:
            print(f"{outcome.label}: interrupted after {result.timesteps} steps (--resume {result.path})")
        elif result is not None:
            print(
                f"{outcome.label}: saved {result.path} after {result.timesteps} steps in "
                f"{result.seconds:.1f} s (best evaluation: return {result.best_return:.1f}, "
                f"failure rate {result.best_failure_rate:.2f})"
            )
    return report_failures([o.failure for o in outcomes if o.failure is not None], "train")
