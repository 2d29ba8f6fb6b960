"""``stewart-gym robustness``: sweep one physical parameter and report, per policy, the failure
rate and the env's main tracking metric (failure-aware) against it.

The parameters are the robustness keywords every env takes
(:mod:`stewart_gym.envs.perturbations`: ``mass_scale``, ``noise_scale``, ``disturbance_scale``,
``actuator_lag``, ``control_delay``); the metric is the env class's ``main_metric``. Every
(policy, value) pair is one evaluation cell of ``episodes`` episodes seeded ``seed, seed + 1, ...``
(the same seeds at every value, so the values differ only by the parameter), and the cells fan out
over ``--workers`` / ``--ray`` like ``compare``'s.
"""

from __future__ import annotations

import argparse
import csv
import importlib
import json
import math
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from functools import partial
from typing import Any

import gymnasium as gym

from stewart_gym.cells import EvaluationCell, report_failures, run_evaluations
from stewart_gym.envs import canonical_env_id
from stewart_gym.envs.action_channel import check_control_delay
from stewart_gym.envs.perturbations import ROBUSTNESS_PARAMETERS, robustness_keyword
from stewart_gym.envs.scenarios import check_scenario
from stewart_gym.evaluation import Evaluation, format_value
from stewart_gym.outputs import check_output, check_outputs, check_plot, write_outputs
from stewart_gym.parallel import Executor
from stewart_gym.validation import ConfigurationError, finite

__all__ = ["SweepSpec", "cmd_robustness", "env_class", "first_failures", "parse_values", "sweep_rows"]


def env_class(env_id: str) -> type:
    """The class registered as ``env_id``."""
    entry_point = gym.spec(env_id).entry_point
    if not isinstance(entry_point, str):
        return type(gym.make(env_id).unwrapped)
    module, name = entry_point.split(":")
    return getattr(importlib.import_module(module), name)


def parse_values(text: str, parameter: str) -> list[float]:
    """The comma-separated values of ``--values`` (integers for ``control_delay``), checked."""
    items = [item.strip() for item in text.split(",") if item.strip()]
    if not items:
        raise ConfigurationError(f"--values must list at least one value, got {text!r}")
    values: list[Any] = []
    for item in items:
        if parameter == "control_delay":
            try:
                values.append(check_control_delay(int(item)))
            except ValueError:
                raise ConfigurationError(
                    f"--values: control_delay takes whole control steps, got {item!r}"
                ) from None
        else:
            values.append(finite(f"--values item {item!r}", _number(item)))
    if len(set(values)) != len(values):
        raise ConfigurationError(f"--values repeats a value: {text!r}")
    return values


def _number(item: str) -> Any:
    try:
        return float(item)
    except ValueError:
        return item


@dataclass(frozen=True)
class SweepSpec:
    """What one sweep varies and reports."""

    env_id: str
    parameter: str
    keyword: str
    values: tuple[float, ...]
    scenario: str
    metric: str
    metric_label: str

    @property
    def unit(self) -> str:
        return ROBUSTNESS_PARAMETERS[self.parameter][0]


def sweep_rows(
    spec: SweepSpec, cells: Sequence[tuple[str, float]], results: Sequence[Evaluation | None]
) -> list[dict]:
    """One JSON row per (policy, value) cell that ran: the failure rate and the main metric as
    ``{mean, std, worst}`` over episodes, and each episode's termination."""
    rows = []
    for (policy, value), evaluation in zip(cells, results, strict=True):
        if evaluation is None:
            continue
        summary = evaluation.summary()
        rows.append(
            {
                "policy": policy,
                spec.parameter: value,
                "episodes": len(evaluation.episodes),
                "failure_rate": summary["failure_rate"],
                spec.metric: summary.get(spec.metric, {"mean": math.nan, "std": math.nan, "worst": math.nan}),
                "terminations": evaluation.terminations,
            }
        )
    return rows


def first_failures(spec: SweepSpec, rows: Sequence[dict]) -> dict[str, float | None]:
    """Per policy, the first swept value (in the order given) at which an episode failed."""
    found: dict[str, float | None] = {}
    for row in rows:
        policy = row["policy"]
        found.setdefault(policy, None)
        if found[policy] is None and row["failure_rate"]["mean"] > 0.0:
            found[policy] = row[spec.parameter]
    return found


def format_table(spec: SweepSpec, rows: Sequence[dict]) -> str:
    """Policies down, values across: the metric's mean ± std, and the failure rate where > 0."""
    policies = list(dict.fromkeys(r["policy"] for r in rows))
    cells = {(r["policy"], r[spec.parameter]): r for r in rows}
    header = ["policy", *(f"{spec.parameter}={format_value(v)}" for v in spec.values)]
    lines = [header]
    for policy in policies:
        line = [policy]
        for value in spec.values:
            row = cells.get((policy, value))
            if row is None:
                line.append("failed to run")
                continue
            stats, fail = row[spec.metric], row["failure_rate"]["mean"]
            text = format_value(stats["mean"])
            if row["episodes"] > 1 and stats["std"] > 1e-9 * max(abs(stats["mean"]), 1e-12):
                text += f"±{format_value(stats['std'])}"
            if fail > 0.0:
                text += f" (fails {fail:.0%})"
            line.append(text)
        lines.append(line)
    widths = [max(len(line[k]) for line in lines) for k in range(len(header))]
    return "\n".join("  ".join(c.rjust(w) for c, w in zip(line, widths, strict=True)) for line in lines)


def write_csv(spec: SweepSpec, rows: Sequence[dict], path: str) -> None:
    fields = ["policy", spec.parameter, "episodes"]
    fields += [f"{m}.{s}" for m in ("failure_rate", spec.metric) for s in ("mean", "std", "worst")]
    with open(path, "w", newline="", encoding="utf-8") as f:
        writer = csv.DictWriter(f, fieldnames=fields)
        writer.writeheader()
        for row in rows:
            flat = {k: row[k] for k in ("policy", spec.parameter, "episodes")}
            for m in ("failure_rate", spec.metric):
                for s in ("mean", "std", "worst"):
                    flat[f"{m}.{s}"] = row[m][s]
            writer.writerow(flat)


def _progress(message: str) -> None:
    print(message, file=sys.stderr, flush=True)


def cmd_robustness(args: argparse.Namespace) -> int:
    """The ``robustness`` subcommand (see the module docstring)."""
    from stewart_gym import cli

    env_id = canonical_env_id(args.env)
    kwargs = cli._env_kwargs(env_id, args.env_kwarg)
    check_scenario(args.scenario)
    cls = env_class(env_id)
    keyword = robustness_keyword(cls, args.param)
    if keyword in kwargs:
        raise ConfigurationError(f"--param {args.param} sets {keyword}; drop --env-kwarg {keyword}=...")
    cli._no_scenario_keyword(kwargs, "--scenario")
    values = parse_values(args.values, args.param)
    policies = _policies(cli, env_id, args.policies)
    cli._at_least("--episodes", args.episodes, 1)
    cli._at_least("--seed", args.seed, 0)
    check_outputs(
        [
            ("--json", args.json, check_output),
            ("--csv", args.csv, check_output),
            ("--plot", args.plot, check_plot),
        ]
    )
    cli._check_policies(env_id, policies, kwargs)
    main_metric: tuple[str, str] | None = getattr(cls, "main_metric", None)
    if main_metric is None:
        raise ConfigurationError(f"{env_id} publishes no main_metric to sweep")
    metric, label = main_metric
    spec = SweepSpec(env_id, args.param, keyword, tuple(values), args.scenario, metric, label)
    keys = [(policy, value) for policy in policies for value in values]
    cells = [
        (
            f"{policy}@{args.param}={value}",
            EvaluationCell(
                partial(
                    cli._make_env,
                    env_id,
                    {**cli._policy_env_kwargs(policy, env_id, kwargs), keyword: value},
                    scenario=args.scenario,
                ),
                partial(cli._make_policy, policy),
                policy,
                args.scenario,
                args.episodes,
                args.seed,
            ),
        )
        for policy, value in keys
    ]
    results, failures = run_evaluations(cells, Executor(args.workers, args.ray), "robustness")
    rows = sweep_rows(spec, keys, results)
    unit = spec.unit
    print(
        f"{env_id}: {label} (failure-aware) against {args.param} ({keyword}, {unit}), scenario "
        f"{args.scenario}, {args.episodes} episode(s) per cell, seed {args.seed}"
    )
    print(format_table(spec, rows))
    firsts = first_failures(spec, rows)
    for policy, value in firsts.items():
        where = (
            "no failure in the sweep" if value is None else f"first fails at {args.param} = {value} {unit}"
        )
        print(f"  {policy}: {where}")
    document = {
        "env_id": env_id,
        "parameter": args.param,
        "keyword": keyword,
        "unit": unit,
        "values": values,
        "scenario": args.scenario,
        "metric": metric,
        "metric_label": label,
        "episodes": args.episodes,
        "seed": args.seed,
        "first_failure": firsts,
        "rows": rows,
    }

    def write_json(path: str) -> None:
        with open(path, "w", encoding="utf-8") as f:
            json.dump(document, f, indent=2)

    def plot(path: str) -> None:
        from stewart_gym.plotting import plot_sweep

        plot_sweep(rows, args.param, f"{args.param} ({unit})", metric, label, path, title=env_id)

    write_outputs(
        [
            ("--json", args.json, write_json),
            ("--csv", args.csv, lambda path: write_csv(spec, rows, path)),
            ("--plot", args.plot, plot),
        ],
        lambda line: _progress(f"[robustness] {line}"),
    )
    return report_failures(failures, "robustness")


def _policies(cli: Any, env_id: str, text: str | None) -> list[str]:
    """``--policies``: names checked against the env's baselines and shipped agents."""
    import baselines

    available = baselines.baselines_for(env_id)
    agents = cli._shipped_agents(env_id)
    if text == "all":
        return [*available, *agents]
    policies = text.split(",") if text else available
    for name in policies:
        if not name.startswith("sb3:") and name not in available and name not in agents:
            raise ConfigurationError(
                f"unknown policy {name!r} for {env_id}; baselines: {', '.join(available)}; "
                f"agents: {', '.join(agents) or 'none'}"
            )
    return policies
