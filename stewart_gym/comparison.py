"""A comparison of policies x scenarios as a paper would quote it: the table, its CSV and the
``reduction_vs_<reference>_db`` metric of envs that name a reference policy.

:func:`comparison_table` is what ``stewart-gym compare`` prints; it reads from the env class
which columns the table shows (the env card's ``table_metrics``) and which policy the others are
measured against (its ``reference_policy``, e.g. ``("passive", "rms_payload_acceleration_mps2")``).
"""

from __future__ import annotations

import csv
from collections.abc import Sequence
from typing import Any

import numpy as np

from stewart_gym.envs.card import DEFAULT_TABLE_METRICS, env_card
from stewart_gym.evaluation import Evaluation, format_value
from stewart_gym.statistics import Interval

__all__ = [
    "TABLE_METRICS",
    "add_reduction_vs_reference",
    "comparison_table",
    "format_interval",
    "format_table",
    "write_csv",
]

#: the columns of a comparison table unless the env's card names its own
TABLE_METRICS = DEFAULT_TABLE_METRICS
#: the statistics of a metric a CSV row carries (the JSON row has its per-episode values too)
CSV_STATS = ("mean", "std", "worst", "ci95_low", "ci95_high")


def format_table(rows: Sequence[Evaluation], columns: Sequence[str] = TABLE_METRICS) -> str:
    """One line per evaluation: policy, scenario and each of ``columns`` that some row has, as
    ``mean [low, high]`` over episodes, the 95 % bootstrap interval of the mean (the mean alone
    where the episodes agree), ``-`` where missing."""
    present = [m for m in columns if any(m in r.summary() for r in rows)]
    header = ["policy", "scenario", *present]
    lines = [header]
    for r in rows:
        intervals = r.intervals()
        cells = [r.policy, r.scenario]
        for m in present:
            if m not in intervals:
                cells.append("-")
            else:
                cells.append(format_interval(intervals[m]))
        lines.append(cells)
    widths = [max(len(str(line[k])) for line in lines) for k in range(len(header))]
    return "\n".join("  ".join(str(c).rjust(w) for c, w in zip(line, widths, strict=True)) for line in lines)


def format_interval(interval: Interval) -> str:
    """``mean [low, high]``, or the mean alone for a point interval (episodes that agree)."""
    mean = format_value(interval.estimate)
    if not interval.high - interval.low > 1e-9 * max(abs(interval.estimate), 1e-12):  # NaN too
        return mean
    return f"{mean} [{format_value(interval.low)}, {format_value(interval.high)}]"


def add_reduction_vs_reference(rows: Sequence[Evaluation], reference: str, metric: str) -> None:
    """Add ``reduction_vs_<reference>_db`` = 20 log10(reference / policy) of ``metric`` to each
    episode of every row whose scenario has a ``reference`` row (same seeds, so episodes pair up)."""
    name = f"reduction_vs_{reference}_db"
    baseline = {r.scenario: r.episodes for r in rows if r.policy == reference}
    for r in rows:
        for k, episode in enumerate(r.episodes):
            ref = baseline.get(r.scenario)
            if ref is None or k >= len(ref) or metric not in episode or metric not in ref[k]:
                continue
            value, ref_value = episode[metric], ref[k][metric]
            if value > 0.0 and ref_value > 0.0:
                episode[name] = 20.0 * float(np.log10(ref_value / value))


def comparison_table(env_id: str, rows: Sequence[Evaluation]) -> str:
    """The table of ``rows`` (evaluations on ``env_id``) in the env's columns. Where the env
    names a ``reference_policy``, its reduction metric is first added to the rows' episodes, so
    that the JSON rows written afterwards carry it too."""
    card = env_card(env_id)
    if card.reference_policy is not None:
        add_reduction_vs_reference(rows, *card.reference_policy)
    return format_table(rows, card.table_metrics)


def write_csv(rows: Sequence[dict[str, Any]], path: str) -> None:
    """The JSON rows of a comparison (:meth:`Evaluation.row`) as CSV: policy, scenario, episodes,
    then ``<metric>.mean/std/worst/ci95_low/ci95_high`` for every metric of any row (empty where
    a row lacks it)."""
    metrics = sorted({k for r in rows for k, v in r.items() if isinstance(v, dict)})
    fields = ["policy", "scenario", "episodes"]
    fields += [f"{m}.{stat}" for m in metrics for stat in CSV_STATS]
    with open(path, "w", newline="", encoding="utf-8") as f:
        writer = csv.DictWriter(f, fieldnames=fields)
        writer.writeheader()
        for r in rows:
            flat = {k: r[k] for k in ("policy", "scenario", "episodes")}
            for m in metrics:
                for stat in CSV_STATS:
                    flat[f"{m}.{stat}"] = r[m][stat] if m in r else ""
            writer.writerow(flat)
