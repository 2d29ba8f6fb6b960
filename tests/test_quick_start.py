"""The README's quick start is what CI runs, and its extras load every agent the default
``compare`` runs; with an extra missing, the default leaves those agents out in one line."""

from __future__ import annotations

import importlib.metadata
import importlib.util
import re
import shutil
import subprocess
import sys
import warnings
from pathlib import Path

import pytest

import agents
import agents.loading
import baselines
from agents.algorithms import ALGORITHMS
from agents.loading import pretrained_agents, read_metadata
from agents.registry import AgentsLeftOutWarning, policy_names, shipped_agents
from stewart_gym.cli import main
from stewart_gym.envs import ENV_IDS

ROOT = Path(__file__).resolve().parent.parent


def _commands() -> list[str]:
    done = [
        subprocess.run(
            [sys.executable, str(ROOT / ".ci" / "readme_command.py"), str(n)], capture_output=True, text=True
        )
        for n in (1, 2, 3)
    ]
    assert done[2].returncode == 2  # there are two, no third
    return [d.stdout.strip() for d in done[:2]]


def test_ci_runs_the_readme_quick_start_commands() -> None:
    compare, tests = _commands()
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    block = readme.split("## Quick start", 1)[1].split("```", 2)[1]
    assert [line for line in block.splitlines()[1:] if line and not line.startswith("#")] == [compare, tests]
    assert compare.startswith("pip install torch==2.13.0 && ") and "stewart-gym compare " in compare
    assert tests.startswith("pip install torch==2.13.0 && ") and "python -m pytest" in tests
    assert "-n 2" in tests  # the suite runs on both cores
    ci = (ROOT / ".ci" / "run").read_text(encoding="utf-8")
    # both lines are evaluated as read, the first in its own virtualenv before the suite's
    assert re.search(
        r'quick_start="\$\(python \.ci/readme_command\.py 1\) --episodes 1 --scenarios nominal"', ci
    )
    assert 'eval "$quick_start"' in ci
    # the test command is written out in .ci/run, checked there against the README, then run
    assert f"tests='{tests}'" in ci and '"$(python .ci/readme_command.py 2)"' in ci
    assert "pip install torch==2.13.0\n" in ci.replace("  #", "\n#").replace(" #", "\n#")
    assert "\nPYTHONHASHSEED=0 python -m pytest -q -n 2\n" in ci
    assert (
        ci.index("python3 -m venv .venv-quickstart")
        < ci.index('eval "$quick_start"')
        < ci.index("python3 -m venv .venv\n")
    )


def _extras(command: str) -> list[str]:
    found = re.search(r'pip install -e "\.\[([a-z0-9,]+)\]"', command)
    assert found, command
    return found.group(1).split(",")


def _distribution(requirement: str) -> str:
    return re.split(r"[<>=!\[; ]", requirement, maxsplit=1)[0].lower().replace("_", "-")


def test_the_quick_start_extras_load_every_shipped_agent() -> None:
    """Every package a shipped agent needs (stable-baselines3 and its algorithm's) is a
    requirement of the extras the quick start's first command installs."""
    tomllib = pytest.importorskip("tomllib")  # Python 3.11
    optional = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"][
        "optional-dependencies"
    ]
    installed = {_distribution(r) for extra in _extras(_commands()[0]) for r in optional[extra]}
    module_dists = importlib.metadata.packages_distributions()
    checked = 0
    for env_id in ENV_IDS:
        for name, folder in pretrained_agents(env_id).items():
            algorithm = ALGORITHMS[read_metadata(folder)["algorithm"]]
            for module in {"stable_baselines3", algorithm.package}:
                dists = {d.lower().replace("_", "-") for d in module_dists.get(module, [module])}
                assert dists & installed, f"{env_id}/{name} needs {module}, not in the quick start's extras"
            checked += 1
    from agents.pretrain import SHIPPED

    assert checked == len(SHIPPED) >= 8  # every shipped recipe was checked


#: the metadata of a CrossQ agent (sb3-contrib), the posture crossq withdrawn on the benchmark protocol
CONTRIB_METADATA = ROOT / "docs" / "attempts" / "StewartPosture-v0" / "crossq" / "metadata.json"


@pytest.fixture
def contrib_agent_shipped(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """A pretrained directory read in place of ``agents/pretrained``: the posture platform ships
    the real ``bc_ppo`` (PPO, stable-baselines3 alone) and ``crossq``, a CrossQ agent that needs
    sb3_contrib (its metadata only: with the package absent, nothing reaches its network)."""
    posture = tmp_path / "pretrained" / "StewartPosture-v0"
    shutil.copytree(pretrained_agents("StewartPosture-v0")["bc_ppo"], posture / "bc_ppo")
    (posture / "crossq").mkdir()
    shutil.copy(CONTRIB_METADATA, posture / "crossq" / "metadata.json")
    assert read_metadata(posture / "crossq")["algorithm"] == "CrossQ"
    # the one place the shipped agents are looked up (agents.registry asks agents.loading)
    monkeypatch.setattr(agents.loading, "PRETRAINED_DIR", tmp_path / "pretrained")
    assert shipped_agents("StewartPosture-v0") == ["bc_ppo", "crossq"]  # the patch took
    return posture


def test_without_sb3_contrib_the_default_compare_leaves_a_contrib_agent_out_in_one_line(
    contrib_agent_shipped: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    pytest.importorskip("stable_baselines3")
    posture_baselines = baselines.baselines_for("stewart_gym/StewartPosture-v0")
    if importlib.util.find_spec("sb3_contrib") is not None:  # with the package it is not left out
        with warnings.catch_warnings():
            warnings.simplefilter("error", AgentsLeftOutWarning)
            names = policy_names("StewartPosture-v0", None, agents_by_default=True)
        assert names == [*posture_baselines, "bc_ppo", "crossq"]
    monkeypatch.setitem(sys.modules, "sb3_contrib", None)  # as if the package were absent
    with pytest.warns(UserWarning, match=r"left out the shipped agent\(s\) crossq .*needs? sb3_contrib"):
        names = policy_names("StewartPosture-v0", None, agents_by_default=True)
    assert names == [*posture_baselines, "bc_ppo"]
    code = main(
        [
            "compare",
            "StewartPosture-v0",
            "--scenarios",
            "nominal",
            "--episodes",
            "1",
            "--env-kwarg",
            "max_episode_steps=3",
        ]
    )
    captured = capsys.readouterr()
    assert code == 0
    notes = [line for line in captured.err.splitlines() if "left out" in line]
    assert len(notes) == 1 and notes[0].startswith("stewart-gym: warning: ")
    assert "crossq" in notes[0] and "pip install 'stewart-gym[rl]'" in notes[0]
    table = {line.split()[0] for line in captured.out.splitlines() if line.split()[1:2] == ["nominal"]}
    assert {"fl_lqr", "bc_ppo"} <= table and "crossq" not in table
    # named explicitly it stays an error naming the extra
    assert main(["compare", "StewartPosture-v0", "--policies", "crossq", "--scenarios", "nominal"]) == 2
    assert "stewart-gym[rl]" in capsys.readouterr().err
    # the listing says so too, of that agent alone
    listed = agents.list_policies("StewartPosture-v0")
    assert "not loadable here: needs sb3_contrib" in listed["crossq"]
    assert "not loadable here" not in listed["bc_ppo"]
