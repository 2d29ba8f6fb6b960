"""``Simulator``: what every simulator of the package offers the env that drives it.

Every simulator takes the same kind of command: the clipped normalised action of the env,
``u ∈ [-1, 1]`` per channel, and turns it into its physical effort in one place of its own (the
closed-chain platforms' leg actuators, ``Puma560Sim`` with the model's ``torque_limit`` in N m,
``IsolatorSim`` with its ``force_limit`` in N; the model's ``effort_limits`` publish the scale).
"""

from __future__ import annotations

from typing import Any, Protocol, runtime_checkable

import numpy as np
from numpy.typing import NDArray


@runtime_checkable
class Simulator(Protocol):
    """The members of every simulator (see the module docstring)."""

    #: the immutable snapshot published after every reset, step and restore
    @property
    def state(self) -> Any: ...

    def step(self, command: NDArray[np.float64], substeps: int) -> None:
        """Hold the normalised ``command`` for ``substeps`` physics steps and publish the state."""

    def step_bare(self, command: NDArray[np.float64], physics_steps: int) -> None:
        """The plant's own work for ``physics_steps`` physics steps (the benchmark's reference)."""

    def render_rgb(self, width: int = 320, height: int = 240) -> np.ndarray:
        """An RGB image, uint8 (H, W, 3)."""

    def close(self) -> None:
        """Release the physics client (idempotent)."""
