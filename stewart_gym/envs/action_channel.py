"""The path of an action from the policy to the actuators: a control delay and a first-order lag.

Every env takes the two robustness keywords this implements, so the plumbing lives here once:

- ``control_delay`` (control steps, an integer >= 0): the action applied during step ``k`` is the
  one the policy sent at step ``k - d`` (a FIFO of ``d`` actions); the first ``d`` steps of an
  episode apply the env's holding action;
- ``actuator_lag`` (s, >= 0): the delayed command ``c`` passes a first-order lag
  ``tau dy/dt = c - y`` with a zero-order hold on ``c``. During each control step of length ``T``
  the actuators receive the lag's mean over the step,
  ``y_k + (c_k - y_k) (1 - tau / T (1 - exp(-T / tau)))``, so the impulse each step delivers is
  exactly that of the continuous lag; ``y`` starts at the holding action (the machine at rest).

With both at their defaults (0) the channel is the identity and costs nothing.
"""

from __future__ import annotations

import math
from collections import deque

import numpy as np

from stewart_gym.validation import ConfigurationError, non_negative

__all__ = ["ActionChannel", "check_control_delay"]


def check_control_delay(value: object) -> int:
    """``value`` as an integer number of control steps >= 0; ``ConfigurationError`` otherwise."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 0:
        raise ConfigurationError(
            f"control_delay must be an integer number of control steps >= 0, got {value!r}"
        )
    return int(value)


class ActionChannel:
    """Control delay (a FIFO of actions) and first-order actuator lag on normalised actions.

    Parameters
    ----------
    control_delay : int
        Delay in control steps (>= 0).
    actuator_lag : float
        Time constant of the first-order lag, s (>= 0; 0 = none).
    control_dt : float
        Control period, s.
    """

    def __init__(self, control_delay: int, actuator_lag: float, control_dt: float) -> None:
        self.control_delay = check_control_delay(control_delay)
        self.actuator_lag = non_negative("actuator_lag", actuator_lag)
        dt = non_negative("control_dt", control_dt)
        if self.actuator_lag > 0.0:
            decay = math.exp(-dt / self.actuator_lag)
            self._end = 1.0 - decay  # y_{k+1} = y_k + end (c_k - y_k)
            self._mean = 1.0 - self.actuator_lag / dt * (1.0 - decay)  # mean over the step
        self._queue: deque[np.ndarray] = deque()
        self._y = np.zeros(0)

    @property
    def identity(self) -> bool:
        """True when the channel passes actions through unchanged."""
        return self.control_delay == 0 and self.actuator_lag == 0.0

    def reset(self, hold: np.ndarray) -> None:
        """Start an episode at rest: the FIFO full of ``hold``, the lag's state at ``hold``."""
        hold = np.asarray(hold, dtype=np.float64)
        self._queue = deque(hold.copy() for _ in range(self.control_delay))
        self._y = hold.copy()

    def __call__(self, u: np.ndarray) -> np.ndarray:
        """The action the actuators receive during this control step, for the policy's ``u``."""
        if self.identity:
            return u
        command = u
        if self.control_delay:
            self._queue.append(u)
            command = self._queue.popleft()
        if self.actuator_lag == 0.0:
            return command
        applied = self._y + self._mean * (command - self._y)
        self._y = self._y + self._end * (command - self._y)
        return applied
