"""Decentralized force-feedback isolators of seed 003 §5.3: passive, IFF and PID force feedback.

Sign and unit convention (the one that reproduces the paper's described effects): each leg's
sensor reads ``y_i``, the force the leg puts on the payload along the leg (N, compression
positive); each actuator applies ``u_i`` (N, extension positive); every leg runs the same filter
``u_i = H(s) y_i`` with

    H(s) = (s / (s + ω_h))² · (P + I / s + D s / (τ s + 1)),

``P`` dimensionless (N/N), ``I`` in 1/s, ``D`` in milliseconds (N per N/ms; the paper's D = -2 read
as -2 ms: as -2 s the loop is unstable in this model), ``τ`` = 1 ms the derivative's roll-off and
``ω_h`` = 2π·1 Hz a second-order high-pass (zero gain at DC) that removes the static preload
(gravity) and sensor offsets, so the integrator cannot drift. The sensed force includes the
actuator's own force, an algebraic loop that a sampled controller (one control step of delay)
cannot close for ``|H| > 1`` at high frequency; so the policy subtracts the force it commanded,
``ŷ = y - u`` (the spring and damper force), and applies the equivalent ``G = H / (1 - H)`` to it,
which closes the same loop as ``u = H y`` in continuous time. With legs ``y = -(k + c s) δ + u``
the loop gives ``y = -(k + c s) δ / (1 - H)``: negative ``I`` is integral force feedback (each mode
``s² + g s + ω²``, ``g = -I``), ``P`` in (0, 1) stiffens the legs (isolation region up), negative
``P`` softens them (natural frequency down). The filter is discretized with Tustin's method at the
control step.
"""

from __future__ import annotations

import math
from typing import Any

import control
import gymnasium as gym
import numpy as np

from baselines.policy import BaselinePolicy
from stewart_gym.models.isolator import IsolatorModel
from stewart_gym.validation import ConfigurationError

HIGH_PASS_HZ = 1.0
DERIVATIVE_TAU = 1.0e-3


def force_feedback_tf(
    p: float = 0.0,
    i: float = 0.0,
    d_ms: float = 0.0,
    high_pass_hz: float = HIGH_PASS_HZ,
    tau: float = DERIVATIVE_TAU,
) -> control.TransferFunction:
    """``H(s)`` of the module docstring as a python-control transfer function.

    Parameters
    ----------
    p, i, d_ms : float
        Proportional (N/N), integral (1/s) and derivative (ms) gains.
    high_pass_hz : float
        Corner of the preload-removing high-pass, Hz (> 0).
    tau : float
        Time constant of the derivative's first-order roll-off, s (> 0).

    Returns
    -------
    control.TransferFunction
    """
    for name, value in (("p", p), ("i", i), ("d_ms", d_ms)):
        if not math.isfinite(value):
            raise ConfigurationError(f"{name} must be finite, got {value}")
    if not (math.isfinite(high_pass_hz) and high_pass_hz > 0):
        raise ConfigurationError(f"high_pass_hz must be > 0, got {high_pass_hz}")
    if not (math.isfinite(tau) and tau > 0):
        raise ConfigurationError(f"tau must be > 0, got {tau}")
    s = control.tf("s")
    wh = 2.0 * math.pi * high_pass_hz
    # (P + I/s + D s/(tau s + 1)) * (s/(s + wh))^2, written without the cancelling s
    inner = p * s + i + 1e-3 * d_ms * s * s / (tau * s + 1)
    return control.minreal(inner * s / (s + wh) ** 2, verbose=False)


class DecentralizedForceFeedback(BaselinePolicy):
    """The same discrete filter ``H(z)`` from each leg's force sensor to its actuator.

    Parameters
    ----------
    env
        The env to drive: an isolator (``IsolatorModel``) observing its leg forces.
    p, i, d_ms
        Proportional (-), integral (1/s) and derivative (ms) gains of ``H`` (default 0).
    """

    name = "force_feedback"
    model_types = (IsolatorModel,)
    observation_blocks = ("leg_forces",)

    def __init__(self, env: gym.Env, p: float = 0.0, i: float = 0.0, d_ms: float = 0.0) -> None:
        super().__init__(env)
        self.gains = (float(p), float(i), float(d_ms))
        self.tf = force_feedback_tf(p, i, d_ms)
        passive_tf = control.minreal(control.feedback(self.tf, 1, sign=1), verbose=False)  # H / (1 - H)
        discrete = control.ss(control.c2d(passive_tf, self.dt, method="tustin"))
        self._A, self._B = np.asarray(discrete.A), np.asarray(discrete.B)[:, 0]
        self._C, self._D = np.asarray(discrete.C)[0], float(np.asarray(discrete.D)[0, 0])
        self._force_limit = float(self.model.force_limit)
        self._slice = self.observation_layout["leg_forces"]

    def initial_memory(self) -> dict[str, Any]:
        return {"state": None, "force": np.zeros(6)}

    def act(self, observation: np.ndarray, memory: dict[str, Any]) -> np.ndarray:
        y = observation[self._slice].astype(float) - memory["force"]
        state = memory["state"]
        if state is None:  # start at the steady state of the first reading (no preload kick)
            n = self._A.shape[0]
            state = np.linalg.solve(np.eye(n) - self._A, np.outer(self._B, y)) if n else np.zeros((0, 6))
        u = np.clip(self._C @ state + self._D * y, -self._force_limit, self._force_limit)
        memory["state"] = self._A @ state + np.outer(self._B, y)
        memory["force"] = u
        return u / self._force_limit


class PassiveIsolator(BaselinePolicy):
    """No actuation: the springs and structural damping alone (seed 003 §5.1).

    Parameters
    ----------
    env
        The env to drive: an isolator (``IsolatorModel``).
    """

    name = "passive"
    model_types = (IsolatorModel,)

    def initial_memory(self) -> dict[str, Any]:
        return {}

    def act(self, observation: np.ndarray, memory: dict[str, Any]) -> np.ndarray:
        return np.zeros(self.action_shape)


class IntegralForceFeedback(DecentralizedForceFeedback):
    """Decentralized IFF with one gain for all legs (seed 003 §5.3.1): ``u = (I/(s + ω_h)) y``.

    Parameters
    ----------
    env
        The env to drive: an isolator (``IsolatorModel``) observing its leg forces.
    gain
        ``I = -gain``, 1/s (default 200, the paper's I).
    """

    name = "iff"

    def __init__(self, env: gym.Env, gain: float = 200.0) -> None:
        if not (math.isfinite(gain) and gain >= 0):
            raise ConfigurationError(f"gain must be finite and >= 0, got {gain}")
        super().__init__(env, i=-float(gain))


class PIDForceFeedback(DecentralizedForceFeedback):
    """Decentralized PID force feedback (seed 003 §5.3.3), in the convention of the module
    docstring.

    Parameters
    ----------
    env
        The env to drive: an isolator (``IsolatorModel``) observing its leg forces.
    p, i, d_ms
        Proportional (-), integral (1/s) and derivative (ms) gains; default the paper's
        P = -2.5, I = -200, D = -2.
    """

    name = "pid_force"

    def __init__(self, env: gym.Env, p: float = -2.5, i: float = -200.0, d_ms: float = -2.0) -> None:
        super().__init__(env, p=p, i=i, d_ms=d_ms)
