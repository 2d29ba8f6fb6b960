"""The markdown of one RL-versus-paper table from its JSON rows (``Evaluation.row()``, with
``column`` where the columns are no scenarios and ``seed_of`` on the rows of an agent's other
training seeds).

A cell is the mean of the main metric over the test episodes with its 95 % bootstrap interval;
for an agent trained on several seeds, the interquartile mean over seeds x episodes with its
stratified bootstrap interval and the probability that it does better than the best paper
baseline on an episode (:mod:`stewart_gym.statistics`). Bold: the agent's interval lies wholly
below the best paper baseline's, nothing less.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from stewart_gym.comparison import format_interval
from stewart_gym.statistics import Interval, iqm_interval, probability_of_improvement


def _column(row: dict[str, Any]) -> str:
    return str(row.get("column", row["scenario"]))


def _cell_statistics(
    rows: Sequence[dict[str, Any]], metric: str
) -> dict[tuple[str, str], tuple[Interval, np.ndarray, float]]:
    """(policy, column) -> (interval, runs x episodes values, failure rate); an agent's rows of
    other seeds (``seed_of``) join its own as more runs."""
    runs: dict[tuple[str, str], list[dict[str, Any]]] = {}
    for row in rows:
        runs.setdefault((row.get("seed_of", row["policy"]), _column(row)), []).append(row)
    cells = {}
    for key, group in runs.items():
        values = np.array([r[metric]["values"] for r in group], dtype=float)
        failures = float(np.mean([r["failure_rate"]["mean"] for r in group]))
        interval = iqm_interval(values)  # baselines too: every cell the same statistic
        cells[key] = (interval, values, failures)
    return cells


def markdown(
    title: str,
    rows: Sequence[dict[str, Any]],
    metric: str,
    columns: Sequence[str],
    agents: set[str],
    budget: Callable[[str], str],
    where: str = "",
) -> str:
    """The table: one line per policy (baselines, the floor ``zero``, agents), one column per
    ``columns``; ``budget(agent)`` describes an agent's training."""
    cells = _cell_statistics(rows, metric)
    policies = list(dict.fromkeys(r.get("seed_of", r["policy"]) for r in rows))
    baselines = [p for p in policies if p not in agents and p != "zero"]
    best = {
        column: min(baselines, key=lambda p, column=column: cells[(p, column)][0].estimate)
        for column in columns
        if baselines
    }
    episodes = max(cells[key][1].shape[1] for key in cells)
    lines = [
        f"**{title}**: {where}{episodes} test episodes per cell; every cell the interquartile mean "
        "over its episodes (an agent trained on several seeds: over seeds x episodes) [95 % "
        "bootstrap interval, the episodes resampled and the seeds within them]; P, the probability "
        "that an agent does better than the best paper baseline on an episode",
        "",
        "| policy | kind | " + " | ".join(columns) + " |",
        "|---|---|" + "---|" * len(columns),
    ]
    for policy in policies:
        kind = budget(policy) if policy in agents else "floor" if policy == "zero" else "paper baseline"
        texts = []
        for column in columns:
            interval, values, failures = cells[(policy, column)]
            text = format_interval(interval)
            if failures > 0:
                text += f" (fails {failures:.0%})"
            if policy in agents and column in best:
                reference_interval, reference_values, _ = cells[(best[column], column)]
                text += f", P {probability_of_improvement(values, reference_values):.2f}"
                if interval.separates_below(reference_interval):
                    text = f"**{text}**"
            texts.append(text)
        lines.append(f"| `{policy}` | {kind} | " + " | ".join(texts) + " |")
    lines.append("")
    lines.append(
        "Bold: an agent whose interval lies wholly below the best paper baseline's (lower is better)."
    )
    return "\n".join(lines)
