"""Observation layouts: block name -> slice. :func:`stacked_layout` builds one from block sizes,
:func:`observation_box` its space, each block bounded by ``±bound``.

This module sits below both the actuators (whose state blocks it stacks) and the tasks (whose
observation blocks it stacks): it imports neither, nor anything else of the package
(``docs/architecture.md``)."""

from __future__ import annotations

from collections.abc import Iterable, Mapping

import numpy as np
from gymnasium import spaces


def stacked_layout(*blocks: Mapping[str, int]) -> dict[str, slice]:
    """The layout of blocks laid end to end, in order: each mapping gives block names and sizes
    (a shared group, such as the reference blocks, is one mapping of several)."""
    layout: dict[str, slice] = {}
    start = 0
    for group in blocks:
        for name, size in group.items():
            if name in layout:
                raise ValueError(f"block {name!r} stands twice in the layout")
            layout[name] = slice(start, start + size)
            start += size
    return layout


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
