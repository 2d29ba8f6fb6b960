"""``IsolationEnv``: the base of the envs whose task is vibration isolation."""

from __future__ import annotations

from typing import Any, ClassVar

import numpy as np

from stewart_gym.envs.base import ModelT, SimEnv, SimT
from stewart_gym.envs.card import EnvCard
from stewart_gym.tasks.excitation import BaseExcitation
from stewart_gym.tasks.isolation import ISOLATION_FAILURE_BOUNDS, IsolationTask


class IsolationEnv(SimEnv[ModelT, SimT]):
    """A :class:`~stewart_gym.envs.base.SimEnv` whose task is an
    :class:`~stewart_gym.tasks.isolation.IsolationTask` (``self.task``): its reset options, reward
    terms, seeded random task, failure bound and metrics, and the episode's excitation
    (``self.excitation``, the current ``BaseExcitation`` after a reset)."""

    #: Constructor keywords that make each episode a seeded random task (contract tests).
    randomized_task_kwargs: ClassVar[dict[str, Any]] = {"excitation": "random"}
    #: info key -> the per-step value at which a failed episode's missing steps are counted
    #: (failure-aware metrics): a payload acceleration of norm 50 m/s², 100x the excitation
    failure_bounds: ClassVar[dict[str, float]] = ISOLATION_FAILURE_BOUNDS
    #: ``stewart-gym compare`` reports ``reduction_vs_passive_db`` = 20 log10(passive / policy) of
    #: the reference metric, episode by episode (same seeds, same excitation)
    card: ClassVar[EnvCard] = EnvCard(
        main_metric=("rms_payload_acceleration_mps2", "RMS payload acceleration, m/s²"),
        reference_policy=("passive", "rms_payload_acceleration_mps2"),
        table_metrics=(
            "rms_payload_acceleration_mps2",
            "reduction_vs_passive_db",
            "isolation_db",
            "peak_force_n",
            "rms_force_n",
            "failure_rate",
        ),
    )
    task: IsolationTask

    @property
    def excitation(self) -> BaseExcitation | None:
        """The episode's base excitation (None before the first reset)."""
        return self.task.episode_excitation

    def _finish(self, obs: np.ndarray, termination: str | None) -> np.ndarray:
        """The float32 observation, clipped to the space; non-finite values (which only a
        divergence has) are replaced first (``np.nan_to_num``)."""
        if termination == "divergence":
            np.nan_to_num(obs, copy=False)
        return np.minimum(np.maximum(obs, self._obs_low, out=obs), self._obs_high, out=obs).astype(np.float32)
