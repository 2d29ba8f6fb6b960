"""Learning declaration of the vibration isolator (StewartVibration-v0,
:mod:`stewart_gym.tasks.learning`), beside its sensor layouts in :mod:`stewart_gym.tasks.isolation`.

- errors (memory): leg forces high-passed at 1 Hz (preload removed, the filter started at the
  first reading), 10 N;
- states: payload acceleration 1 m/s², payload angular rate 0.01 rad/s, and in the
  ``forces_deformations`` mode the leg deformations 1 mm.

The integral features are the leaky integrals divided by 5 ms: the integral force feedback of seed
003. Hold: zero (the springs carry the payload). The force sensors measure what IFF needs; no
mode lacks a rate a learner must have.
"""

from __future__ import annotations

from collections.abc import Mapping

from stewart_gym.tasks.learning import HighPass, LearnedFeature, LearningDeclaration, features

#: the high-pass corner that removes the force sensors' preload, Hz
FORCE_HIGHPASS_HZ = 1.0


def isolation_learning(layout: Mapping[str, slice], mode: str) -> LearningDeclaration:
    """The declaration of the isolator (the module docstring) over ``layout`` of ``mode``."""
    deformations = features(("leg_deformations", 0.001)) if "leg_deformations" in layout else ()
    declaration = LearningDeclaration(
        errors=(LearnedFeature("leg_forces", 10.0, derive=HighPass("leg_forces", FORCE_HIGHPASS_HZ)),),
        states=(*features(("payload_acceleration", 1.0), ("payload_angular_velocity", 0.01)), *deformations),
        integral_time=0.005,
        velocities="measured payload rates",
    )
    declaration.check(layout, f"observation={mode!r}")
    return declaration
