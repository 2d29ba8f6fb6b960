"""``stewart-gym list``: every env, the policies it offers (baselines, shipped agents), the scenarios."""

from __future__ import annotations

import argparse

import gymnasium as gym

from agents.registry import list_policies
from stewart_gym.envs import ENV_IDS
from stewart_gym.scenarios import SCENARIOS

HELP = "envs and their baselines"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """``list`` takes no arguments."""


def cmd_list(args: argparse.Namespace) -> int:
    """Print each env with its episode length and its policies, then the scenario names."""
    for env_id in ENV_IDS:
        spec = gym.spec(env_id)
        print(f"{env_id}  (max {spec.max_episode_steps} steps)")
        policies = list_policies(env_id)
        width = max(map(len, policies), default=0)
        for name, description in policies.items():
            print(f"    {name:{width}s}  {description}")
    print(f"scenarios: {', '.join(SCENARIOS)}")
    return 0
