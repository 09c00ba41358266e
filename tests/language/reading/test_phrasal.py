"""Words read as one before the chunker (`phrasal`): two foods joined before a food are one flavour."""

from __future__ import annotations

import pytest
from reading_help import read


@pytest.mark.parametrize(
    ("text", "category", "expected"),
    [
        ("A bag of salt and vinegar crisps and a can of Coke.", "bag",
         {"flavor": "salt and vinegar", "contents": "crisps"}),
        ("Two packets of cheese and onion crisps.", "packet",
         {"flavor": "cheese and onion", "contents": "crisps"}),
        ("A tube of sour cream and onion Pringles.", "tube",
         {"flavor": "sour cream and onion", "brand": "pringles"}),
        ("A cheese and tomato sandwich on a plate.", "sandwich", {"flavor": "cheese and tomato"}),
    ],
)  # fmt: skip
def test_two_foods_joined_before_a_food_are_its_flavour(
    text: str, category: str, expected: dict[str, str]
) -> None:
    reading = read(text)
    things = [o for o in reading.scene.objects if o.category == category]
    assert things
    for thing in things:
        assert {k: thing.attributes.get(k) for k in expected} == expected
    assert not reading.unread


def test_foods_before_no_food_stay_things() -> None:
    reading = read("Salt and pepper shakers, two apples and orange juice.")
    assert not any(" and " in str(v) for o in reading.scene.objects for v in o.attributes.values())
    assert {o.category for o in reading.scene.objects} >= {"apple", "shaker"}


@pytest.mark.parametrize(
    ("text", "category", "state"),
    [
        ("A jar of jam with no lid and a butter knife.", "jar", "no lid"),
        ("A bottle of shampoo without a cap, and a comb.", "bottle", "no cap"),
        ("A flask without its cork.", "flask", "no cork"),
        ("A glue stick with the lid missing.", "glue stick", "lid missing"),
        ("Three felt pens, caps missing.", "felt pen", "cap missing"),
        ("A laptop with the lid open.", "laptop", "open"),
        ("A toolbox with its lid closed, and a hammer.", "toolbox", "closed"),
    ],
)  # fmt: skip
def test_a_closure_said_with_how_it_sits_is_a_state_of_its_thing(text: str, category: str, state: str) -> None:
    reading = read(text)
    things = [o for o in reading.scene.objects if o.category == category]
    assert things
    assert all(o.attributes.get("state") == state for o in things)
    assert not {"lid", "cap", "cork"} & {o.category for o in reading.scene.objects}
    assert not reading.unread

