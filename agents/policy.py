"""A trained agent as a policy of the evaluation harness: network, normalisation and interface.

``AgentPolicy.predict`` takes the env's raw observation, exactly like a baseline, and runs the
same chain as :class:`agents.wrappers.LearningWrapper` did in training: interface features →
VecNormalize statistics → network → ``prior + scale · a``.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np

from agents.compatibility import check_spaces
from agents.inference import deterministic_actor
from agents.interface import Interface, correction_space, feature_space, make_interface
from agents.training_config import InterfaceSettings
from stewart_gym.validation import ConfigurationError


class AgentPolicy:
    """An SB3 model driving ``env`` through its learning interface.

    Parameters
    ----------
    model : stable_baselines3 BaseAlgorithm
        The trained network.
    env : gymnasium.Env
        The env it will drive.
    interface : InterfaceSettings
        The interface it was trained with (its metadata's ``"interface"``).
    normalizer : VecNormalize or None
        Observation statistics saved with the agent (``normalize_obs`` is applied), or None.
    name : str
        Display name.
    """

    def __init__(
        self,
        model: Any,
        env: gym.Env,
        interface: InterfaceSettings,
        normalizer: Any = None,
        name: str = "agent",
    ) -> None:
        self.model = model
        self.interface: Interface = make_interface(env, interface)
        self.normalizer = normalizer
        self.name = name
        self._state: Any = None
        #: the network's deterministic action without SB3's per-call set-up (None: ``predict``)
        self._actor = deterministic_actor(model)
        check_spaces(name, model, feature_space(self.interface), correction_space(env))

    def reset(self) -> None:
        """Forget the interface memory, the prior's controller state and a recurrent network's
        state (episode start)."""
        self.interface.reset()
        self._state = None

    def features(self, observation: np.ndarray) -> np.ndarray:
        """Normalised network input for one raw observation (advances the memory)."""
        features = self.interface.observe(observation)
        if self.normalizer is not None:
            features = self.normalizer.normalize_obs(features[None, :])[0].astype(np.float32)
        return features

    def predict(
        self,
        observation: np.ndarray,
        state: Any = None,
        episode_start: np.ndarray | None = None,
        deterministic: bool = True,
    ) -> tuple[np.ndarray, Any]:
        """SB3-style call on one raw observation (not a batch).

        A recurrent network (RecurrentPPO) returns its LSTM state as ``state``; a caller that
        passes it back follows SB3's contract, and one that passes None (the evaluation harness,
        which treats every policy as keeping its own memory, like a baseline) gets the state
        kept here since the last :meth:`reset` or ``episode_start``. Feed-forward networks return
        None."""
        obs = np.asarray(observation)
        if obs.ndim != 1:
            raise ConfigurationError(f"AgentPolicy takes one observation at a time, got shape {obs.shape}")
        if episode_start is not None and bool(np.atleast_1d(episode_start)[0]):
            self.reset()
        carried = state if state is not None else self._state
        if deterministic and self._actor is not None:
            correction = self._actor(self.features(obs))
        else:
            correction, state = self.model.predict(
                self.features(obs), state=carried, episode_start=episode_start, deterministic=deterministic
            )
        self._state = state
        return self.interface.action(obs, correction), state
