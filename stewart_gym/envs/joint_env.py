"""``JointTrackingEnv``: the base of the arm envs that follow a joint reference."""

from __future__ import annotations

from typing import Any, ClassVar

from stewart_gym.envs.base import ModelT, SimEnv, SimT
from stewart_gym.envs.card import EnvCard
from stewart_gym.tasks.joint_references import JointReference
from stewart_gym.tasks.joint_tracking import JOINT_INFO_KEYS, JOINT_REWARD_TERMS, JointTrackingTask


class JointTrackingEnv(SimEnv[ModelT, SimT]):
    """A :class:`~stewart_gym.envs.base.SimEnv` whose task is a
    :class:`~stewart_gym.tasks.joint_tracking.JointTrackingTask` (``self.task``): its reset options,
    reward terms, info keys, metrics and seeded random task, and the episode's reference
    (``self.reference``, the current ``JointReference`` after a reset)."""

    #: the ``info`` keys of the task (a subclass adds its mechanism's)
    info_keys: ClassVar[tuple[str, ...]] = ("time", *JOINT_REWARD_TERMS, "termination", *JOINT_INFO_KEYS)
    #: constructor keywords that make every episode a seeded random task (used for training)
    randomized_task_kwargs: ClassVar[dict[str, Any]] = {"reference": "random"}
    card: ClassVar[EnvCard] = EnvCard(
        main_metric=("rmse_joint_mrad", "joint RMSE, mrad"),
        table_metrics=(
            "rmse_joint_mrad",
            "max_joint_error_mrad",
            "rmse_q1_mrad",
            "rmse_q2_mrad",
            "rmse_q3_mrad",
            "rms_torque_nm",
            "peak_torque_nm",
            "failure_rate",
            "return",
        ),
    )
    #: info key -> the error norm at which an episode terminates (failure-aware metrics count the
    #: steps a failed episode did not live at this bound)
    failure_bounds: dict[str, float]
    task: JointTrackingTask

    @property
    def reference(self) -> JointReference | None:
        """The episode's reference (None before the first reset)."""
        return self.task.reference
