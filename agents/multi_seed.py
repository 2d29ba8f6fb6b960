"""Multi-seed training: one agent per seed into ``OUT/seed_<k>``, the seeds fanned out over local
processes or Ray (``stewart-gym train ... --seeds 0,1,2 --workers N``)."""

from __future__ import annotations

import numbers
from collections.abc import Callable, Sequence
from functools import partial
from pathlib import Path
from typing import Any

from agents.training_config import MAX_TRAINING_SEED
from stewart_gym.cells import report_failures
from stewart_gym.parallel import Executor, ProgressBar, run_cells
from stewart_gym.validation import ConfigurationError


def parse_seeds(text: str) -> list[int]:
    """``"0,1,2"`` as distinct integers >= 0; ``ConfigurationError`` otherwise."""
    try:
        seeds = [int(item) for item in text.split(",") if item.strip()]
    except ValueError:
        raise ConfigurationError(f"--seeds must be comma-separated integers, got {text!r}") from None
    return list(check_seeds(seeds, text))


def check_seeds(seeds: Sequence[int], given: str | None = None) -> tuple[int, ...]:
    """``seeds`` as a tuple of distinct integers from 0 to
    :data:`~agents.training_config.MAX_TRAINING_SEED`; ``ConfigurationError`` naming ``--seeds``
    (and ``given``, the text they were read from) otherwise."""
    values = tuple(seeds)
    integers = all(isinstance(k, numbers.Integral) and not isinstance(k, bool) for k in values)
    in_range = integers and bool(values) and 0 <= min(values) and max(values) <= MAX_TRAINING_SEED
    if not in_range or len(set(values)) != len(values):
        shown = given if given is not None else list(values)
        raise ConfigurationError(
            f"--seeds must list distinct integers from 0 to {MAX_TRAINING_SEED}, got {shown!r}"
        )
    return tuple(int(k) for k in values)


def train_seeds(run: Callable[..., Any], seeds: str | Sequence[int], out: str, executor: Executor) -> int:
    """Train ``run(seed=k, path=OUT/seed_k)`` for every seed (``"0,1,2"`` or the integers);
    print one line per agent; the exit code (1 when a seed failed, the others' agents kept)."""
    values = parse_seeds(seeds) if isinstance(seeds, str) else list(check_seeds(seeds))
    cells = [(f"seed_{k}", partial(run, seed=k, path=str(Path(out) / f"seed_{k}"))) for k in values]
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
