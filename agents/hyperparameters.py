"""Per-env hyperparameters, kept as rl-zoo3 YAML (``agents/hyperparams/<algo>.yml``).

Each entry is keyed by the env id and holds SB3 constructor keywords plus the zoo's own keys:
``n_timesteps``, ``policy`` (default: the algorithm's, ``MlpLstmPolicy`` for RecurrentPPO),
``n_envs`` (training envs per scenario, default 1), ``normalize``, ``env_kwargs`` and
``env_wrapper`` (our :class:`LearningWrapper` with its ``prior``, ``action_scale``, ``leak_time``
and ``randomize_task``), so that
``python -m rl_zoo3.train --algo sac --env stewart_gym/StewartPosture-v0 --gym-packages stewart_gym
--conf-file agents/hyperparams/sac.yml`` reads the same file. ``policy_kwargs`` is a Python
expression in the zoo's style; only ``dict(...)`` of literals and ``nn.<Activation>`` are accepted.
"""

from __future__ import annotations

import ast
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from agents.training_config import InterfaceSettings
from stewart_gym.validation import ConfigurationError

HYPERPARAMS_DIR = Path(__file__).resolve().parent / "hyperparams"
#: the folder that holds the ``agents`` package: recorded paths are relative to it
PACKAGE_ROOT = HYPERPARAMS_DIR.parent.parent


def recorded_path(source: str | Path) -> str:
    """How an agent's metadata names its hyperparameter file: relative to the folder holding the
    ``agents`` package (``agents/hyperparams/ppo.yml``) when inside it, else by its file name, so
    that no shipped file carries a path of the machine it was trained on."""
    path = Path(source).resolve()
    try:
        return path.relative_to(PACKAGE_ROOT).as_posix()
    except ValueError:
        return path.name


WRAPPER = "agents.wrappers.LearningWrapper"
_ZOO_ONLY = ("n_timesteps", "policy", "normalize", "env_wrapper", "n_envs", "env_kwargs")


@dataclass
class Hyperparameters:
    source: Path
    parameters: dict[str, Any]
    n_timesteps: int
    #: SB3 policy name (rl-zoo3's ``policy``); None: the algorithm's default
    policy: str | None = None
    #: training envs per scenario (rl-zoo3's ``n_envs``)
    n_envs: int = 1
    prior: str = "hold"
    action_scale: float = 0.1
    leak_time: float = 2.0
    randomize_task: bool = True
    task_space: bool = False
    correction_cost: float = 0.0
    error_cost: float = 0.0
    #: training-only weights of the env's reward terms (LearningWrapper ``reward_weights``)
    reward_weights: dict[str, float] = field(default_factory=dict)
    #: training-only imitation cost toward a teacher (LearningWrapper ``teacher``, ``imitation_cost``)
    teacher: str | None = None
    imitation_cost: float = 0.0
    normalize: dict[str, Any] = field(default_factory=lambda: {"norm_obs": True, "norm_reward": False})
    #: env constructor keywords of the entry (rl-zoo3's ``env_kwargs``), e.g. ``action_mode``
    env_kwargs: dict[str, Any] = field(default_factory=dict)
    extra: dict[str, Any] = field(default_factory=dict)

    @property
    def interface(self) -> InterfaceSettings:
        """The entry's learning interface: its wrapper's ``prior``, ``action_scale``,
        ``leak_time`` and ``task_space``."""
        return InterfaceSettings(self.prior, self.action_scale, self.leak_time, self.task_space)


def _policy_kwargs(text: str) -> dict[str, Any]:
    import torch.nn as nn

    tree = ast.parse(text, mode="eval")
    allowed = (
        *(ast.Expression, ast.Call, ast.Name, ast.Load, ast.keyword, ast.List, ast.Constant),
        *(ast.Attribute, ast.UnaryOp, ast.USub, ast.Dict, ast.Tuple),
    )
    for node in ast.walk(tree):
        if not isinstance(node, allowed):
            raise ConfigurationError(f"policy_kwargs: {type(node).__name__} is not allowed in {text!r}")
    return eval(compile(tree, "policy_kwargs", "eval"), {"__builtins__": {}, "dict": dict, "nn": nn})  # noqa: S307


def _literal_dict(entry: dict[str, Any], key: str, source: Path) -> dict[str, Any]:
    """``entry[key]``, a dict or the zoo's string form of one (``"{'a': 1}"``); {} when absent."""
    value = entry.get(key) or {}
    if isinstance(value, str):
        try:
            value = ast.literal_eval(value)
        except (ValueError, SyntaxError) as error:
            raise ConfigurationError(f"{source.name}: {key} is not a Python literal: {value!r}") from error
    if not isinstance(value, dict):
        raise ConfigurationError(f"{source.name}: {key} must be a dict, got {value!r}")
    return dict(value)


def _n_envs(value: Any, source: Path) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or value < 1:
        raise ConfigurationError(f"{source.name}: n_envs must be an integer >= 1, got {value!r}")
    return value


def load_hyperparameters(
    env_id: str, algorithm: str, residual: bool = False, path: str | Path | None = None
) -> Hyperparameters:
    """The entry of ``env_id`` in the YAML for ``algorithm`` (``residual_<algo>.yml`` for a
    residual agent); ``ConfigurationError`` if the file or entry is missing."""
    import yaml

    name = f"{'residual_' if residual else ''}{algorithm.lower()}.yml"
    source = Path(path) if path is not None else HYPERPARAMS_DIR / name
    if not source.is_file():
        raise ConfigurationError(f"no hyperparameter file {str(source)!r}")
    with open(source, encoding="utf-8") as f:
        table = yaml.safe_load(f) or {}
    key = env_id if env_id in table else env_id.split("/", 1)[-1]
    if key not in table:
        raise ConfigurationError(f"{source.name} has no entry for {env_id}")
    entry = dict(table[key])
    wrapper: dict[str, Any] = {}
    for item in entry.get("env_wrapper", []) or []:
        if isinstance(item, dict) and WRAPPER in item:
            wrapper = dict(item[WRAPPER] or {})
    parameters = {k: v for k, v in entry.items() if k not in _ZOO_ONLY}
    if isinstance(parameters.get("policy_kwargs"), str):
        parameters["policy_kwargs"] = _policy_kwargs(parameters["policy_kwargs"])
    for key_name in ("learning_rate", "buffer_size", "learning_starts", "batch_size", "ent_coef"):
        value = parameters.get(key_name)
        if isinstance(value, str) and not value.startswith("auto"):
            parameters[key_name] = float(value)
    int_keys = ("buffer_size", "learning_starts", "batch_size", "n_steps", "n_epochs", "gradient_steps")
    for int_key in (*int_keys, "policy_delay", "top_quantiles_to_drop_per_net"):
        if int_key in parameters and not isinstance(parameters[int_key], list):
            parameters[int_key] = int(parameters[int_key])
    noise_type, noise_std = parameters.pop("noise_type", None), parameters.pop("noise_std", None)
    if noise_type is not None:
        if noise_type != "normal":
            raise ConfigurationError(
                f"{source.name}: only noise_type 'normal' is supported, got {noise_type!r}"
            )
        parameters["action_noise_std"] = float(noise_std if noise_std is not None else 0.1)
    if isinstance(parameters.get("train_freq"), list):
        parameters["train_freq"] = tuple(parameters["train_freq"])
    normalize = _literal_dict(entry, "normalize", source)
    if set(normalize) - {"norm_obs", "norm_reward"}:
        raise ConfigurationError(
            f"{source.name}: normalize must be a dict of norm_obs/norm_reward, got {normalize!r}"
        )
    env_kwargs = _literal_dict(entry, "env_kwargs", source)
    return Hyperparameters(
        source=source,
        env_kwargs=env_kwargs,
        normalize={"norm_obs": True, "norm_reward": False, **normalize},
        parameters=parameters,
        n_timesteps=int(float(entry.get("n_timesteps", 50_000))),
        policy=None if entry.get("policy") is None else str(entry["policy"]),
        n_envs=_n_envs(entry.get("n_envs", 1), source),
        prior=str(wrapper.get("prior", "hold")),
        action_scale=float(wrapper.get("action_scale", 0.1)),
        leak_time=float(wrapper.get("leak_time", 2.0)),
        randomize_task=bool(wrapper.get("randomize_task", True)),
        task_space=bool(wrapper.get("task_space", False)),
        correction_cost=float(wrapper.get("correction_cost", 0.0)),
        error_cost=float(wrapper.get("error_cost", 0.0)),
        reward_weights={k: float(v) for k, v in _literal_dict(wrapper, "reward_weights", source).items()},
        teacher=None if wrapper.get("teacher") is None else str(wrapper["teacher"]),
        imitation_cost=float(wrapper.get("imitation_cost", 0.0)),
    )
