"""StewartVibration-v0 specifics: quasi-static 20 g ramp (seed 003 §5.2), metrics, scenarios."""

from __future__ import annotations

import gymnasium as gym
import numpy as np

import baselines
import stewart_gym  # noqa: F401
from stewart_gym.evaluation import run_episode

ENV = "stewart_gym/StewartVibration-v0"


def _ramp_deformation(axis: str) -> np.ndarray:
    env = gym.make(ENV, excitation="ramp", axis=axis)
    env.reset(seed=0)
    for _ in range(450):
        *_, info = env.step(np.zeros(6, np.float32))
    env.close()
    return info["leg_deformations"]


def test_20g_ramp_deforms_legs_like_the_paper_and_the_model() -> None:
    model = gym.make(ENV).unwrapped.model
    z = _ramp_deformation("z")
    assert np.all((z < -6.5e-3) & (z > -7.5e-3)), z  # §5.2.2: ~7 mm compression
    assert np.allclose(
        z, model.quasi_static_deformation([0, 0, 20 * 9.81]), rtol=0.08
    )  # sim 7.32 mm vs model 6.88 mm: legs' mass and ramp lag
    x = _ramp_deformation("x")
    expected = model.quasi_static_deformation([20 * 9.81, 0, 0])
    # sim +8.2 / -13.4 mm at 0.45 s, model +7.8 / -14.8 mm, paper +12 / -11 mm. The earlier gap
    # (sim +10.2 / -8.4 mm) was the base tilting 0.35 rad under the legs' reaction moment.
    assert np.array_equal(np.sign(x), np.sign(expected)), (x, expected)
    assert np.allclose(x, expected, atol=2e-3), (x, expected)


def test_iff_isolates_random_excitation_and_metrics_are_reported() -> None:
    env = gym.make(ENV)
    passive = run_episode(env, baselines.make("passive", env), seed=0).metrics
    iff = run_episode(env, baselines.make("iff", env), seed=0).metrics
    env.close()
    assert iff["rms_payload_acceleration_mps2"] < 0.5 * passive["rms_payload_acceleration_mps2"]
    assert passive["peak_force_n"] == 0.0 and 0.0 < iff["peak_force_n"] < 500.0
    assert iff["isolation_db"] < -6.0


def test_uncertainty_truth_is_heavier_and_model_nominal() -> None:
    a, b = gym.make(ENV, excitation="none"), gym.make(ENV, excitation="none", scenario="uncertainty")
    assert a.unwrapped.model.payload == b.unwrapped.model.payload
    for env in (a, b):
        env.reset(seed=0)
        for _ in range(200):
            *_, info = env.step(np.zeros(6, np.float32))
    assert info["payload_offset"][2] < -50e-6  # 20 % heavier payload sags ~0.1 mm
    a.close()
    b.close()


def test_excitation_keyword_and_bad_names() -> None:
    import pytest

    with pytest.raises(TypeError, match="reference"):
        gym.make(ENV, reference="random")  # the keyword is excitation=
    env = gym.make(ENV, excitation="none")
    env.reset(seed=0)
    with pytest.raises(ValueError, match="bogus"):
        env.reset(seed=0, options={"excitation": "bogus"})
    with pytest.raises(ValueError, match="observation"):
        gym.make(ENV, observation="leg_lengths")
    env.close()


def test_every_link_has_the_urdf_inertia() -> None:
    """PyBullet zeroes an inertia it rejects (it did for upper_5): compare getDynamicsInfo with the URDF."""
    import xml.etree.ElementTree as ET

    from stewart_gym.sim.isolator_sim import isolator_legs_urdf

    env = gym.make(ENV)
    sim = env.unwrapped.sim
    c = sim.client
    links = {link.get("name"): link for link in ET.fromstring(isolator_legs_urdf(sim.model)).iter("link")}
    names = {-1: "base"} | {
        j: c.getJointInfo(sim._legs, j)[12].decode() for j in range(c.getNumJoints(sim._legs))
    }
    for index, name in names.items():
        inertia = links[name].find("inertial/inertia")
        expected = [float(inertia.get(k)) for k in ("ixx", "iyy", "izz")]
        info = c.getDynamicsInfo(sim._legs, index)
        assert info[0] == pytest_approx(float(links[name].find("inertial/mass").get("value"))), name
        assert np.allclose(info[2], expected, rtol=1e-6, atol=0), (name, info[2], expected)
    payload = c.getDynamicsInfo(sim._payload, -1)
    assert np.allclose(payload[2], sim.model.payload.inertia) and payload[0] == sim.model.payload.mass
    env.close()


def pytest_approx(value: float):
    import pytest

    return pytest.approx(value, rel=1e-9)


def test_the_loop_closure_gaps_on_floats_match_the_array_arithmetic_of_the_joints() -> None:
    """The per-step gap (Python floats) against the same gap on arrays, from PyBullet's link
    frames and the payload's pose as read: equal to rounding of the metre-scale coordinates,
    micrometre-scale gaps in a shaking run, and the largest one is the one the env reports."""
    env = gym.make("stewart_gym/StewartVibration-v0", scenario="disturbance")
    env.reset(seed=4)
    policy = baselines.make("iff", env)
    sim = env.unwrapped.sim
    obs = env.reset(seed=4)[0]
    for _ in range(150):
        obs, _, terminated, _, info = env.step(policy.predict(obs, deterministic=True)[0])
        assert not terminated
        ends = np.array([link[4] for link in sim._link_states(sim._legs, sim._slides)])
        arms = sim.model.geometry.platform_points - sim.model.com_offset
        joints = sim._payload_position + arms @ sim._payload_rotation.T
        expected = np.linalg.norm(ends - joints, axis=1)
        np.testing.assert_allclose(sim.loop_closure_gaps(), expected, rtol=0, atol=1e-15)
        assert info["loop_closure_gap"] == sim.loop_closure_gaps().max()
        assert 0.0 < info["loop_closure_gap"] < 1e-4
