"""Which baselines exist and which envs each one drives."""

from __future__ import annotations

import functools
import importlib
from collections.abc import Sequence
from importlib import metadata
from typing import Any

import gymnasium as gym

from baselines.policy import BaselinePolicy
from stewart_gym.envs import canonical_env_id
from stewart_gym.validation import ConfigurationError

#: baseline name -> (classes "module:Class" that implement it, tried in order; one-line description).
#: Which envs a baseline drives is not listed: each class's ``supports(env)`` decides.
_BASELINES: dict[str, tuple[tuple[str, ...], str]] = {
    "zero": (("baselines.policy:ZeroPolicy",), "no action: the floor to clear"),
    "joint_pid": (
        (
            "baselines.joint_pid:JointPID",
            "baselines.pneumatic_control:ValveJointPID",
            "baselines.hydraulic_control:HydraulicJointPID",
            "baselines.electric_control:ElectricJointPID",
        ),
        "seed 001 §2.3: inverse kinematics + one PID per leg (gravity feed-forward on force legs)",
    ),
    "fl_lqr": (
        (
            "baselines.fl_lqr:FeedbackLinearizationLQR",
            "baselines.servo_control:ServoFeedbackLinearizationLQR",
            "baselines.electric_control:ElectricFeedbackLinearizationLQR",
        ),
        "seed 000: feedback linearization + alpha-stabilized LQR, Jacobian-transpose forces",
    ),
    "smc_observer": (
        ("baselines.smc_observer:ObserverSlidingMode",),
        "seed 001 §3: task-space sliding mode on the §3.1 observer's pose from leg lengths alone",
    ),
    "computed_torque": (
        ("baselines.computed_torque:ComputedTorque",),
        "seed 004: feedback linearization (computed torque) from the measured state",
    ),
    "computed_torque_kf": (
        ("baselines.computed_torque:ComputedTorqueKF",),
        "seed 004: computed torque fed by a per-joint steady-state Kalman filter (dlqe)",
    ),
    "pd_gravity": (("baselines.pd_gravity:PDGravity",), "PD plus gravity compensation (classical reference)"),
    "passive": (("baselines.force_feedback:PassiveIsolator",), "seed 003 §5.1: springs only"),
    "iff": (
        ("baselines.force_feedback:IntegralForceFeedback",),
        "seed 003 §5.3.1: decentralized integral force feedback, one gain, high-passed",
    ),
    "pid_force": (
        ("baselines.force_feedback:PIDForceFeedback",),
        "seed 003 §5.3.3: decentralized PID force feedback, I=-200, D=-2 ms, P=-2.5",
    ),
    "fl": (
        ("baselines.pneumatic_control:PneumaticFeedbackLinearization",),
        "seed 002 §5.1: feedback linearization of the pneumatic legs, third-order error dynamics",
    ),
    "smc": (
        ("baselines.pneumatic_control:PneumaticSlidingMode",),
        "seed 002 §4.2: sliding mode on s = (d/dt + λ)² e with a boundary layer",
    ),
    "backstepping": (
        ("baselines.backstepping:HydraulicBackstepping",),
        "seed 001 ch. 4: backstepping through the hydraulic force dynamics (Sirouspour & Salcudean 2001)",
    ),
    "backstepping_observer": (
        ("baselines.backstepping:ObserverBackstepping",),
        "seed 001 ch. 4: backstepping on the §3.1 observer's states, from leg lengths and pressures only",
    ),
    "classical_washout": (
        ("baselines.washout_policies:ClassicalWashoutPolicy",),
        "Reid & Nahon: high-passed translation, rate-limited tilt coordination, high-passed rotation",
    ),
    "classical_washout_tuned": (
        ("baselines.washout_policies:TunedClassicalWashoutPolicy",),
        "the classical washout tuned for this workspace (a grid search per axis on the maneuvers)",
    ),
    "optimal_washout": (
        ("baselines.washout_policies:OptimalWashoutPolicy",),
        "Sivan et al. 1982: optimal washout, vestibular sensation error against motion by a Riccati design",
    ),
    "fuzzy_washout": (
        ("baselines.washout_policies:FuzzyWashoutPolicy",),
        "seed 001 §5.3: the optimal washout with a fuzzy compensator on sensation error and input rate",
    ),
    "mpc_washout": (
        ("baselines.washout_policies:MPCWashoutPolicy",),
        "model-predictive cueing: vestibular and platform models, workspace constraints, OSQP each step",
    ),
    "mpc_washout_tuned": (
        ("baselines.washout_policies:TunedMPCWashoutPolicy",),
        "the MPC washout tuned like classical_washout_tuned, on the combined perceived-motion error",
    ),
    "servo_ik": (
        ("baselines.servo_control:ServoInverseKinematics",),
        "reference inverse kinematics sent as servo angle targets (servo's own position loop)",
    ),
}


#: the entry-point group an outside package names its baselines in: each entry point loads a
#: function that calls :func:`register` (or a module that does so when imported)
ENTRY_POINT_GROUP = "stewart_gym.baselines"
_entry_points_read = False


def register(
    name: str,
    classes: str | type[BaselinePolicy] | Sequence[str | type[BaselinePolicy]],
    description: str,
) -> None:
    """Add a baseline to the registry, so that ``compare``, ``--residual`` and the rest find it.

    Parameters
    ----------
    name
        The policy name (what ``--policies`` takes).
    classes
        The :class:`~baselines.policy.BaselinePolicy` subclass(es) that implement it, classes or
        ``"module:Class"`` strings, tried in order on an env (each one's ``supports`` decides).
    description
        One line, shown by ``stewart-gym list``.

    Raises
    ------
    ConfigurationError
        If ``name`` is taken by another baseline, or a class is not a ``BaselinePolicy``.
    """
    entries = [classes] if isinstance(classes, str | type) else list(classes)
    paths = []
    for entry in entries:
        path = entry if isinstance(entry, str) else f"{entry.__module__}:{entry.__qualname__}"
        if ":" not in path:
            raise ConfigurationError(f"classes: {path!r} is not 'module:Class'")
        if not isinstance(entry, str) and not issubclass(entry, BaselinePolicy):
            raise ConfigurationError(f"classes: {path} is not a BaselinePolicy")
        paths.append(path)
    if not paths:
        raise ConfigurationError(f"classes: baseline {name!r} needs at least one class")
    if name in _BASELINES and _BASELINES[name][0] != tuple(paths):
        raise ConfigurationError(f"name: baseline {name!r} is already registered ({_BASELINES[name][0][0]})")
    _BASELINES[name] = (tuple(paths), description)
    _drivers.cache_clear()


def _read_entry_points() -> None:
    """Register the baselines that installed packages declare (once)."""
    global _entry_points_read
    if _entry_points_read:
        return
    _entry_points_read = True
    for entry_point in metadata.entry_points(group=ENTRY_POINT_GROUP):
        loaded = entry_point.load()
        if callable(loaded):
            loaded()


def _class(path: str) -> type[BaselinePolicy]:
    module, name = path.split(":")
    return getattr(importlib.import_module(module), name)


@functools.cache
def _drivers(env_id: str) -> dict[str, tuple[str, tuple[tuple[str, Any], ...]]]:
    """Baseline name -> (the class that drives ``env_id``, the env keywords it needs), for every
    baseline one of whose classes supports the env built with that class's ``env_kwargs``."""
    _read_entry_points()
    envs: dict[tuple[tuple[str, Any], ...], gym.Env | None] = {}
    found: dict[str, tuple[str, tuple[tuple[str, Any], ...]]] = {}
    try:
        for name, (paths, _) in _BASELINES.items():
            for path in paths:
                cls = _class(path)
                kwargs = tuple(sorted(cls.env_kwargs.items()))
                if kwargs not in envs:
                    try:
                        envs[kwargs] = gym.make(env_id, **dict(kwargs))
                    except (TypeError, ConfigurationError):  # no such keyword, or not that value
                        envs[kwargs] = None
                env = envs[kwargs]
                if env is not None and cls.supports(env) is None:
                    found[name] = (path, kwargs)
                    break
    finally:
        for env in envs.values():
            if env is not None:
                env.close()
    return found


def _env_name(env_id: str) -> str:
    return env_id.split("/", 1)[-1]


def baselines_for(env_id: str) -> list[str]:
    """Names of the baselines that drive ``env_id`` (with or without the namespace), in registry
    order, as their classes' ``supports`` decide."""
    return list(_drivers(canonical_env_id(env_id)))


def env_kwargs_for(name: str, env_id: str) -> dict[str, Any]:
    """Env constructor keywords baseline ``name`` needs on ``env_id`` (empty for most)."""
    driver = _drivers(canonical_env_id(env_id)).get(name)
    return {} if driver is None else dict(driver[1])


def all_baselines() -> tuple[str, ...]:
    """Every baseline's name, in registry order, whichever envs it drives."""
    _read_entry_points()
    return tuple(_BASELINES)


def describe(name: str) -> str:
    """One-line description of a baseline."""
    _read_entry_points()
    return _BASELINES[name][1]


def make(name: str, env: gym.Env, **kwargs: Any) -> BaselinePolicy:
    """Build baseline ``name`` for ``env``; ``ConfigurationError`` if unknown or unable to drive it."""
    base = env.unwrapped
    env_id = base.spec.id if base.spec is not None else getattr(base, "env_name", type(base).__name__)
    _read_entry_points()
    if name not in _BASELINES:
        own = baselines_for(env_id) if base.spec is not None else list(_BASELINES)
        raise ConfigurationError(
            f"unknown policy {name!r} for {env_id}; baselines: {', '.join(own or _BASELINES)}"
        )
    reasons = []
    for path in _BASELINES[name][0]:
        cls = _class(path)
        reason = cls.supports(env)
        if reason is None:
            return cls(env, **kwargs)
        reasons.append(reason)
    raise ConfigurationError(f"policy {name!r} does not drive {env_id}: {'; '.join(reasons)}")
