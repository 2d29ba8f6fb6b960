"""Checks of user input, shared by every layer (models, tasks, envs, baselines, CLI).

Bad input raises :class:`ConfigurationError`, a ``ValueError`` naming the parameter; the CLI turns
that exception, and only that one, into a one-line message and exit code 2. A numerical failure
inside a run (a singular matrix, a diverged solver, a non-finite action from a policy) is not a
configuration error: it stays a plain exception and keeps its traceback.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any, TypeVar

import numpy as np

T = TypeVar("T")


class ConfigurationError(ValueError):
    """A parameter, keyword or option outside what it may be; the message names it."""


class DisplayError(ConfigurationError):
    """``render_mode="human"`` where no display can be opened (the message says how to render
    headless instead)."""


def finite(name: str, value: Any) -> float:
    """``value`` as a float; :class:`ConfigurationError` naming ``name`` unless it is a finite real."""
    if isinstance(value, (str, bytes)):
        raise ConfigurationError(f"{name} must be a real number, got {value!r}")
    try:
        result = float(value)
    except (TypeError, ValueError):
        raise ConfigurationError(f"{name} must be a real number, got {value!r}") from None
    if not math.isfinite(result):
        raise ConfigurationError(f"{name} must be finite, got {value!r}")
    return result


def positive(name: str, value: Any) -> float:
    """``value`` as a float; :class:`ConfigurationError` naming ``name`` unless finite and > 0."""
    result = finite(name, value)
    if result <= 0.0:
        raise ConfigurationError(f"{name} must be positive and finite, got {value}")
    return result


def non_negative(name: str, value: Any, low: float = 0.0) -> float:
    """``value`` as a float; :class:`ConfigurationError` naming ``name`` unless finite and >= ``low``."""
    result = finite(name, value)
    if result < low:
        raise ConfigurationError(f"{name} must be finite and >= {low}, got {value}")
    return result


def one_of(name: str, value: T, choices: Sequence[Any]) -> T:
    """``value``; :class:`ConfigurationError` naming ``name`` and the choices unless it is one of them."""
    if value not in choices:
        raise ConfigurationError(f"{name} must be one of {', '.join(map(str, choices))}; got {value!r}")
    return value


def finite_vector(name: str, value: Any, size: int) -> np.ndarray:
    """``value`` as a float64 array of shape ``(size,)``; :class:`ConfigurationError` naming ``name``
    unless it is that many finite reals."""
    try:
        vector = np.array(value, dtype=float)
    except (TypeError, ValueError):
        raise ConfigurationError(f"{name} must be {size} finite values, got {value!r}") from None
    if vector.shape != (size,) or not np.all(np.isfinite(vector)):
        raise ConfigurationError(f"{name} must be {size} finite values, got {value!r}")
    return vector


def step_ratio(control_dt: float, physics_dt: float) -> int:
    """Physics steps per control step, ``control_dt / physics_dt`` as an exact integer >= 1.

    Raises
    ------
    ConfigurationError
        When either step is not positive and finite, or the physics step does not divide the
        control step (to a relative 1e-9).
    """
    control = positive("control_dt", control_dt)
    physics = positive("physics_dt", physics_dt)
    ratio = control / physics
    if abs(ratio - round(ratio)) > 1e-9 * ratio or round(ratio) < 1:
        raise ConfigurationError(f"physics_dt ({physics_dt}) must divide control_dt ({control_dt}) exactly")
    return int(round(ratio))
