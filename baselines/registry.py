"""Which baselines exist and which envs each one drives."""

from __future__ import annotations

import importlib
from typing import Any

import gymnasium as gym

from baselines.policy import BaselinePolicy

#: baseline name -> (import path "module:Class", env names it drives, one-line description)
_BASELINES: dict[str, tuple[str, tuple[str, ...], str]] = {
    "zero": ("baselines.policy:ZeroPolicy", ("*",), "no action: the floor to clear"),
    "joint_pid": (
        "baselines.joint_pid:JointPID",
        ("StewartPosture-v0",),
        "seed 001 §2.3: inverse kinematics + one PID per leg (gravity feed-forward)",
    ),
    "fl_lqr": (
        "baselines.fl_lqr:FeedbackLinearizationLQR",
        ("StewartPosture-v0",),
        "seed 000: feedback linearization + alpha-stabilized LQR, Jacobian-transpose forces",
    ),
}


def _env_name(env_id: str) -> str:
    return env_id.split("/", 1)[-1]


def baselines_for(env_id: str) -> list[str]:
    """Names of the baselines that drive ``env_id`` (with or without the namespace)."""
    name = _env_name(env_id)
    return [b for b, (_, envs, _) in _BASELINES.items() if "*" in envs or name in envs]


def describe(name: str) -> str:
    """One-line description of a baseline."""
    return _BASELINES[name][2]


def make(name: str, env: gym.Env, **kwargs: Any) -> BaselinePolicy:
    """Build baseline ``name`` for ``env``; ``ValueError`` if unknown or not meant for that env."""
    if name not in _BASELINES:
        raise ValueError(f"unknown policy {name!r}; baselines: {', '.join(_BASELINES)}")
    base = env.unwrapped
    env_id = base.spec.id if base.spec is not None else getattr(base, "env_name", type(base).__name__)
    path, envs, _ = _BASELINES[name]
    if "*" not in envs and _env_name(env_id) not in envs:
        raise ValueError(f"policy {name!r} does not drive {env_id}; it drives {', '.join(envs)}")
    module, cls = path.split(":")
    return getattr(importlib.import_module(module), cls)(env, **kwargs)
