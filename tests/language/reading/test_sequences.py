"""Values listed along an arrangement (`sequences`, `listing`): runs of colours in order,
counted runs as a distribution, pairs, size gradients, and the direction they are read in."""

from __future__ import annotations

from collections import Counter

import pytest
from reading_help import read

from whichone.language.reading import ReadScene
from whichone.language.reading.parse import parse
from whichone.language.reading.sequences import read_sequences
from whichone.scene import SceneObject


def along(reading: ReadScene, category: str, key: str = "x") -> list[SceneObject]:
    axis = "xyz".index(key)
    return sorted((o for o in reading.scene.objects if o.category == category), key=lambda o: o.position[axis])


def values(objects: list[SceneObject], key: str) -> list[object]:
    return [o.attributes.get(key) for o in objects]


@pytest.mark.parametrize(
    ("text", "category", "axis", "expected"),
    [
        ("Four mugs in a row - green, green, white and brown.", "mug", "x",
         ["green", "green", "white", "brown"]),
        ("Three jars sit in a line, from left to right: red, blue, red.", "jar", "x", ["red", "blue", "red"]),
        ("Three jars sit in a line, red, blue and pink, right to left.", "jar", "x", ["pink", "blue", "red"]),
        ("Three coasters are stacked, from the top down: black, grey, white.", "coaster", "z",
         ["white", "grey", "black"]),
        ("A heap of four jumpers, from the top: grey, cream, grey, black.", "jumper", "z",
         ["black", "grey", "cream", "grey"]),
        ("Two trays in a row. Colours left to right: yellow, purple.", "tray", "x", ["yellow", "purple"]),
        ("Three napkins are piled up. Going up, the colours are cream, navy and pale blue.", "napkin", "z",
         ["cream", "navy", "pale blue"]),
        ("Three cushions are stacked, striped at the top, plain in the middle, checked at the bottom.",
         "cushion", "z", ["checked", "plain", "striped"]),
    ],
)  # fmt: skip
def test_a_run_of_values_goes_to_the_group_it_counts_out_in_order(
    text: str, category: str, axis: str, expected: list[str]
) -> None:
    reading = read(text)
    key = "pattern" if "striped" in text else "color"
    assert values(along(reading, category, axis), key) == expected
    assert f"attr:{key}" not in reading.assumed_features
    assert not reading.unread


def test_counted_values_without_a_direction_are_a_distribution() -> None:
    reading = read("A box with five crayons in it: three red, a green and a blue.")
    crayons = along(reading, "crayon")
    assert sorted(values(crayons, "color")) == ["blue", "green", "red", "red", "red"]  # type: ignore[type-var]
    assert "attr:color" in reading.assumed_features


def test_a_run_that_is_a_noun_phrase_is_not_a_sequence() -> None:
    reading = read("Two flags, red and blue balloons and a cup.")
    assert [o.category for o in reading.scene.objects].count("balloon") == 0 or all(
        "color" not in o.attributes for o in reading.scene.objects if o.category == "flag"
    )
    facts = read_sequences(parse("There are red and blue balloons.")[0])
    assert facts.runs == []


def test_two_values_joined_by_and_are_one_objects_colours_or_two_objects() -> None:
    one = read("There is a scarf and it is black and white.")
    assert values(along(one, "scarf"), "color") == ["black and white"]
    two = read("Two candles, red and gold.")
    assert sorted(values(along(two, "candle"), "color")) == ["gold", "red"]  # type: ignore[type-var]


def test_values_before_the_group_is_named_are_not_given_to_it() -> None:
    reading = read("There is a jug and it is blue and white, and a plate.")
    assert values(along(reading, "jug"), "color") == ["blue and white"]
    assert values(along(reading, "plate"), "color") == [None]


def test_a_run_that_fits_no_group_is_reported_unread() -> None:
    reading = read("Two bowls on the table. Red, green, blue.")
    assert any("red, green, blue" in u.lower() for u in reading.unread)
    assert all("color" not in o.attributes for o in reading.scene.objects)


def test_alternating_values_are_left_to_the_alternation_rule() -> None:
    reading = read("Six glasses stand in a line, alternating short and tall, starting with a short one.")
    sizes = values(along(reading, "glass"), "size")
    assert sizes[0] != sizes[1] and sizes[0] == sizes[2]


@pytest.mark.parametrize(
    ("text", "category", "axis", "growing"),
    [
        ("Four brushes lie in a line from the smallest on the left to the largest on the right.", "brush", "x",
         True),
        ("Three bells in a row, largest to smallest, left to right.", "bell", "x", False),
        ("Five boxes in a row going small to large from right to left.", "box", "x", False),
        ("A tower of three pans, biggest at the bottom and each one smaller going up.", "pan", "z", False),
    ],
)  # fmt: skip
def test_a_size_gradient_gives_each_object_its_place_along_the_order(
    text: str, category: str, axis: str, growing: bool
) -> None:
    reading = read(text)
    sizes = [float(v) for v in values(along(reading, category, axis), "size")]  # type: ignore[arg-type]
    assert sizes == sorted(sizes, reverse=not growing) and len(set(sizes)) == len(sizes)
    assert not [u for u in reading.unread if "small" in u or "big" in u or "larg" in u]


def test_a_bare_and_joins_two_values_of_the_same_counted_objects() -> None:
    reading = read("On the table: 3 flags (2 green and gold, 1 black), a vase.")
    flags = along(reading, "flag")
    assert sorted(values(flags, "color")) == ["black", "green and gold", "green and gold"]  # type: ignore[type-var]
    assert not reading.unread


def test_one_value_one_value_without_a_comma_is_two_items() -> None:
    reading = read("2 towels, one white one grey. A comb.")
    assert sorted(map(str, values(along(reading, "towel"), "color"))) == ["grey", "white"]


def test_a_value_said_again_with_a_place_is_where_that_one_is() -> None:
    reading = read("Two notebooks (one red, 1 grey, red on the left), a pair of scissors.")
    assert values(along(reading, "notebook"), "color") == ["red", "grey"]
    assert not any("these values" in u for u in reading.unread)


@pytest.mark.parametrize(
    ("text", "category", "expected"),
    [
        ("A stack of four plates, from the bottom up: white, white, blue and a red one on top.", "plate",
         ["white", "white", "blue", "red"]),
        ("A tower of five blocks, from the bottom up: red, yellow, red, blue, and then a small green one at "
         "the top.", "block", ["red", "yellow", "red", "blue", "green"]),
    ],
)  # fmt: skip
def test_a_run_may_end_with_its_last_value_said_as_a_noun_phrase(
    text: str, category: str, expected: list[str]
) -> None:
    reading = read(text)
    objects = sorted((o for o in reading.scene.objects if o.category == category), key=lambda o: o.position[2])
    assert [o.attributes.get("color") for o in objects] == expected


def test_counted_flavours_after_a_plural_share_out_its_objects() -> None:
    reading = read("Five yogurts, two strawberry and three vanilla.")
    assert Counter(o.category for o in reading.scene.objects) == Counter({"yogurt": 5})
    assert Counter(o.attributes.get("flavor") for o in reading.scene.objects) == Counter(
        {"strawberry": 2, "vanilla": 3}
    )


@pytest.mark.parametrize(
    ("text", "category", "expected"),
    [
        ("A stack of two crates, blue at the bottom and red on top.", "crate", ["blue", "red"]),
        ("Two plastic crates stacked, blue underneath and red on top.", "crate", ["blue", "red"]),
        ("Two shoeboxes in a stack, white beneath and black on top.", "shoebox", ["white", "black"]),
    ],
)
def test_two_values_each_at_its_own_place_are_two_objects_in_order(
    text: str, category: str, expected: list[str]
) -> None:
    reading = read(text)
    assert values(along(reading, category, "z"), "color") == expected
    assert not reading.unread
