"""The failures issue 8 lists under "Why", each with the reading it should give."""

from __future__ import annotations

import pytest
from reading_help import categories, read

from whichone.errors import DescriptionError
from whichone.language.wordnet import wordnet_installed

needs_wordnet = pytest.mark.skipif(not wordnet_installed(), reason="WordNet (wordnet-base) is not installed")


def test_a_bare_noun_in_a_list_is_one_object() -> None:
    assert categories(read("bowl, three lemons, a lime")) == {"bowl": 1, "lemon": 3, "lime": 1}


def test_a_container_of_something_uncounted_is_one_object_with_its_contents() -> None:
    reading = read("A jar of honey, a bottle of olive oil and two tins of tomatoes.")
    assert categories(reading) == {"jar": 1, "bottle": 1, "tin": 2}
    contents = {o.category: o.attributes.get("contents") for o in reading.scene.objects}
    assert contents == {"jar": "honey", "bottle": "olive oil", "tin": "tomatoes"}
    assert all("color" not in o.attributes for o in reading.scene.objects)


def test_counted_things_in_a_container_are_objects_in_it() -> None:
    reading = read("A box of 12 crayons lies on the table.")
    box = next(o for o in reading.scene.objects if o.category == "box")
    crayons = [o for o in reading.scene.objects if o.category == "crayon"]
    assert len(crayons) == 12 and all(c.inside == box.id for c in crayons)


def test_typos_are_corrected_and_reported() -> None:
    reading = read("two forks and a spon on teh plate")
    assert categories(reading) == {"fork": 2, "spoon": 1, "plate": 1}
    plate = next(o for o in reading.scene.objects if o.category == "plate")
    assert all(o.rests_on == (plate.id,) for o in reading.scene.objects if o.category != "plate")
    assert "'spon' read as 'spoon'" in reading.corrections
    assert "'teh' read as 'the'" in reading.corrections


@pytest.mark.parametrize("text", ["deux pommes rouges et une poire verte", "zwei rote Äpfel und eine Birne"])
def test_other_languages_are_refused(text: str) -> None:
    with pytest.raises(DescriptionError, match="descriptions must be in English"):
        read(text)


@needs_wordnet
def test_long_prose_keeps_adjectives_parts_and_distances_out_of_the_objects() -> None:
    reading = read(
        "A thick atlas lies on the desk; its spine faces the window. Beside it are three knives and two "
        "glasses, about thirty centimetres apart."
    )
    assert categories(reading) == {"atlas": 1, "knife": 3, "glass": 2}
    assert any("thick" in u for u in reading.unread)
    assert any("spine" in u for u in reading.unread)


def test_a_count_past_the_limit_names_the_count() -> None:
    with pytest.raises(DescriptionError, match="700"):
        read("Seven hundred cups stand in a row.")


def test_two_piles_of_four_plates() -> None:
    reading = read("Two piles of plates stand about thirty centimetres apart, four plates in each.")
    assert categories(reading) == {"plate": 8}
    assert all("centimetre" not in o.category for o in reading.scene.objects)


def test_colours_along_a_stack() -> None:
    reading = read("Four towels are stacked: from the bottom up, red, white, red, blue.")
    towels = sorted(reading.scene.objects, key=lambda o: o.z)
    assert [t.attributes.get("color") for t in towels] == ["red", "white", "red", "blue"]


def test_colours_per_row() -> None:
    reading = read("Six eggs sit in two rows of three; the front row is brown, the back row white.")
    eggs = sorted(reading.scene.objects, key=lambda o: (o.y, o.x))
    assert [e.attributes.get("color") for e in eggs] == ["brown"] * 3 + ["white"] * 3


def test_ordinal_predicates() -> None:
    reading = read("Five candles stand in a line. The second and fourth are lit; the others are not.")
    candles = sorted(reading.scene.objects, key=lambda o: o.x)
    assert [c.attributes.get("state") for c in candles] == ["unlit", "lit", "unlit", "lit", "unlit"]


def test_without_wordnet_the_lists_still_read_and_refuse(monkeypatch: pytest.MonkeyPatch) -> None:
    from whichone.language.reading import english, senses, spelling

    for module in (senses, english, spelling):
        monkeypatch.setattr(module, "wordnet", lambda: None)
    english.is_english_word.cache_clear()
    senses.kind_of.cache_clear()
    try:
        reading = read("Four cups stand in a row. Two of them are blue and two are green.")
        assert categories(reading) == {"cup": 4}
        assert categories(read("A jar of honey and two forks on the table.")) == {"jar": 1, "fork": 2}
        with pytest.raises(DescriptionError, match="descriptions must be in English"):
            read("deux pommes rouges et une poire verte")
    finally:
        english.is_english_word.cache_clear()
        senses.kind_of.cache_clear()
