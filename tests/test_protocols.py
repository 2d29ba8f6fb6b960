"""The benchmark protocol: two seeds give two different tasks in every scenario of every env,
drawn within the declared ranges, and the training and test draws never share a stream."""

from __future__ import annotations

import warnings

import gymnasium as gym
import numpy as np
import pytest

import stewart_gym
from agents.callbacks import EVAL_SEED
from agents.registry import evaluation_cell
from stewart_gym.protocols import (
    STREAMS,
    TEST_SEED_BASE,
    check_protocol,
    draw_episode,
    scenario_keywords,
    task_rng,
)
from stewart_gym.scenarios import SCENARIOS
from stewart_gym.validation import ConfigurationError

#: the steps traced: 1.5 s (past the cueing maneuvers' 1 s lead-in), at most 300
MAX_STEPS = 300


def _trace(env_id: str, scenario: str, seed: int) -> tuple[dict, np.ndarray]:
    """The drawn keywords and the observations of 1.5 s (at most :data:`MAX_STEPS` steps) at
    the holding action."""
    episode, env = draw_episode(env_id, {}, scenario, seed)
    try:
        obs, _ = env.reset(seed=episode.seed, options=episode.options)
        hold = env.unwrapped.hold_action()
        observations = [obs]
        for _ in range(min(MAX_STEPS, int(1.5 / env.unwrapped.dt))):
            obs, _, terminated, truncated, _ = env.step(hold)
            observations.append(obs)
            if terminated or truncated:
                break
    finally:
        env.close()
    return episode.env_kwargs, np.array(observations)


@pytest.mark.parametrize("env_id", stewart_gym.ENV_IDS)
def test_two_seeds_give_different_tasks_in_every_scenario(env_id: str) -> None:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for scenario in SCENARIOS:
            (kwargs_a, a), (kwargs_b, b) = _trace(env_id, scenario, 0), _trace(env_id, scenario, 1)
            assert a.shape != b.shape or not np.allclose(a, b), f"{scenario}: the same episode twice"
            if scenario != "nominal":  # the scenario's magnitude is drawn too
                assert kwargs_a != kwargs_b and kwargs_a.keys() == kwargs_b.keys(), scenario
            again_kwargs, again = _trace(env_id, scenario, 0)
            assert again_kwargs == kwargs_a
            np.testing.assert_array_equal(again, a)  # a seed is one episode, every time


def test_scenario_magnitudes_stay_in_their_ranges() -> None:
    rng = np.random.default_rng(0)
    errors = [scenario_keywords("uncertainty", 0.1, rng)["mass_error"] for _ in range(400)]
    assert min(errors) < -0.05 and max(errors) > 0.05  # both signs
    assert all(0.05 <= abs(e) <= 0.1 for e in errors)
    scales = [scenario_keywords("disturbance", 0.1, rng)["disturbance_scale"] for _ in range(200)]
    assert 0.5 <= min(scales) < 0.6 and 1.4 < max(scales) <= 1.5
    delays = [scenario_keywords("disturbance", 0.1, rng, 0.01, 1000)["disturbance_delay"] for _ in range(400)]
    steps = np.round(np.array(delays) / 0.01)
    np.testing.assert_allclose(steps * 0.01, delays, rtol=0, atol=1e-12)  # whole control steps
    assert min(steps) == 0 and max(steps) == 100  # up to a tenth of the episode, ends included
    assert scenario_keywords("disturbance", 0.1, rng)["disturbance_delay"] == 0.0  # no episode given
    assert scenario_keywords("nominal", 0.1, rng) == {}


@pytest.mark.parametrize("env_id", stewart_gym.ENV_IDS)
def test_a_drawn_disturbance_delay_moves_the_loads_later_and_keeps_them_in_the_episode(env_id: str) -> None:
    """The disturbance's loads as the env applies them, on its own schedule: with the delay,
    the first load starts that much later, and a delay of a tenth of the episode keeps the last
    one inside it (the range a benchmark draw of the time would take)."""
    from stewart_gym.scenarios.disturbances import JointTorqueDisturbance

    env = gym.make(env_id, scenario="disturbance", disturbance_delay=0.0)
    late = gym.make(env_id, scenario="disturbance", disturbance_delay=0.05 * _duration(env))
    try:
        first, later = env.unwrapped.scenario.disturbance, late.unwrapped.scenario.disturbance
        dt, horizon = env.unwrapped.dt / 10.0, _duration(env)
        times = np.arange(0.0, horizon, dt)
        if isinstance(first, JointTorqueDisturbance):
            load = lambda d, t: d.factor * d.torques(t - d.delay) if t >= d.delay else np.zeros(6)  # noqa: E731
        else:
            load = lambda d, t: d.schedule.wrench(t)  # noqa: E731
        on = [t for t in times if np.any(load(first, t) != 0.0)]
        on_late = [t for t in times if np.any(load(later, t) != 0.0)]
        assert on and on_late[0] == pytest.approx(on[0] + 0.05 * horizon, abs=2 * dt)
        assert on[-1] + 0.1 * horizon < horizon  # the largest drawn delay keeps every load inside
    finally:
        env.close()
        late.close()


def _duration(env: gym.Env) -> float:
    return env.spec.max_episode_steps * env.unwrapped.dt


def test_training_and_test_draws_come_from_disjoint_streams_and_seeds() -> None:
    assert STREAMS["test"] != STREAMS["training"]
    test = {float(task_rng("test", s).uniform()) for s in range(500)}
    training = {float(task_rng("training", s).uniform()) for s in range(500)}
    assert not test & training
    # the episodes of a benchmark table reset with seeds above every seed the trainer uses
    assert TEST_SEED_BASE > EVAL_SEED + 1_000_000
    episode, env = draw_episode("stewart_gym/StewartPosture-v0", {}, "nominal", 3)
    env.close()
    assert episode.seed == TEST_SEED_BASE + 3


def test_the_training_wrapper_draws_from_the_training_split() -> None:
    import gymnasium as gym

    from agents.wrappers import LearningWrapper

    env = LearningWrapper(gym.make("stewart_gym/StewartPosture-v0"), task_draws="training")
    env.reset(seed=5)
    drawn = env.unwrapped.task.reference
    expected = env.unwrapped.task.draw_options(task_rng("training", 5), "training")["reference"]
    assert type(drawn) is type(expected)
    t = 2.3
    np.testing.assert_array_equal(drawn.evaluate(t).position, expected.evaluate(t).position)
    env.close()


@pytest.mark.parametrize("scenario", ["uncertainty", "disturbance", "noise"])
def test_the_training_wrapper_draws_each_episodes_scenario_magnitudes(scenario: str) -> None:
    from agents.wrappers import LearningWrapper

    env_id = "stewart_gym/StewartPosture-v0"
    kwargs = {"scenario": scenario, "max_episode_steps": 200, "noise_scale": 2.0}
    wrapped = LearningWrapper(gym.make(env_id, **kwargs), prior="fl_lqr", task_draws="training")
    first, _ = wrapped.reset(seed=7)
    draw, env = draw_episode(env_id, {"max_episode_steps": 200, "noise_scale": 2.0}, scenario, 7, "training")
    assert draw.env_kwargs  # the magnitudes of this scenario
    assert {k: wrapped.env.spec.kwargs[k] for k in draw.env_kwargs} == draw.env_kwargs
    raw, _ = env.reset(seed=draw.seed, options=draw.options)  # the first episode is draw 7's
    np.testing.assert_array_equal(wrapped.raw_observation, raw)
    env.close()
    magnitudes = set()
    for _ in range(4):
        wrapped.reset()
        magnitudes.add(tuple(wrapped.env.spec.kwargs[k] for k in draw.env_kwargs))
        wrapped.step(np.zeros(wrapped.action_space.shape))
    assert len(magnitudes) == 4  # every episode its own, drawn about the caller's keywords
    assert wrapped.env.spec.kwargs.get("noise_scale", 2.0) <= 2.0 * 1.5
    wrapped.close()


#: a training draw of the servo platform whose first pose is out of the linkage's reach: a step of
#: (-10.75, 0, 10.75) mm and 3.2 deg of pitch at t = 0 (|e|/rho = 1.013 on two servos)
SERVO_UNREACHABLE_DRAW = 1711


def test_a_training_draw_the_platform_cannot_start_from_is_drawn_again() -> None:
    from agents.wrappers import LearningWrapper

    env = gym.make("stewart_gym/StewartServo-v0")
    rng = task_rng("training", SERVO_UNREACHABLE_DRAW)
    rejected = env.unwrapped.task.draw_options(rng, "training")
    with pytest.raises(ConfigurationError, match="out of reach"):
        env.reset(seed=0, options=rejected)
    redrawn = env.unwrapped.task.draw_options(rng, "training")["reference"]  # the stream's next
    wrapped = LearningWrapper(env, task_draws="training")
    wrapped.reset(seed=SERVO_UNREACHABLE_DRAW)
    drawn = env.unwrapped.task.reference
    assert type(drawn) is type(redrawn)
    np.testing.assert_array_equal(drawn.evaluate(2.3).position, redrawn.evaluate(2.3).position)
    wrapped.close()


def test_a_training_env_whose_first_draw_is_rejected_still_steps() -> None:
    """The trainer's env, first reset on the servo draw out of the linkage's reach: the wrapper
    draws again, and the env steps (Gymnasium 1.4's passive checker, had it wrapped the env,
    would have kept no reset data from the rejected reset and raised at this first step)."""
    from agents.training_config import TrainingConfig
    from agents.training_plan import make_training_env, resolve

    plan = resolve(TrainingConfig("stewart_gym/StewartServo-v0", "PPO", 10, prior="servo_ik"))
    env = make_training_env(
        "stewart_gym/StewartServo-v0",
        plan.env_kwargs,
        "nominal",
        plan.interface,
        False,
        {},
        False,
        "training",
    )
    env.reset(seed=SERVO_UNREACHABLE_DRAW)
    for _ in range(3):
        _, reward, terminated, _, _ = env.step(np.zeros(env.action_space.shape))
        assert np.isfinite(reward) and not terminated
    env.close()


def test_the_paper_protocol_repeats_the_papers_task_and_a_bad_protocol_is_refused() -> None:
    cell = evaluation_cell("fl_lqr", "StewartPosture-v0", {"max_episode_steps": 40}, "nominal", 2, 0)
    first, second = cell().episodes
    assert first["rmse_position_mm"] == second["rmse_position_mm"]  # one task, no noise
    drawn = evaluation_cell(
        "fl_lqr", "StewartPosture-v0", {"max_episode_steps": 40}, "nominal", 2, 0, "benchmark"
    )().episodes
    assert drawn[0]["rmse_position_mm"] != drawn[1]["rmse_position_mm"]
    with pytest.raises(ConfigurationError, match="protocol"):
        check_protocol("papers")
