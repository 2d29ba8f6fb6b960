"""Saved agents: one folder each (``model.zip``, ``vecnormalize.pkl``, ``metadata.json``), the
shipped ones under ``agents/pretrained/<env name>/<agent name>/``.

``load_agent(path, env)`` checks the agent against the env before it drives it
(:mod:`agents.compatibility`): the env id it was trained on, the observation and action spaces,
and (with one warning) the env keywords. A bare SB3 ``.zip`` without metadata is still accepted,
acts on the raw observation, and must have the env's own spaces.
"""

from __future__ import annotations

import json
import pickle
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import gymnasium as gym

from agents.algorithms import LOADABLE, algorithm_class
from agents.compatibility import check_env_id, check_spaces, warn_keyword_differences
from agents.interface import env_name
from agents.training_config import InterfaceSettings
from stewart_gym.validation import ConfigurationError

PRETRAINED_DIR = Path(__file__).resolve().parent / "pretrained"
MODEL_FILE, NORMALIZER_FILE, METADATA_FILE = "model.zip", "vecnormalize.pkl", "metadata.json"


def pretrained_agents(env_id: str) -> dict[str, Path]:
    """Shipped agents of ``env_id``: name -> folder."""
    folder = PRETRAINED_DIR / env_id.split("/", 1)[-1]
    if not folder.is_dir():
        return {}
    return {p.name: p for p in sorted(folder.iterdir()) if (p / METADATA_FILE).is_file()}


def read_metadata(folder: Path) -> dict[str, Any]:
    with open(folder / METADATA_FILE, encoding="utf-8") as f:
        return json.load(f)


@dataclass(frozen=True)
class AgentSummary:
    """What a shipped agent is, from its metadata: what ``stewart-gym list`` and the RL tables
    say of it."""

    algorithm: str
    #: its prior: a baseline's name for a residual, ``"hold"`` for a pure agent
    prior: str
    #: the baseline cloned into it before RL (None: no imitation start)
    teacher: str | None
    steps: int
    minutes: float
    #: RL found a better network than the first evaluation's (for a clone: better than the clone);
    #: False where the folder has no learning curve
    improved_by_rl: bool

    @property
    def start(self) -> str:
        """``"residual on <prior>"``, else ``"pure network"`` (cloned) or ``"pure RL"``."""
        if self.prior != "hold":
            return f"residual on {self.prior}"
        return "pure RL" if self.teacher is None else "pure network"

    @property
    def kind(self) -> str:
        """:attr:`start`, and the teacher it was cloned from."""
        return self.start if self.teacher is None else f"{self.start} cloned from {self.teacher}"


def agent_summary(folder: Path) -> AgentSummary:
    """The :class:`AgentSummary` of the agent saved in ``folder``."""
    meta = read_metadata(folder)
    curve = folder / "evaluations.csv"
    first_evaluation = None  # an agent saved without its learning curve: RL's gain unknown
    if curve.is_file():
        with open(curve, encoding="utf-8") as f:
            next(f)
            first_evaluation = int(next(f).split(",")[0])
    imitation = meta.get("imitation")
    return AgentSummary(
        algorithm=meta["algorithm"],
        prior=meta["interface"]["prior"],
        teacher=imitation["teacher"] if imitation else None,
        steps=int(meta.get("training_timesteps", meta.get("timesteps_done", 0))),
        minutes=meta.get("training_wall_time_s", meta.get("wall_time_s", 0.0)) / 60.0,
        improved_by_rl=first_evaluation is not None and meta.get("best_at_steps", 0) > first_evaluation,
    )


def _sb3() -> Any:
    try:
        import stable_baselines3 as sb3
    except ImportError as error:
        raise ConfigurationError(
            "loading agents needs stable-baselines3: pip install 'stewart-gym[rl]'"
        ) from error
    return sb3


def _load_model(path: Path, algorithm: str | None = None) -> Any:
    _sb3()
    # the metadata's algorithm (its package must be installed: sb3-contrib for TQC, ...), else each
    names = (algorithm,) if algorithm else LOADABLE
    errors = []
    for name in names:
        try:
            cls = algorithm_class(name, "the agent's algorithm")
        except ConfigurationError:
            if algorithm:
                raise
            continue  # sb3-contrib not installed
        try:
            return cls.load(str(path), env=None, device="cpu")
        except Exception as error:  # noqa: BLE001 - the next algorithm may be the right one
            errors.append(f"{name}: {type(error).__name__}")
    raise ConfigurationError(f"{str(path)!r} is not a saved SB3 agent ({'; '.join(errors)})")


def load_agent(path: str | Path, env: gym.Env, name: str | None = None) -> Any:
    """The agent saved at ``path`` (a folder with metadata, or a bare SB3 ``.zip``) as a policy
    for ``env``; ``ConfigurationError`` if it does not fit ``env`` (the env it was trained on, its
    observation and action spaces), an :class:`~agents.compatibility.AgentKeywordWarning` if
    ``env`` was built with other keywords than its training env."""
    path = Path(path)
    if not path.exists():
        raise ConfigurationError(f"no saved agent at {str(path)!r}")
    if path.is_file():
        if (path.parent / METADATA_FILE).is_file():
            raise ConfigurationError(
                f"{str(path)!r} is the network of the agent folder {str(path.parent)!r}, which it needs "
                "(normalisation, interface): load the folder"
            )
        model = _load_model(path)
        check_spaces(str(path), model, env.observation_space, env.action_space)
        return model
    from agents.policy import AgentPolicy

    if not (path / METADATA_FILE).is_file():
        raise ConfigurationError(f"{str(path)!r} is not an agent folder: it has no {METADATA_FILE}")
    meta = read_metadata(path)
    check_env_id(str(path), meta, env_name(env))
    warn_keyword_differences(path.name, meta, env)
    model = _load_model(path / MODEL_FILE, meta.get("algorithm"))
    normalizer = None
    if (path / NORMALIZER_FILE).is_file():
        with open(path / NORMALIZER_FILE, "rb") as f:
            normalizer = pickle.load(f)
    interface = InterfaceSettings.from_dict(meta["interface"])
    return AgentPolicy(model, env, interface, normalizer=normalizer, name=name or path.name)


def agent_env_kwargs(path: str | Path) -> dict[str, Any]:
    """Env keywords an agent needs at evaluation (e.g. its prior's action mode); empty for a zip."""
    path = Path(path)
    if path.is_dir() and (path / METADATA_FILE).is_file():
        return dict(read_metadata(path).get("eval_env_kwargs", {}))
    return {}
