"""Every policy by name from Python (:mod:`agents.registry`): the same names, checks and
descriptions as the CLI, and the baselines without the rl extra."""

from __future__ import annotations

import subprocess
import sys

import gymnasium as gym
import pytest

import agents
import baselines
from agents.loading import agent_env_kwargs, pretrained_agents
from agents.registry import check_policies, fitting_agents, policy_env_kwargs, policy_names, shipped_agents
from stewart_gym.cli import main
from stewart_gym.validation import ConfigurationError

POSTURE = "stewart_gym/StewartPosture-v0"


def test_list_policies_is_what_the_cli_lists(capsys) -> None:
    policies = agents.list_policies("StewartPosture-v0")
    own = baselines.baselines_for(POSTURE)
    assert list(policies)[: len(own)] == own
    assert list(policies)[len(own) :] == list(pretrained_agents(POSTURE))
    assert main(["list"]) == 0
    out = capsys.readouterr().out
    for name, description in policies.items():
        assert any(line.split() == [name, *description.split()] for line in out.splitlines()), name


def test_make_policy_builds_a_baseline_and_refuses_an_unknown_name() -> None:
    env = agents.make_policy_env("fl_lqr", POSTURE)
    try:
        assert isinstance(agents.make_policy("fl_lqr", env), baselines.BaselinePolicy)
        with pytest.raises(ConfigurationError, match="unknown policy 'nope'.*baselines: zero.*agents: "):
            agents.make_policy("nope", env)
        with pytest.raises(ConfigurationError, match="does not drive"):
            agents.make_policy("iff", env)  # a baseline of another env
    finally:
        env.close()


def test_a_baselines_env_keywords_come_with_it() -> None:
    assert policy_env_kwargs("servo_ik", "StewartServo-v0") == {"action_mode": "angle"}
    assert policy_env_kwargs("servo_ik", "StewartServo-v0", {"action_mode": "torque"}) == {
        "action_mode": "torque"
    }  # the caller's keywords win
    env = agents.make_policy_env("servo_ik", "StewartServo-v0", scenario="noise")
    try:
        assert env.unwrapped.action_mode == "angle" and env.unwrapped.scenario.name == "noise"
    finally:
        env.close()


def test_policy_names_resolve_all_and_refuse_unknown_ones() -> None:
    assert policy_names(POSTURE) == baselines.baselines_for(POSTURE)
    pose_agents = [name for name in shipped_agents(POSTURE) if name in fitting_agents(POSTURE)]
    assert policy_names(POSTURE, "all") == [*baselines.baselines_for(POSTURE), *pose_agents]
    assert policy_names(POSTURE, "zero,sb3:/some/where") == ["zero", "sb3:/some/where"]
    with pytest.raises(
        ConfigurationError, match="unknown policy 'passive' for stewart_gym/StewartPosture-v0"
    ):
        policy_names(POSTURE, "zero,passive")
    with pytest.raises(ConfigurationError, match="unknown env"):
        policy_names("NoSuchEnv-v0")


def test_compare_by_default_sets_the_baselines_against_the_fitting_shipped_agents() -> None:
    """``stewart-gym compare ENV`` without ``--policies``: baselines, then the shipped agents of
    the env as the keywords build it (a servo agent's own action mode is no conflict; an agent of
    another observation mode joins only that mode's table)."""
    pytest.importorskip("stable_baselines3")
    default = policy_names(POSTURE, None, agents_by_default=True)
    assert default[: len(baselines.baselines_for(POSTURE))] == baselines.baselines_for(POSTURE)
    assert "bc_ppo" in default and "leg_bc_ppo" not in default
    servo = "stewart_gym/StewartServo-v0"
    assert set(shipped_agents(servo)) <= set(policy_names(servo, None, agents_by_default=True))
    assert fitting_agents(servo, {"action_mode": "torque"}) == []  # both drive angle targets
    legs = fitting_agents(POSTURE, {"observation": "leg_lengths"})
    assert "bc_ppo" not in legs and legs == ["leg_bc_ppo"]
    for name in legs:
        assert agent_env_kwargs(pretrained_agents(POSTURE)[name])["observation"] == "leg_lengths"


def test_a_shipped_agent_by_name_and_by_path() -> None:
    pytest.importorskip("stable_baselines3")
    from agents.policy import AgentPolicy

    env = agents.make_policy_env("bc_ppo", POSTURE)
    try:
        policy = agents.make_policy("bc_ppo", env)
        assert isinstance(policy, AgentPolicy) and policy.name == "bc_ppo"
        path = f"sb3:{pretrained_agents(POSTURE)['bc_ppo']}"
        assert isinstance(agents.make_policy(path, env), AgentPolicy)
    finally:
        env.close()
    env = gym.make("stewart_gym/StewartServo-v0")
    try:
        with pytest.raises(ConfigurationError, match="trained on StewartPosture-v0"):
            agents.make_policy(path, env)
        with pytest.raises(ConfigurationError, match="unknown policy 'leg_bc_ppo'"):
            agents.make_policy("leg_bc_ppo", env)  # a shipped agent of another env
    finally:
        env.close()
    with pytest.raises(ConfigurationError, match="no saved agent"):
        check_policies(POSTURE, ["zero", "sb3:/no/such/agent"])


#: imports torch and stable-baselines3 fail, as when the rl extra is not installed
_WITHOUT_RL = """
import sys
class _Absent:
    def find_spec(self, name, path=None, target=None):
        if name.split('.')[0] in ('torch', 'stable_baselines3'):
            raise ImportError(f'no module named {name!r} (the rl extra is absent)')
        return None
sys.meta_path.insert(0, _Absent())
"""


def test_the_cli_and_the_registry_work_without_the_rl_extra() -> None:
    script = _WITHOUT_RL + (
        "import agents\n"
        "assert 'zero' in agents.list_policies('StewartPosture-v0')\n"
        "from stewart_gym.cli import main\n"
        "code = main(['compare', 'StewartPosture-v0', '--policies', 'zero', '--scenarios', 'nominal',"
        " '--episodes', '1', '--env-kwarg', 'max_episode_steps=5'])\n"
        "assert code == 0, code\n"
        "assert main(['list']) == 0\n"
        "assert main(['run', 'StewartPosture-v0', '--policy', 'bc_ppo']) == 2\n"
        "assert not any(m.split('.')[0] in ('torch', 'stable_baselines3') for m in sys.modules)\n"
    )
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-3000:]
    assert "zero" in done.stdout and "stewart_gym/StewartPosture-v0" in done.stdout
    assert "loading agents needs stable-baselines3" in done.stderr
