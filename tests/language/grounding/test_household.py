"""The household knowledge file: its schema, its links, and what it says about things."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from whichone.errors import InputError
from whichone.language.grounding.household import (
    HOUSEHOLD_FILE,
    HouseholdFile,
    household,
    load_household,
    parse_household,
)

MINIMAL = """
version: 1
properties:
  fizzy: {noun: fizzy, source: general}
things:
  drink: {source: general}
  soda: {is: [drink], has: [fizzy], source: general}
brands:
  pop-co: {is: [soda], source: general}
"""


def test_the_shipped_file_validates_and_records_each_source() -> None:
    raw = yaml.safe_load(HOUSEHOLD_FILE.read_text(encoding="utf-8"))
    data = HouseholdFile.model_validate(raw)
    entries = [*data.things.values(), *data.brands.values(), *data.properties.values(), *data.needs]
    assert len(data.things) + len(data.brands) >= 300  # a few hundred household things
    assert {e.source for e in entries} == {"general", "wordnet"}
    for section in ("things", "brands", "properties", "needs"):
        assert all("source" in entry for entry in _entries(raw[section])), section


def _entries(section: object) -> list[dict[str, object]]:
    return list(section.values()) if isinstance(section, dict) else list(section)  # type: ignore[arg-type]


def test_kinds_follow_the_links_and_the_nearest_says_wins() -> None:
    known = household()
    assert {"cola", "soda", "soft drink", "drink"} <= set(known.kinds("pepsi"))
    assert known.kinds("pepsi")[:2] == ("pepsi", "cola")
    assert "energy drink" in known.kinds("red bull")
    assert "hot sauce" in known.kinds("tabasco") and "marker" in known.kinds("sharpie")
    assert known.has("coke", "caffeinated") and known.has("red bull", "caffeinated")
    assert known.has("fanta", "caffeinated") is False  # an orange soda
    assert known.has("decaf coffee", "caffeinated") is False  # nearer than coffee's caffeine
    assert known.has("coffee", "caffeinated") is True
    assert known.has("water", "carbonated") is False and known.has("perrier", "carbonated") is True
    assert known.has("knife", "sharp") and known.has("knife", "cutting")
    assert known.has("sponge", "cleaning") and known.has("apple", "edible")
    assert known.has("sponge", "fizzy") is None  # no property of that name: nothing says
    assert known.has("band aid", "edible") is False  # hyphenated names are read with a space too
    assert "sweets" in known.kinds("candy") and "candy" in known.kinds("haribo")  # same kind


def test_a_minimal_file_loads() -> None:
    known = parse_household(MINIMAL, "<test>")
    assert known.kinds("pop-co") == ("pop-co", "soda", "drink")
    assert known.has("pop-co", "fizzy") is True


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (("is: [drink]", "is: [drinks]"), "things.soda.is: 'drinks' is not in things"),
        (("has: [fizzy]", "has: [bubbly]"), "property 'bubbly' is not in properties"),
        (("source: general}\nthings", "source: folklore}\nthings"), "properties.fizzy.source"),
        (("version: 1", "version: 2"), "field version"),
        (("  drink: {source: general}", "  drink: {source: general, colour: red}"), "things.drink.colour"),
        (("  drink: {source: general}", "  drink: {source: general}\n  drink: {source: general}"),
         "the key 'drink' is given twice"),
        (("pop-co: {is: [soda]", "soda: {is: [drink]"), "also in things"),
    ],
)
def test_bad_files_are_refused_naming_the_field(change: tuple[str, str], message: str) -> None:
    text = MINIMAL.replace(*change)
    assert text != MINIMAL
    with pytest.raises(InputError) as caught:
        parse_household(text, "kitchen.yaml")
    assert "kitchen.yaml" in str(caught.value) and message in str(caught.value)


def test_unreadable_and_malformed_files_are_input_errors(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="cannot read"):
        load_household(tmp_path / "missing.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("version: [1\n", encoding="utf-8")
    with pytest.raises(InputError, match="not valid YAML"):
        load_household(bad)
    needs = MINIMAL + "needs:\n  - {words: [thirsty], source: general}\n"
    with pytest.raises(InputError, match="a need must name"):
        parse_household(needs, "needs.yaml")
