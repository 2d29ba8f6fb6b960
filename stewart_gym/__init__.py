"""stewart_gym: Gymnasium environments of published Stewart-platform and robot-arm control papers.

Importing the package registers the environments, so ``gymnasium.make("stewart_gym/<Env>-v0")``
works. It needs neither torch nor stable-baselines3.
"""

from stewart_gym.envs import ENV_IDS, register_envs

__version__ = "0.1.0"
__all__ = ["ENV_IDS", "__version__"]

register_envs()
