"""The papers' controllers as baseline policies.

``baselines.make("fl_lqr", env)`` builds one for an env; ``baselines.baselines_for(env_id)``
lists the ones that drive it; ``baselines.register(name, classes, description)`` adds one from
outside (or an installed package's ``stewart_gym.baselines`` entry point). Every policy has SB3's ``predict``
and a ``reset``.
"""

from baselines.policy import BaselinePolicy, ZeroPolicy
from baselines.registry import all_baselines, baselines_for, describe, env_kwargs_for, make, register

__all__ = [
    "BaselinePolicy",
    "ZeroPolicy",
    "all_baselines",
    "baselines_for",
    "describe",
    "env_kwargs_for",
    "make",
    "register",
]
