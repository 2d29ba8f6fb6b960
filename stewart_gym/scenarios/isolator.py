"""The scenarios of ``StewartVibration-v0``: payload pulses, a heavier payload, sensor noise."""

from __future__ import annotations

from typing import Any

from stewart_gym.models.isolator import IsolatorModel
from stewart_gym.scenarios.disturbances import WrenchDisturbance, WrenchEvent, WrenchSchedule
from stewart_gym.scenarios.noise import SensorNoise
from stewart_gym.scenarios.selection import Scenario, select_scenario
from stewart_gym.scenarios.truth import MassScale
from stewart_gym.validation import non_negative


def payload_pulses(weight: float) -> WrenchSchedule:
    """``disturbance`` scenario: force pulses on the payload, scaled by its weight W: 2 W up for
    5 ms at 0.1 s, 1 W along x for 5 ms at 0.25 s, 0.05 W m about z for 10 ms at 0.35 s."""
    return WrenchSchedule(
        (
            WrenchEvent(0.1, 0.005, (0.0, 0.0, 2.0 * weight), (0.0, 0.0, 0.0)),
            WrenchEvent(0.25, 0.005, (weight, 0.0, 0.0), (0.0, 0.0, 0.0)),
            WrenchEvent(0.35, 0.01, (0.0, 0.0, 0.0), (0.0, 0.0, 0.05 * weight)),
        )
    )


def sensor_noise(force_noise: float, acceleration_noise: float, gyro_noise: float) -> SensorNoise:
    """The ``noise`` scenario's Gaussian noise: standard deviations of the leg force sensors (N),
    the payload accelerometer (m/s²) and gyroscope (rad/s); ``ConfigurationError`` if negative."""
    non_negative("force_noise", force_noise)
    non_negative("acceleration_noise", acceleration_noise)
    non_negative("gyro_noise", gyro_noise)
    return SensorNoise(
        (
            ("leg_forces", force_noise, 6),
            ("payload_acceleration", acceleration_noise, 3),
            ("payload_angular_velocity", gyro_noise, 3),
        )
    )


def isolator_scenario(
    name: str, model: IsolatorModel, mass_error: float, noise: SensorNoise, levels: dict[str, Any]
) -> Scenario:
    """The scenario ``name``: ``disturbance`` pulses the payload (:func:`payload_pulses`),
    ``uncertainty`` makes it ``1 + mass_error`` times as heavy, ``noise`` adds ``noise``;
    ``levels`` are the robustness keywords of :func:`~stewart_gym.scenarios.select_scenario`."""
    return select_scenario(
        name,
        disturbance=WrenchDisturbance(payload_pulses(model.payload.mass * model.gravity)),
        truth=MassScale(1.0 + mass_error),
        noise=noise,
        **levels,
    )
