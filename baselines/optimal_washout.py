"""Optimal washout (Sivan, Ish-Shalom & Huang 1982, IEEE T-SMC 12(6)) run step by step.

The four channel filters of :mod:`baselines.optimal_washout_design` are designed once, stacked
block-diagonally and discretised exactly (zero-order hold on the vehicle signals, one
matrix-vector product per step). Their states include the platform's displacement ``p`` (the
double integral of the simulator acceleration) and its angles (the integral of the simulator
angular velocity, tilt coordination and rotational channel in one), which are the
:class:`~stewart_gym.tasks.cueing_frames.CueCommand`.

Default weights (:data:`DEFAULT_WEIGHTS`), chosen by hand on two maneuvers (a 1 m/s² surge for
4 s, a 3 m/s² braking for 2 s; ``tests/test_optimal_washout.py``): surge/sway ``Q = (10, 100)``
on the (m/s², rad/s) sensation errors, ``R_d = (0.3, 3, 1, 200)`` on ``(∫p, p, v, tilt)``,
``R = (0.1, 30)`` on (acceleration, angular velocity), shaping-filter bandwidth 0.2 rad/s. The
large tilt weight keeps the braking tilt at 12.1° (< 15°) and gives a sustained 1 m/s² a steady
nose-up tilt of 2.96° (0.0517 rad, half the full tilt coordination ``asin(1/g₀)``); peak
displacements are 40 mm (surge) and 177 mm (braking). The linear design has no tilt-rate limit:
the tilt rate peaks at 13 °/s on the 1 m/s² surge (it is penalised only as perceived pitch rate),
above the ≈3 °/s perception-based limit used for classical tilt coordination.

Heave (``Q = 10``, ``R_d = (1, 10, 3)``, ``R = 0.1``) peaks at 88 mm on a 1 m/s², 4 s step
(limit 100 mm); yaw (``Q = 100``, ``R_d = (1, 10)``, ``R = 30``) is strongly washed: a 10 °/s,
4 s yaw rate gives at most 2.2° of platform yaw. Both were checked, not tuned.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg
from numpy.typing import ArrayLike, NDArray

from baselines.optimal_washout_design import CHANNELS, ChannelDesign, ChannelWeights, design_channel
from stewart_gym.models.nominal import STANDARD_GRAVITY
from stewart_gym.models.vestibular import REID_NAHON_1985, VestibularParameters, zoh
from stewart_gym.tasks.cueing_frames import CueCommand
from stewart_gym.validation import ConfigurationError, positive

FloatArray = NDArray[np.float64]

_TILT = ChannelWeights(
    error=(10.0, 100.0), platform=(0.3, 3.0, 1.0, 200.0), effort=(0.1, 30.0), noise_bandwidth=0.2
)
#: weights per channel (see the module docstring for how they were chosen)
DEFAULT_WEIGHTS: dict[str, ChannelWeights] = {
    "surge_pitch": _TILT,
    "sway_roll": _TILT,
    "heave": ChannelWeights(error=(10.0,), platform=(1.0, 10.0, 3.0), effort=(0.1,), noise_bandwidth=0.2),
    "yaw": ChannelWeights(error=(100.0,), platform=(1.0, 10.0), effort=(30.0,), noise_bandwidth=0.2),
}

#: which vehicle signal (index into ``[f_x, f_y, f_z - g₀, ω_x, ω_y, ω_z]``) feeds each channel input
_INPUTS = {"surge_pitch": (0, 4), "sway_roll": (1, 3), "heave": (2,), "yaw": (5,)}
#: which command entry (index into ``[p_x, p_y, p_z, roll, pitch, yaw]``) each channel's position/angle is
_POSITION_OUT = {"surge_pitch": 0, "sway_roll": 1, "heave": 2}
_ANGLE_OUT = {"surge_pitch": 4, "sway_roll": 3, "yaw": 5}


class OptimalWashout:
    """Sivan's optimal washout, all six degrees of freedom, as a discrete filter.

    Parameters
    ----------
    dt : float
        Step, s.
    weights : dict of str to ChannelWeights, optional
        Per-channel weights replacing :data:`DEFAULT_WEIGHTS` entries.
    parameters : VestibularParameters
        The vestibular model the design uses.
    gravity : float
        ``g₀``, m/s²; heave's input is ``f_z - g₀``.
    """

    def __init__(
        self,
        dt: float,
        weights: dict[str, ChannelWeights] | None = None,
        parameters: VestibularParameters = REID_NAHON_1985,
        gravity: float = STANDARD_GRAVITY,
    ) -> None:
        self.dt = positive("dt", dt)
        self.gravity = positive("gravity", gravity)
        unknown = set(weights or {}) - set(CHANNELS)
        if unknown:
            raise ConfigurationError(f"unknown washout channels {sorted(unknown)}; known: {sorted(CHANNELS)}")
        self.weights = {**DEFAULT_WEIGHTS, **(weights or {})}
        self.designs: dict[str, ChannelDesign] = {
            name: design_channel(name, self.weights[name], parameters, gravity) for name in CHANNELS
        }
        a_blocks: list[FloatArray] = []
        b_blocks: list[FloatArray] = []
        c_rows: list[tuple[int, FloatArray]] = []
        for name, design in self.designs.items():
            w = design.filter
            b = np.zeros((w.nstates, 6))
            b[:, list(_INPUTS[name])] = np.asarray(w.B)
            a_blocks.append(np.asarray(w.A))
            b_blocks.append(b)
            c = np.asarray(w.C)
            for out, index in ((_POSITION_OUT, "position"), (_ANGLE_OUT, "angle")):
                if name in out:
                    row = np.zeros((6, w.nstates))
                    row[out[name]] = c[design.output_names.index(index)]
                    c_rows.append((len(a_blocks) - 1, row))
        a = scipy.linalg.block_diag(*a_blocks)
        self._a, self._b = zoh(a, np.vstack(b_blocks), self.dt)
        sizes = [blk.shape[0] for blk in a_blocks]
        offsets = np.concatenate([[0], np.cumsum(sizes)])
        self._c = np.zeros((6, a.shape[0]))
        for block, row in c_rows:
            self._c[:, offsets[block] : offsets[block + 1]] += row
        self._x = np.zeros(a.shape[0])

    @property
    def n_states(self) -> int:
        """Number of filter states (all channels)."""
        return int(self._x.shape[0])

    def reset(self) -> None:
        """Back to neutral, the vehicle at rest."""
        self._x[:] = 0.0

    def step(self, specific_force: ArrayLike, angular_velocity: ArrayLike) -> CueCommand:
        """Advance one step with the vehicle's specific force (3,) (m/s², rest ``(0, 0, g₀)``) and
        angular velocity (3,) (rad/s), head frame; return the platform command at the end of the step."""
        f = np.asarray(specific_force, dtype=float)
        w = np.asarray(angular_velocity, dtype=float)
        if f.shape != (3,) or w.shape != (3,):
            raise ConfigurationError(
                f"specific_force and angular_velocity must have shape (3,), got {f.shape}, {w.shape}"
            )
        u = np.array([f[0], f[1], f[2] - self.gravity, w[0], w[1], w[2]])
        self._x = self._a @ self._x + self._b @ u
        y = self._c @ self._x
        return CueCommand(position=y[:3], rpy=y[3:])

    @property
    def state(self) -> FloatArray:
        """A copy of the filter state."""
        return self._x.copy()

    def set_state(self, state: ArrayLike) -> None:
        """Restore a state from :attr:`state`."""
        x = np.asarray(state, dtype=float)
        if x.shape != self._x.shape:
            raise ConfigurationError(f"state must have shape {self._x.shape}, got {x.shape}")
        self._x = x.copy()
