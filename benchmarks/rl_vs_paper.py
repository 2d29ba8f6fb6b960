"""The RL-versus-paper table: every env's paper baselines and shipped agents, side by side.

    python -m benchmarks.rl_vs_paper [--protocol benchmark|paper] [--episodes 20] [--seed 0] \
        [--envs A,B] [--workers 2] [--out docs] [--readme README.md]

For each env and scenario it runs every baseline and every shipped agent (``agents/pretrained``)
of the env's default keywords, and for each table of :data:`MODE_TABLES` (an observation mode:
StewartPosture-v0 on its leg sensors only) the baselines and agents of that mode, through the same
harness as ``stewart-gym compare`` (same seeds, failure-aware metrics); a table of
:data:`COLUMN_TABLES` has other columns than the scenarios (the cueing env's maneuvers), then
writes ``<out>/rl_vs_paper.json`` (all metrics), ``<out>/rl_vs_paper.md`` (the main metric as
mean ± std over episodes, with the failure rate and each agent's training budget) and
``<out>/learning_curves.png`` (each agent's evaluation return against training steps), and
replaces the table between the ``rl-vs-paper`` markers of the README. With ``--envs`` (env ids or
table keys), only those tables are rerun; the others' rows come from the last ``rl_vs_paper.json``.

``--protocol benchmark`` (the default) draws every episode's task and scenario magnitudes from the
env's test distribution (:mod:`stewart_gym.protocols`), evaluates an agent's other training seeds
too (``agents/pretrained/<env>/<agent>/seeds/seed_<k>``: the shipped agent is the median seed),
writes ``rl_vs_paper_benchmark.json`` / ``.md`` and the README's ``rl-vs-paper-benchmark`` table;
its cells carry intervals (:mod:`benchmarks.rl_table`). ``--protocol paper`` is the papers' fixed
tasks, the tables above, and adds the per-maneuver cueing table.
"""

from __future__ import annotations

import argparse
import csv
import json
import re
import sys
import time
from pathlib import Path
from typing import Any

from agents import make_policy, make_policy_env
from agents.loading import METADATA_FILE, PRETRAINED_DIR, agent_summary, pretrained_agents
from agents.registry import evaluation_cell, policy_names
from benchmarks import rl_table
from stewart_gym.cells import report_failures, run_evaluations
from stewart_gym.envs import ENV_IDS
from stewart_gym.envs.card import env_card
from stewart_gym.evaluation import Evaluation, evaluate, format_value
from stewart_gym.parallel import Executor
from stewart_gym.scenarios import SCENARIOS
from stewart_gym.tasks.maneuvers import MANEUVERS

#: env -> (main metric, its label), from each env's card; lower is better for all of them
MAIN_METRIC: dict[str, tuple[str, str]] = {
    env_id: main for env_id in ENV_IDS if (main := env_card(env_id).main_metric) is not None
}
#: the paper protocol's tables keep the metric the seeds compare (seed 001: specific force)
PAPER_METRIC = {
    **MAIN_METRIC,
    "stewart_gym/StewartMotionCueing-v0": (
        "rms_specific_force_error_mps2",
        "RMS perceived specific-force error, m/s²",
    ),
}
MARKERS = ("<!-- rl-vs-paper:start -->", "<!-- rl-vs-paper:end -->")
BENCHMARK_MARKERS = ("<!-- rl-vs-paper-benchmark:start -->", "<!-- rl-vs-paper-benchmark:end -->")
#: the tables beside one per env: table key -> (env id, env keywords). A key names an env and the
#: keywords of an observation mode whose agents are compared on that mode only
MODE_TABLES: dict[str, tuple[str, dict[str, Any]]] = {
    "stewart_gym/StewartPosture-v0[observation=leg_lengths]": (
        "stewart_gym/StewartPosture-v0",
        {"observation": "leg_lengths"},
    ),
}


#: tables whose columns are env keywords in the nominal scenario, not the scenarios: table key ->
#: (env id, keyword, its values); the cueing env's per maneuver, as the field compares washouts
COLUMN_TABLES: dict[str, tuple[str, str, tuple[str, ...]]] = {
    "stewart_gym/StewartMotionCueing-v0[maneuver]": (
        "stewart_gym/StewartMotionCueing-v0",
        "maneuver",
        tuple(MANEUVERS),
    ),
}


def table_keys(protocol: str = "paper") -> list[str]:
    """Every table: one per env (its default keywords), the observation-mode tables, then (the
    paper protocol's) the tables of other columns."""
    return [*ENV_IDS, *MODE_TABLES, *(COLUMN_TABLES if protocol == "paper" else {})]


def agent_seeds(env_id: str, name: str) -> list[Path]:
    """The folders of shipped agent ``name``'s other training seeds (``seeds/seed_<k>``)."""
    folder = pretrained_agents(env_id).get(name)
    if folder is None or not (folder / "seeds").is_dir():
        return []
    return sorted(p for p in (folder / "seeds").iterdir() if (p / METADATA_FILE).is_file())


def benchmark_cells(
    key: str, episodes: int, seed: int, only: set[str] | None = None
) -> tuple[list[tuple[str, str]], list[tuple[str, Any]]]:
    """Table ``key``'s cells on the benchmark protocol: every baseline and fitting shipped agent
    (and its other seeds) in every scenario, ``episodes`` drawn test episodes a cell; ``only``:
    just those policies. Returns the (policy, name) pairs and the labelled cells, scenarios
    innermost."""
    env_id, kwargs = table_env(key)
    names = [(name, name) for name in policy_names(env_id, "all", kwargs) if only is None or name in only]
    for name in list(dict(names)):
        names += [(f"sb3:{folder}", name) for folder in agent_seeds(env_id, name)]
    cells = [
        (
            f"{key.split('/')[-1]} {name if policy == name else f'{name}@{Path(policy).name}'}/{scenario}",
            evaluation_cell(policy, env_id, kwargs, scenario, episodes, seed, "benchmark"),
        )
        for policy, name in names
        for scenario in SCENARIOS
    ]
    return names, cells


def benchmark_rows(names: list[tuple[str, str]], results: list[Evaluation | None]) -> list[dict[str, Any]]:
    """The JSON rows of a table's :func:`benchmark_cells` results (an agent's other seeds marked
    ``seed_of``)."""
    rows = []
    for (policy, name), chunk in zip(names, _chunks(results, len(SCENARIOS)), strict=True):
        for evaluation in chunk:
            assert evaluation is not None
            row = evaluation.row()
            rows.append(row if policy == name else {**row, "policy": portable(policy), "seed_of": name})
    return rows


def evaluate_benchmark(
    keys: list[str], episodes: int, seed: int, workers: int, only: set[str] | None = None
) -> dict[str, list[dict[str, Any]]]:
    """Tables ``keys`` on the benchmark protocol, key -> rows: all their cells on one pool of
    ``workers`` processes (a pool per table would idle a worker at each table's end)."""
    tables = {key: benchmark_cells(key, episodes, seed, only) for key in keys}
    cells = [cell for _, table_cells in tables.values() for cell in table_cells]
    results, failures = run_evaluations(cells, Executor(workers=workers), "rl-vs-paper")
    if report_failures(failures, "rl-vs-paper"):
        raise SystemExit(1)
    rows, start = {}, 0
    for key, (names, table_cells) in tables.items():
        rows[key] = benchmark_rows(names, results[start : start + len(table_cells)])
        start += len(table_cells)
    return rows


def portable(policy: str) -> str:
    """An ``sb3:`` policy with its folder relative to the repository (``sb3:agents/pretrained/...``),
    so that the JSON names the same row on every checkout."""
    folder = Path(policy.removeprefix("sb3:"))
    root = PRETRAINED_DIR.parent.parent
    return f"sb3:{folder.relative_to(root)}" if folder.is_relative_to(root) else policy


def merge_rows(key: str, old: list[dict[str, Any]], new: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Table ``key``'s rows: the ``new`` rows of the policies evaluated again, the ``old`` ones of
    the others that are still baselines or shipped agents, in the table's policy order."""
    env_id, kwargs = table_env(key)

    def owner(row: dict[str, Any]) -> str:
        return str(row.get("seed_of", row["policy"]))

    fresh = {owner(row) for row in new}
    rows = []
    for name in policy_names(env_id, "all", kwargs):
        rows += [row for row in (new if name in fresh else old) if owner(row) == name]
    return rows


def _chunks(items: list[Any], size: int) -> list[list[Any]]:
    return [items[k : k + size] for k in range(0, len(items), size)]


def table_env(key: str) -> tuple[str, dict[str, Any]]:
    """The env id and keywords of table ``key``."""
    if key in COLUMN_TABLES:
        return COLUMN_TABLES[key][0], {}
    return MODE_TABLES.get(key, (key, {}))


def table_columns(key: str) -> list[tuple[str, str, dict[str, Any]]]:
    """Table ``key``'s columns: (label, scenario, env keywords beside the table's)."""
    if key in COLUMN_TABLES:
        _, keyword, values = COLUMN_TABLES[key]
        return [(value, "nominal", {keyword: value}) for value in values]
    return [(scenario, scenario, {}) for scenario in SCENARIOS]


def _budget(env_id: str, name: str) -> str:
    folder = pretrained_agents(env_id).get(name)
    if folder is None:
        return "-"
    summary = agent_summary(folder)
    kind = summary.kind
    if summary.teacher is not None:  # the first evaluation is of the cloned network itself
        kind += ", then RL" if summary.improved_by_rl else " (RL kept none better)"
    return f"{summary.algorithm}, {kind}, {summary.steps // 1000}k steps, {summary.minutes:.0f} min"


def evaluate_env(key: str, episodes: int, seed: int, only: set[str] | None = None) -> list[dict[str, Any]]:
    """Every baseline and every fitting shipped agent of table ``key`` (``only``: just those) in
    every column: the JSON rows (``Evaluation.row()``, with the ``column`` label where it is no
    scenario)."""
    env_id, kwargs = table_env(key)
    policies = [p for p in policy_names(env_id, "all", kwargs) if only is None or p in only]
    columns = table_columns(key)
    rows = []
    start = time.perf_counter()
    for k, (policy, (label, scenario, extra)) in enumerate((p, c) for p in policies for c in columns):
        evaluation: Evaluation = evaluate(
            lambda policy=policy, scenario=scenario, extra=extra: make_policy_env(
                policy, env_id, {**kwargs, **extra}, scenario=scenario
            ),
            lambda env, policy=policy: make_policy(policy, env),
            policy,
            scenario,
            episodes=episodes,
            seed=seed,
        )
        rows.append(evaluation.row() if label == scenario else {"column": label, **evaluation.row()})
        print(
            f"[rl-vs-paper] {key} {k + 1}/{len(policies) * len(columns)} {policy}/{label} "
            f"{time.perf_counter() - start:.0f} s",
            file=sys.stderr,
            flush=True,
        )
    return rows


def benchmark_markdown(key: str, rows: list[dict[str, Any]], seed: int) -> str:
    """Table ``key``'s benchmark-protocol markdown (:func:`benchmarks.rl_table.markdown`)."""
    env_id, _ = table_env(key)
    metric, label = MAIN_METRIC[env_id]
    agents = set(pretrained_agents(env_id))

    def budget(name: str) -> str:
        seeds = 1 + len(agent_seeds(env_id, name))
        return _budget(env_id, name) + (f", {seeds} seeds (shipped: the median)" if seeds > 1 else "")

    where = f"{label} (failure-aware), benchmark protocol (test seeds from {seed}), "
    return rl_table.markdown(key.split("/")[-1], rows, metric, list(SCENARIOS), agents, budget, where)


def markdown(key: str, rows: list[dict[str, Any]]) -> str:
    """Table ``key``'s markdown from its JSON rows (``Evaluation.row()``)."""
    env_id, _ = table_env(key)
    metric, label = PAPER_METRIC[env_id]
    agents = set(pretrained_agents(env_id))
    cells: dict[tuple[str, str], tuple[float, str]] = {}
    for r in rows:
        mean, std, fail = r[metric]["mean"], r[metric]["std"], r["failure_rate"]["mean"]
        text = (
            f"{format_value(mean)} ± {format_value(std)}"
            if std > 1e-9 * max(abs(mean), 1e-12)
            else format_value(mean)
        )
        if fail > 0:
            text += f" (fails {fail:.0%})"
        cells[(r["policy"], r.get("column", r["scenario"]))] = (mean if fail == 0 else float("inf"), text)
    columns = [column for column, _, _ in table_columns(key)]
    best = {
        sc: min((v[0], p) for (p, s), v in cells.items() if s == sc and p not in agents and p != "zero")[1]
        for sc in columns
    }
    policies = list(dict.fromkeys(r["policy"] for r in rows))
    column_kind = COLUMN_TABLES[key][1] if key in COLUMN_TABLES else "scenario"
    where = f", nominal scenario, per {column_kind}" if key in COLUMN_TABLES else ""
    lines = [
        f"**{key.split('/')[-1]}**: {label} (failure-aware){where}, mean ± std over seeded episodes",
        "",
        "| policy | kind | " + " | ".join(columns) + " |",
        "|---|---|" + "---|" * len(columns),
    ]
    for p in policies:
        kind = _budget(env_id, p) if p in agents else "paper baseline" if p != "zero" else "floor"
        row = []
        for sc in columns:
            value, text = cells[(p, sc)]
            bound = cells[(best[sc], sc)][0]
            # better, and at the precision shown (a tie in every digit printed is not a win)
            if p in agents and value < bound and format_value(value) != format_value(bound):
                text = f"**{text}**"
            row.append(text)
        lines.append(f"| `{p}` | {kind} | " + " | ".join(row) + " |")
    lines.append("")
    lines.append(
        f"Bold: an agent better than the best paper baseline of that {column_kind}, at the precision shown."
    )
    return "\n".join(lines)


ATTEMPTS_DIR = Path("docs/attempts")


def _read_curve(path: Path) -> tuple[list[float], list[float]]:
    with open(path, encoding="utf-8") as f:
        data = list(csv.DictReader(f))
    return [float(d["timesteps"]) for d in data], [float(d["mean_return"]) for d in data]


def plot_learning_curves(path: Path) -> None:
    """Evaluation return against training steps: shipped agents solid, the recorded attempts
    that were not shipped (``docs/attempts/<env>/<agent>/evaluations.csv``) dashed."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = (len(ENV_IDS) + 1) // 2
    fig, axes = plt.subplots(rows, 2, figsize=(11, 3.5 * rows))
    for ax in axes.flat[len(ENV_IDS) :]:
        ax.set_visible(False)
    for ax, env_id in zip(axes.flat, ENV_IDS, strict=False):
        name = env_id.split("/")[-1]
        for agent, folder in pretrained_agents(env_id).items():
            if (folder / "evaluations.csv").is_file():
                ax.plot(*_read_curve(folder / "evaluations.csv"), marker="o", label=agent)
        for curve in sorted((ATTEMPTS_DIR / name).glob("*/evaluations.csv")):
            ax.plot(
                *_read_curve(curve), marker=".", linestyle="--", label=f"{curve.parent.name} (not shipped)"
            )
        ax.set_title(name)
        ax.set_xlabel("training steps")
        ax.set_ylabel("evaluation return (first point: the prior)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def update_readme(readme: Path, table: str, markers: tuple[str, str] = MARKERS) -> None:
    text = readme.read_text(encoding="utf-8")
    start, end = markers
    pattern = re.compile(re.escape(start) + ".*?" + re.escape(end), re.S)
    if not pattern.search(text):
        raise SystemExit(f"{readme} has no {start} ... {end} markers")
    readme.write_text(pattern.sub(lambda _: f"{start}\n{table}\n{end}", text), encoding="utf-8")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--protocol", choices=("benchmark", "paper"), default="benchmark")
    parser.add_argument("--episodes", type=int, help="per cell (default: 20 benchmark, 3 paper)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--envs", help="comma-separated env ids (default: all)")
    parser.add_argument(
        "--policies",
        help="evaluate only these (comma-separated) and keep the others' rows from the last run, leaving "
        "out those no longer shipped",
    )
    parser.add_argument(
        "--render-only",
        action="store_true",
        help="evaluate nothing: rewrite the tables and the README from the last run's JSON (the rows of "
        "agents no longer shipped left out)",
    )
    parser.add_argument("--workers", type=int, default=1, help="benchmark: cells on N processes")
    parser.add_argument("--out", default="docs")
    parser.add_argument("--readme", default="README.md", help="README to update ('' to skip)")
    args = parser.parse_args(argv)
    benchmark = args.protocol == "benchmark"
    episodes = args.episodes or (20 if benchmark else 3)
    keys = table_keys(args.protocol)
    env_ids = (
        [e if e.startswith("stewart_gym/") else f"stewart_gym/{e}" for e in args.envs.split(",")]
        if args.envs
        else keys
    )
    for key in env_ids:
        if key not in keys:
            raise SystemExit(f"unknown table {key!r}; known: {', '.join(keys)}")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    stem = "rl_vs_paper_benchmark" if benchmark else "rl_vs_paper"
    saved = out / f"{stem}.json"
    # an env subset replaces those envs' rows and keeps the others' from the last full run
    results: dict[str, Any] = json.loads(saved.read_text(encoding="utf-8")) if saved.is_file() else {}
    start = time.perf_counter()
    only = set(args.policies.split(",")) if args.policies else None
    if args.render_only:  # the rows kept, those of agents no longer shipped left out
        for env_id in env_ids:
            results[env_id] = merge_rows(env_id, results.get(env_id, []), [])
    elif benchmark:
        for env_id, new in evaluate_benchmark(env_ids, episodes, args.seed, args.workers, only).items():
            results[env_id] = new if only is None else merge_rows(env_id, results.get(env_id, []), new)
    else:
        for env_id in env_ids:
            new = evaluate_env(env_id, episodes, args.seed, only)
            results[env_id] = new if only is None else merge_rows(env_id, results.get(env_id, []), new)
    elapsed = time.perf_counter() - start
    if benchmark:
        tables = [benchmark_markdown(key, results[key], args.seed) for key in keys if key in results]
    else:
        tables = [markdown(key, results[key]) for key in keys if key in results]
    command = f"python -m benchmarks.rl_vs_paper --protocol {args.protocol} --episodes {episodes}"
    command += f" --seed {args.seed}"
    table = f"Regenerate: `{command}`\n\n" + "\n\n".join(tables)
    saved.write_text(json.dumps(results, indent=2) + "\n", encoding="utf-8")
    (out / f"{stem}.md").write_text(table + "\n", encoding="utf-8")
    if not benchmark:
        plot_learning_curves(out / "learning_curves.png")
    print(f"[rl-vs-paper] wrote {saved}, {out / (stem + '.md')} in {elapsed:.0f} s", file=sys.stderr)
    if args.readme:
        update_readme(Path(args.readme), table, BENCHMARK_MARKERS if benchmark else MARKERS)
    print(table)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
