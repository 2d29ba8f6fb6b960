"""PUMA 560 parameters (Corke & Armstrong-Hélouvry 1994) and its rigid-body dynamics in numpy.

Standard Denavit-Hartenberg convention: frame i sits at the end of link i, joint i turns about
z_{i-1}, and ``T_{i-1,i} = Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i)``. q = 0 is the ``qz`` pose (upper arm
and forearm horizontal and straight). Link centres of mass ``r_i`` and inertias ``I_i`` (about the
centre of mass) are expressed in frame i.

The dynamics are computed here, from the parameters, by the recursive Newton-Euler algorithm
(batched over the columns of the mass matrix), never by a simulator call: a randomized or
perturbed truth in the simulator does not leak into the nominal model a controller uses.

The motor side (reflected through the gears) adds, at each joint, an armature ``G² Jm`` to the
diagonal of the mass matrix and the friction torque
``-(B G² q̇ + |G| Tc±)``, with ``Tc+`` for q̇ > 0 and ``Tc-`` for q̇ < 0 (zero at rest).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from stewart_gym.models.nominal import STANDARD_GRAVITY
from stewart_gym.validation import ConfigurationError, step_ratio

FloatArray = np.ndarray

#: Torque limits often quoted for the PUMA 560's motor fuses, N m.
TORQUE_LIMITS = (56.0, 97.0, 52.0, 10.0, 10.0, 10.0)


@dataclass(frozen=True)
class PumaLink:
    """One link: DH parameters (m, rad), mass (kg), centre of mass (m, frame i), principal inertia
    about the centre of mass (kg m², frame i axes), motor inertia Jm (kg m², motor side), gear ratio G,
    motor viscous friction B (N m s/rad, motor side), Coulomb friction (Tc+, Tc-) (N m, motor side)
    and joint limits (rad)."""

    d: float
    a: float
    alpha: float
    mass: float
    com: tuple[float, float, float]
    inertia: tuple[float, float, float]
    motor_inertia: float
    gear_ratio: float
    viscous: float
    coulomb: tuple[float, float]
    limits: tuple[float, float]


def _deg(low: float, high: float) -> tuple[float, float]:
    return (math.radians(low), math.radians(high))


#: Corke & Armstrong-Hélouvry (1994) as published (roboticstoolbox-python ``models.DH.Puma560``).
PUBLISHED_LINKS: tuple[PumaLink, ...] = (
    PumaLink(0.6718, 0.0, math.pi / 2, 0.0, (0.0, 0.0, 0.0), (0.0, 0.35, 0.0),
             200e-6, -62.6111, 1.48e-3, (0.395, -0.435), _deg(-160, 160)),
    PumaLink(0.0, 0.4318, 0.0, 17.4, (-0.3638, 0.006, 0.2275), (0.13, 0.524, 0.539),
             200e-6, 107.815, 0.817e-3, (0.126, -0.071), _deg(-45, 225)),
    PumaLink(0.15005, 0.0203, -math.pi / 2, 4.8, (-0.0203, -0.0141, 0.070), (0.066, 0.086, 0.0125),
             200e-6, -53.7063, 1.38e-3, (0.132, -0.105), _deg(-225, 45)),
    PumaLink(0.4318, 0.0, math.pi / 2, 0.82, (0.0, 0.019, 0.0), (1.8e-3, 1.3e-3, 1.8e-3),
             33e-6, 76.0364, 71.2e-6, (11.2e-3, -16.9e-3), _deg(-110, 170)),
    PumaLink(0.0, 0.0, -math.pi / 2, 0.34, (0.0, 0.0, 0.0), (0.3e-3, 0.4e-3, 0.3e-3),
             33e-6, 71.923, 82.6e-6, (9.26e-3, -14.5e-3), _deg(-100, 100)),
    PumaLink(0.0, 0.0, 0.0, 0.09, (0.0, 0.0, 0.032), (0.15e-3, 0.15e-3, 0.04e-3),
             33e-6, 76.686, 36.7e-6, (3.96e-3, -10.5e-3), _deg(-266, 266)),
)  # fmt: skip

#: The published set with the two inertias that break the triangle inequality made valid (PyBullet
#: silently zeroes such a tensor): link 1 (0, 0.35, 0) -> (0.175, 0.35, 0.175) — link 1 only turns
#: about its y axis (joint 1), so the two added moments change no torque; link 3 Izz 0.0125 ->
#: 0.0201, the smallest value with Iyy <= Ixx + Izz (0.086 <= 0.066 + 0.0201), which changes the
#: joint torques by about 0.1 N m at most.
VALID_LINKS: tuple[PumaLink, ...] = (
    replace(PUBLISHED_LINKS[0], inertia=(0.175, 0.35, 0.175)),
    PUBLISHED_LINKS[1],
    replace(PUBLISHED_LINKS[2], inertia=(0.066, 0.086, 0.0201)),
    *PUBLISHED_LINKS[3:],
)


def violates_triangle_inequality(inertia: tuple[float, float, float], tol: float = 0.0) -> bool:
    """True when a principal moment exceeds the sum of the other two (by more than ``tol``)."""
    i = np.asarray(inertia, dtype=float)
    return bool(2.0 * i.max() > i.sum() + tol)


def _cross(a: FloatArray, b: FloatArray) -> FloatArray:
    """Row-wise cross product of (n, 3) arrays (cheaper than np.cross for small n)."""
    out = np.empty(np.broadcast_shapes(a.shape, b.shape))
    out[..., 0] = a[..., 1] * b[..., 2] - a[..., 2] * b[..., 1]
    out[..., 1] = a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2]
    out[..., 2] = a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]
    return out


@dataclass
class Puma560Model:
    """The nominal PUMA 560 a controller may know: kinematics, dynamics, actuator limits, time steps.

    Parameters
    ----------
    links
        Six :class:`PumaLink` (default :data:`VALID_LINKS`, the set the shipped URDF holds).
    payload_mass, payload_com
        Point-like payload (kg) at ``payload_com`` (m, frame 6); 0 by default.
    torque_limits
        Joint torque limits, N m.
    gravity
        m/s², along -z of the base frame.
    control_dt, physics_dt
        Control and physics periods, s; ``physics_dt`` must divide ``control_dt``.
    """

    links: tuple[PumaLink, ...] = VALID_LINKS
    payload_mass: float = 0.0
    payload_com: tuple[float, float, float] = (0.0, 0.0, 0.0)
    torque_limits: tuple[float, ...] = TORQUE_LIMITS
    gravity: float = STANDARD_GRAVITY
    control_dt: float = 0.01
    physics_dt: float = 0.001
    _cache: dict = field(default_factory=dict, init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        if len(self.links) != 6:
            raise ConfigurationError(f"links must hold 6 links, got {len(self.links)}")
        substeps = step_ratio(self.control_dt, self.physics_dt)
        if not (math.isfinite(self.payload_mass) and self.payload_mass >= 0.0):
            raise ConfigurationError(f"payload_mass must be >= 0 kg, got {self.payload_mass}")
        limits = np.asarray(self.torque_limits, dtype=float)
        if limits.shape != (6,) or not np.all(np.isfinite(limits)) or np.any(limits <= 0):
            raise ConfigurationError(f"torque_limits must be 6 positive values, got {self.torque_limits}")
        self.substeps = substeps
        self.home_position = np.zeros(6)  # the qz pose, rad (joint space)
        self.torque_limit = limits
        self.d = np.array([link.d for link in self.links])
        self.a = np.array([link.a for link in self.links])
        self.alpha = np.array([link.alpha for link in self.links])
        self.masses = np.array([link.mass for link in self.links])
        self.coms = np.array([link.com for link in self.links], dtype=float)
        self.inertias = np.array([np.diag(link.inertia) for link in self.links], dtype=float)
        if self.payload_mass > 0.0:  # lump the payload into link 6
            m6, r6, p = self.masses[5], self.coms[5], np.asarray(self.payload_com, dtype=float)
            m = m6 + self.payload_mass
            r = (m6 * r6 + self.payload_mass * p) / m
            shift = np.zeros((3, 3))
            for mass, point in ((m6, r6), (self.payload_mass, p)):
                s = point - r
                shift += mass * (float(s @ s) * np.eye(3) - np.outer(s, s))
            self.masses[5], self.coms[5] = m, r
            self.inertias[5] = self.inertias[5] + shift
        gear = np.array([link.gear_ratio for link in self.links])
        self.armature = gear**2 * np.array([link.motor_inertia for link in self.links])
        self.viscous_friction = gear**2 * np.array([link.viscous for link in self.links])
        self.coulomb_positive = np.abs(gear) * np.array([link.coulomb[0] for link in self.links])
        self.coulomb_negative = np.abs(gear) * np.array([link.coulomb[1] for link in self.links])
        self.joint_limits = np.array([link.limits for link in self.links])
        # Fixed part of each link in frame i: p* = [a, d sin(alpha), d cos(alpha)].
        self._pstar = np.column_stack((self.a, self.d * np.sin(self.alpha), self.d * np.cos(self.alpha)))
        self._ca, self._sa = np.cos(self.alpha), np.sin(self.alpha)

    # ------------------------------------------------------------------ kinematics
    def link_rotations(self, q: FloatArray) -> FloatArray:
        """``R[i] = Rz(q_i) Rx(alpha_i)``: frame i axes in frame i-1, shape (6, 3, 3)."""
        q = np.asarray(q, dtype=float)
        c, s = np.cos(q), np.sin(q)
        ca, sa = self._ca, self._sa
        R = np.empty((6, 3, 3))
        R[:, 0, 0], R[:, 0, 1], R[:, 0, 2] = c, -s * ca, s * sa
        R[:, 1, 0], R[:, 1, 1], R[:, 1, 2] = s, c * ca, -c * sa
        R[:, 2, 0], R[:, 2, 1], R[:, 2, 2] = 0.0, sa, ca
        return R

    def forward_kinematics(self, q: FloatArray) -> FloatArray:
        """Homogeneous transforms of frames 1..6 in the base frame, shape (6, 4, 4)."""
        q = self._check_q(q, "q")
        R = self.link_rotations(q)
        T = np.eye(4)
        out = np.empty((6, 4, 4))
        for i in range(6):
            step = np.eye(4)
            step[:3, :3] = R[i]
            step[:3, 3] = (self.a[i] * math.cos(q[i]), self.a[i] * math.sin(q[i]), self.d[i])
            T = T @ step
            out[i] = T
        return out

    # ------------------------------------------------------------------ dynamics
    def _rnea(self, q: FloatArray, qd: FloatArray, qdd: FloatArray, gravity: FloatArray) -> FloatArray:
        """Rigid-body joint torques for a batch: qd, qdd (B, 6), gravity (B,) in m/s²; returns (B, 6)."""
        R = self.link_rotations(q)
        Rt = np.transpose(R, (0, 2, 1))
        batch = qd.shape[0]
        w = np.zeros((batch, 3))
        wd = np.zeros((batch, 3))
        vd = np.zeros((batch, 3))
        vd[:, 2] = gravity
        pstar, coms, masses, inertias = self._pstar, self.coms, self.masses, self.inertias
        forces, moments, omegas = [], [], []
        for i in range(6):
            # z0 terms: z = (0, 0, 1) in frame i-1
            w_prev = w
            w_z = w_prev.copy()
            w_z[:, 2] += qd[:, i]
            wd_z = wd.copy()
            wd_z[:, 2] += qdd[:, i]
            wd_z[:, 0] += w_prev[:, 1] * qd[:, i]
            wd_z[:, 1] -= w_prev[:, 0] * qd[:, i]
            w = w_z @ R[i]
            wd = wd_z @ R[i]
            p = pstar[i]
            vd = _cross(wd, p) + _cross(w, _cross(w, p)) + vd @ R[i]
            r = coms[i]
            vc = _cross(wd, r) + _cross(w, _cross(w, r)) + vd
            forces.append(masses[i] * vc)
            Iw = w @ inertias[i]
            moments.append(wd @ inertias[i] + _cross(w, Iw))
            omegas.append(w)
        tau = np.empty((batch, 6))
        f = np.zeros((batch, 3))
        n = np.zeros((batch, 3))
        for i in range(5, -1, -1):
            p, r = pstar[i], coms[i]
            if i < 5:
                # f, n of link i+1 are in frame i+1: bring them into frame i
                f_i = f @ Rt[i + 1]
                n_i = n @ Rt[i + 1]
            else:
                f_i = np.zeros((batch, 3))
                n_i = np.zeros((batch, 3))
            F, N = forces[i], moments[i]
            n = n_i + _cross(p, f_i) + _cross(p + r, F) + N
            f = f_i + F
            # torque about z_{i-1}, expressed in frame i: third row of R[i]
            tau[:, i] = n @ R[i][2]
        return tau

    def rigid_body_torques(self, q: FloatArray, qd: FloatArray, qdd: FloatArray) -> FloatArray:
        """Inverse dynamics of the links alone (no armature, no friction), N m."""
        q = self._check_q(q, "q")
        qd, qdd = self._check_q(qd, "qd"), self._check_q(qdd, "qdd")
        return self._rnea(q, qd[None], qdd[None], np.array([self.gravity]))[0]

    def mass_and_bias(self, q: FloatArray, qd: FloatArray) -> tuple[FloatArray, FloatArray]:
        """Rigid-body mass matrix M(q) (6, 6) and bias C(q, q̇)q̇ + G(q) (6,), in one batched pass.

        Neither includes the armature or friction (see :meth:`total_mass_matrix`, :meth:`friction`).
        """
        q = self._check_q(q, "q")
        qd = self._check_q(qd, "qd")
        qds = np.zeros((7, 6))
        qds[6] = qd
        qdds = np.zeros((7, 6))
        qdds[np.arange(6), np.arange(6)] = 1.0
        g = np.zeros(7)
        g[6] = self.gravity
        out = self._rnea(q, qds, qdds, g)
        M = out[:6].T.copy()
        return 0.5 * (M + M.T), out[6]

    def mass_matrix(self, q: FloatArray) -> FloatArray:
        """Rigid-body mass matrix M(q), kg m² (no armature)."""
        return self.mass_and_bias(q, np.zeros(6))[0]

    def total_mass_matrix(self, q: FloatArray) -> FloatArray:
        """M(q) + diag(G² Jm): the inertia the joint torques see."""
        return self.mass_matrix(q) + np.diag(self.armature)

    def bias(self, q: FloatArray, qd: FloatArray) -> FloatArray:
        """C(q, q̇) q̇ + G(q), N m."""
        q = self._check_q(q, "q")
        qd = self._check_q(qd, "qd")
        return self._rnea(q, qd[None], np.zeros((1, 6)), np.array([self.gravity]))[0]

    @property
    def home(self) -> FloatArray:
        """The qz pose, rad (the nominal-model protocol's name for ``home_position``)."""
        return self.home_position

    @property
    def effort_limits(self) -> FloatArray:
        """Joint torque of ``u = ±1`` per action channel, N m (``torque_limit``)."""
        return self.torque_limit

    effort_unit = "N m"

    def gravity_torques(self, q: FloatArray) -> FloatArray:
        """G(q): the joint torques that hold the arm still against gravity, N m."""
        q = self._check_q(q, "q")
        return self._rnea(q, np.zeros((1, 6)), np.zeros((1, 6)), np.array([self.gravity]))[0]

    def friction(self, qd: FloatArray) -> FloatArray:
        """Joint friction torque (opposes motion; zero at rest), N m: -(B G² q̇ + |G| Tc±)."""
        qd = np.asarray(qd, dtype=float)
        coulomb = np.where(qd > 0, self.coulomb_positive, np.where(qd < 0, self.coulomb_negative, 0.0))
        return -(self.viscous_friction * qd + coulomb)

    def inverse_dynamics(self, q: FloatArray, qd: FloatArray, qdd: FloatArray) -> FloatArray:
        """Motor torques for a motion, armature and friction included, N m."""
        qdd = self._check_q(qdd, "qdd")
        return self.rigid_body_torques(q, qd, qdd) + self.armature * qdd - self.friction(qd)

    def forward_dynamics(self, q: FloatArray, qd: FloatArray, tau: FloatArray) -> FloatArray:
        """Joint accelerations under motor torques ``tau``, armature and friction included, rad/s²."""
        tau = self._check_q(tau, "tau")
        M, h = self.mass_and_bias(q, qd)
        return np.linalg.solve(M + np.diag(self.armature), tau - h + self.friction(qd))

    # ------------------------------------------------------------------ helpers
    @staticmethod
    def _check_q(value: FloatArray, name: str) -> FloatArray:
        array = np.asarray(value, dtype=float)
        if array.shape != (6,):
            raise ValueError(f"{name} must have shape (6,), got {array.shape}")
        if not np.all(np.isfinite(array)):
            raise ValueError(f"{name} must be finite, got {array}")
        return array


def published_model(**kwargs: object) -> Puma560Model:
    """The model with the published inertias (two of them physically invalid), for regression tests."""
    return Puma560Model(links=PUBLISHED_LINKS, **kwargs)  # type: ignore[arg-type]


#: The ``qn`` pose ("nominal", arm bent, wrist up), rad.
QN = np.array([0.0, math.pi / 4, -math.pi, 0.0, math.pi / 4, 0.0])
