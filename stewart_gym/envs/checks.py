"""Input checks every env shares, so that bad input gets the same clear error everywhere.

Bad keywords and reset options raise :class:`~stewart_gym.validation.ConfigurationError`. A bad
action is a plain ``ValueError``: it comes from a running policy, not from the configuration.
Use after ``close()`` is a ``RuntimeError`` (:func:`check_open`).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from typing import Any, overload

import numpy as np

from stewart_gym.validation import ConfigurationError, all_finite, non_negative, one_of, positive

__all__ = [
    "check_mass_error",
    "check_open",
    "check_solver_iterations",
    "non_negative",
    "normalized_action",
    "one_of",
    "positive",
    "reset_options",
    "vector_option",
]


def normalized_action(action: Any, size: int) -> np.ndarray:
    """The action as float64 clipped to [-1, 1]; ``ValueError`` on a wrong shape, NaN/inf, or
    values that are not real numbers (a complex action is refused, not cast to its real part),
    before anything reaches PyBullet."""
    raw = np.asarray(action)
    if raw.dtype.kind not in "iuf":  # bool, complex, str, object
        raise ValueError(f"action must be real numbers, got {raw.dtype} values {action!r}")
    if raw.shape != (size,):
        raise ValueError(f"action must have shape ({size},), got {raw.shape}")
    # on Python floats (every step asks, of a few numbers): float32 and integer values are exact
    # in them, as in float64
    values = raw.tolist()
    if not all_finite(values):
        raise ValueError(f"action must be finite, got {raw.astype(np.float64)}")
    # a comparison per value, where min(max(.)) makes two builtin calls (finite values: the same)
    clipped = [v if -1.0 <= v <= 1.0 else (1.0 if v > 1.0 else -1.0) for v in values]
    return np.array(clipped, dtype=np.float64)


def reset_options(options: dict[str, Any] | None, known: Iterable[str]) -> dict[str, Any]:
    """A copy of ``options``; ``ConfigurationError`` unless it is None or a dict whose keys are
    all in ``known`` (naming the others)."""
    if options is not None and not isinstance(options, Mapping):
        raise ConfigurationError(f"reset options must be a dict or None, got {options!r}")
    options = dict(options or {})
    known = set(known)
    unknown = set(options) - known
    if unknown:
        raise ConfigurationError(f"unknown reset options {sorted(unknown)}; valid: {sorted(known)}")
    return options


def check_open(closed: bool, name: str) -> None:
    """``RuntimeError`` once the env ``name`` is closed (its simulator is gone)."""
    if closed:
        raise RuntimeError(f"the simulator is closed ({name}.close() was called); make a new env")


def check_mass_error(mass_error: float) -> None:
    """``ConfigurationError`` unless ``mass_error`` (a fraction of the nominal mass) is finite and > -1."""
    if not (math.isfinite(mass_error) and mass_error > -1.0):
        raise ConfigurationError(
            f"mass_error must be > -1 (a fraction of the nominal mass), got {mass_error}"
        )


def check_solver_iterations(solver_iterations: int) -> None:
    """``ConfigurationError`` unless the constraint solver gets at least one iteration."""
    if int(solver_iterations) < 1:
        raise ConfigurationError(f"solver_iterations must be >= 1, got {solver_iterations}")


@overload
def vector_option(
    options: dict[str, Any], name: str, default: np.ndarray, bound: float = ..., max_norm: float = ...
) -> np.ndarray: ...
@overload
def vector_option(
    options: dict[str, Any], name: str, default: None, bound: float = ..., max_norm: float = ...
) -> np.ndarray | None: ...
def vector_option(
    options: dict[str, Any],
    name: str,
    default: np.ndarray | None,
    bound: float = math.inf,
    max_norm: float = math.inf,
) -> np.ndarray | None:
    """A 3-vector reset option, checked: shape (3,), finite, each component within ``bound`` and
    the norm at most ``max_norm``; ``default`` when absent or None."""
    if options.get(name) is None:
        return default
    try:
        value = np.array(options[name], dtype=float)
    except (TypeError, ValueError) as error:
        raise ConfigurationError(
            f"reset option {name!r} must be 3 finite numbers, got {options[name]!r}"
        ) from error
    if value.shape != (3,) or not np.isfinite(value).all() or np.abs(value).max() > bound:
        within = "" if math.isinf(bound) else f" within ±{bound}"
        raise ConfigurationError(
            f"reset option {name!r} must be 3 finite numbers{within}, got {options[name]!r}"
        )
    if float(np.linalg.norm(value)) > max_norm:
        raise ConfigurationError(f"reset option {name!r} must have a norm of at most {max_norm}, got {value}")
    return value
