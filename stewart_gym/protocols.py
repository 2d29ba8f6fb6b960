"""The two evaluation protocols every env offers.

- ``paper``: the seeds' fixed tasks (the paper's trajectory, disturbance times, payload error);
  the seed of an episode changes only its sensor noise. The papers' claims and their tests use
  it.
- ``benchmark``: each episode's task and scenario magnitudes drawn from the env's declared test
  distribution, so that every seed is another episode in every scenario. Agents train on the
  training distribution, declared the same way and drawn from another random stream.

An episode of the benchmark protocol with seed ``s`` draws from ``task_rng("test", s)``:

1. the scenario's magnitudes (:func:`scenario_keywords`): ``uncertainty`` the payload error's
   sign and size, U(0.5, 1.0) times the env's own ``mass_error`` either way; ``disturbance`` the
   loads' size, ``disturbance_scale`` U(0.5, 1.5), and their time, ``disturbance_delay``: the
   paper's times moved later by a whole number of control steps, up to a tenth of the episode
   (whole steps, so that a one-step impulse stays one step); ``noise`` the noise level,
   ``noise_scale`` U(0.5, 1.5), and a fresh noise draw;
   ``nominal`` nothing;
2. the task (:meth:`stewart_gym.tasks.task.Task.draw_options`, ranges in
   :mod:`stewart_gym.tasks.distributions`), given to ``reset(seed=s, options=...)``.

The two splits' generators are ``numpy.random.default_rng([STREAMS[split], s])``: a test draw
and a training draw never share a stream, whatever their seeds, and test episodes use the seeds
from :data:`TEST_SEED_BASE` on, above every seed the trainer resets with.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import gymnasium as gym
import numpy as np

from stewart_gym.validation import ConfigurationError, one_of

__all__ = [
    "PROTOCOLS",
    "STREAMS",
    "TASK_KEYWORDS",
    "TEST_SEED_BASE",
    "MAX_DELAY_FRACTION",
    "EpisodeDraw",
    "check_protocol",
    "draw_episode",
    "drawn_scenario_keywords",
    "scenario_keywords",
    "task_rng",
]

#: the protocols, the default first
PROTOCOLS = ("benchmark", "paper")
#: env keywords that name one episode's task: given, they ask for the paper protocol's fixed task
TASK_KEYWORDS = ("reference", "maneuver", "maneuver_kwargs", "excitation", "axis")
#: the random stream of each split (the first entry of the generator's seed sequence)
STREAMS = {"test": 2029, "training": 1029}
#: a benchmark table's episode ``k`` of ``--seed S`` resets with seed ``TEST_SEED_BASE + S + k``;
#: the trainer resets its envs with seeds below 2_000_000 (its evaluation from 1_000_000)
TEST_SEED_BASE = 10_000_000


def check_protocol(protocol: str) -> str:
    """``protocol`` itself; :class:`ConfigurationError` naming ``protocol`` unless it is one of
    :data:`PROTOCOLS`."""
    return one_of("protocol", protocol, PROTOCOLS)


def task_rng(split: str, seed: int) -> np.random.Generator:
    """The generator of one episode's draws in ``split`` (``"test"`` or ``"training"``)."""
    one_of("split", split, tuple(STREAMS))
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ConfigurationError(f"seed must be an integer >= 0, got {seed!r}")
    return np.random.default_rng([STREAMS[split], int(seed)])


#: the latest a drawn disturbance comes, as a fraction of the episode
MAX_DELAY_FRACTION = 0.1


def scenario_keywords(
    scenario: str,
    mass_error: float,
    rng: np.random.Generator,
    control_dt: float = 0.01,
    episode_steps: int = 0,
) -> dict[str, Any]:
    """The env keywords of one episode's scenario magnitudes (see the module docstring);
    ``mass_error`` is the env's own (its default or the caller's); ``control_dt`` (s) and
    ``episode_steps`` size the disturbance's delay (0 steps: the paper's times)."""
    if scenario == "uncertainty":
        sign = 1.0 if rng.uniform() < 0.5 else -1.0
        return {"mass_error": sign * float(rng.uniform(0.5, 1.0)) * abs(mass_error)}
    if scenario == "disturbance":
        scale = float(rng.uniform(0.5, 1.5))
        delay_steps = int(rng.integers(int(MAX_DELAY_FRACTION * episode_steps) + 1))
        return {"disturbance_scale": scale, "disturbance_delay": delay_steps * float(control_dt)}
    if scenario == "noise":
        return {"noise_scale": float(rng.uniform(0.5, 1.5))}
    return {}


def drawn_scenario_keywords(
    env_id: str, env_kwargs: dict[str, Any], scenario: str, rng: np.random.Generator
) -> dict[str, Any]:
    """The keywords one episode of ``scenario`` adds to ``env_id`` built with ``env_kwargs``:
    :func:`scenario_keywords` sized by the env's own ``mass_error``, control step and episode
    length, a caller's ``disturbance_delay`` added to the drawn one and a caller's
    ``noise_scale`` / ``disturbance_scale`` scaling the drawn level."""
    from stewart_gym.envs.keywords import keyword_defaults

    defaults = keyword_defaults(env_id)
    mass_error = float(env_kwargs.get("mass_error", defaults.get("mass_error", 0.1)))
    control_dt = float(env_kwargs.get("control_dt", defaults.get("control_dt", 0.01)))
    steps = env_kwargs.get("max_episode_steps") or gym.spec(env_id).max_episode_steps or 0
    extra = scenario_keywords(scenario, mass_error, rng, control_dt, int(steps))
    if "disturbance_delay" in extra and env_kwargs.get("disturbance_delay"):
        extra["disturbance_delay"] += float(env_kwargs["disturbance_delay"])
    for name in ("noise_scale", "disturbance_scale"):
        if name in extra and env_kwargs.get(name) is not None:
            extra[name] *= float(env_kwargs[name])
    return extra


@dataclass(frozen=True)
class EpisodeDraw:
    """One benchmark episode: the env keywords it adds, its reset seed and reset options."""

    env_kwargs: dict[str, Any]
    seed: int
    options: dict[str, Any] = field(default_factory=dict)


def draw_episode(
    env_id: str, env_kwargs: dict[str, Any], scenario: str, seed: int, split: str = "test"
) -> tuple[EpisodeDraw, gym.Env]:
    """Draw benchmark episode ``seed`` of ``env_id`` built with ``env_kwargs`` in ``scenario``:
    the env built with the drawn magnitudes (the caller closes it) and the draw. The task's
    options are drawn from the env's own task, so they fit its geometry."""
    from stewart_gym.envs.keywords import make_env

    rng = task_rng(split, seed)
    extra = drawn_scenario_keywords(env_id, env_kwargs, scenario, rng)
    env = make_env(env_id, {**env_kwargs, **extra}, scenario=scenario)
    try:
        options = env.unwrapped.task.draw_options(rng, split)  # type: ignore[attr-defined]
    except BaseException:
        env.close()
        raise
    reset_seed = TEST_SEED_BASE + seed if split == "test" else seed
    return EpisodeDraw(extra, reset_seed, options), env
