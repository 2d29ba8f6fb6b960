"""The scenarios of ``Puma560Tracking-v0``: its disturbance loads, mass errors and sensor noise,
from the env's keywords (see the env's docstring for the figures)."""

from __future__ import annotations

import math
from typing import Any, Protocol

import numpy as np

from stewart_gym.scenarios.disturbances import JointTorqueDisturbance
from stewart_gym.scenarios.noise import SensorNoise
from stewart_gym.scenarios.selection import Scenario, select_scenario
from stewart_gym.scenarios.truth import LinkMassError
from stewart_gym.validation import non_negative


class Levels(Protocol):
    """The robustness keywords a scenario reads (``stewart_gym.envs.perturbations.Perturbations``)."""

    @property
    def mass_scale(self) -> float: ...

    def scenario_levels(self) -> dict[str, Any]: ...


class ScenarioKeywords(Protocol):
    """The keywords of every env a scenario reads (``stewart_gym.envs.base.CommonKeywords``)."""

    @property
    def scenario(self) -> str: ...

    @property
    def mass_error(self) -> float: ...

    @property
    def perturbations(self) -> Levels: ...


#: The ``disturbance`` scenario: joint torques (N m) as (start s, duration s, torques).
DISTURBANCE_EVENTS: tuple[tuple[float, float, tuple[float, ...]], ...] = (
    (1.5, 1.0, (4.0, 8.0, 4.0, 0.3, 0.3, 0.3)),  # a load step, about 8 % of the arm's limits
    (3.0, 0.02, (30.0, 50.0, 25.0, 3.0, 3.0, 3.0)),  # a knock: 20 ms impulse
)


def disturbance_torques(t: float) -> np.ndarray:
    """Total ``disturbance``-scenario joint torque at time ``t``, N m."""
    total = np.zeros(6)
    for start, duration, torques in DISTURBANCE_EVENTS:
        if start <= t < start + duration:
            total += torques
    return total


def scenario_keywords(
    mass_error: float,
    payload_mass: float,
    position_noise: float,
    velocity_noise: float | None,
    control_dt: float,
) -> float:
    """Check the scenario keywords (``ConfigurationError`` naming the keyword) and return the rate
    noise, rad/s: ``velocity_noise``, or by default √2·position_noise/control_dt (the noise of a
    rate differenced from two encoder readings one control step apart)."""
    if velocity_noise is None:
        velocity_noise = math.sqrt(2.0) * position_noise / control_dt if control_dt > 0 else 0.0
    for name, value, low in (
        ("mass_error", mass_error, -0.9),
        ("payload_mass", payload_mass, 0.0),
        ("position_noise", position_noise, 0.0),
        ("velocity_noise", velocity_noise, 0.0),
    ):
        non_negative(name, value, low)
    return velocity_noise


def puma_scenario(
    common: ScenarioKeywords, payload_mass: float, position_noise: float, velocity_noise: float
) -> tuple[Scenario, str | None]:
    """The scenario the env's keywords ``common`` name and the URDF text of its simulated arm
    (None: the nominal arm)."""
    perturbations = common.perturbations
    chosen = select_scenario(
        common.scenario,
        disturbance=JointTorqueDisturbance(disturbance_torques),
        truth=LinkMassError(common.mass_error, payload_mass, scale=perturbations.mass_scale),
        noise=SensorNoise((("positions", position_noise, 6), ("velocities", velocity_noise, 6))),
        **perturbations.scenario_levels(),
    )
    truth = chosen.truth
    if truth is None and perturbations.mass_scale != 1.0:  # the nominal arm, scaled, no payload
        truth = LinkMassError(0.0, 0.0, scale=perturbations.mass_scale)
    return chosen, None if truth is None else truth.urdf()
