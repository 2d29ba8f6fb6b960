"""The PyBullet closed-chain platform (``UPSPlatformSim``) against independent references.

References: the closed-form inverse kinematics and Jacobian (loop closure), the closed-form
statics of ``StewartPlatformModel`` (holding forces), and Newton–Euler / Lagrange equations of the
platform written here from the model's mass properties (response to a commanded acceleration).
"""

from __future__ import annotations

from collections.abc import Iterator

import gymnasium as gym
import numpy as np
import pytest

from stewart_gym.actuators.force import IdealForceActuator
from stewart_gym.models.kinematics import StewartGeometry
from stewart_gym.models.platform_model import LegMassProperties, StewartPlatformModel
from stewart_gym.models.rotations import rpy_to_matrix, so3_log
from stewart_gym.sim.ups_platform import UPSPlatformSim

FORCE_LIMIT = 4000.0
INERTIA = np.array([13.0, 13.0, 11.0])
EYE = np.eye(3)


def _model(mass: float = 150.0) -> StewartPlatformModel:
    """The StewartPosture-v0 default machine, built here rather than taken from an env."""
    return StewartPlatformModel(
        geometry=StewartGeometry.motion_simulator(),
        platform_mass=mass,
        platform_inertia=INERTIA * mass / 150.0,
        legs=LegMassProperties(),
        stroke=(0.8, 1.3),
        force_limit=FORCE_LIMIT,
        control_dt=0.01,
        physics_dt=0.001,
    )


@pytest.fixture(scope="module")
def model() -> StewartPlatformModel:
    return _model()


@pytest.fixture
def sim(model: StewartPlatformModel) -> Iterator[UPSPlatformSim]:
    simulator = UPSPlatformSim(model, IdealForceActuator(FORCE_LIMIT))
    yield simulator
    simulator.close()


def _skew(r: np.ndarray) -> np.ndarray:
    return np.array([[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]])


def _effective_mass(
    model: StewartPlatformModel,
    position: np.ndarray,
    rotation: np.ndarray,
    mass: float | None = None,
    inertia: np.ndarray | None = None,
) -> np.ndarray:
    """6x6 mass matrix of the whole mechanism in platform twist coordinates ``[v; ω]``.

    Kinetic energy ``T = ½ tᵀ M t`` of the platform plus six U-P-S legs, from the model's leg
    mass properties (Lagrange, written independently of the simulator). Leg ``i`` swings with
    ``ω_i = n × v_b / l`` (no spin about its axis: exact where the universal joint's first axis
    is across the leg, as at home) and the rod also slides at ``l̇ = n · v_b``, with ``v_b`` the
    velocity of the platform joint. Cylinder and rod are solid cylinders (the rod's radius is
    0.6 of the leg radius, as in the URDF); the 0.5 kg joint cross (moment ~3e-4 kg m²) is
    neglected, a 1e-5 relative effect.
    """
    legs = model.legs
    mass = model.platform_mass if mass is None else mass
    inertia = model.platform_inertia if inertia is None else np.asarray(inertia, float)
    M = np.zeros((6, 6))
    M[:3, :3] = mass * EYE
    M[3:, 3:] = (rotation * inertia) @ rotation.T
    vectors = model.geometry.leg_vectors(position, rotation)
    lengths = np.linalg.norm(vectors, axis=1)
    cylinder_inertia = legs.cylinder_mass * (3 * legs.radius**2 + legs.cylinder_length**2) / 12
    rod_inertia = legs.rod_mass * (3 * (0.6 * legs.radius) ** 2 + legs.rod_length**2) / 12
    for b, vector, length in zip(model.geometry.platform_points, vectors, lengths, strict=True):
        n = vector / length
        joint_velocity = np.hstack((EYE, -_skew(rotation @ b)))  # v_b = v + ω × (R b)
        swing = (
            legs.cylinder_mass * (legs.cylinder_length / 2) ** 2
            + cylinder_inertia
            + legs.rod_mass * (length - legs.rod_length / 2) ** 2
            + rod_inertia
        ) / length**2
        across = EYE - np.outer(n, n)
        M += joint_velocity.T @ (swing * across + legs.rod_mass * np.outer(n, n)) @ joint_velocity
    return M


def _drift(sim: UPSPlatformSim, position: np.ndarray, rotation: np.ndarray) -> tuple[float, float]:
    p, R = (sim.state.position, sim.state.rotation)
    return float(np.linalg.norm(p - position)), float(np.linalg.norm(so3_log(R @ rotation.T)))


# Poses inside the workspace: home, offset and tilted ones, and a raised, yawed one.
POSES = {
    "home": (np.zeros(3), np.zeros(3)),
    "offset_tilted": (np.array([0.05, -0.03, 0.04]), np.array([0.05, -0.04, 0.08])),
    "low_tilted": (np.array([-0.08, 0.06, -0.05]), np.array([-0.06, 0.07, -0.1])),
    "raised_yawed": (np.array([0.0, 0.0, 0.15]), np.array([0.0, 0.0, 0.2])),
}


def _pose(model: StewartPlatformModel, name: str) -> tuple[np.ndarray, np.ndarray]:
    offset, rpy = POSES[name]
    return model.home_position + offset, rpy_to_matrix(*rpy)


# -------------------------------------------------------------------------------- loop closure
def test_reset_closes_the_loop_at_random_poses(sim: UPSPlatformSim, model: StewartPlatformModel) -> None:
    rng = np.random.default_rng(0)
    geometry = model.geometry
    for _ in range(20):
        position = model.home_position + rng.uniform(-0.08, 0.08, 3)
        rotation = rpy_to_matrix(*rng.uniform(-0.1, 0.1, 3))
        twist = np.concatenate((rng.uniform(-0.3, 0.3, 3), rng.uniform(-0.5, 0.5, 3)))
        sim.reset(position, rotation, twist[:3], twist[3:])
        # measured: lengths 2e-16 m, rates 2e-10 m/s (central difference), gaps 4e-16 m
        np.testing.assert_allclose(
            sim.state.drive_positions, geometry.leg_lengths(position, rotation), rtol=0, atol=1e-9
        )
        np.testing.assert_allclose(
            sim.state.drive_rates, geometry.jacobian(position, rotation) @ twist, rtol=0, atol=1e-6
        )
        assert sim.loop_closure_gaps().max() < 1e-12
        p, R = (sim.state.position, sim.state.rotation)
        v, w = (sim.state.velocity, sim.state.angular_velocity)
        np.testing.assert_allclose(p, position, rtol=0, atol=1e-12)
        np.testing.assert_allclose(R, rotation, rtol=0, atol=1e-12)
        np.testing.assert_allclose(np.concatenate((v, w)), twist, rtol=0, atol=1e-12)


def _leg_pd(
    sim: UPSPlatformSim, model: StewartPlatformModel, position: np.ndarray, rotation: np.ndarray
) -> np.ndarray:
    """Normalised leg-length PD (about 10 Hz) with gravity feed-forward at the measured pose."""
    p, R = (sim.state.position, sim.state.rotation)
    force = (
        model.gravity_leg_forces(p, R)
        + 1.6e5 * (model.geometry.leg_lengths(position, rotation) - sim.state.drive_positions)
        - 3.5e3 * sim.state.drive_rates
    )
    return force / model.force_limit


def test_loop_closure_gap_stays_small_in_aggressive_motion(
    sim: UPSPlatformSim, model: StewartPlatformModel
) -> None:
    omega = 2 * np.pi * 1.0  # 1 Hz, ±80 mm and ±7° in every axis: about 1 g and 0.7 m/s legs

    def target(t: float) -> tuple[np.ndarray, np.ndarray]:
        s = np.sin(omega * t + np.array([0.0, 1.0, 2.0, 0.5, 1.5, 2.5]))
        offset = np.array([0.08, 0.06, 0.08]) * s[:3]
        return model.home_position + offset, rpy_to_matrix(*(np.array([0.08, 0.08, 0.12]) * s[3:]))

    sim.reset(*target(0.0))
    worst_gap, fastest, lengths = 0.0, 0.0, []
    for k in range(200):
        command = _leg_pd(sim, model, *target((k + 1) * model.control_dt))
        assert np.all(np.abs(command) <= 1.0), "the test motion must not saturate the legs"
        sim.step(command, model.substeps)
        gaps = sim.loop_closure_gaps()
        assert sim.largest_loop_closure_gap() == gaps.max()  # the env's per-step form, on floats
        worst_gap = max(worst_gap, float(gaps.max()))
        fastest = max(fastest, float(np.abs(sim.state.drive_rates).max()))
        lengths.append(sim.state.drive_positions)
    low, high = model.stroke
    assert low < np.min(lengths) and np.max(lengths) < high
    assert fastest > 0.5, f"the motion is not aggressive: legs at most {fastest:.2f} m/s"
    # measured: 3.9e-6 m (it grows like the speed squared: 8.8e-6 m at 1.5 Hz, 1.5e-5 m at 2 Hz)
    assert worst_gap < 1e-5


# ------------------------------------------------------------------------------------- statics
@pytest.mark.parametrize("pose", list(POSES))
def test_gravity_leg_forces_hold_the_platform_still(
    sim: UPSPlatformSim, model: StewartPlatformModel, pose: str
) -> None:
    position, rotation = _pose(model, pose)
    command = model.gravity_leg_forces(position, rotation) / model.force_limit
    assert np.all(np.abs(command) < 1.0)
    sim.reset(position, rotation)
    for _ in range(100):  # 1 s
        sim.step(command, model.substeps)
    drift, turn = _drift(sim, position, rotation)
    # measured after 1 s: 1.4e-7 to 3.1e-7 m and 7e-6 to 1.6e-5 rad over the four poses
    assert drift < 1e-6, f"drift {drift * 1e3:.2g} mm"
    assert turn < 1e-4, f"rotation drift {turn:.2g} rad"


@pytest.mark.parametrize("pose", list(POSES))
def test_platform_weight_alone_does_not_hold_the_platform(
    sim: UPSPlatformSim, model: StewartPlatformModel, pose: str
) -> None:
    position, rotation = _pose(model, pose)
    weight = np.array([0.0, 0.0, model.platform_mass * model.gravity, 0.0, 0.0, 0.0])
    command = model.wrench_to_leg_forces(position, rotation, weight) / model.force_limit
    sim.reset(position, rotation)
    steps = 0
    while steps < 100 and _drift(sim, position, rotation)[0] <= 1e-3:  # at most 1 s
        sim.step(command, model.substeps)
        steps += 1
    # measured: beyond 1 mm after 4 to 5 control steps (the six legs weigh 69 kg, the platform 150)
    assert _drift(sim, position, rotation)[0] > 1e-3, "the legs' weight made no difference"
    assert steps < 20


# ------------------------------------------------------------------------------------ dynamics
ACCELERATIONS = {
    "x": np.array([0.5, 0.0, 0.0, 0.0, 0.0, 0.0]),
    "y": np.array([0.0, 0.5, 0.0, 0.0, 0.0, 0.0]),
    "z": np.array([0.0, 0.0, 0.5, 0.0, 0.0, 0.0]),
    "roll": np.array([0.0, 0.0, 0.0, 1.0, 0.0, 0.0]),
    "yaw": np.array([0.0, 0.0, 0.0, 0.0, 0.0, 1.0]),
}


def _one_step_acceleration(
    sim: UPSPlatformSim, model: StewartPlatformModel, wrench: np.ndarray
) -> np.ndarray:
    """Mean platform acceleration over one control step from rest at home, with the static leg
    forces plus the leg forces of ``wrench`` (world axes, about the centre of mass)."""
    home = model.home_position
    forces = model.gravity_leg_forces(home, EYE) + model.wrench_to_leg_forces(home, EYE, wrench)
    sim.reset(home, EYE)
    sim.step(forces / model.force_limit, model.substeps)
    return np.concatenate((sim.state.velocity, sim.state.angular_velocity)) / model.control_dt


@pytest.mark.parametrize("axis", list(ACCELERATIONS))
def test_commanded_acceleration_matches_newton_euler(
    sim: UPSPlatformSim, model: StewartPlatformModel, axis: str
) -> None:
    desired = ACCELERATIONS[axis]
    # Newton–Euler of the platform alone: [m a; I α] (at rest, no gyroscopic term).
    wrench = np.concatenate((model.platform_mass * desired[:3], model.platform_inertia * desired[3:]))
    measured = _one_step_acceleration(sim, model, wrench)

    # The platform-only model ignores the legs' inertia, so the platform accelerates less than
    # asked, in the right direction. measured: 0.903 of the demand along x and y, 0.896 along z,
    # 0.856 in roll and pitch, 0.729 in yaw; coupling into other axes at most 0.3 % of the demand.
    along = measured @ desired / (desired @ desired)
    assert 0.65 < along < 0.95, f"{axis}: {along:.4f} of the commanded acceleration"
    cosine = measured @ desired / (np.linalg.norm(measured) * np.linalg.norm(desired))
    assert cosine > 0.999

    # With the legs' inertia (Lagrange, see _effective_mass) the prediction is close:
    # measured relative error 1.9e-4 to 3.5e-4.
    predicted = np.linalg.solve(_effective_mass(model, model.home_position, EYE), wrench)
    error = np.linalg.norm(measured - predicted) / np.linalg.norm(predicted)
    assert error < 2e-3, f"{axis}: measured {measured}, predicted {predicted}"


def test_set_mass_properties_changes_the_response(sim: UPSPlatformSim, model: StewartPlatformModel) -> None:
    push = np.array([150.0 * 0.5, 0.0, 0.0, 0.0, 0.0, 11.0])  # the same force and torque
    home = model.home_position
    responses = {}
    for mass in (150.0, 225.0):
        inertia = INERTIA * mass / 150.0
        sim.set_mass_properties(mass, inertia)
        wrench = push + [0.0, 0.0, (mass - 150.0) * model.gravity, 0.0, 0.0, 0.0]  # hold weight
        responses[mass] = measured = _one_step_acceleration(sim, model, wrench)
        predicted = np.linalg.solve(_effective_mass(model, home, EYE, mass, inertia), push)
        # measured relative error 2.7e-4 (150 kg) and 4.0e-4 (225 kg)
        assert np.linalg.norm(measured - predicted) / np.linalg.norm(predicted) < 2e-3, mass
    heavy, light = responses[225.0], responses[150.0]
    assert 0.0 < heavy[0] < 0.8 * light[0] and 0.0 < heavy[5] < 0.8 * light[5]
    with pytest.raises(ValueError, match="mass"):
        sim.set_mass_properties(-1.0, INERTIA)
    with pytest.raises(ValueError, match="inertia"):
        sim.set_mass_properties(150.0, np.array([1.0, 1.0, 5.0]))


@pytest.mark.parametrize("scenario", ["nominal", "uncertainty"])
def test_env_simulates_the_scenario_mass(scenario: str) -> None:
    env = gym.make("stewart_gym/StewartPosture-v0", scenario=scenario, mass_error=0.10)
    try:
        unwrapped = env.unwrapped
        model = unwrapped.model
        home = model.home_position
        assert model.platform_mass == 150.0
        env.reset(seed=0, options={"initial_position": home, "initial_rpy": np.zeros(3)})
        env.step((model.gravity_leg_forces(home, EYE) / model.force_limit).astype(np.float32))
        v, w = (unwrapped.sim.state.velocity, unwrapped.sim.state.angular_velocity)
        measured = np.concatenate((v, w)) / model.control_dt
        truth = 1.1 if scenario == "uncertainty" else 1.0
        # The nominal holding forces leave the extra payload weight unbalanced.
        unbalanced = np.array([0.0, 0.0, -(truth - 1.0) * 150.0 * model.gravity, 0, 0, 0])
        M = _effective_mass(model, home, EYE, 150.0 * truth, INERTIA * truth)
        predicted = np.linalg.solve(M, unbalanced)
        # measured: uncertainty -0.80655 m/s² against -0.80651 predicted; nominal: all below 1.3e-4
        np.testing.assert_allclose(measured, predicted, rtol=0, atol=2e-3)
    finally:
        env.close()


# --------------------------------------------------------------------------- snapshots, close
def _state(sim: UPSPlatformSim) -> list[np.ndarray]:
    position, rotation = (sim.state.position, sim.state.rotation)
    return [
        position,
        rotation,
        *(sim.state.velocity, sim.state.angular_velocity),
        sim.state.drive_positions,
        sim.state.drive_rates,
        sim.state.efforts,
        sim.loop_closure_gaps(),
    ]


def _assert_bitwise_equal(a: list[np.ndarray], b: list[np.ndarray], where: str) -> None:
    for x, y in zip(a, b, strict=True):
        assert np.array_equal(x, y), f"{where}: {x} != {y}"


def _save_wander_restore(sim: UPSPlatformSim, model: StewartPlatformModel) -> tuple:
    """Step, snapshot, record 10 steps, wander off with other commands and another load, restore.

    Returns the snapshot, the state saved with it, the commands and states of the recorded steps.
    """
    rng = np.random.default_rng(3)
    hover = model.gravity_leg_forces(model.home_position, EYE) / model.force_limit
    commands = [np.clip(hover + 0.1 * rng.uniform(-1, 1, 6), -1, 1) for _ in range(30)]
    if sim.actuator.time_constant > 0.0:  # the slow path of step(): lag and external load
        sim.set_external_wrench(np.array([30.0, -20.0, 50.0]), np.array([0.0, 5.0, -3.0]))
    for command in commands[:10]:
        sim.step(command, model.substeps)
    snapshot = sim.save_state()
    saved = _state(sim)
    recorded = []
    for command in commands[10:20]:
        sim.step(command, model.substeps)
        recorded.append(_state(sim))
    sim.set_external_wrench(np.array([-100.0, 0.0, 0.0]), np.zeros(3))
    for command in commands[20:]:
        sim.step(-command, model.substeps)
    sim.restore_state(snapshot)
    return snapshot, saved, commands[10:20], recorded


@pytest.fixture(params=[0.02, 0.0], ids=["lagging_loaded", "ideal_unloaded"])
def snapshot_sim(model: StewartPlatformModel, request: pytest.FixtureRequest) -> Iterator[UPSPlatformSim]:
    """A sim with a lagging actuator (its internal force is state to restore) and an external
    load, or an ideal one with no load (the fast path of ``step``)."""
    simulator = UPSPlatformSim(model, IdealForceActuator(FORCE_LIMIT, time_constant=request.param))
    yield simulator
    simulator.close()


def test_save_and_restore_state_replays_the_trajectory_exactly(
    snapshot_sim: UPSPlatformSim, model: StewartPlatformModel
) -> None:
    sim = snapshot_sim
    snapshot, saved, commands, recorded = _save_wander_restore(sim, model)
    # Everything but leg_forces() (see the next test) is back at once ...
    _assert_bitwise_equal(_state(sim)[:6] + _state(sim)[7:], saved[:6] + saved[7:], "restored")
    # ... and the same commands replay the same trajectory, bit for bit (actuator lag and
    # external load included in the lagging_loaded case).
    for k, command in enumerate(commands):
        sim.step(command, model.substeps)
        _assert_bitwise_equal(_state(sim), recorded[k], f"step {k} after restore_state")
    sim.discard_state(snapshot)


def test_restore_state_restores_the_reported_leg_forces(
    snapshot_sim: UPSPlatformSim, model: StewartPlatformModel
) -> None:
    # leg_forces() is "the forces applied during the last physics step"; after restore_state
    # that step is the snapshot's, so it must read what it read when the snapshot was taken.
    snapshot, saved, _, _ = _save_wander_restore(snapshot_sim, model)
    np.testing.assert_array_equal(snapshot_sim.state.efforts, saved[6])
    snapshot_sim.discard_state(snapshot)


def test_close_is_idempotent(model: StewartPlatformModel) -> None:
    sim = UPSPlatformSim(model, IdealForceActuator(FORCE_LIMIT))
    sim.close()
    sim.close()
    with pytest.raises(RuntimeError, match="closed"):
        sim.step(np.zeros(6), model.substeps)


def test_a_step_after_step_bare_starts_from_the_state_step_bare_left() -> None:
    # the servos' position loop reads the servo angles at the first physics step of a step from
    # the published state, so step_bare (the benchmark's reference) must publish the state it leaves
    env = gym.make("stewart_gym/StewartServo-v0", action_mode="angle")
    env.reset(seed=0)
    sim, command = env.unwrapped.sim, np.full(6, 0.05)
    sim.step_bare(command, 50)  # the arms swing towards 3.75°
    snapshot = sim.save_state()  # restore_state re-reads everything from PyBullet
    sim.step(command, 10)
    after_bare = sim.state.drive_positions.copy()
    sim.restore_state(snapshot)
    sim.step(command, 10)
    np.testing.assert_array_equal(sim.state.drive_positions, after_bare)
    sim.discard_state(snapshot)
    env.close()


def test_stroke_use_of_floats_is_stroke_use_exactly(model: StewartPlatformModel) -> None:
    """The float form the cueing env calls every step: the same values to the bit."""
    lengths = np.random.default_rng(3).uniform(model.stroke[0] - 0.05, model.stroke[1] + 0.05, (50, 6))
    for row in lengths:
        assert np.array(model.stroke_use_of_floats(row.tolist())).tobytes() == model.stroke_use(row).tobytes()
