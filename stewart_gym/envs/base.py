"""What every env of the package shares beyond the Gymnasium API: the control period and the
simulator's rendering and closing."""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np


class SimEnv(gym.Env):
    """Base of the envs: each sets ``self.model`` (with ``control_dt``), ``self.sim`` (with
    ``render_rgb`` and ``close``) and ``self.render_mode``."""

    model: Any
    sim: Any
    render_mode: str | None

    @property
    def dt(self) -> float:
        """Control period, s."""
        return self.model.control_dt

    def render(self) -> np.ndarray | None:
        if self.render_mode == "rgb_array":
            return self.sim.render_rgb()
        return None

    def close(self) -> None:
        self.sim.close()
