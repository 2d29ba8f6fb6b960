"""The learning declarations and the one learning interface that reads them.

- The shipped agents see exactly what they were trained on: the golden file
  (``tests/golden/interface_features.npz``, recorded by the per-env interface classes this
  interface replaced) replayed through today's interface gives the same features and actions,
  bit for bit.
- Every observation mode of every env has a declaration a learner can use: finite features of
  order one in operation, the memory and the hold the declaration names.
- The derivations against their closed forms.
"""

from __future__ import annotations

import math
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

import stewart_gym
from agents.interface import Interface, learning_declaration
from stewart_gym.envs.card import env_card
from stewart_gym.models.rotations import matrix_to_quaternion, rpy_to_matrix, so3_exp, so3_log
from stewart_gym.tasks.learning import FiniteDifference, HighPass, QuaternionError, ReferenceLegError
from stewart_gym.validation import ConfigurationError

GOLDEN = Path(__file__).resolve().parent / "golden" / "interface_features.npz"

pytest.importorskip("stable_baselines3")


def _shipped() -> list[tuple[str, str]]:
    """Every shipped agent, from what ``agents/pretrained`` holds (not from the golden file)."""
    from agents.loading import pretrained_agents

    return [
        (env_id.split("/")[-1], agent)
        for env_id in stewart_gym.ENV_IDS
        for agent in pretrained_agents(env_id)
    ]


def test_the_golden_file_covers_every_shipped_agent() -> None:
    with np.load(GOLDEN) as data:
        recorded = {tuple(key.split("/")[:2]) for key in data.files}
    from agents.pretrain import SHIPPED

    assert len(_shipped()) == len(SHIPPED) >= 8  # the enumeration found every shipped recipe
    assert set(_shipped()) <= recorded, (
        "record the new agents: python tests/golden/record_interface_features.py --missing"
    )


@pytest.mark.parametrize(("env_name", "agent"), _shipped())
def test_shipped_agents_features_and_actions_are_bit_identical(env_name: str, agent: str) -> None:
    from agents.loading import agent_env_kwargs, pretrained_agents, read_metadata

    folder = pretrained_agents(env_name)[agent]
    settings = read_metadata(folder)["interface"]
    env = gym.make(f"stewart_gym/{env_name}", scenario="noise", **agent_env_kwargs(folder))
    interface = Interface(
        env,
        settings["prior"],
        float(settings["action_scale"]),
        float(settings["leak_time"]),
        bool(settings.get("task_space", False)),
    )
    with np.load(GOLDEN) as data:
        rows = {key: data[f"{env_name}/{agent}/{key}"] for key in ("obs", "correction", "features", "action")}
    interface.reset()
    for obs, correction, features, action in zip(*rows.values(), strict=True):
        np.testing.assert_array_equal(interface.observe(obs), features)
        np.testing.assert_array_equal(interface.action(obs, correction), action)
    env.close()


#: every observation mode every env declares
MODES = [
    (env_id.split("/")[-1], mode)
    for env_id in stewart_gym.ENV_IDS
    for mode in env_card(env_id).mode_keywords["observation"]
]


@pytest.mark.parametrize(("env_name", "mode"), MODES)
def test_every_observation_mode_has_usable_features(env_name: str, mode: str) -> None:
    """Under the hold prior for 40 steps, every feature is finite and within the clip, the
    errors are the declared ones, and the features are not all pinned at the clip."""
    env = gym.make(f"stewart_gym/{env_name}", observation=mode)
    interface = Interface(env)
    declaration = learning_declaration(env)
    obs, _ = env.reset(seed=0)
    interface.reset()
    features = []
    for _ in range(40):
        features.append(interface.observe(obs))
        obs, _, terminated, truncated, _ = env.step(interface.action(obs, np.zeros(env.action_space.shape)))
        if terminated or truncated:
            break
    stacked = np.stack(features)
    assert stacked.shape[1] == interface.size
    assert np.all(np.isfinite(stacked))
    layout = env.unwrapped.observation_layout
    n_states = sum(
        layout[f.name].stop - layout[f.name].start if f.derive is None else 0 for f in declaration.states
    )
    n_errors = interface.last_errors.shape[0]
    assert n_errors >= 6  # errors, then states, then one integral per error
    assert interface.size >= 2 * n_errors + n_states
    assert float(np.mean(np.abs(stacked) >= 10.0)) < 0.05
    env.close()


def test_hold_prior_of_the_arm_is_the_gravity_torque_of_the_measured_angles() -> None:
    env = gym.make("stewart_gym/Puma560Tracking-v0", observation="positions")
    base = env.unwrapped
    obs, _ = env.reset(seed=1)
    q = obs[base.observation_layout["positions"]].astype(float)
    hold = Interface(env).hold(obs)
    np.testing.assert_allclose(hold, base.model.gravity_torques(q) / base.model.torque_limit)
    assert np.abs(hold).max() > 0.05  # the shoulder and elbow carry the arm
    env.close()


def test_task_space_needs_a_declared_wrench() -> None:
    env = gym.make("stewart_gym/StewartPneumatic-v0")
    with pytest.raises(ConfigurationError, match="task_space"):
        Interface(env, task_space=True)
    env.close()


def test_leg_sensor_wrench_equals_the_pose_modes_at_the_same_pose() -> None:
    """The leg_lengths mode's task-space action (pose by forward kinematics from the leg lengths)
    gives the pose mode's leg forces at the same state."""
    kwargs = {"reference": "circle", "scenario": "nominal"}
    pose, legs = (
        gym.make("stewart_gym/StewartPosture-v0", observation=m, **kwargs) for m in ("pose", "leg_lengths")
    )
    options = {"initial_position": [0.02, -0.01, 0.93], "initial_rpy": [0.02, -0.01, 0.03]}
    obs_pose, _ = pose.reset(seed=0, options=options)
    obs_legs, _ = legs.reset(seed=0, options=options)
    correction = np.array([0.3, -0.2, 0.5, 0.1, -0.4, 0.2])
    a = Interface(pose, task_space=True).action(obs_pose, correction)
    b = Interface(legs, task_space=True).action(obs_legs, correction)
    np.testing.assert_allclose(a, b, atol=1e-5)
    assert np.abs(a - Interface(pose).hold(obs_pose)).max() > 0.003  # the 60 N, 10 N m wrench moves the legs
    pose.close()
    legs.close()


def test_an_env_without_a_declaration_is_refused_by_name() -> None:
    class Bare(gym.Env):
        observation_space = gym.spaces.Box(-1, 1, (2,))
        action_space = gym.spaces.Box(-1, 1, (1,))

    with pytest.raises(ConfigurationError, match="Bare declares no learning features"):
        learning_declaration(Bare())


# ------------------------------------------------------------------ derivations, closed forms
def test_quaternion_error_is_the_rotation_vector_of_r_rref_transpose() -> None:
    rotation, reference = rpy_to_matrix(0.1, -0.2, 0.3), rpy_to_matrix(0.05, 0.0, -0.1)
    blocks = {"q": matrix_to_quaternion(rotation) * 2.0, "r": matrix_to_quaternion(reference)}
    value = QuaternionError("q", "r").start(0.01)(blocks.__getitem__)
    np.testing.assert_allclose(value, so3_log(rotation @ reference.T), atol=1e-12)


def test_high_pass_removes_a_preload_and_passes_a_fast_step() -> None:
    """A constant reads zero; a step reads its full height at once and decays as exp(-2π f t)."""
    dt, f = 0.001, 1.0
    value = HighPass("x", f).start(dt)
    assert np.all(value(lambda _: np.full(2, 34.0)) == 0.0)
    out = [value(lambda _: np.full(2, 44.0))[0] for _ in range(1001)]
    alpha = 1.0 - math.exp(-2.0 * math.pi * f * dt)
    assert out[0] == pytest.approx(10.0 * (1.0 - alpha))
    assert out[1000] == pytest.approx(10.0 * (1.0 - alpha) ** 1001, rel=1e-9)
    assert out[1000] == pytest.approx(10.0 * math.exp(-2.0 * math.pi), rel=0.01)


def test_finite_difference_rate_and_rate_error() -> None:
    dt = 0.01
    blocks = {"q": np.array([0.0, 1.0]), "v": np.array([1.0, 1.0])}
    rate = FiniteDifference("q").start(dt)
    error = FiniteDifference("q", "v").start(dt)
    np.testing.assert_array_equal(rate(blocks.__getitem__), 0.0)  # first frame: no history
    np.testing.assert_array_equal(error(blocks.__getitem__), blocks["v"])
    blocks["q"] = np.array([0.02, 0.99])
    np.testing.assert_allclose(rate(blocks.__getitem__), [2.0, -1.0])
    np.testing.assert_allclose(error(blocks.__getitem__), [-1.0, 2.0])


def test_leg_errors_vanish_on_the_reference_and_match_the_jacobian() -> None:
    env = gym.make("stewart_gym/StewartPosture-v0", observation="leg_lengths")
    geometry = env.unwrapped.model.geometry
    position, rpy = np.array([0.01, -0.02, 1.0]), np.array([0.02, 0.01, -0.03])
    rotation = rpy_to_matrix(*rpy)
    twist = np.array([0.05, 0.0, -0.02, 0.1, 0.0, 0.2])
    lengths = geometry.leg_lengths(position, rotation)
    # the leg rates of the twist by central differences of the inverse kinematics
    h = 1e-6
    shifted = geometry.leg_lengths(position + h * twist[:3], so3_exp(h * twist[3:]) @ rotation)
    back = geometry.leg_lengths(position - h * twist[:3], so3_exp(-h * twist[3:]) @ rotation)
    rates = (shifted - back) / (2 * h)
    blocks = {
        "leg_lengths": lengths + 0.003,
        "leg_rates": rates,
        "reference_position": position,
        "reference_rpy": rpy,
        "reference_velocity": twist[:3],
        "reference_angular_velocity": twist[3:],
    }
    np.testing.assert_allclose(ReferenceLegError(geometry).start(0.01)(blocks.__getitem__), 0.003, atol=1e-12)
    rate_error = ReferenceLegError(geometry, rates=True).start(0.01)(blocks.__getitem__)
    np.testing.assert_allclose(rate_error, 0.0, atol=1e-7)
    env.close()
