"""Ship the median of several training seeds: ``python -m agents.seed_selection RUN ENV AGENT``.

``RUN`` is the folder ``stewart-gym train ... --seeds 0,1,2,3,4 --out RUN`` wrote (``RUN/seed_<k>``).
Each seed's agent is evaluated on the benchmark protocol (:mod:`stewart_gym.protocols`) in every
scenario, on the *training* split's draws (the test split is the tables'), by the env's main
metric (failure-aware, the ``main_metric`` of its card) averaged over scenarios; the median seed
becomes ``agents/pretrained/<ENV>/<AGENT>`` and the others ``.../seeds/seed_<k>`` (which
``benchmarks.rl_vs_paper`` evaluates beside it). The scores are written to ``selection.json``.
"""

from __future__ import annotations

import json
import shutil
import sys
from pathlib import Path

import numpy as np

from agents.loading import METADATA_FILE, PRETRAINED_DIR
from stewart_gym.envs import canonical_env_id
from stewart_gym.envs.card import env_card
from stewart_gym.scenarios import SCENARIOS
from stewart_gym.validation import ConfigurationError

#: agent files copied (the checkpoint and final folders stay in the run)
FILES = (METADATA_FILE, "model.zip", "vecnormalize.pkl", "evaluations.csv")
#: selection episodes per scenario, seeded apart from the tables' test episodes
EPISODES = 4
SELECTION_SEED = 500_000


def seed_scores(run: Path, env_id: str) -> dict[str, float]:
    """Each seed folder's main metric, mean over scenarios and episodes of the training split."""
    from agents.registry import make_policy_quietly
    from stewart_gym.evaluation import run_episode
    from stewart_gym.protocols import draw_episode

    main_metric = env_card(env_id).main_metric
    if main_metric is None:
        raise ConfigurationError(f"{env_id} declares no main_metric to select seeds on")
    metric = main_metric[0]
    scores = {}
    for folder in sorted(p for p in run.iterdir() if (p / METADATA_FILE).is_file()):
        values = []
        kwargs = json.loads((folder / METADATA_FILE).read_text())["eval_env_kwargs"]
        for scenario in SCENARIOS:
            for k in range(EPISODES):
                episode, env = draw_episode(env_id, kwargs, scenario, SELECTION_SEED + k, split="training")
                try:
                    policy = make_policy_quietly(f"sb3:{folder}", env)
                    result = run_episode(env, policy, seed=episode.seed, options=episode.options)
                finally:
                    env.close()
                values.append(result.metrics[metric])
        scores[folder.name] = float(np.mean(values))
        print(f"[select] {folder.name}: {metric} {scores[folder.name]:.4g}", file=sys.stderr, flush=True)
    return scores


def install(run: Path, env_id: str, agent: str, scores: dict[str, float]) -> Path:
    """Copy the median seed to the agent's folder and the others to its ``seeds/``."""
    ranked = sorted(scores, key=scores.__getitem__)
    median = ranked[(len(ranked) - 1) // 2]
    target = PRETRAINED_DIR / env_id.split("/")[-1] / agent
    if target.exists():
        shutil.rmtree(target)
    for name in ranked:
        destination = target if name == median else target / "seeds" / name
        destination.mkdir(parents=True, exist_ok=True)
        for file in FILES:
            if (run / name / file).is_file():
                shutil.copy2(run / name / file, destination / file)
    (target / "selection.json").write_text(
        json.dumps({"median": median, "scores": scores, "episodes_per_scenario": EPISODES}, indent=2) + "\n",
        encoding="utf-8",
    )
    return target


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    if len(args) != 3:
        print(__doc__.splitlines()[0], file=sys.stderr)
        return 2
    run, env_id, agent = Path(args[0]), canonical_env_id(args[1]), args[2]
    target = install(run, env_id, agent, seed_scores(run, env_id))
    print(f"[select] shipped {target}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
