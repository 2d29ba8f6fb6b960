"""SB3 training and loading of learned policies for the stewart_gym environments, and every
policy by name (:mod:`agents.registry`).

``agents.make_policy(name, env)`` builds a baseline (``"fl_lqr"``), a shipped agent
(``"residual_ppo"``) or a saved one (``"sb3:PATH"``) for ``env``; ``agents.list_policies(env_id)``
names what an env offers. Importing the package needs neither torch nor stable-baselines3.
"""

from agents.registry import list_policies, make_policy, make_policy_env, policy_env_kwargs

__all__ = ["list_policies", "make_policy", "make_policy_env", "policy_env_kwargs"]
