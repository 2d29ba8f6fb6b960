"""An env and a controller from a package outside stewart_gym (``tests/outside/mytoy``), through
the public paths only: the CLI's ``module:id`` form, ``baselines.register`` (and its entry-point
group), training, and the contract suite's own command, each run as a user would from a shell."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace

import gymnasium as gym
import numpy as np
import pytest

import baselines
from baselines import registry
from baselines.policy import ZeroPolicy
from stewart_gym.envs import canonical_env_id
from stewart_gym.evaluation import run_episode
from stewart_gym.validation import ConfigurationError

OUTSIDE = Path(__file__).parent / "outside"
ENV = "mytoy:mytoy/StewartLagLeg-v0"


def _shell(*args: str, timeout: int = 300) -> subprocess.CompletedProcess[str]:
    """Run a command in a child process whose path has the outside package, as its user's has."""
    env = {**os.environ, "PYTHONPATH": str(OUTSIDE)}
    return subprocess.run(args, capture_output=True, text=True, timeout=timeout, env=env, cwd=OUTSIDE)


def _cli(*args: str, timeout: int = 300) -> subprocess.CompletedProcess[str]:
    return _shell(sys.executable, "-m", "stewart_gym.cli", *args, timeout=timeout)


def test_the_outside_baseline_tracks_where_the_zero_action_lets_the_platform_fall() -> None:
    import mytoy

    env = gym.make(mytoy.ENV_ID, max_episode_steps=200)
    try:
        hold = run_episode(env, baselines.make("leg_pd", env), seed=0)
        still = run_episode(env, baselines.make("zero", env), seed=0)
    finally:
        env.close()
    assert still.termination is not None and hold.termination is None
    assert hold.metrics["rmse_position_mm"] < 0.1 * still.metrics["rmse_position_mm"]
    assert "leg_pd" not in baselines.baselines_for("StewartPosture-v0")  # its env only


def test_compare_takes_the_module_id_form_and_finds_the_outside_baseline() -> None:
    done = _cli(
        "compare", ENV, "--policies", "zero,leg_pd,fl_lqr", "--scenarios", "nominal",
        "--episodes", "1", "--env-kwarg", "max_episode_steps=100",
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    rows = {line.split()[0] for line in done.stdout.splitlines() if line.split()[1:2] == ["nominal"]}
    assert rows == {"zero", "leg_pd", "fl_lqr"}, done.stdout


def test_train_and_run_an_agent_on_the_outside_env_with_the_outside_baseline_as_prior(tmp_path) -> None:
    pytest.importorskip("stable_baselines3")
    out = tmp_path / "agent"
    done = _cli(
        "train", ENV, "--algo", "PPO", "--timesteps", "300", "--residual", "leg_pd",
        "--out", str(out), "--eval-every", "0", "--hyperparams", "mytoy/hyperparams/residual_ppo.yml",
        "--env-kwarg", "max_episode_steps=100",
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    assert (out / "model.zip").is_file()
    done = _cli("run", ENV, "--policy", f"sb3:{out}", "--env-kwarg", "max_episode_steps=50")
    assert done.returncode == 0, done.stderr


def test_the_contract_suite_runs_on_the_outside_env_by_its_own_command() -> None:
    done = _shell(
        sys.executable, "-m", "stewart_gym.testing", ENV, "-q", "-p", "no:randomly",
        "-k", "info_keys or rgb_array or human_render or bad_constructor",
    )  # fmt: skip
    assert done.returncode == 0, done.stdout + done.stderr
    assert (
        " passed" in done.stdout
        and "mytoy/StewartLagLeg-v0" in done.stdout + done.stderr
        or " passed" in done.stdout
    )


@pytest.mark.slow
def test_the_whole_contract_suite_runs_on_the_outside_env_by_its_own_command() -> None:
    done = _shell(sys.executable, "-m", "stewart_gym.testing", ENV, "-q", timeout=900)
    assert done.returncode == 0, done.stdout + done.stderr


def test_versions_stand_side_by_side_and_an_env_is_named_by_its_registration(monkeypatch) -> None:
    """A revision that changes results is a new registration (here a new default), the old one
    kept: one class, two names."""
    import mytoy

    v1 = "mytoy/StewartLagLeg-v1"
    monkeypatch.setitem(gym.registry, v1, gym.spec(mytoy.ENV_ID))  # restored after the test
    gym.registry.pop(v1)
    gym.register(
        id=v1, entry_point="mytoy.lag_leg:StewartLagLegEnv", max_episode_steps=1000, kwargs={"leg_lag": 0.01}
    )
    with pytest.warns(DeprecationWarning, match="out of date"):  # Gymnasium's own note on v0
        first = gym.make(mytoy.ENV_ID)
    second = gym.make(v1)
    try:
        assert type(first.unwrapped) is type(second.unwrapped)
        assert (first.unwrapped.env_name, second.unwrapped.env_name) == (
            "StewartLagLeg-v0",
            "StewartLagLeg-v1",
        )
        assert (first.unwrapped.leg_lag, second.unwrapped.leg_lag) == (0.005, 0.01)
        assert "leg_pd" in baselines.baselines_for(v1)
        forces = []
        for env in (first, second):
            env.reset(seed=0)
            info = env.step(np.ones(6, dtype=np.float32))[4]
            forces.append(info["lagged_leg_forces"])
        assert np.all(forces[1] < forces[0])  # the slower legs lag more after one step
    finally:
        first.close()
        second.close()


def test_unknown_envs_and_modules_are_one_line_errors() -> None:
    with pytest.raises(ConfigurationError, match="cannot import module 'no_such_pkg'"):
        canonical_env_id("no_such_pkg:Some/Env-v0")
    for name in ("no_such_pkg:Some/Env-v0", "mytoy:mytoy/NoSuch-v0"):
        done = _cli("compare", name)
        assert done.returncode == 2 and len(done.stderr.strip().splitlines()) == 1, done.stderr
        assert done.stderr.startswith("stewart-gym: error: ")
    done = _shell(sys.executable, "-m", "stewart_gym.testing", "NoSuch-v0")
    assert done.returncode == 2 and "unknown env 'NoSuch-v0'" in done.stderr


def test_register_refuses_a_taken_name_and_a_class_that_is_not_a_baseline() -> None:
    with pytest.raises(ConfigurationError, match="name: baseline 'fl_lqr' is already registered"):
        baselines.register("fl_lqr", ZeroPolicy, "another")
    with pytest.raises(ConfigurationError, match="classes: .* is not a BaselinePolicy"):
        baselines.register("not_a_policy", dict, "a dict")  # type: ignore[arg-type]
    with pytest.raises(ConfigurationError, match="classes: 'nocolon' is not 'module:Class'"):
        baselines.register("bad_path", "nocolon", "no class")
    assert "not_a_policy" not in baselines.all_baselines()


def test_an_installed_package_registers_its_baselines_through_the_entry_point_group(monkeypatch) -> None:
    def register_mine() -> None:
        baselines.register("entry_point_zero", ZeroPolicy, "registered by an entry point")

    point = SimpleNamespace(load=lambda: register_mine)
    seen = []

    def entry_points(group: str) -> list[SimpleNamespace]:
        seen.append(group)
        return [point]

    monkeypatch.setattr(registry.metadata, "entry_points", entry_points)
    monkeypatch.setattr(registry, "_entry_points_read", False)
    monkeypatch.setitem(registry._BASELINES, "zero", registry._BASELINES["zero"])  # restored after
    try:
        assert "entry_point_zero" in baselines.all_baselines()
        assert seen == ["stewart_gym.baselines"]
        env = gym.make("stewart_gym/StewartPosture-v0")
        try:
            policy = baselines.make("entry_point_zero", env)
            action, _ = policy.predict(env.reset(seed=0)[0])
            assert np.all(action == 0.0)
        finally:
            env.close()
    finally:
        registry._BASELINES.pop("entry_point_zero", None)
        registry._drivers.cache_clear()
