"""What a training run is: the request (:class:`TrainingConfig`), the learning interface it trains
through (:class:`InterfaceSettings`) and the checks of both.

A :class:`TrainingConfig` holds what a caller chooses (``stewart-gym train``'s options); the
hyperparameter file fills the rest when the run is resolved (:mod:`agents.training_plan`). It is
saved with every checkpoint as JSON, so that ``--resume DIR`` rebuilds the same run.

``n_envs`` counts training envs *per training scenario*: ``--scenarios all --n-envs 2`` steps
eight envs, two of each scenario, so the scenarios keep equal weight. With ``n_envs`` 1 the envs
step in the training process (one per scenario, as before ``n_envs`` existed); with more, each env
steps in a worker process of its own (SB3's ``SubprocVecEnv``). Env ``i`` is seeded
``seed * ENV_SEED_STRIDE + i`` (scenario-major order), so a run repeats exactly for the same
``n_envs``, and only for it, and two seeds of one recipe never train on the same task stream (with
``seed + i``, seed k's env i + 1 was seed k + 1's env i).
"""

from __future__ import annotations

import dataclasses
import numbers
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from stewart_gym.validation import ConfigurationError, at_least

#: training env ``i`` of seed ``s`` is seeded ``s * ENV_SEED_STRIDE + i``: the seeds' streams stay
#: apart for up to this many envs
ENV_SEED_STRIDE = 1000
#: the largest training seed: its envs' seeds stay below the seed selection's training-split draws
#: (``agents.seed_selection.SELECTION_SEED``, 500 000) and the evaluation's (``EVAL_SEED``, 1 000 000)
MAX_TRAINING_SEED = 499

#: span of a learned correction, as a fraction of the action range: (0, MAX_ACTION_SCALE]
MAX_ACTION_SCALE = 2.0


@dataclass(frozen=True)
class InterfaceSettings:
    """The learning interface an agent acts through (:func:`agents.interface.make_interface`),
    saved as its metadata's ``"interface"`` entry with these four keys, and passed whole from the
    training plan to the training and evaluation wrappers and from an agent's metadata to its
    :class:`~agents.policy.AgentPolicy`.

    Attributes
    ----------
    prior : str
        ``"hold"`` (a pure agent: the holding effort) or the baseline a residual corrects.
    action_scale : float
        Span of the correction, a fraction of the action range.
    leak_time : float
        Time constant of the leaky error integrals (memory), s.
    task_space : bool
        Platforms: the correction is a platform wrench mapped through the nominal Jacobian.
    """

    prior: str = "hold"
    action_scale: float = 0.1
    leak_time: float = 2.0
    task_space: bool = False

    def as_dict(self) -> dict[str, Any]:
        """The metadata entry; also :class:`~agents.wrappers.LearningWrapper`'s four interface
        keywords (rl-zoo3's ``env_wrapper`` form), which its ``from_settings`` fills from the
        object."""
        return dataclasses.asdict(self)

    @classmethod
    def from_dict(cls, entry: Mapping[str, Any]) -> InterfaceSettings:
        """From a metadata entry (agents saved before ``task_space`` existed lack it: False)."""
        return cls(
            prior=str(entry["prior"]),
            action_scale=float(entry["action_scale"]),
            leak_time=float(entry["leak_time"]),
            task_space=bool(entry.get("task_space", False)),
        )


@dataclass(frozen=True)
class TrainingConfig:
    """One training run as requested.

    Attributes
    ----------
    env_id : str
        A registered env id.
    algorithm : str
        One of :data:`agents.algorithms.ALGORITHMS` (any case).
    timesteps : int
        Environment steps in all (>= 1), over all training envs.
    seed : int
        Seed of the networks, the training episodes and the task draws.
    path : str
        Folder the agent is saved to.
    env_kwargs : mapping
        Env keywords; they override the hyperparameter entry's ``env_kwargs``, which override the
        prior's (e.g. ``action_mode="angle"`` for ``servo_ik``).
    scenarios : tuple of str
        Training scenarios (several = domain randomisation over them).
    prior : str, optional
        ``"hold"`` (a pure-RL agent) or a baseline name (a residual agent); default: the file's.
    action_scale : float, optional
        Span of the learned correction (default from the hyperparameter file).
    hyperparameter_file : str, optional
        rl-zoo3-style YAML (default ``agents/hyperparams/<algo>.yml``, or ``residual_<algo>.yml``
        for a residual prior).
    n_envs : int, optional
        Training envs per scenario (see the module docstring); default: the file's ``n_envs``, 1.
    eval_every, eval_episodes, checkpoint_every, progress_s
        Evaluation, checkpoint and progress periods (``eval_every=0``: no evaluation during
        training, one at the end; ``checkpoint_every=0``: no periodic checkpoints, only the one
        an interrupt leaves).
    actor_warmup : int
        Off-policy algorithms: steps during which only the critic learns.
    imitate, imitation_steps
        A pure agent only: a baseline cloned into the actor from ``imitation_steps`` teacher
        steps before RL starts (:mod:`agents.imitation`).
    protocol : str
        ``"paper"``: training tasks as the hyperparameter file's ``randomize_task`` says (the
        env's own task, half of them moved to a random start); ``"benchmark"``: every training
        and model-selection episode's task drawn from the env's training distribution
        (:mod:`stewart_gym.protocols`, the evaluation episodes on fixed seeds of it).
    overrides : mapping
        SB3 constructor keywords that replace the file's (not saved for ``--resume``: a resumed
        run reloads its model, which holds them).
    """

    env_id: str
    algorithm: str = "SAC"
    timesteps: int = 50_000
    seed: int = 0
    path: str = "agent"
    env_kwargs: Mapping[str, Any] = field(default_factory=dict)
    scenarios: tuple[str, ...] = ("nominal",)
    prior: str | None = None
    action_scale: float | None = None
    hyperparameter_file: str | None = None
    n_envs: int | None = None
    eval_every: int = 5000
    eval_episodes: int = 3
    checkpoint_every: int = 20_000
    progress_s: float = 10.0
    actor_warmup: int = 0
    imitate: str | None = None
    imitation_steps: int = 20_000
    protocol: str = "paper"
    overrides: Mapping[str, Any] = field(default_factory=dict)

    def to_json(self) -> dict[str, Any]:
        """The configuration as JSON values, without ``overrides``."""
        data = dataclasses.asdict(self)
        data.pop("overrides")
        data["scenarios"] = list(self.scenarios)
        data["env_kwargs"] = dict(self.env_kwargs)
        return data

    @classmethod
    def from_json(cls, data: Mapping[str, Any]) -> TrainingConfig:
        """The inverse of :meth:`to_json`."""
        names = {f.name for f in dataclasses.fields(cls)} - {"overrides"}
        unknown = set(data) - names
        if unknown:
            raise ConfigurationError(f"unknown training configuration keys {sorted(unknown)}")
        return cls(**{**data, "scenarios": tuple(data.get("scenarios", ("nominal",)))})


def check_action_scale(scale: float | None, option: str = "action_scale") -> float | None:
    """``scale`` (None: the hyperparameter file's); :class:`ConfigurationError` naming ``option``
    unless it lies in (0, :data:`MAX_ACTION_SCALE`]."""
    if scale is not None and not 0.0 < scale <= MAX_ACTION_SCALE:
        raise ConfigurationError(f"{option} must be in (0, {MAX_ACTION_SCALE:g}], got {scale}")
    return scale


def check_baseline(env_id: str, name: str, option: str) -> str:
    """``name``; :class:`ConfigurationError` naming ``option`` unless it is a baseline that drives
    ``env_id`` (a residual agent's prior, an imitated teacher)."""
    import baselines

    available = baselines.baselines_for(env_id)
    if name not in available:
        raise ConfigurationError(f"{option} {name!r} is not a baseline of {env_id}: {', '.join(available)}")
    return name


def check_imitation(
    env_id: str,
    imitate: str | None,
    prior: str | None,
    steps: int,
    options: tuple[str, str, str] = ("imitate", "prior", "imitation_steps"),
) -> None:
    """:class:`ConfigurationError` unless ``imitate`` (when given) is a baseline of ``env_id``
    other than the residual ``prior``, cloned from ``steps`` >= 1 teacher steps; the message
    names the three ``options`` (the CLI's ``--imitate``, ``--residual``, ``--imitation-steps``)."""
    if imitate is None:
        return
    check_baseline(env_id, imitate, options[0])
    if imitate == prior:
        raise ConfigurationError(
            f"{options[0]} {imitate!r} is the {options[1]} itself: its correction would be zero"
        )
    at_least(options[2], steps, 1)


def check_training_seed(seed: int, option: str = "seed") -> int:
    """``seed``; :class:`ConfigurationError` naming ``option`` unless an integer from 0 to
    :data:`MAX_TRAINING_SEED` (its envs' seeds then stay below the selection's and evaluation's)."""
    if isinstance(seed, bool) or not isinstance(seed, numbers.Integral) or not 0 <= seed <= MAX_TRAINING_SEED:
        raise ConfigurationError(f"{option} must be an integer from 0 to {MAX_TRAINING_SEED}, got {seed!r}")
    return int(seed)


def env_seed(seed: int) -> int:
    """The seed of a run's first training env (env ``i`` gets this plus ``i``), for a seed that
    :func:`check_training_seed` passed (``agents.training_plan.resolve`` checks it)."""
    return int(seed) * ENV_SEED_STRIDE


def resumed_env_seed(seed: int, resumes: int, n_envs: int) -> int:
    """The seed of the first training env after the ``resumes``-th resume of a run of ``n_envs``
    envs: the next ``n_envs`` streams of the seed's own :data:`ENV_SEED_STRIDE` (the tasks after a
    resume are new, and no other seed's); :class:`ConfigurationError` once they are used up."""
    if (resumes + 1) * n_envs > ENV_SEED_STRIDE:
        raise ConfigurationError(
            f"resume: seed {seed}'s {ENV_SEED_STRIDE} task streams are used up after {resumes - 1} resumes "
            f"of {n_envs} envs; start a new run"
        )
    return env_seed(seed) + resumes * n_envs


def check_n_envs(n_envs: int | None, option: str = "n_envs") -> int | None:
    """``n_envs`` (None: the file's); :class:`ConfigurationError` naming ``option`` unless >= 1."""
    if n_envs is not None:
        at_least(option, n_envs, 1)
    return n_envs
