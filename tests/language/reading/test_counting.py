"""How many objects a phrase is: numbers that measure rather than count, sub-kinds said again,
things each of a group has. Each rule is shown on sentences of its own."""

from __future__ import annotations

from collections import Counter

from whichone.language.reading import ReadScene, make_reader


def read(text: str) -> ReadScene:
    return make_reader("rules").read(text)


def categories(reading: ReadScene) -> Counter[str]:
    return Counter(o.category for o in reading.scene.objects)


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
    assert sum(categories(reading).values()) == 7
