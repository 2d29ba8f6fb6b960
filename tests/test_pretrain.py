"""The recipes of the shipped agents train as their printed ``stewart-gym train`` commands would:
each recipe builds the trainer's own request, the one the command line builds from the command,
and trains through the calls the command makes."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from stewart_gym.cli import build_parser, main
from stewart_gym.cli.train import request_from_args

pytest.importorskip("stable_baselines3")

from agents.pretrain import RECIPES, Recipe, command, options, out_folder, request  # noqa: E402
from agents.training_request import run_training  # noqa: E402

#: a PPO that updates every 64 steps on a small network
TINY_PPO = """StewartPosture-v0:
  policy: 'MlpPolicy'
  n_timesteps: 1000
  n_steps: 64
  batch_size: 32
  n_epochs: 1
  policy_kwargs: "dict(net_arch=[16, 16])"
"""


def _cli_request(args: list[str]):
    return request_from_args(build_parser().parse_args(args))


def _tiny(tmp_path: Path, **fields) -> Recipe:
    (tmp_path / "tiny_ppo.yml").write_text(TINY_PPO)
    # an absolute hyperparameter path stays itself under agents/hyperparams
    source = str(tmp_path / "tiny_ppo.yml")
    return Recipe("StewartPosture-v0", "tiny", "PPO", 192, hyperparams=source, **fields)


def test_every_recipe_builds_the_request_of_its_command() -> None:
    for recipe in RECIPES:
        assert request(recipe) == _cli_request(command(recipe)), recipe


def test_the_out_folder_and_the_seeds_are_the_commands() -> None:
    single = next(r for r in RECIPES if not r.seeds)
    several = next(r for r in RECIPES if r.seeds)
    assert out_folder(single).parts[-4:] == ("agents", "pretrained", single.env, single.agent)
    assert out_folder(several) == Path("out") / several.env / several.agent
    built = request(several)
    assert built.seeds == several.seeds and built.executor.workers == 2
    assert built.config.path == str(out_folder(several))
    assert request(single).seeds == () and request(single).executor.workers == 1
    assert command(several)[command(several).index("--seeds") + 1] == ",".join(map(str, several.seeds))


def test_a_recipe_keeps_the_commands_defaults_for_what_it_leaves_out(tmp_path: Path) -> None:
    recipe = _tiny(tmp_path)
    assert "imitation_steps" not in options(recipe)  # the recipe's 30k apply only with imitate
    config = request(recipe, tmp_path / "agent").config
    assert config.imitation_steps == 20_000 and config.checkpoint_every == 20_000
    imitating = _tiny(tmp_path, imitate="fl_lqr", imitation_steps=300)
    assert request(imitating, tmp_path).config.imitation_steps == 300


def test_a_tiny_recipe_trains_as_its_command(tmp_path: Path, capsys) -> None:
    recipe = _tiny(tmp_path, residual="fl_lqr", residual_scale=0.02, eval_every=0, seed=3)
    out = tmp_path / "recipe"
    built = request(recipe, out)
    assert built == _cli_request(command(recipe, out))
    assert built.config.prior == "fl_lqr" and built.config.action_scale == 0.02
    assert run_training(built) == 0
    assert f"saved {out}" in capsys.readouterr().out
    meta = json.loads((out / "metadata.json").read_text())
    assert (meta["seed"], meta["total_timesteps"], meta["protocol"]) == (3, 192, "paper")
    assert meta["interface"]["prior"] == "fl_lqr" and meta["interface"]["action_scale"] == 0.02
    state = json.loads((out / "checkpoint" / "trainer_state.json").read_text())
    assert state["config"] == built.config.to_json()
    # the command itself writes the same run
    again = tmp_path / "command"
    assert main(command(recipe, again)) == 0
    saved = json.loads((again / "checkpoint" / "trainer_state.json").read_text())["config"]
    assert {**saved, "path": str(out)} == state["config"]
    assert json.loads((again / "metadata.json").read_text())["evaluation"] == meta["evaluation"]
