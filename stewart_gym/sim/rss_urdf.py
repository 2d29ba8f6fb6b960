"""URDF text for the open-chain part of the 6-RSS servo platform (R-U-S legs) and its frames.

Each leg is servo revolute (``servo_i``) → arm → universal joint at the arm tip (``u1_i`` about an
axis near the servo axis, ``u2_i`` across it) → rod; the simulator pins the rod end to the free
platform with a point-to-point constraint (the ball joint). A universal joint at the arm end (as
seed 000 §1 prescribes) instead of a second ball leaves no free spin of the rod about its axis, so
the closed mechanism has exactly six degrees of freedom. Visual shapes only: no contacts at all.
"""

from __future__ import annotations

import numpy as np

from stewart_gym.models.rotations import FloatArray, matrix_to_rpy
from stewart_gym.models.servo_platform_model import ServoPlatformModel
from stewart_gym.sim.urdf_builder import _cylinder_visual, _inertial


def servo_frames(model: ServoPlatformModel) -> FloatArray:
    """Servo joint frames (6, 3, 3), columns ``[d_i, e_z, k_i]``: the joint turns about local z
    (the servo axis ``k_i``), and the arm points along local x."""
    geometry = model.geometry
    e_z = np.tile([0.0, 0.0, 1.0], (6, 1))
    return np.stack((geometry.arm_directions, e_z, geometry.servo_axes), axis=2)


def universal_frames(model: ServoPlatformModel) -> FloatArray:
    """Frames of the universal joints in their arm's frame (6, 3, 3): z along the rod at home,
    x (the first axis, ``u1``) the servo axis made perpendicular to the rod."""
    geometry = model.geometry
    home = model.home_position
    rods = geometry.rod_vectors(home, np.eye(3), geometry.home_angles)
    frames = np.empty((6, 3, 3))
    for i, (servo, rod) in enumerate(zip(servo_frames(model), rods, strict=True)):
        z = servo.T @ (rod / np.linalg.norm(rod))
        x = np.array([0.0, 0.0, 1.0]) - z[2] * z
        x /= np.linalg.norm(x)
        frames[i] = np.column_stack((x, np.cross(z, x), z))
    return frames


def _origin(xyz: FloatArray, rotation: FloatArray | None = None) -> str:
    rpy = np.zeros(3) if rotation is None else matrix_to_rpy(rotation)
    return f'<origin xyz="{" ".join(f"{v:.12g}" for v in xyz)}" rpy="{" ".join(f"{v:.12g}" for v in rpy)}"/>'


def _inertia_x(mass: float, ixx: float, iyy: float, izz: float, com: tuple[float, float, float]) -> str:
    return (
        f'<inertial><origin xyz="{com[0]:.9g} {com[1]:.9g} {com[2]:.9g}"/><mass value="{mass:.9g}"/>'
        f'<inertia ixx="{ixx:.9g}" iyy="{iyy:.9g}" izz="{izz:.9g}" ixy="0" ixz="0" iyz="0"/></inertial>'
    )


def _box_visual(size: tuple[float, float, float], center: tuple[float, float, float], rgba: str) -> str:
    return (
        f'<visual><origin xyz="{center[0]:.9g} {center[1]:.9g} {center[2]:.9g}"/><geometry>'
        f'<box size="{size[0]:.9g} {size[1]:.9g} {size[2]:.9g}"/></geometry>'
        f'<material name="m{rgba.replace(" ", "_")}"><color rgba="{rgba}"/></material></visual>'
    )


def servo_legs_urdf(model: ServoPlatformModel) -> str:
    """URDF of the base and six R-U-S leg chains (joints ``servo_i``, ``u1_i``, ``u2_i``).

    The arm link carries the reflected rotor inertia about the servo axis (exact for an arm on a
    fixed axis); its transverse moments are set to half that so the tensor keeps the triangle
    inequality (they never act: the arm turns about one axis only).
    """
    geometry, legs = model.geometry, model.legs
    h, s = geometry.arm_length, geometry.rod_length
    parts = [
        '<robot name="servo_legs"><link name="base">'
        + _inertial(0.0, 0.0, 0.0, 0.0, 0.0)
        + _cylinder_visual(0.01, 0.13, -0.02, "0.3 0.3 0.3 1")
        + "</link>"
    ]
    arm_axial = legs.arm_mass * h * h / 12.0 + model.servo.armature
    rod_t = legs.rod_mass * s * s / 12.0
    rod_a = 0.5 * legs.rod_mass * 0.002**2
    cross_i = legs.cross_mass * 0.004**2 / 6.0
    for i, (point, frame, joint) in enumerate(
        zip(geometry.servo_points, servo_frames(model), universal_frames(model), strict=True)
    ):
        parts.append(
            f'<link name="arm_{i}">'
            + _inertia_x(legs.arm_mass, arm_axial / 2 + 1e-9, arm_axial / 2 + 1e-9, arm_axial, (h / 2, 0, 0))
            + _box_visual((h, 0.006, 0.003), (h / 2, 0.0, 0.0), "0.8 0.8 0.8 1")
            + _box_visual((0.04, 0.02, 0.037), (0.0, -0.02, -0.02), "0.1 0.1 0.1 1")
            + "</link>"
            f'<link name="cross_{i}">'
            + _inertia_x(legs.cross_mass, cross_i, cross_i, cross_i, (0, 0, 0))
            + "</link>"
            f'<link name="rod_{i}">'
            + _inertia_x(legs.rod_mass, rod_t, rod_t, rod_a, (0.0, 0.0, s / 2))
            + _cylinder_visual(s, 0.002, s / 2, "0.2 0.4 0.8 1")
            + "</link>"
            "\n"
            f'<joint name="servo_{i}" type="continuous"><parent link="base"/><child link="arm_{i}"/>'
            f'{_origin(point, frame)}<axis xyz="0 0 1"/></joint>'
            f'<joint name="u1_{i}" type="continuous"><parent link="arm_{i}"/><child link="cross_{i}"/>'
            f'{_origin(np.array([h, 0.0, 0.0]), joint)}<axis xyz="1 0 0"/></joint>'
            f'<joint name="u2_{i}" type="continuous"><parent link="cross_{i}"/><child link="rod_{i}"/>'
            '<origin xyz="0 0 0"/><axis xyz="0 1 0"/></joint>'
        )
    parts.append("</robot>")
    return "\n".join(parts)
