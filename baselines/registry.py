"""Which baselines exist and which envs each one drives."""

from __future__ import annotations

import importlib
from typing import Any

import gymnasium as gym

from baselines.policy import BaselinePolicy
from stewart_gym.validation import ConfigurationError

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
        ("StewartPosture-v0", "StewartServo-v0"),
        "seed 000: feedback linearization + alpha-stabilized LQR, Jacobian-transpose forces",
    ),
    "computed_torque": (
        "baselines.computed_torque:ComputedTorque",
        ("Puma560Tracking-v0",),
        "seed 004: feedback linearization (computed torque) from the measured state",
    ),
    "computed_torque_kf": (
        "baselines.computed_torque:ComputedTorqueKF",
        ("Puma560Tracking-v0",),
        "seed 004: computed torque fed by a per-joint steady-state Kalman filter (dlqe)",
    ),
    "pd_gravity": (
        "baselines.pd_gravity:PDGravity",
        ("Puma560Tracking-v0",),
        "PD plus gravity compensation (classical reference)",
    ),
    "passive": (
        "baselines.force_feedback:PassiveIsolator",
        ("StewartVibration-v0",),
        "seed 003 §5.1: springs only",
    ),
    "iff": (
        "baselines.force_feedback:IntegralForceFeedback",
        ("StewartVibration-v0",),
        "seed 003 §5.3.1: decentralized integral force feedback, one gain, high-passed",
    ),
    "pid_force": (
        "baselines.force_feedback:PIDForceFeedback",
        ("StewartVibration-v0",),
        "seed 003 §5.3.3: decentralized PID force feedback, I=-200, D=-2 ms, P=-2.5",
    ),
    "servo_ik": (
        "baselines.servo_control:ServoInverseKinematics",
        ("StewartServo-v0",),
        "reference inverse kinematics sent as servo angle targets (servo's own position loop)",
    ),
}

#: (baseline, env name) -> "module:Class" where one method needs a different class on one env
_ENV_CLASSES: dict[tuple[str, str], str] = {
    ("fl_lqr", "StewartServo-v0"): "baselines.servo_control:ServoFeedbackLinearizationLQR",
}

#: (baseline, env name) -> env constructor keywords the baseline needs (e.g. an action mode)
_ENV_KWARGS: dict[tuple[str, str], dict[str, Any]] = {
    ("servo_ik", "StewartServo-v0"): {"action_mode": "angle"},
}


def _env_name(env_id: str) -> str:
    return env_id.split("/", 1)[-1]


def baselines_for(env_id: str) -> list[str]:
    """Names of the baselines that drive ``env_id`` (with or without the namespace)."""
    name = _env_name(env_id)
    return [b for b, (_, envs, _) in _BASELINES.items() if "*" in envs or name in envs]


def env_kwargs_for(name: str, env_id: str) -> dict[str, Any]:
    """Env constructor keywords baseline ``name`` needs on ``env_id`` (empty for most)."""
    return dict(_ENV_KWARGS.get((name, _env_name(env_id)), {}))


def describe(name: str) -> str:
    """One-line description of a baseline."""
    return _BASELINES[name][2]


def make(name: str, env: gym.Env, **kwargs: Any) -> BaselinePolicy:
    """Build baseline ``name`` for ``env``; ``ValueError`` if unknown or not meant for that env."""
    base = env.unwrapped
    env_id = base.spec.id if base.spec is not None else getattr(base, "env_name", type(base).__name__)
    if name not in _BASELINES:
        own = baselines_for(env_id) or list(_BASELINES)
        raise ConfigurationError(f"unknown policy {name!r} for {env_id}; baselines: {', '.join(own)}")
    path, envs, _ = _BASELINES[name]
    if "*" not in envs and _env_name(env_id) not in envs:
        raise ConfigurationError(f"policy {name!r} does not drive {env_id}; it drives {', '.join(envs)}")
    path = _ENV_CLASSES.get((name, _env_name(env_id)), path)
    module, cls = path.split(":")
    return getattr(importlib.import_module(module), cls)(env, **kwargs)
