"""Named blocks of an actuator's internal state that an env may put in its observation.

A leg actuator with state (chamber pressures of a pneumatic leg; load pressure and spool position
of a hydraulic one) declares each block once, with its unit, its bound in the observation space
and the scale and offset a learner reads it with; the simulator publishes the current values in
``sim.state.actuator_state``, and a platform env includes the blocks it names in its layout
(:func:`with_state_blocks`), never by redeclaring its spaces.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass

from stewart_gym.layout import stacked_layout
from stewart_gym.validation import ConfigurationError


@dataclass(frozen=True)
class StateBlock:
    """One named block of an actuator's state.

    Attributes
    ----------
    name
        Observation block (and ``sim.state.actuator_state`` key), e.g. ``"chamber_pressures_p"``.
    size
        Values in the block (one per leg).
    unit
        Physical unit of the values, e.g. ``"Pa"``.
    bound
        The observation space holds the block in ``[-bound, bound]`` (``[0, bound]`` if
        ``non_negative``).
    non_negative
        The values cannot be negative (absolute pressures).
    scale, offset
        What a learner sees: ``(value - offset) / scale``, of order one in operation.
    description
        One line for the env's observation table.
    """

    name: str
    size: int
    unit: str
    bound: float
    non_negative: bool
    scale: float
    offset: float
    description: str


def pick_blocks(blocks: Iterable[StateBlock], names: Iterable[str]) -> tuple[StateBlock, ...]:
    """The ``blocks`` named in ``names``, in that order; ``ConfigurationError`` for a name the
    actuator does not publish."""
    declared = {block.name: block for block in blocks}
    for name in names:
        if name not in declared:
            raise ConfigurationError(
                f"the actuator publishes no state block {name!r}; it has {', '.join(declared) or 'none'}"
            )
    return tuple(declared[name] for name in names)


def with_state_blocks(
    layout: Mapping[str, slice],
    bounds: Mapping[str, float],
    non_negative: Iterable[str],
    blocks: Iterable[StateBlock],
    names: Iterable[str],
) -> tuple[dict[str, slice], dict[str, float], tuple[str, ...]]:
    """The layout, bounds and non-negative block names of an observation extended, at its end, by
    the actuator ``blocks`` named in ``names`` (:func:`pick_blocks`)."""
    chosen = pick_blocks(blocks, names)
    sizes = {name: part.stop - part.start for name, part in layout.items()}
    extended = stacked_layout(sizes, {block.name: block.size for block in chosen})
    new_bounds = {**bounds, **{block.name: block.bound for block in chosen}}
    positive = (*non_negative, *(block.name for block in chosen if block.non_negative))
    return extended, new_bounds, positive
