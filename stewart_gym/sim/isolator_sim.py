"""PyBullet simulation of the seed 003 hexapod isolator on a shaking base.

Bodies: one multibody whose free root is the heavy base (``model.base_mass``, 1e3 kg) carrying six
leg chains — a universal joint at the base (two revolutes: the base-end spherical joint with the
leg's axial spin locked), the lower leg (actuator and force sensor), a prismatic joint, the upper
leg — and a separate free payload body. Each upper leg is pinned to the payload by a point-to-point
constraint (the payload-end spherical joint). The prismatic joint carries the leg element: spring
``k`` and damper ``c`` in parallel with the actuator force ``u``, applied as a joint force every
physics step, so the leg force on the payload is ``y = F0 - k (l - l0) - c l' + u`` (``F0`` the
static preload that holds the nominal payload at home). The collocated force sensor reads ``y``.

The base's motion is prescribed: every physics step it receives the force that gives it the
commanded acceleration (feed-forward ``M a`` and the weights it carries) plus a stiff PD on the
integrated trajectory; the isolator's reaction perturbs it by about m/M, and transmissibility is
computed from the base's measured motion, not the command. The commanded acceleration and its
integrated trajectory are evaluated in blocks of ``_BLOCK`` physics steps (vectorised, the same
numbers as step by step), so the per-physics-step Python is the leg elements and the base PD.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from types import SimpleNamespace
from typing import Any

import numpy as np

from stewart_gym.models.isolator import IsolatorModel
from stewart_gym.models.rotations import FloatArray, matrix_to_quaternion, matrix_to_rpy, wxyz_to_xyzw
from stewart_gym.records import frozen_record
from stewart_gym.sim.bullet_sim import BulletSim, readonly
from stewart_gym.sim.quiet import pybullet
from stewart_gym.sim.urdf_builder import leg_home_frames
from stewart_gym.validation import contains_nan

_BASE_PD = (4.0e5, 2.0e3)  # N/m and N s/m per 1000 kg: about 3 Hz, well under the isolator modes
_BLOCK = 1000  # physics steps of prescribed base motion evaluated at once


def _sampled_accelerations(excitation: Callable[[float], FloatArray] | Any, times: FloatArray) -> FloatArray:
    """``(len(times), 3)`` base accelerations: ``excitation.accelerations`` when it has one
    (:class:`~stewart_gym.tasks.excitation.BaseExcitation`), else the callable sample by sample."""
    vectorised = getattr(excitation, "accelerations", None)
    if vectorised is not None:
        return np.asarray(vectorised(times), dtype=float).reshape(len(times), 3)
    return np.array([excitation(float(t)) for t in times], dtype=float).reshape(len(times), 3)


def _inertial(mass: float, com_z: float, moments: tuple[float, float, float]) -> str:
    # ``rpy`` is written explicitly: without it PyBullet 3.2.7 zeroed the inertia of the last
    # upper leg of this URDF ("Bad inertia tensor properties ... upper_5"; which link moved with the
    # link order, not with the values). tests/test_vibration_env.py checks every link's inertia.
    ixx, iyy, izz = moments
    return (
        f'<inertial><origin xyz="0 0 {com_z:.9g}" rpy="0 0 0"/><mass value="{mass:.9g}"/>'
        f'<inertia ixx="{ixx:.9g}" iyy="{iyy:.9g}" izz="{izz:.9g}" ixy="0" ixz="0" iyz="0"/></inertial>'
    )


def _visual(length: float, radius: float, center_z: float, rgba: str) -> str:
    return (
        f'<visual><origin xyz="0 0 {center_z:.9g}"/><geometry><cylinder length="{length:.9g}" '
        f'radius="{radius:.9g}"/></geometry><material name="m{rgba.replace(" ", "_")}">'
        f'<color rgba="{rgba}"/></material></visual>'
    )


def isolator_legs_urdf(model: IsolatorModel) -> str:
    """URDF of the free base (root link) and the six U-P leg chains; ``slide_i`` is the leg length."""
    geometry = model.geometry
    length = float(model.leg_lengths()[0])
    half = 0.5 * length
    lower, upper = model.legs.lower_mass, model.legs.upper_mass
    radius = 0.008
    lower_t = lower * (3 * radius**2 + half**2) / 12.0
    upper_t = upper * (3 * radius**2 + half**2) / 12.0
    axial_l, axial_u = 0.5 * lower * radius**2, 0.5 * upper * radius**2
    # The base is a shaker table that holds its attitude: with the inertia of a 1000 kg, 0.18 m
    # plate (18 kg m²) the legs' reaction under the 20 g X ramp (about 230 N m) tilted it by 0.35
    # rad in 0.4 s. 1e5 times that inertia keeps the tilt below 1e-5 rad; translation is unchanged.
    base_i = 1.0e5 * model.base_mass * 0.18**2
    parts = [
        '<robot name="isolator_legs"><link name="base">'
        + _inertial(model.base_mass, 0.0, (0.55 * base_i, 0.55 * base_i, base_i))
        + _visual(0.02, 0.2, -0.01, "0.3 0.3 0.3 1")
        + "</link>"
    ]
    frames = leg_home_frames(SimpleNamespace(geometry=geometry, home_position=geometry.home_position))
    for i, (point, frame) in enumerate(zip(geometry.base_points, frames, strict=True)):
        roll, pitch, yaw = matrix_to_rpy(frame)
        xyz = " ".join(f"{v:.12g}" for v in point)
        parts.append(
            f'<link name="yoke_{i}">{_inertial(1e-3, 0.0, (1e-7, 1e-7, 1e-7))}</link>'
            f'<link name="lower_{i}">{_inertial(lower, half / 2, (lower_t, lower_t, axial_l))}'
            f"{_visual(half, radius, half / 2, '0.2 0.4 0.8 1')}</link>"
            f'<link name="upper_{i}">{_inertial(upper, -half / 2, (upper_t, upper_t, axial_u))}'
            f"{_visual(half, 0.6 * radius, -half / 2, '0.8 0.8 0.8 1')}</link>"
            f'<joint name="u1_{i}" type="continuous"><parent link="base"/><child link="yoke_{i}"/>'
            f'<origin xyz="{xyz}" rpy="{roll:.12g} {pitch:.12g} {yaw:.12g}"/><axis xyz="1 0 0"/></joint>'
            f'<joint name="u2_{i}" type="continuous"><parent link="yoke_{i}"/><child link="lower_{i}"/>'
            '<origin xyz="0 0 0"/><axis xyz="0 1 0"/></joint>'
            f'<joint name="slide_{i}" type="prismatic"><parent link="lower_{i}"/><child link="upper_{i}"/>'
            '<origin xyz="0 0 0"/><axis xyz="0 0 1"/><limit lower="1" upper="-1" effort="0" velocity="0"/>'
            "</joint>"
        )
    parts.append("</robot>")
    return "".join(parts)


def payload_urdf(mass: float, inertia: FloatArray) -> str:
    """URDF of the payload: one free link whose frame is its centre of mass."""
    ixx, iyy, izz = (float(v) for v in inertia)
    return (
        '<robot name="isolator_payload"><link name="payload">'
        + _inertial(mass, 0.0, (ixx, iyy, izz))
        + _visual(0.02, 0.19, 0.0432, "0.9 0.5 0.1 1")
        + "</link></robot>"
    )


@dataclass(frozen=True)
class IsolatorState:
    """What the simulated isolator is doing, published as ``sim.state`` after every reset and
    control step; arrays are read-only and each step publishes a new snapshot.

    Attributes
    ----------
    time
        Physics steps since reset times ``physics_dt``, s.
    leg_forces
        Leg forces on the payload along each leg (N, compression positive), preload included: what
        the collocated force sensors read, at the last physics step.
    leg_deformations
        Leg length minus its home length (m, extension positive).
    payload_acceleration, base_acceleration
        Mean centre-of-mass accelerations over the last control step (m/s², world).
    payload_angular_acceleration
        Mean payload angular acceleration over the last control step (rad/s², world).
    payload_angular_velocity
        Payload angular velocity (rad/s, world), what the IMU's gyroscope reads.
    payload_offset, payload_rotation
        Payload centre-of-mass position relative to the base, minus home (m), and its rotation.
    actuator_forces
        The actuators' forces held during the last control step (N, extension positive): the
        normalised command times ``force_limit``.
    """

    time: float
    leg_forces: FloatArray
    leg_deformations: FloatArray
    payload_acceleration: FloatArray
    base_acceleration: FloatArray
    payload_angular_acceleration: FloatArray
    payload_angular_velocity: FloatArray
    payload_offset: FloatArray
    payload_rotation: FloatArray
    actuator_forces: FloatArray


class IsolatorSim(BulletSim):
    """The isolator in its own PyBullet client.

    Parameters
    ----------
    model
        Nominal model (geometry, legs, time steps).
    payload_mass_scale
        Simulated payload mass and inertia relative to the nominal (``uncertainty`` scenario).
    solver_iterations
        Constraint-solver iterations per physics step.
    gui
        Open the PyBullet GUI instead of the DIRECT server.
    """

    def __init__(
        self,
        model: IsolatorModel,
        *,
        payload_mass_scale: float = 1.0,
        solver_iterations: int = 30,
        gui: bool = False,
    ) -> None:
        super().__init__(
            physics_dt=model.physics_dt, gravity=model.gravity, solver_iterations=solver_iterations, gui=gui
        )
        self.model = model
        c = self.client
        payload = model.payload
        self.payload_mass = payload.mass * payload_mass_scale
        inertia = np.asarray(payload.inertia, dtype=float) * payload_mass_scale
        self._legs = self.load_urdf_text(isolator_legs_urdf(model), fixed_base=False, name="legs.urdf")
        self._payload = self.load_urdf_text(
            payload_urdf(self.payload_mass, inertia), fixed_base=False, name="payload.urdf"
        )
        self._slides = [3 * i + 2 for i in range(6)]
        self.free_joints(self._legs, list(range(18)))
        self.free_joints(self._payload, [])
        for i in range(18):
            c.setCollisionFilterPair(self._legs, self._payload, i, -1, 0)
        com = model.com_offset
        pivot = 0.25 * float(model.leg_lengths()[0])  # joint centre in the upper leg's COM frame
        for slide, b in zip(self._slides, model.geometry.platform_points, strict=True):
            c.createConstraint(
                self._legs, slide, self._payload, -1, pybullet.JOINT_POINT2POINT,
                [0.0, 0.0, 0.0], [0.0, 0.0, pivot], (b - com).tolist(),
            )  # fmt: skip
        self._frames = leg_home_frames(
            SimpleNamespace(geometry=model.geometry, home_position=model.geometry.home_position)
        )
        self._rest = model.leg_lengths()
        self._home = model.home_position
        self._preload = (
            model.static_leg_forces() + model.legs.upper_mass * model.gravity * model.leg_directions()[:, 2]
        )
        self._k = model.legs.stiffness
        self._c = model.leg_damping
        carried = self.payload_mass + 6 * (model.legs.lower_mass + model.legs.upper_mass + 1e-3)
        self._base_weight = np.array([0.0, 0.0, (model.base_mass + carried) * model.gravity])
        self._excitation: Callable[[float], FloatArray] | Any = lambda t: np.zeros(3)
        mass = model.base_mass
        self._kp, self._kd = (g * mass / 1000.0 for g in _BASE_PD)
        self._preload_list = self._preload.tolist()
        #: each payload joint from the payload's centre of mass, payload axes (the gaps' arms)
        self._joint_arm_rows = (model.geometry.platform_points - model.com_offset).tolist()
        self._rest_list = self._rest.tolist()
        self._wrench = np.zeros(6)
        self._wrench_on = False
        self._command = np.zeros(6)
        self.reset()

    # ----------------------------------------------------------------- state
    def reset(
        self,
        excitation: Callable[[float], FloatArray] | Any | None = None,
        offset: FloatArray | None = None,
        rotation: FloatArray | None = None,
        velocity: FloatArray | None = None,
        angular_velocity: FloatArray | None = None,
    ) -> None:
        """Base at the origin at rest; payload at home plus ``offset`` (m), ``rotation`` and twist
        (world axes), legs on it; the base will follow ``excitation(t)`` (m/s²): a callable of
        time, or an object with ``accelerations(times)`` (vectorised, e.g. a ``BaseExcitation``)."""
        c = self.client
        rotation = np.eye(3) if rotation is None else np.asarray(rotation, dtype=float)
        offset = np.zeros(3) if offset is None else np.asarray(offset, dtype=float)
        v = np.zeros(3) if velocity is None else np.asarray(velocity, dtype=float)
        w = np.zeros(3) if angular_velocity is None else np.asarray(angular_velocity, dtype=float)
        geometry = self.model.geometry
        origin = geometry.home_position + offset
        vectors = geometry.leg_vectors(origin, rotation)
        lengths = np.linalg.norm(vectors, axis=1)
        local = np.einsum("kji,kj->ki", self._frames, vectors / lengths[:, None])
        u2 = np.arcsin(np.clip(local[:, 0], -1.0, 1.0))
        u1 = np.arctan2(-local[:, 1], local[:, 2])
        arms = geometry.platform_points @ rotation.T
        point_velocity = v + np.cross(w, arms - rotation @ self.model.com_offset)
        directions = vectors / lengths[:, None]
        rates = np.einsum("ij,ij->i", point_velocity, directions)
        c.resetBasePositionAndOrientation(self._legs, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0])
        c.resetBaseVelocity(self._legs, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0])
        for i in range(6):
            c.resetJointState(self._legs, 3 * i, float(u1[i]), 0.0)
            c.resetJointState(self._legs, 3 * i + 1, float(u2[i]), 0.0)
            c.resetJointState(self._legs, 3 * i + 2, float(lengths[i]), float(rates[i]))
        com = origin + rotation @ self.model.com_offset
        c.resetBasePositionAndOrientation(
            self._payload, com.tolist(), wxyz_to_xyzw(matrix_to_quaternion(rotation))
        )
        c.resetBaseVelocity(self._payload, v.tolist(), w.tolist())
        if excitation is not None:
            self._excitation = excitation
        self._n = 0  # physics steps since reset
        self._t = 0.0
        self._base_reference = np.zeros(6)  # position, velocity of the prescribed base motion
        self._block_start = 0
        self._block: list[list[float]] = []  # base push feed-forward per physics step
        self._wrench = np.zeros(6)
        self._wrench_on = False
        self._command = readonly(np.zeros(6))
        self._lengths = lengths
        self._rates = rates
        self._forces = self._leg_forces(lengths, rates, np.zeros(6))
        self._last_forces = self._forces.tolist()
        self._read_bodies()
        self._last_velocities = self._velocities
        self._accelerations = readonly(np.zeros(9))
        self._publish()

    def set_external_wrench(self, force: FloatArray, torque: FloatArray) -> None:
        """Force (N) and torque (N m), world axes, at the payload's centre of mass, every physics step."""
        self._wrench = np.concatenate((np.asarray(force, float), np.asarray(torque, float)))
        self._wrench_on = bool(self._wrench.any())

    def _leg_forces(self, lengths: FloatArray, rates: FloatArray, command: FloatArray) -> FloatArray:
        return self._preload - self._k * (lengths - self._rest) - self._c * rates + command

    # ----------------------------------------------------------------- stepping
    def _fill_block(self) -> None:
        """Feed-forward of the base push for the next ``_BLOCK`` physics steps: ``M a + weights +
        kp p_ref + kd v_ref`` with ``a`` at each step's midpoint and the reference integrated as
        ``v += a dt; p += v dt`` (``np.cumsum`` accumulates in the same order as a loop)."""
        dt = self.physics_dt
        times = (self._n + 0.5 + np.arange(_BLOCK)) * dt
        acceleration = _sampled_accelerations(self._excitation, np.asarray(times, dtype=np.float64))
        reference = self._base_reference
        velocity = np.cumsum(np.vstack((reference[3:], acceleration * dt)), axis=0)
        position = np.cumsum(np.vstack((reference[:3], velocity[1:] * dt)), axis=0)
        feed = (self.model.base_mass * acceleration + self._base_weight) + (
            self._kp * position[:-1] + self._kd * velocity[:-1]
        )
        reference[:3], reference[3:] = position[-1], velocity[-1]
        self._block_start, self._block = self._n, feed.tolist()

    def _physics_steps(self, command: list[float], steps: int, wrench: bool) -> list:
        """``steps`` physics steps: leg elements (spring, damper, actuator ``command``) and the base
        push, both from one state read each step; returns the last leg states read."""
        self.check_open()
        legs, slides, control, world = self._legs, self._slides, pybullet.TORQUE_CONTROL, pybullet.WORLD_FRAME
        get_states, set_motors, step_physics = self._joint_states, self._set_motors, self._step_physics
        apply_force, base_velocity, base_pose = self._apply_force, self._base_velocity, self._base_pose
        preload, rest, k, damping = self._preload_list, self._rest_list, self._k, self._c
        kp, kd = self._kp, self._kd
        legs_input = tuple(zip(preload, rest, command, strict=True))
        load = (self._wrench[:3].tolist(), self._wrench[3:].tolist()) if wrench else ([], [])
        states: list = []
        for _ in range(steps):
            index = self._n - self._block_start
            if index >= len(self._block):
                self._fill_block()
                index = 0
            states = get_states(legs, slides)
            forces = [
                p - k * (s[0] - r) - damping * s[1] + u
                for s, (p, r, u) in zip(states, legs_input, strict=True)
            ]
            set_motors(legs, slides, control, forces=forces)
            feed = self._block[index]
            position = base_pose(legs)[0]
            velocity = base_velocity(legs)[0]
            push = [f - kp * x - kd * v for f, x, v in zip(feed, position, velocity, strict=True)]
            apply_force(legs, -1, push, position, world)
            if wrench:
                com = base_pose(self._payload)[0]
                apply_force(self._payload, -1, load[0], com, world)
                self._apply_torque(self._payload, -1, load[1], world)
            step_physics()
            self._n += 1
        self._t = self._n * self.physics_dt
        self._last_forces = forces if steps else self._last_forces
        return states

    def step(self, command: FloatArray, substeps: int) -> None:
        """Hold the normalised actuator command (``±1`` is ``±force_limit`` N, extension positive)
        for ``substeps`` physics steps."""
        self._command = readonly(self.model.force_limit * np.asarray(command, dtype=float))
        states = self._physics_steps(self._command.tolist(), substeps, self._wrench_on)
        if states:
            self._lengths, self._rates, self._forces = np.array(
                ([s[0] for s in states], [s[1] for s in states], self._last_forces)
            )
        self._finish_control_step(substeps * self.physics_dt)

    def step_bare(self, command: FloatArray, physics_steps: int) -> None:
        """The least work any controller of this scene needs, the benchmark's reference time: every
        physics step the leg elements (spring, damper, actuator of the normalised ``command``) from
        one leg-state read, and the prescribed base motion (its push from one base-state read,
        feed-forward precomputed); no observation, no read-back of the payload."""
        forces = self.model.force_limit * np.asarray(command, dtype=float)
        self._physics_steps(forces.tolist(), physics_steps, False)

    def _read_bodies(self) -> None:
        # One read-only buffer of everything read, and views of it: the snapshot needs no copies.
        self.check_open()
        position, orientation = self._base_pose(self._payload)
        velocity, angular_velocity = self._base_velocity(self._payload)
        base_position = self._base_pose(self._legs)[0]
        base_velocity = self._base_velocity(self._legs)[0]
        rotation = self._quaternion_matrix(orientation)
        floats = (*velocity, *angular_velocity, *base_velocity, *position, *base_position, *rotation)
        #: what was read as Python floats: the payload's position at 9:12, its rotation by rows at
        #: 15:24 (the per-step loop-closure gap's arithmetic)
        self._body_floats = floats
        read = readonly(np.array(floats))
        self._velocities = read[0:9]  # payload linear, payload angular, base linear
        self._payload_velocity = read[0:3]
        self._payload_angular_velocity = read[3:6]
        self._base_velocity_now = read[6:9]
        self._payload_position = read[9:12]
        self._base_position = read[12:15]
        self._payload_rotation = read[15:24].reshape(3, 3)

    def _finish_control_step(self, interval: float) -> None:
        self._read_bodies()
        self._accelerations = readonly((self._velocities - self._last_velocities) / interval)
        self._last_velocities = self._velocities
        self._publish()

    def _publish(self) -> None:
        accelerations = self._accelerations
        self.state = frozen_record(
            IsolatorState,
            time=self._t,
            leg_forces=readonly(self._forces),
            leg_deformations=readonly(self._lengths - self._rest),
            payload_acceleration=accelerations[0:3],
            base_acceleration=accelerations[6:9],
            payload_angular_acceleration=accelerations[3:6],
            payload_angular_velocity=self._payload_angular_velocity,
            payload_offset=readonly(self._payload_position - self._base_position - self._home),
            payload_rotation=self._payload_rotation,
            actuator_forces=self._command,
        )

    # ----------------------------------------------------------------- accessors
    @property
    def time(self) -> float:
        """Simulated time since reset, physics steps times ``physics_dt``, s."""
        return self._t

    def loop_closure_gaps(self) -> FloatArray:
        """Distance between each upper leg's end and its payload joint, m."""
        return np.sqrt(np.array(self._squared_gaps()))

    def loop_closure_gap(self) -> float:
        """The largest of :meth:`loop_closure_gaps` (NaN if one is), m."""
        squared = self._squared_gaps()
        return math.nan if contains_nan(squared) else math.sqrt(max(squared))

    def _squared_gaps(self) -> list[float]:
        """The squared gaps on Python floats, leg by leg, from the upper legs' ends as PyBullet
        places them and the payload's pose as read (asked every control step: numpy's per-call
        overhead on (6, 3) arrays was most of their cost)."""
        self.check_open()
        values = self._body_floats
        px, py, pz = values[9:12]
        r00, r01, r02, r10, r11, r12, r20, r21, r22 = values[15:24]
        squared = []
        for link, (jx, jy, jz) in zip(
            self._link_states(self._legs, self._slides), self._joint_arm_rows, strict=True
        ):
            ex, ey, ez = link[4]  # the link frame's world position: the upper leg's end
            dx = ex - (px + (r00 * jx + r01 * jy + r02 * jz))
            dy = ey - (py + (r10 * jx + r11 * jy + r12 * jz))
            dz = ez - (pz + (r20 * jx + r21 * jy + r22 * jz))
            squared.append(dx * dx + dy * dy + dz * dz)
        return squared

    # ----------------------------------------------------------------- snapshots, rendering
    def render_rgb(self, width: int = 320, height: int = 240) -> np.ndarray:
        """An RGB image of the isolator from PyBullet's software renderer, uint8 (H, W, 3)."""
        target = self._base_position + np.array([0.0, 0.0, 0.06])
        return self.render_camera(target, 0.8, pitch=-25.0, width=width, height=height, near=0.02, far=10.0)
