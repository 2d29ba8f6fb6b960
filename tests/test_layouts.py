"""Observation layouts: built end to end from block sizes, each tiling its observation."""

from __future__ import annotations

import pytest

from stewart_gym.layout import stacked_layout
from stewart_gym.tasks.isolation import SENSOR_LAYOUTS
from stewart_gym.tasks.joint_layouts import JOINT_LAYOUTS
from stewart_gym.tasks.pose_layouts import LEG_LAYOUT, POSE_LAYOUT, SERVO_JOINT_LAYOUT, SERVO_LAYOUT

LAYOUTS = {
    "pose": POSE_LAYOUT,
    "leg_lengths": LEG_LAYOUT,
    "servo pose": SERVO_LAYOUT,
    "servo_angles": SERVO_JOINT_LAYOUT,
    **{f"joint {name}": layout for name, layout in JOINT_LAYOUTS.items()},
    **{f"sensor {name}": layout for name, layout in SENSOR_LAYOUTS.items()},
}


def test_stacked_layout_lays_blocks_end_to_end_in_order() -> None:
    layout = stacked_layout({"a": 3}, {"b": 4, "c": 1})
    assert layout == {"a": slice(0, 3), "b": slice(3, 7), "c": slice(7, 8)}
    assert list(layout) == ["a", "b", "c"]
    with pytest.raises(ValueError, match="'a' stands twice"):
        stacked_layout({"a": 3}, {"a": 1})


@pytest.mark.parametrize("name", sorted(LAYOUTS))
def test_every_layout_tiles_its_observation_without_gaps_or_overlaps(name: str) -> None:
    parts = sorted(LAYOUTS[name].values(), key=lambda part: part.start)
    assert parts[0].start == 0
    for before, after in zip(parts, parts[1:], strict=False):
        assert before.stop == after.start


def test_the_documented_indices_of_the_reference_blocks() -> None:
    # the env docstrings' observation tables give these indices
    for layout in (POSE_LAYOUT, LEG_LAYOUT):
        assert layout["reference_position"] == slice(12, 15)
        assert layout["reference_angular_acceleration"] == slice(27, 30)
    assert SERVO_LAYOUT["reference_quaternion"] == slice(16, 20)
    assert SERVO_LAYOUT["servo_rates"] == slice(38, 44)
