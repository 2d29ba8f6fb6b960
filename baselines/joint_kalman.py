"""Per-joint steady-state Kalman filter for a feedback-linearized arm (seed 004 Eqs. 28-35).

Under computed torque each joint is a double integrator driven by the commanded acceleration, so
the error system of seed 004 Eq. (28) splits into six 2-state systems. The filter is designed in
discrete time at the control period with python-control's ``dlqe``: state ``x = [q, q̇]``,
``x[n+1] = A x[n] + B a[n] + G w[n]`` with ``A = [[1, dt], [0, 1]]``, ``B = G = [dt²/2, dt]`` (the
process noise ``w`` is an acceleration disturbance: model error, unmeasured loads), and measurements
``y = C x + v`` with ``C = I`` (angles and rates, seed 004's C = I) or ``C = [1, 0]`` (encoders only).
"""

from __future__ import annotations

from dataclasses import dataclass

import control
import numpy as np

from stewart_gym.validation import ConfigurationError


@dataclass(frozen=True)
class JointKalmanDesign:
    """Steady-state gains of the six joint filters.

    Attributes
    ----------
    gains : ndarray, shape (6, 2, m)
        Measurement-update gains K (current-estimate form), m = 2 (angle and rate) or 1 (angle).
    predictor_gains : ndarray, shape (6, 2, m)
        ``dlqe``'s predictor gains L = A K.
    covariances : ndarray, shape (6, 2, 2)
        Steady-state a-priori error covariances P.
    poles : ndarray, shape (6, 2)
        Estimator poles, eigenvalues of A - L C (inside the unit circle).
    A, B, C : ndarray
        The per-joint model.
    """

    gains: np.ndarray
    predictor_gains: np.ndarray
    covariances: np.ndarray
    poles: np.ndarray
    A: np.ndarray
    B: np.ndarray
    C: np.ndarray


def design_joint_kalman(
    dt: float,
    acceleration_noise: float | np.ndarray,
    position_noise: float | np.ndarray,
    velocity_noise: float | np.ndarray | None,
) -> JointKalmanDesign:
    """Design the six per-joint steady-state Kalman filters with ``control.dlqe``.

    Parameters
    ----------
    dt : float
        Sampling period, s.
    acceleration_noise : float or array of 6
        Standard deviation of the acceleration disturbance per sample, rad/s².
    position_noise : float or array of 6
        Angle measurement noise standard deviation, rad.
    velocity_noise : float, array of 6 or None
        Rate measurement noise standard deviation, rad/s; None when only angles are measured.

    Returns
    -------
    JointKalmanDesign

    Raises
    ------
    ValueError
        If a period or noise level is not positive and finite.
    """
    if not (np.isfinite(dt) and dt > 0):
        raise ConfigurationError(f"dt must be > 0 s, got {dt}")
    levels = {"acceleration_noise": acceleration_noise, "position_noise": position_noise}
    if velocity_noise is not None:
        levels["velocity_noise"] = velocity_noise
    arrays = {}
    for name, value in levels.items():
        array = np.broadcast_to(np.asarray(value, dtype=float), (6,))
        if not (np.all(np.isfinite(array)) and np.all(array > 0)):
            raise ConfigurationError(f"{name} must be > 0 and finite, got {value!r}")
        arrays[name] = array
    A = np.array([[1.0, dt], [0.0, 1.0]])
    B = np.array([[0.5 * dt * dt], [dt]])
    C = np.eye(2) if velocity_noise is not None else np.array([[1.0, 0.0]])
    m = C.shape[0]
    gains, predictors, covariances, poles = (np.empty((6, 2, m)), np.empty((6, 2, m)), np.empty((6, 2, 2)),
                                             np.empty((6, 2), dtype=complex))  # fmt: skip
    for j in range(6):
        noise = [arrays["position_noise"][j] ** 2]
        if velocity_noise is not None:
            noise.append(arrays["velocity_noise"][j] ** 2)
        RN = np.diag(noise)
        QN = np.array([[arrays["acceleration_noise"][j] ** 2]])
        L, P, E = control.dlqe(A, B, C, QN, RN)
        L, P = np.asarray(L), np.asarray(P)
        gains[j] = P @ C.T @ np.linalg.inv(C @ P @ C.T + RN)
        predictors[j], covariances[j], poles[j] = L, P, np.asarray(E)
    return JointKalmanDesign(
        gains, predictors, covariances, poles.real if np.all(poles.imag == 0) else poles, A, B, C
    )


class JointKalmanFilter:
    """Runs a :class:`JointKalmanDesign` on the six joints: ``update(y, a)`` after each measurement."""

    def __init__(self, design: JointKalmanDesign) -> None:
        self.design = design
        self.q = np.zeros(6)
        self.qd = np.zeros(6)
        self.started = False

    def reset(self) -> None:
        self.started = False

    def update(self, q_meas: np.ndarray, qd_meas: np.ndarray | None, acceleration: np.ndarray) -> None:
        """Predict with the acceleration applied since the last call, then correct with the
        measurement (the first call takes the measurement as the estimate)."""
        if not self.started:
            self.q = np.array(q_meas, dtype=float)
            self.qd = np.zeros(6) if qd_meas is None else np.array(qd_meas, dtype=float)
            self.started = True
            return
        dt = self.design.A[0, 1]
        q_pred = self.q + dt * self.qd + 0.5 * dt * dt * acceleration
        qd_pred = self.qd + dt * acceleration
        K = self.design.gains
        r_q = q_meas - q_pred
        if qd_meas is None:
            self.q = q_pred + K[:, 0, 0] * r_q
            self.qd = qd_pred + K[:, 1, 0] * r_q
        else:
            r_v = qd_meas - qd_pred
            self.q = q_pred + K[:, 0, 0] * r_q + K[:, 0, 1] * r_v
            self.qd = qd_pred + K[:, 1, 0] * r_q + K[:, 1, 1] * r_v
