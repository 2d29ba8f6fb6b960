"""The observation space of a layout: block name -> slice, each block bounded by ``±bound``."""

from __future__ import annotations

from collections.abc import Iterable, Mapping

import numpy as np
from gymnasium import spaces


def observation_box(
    layout: Mapping[str, slice], bounds: Mapping[str, float], non_negative: Iterable[str] = ()
) -> spaces.Box:
    """``Box(-bound, bound, float32)`` over the layout's blocks; the blocks named in
    ``non_negative`` (lengths, say) start at 0 instead."""
    high = np.empty(max(s.stop for s in layout.values()), dtype=np.float32)
    for name, part in layout.items():
        high[part] = bounds[name]
    low = -high
    for name in non_negative:
        if name in layout:
            low[layout[name]] = 0.0
    return spaces.Box(low=low, high=high, dtype=np.float32)
