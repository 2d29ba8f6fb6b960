"""How the simulated truth differs from the nominal model (the ``uncertainty`` scenario):
a moving body heavier by a factor, or a serial arm whose links are off."""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

from stewart_gym.models.puma560 import VALID_LINKS
from stewart_gym.models.puma560_urdf import puma560_urdf_text
from stewart_gym.validation import positive


@dataclass(frozen=True)
class MassScale:
    """The simulated moving body's mass and inertia are ``scale`` times the nominal ones."""

    scale: float

    def __post_init__(self) -> None:
        positive("mass scale", self.scale)


def _scaled(inertia: tuple[float, float, float], factor: float) -> tuple[float, float, float]:
    return (inertia[0] * factor, inertia[1] * factor, inertia[2] * factor)


@dataclass(frozen=True)
class LinkMassError:
    """A serial arm whose links 2-6 have masses and inertias off by (+, -, +, -, +) ``mass_error``
    (link 1 only turns about its fixed axis), carrying a ``payload_mass`` kg point payload 0.05 m
    out on the flange; then every link's mass and inertia, and the payload, are ``scale`` times
    that (the ``mass_scale`` keyword)."""

    mass_error: float
    payload_mass: float
    signs: tuple[float, ...] = (0.0, 1.0, -1.0, 1.0, -1.0, 1.0)
    scale: float = 1.0

    def __post_init__(self) -> None:
        positive("mass scale", self.scale)

    def links(self) -> tuple[Any, ...]:
        """The perturbed PUMA 560 links."""
        e, k = self.mass_error, self.scale
        return tuple(
            replace(link, mass=link.mass * (1 + s * e) * k, inertia=_scaled(link.inertia, (1 + s * e) * k))
            for link, s in zip(VALID_LINKS, self.signs, strict=True)
        )

    def urdf(self) -> str:
        """URDF text of the perturbed arm and its payload."""
        payload = self.payload_mass * self.scale
        return puma560_urdf_text(self.links(), payload_mass=payload, payload_com=(0.0, 0.0, 0.05))
