"""Seed 001's nonlinear observer (§3.1, Eq. 3.6): pose and twist of a U-P-S platform from its
six leg lengths alone, as forward kinematics without Newton iterations.

The state is ``x = (p, R, v, ω)``: platform position and body-to-world rotation, and the world
velocity and angular velocity (seed 001 writes ``x = [q; q̇]`` with Euler angles; the rotation is
kept on SO(3) here, and the tangent coordinates ``(δp, δθ, δv, δω)``, ``R ← exp([δθ]×) R``, take
the place of ``q``). The observer is

    x̂̇ = f(x̂) + g(x̂) u + Q⁻¹(x̂) K [y - h(x̂)],

- ``f + g u``: the nominal rigid-body model ``M q̈ + C q̇ + G = Jᵀ u`` (seed 001 Eqs. 2.4, 3.1-3.2)
  of :class:`~stewart_gym.models.platform_model.StewartPlatformModel`, with the legs' own weight
  taken off the actuator forces as the model's
  :meth:`~stewart_gym.models.platform_model.StewartPlatformModel.wrench_to_leg_forces_with_legs`
  puts it on (leg inertia neglected, as there);
- ``h(x) = l(p, R)`` the leg lengths (Eq. 3.4), ``L_f h = J(p, R) [v; ω]`` the leg rates, and
  ``Φ = [h; L_f h]`` the map of Eq. 3.8;
- ``Q = ∂Φ/∂x = [[J, 0], [D, J]]`` (Eq. 3.7), ``D = ∂(J [v; ω])/∂(p, θ)`` at a fixed twist, so
  ``Q⁻¹ K e`` costs two solves with ``J``;
- ``K`` the 12×6 gain of :func:`baselines.observer_design.observer_gain` (Theorem 3.1).

Discretisation: the controller sees ``y`` every ``control_dt``; between two samples the
observer is integrated with classical Runge-Kutta 4 in ``substeps`` steps (default one), ``u`` held (the env's
zero-order hold) and ``y`` interpolated linearly between the two samples, so the estimate at a
sample uses that sample and lags nothing. The error poles (|λ| ≈ 40 1/s by default) times the
step (10 ms) stay well inside RK4's stability region (|λh| < 2.78).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from baselines.observer_design import observer_gain
from stewart_gym.models.kinematics import cross_rows
from stewart_gym.models.platform_model import StewartPlatformModel
from stewart_gym.models.rotations import skew, so3_exp, so3_log
from stewart_gym.validation import ConfigurationError


@dataclass(frozen=True)
class PlatformEstimate:
    """Estimated platform state, world axes, SI units."""

    position: np.ndarray
    rotation: np.ndarray
    velocity: np.ndarray
    angular_velocity: np.ndarray

    @property
    def twist(self) -> np.ndarray:
        """``[v; ω]``, shape (6,)."""
        return np.concatenate((self.velocity, self.angular_velocity))


def _cross_each(w: np.ndarray, rows: np.ndarray) -> np.ndarray:
    """``w × r`` for each row ``r`` of ``rows``."""
    return np.asarray(rows @ skew(w).T)


class LegLengthObserver:
    """Seed 001's observer on the nominal model of a force-driven U-P-S platform.

    Parameters
    ----------
    model : StewartPlatformModel
        The nominal model (``env.unwrapped.model``): geometry, platform mass and inertia, legs.
    gain : ndarray, shape (12, 6), optional
        Gain ``K`` in z-coordinates; default :func:`~baselines.observer_design.observer_gain`'s.
    substeps : int
        Runge-Kutta 4 steps per control step (default 1: the error poles, |λ| ≈ 40 1/s, times
        10 ms are 0.4, far inside RK4's stability region |λh| < 2.78; 2 changes no figure
        above 1 µm in the tests).
    leg_weight : bool
        Take the legs' own weight off the applied forces in the prediction (default True).
    """

    def __init__(
        self,
        model: StewartPlatformModel,
        gain: np.ndarray | None = None,
        substeps: int = 1,
        leg_weight: bool = True,
    ) -> None:
        if not isinstance(model, StewartPlatformModel):
            raise ConfigurationError(f"model must be a StewartPlatformModel, got {type(model).__name__}")
        if substeps < 1:
            raise ConfigurationError(f"substeps must be at least 1, got {substeps}")
        self.model = model
        self.gain = observer_gain()[0] if gain is None else np.asarray(gain, dtype=float)
        if self.gain.shape != (12, 6):
            raise ConfigurationError(f"gain must have shape (12, 6), got {self.gain.shape}")
        self.substeps = int(substeps)
        self.leg_weight = bool(leg_weight)
        geometry = model.geometry
        self._base = np.asarray(geometry.base_points, dtype=float)
        self._platform = np.asarray(geometry.platform_points, dtype=float)
        self._mass = float(model.platform_mass)
        self._inertia = np.asarray(model.platform_inertia, dtype=float)
        self._gravity = float(model.gravity)

    # ------------------------------------------------------------------ the map Φ and its Jacobian
    def _legs(self, position: np.ndarray, rotation: np.ndarray) -> tuple[np.ndarray, ...]:
        arms = self._platform @ rotation.T
        legs = arms + (position - self._base)
        lengths = np.sqrt(np.einsum("ij,ij->i", legs, legs))
        n = legs / lengths[:, None]
        J = np.concatenate((n, cross_rows(arms, n)), axis=1)
        return arms, n, lengths, J

    def outputs(self, estimate: PlatformEstimate) -> tuple[np.ndarray, np.ndarray]:
        """``Φ(x)``: leg lengths ``h(x)`` and leg rates ``L_f h(x)``, m and m/s."""
        _, _, lengths, J = self._legs(estimate.position, estimate.rotation)
        return lengths, J @ estimate.twist

    # ------------------------------------------------------------------ the vector field
    def _wrench(
        self, arms: np.ndarray, n: np.ndarray, lengths: np.ndarray, J: np.ndarray, u: np.ndarray
    ) -> np.ndarray:
        """World wrench on the platform (about its centre of mass) of the actuator forces ``u``:
        ``Jᵀ (u - m_rod g n_z) + W_legs``, the inverse of the model's
        :meth:`~stewart_gym.models.platform_model.StewartPlatformModel.wrench_to_leg_forces_with_legs`
        (its :meth:`~stewart_gym.models.platform_model.StewartPlatformModel.leg_gravity_wrench`
        written out on the pieces already at hand)."""
        if not self.leg_weight:
            return np.asarray(J.T @ u)
        legs, g = self.model.legs, self._gravity
        axial = u - legs.rod_mass * g * n[:, 2]
        moment = legs.cylinder_mass * legs.cylinder_length / 2 + legs.rod_mass * (
            lengths - legs.rod_length / 2
        )
        # gravity's component across each leg, (0, 0, -g) - (n·(0, 0, -g)) n
        across = (g * n[:, 2])[:, None] * n
        across[:, 2] -= g
        loads = (moment / lengths)[:, None] * across
        leg_wrench = np.concatenate((loads.sum(axis=0), cross_rows(arms, loads).sum(axis=0)))
        return np.asarray(J.T @ axial + leg_wrench)

    def derivative(self, estimate: PlatformEstimate, forces: np.ndarray, lengths: np.ndarray) -> np.ndarray:
        """``x̂̇`` in tangent coordinates ``(ṗ, θ̇, v̇, ω̇)``, shape (12,), for the applied leg
        forces ``u`` (N) and the measured leg lengths ``y`` (m)."""
        p, R, v, w = estimate.position, estimate.rotation, estimate.velocity, estimate.angular_velocity
        arms, n, h, J = self._legs(p, R)
        wrench = self._wrench(arms, n, h, J, forces)
        inertia = (R * self._inertia) @ R.T
        inverse_inertia = (R / self._inertia) @ R.T
        v_dot = wrench[:3] / self._mass
        v_dot[2] -= self._gravity
        w_dot = inverse_inertia @ (wrench[3:] - skew(w) @ (inertia @ w))
        # Q⁻¹ K e with Q = [[J, 0], [D, J]]: a = J⁻¹ K₁ e, b = J⁻¹ (K₂ e - D a).
        correction = self.gain @ (lengths - h)
        J_inv = np.linalg.inv(J)
        a = J_inv @ correction[:6]
        b = J_inv @ (correction[6:] - self._rate_derivative(arms, n, h, v, w, a))
        return np.concatenate((v + a[:3], w + a[3:], v_dot + b[:3], w_dot + b[3:]))

    @staticmethod
    def _rate_derivative(
        arms: np.ndarray, n: np.ndarray, lengths: np.ndarray, v: np.ndarray, w: np.ndarray, a: np.ndarray
    ) -> np.ndarray:
        """``D a``: change of the leg rates ``l̇_i = n_iᵀ (v + ω × r_i)`` when the pose moves by
        ``a = (δp, δθ)`` with the twist held (``δr_i = δθ × r_i``, ``δn_i = (I - n nᵀ) δL_i / l_i``)."""
        dp, dtheta = a[:3], a[3:]
        point_velocity = v + _cross_each(w, arms)
        d_arms = _cross_each(dtheta, arms)
        d_legs = dp + d_arms
        across = point_velocity - np.einsum("ij,ij->i", n, point_velocity)[:, None] * n
        direction_part = np.einsum("ij,ij->i", across, d_legs) / lengths
        return np.asarray(direction_part + np.einsum("ij,ij->i", n, _cross_each(w, d_arms)))

    # ------------------------------------------------------------------ integration
    @staticmethod
    def _advance(estimate: PlatformEstimate, delta: np.ndarray) -> PlatformEstimate:
        """The state moved by the tangent vector ``delta`` = (δp, δθ, δv, δω)."""
        return PlatformEstimate(
            position=estimate.position + delta[:3],
            rotation=so3_exp(delta[3:6]) @ estimate.rotation,
            velocity=estimate.velocity + delta[6:9],
            angular_velocity=estimate.angular_velocity + delta[9:],
        )

    def update(
        self,
        estimate: PlatformEstimate,
        forces: np.ndarray,
        lengths_before: np.ndarray,
        lengths_after: np.ndarray,
        dt: float,
    ) -> PlatformEstimate:
        """The estimate ``dt`` later: forces ``u`` held, leg lengths going linearly from
        ``lengths_before`` to ``lengths_after`` (the two samples at the ends of the step).

        Runge-Kutta 4 in the tangent space: each stage's state is the sub-step's start moved by
        a world-frame increment (``R ← exp([δθ]×) R``).
        """
        u = np.asarray(forces, dtype=float)
        y0, y1 = np.asarray(lengths_before, dtype=float), np.asarray(lengths_after, dtype=float)
        h = dt / self.substeps
        for k in range(self.substeps):
            s0, s1 = k / self.substeps, (k + 0.5) / self.substeps
            s2 = (k + 1.0) / self.substeps
            y_start, y_mid, y_end = y0 + s0 * (y1 - y0), y0 + s1 * (y1 - y0), y0 + s2 * (y1 - y0)
            k1 = self.derivative(estimate, u, y_start)
            k2 = self.derivative(self._advance(estimate, 0.5 * h * k1), u, y_mid)
            k3 = self.derivative(self._advance(estimate, 0.5 * h * k2), u, y_mid)
            k4 = self.derivative(self._advance(estimate, h * k3), u, y_end)
            delta = (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
            estimate = self._advance(estimate, delta)
        return _orthonormal(estimate)


def _orthonormal(estimate: PlatformEstimate) -> PlatformEstimate:
    """Remove round-off drift from the rotation (one polar-decomposition Newton step)."""
    R = estimate.rotation
    R = 1.5 * R - 0.5 * (R @ R.T @ R)
    return PlatformEstimate(estimate.position, R, estimate.velocity, estimate.angular_velocity)


def rotation_error(estimate: np.ndarray, truth: np.ndarray) -> float:
    """Angle between two rotations, rad."""
    return float(np.linalg.norm(so3_log(estimate @ truth.T)))
