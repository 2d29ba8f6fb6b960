"""``stewart-gym robustness``: the failure rate and the env's main metric of each policy against
one physical parameter (:mod:`stewart_gym.sweep`)."""

from __future__ import annotations

import argparse
import json

from agents.registry import check_policies, evaluation_cell, policy_names
from stewart_gym.cells import report_failures, run_evaluations
from stewart_gym.cli.options import add_cell_arguments, cell_env, executor, progress
from stewart_gym.outputs import check_output, check_outputs, check_plot, write_outputs
from stewart_gym.scenarios import SCENARIOS
from stewart_gym.sweep import first_failures, format_table, sweep_document, sweep_rows, sweep_spec, write_csv

HELP = "failure rate and main metric against one parameter"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The env, the policies, the parameter and its values, the scenario, episodes, seed, files."""
    add_cell_arguments(parser, "the baselines")
    parser.add_argument("--param", required=True, help="mass_scale, noise_scale, disturbance_scale, ...")
    parser.add_argument("--values", required=True, metavar="V1,V2,...", help="the parameter's values")
    parser.add_argument("--scenario", default="nominal", help=f"one of {', '.join(SCENARIOS)}")
    parser.add_argument("--plot", metavar="FILE", help="metric and failure rate against the parameter")


def cmd_robustness(args: argparse.Namespace) -> int:
    """Check everything, run one cell per (policy, value), print the table and each policy's
    first failing value, then write the files."""
    env_id, kwargs = cell_env(args, "--scenario")
    spec = sweep_spec(env_id, args.param, args.values, args.scenario, kwargs)
    policies = policy_names(env_id, args.policies, kwargs)
    check_outputs(
        [
            ("--json", args.json, check_output),
            ("--csv", args.csv, check_output),
            ("--plot", args.plot, check_plot),
        ]
    )
    check_policies(env_id, policies, kwargs, [{spec.keyword: value} for value in spec.values])
    keys = [(policy, value) for policy in policies for value in spec.values]
    cells = [
        (
            f"{policy}@{args.param}={value}",
            evaluation_cell(
                policy, env_id, {**kwargs, spec.keyword: value}, args.scenario, args.episodes, args.seed
            ),
        )
        for policy, value in keys
    ]
    results, failures = run_evaluations(cells, executor(args), "robustness")
    rows = sweep_rows(spec, keys, results)
    unit = spec.unit
    print(
        f"{env_id}: {spec.metric_label} (failure-aware) against {args.param} ({spec.keyword}, {unit}), "
        f"scenario {args.scenario}, {args.episodes} episode(s) per cell, seed {args.seed}"
    )
    print(format_table(spec, rows))
    firsts = first_failures(spec, rows)
    for policy, value in firsts.items():
        where = (
            "no failure in the sweep" if value is None else f"first fails at {args.param} = {value} {unit}"
        )
        print(f"  {policy}: {where}")
    document = sweep_document(spec, rows, args.episodes, args.seed, firsts)

    def write_json(path: str) -> None:
        with open(path, "w", encoding="utf-8") as f:
            json.dump(document, f, indent=2)

    def plot(path: str) -> None:
        from stewart_gym.plotting import plot_sweep

        plot_sweep(
            rows, args.param, f"{args.param} ({unit})", spec.metric, spec.metric_label, path, title=env_id
        )

    write_outputs(
        [
            ("--json", args.json, write_json),
            ("--csv", args.csv, lambda path: write_csv(spec, rows, path)),
            ("--plot", args.plot, plot),
        ],
        lambda line: progress(f"[robustness] {line}"),
    )
    return report_failures(failures, "robustness")
