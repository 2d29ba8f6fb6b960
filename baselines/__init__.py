"""The papers' controllers as baseline policies.

``baselines.make("fl_lqr", env)`` builds one for an env; ``baselines.baselines_for(env_id)`` lists
the ones that drive it. Every policy has SB3's ``predict`` and a ``reset``.
"""

from baselines.policy import BaselinePolicy, ZeroPolicy
from baselines.registry import all_baselines, baselines_for, describe, env_kwargs_for, make

__all__ = [
    "BaselinePolicy",
    "ZeroPolicy",
    "all_baselines",
    "baselines_for",
    "describe",
    "env_kwargs_for",
    "make",
]
