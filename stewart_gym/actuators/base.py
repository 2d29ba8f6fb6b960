"""The interface between a leg's command and the force it puts on the mechanism.

An actuator turns the env's normalised command into the axial force of each leg, once per physics
step, from the leg's length and rate. Force legs, hydraulic and pneumatic cylinders all fit: they
differ only in the internal state they integrate between commands.
"""

from __future__ import annotations

from abc import ABC, abstractmethod

import numpy as np
from numpy.typing import NDArray

from stewart_gym.actuators.blocks import StateBlock

FloatArray = NDArray[np.float64]


class LegActuator(ABC):
    """Six leg actuators driven by one normalised command vector in [-1, 1]^6."""

    #: Largest axial force magnitude each leg can produce, N.
    force_limit: float
    #: True when :meth:`step` needs the current leg lengths and rates (read every physics step).
    needs_leg_state: bool = False
    #: True when :meth:`step` takes the leg lengths and rates as Python sequences as well as
    #: arrays (the sim then hands it the lists it reads, without building arrays every physics step)
    reads_lists: bool = False

    @property
    def state_blocks(self) -> tuple[StateBlock, ...]:
        """The named blocks of internal state this actuator publishes (none for force legs)."""
        return ()

    def published_state(self) -> dict[str, FloatArray]:
        """The current value of each of :attr:`state_blocks`, by name (fresh arrays)."""
        return {}

    @property
    def holds_force(self) -> bool:
        """True when the force stays constant between commands (the sim then sends it once per
        control step instead of recomputing it every physics step)."""
        return False

    def place(self, leg_lengths: FloatArray) -> None:
        """The simulator has put the legs at ``leg_lengths`` (m, or servo angles in rad), before a
        :meth:`reset`; an actuator whose state depends on them (chamber volumes) takes note."""
        return None

    @abstractmethod
    def reset(self, initial_force: FloatArray | None = None) -> None:
        """Clear internal state; start from ``initial_force`` (N) where the model has a force state."""

    @abstractmethod
    def set_command(self, command: FloatArray) -> None:
        """Latch the normalised command (already clipped to [-1, 1]) until the next call."""

    @abstractmethod
    def step(self, dt: float, leg_lengths: FloatArray, leg_rates: FloatArray) -> FloatArray:
        """Advance ``dt`` seconds and return the six axial forces (N, positive extends the leg)."""

    @abstractmethod
    def get_state(self) -> FloatArray:
        """Internal state as a flat array, for save/restore."""

    @abstractmethod
    def set_state(self, state: FloatArray) -> None:
        """Restore a state returned by :meth:`get_state`."""
