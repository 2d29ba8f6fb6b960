"""Learning declaration of the motion-cueing env (StewartMotionCueing-v0,
:mod:`stewart_gym.tasks.learning`):

- errors (memory): the sensation error, perceived vehicle minus perceived simulator (specific
  force m/s² and angular velocity rad/s), scaled by 0.5;
- states: the vehicle's specific force (2 m/s²) and angular velocity (0.2 rad/s), the preview
  window where the env has one, both perceived signals (1), the platform's displacement and angles
  (0.1 m, 0.1 rad), its twist (0.2), each leg's stroke use (1) and the last command (1).

Training tasks: every maneuver of the registry, one an episode. Hold: the neutral pose (zero). A
washout keeps state of its own (its filters); a memoryless
policy gets the vestibular filters' outputs and the error's leaky integral instead.
"""

from __future__ import annotations

from collections.abc import Mapping

from stewart_gym.tasks.learning import (
    Difference,
    LearnedFeature,
    LearningDeclaration,
    TaskOptionMix,
    features,
)
from stewart_gym.tasks.maneuvers import MANEUVERS


def cueing_learning(layout: Mapping[str, slice], mode: str) -> LearningDeclaration:
    """The declaration of the cueing env (the module docstring) over ``layout`` of ``mode``."""
    preview = features(("preview", 2.0)) if "preview" in layout else ()
    rates = features(("command_rates", 0.5)) if "command_rates" in layout else ()
    declaration = LearningDeclaration(
        errors=(
            LearnedFeature(
                "sensation_error", 0.5, derive=Difference("perceived_vehicle", "perceived_simulator")
            ),
        ),
        states=(
            *features(("vehicle_specific_force", 2.0), ("vehicle_angular_velocity", 0.2)),
            *preview,
            *features(
                ("perceived_vehicle", 1.0),
                ("perceived_simulator", 1.0),
                ("platform_offset", 0.1),
                ("platform_rpy", 0.1),
                ("platform_velocity", 0.2),
                ("platform_angular_velocity", 0.2),
                ("stroke_use", 1.0),
                ("command", 1.0),
            ),
            *rates,
        ),
        velocities="measured platform twist",
        training_starts=TaskOptionMix("maneuver", tuple(MANEUVERS)),
    )
    declaration.check(layout, f"observation={mode!r}")
    return declaration
