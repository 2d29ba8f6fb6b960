"""The keywords every env takes, as an env's constructor receives them back once checked."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from stewart_gym.envs.perturbations import Perturbations


def constructor_keywords(arguments: dict[str, Any]) -> dict[str, Any]:
    """The constructor's arguments from its ``locals()`` taken on its first line, for
    ``EzPickle.__init__(self, **constructor_keywords(locals()))`` (pickling by keyword); the
    ``**common`` keywords an env passes on to :class:`SimEnv` are flattened in."""
    keywords = {n: v for n, v in arguments.items() if n not in ("self", "__class__", "common")}
    return {**keywords, **arguments.get("common", {})}


@dataclass(frozen=True)
class CommonKeywords:
    """The keywords every env takes (:meth:`SimEnv.__init__`), checked, the env's defaults filled
    in: what ``self._take_keywords(locals())`` returns to an env's constructor."""

    scenario: str
    observation: str
    control_dt: float
    physics_dt: float
    mass_error: float
    render_mode: str | None
    perturbations: Perturbations
