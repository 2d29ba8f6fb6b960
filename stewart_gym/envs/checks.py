"""Input checks every env shares, so that bad input gets the same clear error everywhere."""

from __future__ import annotations

import math
from collections.abc import Iterable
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
