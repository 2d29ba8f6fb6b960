"""Evaluation cells: one policy in one env configuration for a number of seeded episodes, the unit
that ``compare`` and ``robustness`` fan out over :func:`stewart_gym.parallel.run_cells`."""

from __future__ import annotations

import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import gymnasium as gym

from stewart_gym.evaluation import Evaluation, Policy, evaluate
from stewart_gym.parallel import CellFailure, CellOutcome, Executor, ProgressBar, run_cells

__all__ = ["EvaluationCell", "report_failures", "run_evaluations"]


@dataclass(frozen=True)
class EvaluationCell:
    """:func:`~stewart_gym.evaluation.evaluate` of one policy, as a picklable callable.

    ``make_env`` and ``make_policy`` must pickle (module-level functions or ``functools.partial``
    of them); episode ``k`` is seeded ``seed + k`` whichever worker runs it. ``draw`` (the
    benchmark protocol) builds each episode's env instead of ``make_env``.
    """

    make_env: Callable[[], gym.Env]
    make_policy: Callable[[gym.Env], Policy]
    policy: str
    scenario: str
    episodes: int
    seed: int
    draw: Callable[[int], tuple[Any, gym.Env]] | None = None

    def __call__(self) -> Evaluation:
        return evaluate(
            self.make_env,
            self.make_policy,
            self.policy,
            self.scenario,
            episodes=self.episodes,
            seed=self.seed,
            draw=self.draw,
        )


def run_evaluations(
    cells: Sequence[tuple[str, Callable[[], Evaluation]]],
    executor: Executor,
    name: str,
    finished: dict[int, Evaluation] | None = None,
) -> tuple[list[Evaluation | None], list[CellFailure]]:
    """Run the labelled cells on ``executor`` with a progress bar on stderr; ``finished`` (cell
    index -> result) fills as cells end, so a caller interrupted mid-run still has them.

    Returns
    -------
    rows : list
        Each cell's :class:`Evaluation` in the order of ``cells``, None where the cell failed.
    failures : list of CellFailure
    """
    bar = ProgressBar(len(cells), name)

    def progress(outcome: CellOutcome) -> None:
        if finished is not None and outcome.failure is None:
            finished[outcome.index] = outcome.result
        bar.update(outcome)

    outcomes = run_cells(cells, executor, progress=progress)
    rows = [o.result if o.failure is None else None for o in outcomes]
    return rows, [o.failure for o in outcomes if o.failure is not None]


def report_failures(failures: Sequence[CellFailure], name: str) -> int:
    """Print each failed cell and its traceback on stderr; the exit code (0 when none failed)."""
    for failure in failures:
        print(f"[{name}] {failure}\n{failure.traceback}", file=sys.stderr)
    if failures:
        labels = ", ".join(f.label for f in failures)
        print(
            f"[{name}] {len(failures)} cell(s) failed: {labels}; the others' results are kept",
            file=sys.stderr,
        )
    return 1 if failures else 0
