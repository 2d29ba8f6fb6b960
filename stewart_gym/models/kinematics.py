"""Inverse and forward kinematics of the 6-6 Stewart–Gough platform (pure numpy).

Conventions
-----------
- Leg ``i`` joins the base point ``a_i`` (base = world frame) to the platform point ``b_i``
  (platform frame, whose origin is the platform reference point).
- A pose is ``(position, rotation)``: the world position ``p`` of the platform reference point and
  the body-to-world rotation matrix ``R``, so leg ``i`` is ``L_i = p + R b_i - a_i``.
- A twist is ``[v; omega]``: the world velocity of the platform reference point, then the angular
  velocity in world coordinates. The Jacobian maps it to leg rates, ``l_dot = J @ twist``, and its
  transpose maps leg forces to the wrench at the platform reference point, ``w = J.T @ f``.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from stewart_gym.models.rotations import so3_exp
from stewart_gym.validation import ConfigurationError

__all__ = ["ForwardKinematicsError", "GeometryError", "StewartGeometry"]

FloatArray = NDArray[np.float64]

N_LEGS = 6
# Relative tolerance under which two points count as coincident, or a point set as degenerate.
_DEGENERATE_RTOL = 1e-9
_HOME_MAX_CONDITION = 1e6
_FK_MAX_CONDITION = 1e10
_EYE3 = np.eye(3)
_EYE3.setflags(write=False)


class GeometryError(ConfigurationError):
    """An invalid or degenerate Stewart-platform geometry."""


class ForwardKinematicsError(RuntimeError):
    """The forward-kinematics Newton iteration failed (no convergence or singular Jacobian)."""


def cross_rows(u: FloatArray, w: FloatArray) -> FloatArray:
    """Row-wise cross product of two (n, 3) arrays, about 5x cheaper than ``np.cross`` here."""
    # Duplicating the columns turns the cyclic index shifts into plain slices.
    uu = np.concatenate((u, u), axis=1)
    ww = np.concatenate((w, w), axis=1)
    return uu[:, 1:4] * ww[:, 2:5] - uu[:, 2:5] * ww[:, 1:4]


def _as_array(value: ArrayLike, shape: tuple[int, ...], name: str, error: type[Exception]) -> FloatArray:
    """``value`` as a finite float array of ``shape``, else ``error`` naming ``name``."""
    try:
        array = np.array(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise error(f"{name} must be a numeric array of shape {shape}") from exc
    if array.shape != shape:
        raise error(f"{name} must have shape {shape}, got {array.shape}")
    if not np.isfinite(array).all():
        raise error(f"{name} must be finite, got {array.tolist()}")
    return array


def _validate_points(value: ArrayLike, name: str) -> FloatArray:
    """Six distinct, non-collinear 3-D points, else :class:`GeometryError` naming ``name``."""
    points = _as_array(value, (N_LEGS, 3), name, GeometryError)
    centred = points - points.mean(axis=0)
    scale = float(np.max(np.linalg.norm(centred, axis=1)))
    gaps = np.linalg.norm(points[:, None, :] - points[None, :, :], axis=2)
    i, j = np.triu_indices(N_LEGS, k=1)
    k = int(np.argmin(gaps[i, j]))
    if gaps[i[k], j[k]] <= _DEGENERATE_RTOL * scale or scale == 0.0:
        raise GeometryError(f"{name}: points {i[k]} and {j[k]} coincide")
    singular_values = np.linalg.svd(centred, compute_uv=False)
    if singular_values[1] <= _DEGENERATE_RTOL * singular_values[0]:
        raise GeometryError(f"{name}: the six points are collinear (degenerate geometry)")
    points.setflags(write=False)
    return points


def _ring(radius: float, angles_deg: list[float], offsets: FloatArray) -> FloatArray:
    """Points at ``radius`` in the z = 0 plane at ``angles_deg + offsets`` (offsets in radians)."""
    angles = np.radians(angles_deg) + offsets
    return radius * np.column_stack((np.cos(angles), np.sin(angles), np.zeros(N_LEGS)))


def _require_positive(value: float, name: str, upper: float = math.inf) -> float:
    """``value`` as a float in (0, upper), else :class:`GeometryError` naming ``name``."""
    value = float(value)
    if not (0.0 < value < upper):
        bound = "" if math.isinf(upper) else f" and < {upper:g}"
        raise GeometryError(f"{name} must be finite, > 0{bound}, got {value!r}")
    return value


class StewartGeometry:
    """Joint layout of a 6-6 Stewart–Gough platform and its kinematics.

    Parameters
    ----------
    base_points : array_like, shape (6, 3)
        Base joint centres ``a_i`` in the base (world) frame, in metres.
    platform_points : array_like, shape (6, 3)
        Platform joint centres ``b_i`` in the platform frame, in metres.
    home_position : array_like, shape (3,), optional
        Nominal platform position (with identity rotation), the default initial guess of
        :meth:`forward_kinematics`. If None: the base centroid raised by
        ``max(base radius, platform radius)``, a radius being the largest distance of the points
        from their centroid.

    Raises
    ------
    GeometryError
        Naming the offending parameter: wrong shape, non-finite values, coincident or collinear
        points, or a home pose whose Jacobian condition number is not below 1e6.

    Notes
    -----
    Instances are immutable: the point arrays are read-only.
    """

    __slots__ = ("base_points", "platform_points", "home_position")
    base_points: FloatArray
    platform_points: FloatArray
    home_position: FloatArray

    def __init__(
        self,
        base_points: ArrayLike,
        platform_points: ArrayLike,
        home_position: ArrayLike | None = None,
    ) -> None:
        base = _validate_points(base_points, "base_points")
        platform = _validate_points(platform_points, "platform_points")
        if home_position is None:
            radii = [np.linalg.norm(pts - pts.mean(axis=0), axis=1).max() for pts in (base, platform)]
            home = base.mean(axis=0) + np.array([0.0, 0.0, max(radii)])
        else:
            home = _as_array(home_position, (3,), "home_position", GeometryError)
        home.setflags(write=False)
        object.__setattr__(self, "base_points", base)
        object.__setattr__(self, "platform_points", platform)
        object.__setattr__(self, "home_position", home)
        self._check_home()

    def __setattr__(self, name: str, value: object) -> None:
        raise AttributeError(f"{type(self).__name__} is immutable")

    def __reduce__(self) -> tuple[type[StewartGeometry], tuple[FloatArray, ...]]:
        # Needed by copy and pickle, which would otherwise hit the read-only __setattr__.
        return type(self), (self.base_points, self.platform_points, self.home_position)

    def __repr__(self) -> str:
        return (
            f"{type(self).__name__}(base_points={self.base_points.tolist()}, "
            f"platform_points={self.platform_points.tolist()}, "
            f"home_position={self.home_position.tolist()})"
        )

    def _check_home(self) -> None:
        home_lengths = self._legs(self.home_position, np.eye(3))[2]
        if np.min(home_lengths) <= _DEGENERATE_RTOL:
            raise GeometryError("home_position: a leg has zero length at the home pose")
        condition = np.linalg.cond(self.jacobian(self.home_position, np.eye(3)))
        if not condition < _HOME_MAX_CONDITION:
            raise GeometryError(
                f"home_position: the home pose is singular (Jacobian condition number "
                f"{condition:.3g} >= {_HOME_MAX_CONDITION:g})"
            )

    # ----------------------------------------------------------------------------------- presets

    @classmethod
    def symmetric(
        cls,
        base_radius: float,
        platform_radius: float,
        base_pair_angle: float,
        platform_pair_angle: float,
        home_height: float,
    ) -> StewartGeometry:
        """Symmetric 6-6 layout of seed 001: three joint pairs on a circle in each frame.

        Base pairs are centred at 0°, 120°, 240° and platform pairs at 60°, 180°, 300° (angles from
        +x about +z); the two points of a pair are ``base_pair_angle`` (``platform_pair_angle``)
        radians apart. Leg ``i`` joins base point ``i`` to the nearest platform point of the
        neighbouring pair: base angles ``[-θb/2, θb/2, 120-θb/2, 120+θb/2, 240-θb/2, 240+θb/2]``,
        platform angles ``[-60+θp/2, 60-θp/2, 60+θp/2, 180-θp/2, 180+θp/2, 300-θp/2]``.

        Parameters
        ----------
        base_radius, platform_radius : float
            Radii of the joint circles, > 0 (m).
        base_pair_angle, platform_pair_angle : float
            Full angular separation of the two points of a pair, in (0, 2π/3) rad.
        home_height : float
            Height of the platform plane above the base plane at home, > 0 (m).

        Returns
        -------
        StewartGeometry
            Points in the z = 0 plane of their frames, home position ``(0, 0, home_height)``.
        """
        base_radius = _require_positive(base_radius, "base_radius")
        platform_radius = _require_positive(platform_radius, "platform_radius")
        tb = _require_positive(base_pair_angle, "base_pair_angle", 2.0 * math.pi / 3.0)
        tp = _require_positive(platform_pair_angle, "platform_pair_angle", 2.0 * math.pi / 3.0)
        home_height = _require_positive(home_height, "home_height")
        half_b = 0.5 * tb * np.array([-1.0, 1.0, -1.0, 1.0, -1.0, 1.0])
        half_p = 0.5 * tp * np.array([1.0, -1.0, 1.0, -1.0, 1.0, -1.0])
        base = _ring(base_radius, [0.0, 0.0, 120.0, 120.0, 240.0, 240.0], half_b)
        platform = _ring(platform_radius, [-60.0, 60.0, 60.0, 180.0, 180.0, 300.0], half_p)
        return cls(base, platform, (0.0, 0.0, home_height))

    @classmethod
    def motion_simulator(cls) -> StewartGeometry:
        """Default geometry of the StewartPosture environment.

        ``symmetric(0.8, 0.5, radians(20), radians(20), 0.9)``.
        """
        return cls.symmetric(0.8, 0.5, math.radians(20.0), math.radians(20.0), 0.9)

    @classmethod
    def seed003_isolator(cls) -> StewartGeometry:
        """Parametric vibration-isolator model of seed 003.

        Base radius ``R_b = 0.18`` m, platform radius ``r_m = 0.17`` m, height ``t = 0.12`` m,
        ``θ_b = 0.3`` rad and ``θ_m = 0.5`` rad. The angles are read as the full angular
        separation of the two points of a pair, the convention of :meth:`symmetric`, so this is
        ``symmetric(0.18, 0.17, 0.3, 0.5, 0.12)``.
        """
        return cls.symmetric(0.18, 0.17, 0.3, 0.5, 0.12)

    @classmethod
    def harib_srinivasan(cls) -> StewartGeometry:
        """Machine-tool geometry of seed 003, Tables 1–2 (Harib & Srinivasan 2003).

        The published pose is ``q = [0.2, 0.3, -0.4, 0.1, -1.4, 0.1]``: position (m), then z-x-z
        Euler angles (rad) with ``R = zxz_to_matrix(phi, theta, psi)`` (seed 003 Eq. 3); Table 3
        gives its leg lengths ``[3.0508, 3.2324, 3.2997, 3.4560, 3.5797, 3.6935]`` m.

        Notes
        -----
        Table 2 prints ``U = -0.1125`` for platform point ``b6``; that is a typo: it makes ``b6``
        coincide with ``b5``, breaks the hexagonal symmetry of the other five points, and makes
        leg 6 come out 3.6876 m instead of Table 3's 3.6935 m. With ``U = +0.1125``, the value
        used here, the six legs match Table 3 within 6e-5 m. The home position is the published
        pose's position with the identity rotation, a well-conditioned pose.
        """
        base = [
            [1.7580, 2.8, -1.015],
            [1.6021, 3.07, -0.925],
            [-1.7580, 2.8, -1.015],
            [-1.6021, 3.07, -0.925],
            [0.0, 2.8, 2.03],
            [0.0, 3.07, 1.85],
        ]
        platform = [
            [0.225, 0.0, -0.228],
            [0.1125, 0.1949, -0.228],
            [-0.1125, 0.1949, -0.228],
            [-0.225, 0.0, -0.228],
            [-0.1125, -0.1949, -0.228],
            [0.1125, -0.1949, -0.228],
        ]
        return cls(base, platform, (0.2, 0.3, -0.4))

    # ---------------------------------------------------------------------- inverse kinematics

    def _legs(self, position: FloatArray, rotation: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
        """Unvalidated ``(R b_i, L_i, |L_i|)`` for the hot path."""
        rotated = self.platform_points @ rotation.T
        legs = rotated + (position - self.base_points)
        lengths = np.sqrt(np.einsum("ij,ij->i", legs, legs))
        return rotated, legs, lengths

    def _jacobian(self, rotated: FloatArray, legs: FloatArray, lengths: FloatArray) -> FloatArray:
        """Unvalidated Jacobian from the pieces returned by :meth:`_legs`."""
        directions = legs / lengths[:, None]
        return np.concatenate((directions, cross_rows(rotated, directions)), axis=1)

    def _pose(self, position: ArrayLike, rotation: ArrayLike) -> tuple[FloatArray, FloatArray]:
        return (
            _as_array(position, (3,), "position", ValueError),
            _as_array(rotation, (3, 3), "rotation", ValueError),
        )

    def leg_parts(
        self, position: ArrayLike, rotation: ArrayLike, checked: bool = True
    ) -> tuple[FloatArray, ...]:
        """``(R b_i, L_i, |L_i|)``, the pieces :meth:`jacobian_of_parts` and a caller's own
        leg arithmetic share, computed once; ``checked`` False takes a pose that is already a
        float (3,) position and (3, 3) rotation (a simulator's state) as it is."""
        if not checked:
            return self._legs(position, rotation)  # type: ignore[arg-type]
        return self._legs(*self._pose(position, rotation))

    def jacobian_of_parts(self, parts: tuple[FloatArray, ...]) -> FloatArray:
        """:meth:`jacobian` from :meth:`leg_parts`."""
        return self._jacobian(*parts)

    def leg_vectors(self, position: ArrayLike, rotation: ArrayLike) -> FloatArray:
        """Leg vectors ``L_i = p + R b_i - a_i`` (world frame), shape (6, 3)."""
        return self._legs(*self._pose(position, rotation))[1]

    def leg_lengths(self, position: ArrayLike, rotation: ArrayLike) -> FloatArray:
        """Leg lengths ``|L_i|`` (inverse kinematics), shape (6,)."""
        return self._legs(*self._pose(position, rotation))[2]

    def leg_directions(self, position: ArrayLike, rotation: ArrayLike) -> FloatArray:
        """Unit leg directions ``n_i = L_i / |L_i|``, base to platform, shape (6, 3)."""
        _, legs, lengths = self._legs(*self._pose(position, rotation))
        return legs / lengths[:, None]

    def jacobian(self, position: ArrayLike, rotation: ArrayLike) -> FloatArray:
        """Inverse-kinematics Jacobian, rows ``[n_i^T, ((R b_i) x n_i)^T]`` (seed 003 Eq. 11).

        Parameters
        ----------
        position : array_like, shape (3,)
            Platform reference point in the world frame.
        rotation : array_like, shape (3, 3)
            Body-to-world rotation matrix.

        Returns
        -------
        ndarray, shape (6, 6)
            ``J`` with ``l_dot = J @ [v; omega]`` (``v`` of the reference point and ``omega``
            both in world coordinates). ``J.T @ f`` is the wrench ``[force; torque]`` (world
            frame, torque about the reference point) of the leg forces ``f``.
        """
        return self._jacobian(*self._legs(*self._pose(position, rotation)))

    # ---------------------------------------------------------------------- forward kinematics

    def forward_kinematics(
        self, leg_lengths: ArrayLike, *guess: ArrayLike | None, **newton: Any
    ) -> tuple[FloatArray, FloatArray]:
        """Platform pose with the given leg lengths, by Newton–Raphson on SO(3).

        Parameters
        ----------
        leg_lengths : array_like, shape (6,)
            Target leg lengths, finite and > 0 (m).
        *guess
            ``initial_position, initial_rotation`` (either may also be given by name):
        initial_position : array_like, shape (3,), optional
            Initial guess (warm start), default :attr:`home_position`.
        initial_rotation : array_like, shape (3, 3), optional
            Initial guess of the rotation, default the identity.
        **newton
            ``tol`` (float, 1e-12): the convergence threshold on the largest leg-length
            residual (m); ``max_iterations`` (int, 50): the most Newton steps taken.

        Returns
        -------
        position : ndarray, shape (3,)
        rotation : ndarray, shape (3, 3)

        Raises
        ------
        ValueError
            Wrong shapes, non-finite values, non-positive leg lengths or a non-orthonormal
            ``initial_rotation``.
        ForwardKinematicsError
            No convergence within ``max_iterations``, or an ill-conditioned Jacobian (1-norm
            condition number above 1e10) on the way.

        Notes
        -----
        Each step solves ``J Δ = l_target - l(p, R)``, then ``p += Δ[:3]`` and
        ``R = so3_exp(Δ[3:]) @ R``. The solution found is the assembly mode nearest the initial
        guess, so warm-start from the previous pose inside a control loop.
        """
        position, rotation, _, _ = self.forward_kinematics_with_info(leg_lengths, *guess, **newton)
        return position, rotation

    def forward_kinematics_with_info(
        self,
        leg_lengths: ArrayLike,
        initial_position: ArrayLike | None = None,
        initial_rotation: ArrayLike | None = None,
        *,
        tol: float = 1e-12,
        max_iterations: int = 50,
    ) -> tuple[FloatArray, FloatArray, int, float]:
        """:meth:`forward_kinematics`, also returning the Newton steps taken and the residual.

        Returns
        -------
        position : ndarray, shape (3,)
        rotation : ndarray, shape (3, 3)
        iterations : int
            Newton steps taken (0 when the initial guess already meets ``tol``).
        residual : float
            Largest absolute leg-length error at the returned pose (m).
        """
        if max_iterations < 0:
            raise ValueError(f"max_iterations must be >= 0, got {max_iterations}")
        target = _as_array(leg_lengths, (N_LEGS,), "leg_lengths", ValueError)
        if target.min() <= 0.0:
            raise ValueError(f"leg_lengths must be > 0, got {target.tolist()}")
        position, rotation = self._initial_pose(initial_position, initial_rotation)
        for iteration in range(max_iterations + 1):
            rotated, legs, lengths = self._legs(position, rotation)
            error = target - lengths
            residual = float(abs(error).max())
            if residual <= tol:
                return position, _reorthonormalise(rotation), iteration, residual
            if iteration == max_iterations or not math.isfinite(residual):
                break
            step = self._newton_step(self._jacobian(rotated, legs, lengths), error, iteration)
            position = position + step[:3]
            rotation = so3_exp(step[3:]) @ rotation
        raise ForwardKinematicsError(
            f"forward kinematics did not converge after {iteration} iterations: residual "
            f"{residual:.3g} m > tol {tol:.3g} m, Jacobian condition number "
            f"{self._condition(position, rotation):.3g}"
        )

    def _initial_pose(
        self, initial_position: ArrayLike | None, initial_rotation: ArrayLike | None
    ) -> tuple[FloatArray, FloatArray]:
        if initial_position is None:
            position = np.array(self.home_position)
        else:
            position = _as_array(initial_position, (3,), "initial_position", ValueError)
        if initial_rotation is None:
            return position, np.eye(3)
        rotation = _as_array(initial_rotation, (3, 3), "initial_rotation", ValueError)
        if abs(rotation.T @ rotation - _EYE3).max() > 1e-6:
            raise ValueError("initial_rotation must be a rotation matrix (orthonormal)")
        return position, rotation

    @staticmethod
    def _newton_step(J: FloatArray, error: FloatArray, iteration: int) -> FloatArray:
        """``J^-1 error``, raising when ``J`` is (numerically) singular."""
        try:
            J_inv = np.linalg.inv(J)
            # Cheap 1-norm condition number; the SVD-based np.linalg.cond costs ~3x more.
            condition = abs(J).sum(axis=0).max() * abs(J_inv).sum(axis=0).max()
        except np.linalg.LinAlgError:
            condition = math.inf
        if not condition <= _FK_MAX_CONDITION:
            raise ForwardKinematicsError(
                f"forward kinematics hit a singular Jacobian after {iteration} iterations: "
                f"residual {abs(error).max():.3g} m, Jacobian condition number "
                f"{condition:.3g} > {_FK_MAX_CONDITION:g}"
            )
        return J_inv @ error

    def _condition(self, position: FloatArray, rotation: FloatArray) -> float:
        """2-norm condition number of the Jacobian (inf where it is undefined), for messages."""
        with np.errstate(all="ignore"):
            J = self._jacobian(*self._legs(position, rotation))
        if not np.all(np.isfinite(J)):
            return math.inf
        return float(np.linalg.cond(J))


def _reorthonormalise(rotation: FloatArray) -> FloatArray:
    """One Newton step of the polar decomposition, removing round-off drift from a rotation."""
    return 1.5 * rotation - 0.5 * (rotation @ rotation.T @ rotation)
