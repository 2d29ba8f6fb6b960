"""``PlatformEnv``: what every closed-chain Stewart-platform env shares, whatever its task.

The platform scenario (wrench loads for ``disturbance``, the payload ``mass_error`` heavier for
``uncertainty``, sensor noise for ``noise``, scaled by the robustness keywords), the simulator's
keywords (the simulated payload, the solver iterations, the GUI) and the finish of the float32
observation (clipped to the space, zeroed where a diverged state left NaN or inf). The pose
trackers (:class:`~stewart_gym.envs.pose_env.PoseTrackingEnv`) and the motion-cueing env
(:class:`~stewart_gym.envs.stewart_motion_cueing.StewartMotionCueingEnv`) stand on it.
"""

from __future__ import annotations

from typing import Any, ClassVar

import numpy as np

from stewart_gym.envs.base import ModelT, SimEnv, SimT
from stewart_gym.scenarios import (
    MassScale,
    Scenario,
    SensorNoise,
    WrenchDisturbance,
    WrenchSchedule,
    select_scenario,
)
from stewart_gym.validation import contains_nan

#: what a platform's mechanism adds to its task's ``info``: its leg forces and loop-closure gap
PLATFORM_INFO_KEYS: tuple[str, ...] = ("leg_forces", "loop_closure_gap")


class PlatformEnv(SimEnv[ModelT, SimT]):
    """A :class:`~stewart_gym.envs.base.SimEnv` on a closed-chain platform (see the module
    docstring); the env supplies its task, sensors and limits."""

    #: info key -> the error norm at which an episode terminates (failure-aware metrics count the
    #: steps a failed episode did not live at this bound)
    failure_bounds: ClassVar[dict[str, float]]
    #: the largest loop-closure gap of a live episode, m
    gap_tolerance: float

    def _platform_scenario(
        self, loads: WrenchSchedule, noise: tuple[tuple[str, float, int], ...]
    ) -> tuple[Scenario, float]:
        """The scenario of a platform (wrench loads, a payload heavier by ``mass_error``, sensor
        noise) and the factor on the simulated payload's mass and inertia."""
        common = self.common
        perturbations = common.perturbations
        chosen = select_scenario(
            common.scenario,
            disturbance=WrenchDisturbance(loads),
            truth=MassScale(1.0 + common.mass_error),
            noise=SensorNoise(noise),
            **perturbations.scenario_levels(),
        )
        truth = 1.0 if chosen.truth is None else chosen.truth.scale
        return chosen, truth * perturbations.mass_scale

    def _sim_keywords(self, model: Any, truth: float, solver_iterations: int) -> dict[str, Any]:
        """The closed-chain simulator's keywords: the simulated platform ``truth`` times the
        nominal one (mass and inertia), the solver iterations and the GUI for ``"human"``."""
        return {
            "platform_mass": model.platform_mass * truth,
            "platform_inertia": model.platform_inertia * truth,
            "solver_iterations": int(solver_iterations),
            "gui": self.common.render_mode == "human",
        }

    def _stroke_limit(self) -> str | None:
        """``"stroke_limit"`` when a leg of the simulator is at or past an end of the model's
        stroke, else None."""
        low, high = self.model.stroke  # type: ignore[attr-defined]
        lengths = self.sim.state.drive_positions.tolist()  # type: ignore[attr-defined]
        if contains_nan(lengths):  # np.min and np.max would be NaN: no limit then
            return None
        return "stroke_limit" if min(lengths) <= low or max(lengths) >= high else None

    def _finish(self, obs: np.ndarray, termination: str | None) -> np.ndarray:
        """The float32 observation, clipped to the space (NaN/inf zeroed on divergence); ``obs``,
        the env's own float64 buffer, is clipped in place."""
        if termination == "divergence":
            np.nan_to_num(obs, copy=False, nan=0.0, posinf=0.0, neginf=0.0)
        # minimum(maximum(.)) is np.clip's arithmetic without its per-call dispatch
        return np.minimum(np.maximum(obs, self._obs_low, out=obs), self._obs_high, out=obs).astype(np.float32)
