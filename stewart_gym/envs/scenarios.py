"""The scenario names and objects under the import path the CLI and older code use; they live in
:mod:`stewart_gym.scenarios`."""

from stewart_gym.scenarios import *  # noqa: F403
from stewart_gym.scenarios import __all__  # noqa: F401
