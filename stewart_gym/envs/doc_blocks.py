"""Docstring sections several envs share, written once.

An env's class docstring names a block on a line of its own (``{{POSE_OBSERVATION_ROWS}}``);
:func:`with_doc_blocks`, the class's decorator, puts the block there at that line's indentation,
so that ``help(env)`` and the documentation tests read the whole page while the text lives here.
"""

from __future__ import annotations

import re
from typing import TypeVar

T = TypeVar("T", bound=type)

#: the pose trackers' observation rows before their leg-sensor and actuator blocks (indices 0-35)
POSE_OBSERVATION_ROWS = """\
| 0-2 | position error p - p_ref | m |
| 3-5 | orientation error, rotation vector of R R_refᵀ | rad |
| 6-8 | platform velocity | m/s |
| 9-11 | platform angular velocity | rad/s |
| 12-14 | reference position | m |
| 15-17 | reference roll, pitch, yaw (fixed axes) | rad |
| 18-20 | reference velocity | m/s |
| 21-23 | reference angular velocity | rad/s |
| 24-26 | reference acceleration | m/s² |
| 27-29 | reference angular acceleration | rad/s² |
| 30-35 | measured leg lengths | m |
"""

#: the two evaluation protocols of the pose platforms
POSE_PROTOCOLS = """\
``paper`` (``stewart-gym compare --protocol paper``): the task above, the same every episode
(the seed draws only the sensor noise). ``benchmark`` (the default of ``compare``): each episode
draws a reference from the test distribution: a sine (x, y or z), circle, rotation or random
multi-sine, sized 0.5-1 x and paced 0.7-1.4 x the defaults; training draws (``stewart-gym train
--protocol benchmark``) the same families and the step, sizes 0.3-1.1 x, rates 0.6-1.6 x, from
another random stream (:mod:`stewart_gym.protocols`, ranges in
:mod:`stewart_gym.tasks.distributions`).
"""

#: the benchmark protocol's scenario magnitudes, the same in every env
SCENARIO_MAGNITUDES = """\
Each benchmark episode also draws its scenario's magnitude: ``uncertainty`` a ``mass_error`` of
either sign, 0.5-1 x its value; ``disturbance`` ``disturbance_scale`` U(0.5, 1.5) and
``disturbance_delay``, the paper's load times moved later by 0 to a tenth of the episode, in
whole control steps; ``noise`` ``noise_scale`` U(0.5, 1.5) and a fresh noise draw. Training
episodes draw their magnitudes and tasks the same way, from the training stream.
"""
POSE_PROTOCOLS += "\n" + SCENARIO_MAGNITUDES

#: the episode end of the pose-tracking leg platforms that end as ``StewartPosture-v0`` does
LEG_EPISODE_END = """\
Terminated when a leg leaves its stroke (``"stroke_limit"``), the loop-closure gap exceeds
``gap_tolerance`` (``"loop_closure"``), or the pose error exceeds 0.3 m or 30° or a value is
non-finite (``"divergence"``). Truncated at 1000 steps (10 s).
"""

#: the scenarios of the leg platforms that keep ``StewartPosture-v0``'s loads (the env's own
#: actuator sensors follow in its ``noise`` paragraph)
POSTURE_SCENARIOS = """\
Those of ``StewartPosture-v0``: ``nominal``; ``disturbance`` (a passenger's step load from 2 s
to 5 s, a lateral knock at 6 s, a yaw torque impulse at 8 s, scaled by the payload's weight);
``uncertainty`` (the simulated payload ``mass_error`` heavier, with its inertia); ``noise`` (the
leg sensors as ``StewartPosture-v0``, and the actuator's sensors below).
"""

#: the Arguments rows of the keywords every U-P-S leg platform takes (``LegPlatformEnv``'s, the
#: pose task's ``reference`` and ``reference_kwargs`` and the observation mode)
LEG_PLATFORM_ARGUMENTS = """\
| ``reference`` | str or PoseReference | "circle" | step, sine, circle, rotation or random; or an object |
| ``platform_mass`` | float | 150.0 | moving platform and payload, kg |
| ``platform_inertia`` | tuple[float, float, float] | (13.0, 13.0, 11.0) | principal inertia, kg m² |
| ``solver_iterations`` | int | 50 | PyBullet constraint solver iterations |
| ``gap_tolerance`` | float | 0.002 | loop-closure gap that ends the episode, m |
| ``leg_length_noise`` | float | 0.0001 | ``noise`` scenario: leg length sigma, m |
| ``leg_rate_noise`` | float | 0.002 | ``noise`` scenario: leg rate sigma, m/s |
| ``reference_kwargs`` | dict[str, Any] or None | None | keywords of the named reference |
| ``observation`` | str | "pose" | "pose" or "leg_lengths" (output feedback) |
"""

#: the Arguments rows of the keywords every env takes with the same default and meaning
SHARED_ARGUMENTS = """\
| ``scenario`` | str | "nominal" | "nominal", "disturbance", "uncertainty" or "noise" |
| ``render_mode`` | str or None | None | None, "rgb_array" or "human" |
| ``mass_scale`` | float | 1.0 | robustness: × simulated payload mass and inertia |
| ``noise_scale`` | float or None | None | robustness: × sensor noise sigmas (None: the scenario's) |
| ``disturbance_scale`` | float or None | None | robustness: × disturbance loads (None: the scenario's) |
| ``control_delay`` | int | 0 | robustness: the action applied is the one sent this many steps before |
| ``disturbance_delay`` | float | 0.0 | s the disturbance's loads come after the paper's times |
"""

#: the Arguments rows of the shared keywords of the envs whose robustness section is a table
#: (the arm, the isolator)
ROBUSTNESS_TABLE_ARGUMENTS = """\
| ``render_mode`` | str or None | None | None, "rgb_array" or "human" |
| ``mass_scale`` | float | 1.0 | robustness (below) |
| ``noise_scale`` | float or None | None | robustness (below) |
| ``disturbance_scale`` | float or None | None | robustness (below) |
| ``actuator_lag`` | float | 0.0 | robustness (below), s |
| ``control_delay`` | int | 0 | robustness (below), control steps |
| ``disturbance_delay`` | float | 0.0 | s the disturbance's loads come after the paper's times |
"""

BLOCKS: dict[str, str] = {
    "POSE_OBSERVATION_ROWS": POSE_OBSERVATION_ROWS,
    "POSE_PROTOCOLS": POSE_PROTOCOLS,
    "SCENARIO_MAGNITUDES": SCENARIO_MAGNITUDES,
    "LEG_PLATFORM_ARGUMENTS": LEG_PLATFORM_ARGUMENTS,
    "LEG_EPISODE_END": LEG_EPISODE_END,
    "POSTURE_SCENARIOS": POSTURE_SCENARIOS,
    "SHARED_ARGUMENTS": SHARED_ARGUMENTS,
    "ROBUSTNESS_TABLE_ARGUMENTS": ROBUSTNESS_TABLE_ARGUMENTS,
}
_MARKER = re.compile(r"^( *)\{\{(\w+)\}\}$", re.M)


def fill_doc_blocks(doc: str) -> str:
    """``doc`` with every marker line replaced by its block, indented as the marker was."""

    def block(match: re.Match[str]) -> str:
        indent, name = match.groups()
        if name not in BLOCKS:
            raise KeyError(f"no doc block {name!r}; blocks: {', '.join(BLOCKS)}")
        return "\n".join(indent + line if line else line for line in BLOCKS[name].rstrip("\n").splitlines())

    return _MARKER.sub(block, doc)


def with_doc_blocks(cls: T) -> T:
    """Class decorator: fill the class docstring's blocks (:func:`fill_doc_blocks`)."""
    cls.__doc__ = fill_doc_blocks(cls.__doc__ or "")
    return cls
