"""A torque- and speed-limited rotary servo, in torque mode or with its own position loop.

Default motor: TowerPro MG996R at 6 V, the servo of most desk-size Stewart-platform builds.
Datasheet: stall torque 11 kgf·cm = 1.079 N m, operating speed 0.14 s/60° = 7.48 rad/s (no load).
The DC motor behind the gears has the linear torque–speed line of a voltage-limited motor,
``τ = τ_s (V/V_max) - k_e ω`` with ``k_e = τ_s / ω_0``; its current limit caps ``|τ| ≤ τ_s``.

- ``torque`` mode (a smart servo in current mode): the command asks for ``u τ_s``; the motor
  delivers it clipped into the envelope the supply voltage allows at the present speed,
  ``[-τ_s - k_e ω, τ_s - k_e ω] ∩ [-τ_s, τ_s]``, so the arm cannot be driven past ``ω_0``.
- ``angle`` mode (a hobby servo): the command is an angle target ``θ* = u θ_max``; the servo's own
  proportional loop sets the PWM duty ``V/V_max = clip(k_p (θ* - θ), -1, 1)``, and the motor law
  above gives the torque (back-EMF damps the loop).

This is a :class:`~stewart_gym.actuators.base.LegActuator` in joint space: "leg lengths and rates"
are the servo angles and rates, and "forces" are the servo torques (N m).
"""

from __future__ import annotations

import numpy as np

from stewart_gym.actuators.base import FloatArray, LegActuator
from stewart_gym.models.servo_spec import ServoSpec
from stewart_gym.validation import one_of

ACTION_MODES: tuple[str, ...] = ("torque", "angle")
__all__ = ["ACTION_MODES", "ServoActuator", "ServoSpec"]


class ServoActuator(LegActuator):
    """Six identical servos; see the module docstring for the two modes."""

    needs_leg_state = True

    def __init__(self, spec: ServoSpec, mode: str = "torque") -> None:
        one_of("action_mode", mode, ACTION_MODES)
        self.spec = spec
        self.mode = mode
        self.force_limit = spec.stall_torque
        self._command = np.zeros(6)

    def reset(self, initial_force: FloatArray | None = None) -> None:
        self._command = np.zeros(6)

    def set_command(self, command: FloatArray) -> None:
        u = np.asarray(command, dtype=float)
        if self.mode == "torque":
            self._command = u * self.spec.stall_torque
        else:
            self._command = u * self.spec.angle_range

    def step(self, dt: float, leg_lengths: FloatArray, leg_rates: FloatArray) -> FloatArray:
        """Servo torques (N m) at angles ``leg_lengths`` (rad) and rates ``leg_rates`` (rad/s)."""
        spec = self.spec
        stall = spec.stall_torque
        emf = spec.back_emf * leg_rates
        # minimum(maximum(.)) is np.clip's arithmetic without its per-call dispatch (10 calls a step)
        lower, upper = np.maximum, np.minimum
        if self.mode == "torque":
            return upper(lower(upper(lower(self._command, -stall - emf), stall - emf), -stall), stall)
        duty = upper(lower(spec.position_gain * (self._command - leg_lengths), -1.0), 1.0)
        return upper(lower(stall * duty - emf, -stall), stall)

    def hold_command(self, torques: FloatArray, angles: FloatArray) -> FloatArray:
        """Normalised command that holds still with static torques ``torques`` at ``angles``."""
        if self.mode == "torque":
            return np.asarray(torques, dtype=float) / self.spec.stall_torque
        # the P loop needs an error of torque / (τ_s k_p) to make the static torque
        offset = np.asarray(torques, dtype=float) / (self.spec.stall_torque * self.spec.position_gain)
        return (np.asarray(angles, dtype=float) + offset) / self.spec.angle_range

    def get_state(self) -> FloatArray:
        return self._command.copy()

    def set_state(self, state: FloatArray) -> None:
        self._command = np.asarray(state, dtype=float).copy()
