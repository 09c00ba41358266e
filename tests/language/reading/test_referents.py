"""What phrases refer back to (`referents`): the layers of a stack in focus."""

from __future__ import annotations

from collections import Counter

import pytest
from reading_help import read

from whichone.language.reading import ReadScene


def bottom_up(reading: ReadScene, category: str) -> list[object]:
    objects = sorted((o for o in reading.scene.objects if o.category == category), key=lambda o: o.position[2])
    return [o.attributes.get("color") for o in objects]


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("A stack of three crates: the top one is grey, the other two white.", ["white", "white", "grey"]),
        ("Three crates are stacked. The bottom one is grey and the top one is orange.",
         ["grey", None, "orange"]),
        ("Three crates in a stack. The two at the bottom are grey and the one on top is orange.",
         ["grey", "grey", "orange"]),
        ("Three crates sit one above the other. The two at the bottom are grey and the top one is white.",
         ["grey", "grey", "white"]),
    ],
)  # fmt: skip
def test_the_top_or_bottom_one_of_a_stack_is_that_layer(text: str, expected: list[object]) -> None:
    reading = read(text)
    assert bottom_up(reading, "crate") == expected
    assert "attr:color" not in reading.assumed_features
    assert not reading.unread


def test_the_other_two_of_a_group_without_two_others_are_not_its_objects() -> None:
    reading = read("Three plates in a row, and a jug. The other two are red.")
    assert all("color" not in o.attributes for o in reading.scene.objects)


def test_a_value_said_again_names_the_thing_it_was_said_of() -> None:
    reading = read("A red cup, a blue cup, a red plate. The red cup is full.")
    cups = {o.attributes.get("color"): o.attributes.get("state") for o in reading.scene.objects
            if o.category == "cup"}  # fmt: skip
    assert cups == {"red": "full", "blue": None}


def test_a_thing_said_to_be_someone_elses_is_another_thing() -> None:
    reading = read("What's left is her plate, the white one, with a croissant on it, and my plate, the "
                   "blue one.")
    assert sum(o.category == "plate" for o in reading.scene.objects) == 2
    reading = read("A mug of tea. My mug is full.")
    assert sum(o.category == "mug" for o in reading.scene.objects) == 1


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("Three jars in a line: jam, jam, honey.", ["jam", "jam", "honey"]),
        ("Four tins in a row, from left to right: beans, soup, tuna, peaches.",
         ["beans", "soup", "tuna", "peaches"]),
        ("Two bottles in a row: vinegar, oil.", ["vinegar", "oil"]),
    ],
)  # fmt: skip
def test_stuff_listed_after_a_row_in_the_same_sentence_fills_each_container_in_turn(
    text: str, expected: list[str]
) -> None:
    reading = read(text)
    containers = sorted(reading.scene.objects, key=lambda o: o.position[0])
    assert [o.attributes.get("contents") for o in containers] == expected


@pytest.mark.parametrize(
    "text",
    [
        "A box of six eggs, two brown ones and four white ones.",
        "Carton of 6 eggs in the middle, lid open, 2 brown ones at the front and the other 4 white.",
    ],
)
def test_counted_ones_are_of_the_kind_said_with_that_many(text: str) -> None:
    reading = read(text)
    colours = Counter(o.attributes.get("color") for o in reading.scene.objects if o.category == "egg")
    assert colours == Counter({"brown": 2, "white": 4})
    assert sum(o.category != "egg" for o in reading.scene.objects) == 1  # the box or carton, once
