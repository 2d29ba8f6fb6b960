"""SB3 agents train on every env, save and load with their normalisation and metadata, start a
residual exactly at its baseline, and run through the same harness as the baselines."""

from __future__ import annotations

import json

import gymnasium as gym
import numpy as np
import pytest

import baselines
from stewart_gym.cli import main
from stewart_gym.envs import ENV_IDS
from stewart_gym.envs.keywords import mode_combinations
from stewart_gym.evaluation import run_episode

pytest.importorskip("stable_baselines3")

from agent_checks import assert_reproduces_its_evaluation  # noqa: E402

from agents.hyperparameters import load_hyperparameters  # noqa: E402
from agents.loading import agent_env_kwargs, load_agent  # noqa: E402
from agents.train import train_agent  # noqa: E402

POSTURE = "stewart_gym/StewartPosture-v0"
PUMA = "stewart_gym/Puma560Tracking-v0"
#: a learn this short only checks that the pieces fit: a few gradient steps, one evaluation
SHORT = {
    "SAC": {"learning_starts": 50, "batch_size": 32, "buffer_size": 1000},
    "PPO": {"n_steps": 64, "batch_size": 32, "n_epochs": 1},
}
RESIDUAL_PRIORS = {
    "stewart_gym/StewartPosture-v0": "fl_lqr",
    "stewart_gym/StewartServo-v0": "fl_lqr",
    "stewart_gym/Puma560Tracking-v0": "computed_torque",
    "stewart_gym/StewartVibration-v0": "iff",
    "stewart_gym/StewartPneumatic-v0": "smc",
    "stewart_gym/StewartHydraulic-v0": "backstepping",
    "stewart_gym/StewartElectric-v0": "joint_pid",
    "stewart_gym/StewartMotionCueing-v0": "optimal_washout",
}


def _train(tmp_path, env_id: str, algorithm: str, seed: int = 0, **kwargs):
    return train_agent(
        env_id, algorithm, timesteps=128, seed=seed, path=tmp_path, eval_every=10**9, eval_episodes=1,
        checkpoint_every=0, progress_s=1e9, **{**SHORT[algorithm], **kwargs},
    )  # fmt: skip


def _actions(policy, env_id: str, steps: int = 20, seed: int = 3) -> np.ndarray:
    env = gym.make(env_id)
    obs, _ = env.reset(seed=seed)
    policy.reset()
    actions = []
    for _ in range(steps):
        action, _ = policy.predict(obs, deterministic=True)
        actions.append(action)
        obs, _, terminated, truncated, _ = env.step(action)
        if terminated or truncated:
            break
    env.close()
    return np.array(actions)


#: (env, modes, algorithm): PPO in every observation and action mode an env declares, SAC in its
#: default modes
SHORT_LEARNS = [
    (env_id, modes, algorithm)
    for env_id in ENV_IDS
    for k, modes in enumerate(mode_combinations(env_id))
    for algorithm in (("PPO", "SAC") if k == 0 else ("PPO",))
]


@pytest.mark.parametrize(("env_id", "modes", "algorithm"), SHORT_LEARNS)
def test_short_learn_saves_an_agent_that_loads_and_runs(tmp_path, env_id: str, modes, algorithm: str) -> None:
    result = _train(tmp_path, env_id, algorithm, env_kwargs=modes)
    assert result.timesteps >= 128
    meta = json.loads((tmp_path / "metadata.json").read_text())
    for key in ("env_id", "algorithm", "hyperparameters", "seed", "timesteps_done", "wall_time_s",
                "package_version", "evaluation", "interface", "eval_env_kwargs"):  # fmt: skip
        assert key in meta, key
    assert meta["env_id"] == env_id and meta["algorithm"] == algorithm
    assert {k: meta["eval_env_kwargs"].get(k, v) for k, v in modes.items()} == modes
    assert (tmp_path / "vecnormalize.pkl").is_file()
    assert_reproduces_its_evaluation(tmp_path, env_id)


@pytest.mark.parametrize("algorithm", ["SAC", "PPO"])
def test_same_seed_twice_gives_identical_actions(tmp_path, algorithm: str) -> None:
    first = _train(tmp_path / "a", POSTURE, algorithm, seed=7)
    second = _train(tmp_path / "b", POSTURE, algorithm, seed=7)
    env = gym.make(POSTURE)
    a = _actions(load_agent(first.path, env), POSTURE)
    b = _actions(load_agent(second.path, env), POSTURE)
    env.close()
    np.testing.assert_array_equal(a, b)


def test_save_load_round_trip_keeps_predict_and_normalization(tmp_path) -> None:
    import pickle

    from stable_baselines3 import SAC

    from agents.policy import AgentPolicy
    from agents.training_config import InterfaceSettings

    _train(tmp_path, POSTURE, "SAC")
    trained = tmp_path / "final"  # the agent after its gradient steps (the best one may be step 0)
    with open(trained / "vecnormalize.pkl", "rb") as f:
        normalizer = pickle.load(f)
    assert np.any(normalizer.obs_rms.var != 1.0)  # statistics were learned and saved
    env = gym.make(POSTURE)
    model = SAC.load(trained / "model.zip", device="cpu")
    interface = InterfaceSettings.from_dict(json.loads((trained / "metadata.json").read_text())["interface"])
    direct = AgentPolicy(model, env, interface, normalizer)
    loaded = load_agent(trained, env)
    np.testing.assert_array_equal(_actions(direct, POSTURE), _actions(loaded, POSTURE))
    without = AgentPolicy(model, env, interface, None)
    assert not np.array_equal(_actions(without, POSTURE), _actions(loaded, POSTURE))
    env.close()


#: the default run checks a force-leg and a valve-leg platform; every env with -m slow
QUICK_RESIDUAL_ENVS = ("stewart_gym/StewartPosture-v0", "stewart_gym/StewartHydraulic-v0")


@pytest.mark.parametrize(
    "env_id", [e if e in QUICK_RESIDUAL_ENVS else pytest.param(e, marks=pytest.mark.slow) for e in ENV_IDS]
)
def test_residual_with_zero_correction_reproduces_its_baseline(tmp_path, env_id: str) -> None:
    prior = RESIDUAL_PRIORS[env_id]
    # no gradient step happens before learning_starts, so the correction is its zero initialisation
    _train(tmp_path, env_id, "SAC", prior=prior, learning_starts=10**6)
    env = gym.make(env_id, **baselines.env_kwargs_for(prior, env_id))
    agent = load_agent(tmp_path, env)
    with_agent = run_episode(env, agent, seed=2)
    with_baseline = run_episode(env, baselines.make(prior, env), seed=2)
    env.close()
    np.testing.assert_array_equal(with_agent.trajectory.actions, with_baseline.trajectory.actions)
    assert with_agent.metrics == with_baseline.metrics


def test_domain_randomised_training_steps_one_env_per_scenario(tmp_path, monkeypatch) -> None:
    import agents.training_plan as training_plan
    from stewart_gym.scenarios import SCENARIOS

    built, stepped = [], []
    make_training_env = training_plan.make_training_env

    def spy(env_id, env_kwargs, scenario, *args, **kwargs):
        env = make_training_env(env_id, env_kwargs, scenario, *args, **kwargs)
        built.append(scenario)
        inner_step = env.step

        def step(action):
            stepped.append(env.unwrapped.scenario.name)
            return inner_step(action)

        env.step = step
        return env

    monkeypatch.setattr(training_plan, "make_training_env", spy)
    # PPO collects n_steps (64) from every env before it stops: 4 x 64 steps with four envs
    result = _train(tmp_path, "stewart_gym/StewartVibration-v0", "PPO", scenarios=SCENARIOS)
    meta = json.loads((tmp_path / "metadata.json").read_text())
    assert meta["training_scenarios"] == list(SCENARIOS)
    assert built == list(SCENARIOS)
    assert result.timesteps == 4 * SHORT["PPO"]["n_steps"]
    assert {name: stepped.count(name) for name in SCENARIOS} == dict.fromkeys(SCENARIOS, 64)


def test_loader_refuses_an_agent_of_another_env(tmp_path) -> None:
    _train(tmp_path, POSTURE, "PPO")
    env = gym.make("stewart_gym/StewartServo-v0")
    with pytest.raises(ValueError, match="trained on StewartPosture-v0"):
        load_agent(tmp_path, env)
    env.close()


def test_hyperparameter_files_cover_every_env() -> None:
    for env_id in ENV_IDS:
        for algorithm in ("SAC", "TD3", "PPO"):
            config = load_hyperparameters(env_id, algorithm)
            assert config.prior == "hold" and 0.0 < config.action_scale <= 1.0
            assert config.parameters["policy_kwargs"]["net_arch"] == [64, 64]
        for algorithm in ("SAC", "PPO"):
            residual = load_hyperparameters(env_id, algorithm, residual=True)
            assert residual.prior == RESIDUAL_PRIORS[env_id]
            assert residual.action_scale <= 0.05 or residual.task_space


def test_hyperparameter_env_kwargs_reach_the_env(tmp_path) -> None:
    source = tmp_path / "sac.yml"
    source.write_text(
        "StewartServo-v0:\n  policy: 'MlpPolicy'\n  n_timesteps: 300\n"
        '  policy_kwargs: "dict(net_arch=[8])"\n  learning_starts: 100\n'
        "  env_kwargs: \"{'action_mode': 'angle'}\"\n"
    )
    config = load_hyperparameters("stewart_gym/StewartServo-v0", "SAC", path=source)
    assert config.env_kwargs == {"action_mode": "angle"} and "env_kwargs" not in config.parameters
    result = train_agent(
        "stewart_gym/StewartServo-v0", "SAC", 300, path=tmp_path / "a", hyperparameter_file=str(source),
        eval_every=0, progress_s=1e9,
    )  # fmt: skip
    assert agent_env_kwargs(result.path)["action_mode"] == "angle"
    source.write_text(source.read_text().replace("\"{'action_mode': 'angle'}\"", "[1, 2]"))
    with pytest.raises(ValueError, match="env_kwargs"):
        load_hyperparameters("stewart_gym/StewartServo-v0", "SAC", path=source)


def test_training_input_is_validated(tmp_path) -> None:
    with pytest.raises(ValueError, match="algorithm"):
        train_agent(POSTURE, "DQNX", timesteps=10, path=tmp_path)
    with pytest.raises(ValueError, match="timesteps"):
        train_agent(POSTURE, "SAC", timesteps=0, path=tmp_path)
    env = gym.make(POSTURE)
    with pytest.raises(ValueError, match="no saved agent"):
        load_agent(tmp_path / "missing", env)
    env.close()
    assert main(["train", "StewartPosture-v0", "--residual", "iff"]) == 2
    assert main(["train", "StewartPosture-v0", "--algo", "DQN"]) == 2
    assert main(["train", "StewartPosture-v0", "--scenarios", "windy"]) == 2


#: main metric of each env (lower is better) and the factor by which a shipped agent must beat zero
MAIN_METRIC = {
    "stewart_gym/StewartPosture-v0": ("rmse_position_mm", 0.3),
    "stewart_gym/StewartServo-v0": ("rmse_position_mm", 0.2),
    "stewart_gym/Puma560Tracking-v0": ("rmse_joint_mrad", 0.5),
    "stewart_gym/StewartVibration-v0": ("rms_payload_acceleration_mps2", 0.7),
    "stewart_gym/StewartPneumatic-v0": ("rmse_position_mm", 0.3),
    "stewart_gym/StewartHydraulic-v0": ("rmse_position_mm", 0.3),
    "stewart_gym/StewartElectric-v0": ("rmse_position_mm", 0.3),
    "stewart_gym/StewartMotionCueing-v0": ("rms_specific_force_error_mps2", 0.8),
}


def _shipped() -> list[tuple[str, str]]:
    from agents.loading import pretrained_agents

    return [(env_id, name) for env_id in ENV_IDS for name in pretrained_agents(env_id)]


def test_the_shipped_agents_are_the_shipped_recipes() -> None:
    from agents.loading import pretrained_agents
    from agents.pretrain import SHIPPED

    shipped = {(f"stewart_gym/{r.env}", r.agent) for r in SHIPPED}
    assert set(_shipped()) == shipped
    assert any(r.residual for r in SHIPPED) and any(r.residual is None for r in SHIPPED)
    for env_id, name in shipped:
        assert (pretrained_agents(env_id)[name] / "model.zip").stat().st_size < 2_000_000


@pytest.mark.parametrize(("env_id", "name"), _shipped())
def test_every_shipped_agent_loads_and_beats_zero(env_id: str, name: str) -> None:
    from agents.loading import pretrained_agents

    metric, factor = MAIN_METRIC[env_id]
    folder = pretrained_agents(env_id)[name]
    env = gym.make(env_id, **agent_env_kwargs(folder))
    agent = run_episode(env, load_agent(folder, env), seed=0)
    zero = run_episode(env, baselines.make("zero", env), seed=0)
    env.close()
    assert agent.termination is None, f"{name} failed: {agent.termination}"
    assert agent.metrics[metric] < factor * zero.metrics[metric], (
        agent.metrics[metric],
        zero.metrics[metric],
    )


#: how much better than its baseline a shipped residual must be on the seed-0 episode (the same
#: episode for both, so any consistent gain is real): 10 %, and 2 % on the isolator, where a
#: hand-written acceleration feedback on top of iff gains 7 % at best
RESIDUAL_MARGIN = {"stewart_gym/StewartVibration-v0": 0.98}


def _shipped_residuals() -> list[tuple[str, str, str, str]]:
    from agents.pretrain import SHIPPED

    return [
        (f"stewart_gym/{r.env}", r.agent, r.residual, r.scenarios[0])
        for r in SHIPPED
        if r.residual is not None and len(r.scenarios) == 1
    ]


@pytest.mark.slow  # full episodes of every shipped residual: a check of the shipped files
@pytest.mark.parametrize(("env_id", "name", "baseline", "scenario"), _shipped_residuals())
def test_every_shipped_residual_beats_its_baseline_where_it_was_trained(
    env_id: str, name: str, baseline: str, scenario: str
) -> None:
    from agents.loading import pretrained_agents

    metric, _ = MAIN_METRIC[env_id]
    folder = pretrained_agents(env_id)[name]
    env = gym.make(env_id, scenario=scenario, **agent_env_kwargs(folder))
    agent = run_episode(env, load_agent(folder, env), seed=0)
    prior = run_episode(env, baselines.make(baseline, env), seed=0)
    env.close()
    assert agent.termination is None
    margin = RESIDUAL_MARGIN.get(env_id, 0.9)
    assert agent.metrics[metric] < margin * prior.metrics[metric], (
        agent.metrics[metric],
        prior.metrics[metric],
    )


def _mixed_residuals(protocol: str) -> list[tuple[str, str, str, tuple[str, ...]]]:
    from agents.pretrain import SHIPPED

    return [
        (f"stewart_gym/{r.env}", r.agent, r.residual, r.scenarios)
        for r in SHIPPED
        if r.residual is not None and len(r.scenarios) > 1 and r.protocol == protocol
    ]


@pytest.mark.slow  # full episodes in every scenario: a check of the shipped files
@pytest.mark.parametrize(("env_id", "name", "baseline", "scenarios"), _mixed_residuals("paper"))
def test_every_residual_trained_on_mixed_scenarios_beats_its_baseline_over_them(
    env_id: str, name: str, baseline: str, scenarios: tuple[str, ...]
) -> None:
    """A residual trained on several of the paper's scenarios at once was trained on their mix:
    its main metric summed over them (seed-0 episodes) is 10 % below its baseline's, and it
    never fails."""
    from agents.loading import pretrained_agents

    metric, _ = MAIN_METRIC[env_id]
    folder = pretrained_agents(env_id)[name]
    totals = {"agent": 0.0, "prior": 0.0}
    for scenario in scenarios:
        env = gym.make(env_id, scenario=scenario, **agent_env_kwargs(folder))
        agent = run_episode(env, load_agent(folder, env), seed=0)
        prior = run_episode(env, baselines.make(baseline, env), seed=0)
        env.close()
        assert agent.termination is None, scenario
        totals["agent"] += agent.metrics[metric]
        totals["prior"] += prior.metrics[metric]
    assert totals["agent"] < 0.9 * totals["prior"], totals


#: drawn test episodes a scenario for the benchmark bar of a shipped residual
BAR_EPISODES = 6


@pytest.mark.slow  # drawn episodes in every scenario: a check of the shipped files
@pytest.mark.parametrize(("env_id", "name", "baseline", "scenarios"), _mixed_residuals("benchmark"))
def test_every_benchmark_residual_holds_its_baseline_in_every_scenario(
    env_id: str, name: str, baseline: str, scenarios: tuple[str, ...]
) -> None:
    """Issue 29's bar for a residual trained on the training distribution, on drawn test tasks
    (the seeds the tables use): no failure, and in every scenario its mean main metric is not
    above the upper end of its baseline's 95 % interval on the same episodes (it can always
    output zero, so worse than that is a defect)."""
    from agents.registry import evaluation_cell
    from stewart_gym.statistics import mean_interval

    metric, _ = MAIN_METRIC[env_id]
    for scenario in scenarios:
        cells = [
            evaluation_cell(p, env_id, {}, scenario, BAR_EPISODES, 0, "benchmark") for p in (name, baseline)
        ]
        agent_episodes, prior_episodes = (cell().episodes for cell in cells)
        assert not any(episode["failure_rate"] for episode in agent_episodes), scenario
        agent, prior = ([episode[metric] for episode in run] for run in (agent_episodes, prior_episodes))
        interval = mean_interval(prior)
        assert float(np.mean(agent)) <= interval.high, (scenario, np.mean(agent), interval)


def test_every_recipe_reads_a_hyperparameter_entry_with_its_prior() -> None:
    from agents.pretrain import RECIPES, command

    for recipe in RECIPES:
        args = command(recipe)
        path = args[args.index("--hyperparams") + 1] if "--hyperparams" in args else None
        config = load_hyperparameters(
            f"stewart_gym/{recipe.env}", recipe.algorithm, recipe.residual is not None, path
        )
        assert config.prior == (recipe.residual or "hold"), recipe
    assert len({(r.env, r.agent) for r in RECIPES}) == len(RECIPES)


def test_correction_cost_is_subtracted_from_the_training_reward_only() -> None:
    from agents.wrappers import LearningWrapper

    rewards = []
    for cost in (0.0, 0.5):
        env = LearningWrapper(gym.make(POSTURE), prior="fl_lqr", action_scale=0.01, correction_cost=cost)
        env.reset(seed=3)
        correction = np.full(env.action_space.shape, 0.6, dtype=np.float32)
        rewards.append([env.step(correction)[1] for _ in range(3)])
        env.close()
    np.testing.assert_allclose(np.array(rewards[0]) - np.array(rewards[1]), 0.5 * 0.36, rtol=1e-6)
    with pytest.raises(ValueError, match="correction_cost"):
        LearningWrapper(gym.make(POSTURE), correction_cost=-1.0)


def test_error_cost_is_the_mean_scaled_error_and_is_bounded() -> None:
    from agents.wrappers import MAX_ERROR_COST, LearningWrapper

    rewards, errors = [], None
    for cost in (0.0, 0.05):
        env = LearningWrapper(gym.make(PUMA), action_scale=0.5, error_cost=cost)
        env.reset(seed=3)
        rewards.append(env.step(np.zeros(env.action_space.shape, dtype=np.float32))[1])
        errors = np.minimum(np.abs(env.interface.last_errors), 10.0)
        env.close()
    assert errors is not None and float(np.mean(errors)) > 1.0  # the 0.87 rad start, in 0.2 rad units
    assert rewards[0] - rewards[1] == pytest.approx(0.05 * float(np.mean(errors)), rel=1e-6)
    with pytest.raises(ValueError, match="error_cost"):
        LearningWrapper(gym.make(PUMA), error_cost=MAX_ERROR_COST * 1.5)


def test_reward_weights_reweigh_the_env_terms_and_keep_the_alive_bonus() -> None:
    from agents.wrappers import LearningWrapper

    vibration = "stewart_gym/StewartVibration-v0"
    steps = []
    for weights in (None, {"reward_angular": 0.1}):
        env = LearningWrapper(gym.make(vibration), prior="iff", action_scale=0.01, reward_weights=weights)
        env.reset(seed=2)
        steps.append(env.step(np.zeros(env.action_space.shape, dtype=np.float32)))
        env.close()
    (_, plain, *_, info), (_, weighted, *_) = steps
    assert info["reward_angular"] > 0.1
    assert plain - weighted == pytest.approx(0.9 * info["reward_angular"], rel=1e-9)
    for bad, match in (({"reward_alive": 0.0}, "reward_alive"), ({"reward_angular": -1.0}, "reward_angular")):
        with pytest.raises(ValueError, match=match):
            LearningWrapper(gym.make(vibration), reward_weights=bad)


def test_imitation_clones_the_teacher_into_a_pure_actor_and_fills_the_replay_buffer() -> None:
    import stable_baselines3 as sb3
    from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

    from agents.imitation import imitate, teacher_label
    from agents.wrappers import LearningWrapper

    servo = "stewart_gym/StewartServo-v0"

    def make() -> gym.Env:
        return LearningWrapper(gym.make(servo, action_mode="angle"), action_scale=0.3)

    venv = VecNormalize(DummyVecEnv([make]), norm_reward=False)
    venv.seed(0)
    model = sb3.TD3("MlpPolicy", venv, seed=0, device="cpu", policy_kwargs={"net_arch": [64, 64]})
    result = imitate(model, venv, "servo_ik", 1500, epochs=30)
    assert result.steps == 1500 and model.replay_buffer.size() == 1500
    assert result.label_rms > 0.1 and result.fit_mse < 0.1 * result.label_rms**2
    # on a fresh episode the cloned actor gives the teacher's correction, within a tenth of its rms
    probe = make()
    teacher = baselines.make("servo_ik", probe.env)
    features, _ = probe.reset(seed=5)
    errors = []
    for _ in range(200):
        label = teacher_label(probe, teacher)
        action, _ = model.predict(venv.normalize_obs(features[None, :])[0], deterministic=True)
        errors.append(np.abs(action - label).mean())
        features, *_ = probe.step(label)
    assert float(np.mean(errors)) < 0.1 * result.label_rms
    assert main(["train", "StewartServo-v0", "--imitate", "iff"]) == 2
    assert main(["train", "StewartServo-v0", "--imitate", "servo_ik", "--residual", "servo_ik"]) == 2


def test_a_residual_clones_the_teachers_difference_from_its_prior() -> None:
    import stable_baselines3 as sb3
    from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

    from agents.imitation import imitate, teacher_label
    from agents.wrappers import LearningWrapper

    puma = "stewart_gym/Puma560Tracking-v0"

    def make() -> gym.Env:
        return LearningWrapper(gym.make(puma, reference="sine"), prior="pd_gravity", action_scale=0.5)

    venv = VecNormalize(DummyVecEnv([make]), norm_reward=False)
    venv.seed(0)
    model = sb3.PPO("MlpPolicy", venv, seed=0, device="cpu", n_steps=64, batch_size=64)
    result = imitate(model, venv, "computed_torque", 1500, epochs=40)
    assert result.label_rms > 0.05
    # the label is the teacher's action less the prior's, in units of the correction's span
    probe = make()
    teacher, prior = baselines.make("computed_torque", probe.env), baselines.make("pd_gravity", probe.env)
    probe.reset(seed=5)
    raw = probe.raw_observation
    expected = (teacher.predict(raw)[0] - prior.predict(raw)[0]) / 0.5
    np.testing.assert_allclose(
        teacher_label(probe, baselines.make("computed_torque", probe.env)), np.clip(expected, -1, 1)
    )
    # driven by the clone on its prior, the arm tracks the sine closer than the prior alone
    errors = {}
    for name in ("clone", "prior"):
        features, _ = probe.reset(seed=5)
        total = 0.0
        for _ in range(200):
            if name == "clone":
                action, _ = model.predict(venv.normalize_obs(features[None, :])[0], deterministic=True)
            else:
                action = np.zeros(6, dtype=np.float32)
            features, _, terminated, _, info = probe.step(action)
            assert not terminated
            total += float(np.sum((info["reference_joint_positions"] - info["joint_positions"]) ** 2))
        errors[name] = total
    assert errors["clone"] < 0.5 * errors["prior"]


def test_imitation_cost_pays_the_distance_from_the_teacher_in_training_only() -> None:
    from agents.wrappers import LearningWrapper

    servo = "stewart_gym/StewartServo-v0"
    rewards, labels = [], []
    for cost in (0.0, 2.0):
        env = LearningWrapper(
            gym.make(servo, action_mode="angle"), action_scale=0.3, teacher="servo_ik", imitation_cost=cost
        )
        env.reset(seed=4, options={"reference": "step"})  # 10 mm off home at once
        labels.append(env.teacher_correction())
        env.reset(seed=4, options={"reference": "step"})  # the teacher starts afresh
        rewards.append(env.step(np.zeros(6, dtype=np.float32))[1])
        env.close()
    assert float(np.mean(labels[0] ** 2)) > 0.01
    assert rewards[0] - rewards[1] == pytest.approx(2.0 * float(np.mean(labels[0] ** 2)), rel=1e-6)
    with pytest.raises(ValueError, match="imitation_cost needs a teacher other than the prior"):
        LearningWrapper(gym.make(POSTURE), prior="fl_lqr", teacher="fl_lqr", imitation_cost=1.0)
    with pytest.raises(ValueError, match="imitation_cost"):
        LearningWrapper(gym.make(servo), imitation_cost=1.0)
