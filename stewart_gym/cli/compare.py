"""``stewart-gym compare``: a table of policies x scenarios, optionally as JSON and CSV."""

from __future__ import annotations

import argparse
import json
from collections.abc import Sequence

from agents.registry import check_policies, evaluation_cell, policy_names
from stewart_gym.cells import report_failures, run_evaluations
from stewart_gym.cli.options import (
    add_env_arguments,
    add_scale_arguments,
    env_kwargs,
    executor,
    no_scenario_keyword,
    progress,
)
from stewart_gym.comparison import comparison_table, write_csv
from stewart_gym.envs import canonical_env_id
from stewart_gym.evaluation import Evaluation
from stewart_gym.outputs import check_output, check_outputs, write_outputs
from stewart_gym.scenarios import SCENARIOS, check_scenario
from stewart_gym.validation import at_least

HELP = "table of policies x scenarios"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The env, the policies, the scenarios, episodes, seed, files and where the cells run."""
    add_env_arguments(parser)
    parser.add_argument(
        "--policies",
        help="comma-separated baselines, agents, sb3:PATH, or 'all' (default: the baselines and, with the "
        "rl extra, the shipped agents)",
    )
    parser.add_argument("--scenarios", help=f"comma-separated (default: {','.join(SCENARIOS)})")
    parser.add_argument("--episodes", type=int, default=3)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--json", metavar="FILE")
    parser.add_argument("--csv", metavar="FILE")
    add_scale_arguments(parser)


def _print_table(env_id: str, args: argparse.Namespace, rows: Sequence[Evaluation]) -> None:
    print(f"{env_id}: {args.episodes} episode(s) per cell, seed {args.seed}")
    print(comparison_table(env_id, rows), flush=True)


def cmd_compare(args: argparse.Namespace) -> int:
    """Check everything, run the cells, print the table (also the finished part of an
    interrupted run), then write the files; exit 1 when a cell failed, the others kept."""
    env_id = canonical_env_id(args.env)
    kwargs = env_kwargs(env_id, args.env_kwarg)
    no_scenario_keyword(kwargs, "--scenarios")
    scenarios = args.scenarios.split(",") if args.scenarios else list(SCENARIOS)
    for scenario in scenarios:
        check_scenario(scenario)
    policies = policy_names(env_id, args.policies, kwargs, agents_by_default=True)
    at_least("--episodes", args.episodes, 1)
    at_least("--seed", args.seed, 0)
    check_outputs([("--json", args.json, check_output), ("--csv", args.csv, check_output)])
    check_policies(env_id, policies, kwargs)
    cells = [
        (
            f"{policy}/{scenario}",
            evaluation_cell(policy, env_id, kwargs, scenario, args.episodes, args.seed),
        )
        for policy in policies
        for scenario in scenarios
    ]
    finished: dict[int, Evaluation] = {}
    try:
        results, failures = run_evaluations(cells, executor(args), "compare", finished)
    except BaseException:  # Ctrl-C or bad input mid-run: the finished cells are not lost
        if finished:
            _print_table(env_id, args, [finished[k] for k in sorted(finished)])
            progress(
                f"[compare] stopped after {len(finished)} of {len(cells)} cells; the finished ones are above"
            )
        raise
    rows = [r for r in results if r is not None]
    _print_table(env_id, args, rows)
    json_rows = [r.row() for r in rows]

    def write_json(path: str) -> None:
        with open(path, "w", encoding="utf-8") as f:
            json.dump(json_rows, f, indent=2)

    write_outputs(
        [("--json", args.json, write_json), ("--csv", args.csv, lambda path: write_csv(json_rows, path))],
        lambda line: progress(f"[compare] {line}"),
    )
    return report_failures(failures, "compare")
