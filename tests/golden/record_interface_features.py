"""Record what each shipped agent's learning interface computes, as the golden file of
``tests/test_learning_declarations.py``.

For every agent under ``agents/pretrained/``, one episode of its env (scenario ``noise``, so that
every sensor block moves) is driven by the agent itself for ``STEPS`` steps; the raw observations,
the network's corrections, the interface's features and the env actions are stored. The test
replays the observations and corrections through today's interface and asserts the features and
actions equal, bit for bit. Run it from the repository root
(``python tests/golden/record_interface_features.py``) only when an interface is meant to
change, and say so in the commit.
"""

from __future__ import annotations

from pathlib import Path

import gymnasium as gym
import numpy as np

import stewart_gym  # noqa: F401 - registers the envs
from agents.loading import agent_env_kwargs, load_agent, pretrained_agents

STEPS = 120
GOLDEN = Path(__file__).resolve().parent / "interface_features.npz"
ENVS = (
    "StewartPosture-v0",
    "StewartServo-v0",
    "Puma560Tracking-v0",
    "StewartVibration-v0",
    "StewartPneumatic-v0",
)


def record() -> dict[str, np.ndarray]:
    arrays: dict[str, np.ndarray] = {}
    for env_name in ENVS:
        env_id = f"stewart_gym/{env_name}"
        for agent, folder in pretrained_agents(env_id).items():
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
    np.savez_compressed(GOLDEN, **record())
    print(f"wrote {GOLDEN}")
