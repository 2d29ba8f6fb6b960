"""What every nominal model publishes (``env.unwrapped.model``), and the package's gravity.

A controller designer, a baseline or an agent can rely on these members of any env's model:

- ``control_dt`` and ``physics_dt`` (s), ``substeps`` (physics steps per control step, from
  :func:`stewart_gym.validation.step_ratio`);
- ``gravity`` (m/s², along -z of the world);
- ``home``: the configuration the env holds at rest (platform COM position, m, or joint angles,
  rad, for the arm);
- ``effort_limits``: per action channel, the physical effort of ``u = ±1``, in ``effort_unit``.
"""

from __future__ import annotations

from typing import Protocol, runtime_checkable

import numpy as np
from numpy.typing import NDArray

#: Standard gravity (CGPM 1901), m/s²; also the kilogram-force: 1 kgf = STANDARD_GRAVITY N.
STANDARD_GRAVITY = 9.80665
#: The gravity of the force-leg, isolator and PUMA models, m/s². Their published figures (tracking
#: RMSEs, modal frequencies, regulation) were measured with it; moving them to STANDARD_GRAVITY
#: would shift those figures by about 0.03 %.
GRAVITY = 9.81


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
