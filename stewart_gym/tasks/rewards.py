"""Reward terms shared by the envs, shaped so that agents can learn from them.

Every env's reward is ``reward_alive + Σ reward_<channel> + reward_effort``:

- ``reward_alive = 1`` per step survived;
- each error channel scores :func:`two_kernel` of its error norm, in [0, 1]: a *wide* kernel gives a
  slope out to the errors an untrained agent sees (a good fraction of the divergence bound), a
  *narrow* one rewards the precision the papers' controllers reach;
- ``reward_effort = -c mean(u²)`` with ``c <= 0.1`` on the normalised action, so ``|reward_effort|``
  is at most 0.1.

Every step therefore earns at least ``1 - 0.1 > 0``: an episode that terminates forfeits the
positive reward of every step it would have lived, so staying alive always pays more than ending
the episode (the fault of the first release, where a falling policy out-scored a surviving one).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

#: reward per step survived
ALIVE_BONUS = 1.0


def two_kernel(error: float, wide: float, narrow: float) -> float:
    """``0.5 exp(-e/wide) + 0.5 exp(-e/narrow)`` of an error norm ``e >= 0`` (1 at zero error).

    A non-finite error scores 0.
    """
    if not math.isfinite(error):
        return 0.0
    return 0.5 * math.exp(-error / wide) + 0.5 * math.exp(-error / narrow)


@dataclass(frozen=True)
class ActionEffort:
    """``reward_effort = -weight mean(u²)`` on the normalised action ``u`` applied."""

    weight: float

    def __call__(self, action: np.ndarray, efforts: np.ndarray) -> float:
        return -self.weight * float(action @ action) / len(action)


@dataclass(frozen=True)
class DeliveredEffort:
    """``reward_effort = -weight mean((e/scale)²)`` on the efforts ``e`` the actuators delivered
    (the servo torques, whose command is an angle or a torque), ``scale`` in their unit."""

    weight: float
    scale: float

    def __call__(self, action: np.ndarray, efforts: np.ndarray) -> float:
        return -self.weight * float(efforts @ efforts) / (len(efforts) * self.scale**2)


#: ``reward_effort`` of a step from the normalised action and the efforts the actuators delivered
EffortTerm = ActionEffort | DeliveredEffort
#: the effort term of the envs whose actions are the efforts: ``-0.05 mean(u²)``
ACTION_EFFORT = ActionEffort(0.05)
