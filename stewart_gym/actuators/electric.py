"""Six electric legs: a DC motor on a ball screw per leg, driven by its armature voltage.

Each physics step of ``dt`` the armature current is advanced exactly for the voltage held over the
step and the back-EMF of the leg's rate at its start (``L di/dt = V - R i - k_e (2π/p) ẋ`` is linear
in ``i``: ``i ← i∞ + (i - i∞) e^(-dt/τ)``, ``i∞ = (V - k_e (2π/p) ẋ) / R``, stable at any step), and
the leg receives ``η (2π/p) k_t ī`` with ``ī`` the step's mean current, less the reflected rotor
inertia times the leg's acceleration over the previous step (``m_r ẍ``, one physics step behind:
stable while ``m_r`` is below the smallest leg-space inertia of the platform, 23 kg at home
against the default 11.8 kg). Constants: :class:`~stewart_gym.models.electric.ElectricLegSpec`.
"""

from __future__ import annotations

import math

import numpy as np

from stewart_gym.actuators.base import FloatArray, LegActuator
from stewart_gym.actuators.blocks import StateBlock
from stewart_gym.models.electric import ElectricLegSpec

#: the observed block of the armature currents
CURRENT_BLOCK = "motor_currents"


class ElectricActuator(LegActuator):
    """Six :class:`~stewart_gym.models.electric.ElectricLegSpec` legs; ``u = ±1`` is ``±supply_voltage``."""

    needs_leg_state = True

    def __init__(self, spec: ElectricLegSpec) -> None:
        self.spec = spec
        self.force_limit = spec.stall_force
        # the spec's derived constants, read every physics step
        self._per_amp, self._emf, self._resistance = (
            spec.force_per_amp,
            spec.back_emf_per_rate,
            spec.resistance,
        )
        self._reflected_mass, self._tau = spec.reflected_mass, spec.electrical_time_constant
        self._step_dt = math.nan  # the physics step the two factors below are for
        self._decay = self._mean_factor = math.nan
        self._voltage = np.zeros(6)
        self._current = np.zeros(6)
        self._last_rates: FloatArray | None = None
        self._acceleration = np.zeros(6)

    @property
    def state_blocks(self) -> tuple[StateBlock, ...]:
        stall = self.spec.stall_current
        return (
            StateBlock(
                CURRENT_BLOCK,
                6,
                "A",
                2.0 * stall,
                False,
                0.1 * stall,
                0.0,
                "armature current of each leg's motor",  # fmt: skip
            ),
        )

    def published_state(self) -> dict[str, FloatArray]:
        return {CURRENT_BLOCK: self._current.copy()}

    @property
    def currents(self) -> FloatArray:
        """The armature currents now, A (a copy)."""
        return self._current.copy()

    def reset(self, initial_force: FloatArray | None = None) -> None:
        """Start at rest, the currents those of ``initial_force`` (N; None: no current)."""
        force = np.zeros(6) if initial_force is None else np.asarray(initial_force, dtype=float)
        self._current = force / self.spec.force_per_amp
        self._voltage = np.zeros(6)
        self._last_rates = None
        self._acceleration = np.zeros(6)

    def set_command(self, command: FloatArray) -> None:
        self._voltage = self.spec.supply_voltage * np.asarray(command, dtype=float)

    def step(self, dt: float, leg_lengths: FloatArray, leg_rates: FloatArray) -> FloatArray:
        rates = np.asarray(leg_rates, dtype=float)
        if self._last_rates is not None:
            self._acceleration = (rates - self._last_rates) / dt
        self._last_rates = rates.copy()
        if dt != self._step_dt:
            self._step_dt, self._decay, self._tau_over_dt = dt, math.exp(-dt / self._tau), self._tau / dt
        steady = (self._voltage - self._emf * rates) / self._resistance
        start = self._current
        self._current = steady + (start - steady) * self._decay
        mean_current = steady + (start - steady) * self._tau_over_dt * (1.0 - self._decay)
        return self._per_amp * mean_current - self._reflected_mass * self._acceleration

    def get_state(self) -> FloatArray:
        last = np.full(6, np.nan) if self._last_rates is None else self._last_rates
        return np.concatenate((self._voltage, self._current, last, self._acceleration))

    def set_state(self, state: FloatArray) -> None:
        values = np.asarray(state, dtype=float)
        self._voltage, self._current = values[:6].copy(), values[6:12].copy()
        last = values[12:18]
        self._last_rates = None if np.isnan(last).any() else last.copy()
        self._acceleration = values[18:24].copy()
