"""Record what each shipped agent's learning interface computes, as the golden file of
``tests/test_learning_declarations.py``.

For every agent under ``agents/pretrained/``, one episode of its env (scenario ``noise``, so that
every sensor block moves) is driven by the agent itself for ``STEPS`` steps; the raw observations,
the network's corrections, the interface's features and the env actions are stored. The test
replays the observations and corrections through today's interface and asserts the features and
actions equal, bit for bit. Run it from the repository root:
``python tests/golden/record_interface_features.py --missing`` adds the shipped agents the file
lacks and keeps every recorded entry (a new agent); without ``--missing`` it records every agent
anew, only when an interface is meant to change, and say so in the commit. The first eleven
entries were recorded by the per-env interface classes that today's one interface replaced.
"""

from __future__ import annotations

import sys
from pathlib import Path

import gymnasium as gym
import numpy as np

import stewart_gym
from agents.loading import agent_env_kwargs, load_agent, pretrained_agents

STEPS = 120
GOLDEN = Path(__file__).resolve().parent / "interface_features.npz"


def record(keep: dict[str, np.ndarray] | None = None) -> dict[str, np.ndarray]:
    """Every shipped agent's rows; those of ``keep`` (recorded before) are kept as they are."""
    arrays: dict[str, np.ndarray] = dict(keep or {})
    for env_id in stewart_gym.ENV_IDS:
        env_name = env_id.split("/")[-1]
        for agent, folder in pretrained_agents(env_id).items():
            if f"{env_name}/{agent}/obs" in arrays:
                continue
            env = gym.make(env_id, scenario="noise", **agent_env_kwargs(folder))
            policy = load_agent(folder, env)
            obs, _ = env.reset(seed=3)
            policy.reset()
            rows: dict[str, list[np.ndarray]] = {"obs": [], "correction": [], "features": [], "action": []}
            for _ in range(STEPS):
                features = policy.interface.observe(obs)
                normalised = (
                    features
                    if policy.normalizer is None
                    else policy.normalizer.normalize_obs(features[None, :])[0].astype(np.float32)
                )
                correction, _ = policy.model.predict(normalised, deterministic=True)
                action = policy.interface.action(obs, correction)
                for key, value in zip(rows, (obs, correction, features, action), strict=True):
                    rows[key].append(np.asarray(value))
                obs, _, terminated, truncated, _ = env.step(action)
                if terminated or truncated:
                    break
            for key, values in rows.items():
                arrays[f"{env_name}/{agent}/{key}"] = np.stack(values)
            env.close()
            print(f"{env_name}/{agent}: {len(rows['obs'])} steps", flush=True)
    return arrays


if __name__ == "__main__":
    kept: dict[str, np.ndarray] = {}
    if "--missing" in sys.argv[1:]:
        with np.load(GOLDEN) as data:
            kept = {key: data[key] for key in data.files}
    np.savez_compressed(GOLDEN, **record(kept))
    print(f"wrote {GOLDEN}")
