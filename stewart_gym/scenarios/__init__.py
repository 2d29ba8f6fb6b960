"""Scenarios as objects: one interface for every env.

A scenario is a name (``nominal``, ``disturbance``, ``uncertainty``, ``noise``, the same in every
env) and up to three parts, each None unless the scenario has it:

- ``disturbance``: acts on the simulator before each control step, at the env's time
  (:class:`WrenchDisturbance` on a platform, :class:`JointTorqueDisturbance` on an arm);
- ``truth``: how the simulated truth differs from the nominal model (:class:`MassScale`, or an
  env's own perturbation object); ``env.unwrapped.model`` stays nominal;
- ``noise``: :class:`SensorNoise`, Gaussian noise on named measurements, drawn from the env's
  ``np_random`` in a fixed order.

An env describes its three parts once and :func:`select_scenario` keeps the one its scenario
name asks for, so no env branches on the name.

The parts every env may use live in :mod:`~stewart_gym.scenarios.disturbances`,
:mod:`~stewart_gym.scenarios.truth`, :mod:`~stewart_gym.scenarios.noise` and
:mod:`~stewart_gym.scenarios.selection` (all re-exported here); one env's own parts in
:mod:`~stewart_gym.scenarios.puma` (Puma560Tracking-v0), :mod:`~stewart_gym.scenarios.isolator`
(StewartVibration-v0) and :mod:`~stewart_gym.scenarios.servo` (StewartServo-v0). The package sits
below the envs and tasks: it imports neither.
"""

from stewart_gym.scenarios.disturbances import (
    Disturbance,
    JointTorqueDisturbance,
    WrenchDisturbance,
    WrenchEvent,
    WrenchSchedule,
    platform_disturbance,
)
from stewart_gym.scenarios.noise import SensorNoise
from stewart_gym.scenarios.selection import SCENARIOS, Scenario, check_scenario, select_scenario
from stewart_gym.scenarios.truth import LinkMassError, MassScale

__all__ = [
    "SCENARIOS",
    "Disturbance",
    "JointTorqueDisturbance",
    "LinkMassError",
    "MassScale",
    "Scenario",
    "SensorNoise",
    "WrenchDisturbance",
    "WrenchEvent",
    "WrenchSchedule",
    "check_scenario",
    "platform_disturbance",
    "select_scenario",
]
