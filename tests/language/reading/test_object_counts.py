"""How many objects a description has: which words name none (a picture on a mug, what a jar
holds) and which name one that WordNet alone would miss (a card reader, a dictionary). Each rule
is shown on a sentence of its own."""

from __future__ import annotations

from collections import Counter

from whichone.language.reading import ReadScene, make_reader


def read(text: str) -> ReadScene:
    return make_reader("rules").read(text)


def categories(reading: ReadScene) -> Counter[str]:
    return Counter(o.category for o in reading.scene.objects)


def test_a_published_work_is_a_copy_on_the_table() -> None:
    reading = read("A heavy dictionary lies under a cookbook, next to a pencil.")
    assert categories(reading) == Counter({"dictionary": 1, "cookbook": 1, "pencil": 1})


def test_an_er_noun_after_the_thing_it_works_on_is_a_tool_not_a_person() -> None:
    reading = read("The card reader sits beside a stapler.")
    assert categories(reading) == Counter({"card reader": 1, "stapler": 1})
