"""Input checks every env shares, so that bad input gets the same clear error everywhere."""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from typing import Any

import numpy as np


def normalized_action(action: Any, size: int) -> np.ndarray:
    """The action as float64 clipped to [-1, 1]; ``ValueError`` on a wrong shape or NaN/inf,
    before anything reaches PyBullet."""
    u = np.asarray(action, dtype=np.float64)
    if u.shape != (size,):
        raise ValueError(f"action must have shape ({size},), got {u.shape}")
    if not np.isfinite(u).all():
        raise ValueError(f"action must be finite, got {u}")
    return np.minimum(np.maximum(u, -1.0), 1.0)


def reset_options(options: dict[str, Any] | None, known: Iterable[str]) -> dict[str, Any]:
    """A copy of ``options``; ``ValueError`` naming any key not in ``known``."""
    options = dict(options or {})
    known = set(known)
    unknown = set(options) - known
    if unknown:
        raise ValueError(f"unknown reset options {sorted(unknown)}; valid: {sorted(known)}")
    return options


def non_negative(name: str, value: float, low: float = 0.0) -> float:
    """``value`` as a float; ``ValueError`` naming ``name`` unless finite and >= ``low``."""
    if not (math.isfinite(value) and value >= low):
        raise ValueError(f"{name} must be finite and >= {low}, got {value}")
    return float(value)


def positive(name: str, value: float) -> float:
    """``value`` as a float; ``ValueError`` naming ``name`` unless finite and > 0."""
    if not (math.isfinite(value) and value > 0.0):
        raise ValueError(f"{name} must be positive and finite, got {value}")
    return float(value)


def one_of(name: str, value: Any, choices: Sequence[Any]) -> Any:
    """``value``; ``ValueError`` naming ``name`` and the choices unless it is one of them."""
    if value not in choices:
        raise ValueError(f"{name} must be one of {', '.join(map(str, choices))}; got {value!r}")
    return value


def common_keywords(render_mode: str | None, mass_error: float, solver_iterations: int) -> None:
    """The keywords every env takes: ``render_mode`` (None, rgb_array, human), ``mass_error`` (the
    ``uncertainty`` scenario's fraction of the nominal mass, > -1) and ``solver_iterations`` (>= 1)."""
    one_of("render_mode", render_mode, (None, "rgb_array", "human"))
    if not (math.isfinite(mass_error) and mass_error > -1.0):
        raise ValueError(f"mass_error must be > -1 (a fraction of the nominal mass), got {mass_error}")
    if int(solver_iterations) < 1:
        raise ValueError(f"solver_iterations must be >= 1, got {solver_iterations}")


def vector_option(
    options: dict[str, Any], name: str, default: np.ndarray | None, bound: float = math.inf
) -> np.ndarray | None:
    """A 3-vector reset option, checked: shape (3,), finite, each component within ``bound``;
    ``default`` when absent or None."""
    if options.get(name) is None:
        return default
    try:
        value = np.array(options[name], dtype=float)
    except (TypeError, ValueError) as error:
        raise ValueError(f"reset option {name!r} must be 3 finite numbers, got {options[name]!r}") from error
    if value.shape != (3,) or not np.isfinite(value).all() or np.abs(value).max() > bound:
        within = "" if math.isinf(bound) else f" within ±{bound}"
        raise ValueError(f"reset option {name!r} must be 3 finite numbers{within}, got {options[name]!r}")
    return value
