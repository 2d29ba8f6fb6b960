"""URDF text for the open-chain part of a U-P-S Stewart platform and for its moving platform.

URDF cannot describe a closed loop, so the legs are one fixed-base robot (six chains of revolute,
revolute, prismatic) and the platform is a separate free body; the simulator closes each loop with a
point-to-point constraint. Links carry visual shapes only: no collision shapes means no contact
computations at all, which is what a Stewart platform in its workspace needs.
"""

from __future__ import annotations

from typing import Protocol

import numpy as np

from stewart_gym.models.kinematics import StewartGeometry
from stewart_gym.models.platform_model import StewartPlatformModel
from stewart_gym.models.rotations import FloatArray, matrix_to_rpy
from stewart_gym.models.servo_platform_model import ServoPlatformModel


class _HasHomeGeometry(Protocol):
    @property
    def geometry(self) -> StewartGeometry: ...
    @property
    def home_position(self) -> FloatArray: ...


def leg_home_frames(model: _HasHomeGeometry) -> FloatArray:
    """Rotation of each leg's universal-joint frame (z along the leg at home), shape (6, 3, 3);
    ``model`` is anything with a ``geometry`` and a ``home_position`` (a platform model).

    Joint 1 turns about that frame's x axis, joint 2 about the rotated y axis; with both at zero
    the leg points along z. The x axis is horizontal, so neither joint starts near a singularity.
    """
    geometry = model.geometry
    directions = geometry.leg_directions(model.home_position, np.eye(3))
    frames = np.empty((6, 3, 3))
    for i, z in enumerate(directions):
        x = np.cross([0.0, 1.0, 0.0], z) if abs(z[1]) < 0.9 else np.cross(z, [1.0, 0.0, 0.0])
        x /= np.linalg.norm(x)
        frames[i] = np.column_stack((x, np.cross(z, x), z))
    return frames


def _inertial(mass: float, com_z: float, ixx: float, iyy: float, izz: float) -> str:
    return (
        f'<inertial><origin xyz="0 0 {com_z:.9g}"/><mass value="{mass:.9g}"/>'
        f'<inertia ixx="{ixx:.9g}" iyy="{iyy:.9g}" izz="{izz:.9g}" ixy="0" ixz="0" iyz="0"/>'
        "</inertial>"
    )


def _cylinder_visual(length: float, radius: float, center_z: float, rgba: str) -> str:
    return (
        f'<visual><origin xyz="0 0 {center_z:.9g}"/><geometry><cylinder length="{length:.9g}" '
        f'radius="{radius:.9g}"/></geometry><material name="m{rgba.replace(" ", "_")}">'
        f'<color rgba="{rgba}"/></material></visual>'
    )


def _rod_like(mass: float, length: float, radius: float) -> tuple[float, float]:
    """Transverse and axial moments of a solid cylinder about its centre of mass."""
    return mass * (3.0 * radius**2 + length**2) / 12.0, 0.5 * mass * radius**2


def legs_urdf(model: StewartPlatformModel) -> str:
    """URDF of the base and the six leg chains (joint names ``u1_i``, ``u2_i``, ``slide_i``).

    The prismatic joint variable equals the leg length: the rod's link frame sits at the centre of
    the platform's spherical joint, ``slide_i`` metres up the leg axis from the universal joint.
    """
    legs = model.legs
    base_radius = float(np.max(np.linalg.norm(model.geometry.base_points[:, :2], axis=1)))
    parts = [
        '<robot name="stewart_legs"><link name="base">'
        + _inertial(0.0, 0.0, 0.0, 0.0, 0.0)
        + _cylinder_visual(0.03, base_radius * 1.1, -0.015, "0.3 0.3 0.3 1")
        + "</link>"
    ]
    cyl_t, cyl_a = _rod_like(legs.cylinder_mass, legs.cylinder_length, legs.radius)
    rod_t, rod_a = _rod_like(legs.rod_mass, legs.rod_length, 0.6 * legs.radius)
    yoke_i = legs.yoke_mass * legs.radius**2 / 3.0
    for i, (point, frame) in enumerate(zip(model.geometry.base_points, leg_home_frames(model), strict=True)):
        roll, pitch, yaw = matrix_to_rpy(frame)
        xyz = " ".join(f"{v:.12g}" for v in point)
        parts.append(
            f'<link name="yoke_{i}">{_inertial(legs.yoke_mass, 0.0, yoke_i, yoke_i, yoke_i)}</link>'
            f'<link name="cylinder_{i}">'
            + _inertial(legs.cylinder_mass, legs.cylinder_length / 2, cyl_t, cyl_t, cyl_a)
            + _cylinder_visual(legs.cylinder_length, legs.radius, legs.cylinder_length / 2, "0.2 0.4 0.8 1")
            + "</link>"
            f'<link name="rod_{i}">'
            + _inertial(legs.rod_mass, -legs.rod_length / 2, rod_t, rod_t, rod_a)
            + _cylinder_visual(legs.rod_length, 0.6 * legs.radius, -legs.rod_length / 2, "0.8 0.8 0.8 1")
            + "</link>"
            f'<joint name="u1_{i}" type="continuous"><parent link="base"/><child link="yoke_{i}"/>'
            f'<origin xyz="{xyz}" rpy="{roll:.12g} {pitch:.12g} {yaw:.12g}"/><axis xyz="1 0 0"/>'
            "</joint>"
            f'<joint name="u2_{i}" type="continuous"><parent link="yoke_{i}"/>'
            f'<child link="cylinder_{i}"/><origin xyz="0 0 0"/><axis xyz="0 1 0"/></joint>'
            f'<joint name="slide_{i}" type="prismatic"><parent link="cylinder_{i}"/>'
            f'<child link="rod_{i}"/><origin xyz="0 0 0"/><axis xyz="0 0 1"/>'
            '<limit lower="1" upper="-1" effort="0" velocity="0"/></joint>'
        )
    parts.append("</robot>")
    # one line per leg: PyBullet's URDF reader failed to parse the one-line text of some leg
    # masses (a rod of 3.3 kg: XML_ERROR_PARSING_ATTRIBUTE at 8.7 kB on one line)
    return "\n".join(parts)


def platform_urdf(
    model: StewartPlatformModel | ServoPlatformModel,
    *,
    name: str = "stewart_platform",
    thickness: float = 0.04,
    overhang: float = 1.05,
) -> str:
    """URDF of the moving platform: one free link whose frame is its centre of mass, drawn as a disc
    ``thickness`` thick reaching ``overhang`` times past the joints."""
    ixx, iyy, izz = model.platform_inertia
    radius = float(np.max(np.linalg.norm(model.geometry.platform_points[:, :2], axis=1)))
    return (
        f'<robot name="{name}"><link name="platform">'
        + _inertial(model.platform_mass, 0.0, ixx, iyy, izz)
        + _cylinder_visual(thickness, radius * overhang, thickness / 2, "0.9 0.5 0.1 1")
        + "</link></robot>"
    )
