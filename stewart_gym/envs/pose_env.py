"""``PoseTrackingEnv``: the base of the Stewart-platform envs that follow a pose reference."""

from __future__ import annotations

from typing import Any, ClassVar

from stewart_gym.envs.base import SimEnv
from stewart_gym.tasks.pose_tracking import POSE_RESET_OPTIONS, POSE_REWARD_TERMS, PoseTrackingTask
from stewart_gym.tasks.references import PoseReference


class PoseTrackingEnv(SimEnv):
    """A :class:`~stewart_gym.envs.base.SimEnv` whose task is a
    :class:`~stewart_gym.tasks.pose_tracking.PoseTrackingTask` (``self.task``): its reset options,
    reward terms and seeded random task, and the episode's reference (``self.reference``, the
    current ``PoseReference`` after a reset)."""

    reset_option_names = POSE_RESET_OPTIONS
    reward_terms = POSE_REWARD_TERMS
    #: constructor keywords that make every episode a seeded random task (used for training)
    randomized_task_kwargs: ClassVar[dict[str, Any]] = {"reference": "random"}
    #: info key -> the error norm at which an episode terminates (failure-aware metrics count the
    #: steps a failed episode did not live at this bound)
    failure_bounds: ClassVar[dict[str, float]]
    task: PoseTrackingTask
    reference: PoseReference | None = None
