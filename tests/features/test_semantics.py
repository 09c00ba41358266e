"""Feature semantics against hand-checked expectations on the example scenes."""

from __future__ import annotations

from pathlib import Path

import pytest

from whichone.features.question import IsObject, RankRange, Related, ValueIn, select
from whichone.features.values import FeatureContext
from whichone.scene import Scene
from whichone.scene_io import load_scene

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


@pytest.fixture(scope="module")
def pyramid() -> Scene:
    return load_scene(EXAMPLES / "plum-pyramid.yaml")


@pytest.fixture(scope="module")
def cups() -> Scene:
    return load_scene(EXAMPLES / "four-cups.yaml")


def narrow(scene: Scene, *meanings: object) -> frozenset[str]:
    """Apply meanings one after another, each relative to what the previous left."""
    context = FeatureContext(scene)
    in_play = frozenset(o.id for o in scene.objects)
    for meaning in meanings:
        in_play = select(meaning, [scene.get(i) for i in sorted(in_play)], context)  # type: ignore[arg-type]
    return in_play


def test_left_plum_in_back_row_of_bottom_layer(pyramid: Scene) -> None:
    picked = narrow(
        pyramid,
        RankRange("layer", 0, 0, 3),  # bottom of three layers
        RankRange("axis:y", 2, 2, 3),  # back of the three rows left
        RankRange("axis:x", 0, 0, 3),  # left of those three
    )
    assert picked == {"p-b-06"}  # x = -0.06, y = 0.46 (furthest from the user), on the table


def test_top_plum_is_the_only_one_on_the_third_layer(pyramid: Scene) -> None:
    assert narrow(pyramid, RankRange("layer", 2, 2, 3)) == {"p-t-00"}
    assert narrow(pyramid, RankRange("layer", 1, 1, 3)) == {"p-m-00", "p-m-01", "p-m-02", "p-m-03"}


def test_columns_are_relative_to_the_candidates_in_play(pyramid: Scene) -> None:
    # Among all 14 plums there are 5 columns (the middle layer sits between the bottom's).
    assert narrow(pyramid, RankRange("axis:x", 0, 0, 5)) == {"p-b-00", "p-b-03", "p-b-06"}
    # Within the middle layer alone there are two: its left column is two plums.
    assert narrow(pyramid, RankRange("layer", 1, 1, 3), RankRange("axis:x", 0, 0, 2)) == {
        "p-m-00", "p-m-02"}


def test_front_row_means_nearest_to_the_user(pyramid: Scene) -> None:
    front = narrow(pyramid, RankRange("layer", 0, 0, 3), RankRange("axis:y", 0, 0, 3))
    assert front == {"p-b-00", "p-b-01", "p-b-02"}
    assert all(pyramid.get(i).y < 0.4 for i in front)


def test_a_range_with_the_wrong_level_count_picks_nothing(pyramid: Scene) -> None:
    assert narrow(pyramid, RankRange("layer", 0, 0, 2)) == frozenset()


def test_larger_blue_cup(cups: Scene) -> None:
    assert narrow(cups, ValueIn("attr:color", ("blue",)), RankRange("ordinal:size", 1, 1, 2)) == {
        "cup-3"}


def test_smallest_cup_overall_and_rightmost(cups: Scene) -> None:
    assert narrow(cups, RankRange("ordinal:size", 0, 0, 4)) == {"cup-1"}
    assert narrow(cups, RankRange("axis:x", 3, 3, 4)) == {"cup-4"}


def test_relations_and_pointing() -> None:
    snack = load_scene(EXAMPLES / "snack-table.yaml")
    assert narrow(snack, Related("under", "toothbrush-1", True)) == {"apple-1"}
    near_apple = narrow(snack, Related("next_to", "apple-1", True))
    assert near_apple == {"choc-1"}  # 0.15 m away; the toothbrush rests on it, not next to it
    assert narrow(snack, ValueIn("support", ("in:cup-1",))) == {"grapes-1"}
    everything_else = narrow(snack, IsObject("cup-1", (0.2, 0.42, 0.05), False))
    assert "cup-1" not in everything_else and len(everything_else) == 5


def test_regions_and_basic_colours() -> None:
    snack = load_scene(EXAMPLES / "snack-table.yaml")
    context = FeatureContext(snack)
    assert context.region(snack.get("apple-1")).endswith("-left")
    assert context.region(snack.get("cup-1")).endswith("-right")
    assert narrow(snack, ValueIn("basic_color", ("white",))) == {"toothbrush-1", "cup-1"}


def test_not_this_one_twice_removes_only_the_object_pointed_at() -> None:
    """Within one reading pointing is by id: a repeated 'no' must not drop a neighbour."""
    line = load_scene(EXAMPLES / "twenty-blocks.yaml")
    context = FeatureContext(line)
    first = line.get("block-01")
    no = IsObject("block-01", first.position, False, ranks=(0, 0, 0))
    left = select(no, line.objects, context)
    assert left == {o.id for o in line.objects} - {"block-01"}
    again = select(no, [line.get(i) for i in sorted(left)], context)
    assert again == left  # block-02 is now leftmost, but it was not pointed at


def test_pointing_across_readings_finds_the_object_by_place() -> None:
    """The robot read the scene itself (its ids are its own): the truth finds the place."""
    cups = load_scene(EXAMPLES / "four-cups.yaml")
    context = FeatureContext(cups)
    pointed = IsObject("cup-9", (0.0, 0.0, 0.0), True, ranks=(2, 0, 0))  # third from the left
    assert select(pointed, cups.objects, context, foreign=True) == {"cup-3"}
    others = IsObject("cup-9", (0.0, 0.0, 0.0), False, ranks=(2, 0, 0))
    assert select(others, cups.objects, context, foreign=True) == {"cup-1", "cup-2", "cup-4"}
    nowhere = IsObject("cup-9", (0.0, 0.0, 0.0), True, ranks=(7, 0, 0))
    assert select(nowhere, cups.objects, context, foreign=True) == frozenset()
