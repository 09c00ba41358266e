"""The word lists both readers share (language/_data/): each package reads them, by tag."""

from __future__ import annotations

from importlib import resources

import pytest

from whichone.language.grounding import wordlists as grounding_lists
from whichone.language.reading import wordlists as reading_lists
from whichone.language.shared_words import expand, package_lines, shared


def test_both_readers_read_the_one_furniture_list() -> None:
    furniture = set(shared("furniture"))
    assert {"shelf", "shelves", "nightstand", "windowsill", "table", "tables"} <= furniture
    assert furniture <= reading_lists.words("places")  # furniture is where things are, for the reader
    assert grounding_lists.words("furniture") == furniture  # and what a thing is taken from, for a request


def test_each_reader_takes_the_portions_of_its_own_tag() -> None:
    reading, grounding = reading_lists.words("portions"), grounding_lists.words("portions")
    assert {"roll", "skein", "bar"} <= reading and "packet" not in reading  # a packet of crisps is a packet
    assert {"packet", "packets", "bar", "bars"} <= grounding and "skein" not in grounding
    assert set(shared("portions", "form")) == reading


def test_no_package_keeps_its_own_copy_of_a_shared_list() -> None:
    for package, name in (("reading", "portions"), ("grounding", "portions"), ("grounding", "furniture")):
        folder = resources.files(f"whichone.language.{package}").joinpath("_data")
        text = folder.joinpath(f"{name}.txt").read_text("utf-8")
        entries = [line.split("#", 1)[0].strip() for line in text.splitlines() if line.split("#", 1)[0].strip()]
        assert entries and all(entry.startswith("@") for entry in entries), (package, name, entries)


def test_an_include_line_names_a_shared_list_and_a_missing_one_is_an_error() -> None:
    assert expand("spoon") is None
    assert expand("@portions packed") == shared("portions", "packed")
    with pytest.raises(FileNotFoundError):
        expand("@no-such-list")


def test_both_packages_read_their_lists_through_the_one_reader() -> None:
    for package, module in (("reading", reading_lists), ("grounding", grounding_lists)):
        assert module.lines("portions") == package_lines(f"whichone.language.{package}", "portions")
    many = reading_lists.lines("household")  # a list of single words, many to a line
    assert many == package_lines("whichone.language.reading", "household", per_word=True)
    assert all(" " not in word for word in many)
    with pytest.raises(FileNotFoundError):
        package_lines("whichone.language.reading", "no-such-list")
