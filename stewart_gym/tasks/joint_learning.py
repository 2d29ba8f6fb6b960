"""Learning declarations of the joint-tracking arm (Puma560Tracking-v0,
:mod:`stewart_gym.tasks.learning`), beside its layouts in :mod:`stewart_gym.tasks.joint_layouts`.

- errors (memory): joint error ``q_d - q`` 0.2 rad;
- rates: rate error ``q̇_d - q̇`` 1 rad/s and joint rates 1 rad/s, measured (``state`` mode) or,
  with encoders only (``positions`` mode), from two frames of readings, ``(q_k - q_{k-1}) / dt``
  (zero at an episode's first step);
- states: joint angles 1 rad, reference accelerations 5 rad/s².

Hold: the gravity torques ``g(q)`` of the measured angles (nominal model), normalised.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from stewart_gym.tasks.learning import (
    FiniteDifference,
    JointSetPointSpread,
    LearnedFeature,
    LearningDeclaration,
    features,
)

#: training starts: set points within 0.6 rad (arm) / 0.3 rad (wrist) of qz, started up to 0.2 rad off
JOINT_TRAINING_STARTS = JointSetPointSpread((0.6, 0.6, 0.6, 0.3, 0.3, 0.3), 0.2)


def joint_learning(model: object, layout: Mapping[str, slice], mode: str) -> LearningDeclaration:
    """The declaration of the arm (the module docstring) in ``mode`` (``"state"`` or
    ``"positions"``) over ``layout``."""
    positions = layout["positions"]

    def hold(obs: np.ndarray) -> np.ndarray:
        q = np.asarray(obs[positions], dtype=np.float64)
        return model.gravity_torques(q) / model.torque_limit  # type: ignore[attr-defined]

    if mode == "state":
        rates = features(("velocity_error", 1.0), ("positions", 1.0), ("velocities", 1.0))
        velocities = "measured joint rates"
    elif mode == "positions":
        rates = (
            LearnedFeature(
                "velocity_error", 1.0, derive=FiniteDifference("positions", "reference_velocities")
            ),
            LearnedFeature("positions", 1.0),
            LearnedFeature("velocities", 1.0, derive=FiniteDifference("positions")),
        )
        velocities = "two-frame history of the encoders (finite differences)"
    else:
        raise ValueError(f"no learning declaration for observation mode {mode!r}")
    declaration = LearningDeclaration(
        errors=features(("position_error", 0.2)),
        states=(*rates, *features(("reference_accelerations", 5.0))),
        hold=hold,
        velocities=velocities,
        training_starts=JOINT_TRAINING_STARTS,
    )
    declaration.check(layout, f"observation={mode!r}")
    return declaration
