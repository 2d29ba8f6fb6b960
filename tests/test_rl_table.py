"""The benchmark-protocol RL table (benchmarks/rl_table.py) on made-up rows: every cell is the
same statistic (an IQM with its bootstrap interval), bold only where the intervals separate,
and P per agent cell."""

from __future__ import annotations

import numpy as np

from benchmarks.rl_table import markdown
from stewart_gym.statistics import iqm_interval


def _row(policy: str, values: list[float], seed_of: str | None = None) -> dict:
    row = {
        "policy": policy,
        "scenario": "nominal",
        "episodes": len(values),
        "metric": {"values": values, "mean": float(np.mean(values))},
        "failure_rate": {"mean": 0.0},
    }
    return row if seed_of is None else {**row, "seed_of": seed_of}


def _cells(text: str) -> dict[str, str]:
    return {
        line.split("|")[1].strip(" `"): line.split("|")[3].strip()
        for line in text.splitlines()
        if line.startswith("| `")
    }


def test_cells_are_iqms_bold_only_where_the_intervals_separate_and_agents_carry_p() -> None:
    rng = np.random.default_rng(0)
    baseline = list(rng.lognormal(0.0, 0.3, 20))
    heavy_tail = [v * (1.0 if k % 4 else 3.0) for k, v in enumerate(baseline)]  # a mean above its IQM
    better = [0.5 * v for v in baseline]
    rows = [
        _row("zero", [10.0] * 20),
        _row("paper", baseline),
        _row("tail", heavy_tail),
        _row("agent", better),
        *(_row(f"sb3:agent/seed_{k}", [v * (1 + 0.01 * k) for v in better], "agent") for k in range(1, 3)),
        _row("tie", [v * 1.01 for v in baseline]),
    ]
    text = markdown("T", rows, "metric", ["nominal"], {"agent", "tie"}, lambda name: "an agent")
    cells = _cells(text)
    paper = iqm_interval(np.array([baseline]))
    assert cells["paper"].startswith(f"{paper.estimate:.3g}")  # an IQM, not the mean
    assert cells["agent"].startswith("**") and ", P 1.00" in cells["agent"]
    assert not cells["tie"].startswith("**") and ", P 0.00" in cells["tie"]
    assert "P" not in cells["paper"] and "P" not in cells["tail"]
