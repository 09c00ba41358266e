"""Which phrases are objects and how many: rules found on English written by others, each shown
on a sentence of its own."""

from __future__ import annotations

from collections import Counter

import pytest

from whichone.language.reading import ReadScene, make_reader
from whichone.language.reading.spelling import is_closed_compound, suggestion


def read(text: str) -> ReadScene:
    return make_reader("rules").read(text)


def categories(reading: ReadScene) -> Counter[str]:
    return Counter(o.category for o in reading.scene.objects)


def test_a_compound_keeps_the_spacing_it_was_written_with() -> None:
    reading = read("Two wine glasses and a pine cone stand on the shelf.")
    assert categories(reading) == Counter({"wine glass": 2, "pine cone": 1})


def test_the_head_of_a_closed_compound_refers_back_to_it() -> None:
    reading = read("A saucer holds two teacups. The cups are white.")
    assert categories(reading) == Counter({"saucer": 1, "teacup": 2})


def test_what_each_one_has_is_one_per_object() -> None:
    reading = read("There are three jars on the shelf, and each jar has a spoon in it.")
    jars = {o.id for o in reading.scene.objects if o.category == "jar"}
    spoons = [o for o in reading.scene.objects if o.category == "spoon"]
    assert len(jars) == 3 and len(spoons) == 3
    assert {s.inside for s in spoons} == jars


def test_a_clause_no_rule_reads_still_gives_its_indefinite_objects() -> None:
    reading = read("Way over by the window sits a green kettle.")
    assert categories(reading) == Counter({"kettle": 1})
    assert reading.unread


@pytest.mark.parametrize(("typo", "meant"), [("chisles", "chisels"), ("speekers", "speakers"),
                                             ("carots", "carrots")])  # fmt: skip
def test_a_typo_is_read_as_the_thing_of_the_commonest_slip(typo: str, meant: str) -> None:
    assert suggestion(typo) == meant


def test_two_nouns_written_as_one_are_no_typo() -> None:
    assert is_closed_compound("teabag") and is_closed_compound("placemats")
    assert not is_closed_compound("chisles")
    reading = read("A teabag lies beside four placemats.")
    assert categories(reading) == Counter({"teabag": 1, "placemat": 4})
    assert not reading.corrections


def test_a_contraction_without_its_apostrophe_is_read() -> None:
    reading = read("theres a ruler and two pencils on my desk")
    assert categories(reading) == Counter({"ruler": 1, "pencil": 2})
