"""What every nominal model publishes (``env.unwrapped.model``), and the package's gravity.

A controller designer, a baseline or an agent can rely on these members of any env's model:

- ``control_dt`` and ``physics_dt`` (s), ``substeps`` (physics steps per control step, from
  :func:`stewart_gym.validation.step_ratio`);
- ``gravity`` (m/s², along -z of the world);
- ``home``: the configuration the env holds at rest (platform COM position, m, or joint angles,
  rad, for the arm);
- ``effort_limits``: per action channel, the physical effort of ``u = ±1``, in ``effort_unit``
  (``"N"`` for force legs, ``"N m"`` for joint torques, ``"V"`` for valve commands).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Protocol, runtime_checkable

import numpy as np
from numpy.typing import NDArray

from stewart_gym.validation import step_ratio

#: Standard gravity (CGPM 1901), m/s², the gravity of every model and simulator of the package;
#: also the kilogram-force: 1 kgf = STANDARD_GRAVITY N. (Until the recomposition the force-leg,
#: isolator and PUMA models used 9.81; published tables computed with 9.81, such as the PUMA's
#: gravity torques, are rescaled where a test compares with them.)
STANDARD_GRAVITY = 9.80665


@runtime_checkable
class NominalModel(Protocol):
    """The members every env's nominal model has (see the module docstring)."""

    @property
    def control_dt(self) -> float: ...

    @property
    def physics_dt(self) -> float: ...

    @property
    def substeps(self) -> int: ...

    @property
    def gravity(self) -> float: ...

    @property
    def home(self) -> NDArray[np.float64]: ...

    @property
    def effort_limits(self) -> NDArray[np.float64]: ...

    @property
    def effort_unit(self) -> str: ...


class PlatformTiming:
    """What the platform models (dataclasses with ``control_dt``, ``physics_dt`` and
    ``home_position``) share of the protocol: ``substeps`` and ``home``."""

    control_dt: float
    physics_dt: float

    if TYPE_CHECKING:  # a field of some models, a property of others

        @property
        def home_position(self) -> NDArray[np.float64]: ...

    @property
    def substeps(self) -> int:
        """Physics steps per control step."""
        return step_ratio(self.control_dt, self.physics_dt)

    @property
    def home(self) -> NDArray[np.float64]:
        """Home position of the platform's (payload's) centre of mass, m (the protocol's name)."""
        return self.home_position
