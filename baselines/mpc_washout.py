"""Model-predictive motion cueing: linear MPC on the vestibular and platform models, the workspace
as constraints, one quadratic program a step solved by OSQP (Stellato et al. 2020).

The field's present anchor (Dagdelen et al. 2009, *Model-based predictive motion cueing strategy
for vehicle driving simulators*, Control Eng. Practice 17(9); Khusro et al. 2020, TU Delft, for a
6-DOF driving simulator): predict the occupant's perceived specific force and angular velocity
over a horizon for the vehicle and for the simulator, and choose the platform's accelerations
that make them agree, inside the platform's limits.

Per channel group (:mod:`stewart_gym.tasks.cueing_frames`' signs, small angles):

- **surge and pitch**: platform displacement ``x``, velocity ``ẋ``, pitch ``θ``; inputs the
  acceleration ``a_x`` and the pitch rate ``q``; the head feels ``f_x = a_x - g θ`` (tilt
  coordination falls out of the optimisation) and ``ω_y = q``;
- **sway and roll**: the same with ``f_y = a_y + g φ``, ``ω_x = p``;
- **heave**: ``f_z - g = a_z``; **yaw**: ``ω_z = r``.

Each group's state adds the simulator's and the vehicle's vestibular states
(:func:`~stewart_gym.models.vestibular.otolith_state_space`,
:func:`~stewart_gym.models.vestibular.canal_state_space`); the vehicle's input is held at its
current value over the horizon (no preview: what a real-time MCA knows). The cost is
``Σ_k w_f e_f² + w_ω e_ω² + w_x x² + w_v ẋ² + w_θ θ² + w_a a² + w_q q²`` over ``horizon`` steps of
``model_dt`` (the inputs held over each), with ``e`` the perceived vehicle minus simulator; the
constraints are the displacement and angle limits (90 % of the env's workspace box) over the
horizon, the tilt rate (3 °/s, below the canal thresholds, for the tilt channels) and the
accelerations (5 m/s²). The QP is condensed (the inputs the only unknowns), its Hessian fixed, so
OSQP is set up once and each step only updates the linear term and the bounds; the first input is
applied for one control step and the internal platform model advanced with it (the command is
this model's pose: the washout is a feed-forward filter, like the classical and optimal ones).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import osqp
import scipy.sparse as sparse

from stewart_gym.models.nominal import STANDARD_GRAVITY
from stewart_gym.models.vestibular import (
    REID_NAHON_1985,
    VestibularParameters,
    canal_state_space,
    otolith_state_space,
    zoh,
)
from stewart_gym.tasks.cueing_frames import WORKSPACE_POSITION, WORKSPACE_RPY, CueCommand
from stewart_gym.validation import ConfigurationError


@dataclass(frozen=True)
class MPCWeights:
    """The cost weights (SI units squared inverse); the defaults were chosen on the braking step
    and the double lane change so that every maneuver stays in the workspace."""

    specific_force: float = 1.0
    angular_velocity: float = 10.0
    displacement: float = 2.0
    velocity: float = 1.0
    angle: float = 0.5
    acceleration: float = 0.01
    rate: float = 1.0


DEFAULT_WEIGHTS = MPCWeights()


@dataclass(frozen=True)
class MPCSettings:
    """The tunable part of :class:`MPCWashout`: the cost weights and the tilt-rate limit (rad/s)."""

    weights: MPCWeights = DEFAULT_WEIGHTS
    tilt_rate: float = math.radians(3.0)

    def keywords(self) -> dict[str, object]:
        """The :class:`MPCWashout` keywords of these settings."""
        return {"weights": self.weights, "tilt_rate": self.tilt_rate}


#: the settings found by ``python -m benchmarks.tune_mpc_washout`` (the best feasible grid point
#: on the combined perceived-motion error over the default maneuvers: 3.853 thresholds against
#: the defaults' 4.812). Both grids' best lay on their edge, at the largest tilt rate tried
#: (6 then 8 °/s, more than twice the canals' pitch threshold): the combined error prices the
#: false rotation cue of a fast tilt below the specific force it buys, so a wider search would
#: likely tilt faster still

TUNED_SETTINGS = MPCSettings(
    weights=MPCWeights(angular_velocity=5.0, displacement=0.5), tilt_rate=math.radians(8.0)
)


class _ChannelMPC:
    """One channel group's condensed MPC (see the module docstring)."""

    def __init__(
        self,
        tilt_sign: float | None,
        otolith: tuple[np.ndarray, np.ndarray, np.ndarray] | None,
        canal: tuple[np.ndarray, np.ndarray, np.ndarray] | None,
        limits: tuple[float | None, float | None],
        weights: MPCWeights,
        dt: float,
        model_dt: float,
        horizon: int,
        rate_limit: float,
        acceleration_limit: float = 5.0,
        gravity: float = STANDARD_GRAVITY,
    ) -> None:
        translation = otolith is not None
        rotation = canal is not None
        # platform states: [x, v] if translation, [angle] if rotation; inputs: [a] and/or [rate]
        n_p = (2 if translation else 0) + (1 if rotation else 0)
        n_o = otolith[0].shape[0] if otolith else 0
        n_c = canal[0].shape[0] if canal else 0
        n = n_p + 2 * (n_o + n_c)  # platform, simulator vestibular, vehicle vestibular
        m = (1 if translation else 0) + (1 if rotation else 0)
        A = np.zeros((n, n))
        B = np.zeros((n, m))  # the simulator inputs
        E = np.zeros((n, m))  # the vehicle's inputs (its specific force, its rate), held
        col = 0
        i_x = i_v = i_th = None
        if translation:
            i_x, i_v = 0, 1
            A[i_x, i_v] = 1.0
            B[i_v, col] = 1.0
            col += 1
        if rotation:
            i_th = 2 if translation else 0
            B[i_th, col] = 1.0
        # vestibular blocks: simulator otolith, simulator canal, vehicle otolith, vehicle canal
        start = n_p
        self._sim_o = slice(start, start + n_o)
        self._sim_c = slice(start + n_o, start + n_o + n_c)
        self._veh_o = slice(start + n_o + n_c, start + 2 * n_o + n_c)
        self._veh_c = slice(start + 2 * n_o + n_c, n)
        C_err = []
        if translation:
            a_o, b_o, c_o = otolith  # type: ignore[misc]
            A[self._sim_o, self._sim_o] = a_o
            A[self._veh_o, self._veh_o] = a_o
            # simulator's felt specific force: a + tilt_sign g θ
            B[self._sim_o, 0:1] += b_o
            if rotation and tilt_sign is not None:
                A[self._sim_o, i_th] += (b_o * tilt_sign * gravity).ravel()
            E[self._veh_o, 0:1] = b_o
            row = np.zeros(n)
            row[self._veh_o] = c_o.ravel()
            row[self._sim_o] = -c_o.ravel()
            C_err.append(math.sqrt(weights.specific_force) * row)
        if rotation:
            a_c, b_c, c_c = canal  # type: ignore[misc]
            A[self._sim_c, self._sim_c] = a_c
            A[self._veh_c, self._veh_c] = a_c
            B[self._sim_c, m - 1 : m] += b_c
            E[self._veh_c, m - 1 : m] = b_c
            row = np.zeros(n)
            row[self._veh_c] = c_c.ravel()
            row[self._sim_c] = -c_c.ravel()
            C_err.append(math.sqrt(weights.angular_velocity) * row)
        penalty = []
        if translation:
            for index, w in ((i_x, weights.displacement), (i_v, weights.velocity)):
                row = np.zeros(n)
                row[index] = math.sqrt(w)
                penalty.append(row)
        if rotation:
            row = np.zeros(n)
            row[i_th] = math.sqrt(weights.angle)
            penalty.append(row)
        Q_rows = np.array(C_err + penalty)
        # the model over one model step and over one control step
        Ad, Bd_full = zoh(A, np.hstack((B, E)), model_dt)
        Bd, Ed = Bd_full[:, :m], Bd_full[:, m:]
        self._A_ctrl, Bc = zoh(A, np.hstack((B, E)), dt)
        self._B_ctrl, self._E_ctrl = Bc[:, :m], Bc[:, m:]
        N = horizon
        # condensed predictions: x_k = Φ_k x0 + Σ Γ_kj u_j + Ψ_k w
        Phi = np.zeros((N, n, n))
        Gam = np.zeros((N, n, N * m))
        Psi = np.zeros((N, n, m))
        power, psi = np.eye(n), np.zeros((n, m))
        for k in range(N):
            power = Ad @ power
            psi = Ad @ psi + Ed
            Phi[k], Psi[k] = power, psi
            for j in range(k + 1):
                Gam[k][:, j * m : (j + 1) * m] = np.linalg.matrix_power(Ad, k - j) @ Bd
        self._Phi, self._Gam, self._Psi = Phi, Gam, Psi
        input_weights = np.array(
            ([weights.acceleration] if translation else []) + ([weights.rate] if rotation else [])
        )
        H = np.zeros((N * m, N * m))
        for k in range(N):
            G = Q_rows @ Gam[k]
            H += G.T @ G
        H += np.diag(np.tile(input_weights, N))
        self._Q_rows = Q_rows
        # constraints: inputs (acceleration, rate) and the platform's displacement and angle
        rows, low, high = [np.eye(N * m)], [], []
        input_limits = ([acceleration_limit] if translation else []) + ([rate_limit] if rotation else [])
        low.append(-np.tile(input_limits, N))
        high.append(np.tile(input_limits, N))
        self._state_rows: list[tuple[int, float]] = []
        displacement_limit, angle_limit = limits
        if translation and displacement_limit is not None:
            self._state_rows.append((i_x, displacement_limit))  # type: ignore[arg-type]
        if rotation and angle_limit is not None:
            self._state_rows.append((i_th, angle_limit))  # type: ignore[arg-type]
        for index, _ in self._state_rows:
            rows.append(np.array([Gam[k][index] for k in range(N)]))
        self._G = np.vstack(rows)
        self._n, self._m, self._N = n, m, N
        self._input_low, self._input_high = low[0], high[0]
        self._solver = osqp.OSQP()
        self._free_x = [Phi[:, index, :] for index, _ in self._state_rows]
        self._free_w = [Psi[:, index, :] for index, _ in self._state_rows]
        lower, upper = self._bounds(np.zeros(n), np.zeros(m))
        self._solver.setup(
            P=sparse.csc_matrix(np.triu(H)),
            q=np.zeros(N * m),
            A=sparse.csc_matrix(self._G),
            l=lower,
            u=upper,
            verbose=False,
            eps_abs=1e-5,
            eps_rel=1e-5,
            max_iter=400,
            polishing=False,
            warm_starting=True,
        )
        self._indices = (i_x, i_v, i_th)
        # the linear term and the free response of the constrained states are linear in (x0, w):
        # precomputed so that a step is a few small matrix products and one OSQP solve
        self._q_x = sum(((Q_rows @ Gam[k]).T @ (Q_rows @ Phi[k]) for k in range(N)), np.zeros((N * m, n)))
        self._q_w = sum(((Q_rows @ Gam[k]).T @ (Q_rows @ Psi[k]) for k in range(N)), np.zeros((N * m, m)))
        self._free_x = [Phi[:, index, :] for index, _ in self._state_rows]
        self._free_w = [Psi[:, index, :] for index, _ in self._state_rows]
        self.state = np.zeros(n)

    def _bounds(self, x0: np.ndarray, w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        low, high = [self._input_low], [self._input_high]
        for (_, limit), fx, fw in zip(self._state_rows, self._free_x, self._free_w, strict=True):
            free = fx @ x0 + fw @ w
            low.append(-limit - free)
            high.append(limit - free)
        return np.concatenate(low), np.concatenate(high)

    def reset(self) -> None:
        self.state = np.zeros(self._n)
        self._solver.warm_start(x=np.zeros(self._N * self._m))

    def step(self, vehicle_input: np.ndarray) -> np.ndarray:
        """Solve with the vehicle's ``vehicle_input`` held; apply the first input for one control
        step; return the platform states ``(x, v, angle)`` (None where the group has none)."""
        x0, w = self.state, np.asarray(vehicle_input, dtype=float)
        q = self._q_x @ x0 + self._q_w @ w
        lower, upper = self._bounds(x0, w)
        self._solver.update(q=q, l=lower, u=upper)
        result = self._solver.solve(raise_error=False)
        solution = result.x
        if solution is None or not np.all(np.isfinite(solution)):
            solution = np.zeros(self._N * self._m)
        u0 = np.clip(solution[: self._m], self._input_low[: self._m], self._input_high[: self._m])
        self.state = self._A_ctrl @ x0 + self._B_ctrl @ u0 + self._E_ctrl @ w
        return self.state


class MPCWashout:
    """Model-predictive washout (see the module docstring).

    Parameters
    ----------
    dt
        Control step, s.
    model_dt, horizon
        The prediction step (s) and the number of steps (default 0.1 s, 20: a 2 s horizon).
    weights
        The cost weights.
    tilt_rate
        Tilt-rate limit, rad/s (default 3 °/s).
    parameters
        The vestibular model (default Table 2.1).
    """

    def __init__(
        self,
        dt: float = 0.01,
        model_dt: float = 0.1,
        horizon: int = 20,
        weights: MPCWeights | None = None,
        tilt_rate: float = math.radians(3.0),
        parameters: VestibularParameters = REID_NAHON_1985,
    ) -> None:
        if not (horizon >= 1 and model_dt > 0.0 and dt > 0.0):
            raise ConfigurationError(
                f"horizon must be >= 1 and the steps positive, got {horizon}, {model_dt}, {dt}"
            )
        w = weights or MPCWeights()

        def abc(system: object) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
            return np.asarray(system.A), np.asarray(system.B), np.asarray(system.C)  # type: ignore[attr-defined]

        box_x, box_r = 0.9 * WORKSPACE_POSITION, 0.9 * WORKSPACE_RPY
        # group: (tilt sign, otolith axis, canal axis, displacement limit, angle limit, rate limit)
        layout = {
            "surge_pitch": (-1.0, 0, 1, box_x[0], box_r[1], tilt_rate),
            "sway_roll": (1.0, 1, 0, box_x[1], box_r[0], tilt_rate),
            "heave": (None, 2, None, box_x[2], None, 0.0),
            "yaw": (None, None, 2, None, box_r[2], math.radians(20.0)),
        }
        self.groups = {
            name: _ChannelMPC(
                sign,
                None if otolith is None else abc(otolith_state_space(parameters, otolith)),
                None if canal is None else abc(canal_state_space(parameters, canal)),
                (displacement, angle),
                w,
                dt,
                model_dt,
                horizon,
                rate,
            )
            for name, (sign, otolith, canal, displacement, angle, rate) in layout.items()
        }
        self.gravity = STANDARD_GRAVITY

    def reset(self) -> None:
        for group in self.groups.values():
            group.reset()

    def step(self, specific_force: np.ndarray, angular_velocity: np.ndarray) -> CueCommand:
        f = np.asarray(specific_force, dtype=float) - np.array([0.0, 0.0, self.gravity])
        w = np.asarray(angular_velocity, dtype=float)
        surge = self.groups["surge_pitch"].step(np.array([f[0], w[1]]))
        sway = self.groups["sway_roll"].step(np.array([f[1], w[0]]))
        heave = self.groups["heave"].step(np.array([f[2]]))
        yaw = self.groups["yaw"].step(np.array([w[2]]))
        position = np.array([surge[0], sway[0], heave[0]])
        rpy = np.array([sway[2], surge[2], yaw[0]])
        return CueCommand(position, rpy)
