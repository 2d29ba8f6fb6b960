"""PyBullet simulation of the PUMA 560 with motor armature and joint friction emulated exactly.

PyBullet has no armature (rotor inertia reflected through the gears). Each physics step reads
the joint state, takes the links' mass matrix M(q) and bias h(q, q̇) from PyBullet (of the body
actually loaded, so a perturbed truth is honoured), computes the acceleration the arm with
armature J_a would have, ``q̈* = (M + J_a)⁻¹(τ + τ_f − h)``, and sends ``τ + τ_f − J_a q̈*``: PyBullet's
own step then produces exactly q̈*.

Friction τ_f is viscous plus Coulomb, ``-(B q̇ + Tc± sign q̇)``. Where a joint at rest, or one that
would stop or reverse within the physics step, needs less than the Coulomb level to stop, the
friction is the torque that stops it (stiction): the stuck joints' torques are solved together,
given the sliding joints' Coulomb torques, then capped at the Coulomb levels (exact unless a cap
binds while several joints stick in the same step).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.linalg import lapack

from stewart_gym.models.puma560 import Puma560Model
from stewart_gym.sim.bullet_sim import BulletSim, readonly
from stewart_gym.sim.quiet import pybullet

FloatArray = np.ndarray
_TORQUE = pybullet.TORQUE_CONTROL
# Cholesky factor and solve of the 6x6 joint-space inertia (LAPACK without numpy's
# per-call overhead, which would be a third of a physics step).
_potrf, _potrs = lapack.dpotrf, lapack.dpotrs


@dataclass(frozen=True)
class PumaState:
    """What the simulated arm is doing, published as ``sim.state`` after every reset, step and
    restore; arrays are read-only and each step publishes a new snapshot.

    Attributes
    ----------
    joint_positions, joint_velocities
        Joint angles (rad) and rates (rad/s).
    joint_torques
        Motor torques held during the last control step, N m.
    """

    joint_positions: FloatArray
    joint_velocities: FloatArray
    joint_torques: FloatArray


@dataclass
class PumaSnapshot:
    """A saved state: PyBullet's own plus the Python-side disturbance and last torques."""

    bullet_state: int
    disturbance: FloatArray
    torques: FloatArray


class Puma560Sim(BulletSim):
    """The arm in its own PyBullet client.

    Parameters
    ----------
    model
        Nominal model: physics step, armature, friction and the joint count come from it.
    urdf_text
        URDF of the simulated truth (default: the shipped asset).
    gui
        Open the PyBullet GUI instead of the headless DIRECT server.
    """

    def __init__(self, model: Puma560Model, urdf_text: str | None = None, *, gui: bool = False) -> None:
        super().__init__(physics_dt=model.physics_dt, gravity=model.gravity, gui=gui)
        self.model = model
        c = self.client
        self._body = self._load(urdf_text)
        self._joints = list(range(6))
        self.free_joints(self._body, self._joints, maxJointVelocity=1000.0)
        self._armature = model.armature.copy()
        self._viscous = model.viscous_friction.copy()
        self._coulomb_pos = model.coulomb_positive.copy()
        self._coulomb_neg = np.abs(model.coulomb_negative)
        self._coulomb_pos_neg = -self._coulomb_pos  # friction torque while q̇ > 0
        self._eye = np.eye(6, order="F")
        self._armature_matrix = np.diag(self._armature)
        self._rhs = np.zeros((6, 2), order="F")
        self._zeros = [0.0] * 6
        # bound calls, looked up once (the client's attribute lookup costs more than cheap calls)
        self._mass_matrix = c.calculateMassMatrix
        self._inverse_dynamics = c.calculateInverseDynamics
        self._disturbance = np.zeros(6)
        self._torques = np.zeros(6)
        self._friction = np.zeros(6)
        self.reset(np.zeros(6))

    def _load(self, urdf_text: str | None) -> int:
        if urdf_text is None:
            from stewart_gym.assets import puma560_urdf

            with open(puma560_urdf(), encoding="utf-8") as f:
                urdf_text = f.read()
        return self.load_urdf_text(urdf_text, fixed_base=True, name="puma560.urdf")

    # ----------------------------------------------------------------- state
    def reset(self, q: FloatArray, qd: FloatArray | None = None) -> None:
        """Put the arm at joint angles ``q`` (rad) and rates ``qd`` (rad/s); clears disturbances."""
        c = self.client
        qd = np.zeros(6) if qd is None else qd
        for j in range(6):
            c.resetJointState(self._body, j, float(q[j]), float(qd[j]))
        self._disturbance = np.zeros(6)
        self._torques = np.zeros(6)
        self._friction = np.zeros(6)
        self._read_state()

    def set_disturbance(self, torques: FloatArray) -> None:
        """External joint torques (N m) added to the motor torques every physics step until changed."""
        self._disturbance = np.asarray(torques, dtype=float).copy()

    # ----------------------------------------------------------------- stepping
    def _physics_step(self, tau: FloatArray, dt: float) -> None:
        """One physics step with motor torques ``tau`` (N m, already saturated)."""
        body, joints = self._body, self._joints
        states = self._joint_states(body, joints)
        q = [s[0] for s in states]
        qd_list = [s[1] for s in states]
        qd = np.array(qd_list)
        inertia = np.array(self._mass_matrix(body, q))
        inertia += self._armature_matrix  # M + J_a
        rhs = self._rhs  # columns: free torque without Coulomb friction, Coulomb friction
        rhs[:, 0] = tau - np.array(self._inverse_dynamics(body, q, qd_list, self._zeros)) - self._viscous * qd
        coulomb = np.where(qd > 0.0, self._coulomb_pos_neg, self._coulomb_neg)
        rhs[:, 1] = coulomb
        factor = _potrf(inertia)[0]
        solution = _potrs(factor, rhs)[0]
        a0 = solution[:, 0]
        acceleration = a0 + solution[:, 1]
        sticks = (qd + dt * acceleration) * qd <= 0.0  # at rest, or stopping/reversing within the step
        if sticks.any():
            coulomb, acceleration = self._stiction(inertia, factor, a0, qd, coulomb, sticks, dt)
        friction = coulomb - self._viscous * qd
        self._set_motors(
            body, joints, _TORQUE, forces=(tau + friction - self._armature * acceleration).tolist()
        )
        self._step_physics()
        self._friction = friction

    def _stiction(
        self,
        inertia: FloatArray,
        factor: FloatArray,
        a0: FloatArray,
        qd: FloatArray,
        coulomb: FloatArray,
        sticks: FloatArray,
        dt: float,
    ) -> tuple[FloatArray, FloatArray]:
        """The stuck joints' friction stops them, given the sliding joints' Coulomb torque:
        solve ``(M + J_a)⁻¹[S, S] f_S = -(q̇_S / dt + a_S)``, then cap at the Coulomb levels.
        Returns the friction's Coulomb part and the resulting acceleration."""
        if sticks.all():  # the block is the whole inverse, whose inverse is M + J_a
            stop = inertia @ (-(qd / dt + a0))
            coulomb = np.minimum(np.maximum(stop, self._coulomb_pos_neg), self._coulomb_neg)
            return coulomb, a0 + _potrs(factor, coulomb)[0]
        inverse = _potrs(factor, self._eye)[0]  # (M + J_a)⁻¹
        coulomb[sticks] = 0.0
        sliding = a0 + inverse @ coulomb
        target = -(qd[sticks] / dt + sliding[sticks])
        block = inverse[np.ix_(sticks, sticks)]
        stop = target / block[0, 0] if block.shape[0] == 1 else np.linalg.solve(block, target)
        coulomb[sticks] = np.minimum(
            np.maximum(stop, self._coulomb_pos_neg[sticks]), self._coulomb_neg[sticks]
        )
        return coulomb, a0 + inverse @ coulomb

    def step(self, command: FloatArray, substeps: int) -> None:
        """Hold the motor torques of the normalised ``command`` (``±1`` is the joint's
        ``torque_limit``, N m; already saturated) for ``substeps`` physics steps."""
        self.check_open()  # the bound calls below would raise a bare pybullet.error once closed
        torques = self.model.torque_limit * np.asarray(command, dtype=float)
        tau = torques + self._disturbance
        dt = self.physics_dt
        for _ in range(substeps):
            self._physics_step(tau, dt)
        self._torques = torques
        self._read_state()

    def step_bare(self, action: FloatArray, physics_steps: int) -> None:
        """The least work any controller of this arm needs: a constant normalised torque command
        through the armature and friction emulation (the plant itself), no observation. The
        benchmark's reference time."""
        self.check_open()
        tau = self.model.torque_limit * np.asarray(action, dtype=float)
        dt = self.physics_dt
        for _ in range(physics_steps):
            self._physics_step(tau, dt)
        self._read_state()

    def _read_state(self) -> None:
        states = self._joint_states(self._body, self._joints)
        self.state = PumaState(
            joint_positions=readonly(np.array([s[0] for s in states])),
            joint_velocities=readonly(np.array([s[1] for s in states])),
            joint_torques=readonly(self._torques.copy()),
        )

    # ----------------------------------------------------------------- accessors
    def friction_torques(self) -> FloatArray:
        """Friction torques of the last physics step, N m."""
        return self._friction.copy()

    def body_mass_matrix(self, q: FloatArray) -> FloatArray:
        """PyBullet's rigid-body mass matrix of the loaded body at ``q`` (for tests)."""
        return np.array(self.client.calculateMassMatrix(self._body, [float(x) for x in q]))

    def body_inverse_dynamics(self, q: FloatArray, qd: FloatArray, qdd: FloatArray) -> FloatArray:
        """PyBullet's rigid-body inverse dynamics of the loaded body (for tests)."""
        args = [[float(x) for x in v] for v in (q, qd, qdd)]
        return np.array(self.client.calculateInverseDynamics(self._body, *args))

    # ----------------------------------------------------------------- snapshots, rendering
    def save_state(self) -> PumaSnapshot:
        """Snapshot of the simulation; release it with :meth:`discard_state`."""
        return PumaSnapshot(self.client.saveState(), self._disturbance.copy(), self._torques.copy())

    def restore_state(self, snapshot: PumaSnapshot) -> None:
        """Return to a snapshot taken by :meth:`save_state`."""
        self.client.restoreState(stateId=snapshot.bullet_state)
        self._disturbance = snapshot.disturbance.copy()
        self._torques = snapshot.torques.copy()
        self._read_state()

    def render_rgb(self, width: int = 320, height: int = 240) -> np.ndarray:
        """An RGB image of the arm from PyBullet's software renderer, uint8 (H, W, 3)."""
        return self.render_camera([0.2, 0.0, 0.6], 2.2, yaw=50.0, width=width, height=height)
