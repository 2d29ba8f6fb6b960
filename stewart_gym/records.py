"""Frozen per-step records made fast.

A frozen dataclass's ``__init__`` sets each field through ``object.__setattr__``, about 0.3 µs a
field here; a simulator publishes its state, and a task builds its state, at every control step,
ten to fifteen fields each. :func:`frozen_record` makes the same instance by filling its
``__dict__`` at once: equal to the one ``__init__`` makes, and as frozen (assignment still raises
``FrozenInstanceError``). It runs no ``__post_init__`` and fills no defaults, so the caller names
every field (``tests/test_records.py`` holds the per-step records to their constructors).
"""

from __future__ import annotations

from typing import Any, TypeVar

R = TypeVar("R")


def frozen_record(cls: type[R], **fields: Any) -> R:
    """An instance of the frozen dataclass ``cls`` with ``fields``, every one of its fields."""
    record = object.__new__(cls)
    record.__dict__.update(fields)
    return record
