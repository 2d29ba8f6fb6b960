"""PUMA 560 model and shipped URDF against published values and roboticstoolbox-python."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from stewart_gym.assets import puma560_urdf
from stewart_gym.models.nominal import STANDARD_GRAVITY
from stewart_gym.models.puma560 import (
    PUBLISHED_LINKS,
    QN,
    VALID_LINKS,
    Puma560Model,
    published_model,
    violates_triangle_inequality,
)
from stewart_gym.models.puma560_urdf import puma560_urdf_text
from stewart_gym.sim.puma_sim import Puma560Sim

# roboticstoolbox-python's own regression values (with armature), NOTES-physics.md "PUMA 560";
# its gravity torques are for g = 9.81, rescaled here to the package's standard gravity
PUBLISHED_GRAVITY_QN = np.array([0.0, 31.6399, 6.0351, 0.0, 0.0283, 0.0]) * (STANDARD_GRAVITY / 9.81)
PUBLISHED_INERTIA_DIAGONAL_QN = np.array([3.6594, 4.4137, 0.9378, 0.1925, 0.1713, 0.1941])


def _rtb(links=VALID_LINKS, rigid_only: bool = False):
    rtb = pytest.importorskip("roboticstoolbox")
    robot = rtb.models.DH.Puma560()
    for link, ours in zip(robot.links, links, strict=True):
        link.d, link.I = ours.d, np.diag(ours.inertia)
        if rigid_only:
            link.Jm, link.B, link.Tc = 0.0, 0.0, np.zeros(2)
    robot.gravity = [0.0, 0.0, -STANDARD_GRAVITY]  # the toolbox's default is 9.81
    return robot


def test_published_regression_values_are_reproduced() -> None:
    model = published_model()
    assert np.allclose(model.gravity_torques(QN), PUBLISHED_GRAVITY_QN, atol=1e-4)
    assert np.allclose(np.diag(model.total_mass_matrix(QN)), PUBLISHED_INERTIA_DIAGONAL_QN, atol=1e-4)
    valid = Puma560Model()  # the triangle-inequality fix leaves gravity alone, moves M by < 0.01
    assert np.allclose(valid.gravity_torques(QN), PUBLISHED_GRAVITY_QN, atol=1e-4)
    assert np.allclose(np.diag(valid.total_mass_matrix(QN)), PUBLISHED_INERTIA_DIAGONAL_QN, atol=0.01)


def test_triangle_inequality_fix_is_minimal_and_needed() -> None:
    assert [violates_triangle_inequality(link.inertia) for link in PUBLISHED_LINKS] == [
        True, False, True, False, False, False,
    ]  # fmt: skip
    assert not any(violates_triangle_inequality(link.inertia) for link in VALID_LINKS)
    with pytest.raises(ValueError, match="triangle"):
        puma560_urdf_text(PUBLISHED_LINKS)
    # the link-1 change is invisible to the joints; the link-3 one stays near 0.1 N m
    rng = np.random.default_rng(3)
    published, valid = published_model(), Puma560Model()
    worst = 0.0
    for _ in range(50):
        q, qd = rng.uniform(-np.pi, np.pi, 6), rng.uniform(-1, 1, 6)
        qdd = rng.uniform(-5, 5, 6)
        difference = valid.rigid_body_torques(q, qd, qdd) - published.rigid_body_torques(q, qd, qdd)
        worst = max(worst, float(np.abs(difference).max()))
    assert worst < 0.15, worst


def test_shipped_urdf_equals_generator_output() -> None:
    assert Path(puma560_urdf()).read_text(encoding="utf-8") == puma560_urdf_text()


def test_model_matches_roboticstoolbox_with_armature_and_friction() -> None:
    robot = _rtb()
    model = Puma560Model()
    rng = np.random.default_rng(0)
    for _ in range(100):
        q, qd, qdd = rng.uniform(-np.pi, np.pi, 6), rng.uniform(-2, 2, 6), rng.uniform(-10, 10, 6)
        assert np.allclose(model.inverse_dynamics(q, qd, qdd), robot.rne(q, qd, qdd), rtol=1e-9, atol=1e-9)
        assert np.allclose(model.total_mass_matrix(q), robot.inertia(q), rtol=1e-9, atol=1e-12)
        assert np.allclose(model.friction(qd), robot.friction(qd), rtol=1e-12, atol=1e-12)


def test_urdf_in_pybullet_matches_roboticstoolbox_rigid_body() -> None:
    robot = _rtb(rigid_only=True)
    sim = Puma560Sim(Puma560Model())
    try:
        rng = np.random.default_rng(1)
        worst_mass, worst_torque = 0.0, 0.0
        for _ in range(300):
            q, qd, qdd = rng.uniform(-np.pi, np.pi, 6), rng.uniform(-2, 2, 6), rng.uniform(-10, 10, 6)
            M_ref, tau_ref = robot.inertia(q), robot.rne(q, qd, qdd)
            M, tau = sim.body_mass_matrix(q), sim.body_inverse_dynamics(q, qd, qdd)
            worst_mass = max(worst_mass, np.linalg.norm(M - M_ref) / np.linalg.norm(M_ref))
            worst_torque = max(worst_torque, np.linalg.norm(tau - tau_ref) / np.linalg.norm(tau_ref))
        assert worst_mass < 1e-6 and worst_torque < 1e-6, (worst_mass, worst_torque)  # measured ~1e-11
    finally:
        sim.close()


def test_payload_is_lumped_into_link_six() -> None:
    plain, loaded = Puma560Model(), Puma560Model(payload_mass=1.0, payload_com=(0.0, 0.0, 0.05))
    q = np.array([0.0, 0.3, -0.2, 0.0, 0.4, 0.0])
    extra = loaded.gravity_torques(q) - plain.gravity_torques(q)
    # holding torque at joint 2: m g (z1 × r)·e_z, r from the joint-2 axis to the payload
    flange = loaded.forward_kinematics(q)[5]
    point = flange[:3, :3] @ np.array([0.0, 0.0, 0.05]) + flange[:3, 3]
    axis2 = plain.forward_kinematics(q)[0]
    reach = np.cross(axis2[:3, 2], point - axis2[:3, 3])
    assert extra[1] == pytest.approx(STANDARD_GRAVITY * 1.0 * reach[2], rel=1e-9)


def test_bad_inputs_name_the_parameter() -> None:
    model = Puma560Model()
    with pytest.raises(ValueError, match="qd"):
        model.bias(np.zeros(6), np.zeros(5))
    with pytest.raises(ValueError, match="physics_dt"):
        Puma560Model(physics_dt=0.003)
    with pytest.raises(ValueError, match="payload_mass"):
        Puma560Model(payload_mass=-1.0)
