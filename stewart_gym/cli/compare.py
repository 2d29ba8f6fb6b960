"""``stewart-gym compare``: a table of policies x scenarios, optionally as JSON and CSV."""

from __future__ import annotations

import argparse
import inspect
import json
from collections.abc import Sequence

from agents.registry import check_policies, evaluation_cell, policy_names
from stewart_gym.cells import CellFailure, report_failures, run_evaluations
from stewart_gym.cli.options import UsageError, add_cell_arguments, cell_env, executor, progress
from stewart_gym.comparison import comparison_table, write_csv
from stewart_gym.envs import env_class
from stewart_gym.evaluation import Evaluation
from stewart_gym.outputs import check_output, check_outputs, write_outputs
from stewart_gym.protocols import PROTOCOLS, TASK_KEYWORDS, check_protocol
from stewart_gym.scenarios import SCENARIOS, check_scenario
from stewart_gym.validation import ConfigurationError

HELP = "table of policies x scenarios"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The env, the policies, the scenarios, episodes, seed, files and where the cells run."""
    add_cell_arguments(parser, "the baselines and, with the rl extra, the shipped agents")
    parser.add_argument("--scenarios", help=f"comma-separated (default: {','.join(SCENARIOS)})")
    parser.add_argument(
        "--protocol",
        help="benchmark (the default): each episode's task and scenario magnitudes drawn from the "
        "env's test distribution; paper (the default where --maneuver or a task keyword such as "
        "reference names the task): the papers' fixed tasks, the seed varying the sensor noise only",
    )
    parser.add_argument(
        "--maneuver",
        help="envs with maneuvers (motion cueing): comma-separated names or 'all', one table each "
        "(default: the env's own)",
    )


def _print_table(
    env_id: str, args: argparse.Namespace, rows: Sequence[Evaluation], maneuver: str | None = None
) -> None:
    where = "" if maneuver is None else f", maneuver {maneuver}"
    print(f"{env_id}: {args.protocol} protocol, {args.episodes} episode(s) per cell, seed {args.seed}{where}")
    print(comparison_table(env_id, rows), flush=True)


def _maneuvers(env_id: str, choice: str | None, kwargs: dict[str, object]) -> list[str | None]:
    """The maneuvers ``--maneuver`` names (``[None]``: the env's own); ``UsageError`` where the
    env has none or a name is unknown."""
    if choice is None:
        return [None]
    if "maneuver" in kwargs:
        raise UsageError("choose the maneuver with --maneuver, not --env-kwarg maneuver=...")
    if "maneuver" not in inspect.signature(env_class(env_id)).parameters:
        raise UsageError(f"--maneuver: {env_id} has no maneuvers")
    from stewart_gym.tasks.maneuvers import MANEUVERS

    names = list(MANEUVERS) if choice == "all" else choice.split(",")
    unknown = [name for name in names if name not in MANEUVERS]
    if unknown:
        raise UsageError(f"--maneuver: unknown {', '.join(unknown)}; known: {', '.join(MANEUVERS)}")
    return list(names)


def _protocol(choice: str | None, kwargs: dict[str, object], maneuver: str | None) -> str:
    """``--protocol``, checked; by default ``benchmark``, or ``paper`` where the task is named
    (``--maneuver``, or a task keyword such as ``reference``), which the benchmark would draw."""
    named = [key for key in TASK_KEYWORDS if key in kwargs] + (["--maneuver"] if maneuver else [])
    if choice is None:
        return "paper" if named else PROTOCOLS[0]
    try:
        check_protocol(choice)
    except ConfigurationError as error:
        raise UsageError(f"--{error}") from None
    if choice == "benchmark" and named:
        raise UsageError(
            f"--protocol benchmark draws each episode's task: it takes no {', '.join(named)} "
            "(those name the paper protocol's task)"
        )
    return choice


def cmd_compare(args: argparse.Namespace) -> int:
    """Check everything, run the cells, print the table (also the finished part of an
    interrupted run), then write the files; exit 1 when a cell failed, the others kept. With
    ``--maneuver``, one table per maneuver (its rows carry the maneuver's name in the files)."""
    env_id, kwargs = cell_env(args, "--scenarios")
    scenarios = args.scenarios.split(",") if args.scenarios else list(SCENARIOS)
    for scenario in scenarios:
        check_scenario(scenario)
    maneuvers = _maneuvers(env_id, args.maneuver, kwargs)
    policies = policy_names(env_id, args.policies, kwargs, agents_by_default=True)
    args.protocol = _protocol(args.protocol, kwargs, args.maneuver)
    check_outputs([("--json", args.json, check_output), ("--csv", args.csv, check_output)])
    check_policies(env_id, policies, kwargs)
    json_rows: list[dict[str, object]] = []
    failed = 0
    for maneuver in maneuvers:
        cell_kwargs = kwargs if maneuver is None else {**kwargs, "maneuver": maneuver}
        rows, failures = _compare_cells(env_id, args, policies, scenarios, cell_kwargs, maneuver)
        _print_table(env_id, args, rows, maneuver)
        for row in rows:
            json_rows.append(row.row() if maneuver is None else {"maneuver": maneuver, **row.row()})
        failed = max(failed, report_failures(failures, "compare"))

    def write_json(path: str) -> None:
        with open(path, "w", encoding="utf-8") as f:
            json.dump(json_rows, f, indent=2)

    write_outputs(
        [("--json", args.json, write_json), ("--csv", args.csv, lambda path: write_csv(json_rows, path))],
        lambda line: progress(f"[compare] {line}"),
    )
    return failed


def _compare_cells(
    env_id: str,
    args: argparse.Namespace,
    policies: Sequence[str],
    scenarios: Sequence[str],
    kwargs: dict[str, object],
    maneuver: str | None,
) -> tuple[list[Evaluation], list[CellFailure]]:
    """Run one table's cells; on Ctrl-C or bad input mid-run, print the finished ones first."""
    cells = [
        (
            f"{policy}/{scenario}" if maneuver is None else f"{maneuver}/{policy}/{scenario}",
            evaluation_cell(policy, env_id, kwargs, scenario, args.episodes, args.seed, args.protocol),
        )
        for policy in policies
        for scenario in scenarios
    ]
    finished: dict[int, Evaluation] = {}
    try:
        results, failures = run_evaluations(cells, executor(args), "compare", finished)
    except BaseException:  # Ctrl-C or bad input mid-run: the finished cells are not lost
        if finished:
            _print_table(env_id, args, [finished[k] for k in sorted(finished)], maneuver)
            progress(
                f"[compare] stopped after {len(finished)} of {len(cells)} cells; the finished ones are above"
            )
        raise
    return [r for r in results if r is not None], list(failures)
