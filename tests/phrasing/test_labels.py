"""The words of labels: ordinals, ranges, units and spelling."""

from __future__ import annotations

from whichone.generate import generate_scene
from whichone.phrasing.labels import axis_run_label, number_run_label, ordinal, ordinal_digits, other_label
from whichone.phrasing.objects import describe
from whichone.planners import Problem, make
from whichone.scene_io import parse_scene


def test_ordinal_suffixes() -> None:
    said = [ordinal_digits(n) for n in (1, 2, 3, 4, 11, 12, 13, 21, 22, 23, 101, 111, 112)]
    assert said == ["1st", "2nd", "3rd", "4th", "11th", "12th", "13th", "21st", "22nd", "23rd", "101st",
                    "111th", "112th"]
    assert [ordinal(n) for n in (1, 4, 11, 20)] == ["first", "fourth", "eleventh", "twentieth"]
    assert ordinal(21) == "21st" and ordinal(4, digits=True) == "4th"


def test_ranges_use_one_style_and_say_or_for_two() -> None:
    assert axis_run_label("axis:x", 3, 10, 20, objects=True) == "fourth to eleventh from the left"
    assert axis_run_label("axis:x", 3, 10, 30, objects=True) == "4th to 11th from the left"
    assert axis_run_label("axis:x", 1, 2, 9, objects=True) == "second or third from the left"
    assert axis_run_label("axis:x", 6, 7, 9, objects=True) == "second or third from the right"
    assert axis_run_label("axis:y", 1, 2, 9, objects=False) == "the second or third row from the front"
    assert axis_run_label("axis:x", 20, 20, 40, objects=True) == "20th from the right"
    assert axis_run_label("axis:x", 20, 22, 60, objects=False) == "the 21st to 23rd columns from the left"


def test_units_follow_the_question() -> None:
    assert axis_run_label("axis:x", 0, 1, 5, objects=True) == "one of the 2 on the left"
    assert axis_run_label("axis:x", 0, 1, 5, objects=False) == "the 2 left columns"
    assert axis_run_label("axis:x", 2, 2, 5, objects=True) == "middle"
    assert axis_run_label("axis:x", 2, 2, 5, objects=False) == "middle column"
    assert axis_run_label("layer", 0, 0, 3, objects=True) == "bottom layer"  # layers are always named
    assert number_run_label("size", 2, 3, 4, objects=True) == "one of the 2 largest"
    assert number_run_label("size", 2, 3, 4, objects=False) == "one of the 2 largest sizes"
    assert number_run_label("size", 3, 3, 4, objects=False) == "the largest size"
    assert number_run_label("size", 1, 1, 3, objects=True) == "medium-sized"
    assert number_run_label("size", 1, 1, 5, objects=True) == "second smallest"
    assert number_run_label("price", 0, 0, 3, objects=True) == "the lowest price"  # no words to count objects


def test_one_spelling() -> None:
    assert other_label("attr:color") == "another colour" == other_label("basic_color")
    scene = generate_scene(4, 8, "line", categories=["cup"], attribute_rate=1.0)
    plan = make("attr").plan(Problem(scene, scene.requests[0].targets))
    texts = [n.question.text for n, _ in plan.root.leaves() if n.question] if plan.root else []
    assert all("color" not in t for t in texts)


ROW = """
name: row
description: Three cups in a row, and one behind the middle one.
requests: [{text: a cup, targets: [a, b, c]}]
objects:
  - {id: a, category: cup, position: [0.0, 0.3, 0.05]}
  - {id: b, category: cup, position: [0.1, 0.3, 0.05]}
  - {id: c, category: cup, position: [0.2, 0.3, 0.05]}
  - {id: d, category: cup, position: [0.1, 0.5, 0.05]}
"""


def test_objects_in_one_row_are_not_in_columns() -> None:
    scene = parse_scene(ROW)
    assert describe(scene, "b", ["a", "b", "c"]) == "the cup in the middle"
    assert describe(scene, "a", ["a", "b", "c"]) == "the cup at the left end"
    assert describe(scene, "b", ["a", "b", "c", "d"]) == "the cup in the front row, in the middle"
    assert describe(scene, "d", ["a", "b", "c", "d"]) == "the cup in the back row"
    assert "column" not in describe(scene, "c", ["a", "b", "c", "d"])
