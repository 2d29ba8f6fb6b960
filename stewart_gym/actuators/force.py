"""Ideal force legs: force proportional to command, saturated, with an optional first-order lag."""

from __future__ import annotations

import math

import numpy as np

from stewart_gym.actuators.base import FloatArray, LegActuator
from stewart_gym.validation import ConfigurationError


class IdealForceActuator(LegActuator):
    """Force legs ``f = F_max * u`` seen through ``tau df/dt = F_max u - f``.

    Parameters
    ----------
    force_limit
        Peak axial force of each leg, N (the command ``u = ±1`` maps to ``±force_limit``).
    time_constant
        First-order lag of the force loop, s. ``0`` gives an ideal force source. The lag is
        integrated exactly (zero-order hold on the command) at the physics rate.
    """

    def __init__(self, force_limit: float, time_constant: float = 0.0) -> None:
        if not (math.isfinite(force_limit) and force_limit > 0.0):
            raise ConfigurationError(f"force_limit must be a positive finite force in N, got {force_limit}")
        if not (math.isfinite(time_constant) and time_constant >= 0.0):
            raise ConfigurationError(f"time_constant must be >= 0 s, got {time_constant}")
        self.force_limit = float(force_limit)
        self.time_constant = float(time_constant)
        self._target = np.zeros(6)
        self._force = np.zeros(6)
        self._decay_dt = -1.0
        self._blend = 1.0

    @property
    def holds_force(self) -> bool:
        return self.time_constant == 0.0

    def reset(self, initial_force: FloatArray | None = None) -> None:
        self._force = (
            np.zeros(6)
            if initial_force is None
            else np.clip(np.asarray(initial_force, dtype=float), -self.force_limit, self.force_limit)
        )
        self._target = self._force.copy()

    def set_command(self, command: FloatArray) -> None:
        self._target = self.force_limit * np.asarray(command, dtype=float)

    def step(self, dt: float, leg_lengths: FloatArray, leg_rates: FloatArray) -> FloatArray:
        if self.time_constant == 0.0:
            self._force = self._target
            return self._force
        if dt != self._decay_dt:
            self._decay_dt = dt
            self._blend = 1.0 - math.exp(-dt / self.time_constant)
        self._force = self._force + self._blend * (self._target - self._force)
        return self._force

    def get_state(self) -> FloatArray:
        return np.concatenate((self._target, self._force))

    def set_state(self, state: FloatArray) -> None:
        state = np.asarray(state, dtype=float)
        self._target, self._force = state[:6].copy(), state[6:].copy()
