"""``mytoy``: a package outside stewart_gym that adds an env and a controller through the public
paths only (``gymnasium.register``, ``baselines.register``), the fixture of
``tests/test_outside_package.py``. Importing it registers both, so ``stewart-gym compare
mytoy:mytoy/StewartLagLeg-v0`` works from a shell with ``tests/outside`` on ``PYTHONPATH``."""

from __future__ import annotations

import gymnasium as gym

import baselines

ENV_ID = "mytoy/StewartLagLeg-v0"


def register() -> None:
    """Register the env and its baseline (idempotent)."""
    if ENV_ID not in gym.registry:
        gym.register(id=ENV_ID, entry_point="mytoy.lag_leg:StewartLagLegEnv", max_episode_steps=1000)

    baselines.register(
        "leg_pd",
        "mytoy.policies:LegPD",
        "mytoy: a leg-space PD on the static forces, no integral (an outside baseline)",
    )


register()
