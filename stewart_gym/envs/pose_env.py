"""``PoseTrackingEnv``: the base of the Stewart-platform envs that follow a pose reference.

It holds what every pose-tracking platform shares above its mechanism: its
:class:`~stewart_gym.tasks.pose_tracking.PoseTrackingTask` (reference, observation blocks, reward
terms, divergence test and ``info``, keys of :mod:`stewart_gym.info_keys`), the platform scenario,
the loop-closure limit (the platform scenario and the observation's finish are
:class:`~stewart_gym.envs.platform_env.PlatformEnv`'s). A platform env adds its mechanism: the
sensors it reads (:meth:`~stewart_gym.envs.base.SimEnv._sense`), its own limits (stroke, joint
cones: :meth:`PoseTrackingEnv._platform_limit`) and, where it is not ``-0.05 mean(u²)``, its
effort term.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any, ClassVar

import numpy as np

from stewart_gym.envs.base import ModelT, SimT
from stewart_gym.envs.card import EnvCard
from stewart_gym.envs.checks import check_solver_iterations
from stewart_gym.envs.platform_env import PlatformEnv
from stewart_gym.tasks.pose_tracking import (
    POSE_REWARD_TERMS,
    POSE_TASK_INFO_KEYS,
    PoseState,
    PoseTrackingTask,
)
from stewart_gym.tasks.references import PoseReference
from stewart_gym.tasks.rewards import ACTION_EFFORT, EffortTerm
from stewart_gym.validation import ConfigurationError, one_of

#: orientation kernel of every platform's reward: wide 10°, narrow 0.1°, rad
ORIENTATION_KERNEL = (math.radians(10.0), math.radians(0.1))

#: info keys of every pose-tracking env (an env adds its efforts and mechanism keys)
POSE_INFO_KEYS: tuple[str, ...] = ("time", *POSE_REWARD_TERMS, "termination", *POSE_TASK_INFO_KEYS)


class PoseTrackingEnv(PlatformEnv[ModelT, SimT]):
    """A :class:`~stewart_gym.envs.platform_env.PlatformEnv` whose task is a
    :class:`~stewart_gym.tasks.pose_tracking.PoseTrackingTask` (``self.task``): its reset options,
    reward terms and seeded random task, and the episode's reference (``self.reference``, the
    current ``PoseReference`` after a reset)."""

    #: constructor keywords that make every episode a seeded random task (used for training)
    randomized_task_kwargs: ClassVar[dict[str, Any]] = {"reference": "random"}
    info_keys: ClassVar[tuple[str, ...]] = POSE_INFO_KEYS
    card: ClassVar[EnvCard] = EnvCard(main_metric=("rmse_position_mm", "position RMSE, mm"))
    task: PoseTrackingTask

    @property
    def reference(self) -> PoseReference | None:
        """The episode's reference (None before the first reset)."""
        return self.task.reference

    # ------------------------------------------------------------------ construction
    def _check_choices(
        self,
        observations: tuple[str, ...],
        reference: str | PoseReference,
        references: tuple[str, ...],
        solver_iterations: int,
    ) -> None:
        """Check the observation mode, the reference name and ``solver_iterations`` before
        anything is built."""
        one_of("observation", self.common.observation, observations)
        if isinstance(reference, str):
            one_of("reference", reference, references)
        check_solver_iterations(solver_iterations)

    def _pose_task(
        self,
        home: np.ndarray,
        reference: str | PoseReference,
        names: tuple[str, ...],
        sizes: Mapping[str, Mapping[str, Any]],
        position_kernel: tuple[float, float],
        orientation_kernel: tuple[float, float] = ORIENTATION_KERNEL,
        effort: EffortTerm = ACTION_EFFORT,
    ) -> None:
        """Set ``self.task`` for this workspace (kernels: wide and narrow, m and rad; ``effort``:
        ``reward_effort``); a bad size keyword of a named default reference fails now, not at the
        first reset."""
        self.task = PoseTrackingTask(
            home=home,
            reference_names=names,
            reference_sizes=sizes,
            position_kernel=position_kernel,
            orientation_kernel=orientation_kernel,
            failure_bounds=self.failure_bounds,
            default_reference=reference,
            effort=effort,
        )
        if isinstance(reference, str):
            try:
                self.task.choose_reference(reference, np.random.default_rng(0))
            except TypeError as error:
                raise ConfigurationError(
                    f"reference_kwargs do not fit the {reference!r} reference: {error}"
                ) from None

    # ------------------------------------------------------------------ per step
    def _mechanism_limit(self, state: PoseState) -> str | None:
        """The platform's own limit (:meth:`_platform_limit`); else ``"loop_closure"`` for a
        loop-closure gap above ``gap_tolerance``; else None."""
        limit = self._platform_limit()
        if limit is None and state.loop_closure_gap > self.gap_tolerance:
            return "loop_closure"
        return limit

    def _platform_limit(self) -> str | None:
        """The name of the limit the simulator's state is past (stroke, joint cones), or None."""
        return None
