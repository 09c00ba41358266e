"""How many objects a description has: which words name none (a picture on a mug, what a jar
holds) and which name one that WordNet alone would miss (a card reader, a dictionary). Each rule
is shown on a sentence of its own."""

from __future__ import annotations

from collections import Counter

from reading_help import categories, read


def test_a_published_work_is_a_copy_on_the_table() -> None:
    reading = read("A heavy dictionary lies under a cookbook, next to a pencil.")
    assert categories(reading) == Counter({"dictionary": 1, "cookbook": 1, "pencil": 1})


def test_an_er_noun_after_the_thing_it_works_on_is_a_tool_not_a_person() -> None:
    reading = read("The card reader sits beside a stapler.")
    assert categories(reading) == Counter({"card reader": 1, "stapler": 1})


def test_a_living_thing_put_on_a_thing_or_on_its_face_is_a_picture() -> None:
    reading = read("A tin with a fox painted on it, and my cup has a parrot on the front.")
    assert categories(reading) == Counter({"tin": 1, "cup": 1})
    assert any("picture" in phrase for phrase in reading.unread)


def test_a_living_thing_said_only_to_be_on_a_thing_is_really_there() -> None:
    reading = read("A plate with a crab on it, a tray with a duck on it, and a fork.")
    assert categories(reading) == Counter({"plate": 1, "crab": 1, "tray": 1, "duck": 1, "fork": 1})


def test_a_pictured_thing_is_judged_by_its_head_word() -> None:
    reading = read("A mug with a cartoon fox printed on it, and a spoon.")
    assert categories(reading) == Counter({"mug": 1, "spoon": 1})


def test_a_toy_on_a_thing_is_still_a_thing() -> None:
    reading = read("A plate with my toy horse on it.")
    assert categories(reading) == Counter({"plate": 1, "toy horse": 1})


def test_a_living_thing_on_a_place_of_the_table_or_a_computer_mouse_is_not_a_picture() -> None:
    reading = read("A mat with a mouse on it, and a carton with two eggs on the left.")
    assert categories(reading) == Counter({"mat": 1, "mouse": 1, "carton": 1, "egg": 2})


def test_a_substance_a_thing_holds_is_its_contents_not_an_object() -> None:
    reading = read("A flask containing green liquid stands on the left. "
                   "The beaker beside it holds a pink solution.")
    assert categories(reading) == Counter({"flask": 1, "beaker": 1})
    contents = {o.category: o.attributes.get("contents") for o in reading.scene.objects}
    assert contents == {"flask": "green liquid", "beaker": "pink solution"}


def test_a_counted_food_a_thing_holds_is_an_object() -> None:
    reading = read("A dish holds a pear.")
    assert categories(reading) == Counter({"dish": 1, "pear": 1})


def test_a_note_that_starts_with_a_noun_the_parser_took_for_a_verb_names_a_thing() -> None:
    reading = read("Two bowls. Fork beside them. Comb behind it.")
    assert categories(reading) == Counter({"bowl": 2, "fork": 1, "comb": 1})


def test_a_participle_after_a_comma_says_how_the_thing_is() -> None:
    reading = read("Notebook, opened. Ruler, pencil.")
    assert categories(reading) == Counter({"notebook": 1, "ruler": 1, "pencil": 1})


def test_pairs_counted_in_digits_or_words_are_two_things_each_or_one_paired_thing_each() -> None:
    reading = read("3 pairs of chopsticks, one pair of tweezers and two pairs of shears.")
    assert categories(reading) == Counter({"chopstick": 6, "tweezers": 1, "shears": 2})


def test_a_bare_noun_with_a_participle_after_a_comma_is_a_part_of_the_thing_before() -> None:
    reading = read("Back left: a stapler, arm raised. A torch on the shelf edge, bulb pointing up.")
    assert categories(reading) == Counter({"stapler": 1, "torch": 1})


def test_a_plus_between_spaces_lists_things() -> None:
    reading = read("shelf: candle + box of matches")
    assert categories(reading) == Counter({"candle": 1, "box": 1})


def test_counted_portions_are_the_stuff_they_are_portions_of() -> None:
    reading = read("Five sheets of paper next to a ruler.")
    assert categories(reading) == Counter({"paper": 5, "ruler": 1})


def test_an_er_noun_alone_stays_a_person_and_an_empty_noun_is_judged_without_error() -> None:
    from whichone.language.reading.senses import kind_of

    assert (kind_of("reader"), kind_of("dice reader"), kind_of("")) == ("person", "thing", "thing")
