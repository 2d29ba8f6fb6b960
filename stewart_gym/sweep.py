"""Robustness sweeps: one physical parameter varied, and per policy the failure rate and the
env's main tracking metric (failure-aware) against it (``stewart-gym robustness``).

The parameters are the robustness keywords every env takes
(:mod:`stewart_gym.envs.perturbations`: ``mass_scale``, ``noise_scale``, ``disturbance_scale``,
``actuator_lag``, ``control_delay``); the metric is the env card's ``main_metric``. Every
(policy, value) pair is one evaluation cell of ``episodes`` episodes seeded ``seed, seed + 1, ...``
(the same seeds at every value, so the values differ only by the parameter).
"""

from __future__ import annotations

import csv
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from stewart_gym.envs import env_class
from stewart_gym.envs.action_channel import check_control_delay
from stewart_gym.envs.card import env_card
from stewart_gym.envs.perturbations import ROBUSTNESS_PARAMETERS
from stewart_gym.evaluation import Evaluation, format_value
from stewart_gym.scenarios import check_scenario
from stewart_gym.validation import ConfigurationError, finite

__all__ = [
    "SweepSpec",
    "env_class",
    "first_failures",
    "format_table",
    "parse_values",
    "robustness_keyword",
    "sweep_document",
    "sweep_rows",
    "sweep_spec",
    "write_csv",
]


def robustness_keyword(env_class: type, parameter: str) -> str:
    """The keyword of ``env_class`` that sets robustness ``parameter`` (its card's
    ``robustness_keywords``); ``ConfigurationError`` if ``parameter`` is not one of
    :data:`~stewart_gym.envs.perturbations.ROBUSTNESS_PARAMETERS`."""
    if parameter not in ROBUSTNESS_PARAMETERS:
        raise ConfigurationError(
            f"--param must be one of {', '.join(ROBUSTNESS_PARAMETERS)}; got {parameter!r}"
        )
    return env_card(env_class).robustness_keywords[parameter]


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


def sweep_spec(
    env_id: str, parameter: str, values: str, scenario: str, env_kwargs: dict[str, Any]
) -> SweepSpec:
    """The sweep of ``parameter`` over the comma-separated ``values`` on ``env_id`` in
    ``scenario``, checked: a scenario name, a robustness parameter of the env that ``env_kwargs``
    does not set already, valid values, and an env that publishes a ``main_metric``."""
    check_scenario(scenario)
    cls = env_class(env_id)
    keyword = robustness_keyword(cls, parameter)
    if keyword in env_kwargs:
        raise ConfigurationError(f"--param {parameter} sets {keyword}; drop --env-kwarg {keyword}=...")
    parsed = parse_values(values, parameter)
    main_metric = env_card(cls).main_metric
    if main_metric is None:
        raise ConfigurationError(f"{env_id} publishes no main_metric to sweep")
    metric, label = main_metric
    return SweepSpec(env_id, parameter, keyword, tuple(parsed), scenario, metric, label)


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


def sweep_document(
    spec: SweepSpec, rows: Sequence[dict], episodes: int, seed: int, firsts: dict[str, float | None]
) -> dict[str, Any]:
    """The JSON document of a sweep: what was varied and measured, and its rows."""
    return {
        "env_id": spec.env_id,
        "parameter": spec.parameter,
        "keyword": spec.keyword,
        "unit": spec.unit,
        "values": list(spec.values),
        "scenario": spec.scenario,
        "metric": spec.metric,
        "metric_label": spec.metric_label,
        "episodes": episodes,
        "seed": seed,
        "first_failure": firsts,
        "rows": rows,
    }
