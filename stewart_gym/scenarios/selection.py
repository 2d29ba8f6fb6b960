"""The scenario names, the same in every env, and the choice of an env's parts by name."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from stewart_gym.scenarios.disturbances import Disturbance
from stewart_gym.scenarios.noise import SensorNoise
from stewart_gym.validation import ConfigurationError, non_negative

SCENARIOS: tuple[str, ...] = ("nominal", "disturbance", "uncertainty", "noise")


def check_scenario(scenario: str) -> str:
    """Return ``scenario`` if it is a known scenario name, else raise ``ConfigurationError``."""
    if scenario not in SCENARIOS:
        raise ConfigurationError(f"scenario must be one of {', '.join(SCENARIOS)}; got {scenario!r}")
    return scenario


@dataclass(frozen=True)
class Scenario:
    """A scenario name and the parts it has (see :mod:`stewart_gym.scenarios`)."""

    name: str
    disturbance: Disturbance | None = None
    truth: Any = None
    noise: SensorNoise | None = None


def select_scenario(
    name: str,
    *,
    disturbance: Disturbance | None = None,
    truth: Any = None,
    noise: SensorNoise | None = None,
    disturbance_scale: float | None = None,
    noise_scale: float | None = None,
    disturbance_delay: float = 0.0,
) -> Scenario:
    """The scenario ``name`` of an env whose parts are ``disturbance`` (used by ``disturbance``),
    ``truth`` (by ``uncertainty``) and ``noise`` (by ``noise``); ``ConfigurationError`` on an
    unknown name.

    ``disturbance_scale`` and ``noise_scale`` (the robustness keywords), when not None, set the
    level of the disturbance and of the sensor noise in any scenario, as a multiple of the parts
    given here (0: none); None leaves the choice to the scenario name (1 in its own scenario, 0
    elsewhere). ``disturbance_delay`` (s, >= 0) moves the disturbance's loads that much later
    (the benchmark protocol draws it; 0, the paper's times, by default).
    """
    check_scenario(name)
    chosen_disturbance = disturbance if name == "disturbance" else None
    if disturbance_scale is not None and disturbance is not None:
        scale = non_negative("disturbance_scale", disturbance_scale)
        chosen_disturbance = None if scale == 0.0 else disturbance.scaled(scale)
    if non_negative("disturbance_delay", disturbance_delay) > 0.0 and chosen_disturbance is not None:
        chosen_disturbance = chosen_disturbance.delayed(disturbance_delay)
    chosen_noise = noise if name == "noise" else None
    if noise_scale is not None and noise is not None:
        scale = non_negative("noise_scale", noise_scale)
        chosen_noise = None if scale == 0.0 else noise.scaled(scale)
    return Scenario(
        name,
        disturbance=chosen_disturbance,
        truth=truth if name == "uncertainty" else None,
        noise=chosen_noise,
    )
