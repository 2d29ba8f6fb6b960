"""The robustness keywords every env takes, checked in one place, with their units.

| parameter | keyword (default) | unit |
|---|---|---|
| payload or link mass scale | ``mass_scale`` (1) | × nominal (``model`` stays nominal) |
| sensor noise level | ``noise_scale`` (None) | × the ``noise`` scenario's standard deviations |
| disturbance amplitude | ``disturbance_scale`` (None) | × the ``disturbance`` scenario's loads |
| actuator lag | ``actuator_lag`` (0) | s, first-order lag time constant |
| control delay | ``control_delay`` (0) | control steps, a FIFO of actions |

The delay and lag are :class:`~stewart_gym.envs.action_channel.ActionChannel`.
``noise_scale`` and ``disturbance_scale`` at None leave the level to the scenario name (1 in its
own scenario, 0 elsewhere); a number sets it in every scenario. ``mass_scale`` multiplies the
``uncertainty`` scenario's own error. Every default leaves an env exactly as it was. An env's
effort reward term and reported efforts are those of the applied (delayed, lagged) action.

An env whose own keyword already means one of these (``StewartPosture-v0``'s
``actuator_time_constant``, a lag integrated at the physics rate) maps the parameter to it through
its card's ``robustness_keywords`` (:mod:`stewart_gym.envs.card`, which reads this module; the
sweep's :func:`stewart_gym.sweep.robustness_keyword` reads the card).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from stewart_gym.envs.action_channel import ActionChannel, check_control_delay
from stewart_gym.validation import non_negative, positive

__all__ = ["DEFAULT_ROBUSTNESS_KEYWORDS", "ROBUSTNESS_PARAMETERS", "Perturbations"]

#: parameter -> (unit, description); the parameter names are also the default env keywords
ROBUSTNESS_PARAMETERS: dict[str, tuple[str, str]] = {
    "mass_scale": ("x nominal", "payload / link mass and inertia scale"),
    "noise_scale": ("x noise scenario", "sensor noise standard deviation scale"),
    "disturbance_scale": ("x disturbance scenario", "disturbance load amplitude scale"),
    "actuator_lag": ("s", "first-order actuator lag time constant"),
    "control_delay": ("control steps", "control delay"),
}

#: parameter -> the env keyword that sets it, for an env that adds none of its own
DEFAULT_ROBUSTNESS_KEYWORDS: dict[str, str] = {name: name for name in ROBUSTNESS_PARAMETERS}


@dataclass(frozen=True)
class Perturbations:
    """The robustness keywords of one env, checked (``ConfigurationError`` naming the keyword)."""

    mass_scale: float = 1.0
    noise_scale: float | None = None
    disturbance_scale: float | None = None
    actuator_lag: float = 0.0
    control_delay: int = 0
    #: s the ``disturbance`` scenario's loads come later than the paper's times
    disturbance_delay: float = 0.0

    def __post_init__(self) -> None:
        positive("mass_scale", self.mass_scale)
        for name in ("noise_scale", "disturbance_scale"):
            value = getattr(self, name)
            if value is not None:
                non_negative(name, value)
        non_negative("actuator_lag", self.actuator_lag)
        check_control_delay(self.control_delay)
        non_negative("disturbance_delay", self.disturbance_delay)

    def action_channel(self, control_dt: float, lag: bool = True) -> ActionChannel:
        """The env's :class:`ActionChannel` (``lag=False``: the env lags its actuators itself)."""
        return ActionChannel(self.control_delay, self.actuator_lag if lag else 0.0, control_dt)

    def scenario_levels(self) -> dict[str, Any]:
        """Keywords of :func:`~stewart_gym.scenarios.select_scenario`."""
        return {
            "noise_scale": self.noise_scale,
            "disturbance_scale": self.disturbance_scale,
            "disturbance_delay": self.disturbance_delay,
        }
