"""Names a thing takes from what it serves or holds: a seasoning on a table is its shaker, a pad of
notes is the notes, a coordinated compound names each of its things. Rules of English, each shown
on a sentence of its own."""

from __future__ import annotations

from collections import Counter

from reading_help import categories, read


def test_a_seasoning_said_alone_on_a_table_is_its_shaker_but_a_counted_pepper_is_the_vegetable() -> None:
    reading = read("A plate, a candle, and the salt and pepper at the back.")
    assert categories(reading) == Counter({"plate": 1, "candle": 1, "salt shaker": 1, "pepper shaker": 1})
    reading = read("Salt, a red pepper, two green peppers and a jar of salt.")
    assert categories(reading) == Counter({"salt shaker": 1, "pepper": 3, "jar": 1})
    jar = next(o for o in reading.scene.objects if o.category == "jar")
    assert jar.attributes.get("contents") == "salt"



def test_seasonings_said_before_a_shared_plural_head_are_shakers_of_their_kind() -> None:
    reading = read("A plate, and salt and pepper shakers.")
    assert categories(reading) == Counter({"plate": 1, "shaker": 2})
    kinds = sorted(str(o.attributes.get("kind")) for o in reading.scene.objects if o.category == "shaker")
    assert kinds == ["pepper", "salt"]


def test_a_bare_location_word_before_a_noun_keeps_the_compound_a_made_place_says_where() -> None:
    reading = read("A row of four place cards next to a lab notebook.")
    assert categories(reading) == Counter({"place card": 4, "notebook": 1})


def test_two_foods_said_after_a_packed_food_are_its_flavour_not_two_things() -> None:
    reading = read("Two bags of crisps: salt and vinegar and cheese and onion.")
    assert categories(reading) == Counter({"bag": 2})
    flavours = sorted(str(o.attributes.get("flavor")) for o in reading.scene.objects)
    assert flavours == ["cheese and onion", "salt and vinegar"]
    reading = read("A tube of Pringles, sour cream and onion, next to a loaf, cheese and butter.")
    assert categories(reading) == Counter({"tube": 1, "loaf": 1, "cheese": 1, "butter": 1})
    reading = read("A bowl of apples, cheese and ham.")  # a list goes on after a comma
    assert categories(reading)["cheese"] == 1
    reading = read("Two tubes of Pringles, one sour cream and onion and one original.")
    assert categories(reading) == Counter({"tube": 2})
