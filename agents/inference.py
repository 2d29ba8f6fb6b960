"""Deterministic actions of a trained network, one observation at a time, without SB3's per-call
set-up.

``model.predict`` of SB3 re-applies the eval mode to every module, builds the action
distribution and converts the batch on each call; for one feed-forward Gaussian actor
(``ActorCriticPolicy``: PPO, A2C) the deterministic action is only the actor's mean, and that
set-up is most of the time a step of an evaluated agent takes. :func:`deterministic_actor` runs
the same torch operations on the same tensors (the action bit for bit that ``predict`` gives,
``tests/test_inference.py`` checks it on every shipped agent) and leaves every other network to
``predict``.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

#: one observation (1-D, float32) -> the network's action (float32, clipped to its space)
Actor = Callable[[np.ndarray], np.ndarray]


def deterministic_actor(model: Any) -> Actor | None:
    """The fast deterministic action of ``model`` (an SB3 algorithm), or None where it has no
    such form (a recurrent, squashed, state-dependent-noise or non-Gaussian policy)."""
    import torch
    from stable_baselines3.common.distributions import DiagGaussianDistribution
    from stable_baselines3.common.policies import ActorCriticPolicy

    policy: Any = getattr(model, "policy", None)
    eligible = (
        type(policy) is ActorCriticPolicy
        and isinstance(policy.action_dist, DiagGaussianDistribution)
        and not policy.use_sde
        and not policy.squash_output
    )
    if not eligible:
        return None
    shape = policy.action_space.shape
    low, high = policy.action_space.low, policy.action_space.high
    extractor, device = policy.pi_features_extractor, policy.device

    def act(observation: np.ndarray) -> np.ndarray:
        if policy.training:  # a model also being trained: predict's eval mode, set once
            policy.set_training_mode(False)
        with torch.no_grad():
            batch = torch.as_tensor(np.asarray(observation).reshape(1, -1), device=device)
            latent = policy.mlp_extractor.forward_actor(policy.extract_features(batch, extractor))
            mean = policy.action_net(latent)
        return np.clip(mean.cpu().numpy().reshape(shape), low, high)

    return act
