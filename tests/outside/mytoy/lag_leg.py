"""An env built outside stewart_gym from its public parts, the proof of the README's "Adding an env".

``StewartLagLeg-v0`` is StewartPosture-v0's platform, simulator, pose-tracking task and scenarios
with another force leg: a first-order lag declared here, Euler-integrated at the physics rate
(``f += dt/τ (F_max u - f)``). The leg publishes its lagged forces as a state block, which the
env's :class:`~stewart_gym.envs.platform_parts.Leg` names, so that it ends the observation and
``info``; a learner reads it by the block's own scale with no code in ``agents/``. The env is the
actuator, the one hook that returns its leg, and a registration line.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import numpy as np
from gymnasium.utils import EzPickle

from stewart_gym.actuators.base import FloatArray, LegActuator
from stewart_gym.actuators.blocks import StateBlock
from stewart_gym.envs.keywords import typed_keywords
from stewart_gym.envs.platform_parts import Leg
from stewart_gym.envs.stewart_posture import StewartPostureEnv
from stewart_gym.models.platform_model import StewartPlatformModel
from stewart_gym.validation import positive


class LagLeg(LegActuator):
    """Six force legs behind a first-order lag of time constant ``time_constant`` (s)."""

    def __init__(self, force_limit: float, time_constant: float) -> None:
        self.force_limit = positive("force_limit", force_limit)
        self.time_constant = positive("leg_lag", time_constant)
        self._target, self._force = np.zeros(6), np.zeros(6)

    @property
    def state_blocks(self) -> tuple[StateBlock, ...]:
        return (
            StateBlock(
                "lagged_leg_forces",
                6,
                "N",
                2.0 * self.force_limit,
                False,
                1000.0,
                0.0,
                "forces behind the lag",
            ),
        )

    def published_state(self) -> dict[str, FloatArray]:
        return {"lagged_leg_forces": self._force.copy()}

    def reset(self, initial_force: FloatArray | None = None) -> None:
        self._force = np.zeros(6) if initial_force is None else np.array(initial_force, dtype=float)
        self._target = self._force.copy()

    def set_command(self, command: FloatArray) -> None:
        self._target = self.force_limit * np.asarray(command, dtype=float)

    def step(self, dt: float, leg_lengths: FloatArray, leg_rates: FloatArray) -> FloatArray:
        self._force = self._force + (dt / self.time_constant) * (self._target - self._force)
        return self._force

    def get_state(self) -> FloatArray:
        return np.concatenate((self._target, self._force))

    def set_state(self, state: FloatArray) -> None:
        self._target, self._force = np.array(state[:6], dtype=float), np.array(state[6:], dtype=float)


class StewartLagLegEnv(StewartPostureEnv):
    """StewartPosture-v0 with :class:`LagLeg` legs of lag ``leg_lag`` (s, default 5 ms). Episodes
    start with the legs settled at the static forces of the initial pose; the rest is
    StewartPosture-v0's documentation.

    ## Version History
    - v0: first release (5 ms legs).
    """

    info_keys = (*StewartPostureEnv.info_keys, "lagged_leg_forces")
    #: its own info key, beside the shared vocabulary (the contract suite lets an outside env add it)
    card = replace(
        StewartPostureEnv.card, info_keys={"lagged_leg_forces": ("N", "each leg's force behind the lag")}
    )

    @typed_keywords
    def __init__(self, leg_lag: float = 0.005, **kwargs: Any) -> None:
        self.leg_lag = positive("leg_lag", leg_lag)
        super().__init__(**kwargs)
        EzPickle.__init__(self, leg_lag=leg_lag, **kwargs)

    def _leg(self, model: StewartPlatformModel, time_constant: float) -> Leg:
        actuator = LagLeg(model.force_limit, self.leg_lag)
        return Leg(actuator, model, ("lagged_leg_forces",), starts_loaded=True)
