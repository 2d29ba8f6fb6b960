"""The optimal washout with a fuzzy compensator (seed 001 §5.3, after Wang et al.'s fuzzy washout
for a train simulator, the thesis' ref. [40]; its rule table 5.1 is missing from our copy, so the
table below is this project's design).

The compensator corrects what the optimal washout (:class:`~baselines.optimal_washout.
OptimalWashout`) is fed in the two tilt channels (surge and sway): the filter's input ``f`` becomes
``f + c``, with the correction ``c = c_max · u_F(e / e_n, ḟ / ḟ_n)`` of a zero-order Sugeno fuzzy
system on two inputs:

- ``e``: the channel's sensation error as the washout itself can estimate it, the vehicle's
  perceived specific force minus the one its own command gives (both through the Table 2.1
  otolith; the command's specific force ``a - g θ`` (surge) or ``a + g φ`` (sway) from the
  command's second difference and angle);
- ``ḟ``: the rate of the channel's input (the vehicle's specific force), by backward difference.

Each input has three triangular sets on [-1, 1], N (negative), Z (zero), P (positive), saturated
outside; the nine rules' singleton outputs ``u_F`` (rows e, columns ḟ):

| e \\ ḟ | N | Z | P |
|---|---|---|---|
| N | -1 | -0.5 | 0 |
| Z | -0.5 | 0 | 0.5 |
| P | 0 | 0.5 | 1 |

The correction pushes the input the way the occupant's sensation lags (``e``), hardest at an onset
the input also moves towards (the diagonal), and not at all where error and input rate disagree
(a release, where a push would become a false cue). Defaults: ``e_n = 0.5 m/s²``, ``ḟ_n =
2 m/s³``, ``c_max = 0.5 m/s²``.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from baselines.optimal_washout import OptimalWashout
from stewart_gym.models.nominal import STANDARD_GRAVITY
from stewart_gym.models.vestibular import REID_NAHON_1985, VestibularFilterBank, VestibularParameters
from stewart_gym.tasks.cueing_frames import CueCommand
from stewart_gym.validation import positive

#: the rule table's singleton outputs, rows e (N, Z, P), columns ḟ (N, Z, P)
RULES = np.array([[-1.0, -0.5, 0.0], [-0.5, 0.0, 0.5], [0.0, 0.5, 1.0]])


def memberships(x: float) -> np.ndarray:
    """Degrees of N, Z, P of a normalised input (triangles peaking at -1, 0, 1; saturated)."""
    x = min(1.0, max(-1.0, x))
    return np.array([max(0.0, -x), 1.0 - abs(x), max(0.0, x)])


def fuzzy_output(error: float, rate: float) -> float:
    """``u_F`` of the normalised inputs: the rules' outputs weighted by their firing degrees
    (product inference; the degrees of each input sum to 1, so no division is needed)."""
    return float(memberships(error) @ RULES @ memberships(rate))


class FuzzyWashout:
    """The optimal washout with the fuzzy compensator of the module docstring.

    Parameters
    ----------
    dt
        Control step, s.
    error_scale, rate_scale, correction
        ``e_n`` (m/s²), ``ḟ_n`` (m/s³) and ``c_max`` (m/s²).
    parameters
        The vestibular model (the optimal washout's and the compensator's).
    """

    def __init__(
        self,
        dt: float,
        error_scale: float = 0.5,
        rate_scale: float = 2.0,
        correction: float = 0.5,
        parameters: VestibularParameters = REID_NAHON_1985,
    ) -> None:
        self.dt = positive("dt", dt)
        self.error_scale = positive("error_scale", error_scale)
        self.rate_scale = positive("rate_scale", rate_scale)
        self.correction = positive("correction", correction)
        self.optimal = OptimalWashout(dt, parameters=parameters)
        self.vehicle = VestibularFilterBank(parameters, dt)
        self.simulator = VestibularFilterBank(parameters, dt)
        self.gravity = STANDARD_GRAVITY
        self.reset()

    def reset(self) -> None:
        self.optimal.reset()
        for bank in (self.vehicle, self.simulator):
            bank.reset(np.zeros(3), np.zeros(3))
        self._previous_input = np.zeros(2)
        self._positions = [np.zeros(3), np.zeros(3)]
        self._error = np.zeros(2)
        #: the last corrections (surge, sway), m/s²
        self.last_correction = np.zeros(2)

    def step(self, specific_force: ArrayLike, angular_velocity: ArrayLike) -> CueCommand:
        f = np.asarray(specific_force, dtype=float)
        w = np.asarray(angular_velocity, dtype=float)
        level = f[:2]
        rate = (level - self._previous_input) / self.dt
        self._previous_input = level.copy()
        correction = np.array(
            [
                self.correction * fuzzy_output(self._error[k] / self.error_scale, rate[k] / self.rate_scale)
                for k in range(2)
            ]
        )
        self.last_correction = correction
        corrected = f.copy()
        corrected[:2] += correction
        command = self.optimal.step(corrected, w)
        # the washout's own estimate of the sensation error, for the next step
        before, last = self._positions
        acceleration = (command.position - 2.0 * last + before) / (self.dt * self.dt)
        self._positions = [last, command.position.copy()]
        commanded = np.array(
            [
                acceleration[0] - self.gravity * command.rpy[1],
                acceleration[1] + self.gravity * command.rpy[0],
                0.0,
            ]
        )
        vehicle, _ = self.vehicle.step(f - np.array([0.0, 0.0, self.gravity]), w)
        simulator, _ = self.simulator.step(commanded, np.zeros(3))
        self._error = (vehicle - simulator)[:2]
        return command
