"""``Task``: the one interface of an env's job, in the spirit of dm_control's and panda-gym's ``Task``.

An env composes a simulator, a nominal model, a scenario and a task.
:class:`~stewart_gym.envs.base.SimEnv` calls the task the same way for every env:

- at ``reset``: :meth:`Task.begin_episode` with the checked reset options (the task's
  :attr:`Task.reset_option_names`) and the env's ``np_random``: the episode's reference or
  excitation; the env then places its mechanism where the task and the options ask;
- at every ``reset`` and ``step``, on the task's *state* of that step (a frozen dataclass of the
  task's module that the env fills from its simulator and sensors, the task adding what it derives,
  such as the reference sample and the errors):

  1. :meth:`Task.write_observation`: the task's blocks (and the env's sensor blocks the state
     carries) written into the float64 observation through the env's layout;
  2. :meth:`Task.termination`: the task's own bounds first (:meth:`Task.failure`), then the
     mechanism limit the env reports, the reason or None;
  3. :meth:`Task.reward_terms`: every reward term, effort included, as one dict in the order of
     :attr:`Task.reward_names` (the reward is their sum in that order);
  4. :meth:`Task.info`: the task's entries of ``info`` (:attr:`Task.info_keys`).

A task never reads the simulator: it sees only the state the env gives it, so each task is tested
on a hand-made state, without PyBullet.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable, Mapping
from typing import Any, ClassVar, Generic, TypeVar

import numpy as np

#: a task's state of one step (each task module defines its own)
StateT = TypeVar("StateT")


class Task(ABC, Generic[StateT]):
    """What every task of the package provides (see the module docstring)."""

    #: the options ``reset(options=...)`` accepts
    reset_option_names: ClassVar[tuple[str, ...]] = ()
    #: the reward terms, ``info`` keys starting with ``reward_``, in the order they are summed
    reward_names: ClassVar[tuple[str, ...]] = ()
    #: the ``info`` keys that :meth:`info` writes (an env adds ``time``, the reward terms,
    #: ``termination`` and its mechanism's keys)
    info_keys: ClassVar[tuple[str, ...]] = ()
    #: info key -> the value at which an episode terminates (failure-aware metrics count the steps
    #: a failed episode did not live at this bound); for a key that is no error, the error its
    #: padding stands for (``cueing_signals``: :func:`stewart_gym.cueing_metrics.failure_padding`)
    failure_bounds: Mapping[str, float]

    def __init_subclass__(cls, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        for term in cls.reward_names:
            if not term.startswith("reward_"):
                raise TypeError(f"{cls.__name__}.reward_names: {term!r} does not start with 'reward_'")

    def draw_options(self, rng: np.random.Generator, split: str) -> dict[str, Any]:
        """The reset options of one episode of the benchmark protocol, drawn from ``rng`` out of
        the task's ``"test"`` or ``"training"`` distribution (:mod:`stewart_gym.tasks.distributions`
        gives the ranges). A task without a distribution draws none: every episode is its own."""
        return {}

    @abstractmethod
    def begin_episode(self, options: Mapping[str, Any], rng: np.random.Generator) -> None:
        """Choose the episode's reference or excitation from the reset ``options`` (only known
        keys), drawing any randomness from ``rng``; ``ConfigurationError`` for a bad option."""

    @abstractmethod
    def write_observation(self, obs: np.ndarray, layout: Mapping[str, slice], state: StateT) -> None:
        """Write the blocks of ``layout`` that ``state`` provides into the float64 ``obs``."""

    @abstractmethod
    def failure(self, state: StateT, observation: np.ndarray) -> str | None:
        """The task's own verdict: the failure past the task's bounds (a non-finite value of the
        state or of the written ``observation`` included), or None."""

    def termination(
        self, state: StateT, observation: np.ndarray, mechanism_limit: Callable[[], str | None]
    ) -> str | None:
        """Why the episode ends at this step, or None: the task's own :meth:`failure` first, then
        the mechanism limit the env reports (``mechanism_limit()``, asked only when the task's
        bounds hold)."""
        reason = self.failure(state, observation)
        return reason if reason is not None else mechanism_limit()

    @abstractmethod
    def reward_terms(self, state: StateT, action: np.ndarray, termination: str | None) -> dict[str, float]:
        """The reward terms of :attr:`reward_names`, in that order, from the ``state``, the
        normalised ``action`` applied and this step's ``termination``."""

    @abstractmethod
    def info(self, state: StateT) -> dict[str, Any]:
        """The task's entries of ``info``, the keys of :attr:`info_keys` in that order."""
