"""Checks of user input, shared by every layer (models, tasks, envs, baselines, CLI).

Bad input raises :class:`ConfigurationError`, a ``ValueError`` naming the parameter; the CLI turns
that exception, and only that one, into a one-line message and exit code 2. A numerical failure
inside a run (a singular matrix, a diverged solver, a non-finite action from a policy) is not a
configuration error: it stays a plain exception and keeps its traceback.
"""

from __future__ import annotations

import math
import types
import typing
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


def contains_nan(values: Sequence[float]) -> bool:
    """Whether a NaN is among ``values`` (Python floats, a few of them, every control step): one
    sum first, which is NaN whenever an entry is (or when +inf meets -inf), then the exact test."""
    total = sum(values)
    return total != total and any(value != value for value in values)


def all_finite(values: Sequence[float]) -> bool:
    """Whether every one of ``values`` (Python floats, every control step) is finite, as
    ``np.isfinite(values).all()``: one sum first, finite exactly when every entry is unless
    finite entries overflow it, and then the exact test."""
    return math.isfinite(sum(values)) or all(math.isfinite(value) for value in values)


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


def at_least(name: str, value: float | None, low: float) -> None:
    """:class:`ConfigurationError` naming ``name`` unless ``value`` (when given) is >= ``low``;
    NaN is refused too."""
    if value is not None and not value >= low:
        raise ConfigurationError(f"{name} must be >= {low:g}, got {value}")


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


#: the most physics steps one control step may take (the defaults take 4 to 10)
MAX_SUBSTEPS = 10_000


def principal_inertia(name: str, value: Any) -> np.ndarray:
    """``value`` as 3 positive, finite principal moments of inertia that a rigid body can have
    (none exceeds the sum of the other two), or ``ConfigurationError`` naming ``name``."""
    inertia = np.asarray(value, dtype=float)
    if inertia.shape != (3,) or not np.all(np.isfinite(inertia)) or np.any(inertia <= 0):
        raise ConfigurationError(f"{name} must be 3 positive principal moments, got {inertia}")
    if 2.0 * inertia.max() > inertia.sum() * (1.0 + 1e-9):
        raise ConfigurationError(
            f"{name} breaks the triangle inequality (a principal moment exceeds the sum of the "
            f"other two): {inertia}"
        )
    return inertia


def step_ratio(control_dt: float, physics_dt: float) -> int:
    """Physics steps per control step, ``control_dt / physics_dt`` as an exact integer >= 1.

    Raises
    ------
    ConfigurationError
        When either step is not positive and finite, the physics step does not divide the
        control step (to a relative 1e-9), or the ratio exceeds :data:`MAX_SUBSTEPS`.
    """
    control = positive("control_dt", control_dt)
    physics = positive("physics_dt", physics_dt)
    ratio = control / physics
    if abs(ratio - round(ratio)) > 1e-9 * ratio or round(ratio) < 1:
        raise ConfigurationError(f"physics_dt ({physics_dt}) must divide control_dt ({control_dt}) exactly")
    if ratio > MAX_SUBSTEPS:  # each env step would take minutes or forever
        raise ConfigurationError(
            f"control_dt / physics_dt = {ratio:g} physics steps per control step; at most {MAX_SUBSTEPS}"
        )
    return int(round(ratio))


def _describe(annotation: Any) -> str:
    """How a message names the values ``annotation`` admits ("an integer", "2 real numbers")."""
    if annotation is type(None):
        return "None"
    origin = typing.get_origin(annotation)
    if origin in (typing.Union, types.UnionType):
        return " or ".join(_describe(a) for a in typing.get_args(annotation))
    if origin is tuple:
        args = typing.get_args(annotation)
        if len(args) == 2 and args[1] is Ellipsis:
            return f"a sequence of {_describe(args[0])}"
        if len(set(args)) == 1:
            return f"{len(args)} {_PLURAL.get(args[0], _describe(args[0]))}"
        return f"a sequence of ({', '.join(_describe(a) for a in args)})"
    if origin is not None:
        annotation = origin
    return _SINGULAR.get(annotation, f"a {getattr(annotation, '__name__', annotation)}")


_SINGULAR = {bool: "True or False", int: "an integer", float: "a finite real number", str: "a string"}
_PLURAL = {int: "integers", float: "finite real numbers", str: "strings"}


def _admits(annotation: Any, value: Any) -> bool:
    if annotation is Any:
        return True
    if annotation is type(None):
        return value is None
    origin = typing.get_origin(annotation)
    if origin in (typing.Union, types.UnionType):
        return any(_admits(a, value) for a in typing.get_args(annotation))
    if annotation is bool:
        return isinstance(value, (bool, np.bool_))
    if annotation is int:
        return isinstance(value, (int, np.integer)) and not isinstance(value, bool)
    if annotation is float:  # an int is a float here (PEP 484); a bool or complex is not
        return (
            isinstance(value, (int, float, np.integer, np.floating))
            and not isinstance(value, bool)
            and math.isfinite(value)
        )
    if origin is tuple:
        args = typing.get_args(annotation)
        if isinstance(value, (str, bytes)) or not isinstance(value, (Sequence, np.ndarray)):
            return False
        if len(args) == 2 and args[1] is Ellipsis:
            return all(_admits(args[0], v) for v in value)
        return len(value) == len(args) and all(_admits(a, v) for a, v in zip(args, value, strict=True))
    if origin is not None:  # dict[str, Any], Sequence[float]: the container only
        annotation = origin
    return isinstance(value, annotation) if isinstance(annotation, type) else True


def of_type(name: str, value: T, annotation: Any) -> T:
    """``value``; :class:`ConfigurationError` naming ``name`` unless it is of the type ``annotation``
    (a keyword's type hint: ``int`` takes no float, so ``2.5`` is refused rather than truncated;
    ``float`` takes finite reals, ints included; tuples are checked element by element)."""
    if not _admits(annotation, value):
        raise ConfigurationError(f"{name} must be {_describe(annotation)}, got {value!r}")
    return value
