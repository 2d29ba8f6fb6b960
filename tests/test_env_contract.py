"""The env contract suite (:mod:`stewart_gym.testing.contract`) on every shipped env and the
outside fixture env, through ``conftest.py``'s ``env_id`` fixture."""

from stewart_gym.testing.contract import *  # noqa: F403
