"""How many objects a phrase is: numbers that measure rather than count, sub-kinds said again,
things each of a group has. Each rule is shown on sentences of its own."""

from __future__ import annotations

from collections import Counter

from reading_help import categories, read


def test_a_number_with_a_unit_before_a_described_noun_is_its_size() -> None:
    reading = read("A 100 mL graduated cylinder, a 60 watt bulb and 2 sheets of 120 grit sandpaper.")
    assert categories(reading) == Counter({"graduated cylinder": 1, "bulb": 1, "sandpaper": 2})


def test_numbers_sharing_a_unit_are_amounts_not_counts() -> None:
    reading = read("Three sheets of sandpaper, left to right: 80, 120 and 240 grit. A bowl, 15 cm behind them. "
                   "A jug with 250 ml of milk in it.")
    assert categories(reading) == Counter({"sandpaper": 3, "bowl": 1, "jug": 1})
    assert any("240 grit" in phrase for phrase in reading.unread)


def test_a_count_then_a_singular_unit_then_a_plural_counts_the_plural() -> None:
    reading = read("4 pint glasses and 3 pound coins.")
    assert categories(reading) == Counter({"glass": 4, "pound coin": 3})


def test_a_thing_on_each_of_a_group_is_one_per_member() -> None:
    reading = read("Two plates with a sandwich on each. Three cups, a spoon in each.")
    assert categories(reading) == Counter({"plate": 2, "sandwich": 2, "cup": 3, "spoon": 3})
    objects = {o.id: o for o in reading.scene.objects}
    assert {objects[f"sandwich-{k}"].rests_on for k in (1, 2)} == {("plate-1",), ("plate-2",)}
    assert {objects[f"spoon-{k}"].inside for k in (1, 2, 3)} == {"cup-1", "cup-2", "cup-3"}


def test_so_many_on_each_of_a_group_are_shared_out_evenly() -> None:
    reading = read("Three trays with two cups on each.")
    cups = [o for o in reading.scene.objects if o.category == "cup"]
    assert len(cups) == 6
    assert Counter(c.rests_on for c in cups) == Counter({("tray-1",): 2, ("tray-2",): 2, ("tray-3",): 2})


def test_a_part_with_a_participle_of_how_it_is_is_no_object() -> None:
    reading = read("A lamp, bulb lit, a phone, screen cracked, and a mug.")
    assert categories(reading) == Counter({"lamp": 1, "phone": 1, "mug": 1})


def test_a_thing_said_with_where_it_is_placed_is_an_object() -> None:
    reading = read("A beaker, glass pipette lying flat. A bowl, spoon resting in it. "
                   "A comb, small towel (folded).")
    assert categories(reading) == Counter({"beaker": 1, "pipette": 1, "bowl": 1, "spoon": 1,
                                           "comb": 1, "towel": 1})
    objects = {o.category: o for o in reading.scene.objects}
    assert objects["spoon"].inside == objects["bowl"].id
    assert objects["bowl"].inside is None


def test_kinds_listed_for_a_counted_group_are_its_members() -> None:
    reading = read("A hammer. Two screwdrivers behind the hammer: flathead on the left, Phillips on the right.")
    assert categories(reading) == Counter({"hammer": 1, "screwdriver": 2})
