"""The request reader's word lists load from the package, and the tables are well formed."""

from __future__ import annotations

from importlib import resources

import pytest

from whichone.language.grounding.wordlists import lines, mapping, words
from whichone.language.lexicon import PREPOSITIONS as SHARED

DATA = resources.files("whichone.language.grounding").joinpath("_data")
NAMES = sorted(p.name.removesuffix(".txt") for p in DATA.iterdir() if p.name.endswith(".txt"))
MAPPINGS = ("prepositions", "dimensions", "inverse_relations")


def test_the_package_ships_the_lists() -> None:
    assert {"pointers", "measure_words", "more_trailers", *MAPPINGS} <= set(NAMES)


@pytest.mark.parametrize("name", NAMES)
def test_each_list_has_entries_without_repeats(name: str) -> None:
    entries = lines(name)
    assert entries, f"_data/{name}.txt is empty"
    assert len(entries) == len(set(entries)), f"_data/{name}.txt repeats an entry"
    assert all(e == e.lower() and "  " not in e for e in entries)


@pytest.mark.parametrize("name", MAPPINGS)
def test_tables_pair_every_phrase_with_a_value(name: str) -> None:
    table = mapping(name)
    assert len(table) == len(lines(name)) and all(k and v for k, v in table.items())


def test_dimensions_name_an_axis_and_relations_are_known_ones() -> None:
    assert set(mapping("dimensions").values()) <= {"x", "y", "z"}
    known = set(SHARED.values()) | {"front-of"}
    assert set(mapping("prepositions").values()) <= known
    assert set(mapping("inverse_relations").values()) <= known


def test_one_pointer_list_serves_clauses_and_evaluation() -> None:
    from whichone.language.grounding import clauses, evaluate

    assert clauses.POINTERS is evaluate.POINTERS is words("pointers")
    assert {"it", "them", "that", "one"} <= words("pointers")
