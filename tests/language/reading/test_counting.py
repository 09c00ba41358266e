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


def test_so_many_in_each_of_groups_whose_count_was_not_said() -> None:
    assert categories(read("Two rows of cupcakes, four in each.")) == Counter({"cupcake": 8})
    reading = read("Two piles of plates stand about thirty centimetres apart, four in each.")
    assert categories(reading) == Counter({"plate": 8})
    reading = read("Two stacks of books with three in each.")
    assert categories(reading) == Counter({"book": 6})
    assert all(o.inside is None for o in reading.scene.objects)


def test_uncounted_plurals_alone_are_two_of_each_by_assumption() -> None:
    reading = read("Some plates.")
    assert categories(reading) == Counter({"plate": 2})
    assert any("read as two" in said for said in reading.assumptions)
    assert categories(read("plates and cups")) == Counter({"plate": 2, "cup": 2})
    assert categories(read("A few forks.")) == Counter({"fork": 2})


def test_a_set_said_in_the_plural_without_a_count_is_one_object() -> None:
    reading = read("A mug, my gardening gloves and my keys.")
    assert categories(reading) == Counter({"mug": 1, "gardening gloves": 1, "keys": 1})
    assert any("one set" in said for said in reading.assumptions)
    assert categories(read("Two gloves and a mug.")) == Counter({"glove": 2, "mug": 1})


def test_its_before_adjectives_alone_is_it_is() -> None:
    reading = read("theres the teapot its white. and a cup its blue.")
    assert categories(reading) == Counter({"teapot": 1, "cup": 1})
    colors = {o.category: o.attributes.get("color") for o in reading.scene.objects}
    assert colors == {"teapot": "white", "cup": "blue"}
    assert categories(read("A box with its lid open.")) == Counter({"box": 1})


def test_a_lid_said_off_is_no_object_until_said_to_lie_somewhere() -> None:
    reading = read("A jar of jam with the lid off and a knife in it.")
    assert categories(reading) == Counter({"jar": 1, "knife": 1})
    assert categories(read("Jar of lollipops at the back, lid off.")) == Counter({"jar": 1})
    reading = read("A jar of jam with its lid off; the lid is lying beside it.")
    assert categories(reading) == Counter({"jar": 1, "lid": 1})
    assert categories(read("A pot with its lid on.")) == Counter({"pot": 1, "lid": 1})


def test_a_shared_plural_head_after_a_determiner_a_pair_or_a_colon() -> None:
    assert categories(read("Left of the board: salt and pepper shakers.")) == Counter({"board": 1, "shaker": 2})
    assert categories(read("A jug, and the salt and pepper shakers.")) == Counter({"jug": 1, "shaker": 2})
    reading = read("A couple of napkin rings and a pair of salt and pepper shakers.")
    assert categories(reading) == Counter({"napkin ring": 2, "shaker": 2})
    kinds = {o.attributes.get("kind") for o in reading.scene.objects if o.category == "shaker"}
    assert kinds == {"salt", "pepper"}
