"""Linearized model of the seed 003 hexapod vibration isolator (pure numpy/scipy, no PyBullet).

The payload is a rigid body on six legs, each a spring ``k`` with a viscous damper ``c`` in
parallel with a force actuator; the legs are massless here and join spherical joints on a base
whose motion is prescribed. About the static equilibrium, with the payload's small displacement
``x = [dp; dθ]`` (centre-of-mass translation and rotation vector, world axes) and a base
translation ``w``:

- leg extensions ``δ = J x - N w`` (``J`` the leg Jacobian taken about the payload's centre of
  mass, ``N`` the 6x3 stack of leg unit vectors ``n_i``);
- leg forces on the payload along ``n_i`` (positive pushes the payload away from the base, what
  the collocated force sensors read besides the static preload): ``y = -(k δ + c δ') + u``;
- ``M x'' = Jᵀ y`` with ``M = diag(m, m, m, I_c)``, hence the stiffness ``K = k JᵀJ`` and the
  damping ``C = c JᵀJ`` (stiffness-proportional).

With decentralized force feedback ``u = H(s) y`` (the same ``H`` in every leg) the legs behave as
``y = -Z(s) δ`` with ``Z = (k + c s) / (1 - H)``, so the payload/base transmissibility is
``x(s) = (M s² + Z JᵀJ)⁻¹ Z JᵀN w(s)`` and, for accelerations, the same ratio.

Payload properties are not printed in seed 003; :func:`seed003_payload` gives the values fitted to
its modal table (see ``PAPER_MODES_HZ`` and the model-vs-paper table in its docstring).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
import scipy.linalg
import scipy.signal
from numpy.typing import ArrayLike, NDArray

from stewart_gym.models.kinematics import StewartGeometry
from stewart_gym.models.nominal import STANDARD_GRAVITY, PlatformTiming
from stewart_gym.validation import ConfigurationError, positive, step_ratio

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]

#: seed 003 §5.1 natural frequencies (Hz): bending x2, plunge, shear x2, torsion.
PAPER_MODES_HZ: dict[str, tuple[float, ...]] = {
    "bending": (15.7224, 15.796),
    "plunge": (22.0192,),
    "shear": (33.2412, 33.6565),
    "torsion": (38.2003,),
}
AXES = ("x", "y", "z")


@dataclass(frozen=True)
class PayloadProperties:
    """Rigid payload (moving plate plus payload) of the isolator.

    ``com_offset`` is the centre of mass in the platform frame (origin at the centre of the
    platform joint circle, z up), m; ``inertia`` the principal moments about the centre of mass
    along the platform axes, kg m².
    """

    mass: float
    inertia: tuple[float, float, float]
    com_offset: tuple[float, float, float]

    def __post_init__(self) -> None:
        positive("payload mass", self.mass)
        inertia = np.asarray(self.inertia, dtype=float)
        if inertia.shape != (3,) or np.any(~np.isfinite(inertia)) or np.any(inertia <= 0):
            raise ConfigurationError(
                f"payload inertia must be 3 positive principal moments, got {self.inertia}"
            )
        if 2.0 * inertia.max() > inertia.sum():
            raise ConfigurationError(f"payload inertia breaks the triangle inequality: {self.inertia}")
        offset = np.asarray(self.com_offset, dtype=float)
        if offset.shape != (3,) or np.any(~np.isfinite(offset)):
            raise ConfigurationError(f"payload com_offset must be 3 finite values, got {self.com_offset}")


def seed003_payload() -> PayloadProperties:
    """Payload fitted to the seed 003 §5.1 modal table (legs 1e5 N/m, geometry of
    :meth:`StewartGeometry.seed003_isolator`, θ read as the full angular separation of a pair).

    Mass 15.4 kg, principal inertia (0.0981, 0.1005, 0.1319) kg m², centre of mass on the axis,
    43.2 mm below the platform joint plane (a payload hanging through the plate's central hole).
    With this geometry the lowest lateral mode cannot exceed the pure-translation frequency
    ``sqrt(k Σ n_x² / m)`` = 0.658 x the plunge frequency (Rayleigh quotient), while the paper's
    ratio is 15.72 / 22.02 = 0.714: plunge and bending cannot both be matched. The mass puts the
    plunge mode +4.4 % high so that the bending pair comes within 5 %; shear and torsion are fitted
    exactly (the x/y inertia difference splits the pairs). Model vs paper (Hz), from
    :meth:`IsolatorModel.modes`:

    ========  =========  =========  ========
    mode      paper      model      error
    ========  =========  =========  ========
    bending   15.7224    15.135     -3.7 %
    bending   15.7960    15.135     -4.2 %
    plunge    22.0192    22.995     +4.4 %
    shear     33.2412    33.248     +0.0 %
    shear     33.6565    33.652     -0.0 %
    torsion   38.2003    38.203     +0.0 %
    ========  =========  =========  ========

    ``tests/test_isolator_model.py`` recomputes this table.
    """
    return PayloadProperties(mass=15.4, inertia=(0.0981, 0.1005, 0.1319), com_offset=(0.0, 0.0, -0.0432))


@dataclass(frozen=True)
class LegProperties:
    """One isolator leg: spring, structural damping and the mass of its two rigid halves.

    ``damping_ratio`` is the modal damping ratio the stiffness-proportional leg damper gives the
    plunge mode (seed 003 has none, so its peaks are unbounded): ``c = 2 ζ k / ω_plunge``.
    ``lower_mass`` (actuator body and force sensor, turning with the base joint) and ``upper_mass``
    (rod ending at the payload joint) exist only in the PyBullet simulation.
    """

    stiffness: float = 1.0e5
    damping_ratio: float = 0.02
    lower_mass: float = 0.05
    upper_mass: float = 0.02

    def __post_init__(self) -> None:
        positive("leg stiffness", self.stiffness)
        if not (math.isfinite(self.damping_ratio) and 0.0 <= self.damping_ratio < 1.0):
            raise ConfigurationError(f"damping_ratio must be in [0, 1), got {self.damping_ratio}")
        positive("lower_mass", self.lower_mass)
        positive("upper_mass", self.upper_mass)


@dataclass(frozen=True)
class IsolatorModel(PlatformTiming):
    """Nominal model of the hexapod isolator that a controller designer knows.

    Published as ``env.unwrapped.model`` by ``StewartVibration-v0``. Units: m, kg, N, s.
    """

    geometry: StewartGeometry = field(default_factory=StewartGeometry.seed003_isolator)
    payload: PayloadProperties = field(default_factory=seed003_payload)
    legs: LegProperties = field(default_factory=LegProperties)
    base_mass: float = 1000.0
    force_limit: float = 500.0
    control_dt: float = 0.001
    physics_dt: float = 0.00025
    gravity: float = STANDARD_GRAVITY

    def __post_init__(self) -> None:
        positive("base_mass", self.base_mass)
        positive("force_limit", self.force_limit)
        step_ratio(self.control_dt, self.physics_dt)
        if not (math.isfinite(self.gravity) and self.gravity >= 0.0):
            raise ConfigurationError(f"gravity must be finite and >= 0, got {self.gravity}")

    # ----------------------------------------------------------------- geometry at equilibrium
    @property
    def effort_limits(self) -> FloatArray:
        """Actuator force of ``u = ±1`` per leg, N."""
        return np.full(6, float(self.force_limit))

    effort_unit = "N"

    @property
    def home_position(self) -> FloatArray:
        """World position of the payload's centre of mass at home (base frame at the origin)."""
        return self.geometry.home_position + np.asarray(self.payload.com_offset, dtype=float)

    @property
    def com_offset(self) -> FloatArray:
        return np.asarray(self.payload.com_offset, dtype=float)

    def leg_directions(self) -> FloatArray:
        """Unit leg vectors ``n_i`` (base to payload) at home, (6, 3)."""
        return self.geometry.leg_directions(self.geometry.home_position, np.eye(3))

    def leg_lengths(self) -> FloatArray:
        """Leg lengths at home (joint centre to joint centre), m."""
        return self.geometry.leg_lengths(self.geometry.home_position, np.eye(3))

    def jacobian(self) -> FloatArray:
        """Leg Jacobian about the payload's centre of mass: rows ``[n_iᵀ, ((b_i - c) x n_i)ᵀ]``."""
        n = self.leg_directions()
        arms = self.geometry.platform_points - self.com_offset
        return np.hstack((n, np.cross(arms, n)))

    @property
    def leg_damping(self) -> float:
        """Leg damper coefficient ``c = 2 ζ k / ω_plunge`` (N s/m)."""
        k = self.legs.stiffness
        return 2.0 * self.legs.damping_ratio * k / (2.0 * math.pi * self.plunge_frequency())

    # ----------------------------------------------------------------- matrices and modes
    def mass_matrix(self, mass_scale: float = 1.0) -> FloatArray:
        """6x6 rigid-body mass matrix about the centre of mass, ``diag(m I3, I_c)``."""
        m = self.payload.mass * mass_scale
        inertia = np.diag(np.asarray(self.payload.inertia, dtype=float) * mass_scale)
        M = np.zeros((6, 6))
        M[:3, :3] = m * np.eye(3)
        M[3:, 3:] = inertia
        return M

    def stiffness_matrix(self) -> FloatArray:
        """``K = k JᵀJ`` (N/m, N, N m/rad blocks) about the centre of mass."""
        J = self.jacobian()
        return self.legs.stiffness * J.T @ J

    def modes(self, mass_scale: float = 1.0) -> tuple[FloatArray, FloatArray]:
        """Undamped natural frequencies (Hz, ascending) and mass-normalised mode shapes (columns).

        Solved as the generalized symmetric eigenproblem ``K φ = ω² M φ`` with ``scipy.linalg.eigh``.
        """
        eigenvalues, shapes = scipy.linalg.eigh(self.stiffness_matrix(), self.mass_matrix(mass_scale))
        return np.sqrt(np.maximum(eigenvalues, 0.0)) / (2.0 * math.pi), shapes

    def mode_names(self) -> list[str]:
        """A name for each mode of :meth:`modes` from its dominant motion."""
        _, shapes = self.modes()
        names = []
        for phi in shapes.T:
            kinetic = phi * (self.mass_matrix() @ phi)
            trans_xy, trans_z = kinetic[0] + kinetic[1], kinetic[2]
            rot_xy, rot_z = kinetic[3] + kinetic[4], kinetic[5]
            dominant = int(np.argmax([trans_z, rot_z, trans_xy + rot_xy]))
            if dominant == 0:
                names.append("plunge")
            elif dominant == 1:
                names.append("torsion")
            else:
                names.append("bending" if trans_xy > rot_xy else "shear")
        return names

    def plunge_frequency(self) -> float:
        """Frequency of the mode with the most vertical kinetic energy, Hz."""
        frequencies, shapes = self.modes()
        M = self.mass_matrix()
        vertical = [phi[2] * (M @ phi)[2] for phi in shapes.T]
        return float(frequencies[int(np.argmax(vertical))])

    def static_leg_forces(self) -> FloatArray:
        """Axial leg forces (N, compression positive) that carry the payload's weight at home."""
        weight = np.zeros(6)
        weight[2] = self.payload.mass * self.gravity
        return np.asarray(np.linalg.solve(self.jacobian().T, weight), dtype=np.float64)

    def quasi_static_deformation(self, base_acceleration: ArrayLike) -> FloatArray:
        """Leg extensions (m) under a constant base acceleration (m/s², world), gravity excluded.

        In the base frame the payload feels the inertial force ``-m a``: ``K x = -m [a; c x a]``
        about the centre of mass, which is the point the force acts at, so ``K x = [-m a; 0]``.
        """
        a = np.asarray(base_acceleration, dtype=float)
        if a.shape != (3,) or not np.all(np.isfinite(a)):
            raise ConfigurationError(f"base_acceleration must be 3 finite values, got {base_acceleration!r}")
        load = np.concatenate((-self.payload.mass * a, np.zeros(3)))
        x = np.linalg.solve(self.stiffness_matrix(), load)
        return self.jacobian() @ x

    # ----------------------------------------------------------------- transmissibility
    def transmissibility(
        self,
        frequencies_hz: ArrayLike,
        axis: str = "z",
        feedback: Callable[[ComplexArray], ComplexArray] | None = None,
        mass_scale: float = 1.0,
    ) -> ComplexArray:
        """Complex transmissibility from base to payload acceleration along one axis.

        Parameters
        ----------
        frequencies_hz : array_like
            Frequencies, Hz (> 0).
        axis : {"x", "y", "z"}
            Direction of the base translation and of the payload centre-of-mass acceleration.
        feedback : callable, optional
            ``H(s)`` of the decentralized force feedback ``u_i = H(s) y_i`` (actuator force per
            sensed leg force, both N), evaluated on an array of ``s = j ω``. None: passive.
        mass_scale : float
            Payload mass and inertia factor (the ``uncertainty`` scenario's truth).

        Returns
        -------
        ndarray of complex
            ``T(j ω)`` for each frequency.
        """
        if axis not in AXES:
            raise ConfigurationError(f"axis must be one of x, y, z; got {axis!r}")
        f = np.atleast_1d(np.asarray(frequencies_hz, dtype=float))
        if f.ndim != 1 or np.any(~np.isfinite(f)) or np.any(f <= 0):
            raise ConfigurationError("frequencies_hz must be finite and > 0")
        s = 2j * math.pi * f
        H = np.zeros_like(s) if feedback is None else np.asarray(feedback(s), dtype=complex)
        k, c = self.legs.stiffness, self.leg_damping
        J = self.jacobian()
        JtJ, JtN = J.T @ J, J.T @ self.leg_directions()
        M = self.mass_matrix(mass_scale)
        direction = np.zeros(3)
        direction[AXES.index(axis)] = 1.0
        out = np.empty(s.shape, dtype=complex)
        for i, (si, hi) in enumerate(zip(s, H, strict=True)):
            Z = (k + c * si) / (1.0 - hi)
            x = np.linalg.solve(M * si**2 + Z * JtJ, Z * (JtN @ direction))
            out[i] = x[AXES.index(axis)]
        return out

    def closed_loop_poles(self, feedback_tf: tuple[ArrayLike, ArrayLike] | None = None) -> ComplexArray:
        """Closed-loop poles with decentralized feedback ``u_i = H(s) y_i``, ``H = num/den``
        (polynomial coefficients in s, highest power first, proper); None: the passive poles.

        The eigenvalues of :meth:`state_matrix`.
        """
        A = self.state_matrix(feedback_tf)
        return np.asarray(np.linalg.eigvals(A), dtype=np.complex128)

    def state_matrix(self, feedback_tf: tuple[ArrayLike, ArrayLike] | None = None) -> FloatArray:
        """Closed-loop state matrix, states ``[x, x', z_1..z_6]`` (z: controller states)."""
        M = self.mass_matrix()
        J = self.jacobian()
        k, c = self.legs.stiffness, self.leg_damping
        Minv = np.linalg.inv(M)
        if feedback_tf is None:
            Ac = np.zeros((0, 0))
            Bc = np.zeros((0, 1))
            Cc = np.zeros((1, 0))
            Dc = np.zeros((1, 1))
        else:
            Ac, Bc, Cc, Dc = _tf_to_ss(*feedback_tf)
        nc = Ac.shape[0]
        # y = -(k J x + c J x') + u, u = Cc z + Dc y  ->  y = (-(k J x + c J x') + Cc z) / (1 - Dc)
        g = 1.0 / (1.0 - float(Dc[0, 0]))
        n = 12 + 6 * nc
        A = np.zeros((n, n))
        A[:6, 6:12] = np.eye(6)
        # y as a linear map of the state: Y = [Yx, Yv, Yz]
        Yx, Yv = -g * k * J, -g * c * J
        Yz = np.zeros((6, 6 * nc))
        for leg in range(6):
            Yz[leg, leg * nc : (leg + 1) * nc] = g * Cc[0]
        A[6:12, :6] = Minv @ J.T @ Yx
        A[6:12, 6:12] = Minv @ J.T @ Yv
        A[6:12, 12:] = Minv @ J.T @ Yz
        for leg in range(6):
            rows = slice(12 + leg * nc, 12 + (leg + 1) * nc)
            A[rows, :6] = Bc @ Yx[leg : leg + 1]
            A[rows, 6:12] = Bc @ Yv[leg : leg + 1]
            A[rows, 12:] = Bc @ Yz[leg : leg + 1]
            A[rows, rows] += Ac
        return A


def _tf_to_ss(num: ArrayLike, den: ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """Controllable canonical state space of a proper SISO transfer function."""
    A, B, C, D = scipy.signal.tf2ss(num, den)
    return A, B, C, D
