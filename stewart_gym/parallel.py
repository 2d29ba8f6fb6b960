"""Run independent cells (an evaluation of one policy in one scenario, a training run of one seed)
in this process, on a pool of local processes, or as Ray tasks on a Ray cluster.

A cell is a picklable callable without arguments (a module-level function wrapped in
``functools.partial``, or a dataclass with ``__call__``). Each cell seeds everything it draws from
its own arguments, never from the worker that runs it, so the results of ``workers=1``,
``workers=N`` and Ray are the same, in the order of the cells.

A cell that raises does not stop the others: its :class:`CellFailure` names the cell and carries
the traceback, and the results of the other cells are kept. A
:class:`~stewart_gym.validation.ConfigurationError` (bad input, the same in every cell) is the
exception: it stops the run and is raised as such.
"""

from __future__ import annotations

import concurrent.futures
import multiprocessing
import sys
import time
import traceback
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

from stewart_gym.validation import ConfigurationError

__all__ = ["CellFailure", "CellOutcome", "Executor", "ProgressBar", "run_cells"]


@dataclass(frozen=True)
class CellFailure:
    """What a cell raised: the exception's type and message and the worker's traceback text."""

    label: str
    error_type: str
    message: str
    traceback: str
    configuration: bool = False

    def __str__(self) -> str:
        return f"cell {self.label} failed: {self.error_type}: {self.message}"


@dataclass(frozen=True)
class CellOutcome:
    """A cell's result, or its failure; ``index`` is the cell's place in the run."""

    index: int
    label: str
    result: Any = None
    failure: CellFailure | None = None


def _run_one(index: int, label: str, cell: Callable[[], Any]) -> CellOutcome:
    """Run one cell, catching what it raises (the outcome pickles even when the exception would not)."""
    try:
        return CellOutcome(index, label, cell())
    except Exception as error:  # noqa: BLE001 - reported with its traceback, the other cells go on
        failure = CellFailure(
            label,
            type(error).__name__,
            str(error),
            traceback.format_exc(),
            configuration=isinstance(error, ConfigurationError),
        )
        return CellOutcome(index, label, failure=failure)


class ProgressBar:
    """One stderr line per finished cell: ``[name done/total] ####---- cell status, elapsed``."""

    def __init__(self, total: int, name: str, width: int = 20) -> None:
        self.total, self.name, self.width = total, name, width
        self.done = 0
        self.start = time.perf_counter()

    def update(self, outcome: CellOutcome) -> None:
        self.done += 1
        filled = round(self.width * self.done / max(self.total, 1))
        bar = "#" * filled + "-" * (self.width - filled)
        status = "done" if outcome.failure is None else f"FAILED ({outcome.failure.error_type})"
        print(
            f"[{self.name} {self.done}/{self.total}] {bar} {outcome.label} {status}, "
            f"{time.perf_counter() - self.start:.0f} s",
            file=sys.stderr,
            flush=True,
        )


@dataclass(frozen=True)
class Executor:
    """Where cells run: ``workers`` local processes (1: this process), or Ray when ``ray`` is not
    None (``""``: a local Ray instance started by ``ray.init()``; else the address of a running
    cluster, e.g. ``"auto"`` or ``"ray://head:10001"``)."""

    workers: int = 1
    ray: str | None = None

    def __post_init__(self) -> None:
        if isinstance(self.workers, bool) or not isinstance(self.workers, int) or self.workers < 1:
            raise ConfigurationError(f"--workers must be an integer >= 1, got {self.workers!r}")

    def describe(self) -> str:
        if self.ray is not None:
            return f"Ray ({self.ray or 'local'})"
        return "1 process" if self.workers == 1 else f"{self.workers} processes"


def run_cells(
    cells: Sequence[tuple[str, Callable[[], Any]]],
    executor: Executor = Executor(),
    progress: Callable[[CellOutcome], None] | None = None,
) -> list[CellOutcome]:
    """Run the labelled ``cells`` on ``executor``; outcomes in the order of ``cells``.

    Raises
    ------
    ConfigurationError
        When a cell raised one (bad input); the cells not yet started are cancelled.
    """
    if executor.ray is not None:
        outcomes = _run_ray(cells, executor, progress)
    elif executor.workers == 1 or len(cells) <= 1:
        outcomes = []
        for k, (label, cell) in enumerate(cells):
            outcomes.append(_accept(_run_one(k, label, cell), progress))
    else:
        outcomes = _run_pool(cells, executor.workers, progress)
    return outcomes


def _accept(outcome: CellOutcome, progress: Callable[[CellOutcome], None] | None) -> CellOutcome:
    """``outcome`` once reported to ``progress``; a bad-input failure raises instead."""
    if outcome.failure is not None and outcome.failure.configuration:
        raise ConfigurationError(outcome.failure.message)
    if progress is not None:
        progress(outcome)
    return outcome


def _run_pool(
    cells: Sequence[tuple[str, Callable[[], Any]]],
    workers: int,
    progress: Callable[[CellOutcome], None] | None,
) -> list[CellOutcome]:
    # spawn, not fork: a forked PyBullet client or torch thread pool is not safe in the child
    context = multiprocessing.get_context("spawn")
    outcomes: dict[int, CellOutcome] = {}
    with concurrent.futures.ProcessPoolExecutor(min(workers, len(cells)), mp_context=context) as pool:
        futures = {pool.submit(_run_one, k, label, cell): k for k, (label, cell) in enumerate(cells)}
        try:
            for future in concurrent.futures.as_completed(futures):
                k = futures[future]
                try:
                    outcome = future.result()
                except Exception as error:  # noqa: BLE001 - a worker died (BrokenProcessPool)
                    outcome = _crashed(k, cells[k][0], error)
                outcomes[k] = _accept(outcome, progress)
        except BaseException:
            pool.shutdown(wait=True, cancel_futures=True)
            raise
    return [outcomes[k] for k in range(len(cells))]


def _crashed(index: int, label: str, error: BaseException) -> CellOutcome:
    """The outcome of a cell whose worker died before it could report (call inside ``except``)."""
    failure = CellFailure(label, type(error).__name__, str(error), traceback.format_exc())
    return CellOutcome(index, label, failure=failure)


def _ray() -> Any:
    try:
        import ray
    except ImportError as error:
        raise ConfigurationError("--ray needs Ray: pip install 'stewart-gym[ray]'") from error
    return ray


def _run_ray(
    cells: Sequence[tuple[str, Callable[[], Any]]],
    executor: Executor,
    progress: Callable[[CellOutcome], None] | None,
) -> list[CellOutcome]:
    ray = _ray()
    if not ray.is_initialized():
        if executor.ray:
            ray.init(address=executor.ray, log_to_driver=False)
        else:
            cpus = executor.workers if executor.workers > 1 else None
            ray.init(num_cpus=cpus, include_dashboard=False, log_to_driver=False)
    task = ray.remote(num_cpus=1, max_retries=0)(_run_one)
    refs = {task.remote(k, label, cell): k for k, (label, cell) in enumerate(cells)}
    outcomes: dict[int, CellOutcome] = {}
    pending = list(refs)
    try:
        while pending:
            ready, pending = ray.wait(pending, num_returns=1)
            k = refs[ready[0]]
            try:
                outcome = ray.get(ready[0])
            except Exception as error:  # noqa: BLE001 - the task's worker died
                outcome = _crashed(k, cells[k][0], error)
            outcomes[k] = _accept(outcome, progress)
    except BaseException:
        for ref in pending:
            ray.cancel(ref)
        raise
    return [outcomes[k] for k in range(len(cells))]
