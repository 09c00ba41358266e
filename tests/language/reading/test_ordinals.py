"""Ordinal predicates (`ordinals`): values said of objects by their place, and of the rest."""

from __future__ import annotations

from collections import Counter

import pytest
from reading_help import read

from whichone.language.reading import ReadScene


def states(reading: ReadScene, category: str) -> list[object]:
    objects = sorted((o for o in reading.scene.objects if o.category == category), key=lambda o: o.position[0])
    return [o.attributes.get("state") for o in objects]


def test_a_contracted_negation_gives_the_rest_the_opposite() -> None:
    reading = read("Four lanterns stand in a row. The first and third are lit, the others aren't.")
    assert states(reading, "lantern") == ["lit", "unlit", "lit", "unlit"]
    assert not reading.unread


def test_the_other_three_take_the_rest_value() -> None:
    reading = read("Four bowls stand in a row. The first one is green, the other three are yellow.")
    colours = sorted((o for o in reading.scene.objects if o.category == "bowl"), key=lambda o: o.position[0])
    assert [o.attributes.get("color") for o in colours] == ["green", "yellow", "yellow", "yellow"]
    assert not reading.unread


def test_objects_named_by_their_numbers() -> None:
    reading = read("Four jars stand in a row, left to right. Jars 1 and 3 are empty, jars 2 and 4 are full.")
    assert states(reading, "jar") == ["empty", "full", "empty", "full"]
    assert len(reading.scene.objects) == 4


def test_numbers_of_another_kind_are_not_given_to_the_group_in_focus() -> None:
    reading = read("Four jars stand in a row. Boxes 1 and 3 are empty.")
    assert states(reading, "jar") == [None] * 4


def test_a_state_said_in_two_words() -> None:
    reading = read("A mug of cocoa, gone stone cold.")
    assert states(reading, "mug") == ["cold"]


def _by_row(reading: ReadScene, category: str) -> list[list[object]]:
    """States row by row, front row first, each left to right."""
    objects = [o for o in reading.scene.objects if o.category == category]
    ys = sorted({round(o.position[1], 3) for o in objects})
    return [[o.attributes.get("state") for o in sorted((o for o in objects if round(o.position[1], 3) == y),
                                                         key=lambda o: o.position[0])] for y in ys]


def test_a_place_counted_in_a_row_named_after_it() -> None:
    """'the third scone from the left in the back row', 'the first scone of the front row': one
    scone, in that row; not the whole tray, nor the whole row."""
    reading = read("Eight scones on a tray in two rows of four. "
                   "The third scone from the left in the back row is burnt.")
    assert _by_row(reading, "scone") == [[None] * 4, [None, None, "burnt", None]]
    reading = read("Eight scones on a tray in two rows of four. The first scone of the front row is burnt.")
    assert _by_row(reading, "scone") == [["burnt", None, None, None], [None] * 4]


def _values(reading: ReadScene, category: str, key: str) -> Counter[object]:
    return Counter(o.attributes.get(key) for o in reading.scene.objects if o.category == category)


@pytest.mark.parametrize(
    ("text", "category", "key", "expected"),
    [
        ("A box of ten eggs. The eggs are all brown apart from two white ones.", "egg", "color",
         {"brown": 8, "white": 2}),
        ("Six mugs on a tray, all blue except one yellow one.", "mug", "color", {"blue": 5, "yellow": 1}),
        ("Four candles: all lit but one, which is unlit.", "candle", "state", {"lit": 3, "unlit": 1}),
        ("Five jars in a row, all full except for one.", "jar", "state", {"full": 4, None: 1}),
    ],
)  # fmt: skip
def test_all_but_a_count_gives_the_count_the_other_value(
    text: str, category: str, key: str, expected: dict[object, int]
) -> None:
    reading = read(text)
    assert _values(reading, category, key) == Counter(expected)
    assert f"attr:{key}" in reading.assumed_features  # which ones was not said
    assert not any("except" in u or "apart" in u or "but" in u for u in reading.unread)


@pytest.mark.parametrize(
    ("text", "category", "expected"),
    [
        ("Four candles in a row, all red apart from the second, which is white.", "candle",
         ["red", "white", "red", "red"]),
        ("Four candles in a row, all red but the last one, which is pale blue.", "candle",
         ["red", "red", "red", "pale blue"]),
        ("Four bottles of nail polish in a row, all dark purple except the second, which is gold.", "bottle",
         ["dark purple", "gold", "dark purple", "dark purple"]),
    ],
)  # fmt: skip
def test_any_exception_word_and_a_shaded_colour_set_a_place_apart(
    text: str, category: str, expected: list[str]
) -> None:
    reading = read(text)
    row = sorted((o for o in reading.scene.objects if o.category == category), key=lambda o: o.position[0])
    assert [o.attributes.get("color") for o in row] == expected
    assert not reading.unread


@pytest.mark.parametrize(
    ("text", "category", "axis", "expected"),
    [
        ("A pile of four plates, all white except the bottom one, which is blue.", "plate", 2,
         ["blue", "white", "white", "white"]),
        ("A stack of three bowls, all red except the top one, which is green.", "bowl", 2,
         ["red", "red", "green"]),
        ("Four mugs in a row, all red except the one on the left, which is white.", "mug", 0,
         ["white", "red", "red", "red"]),
        ("A pile of four saucers, all white except the one right at the bottom, which is the blue one.",
         "saucer", 2, ["blue", "white", "white", "white"]),
    ],
)  # fmt: skip
def test_an_end_of_the_arrangement_names_the_exception(
    text: str, category: str, axis: int, expected: list[str]
) -> None:
    reading = read(text)
    things = [o for o in reading.scene.objects if o.category == category]
    ordered = sorted(things, key=lambda o: o.position[axis])
    assert [o.attributes.get("color") for o in ordered] == expected
    assert not reading.unread
