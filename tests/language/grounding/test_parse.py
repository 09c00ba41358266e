"""Reading requests into heads and modifiers, against one scene's words (no WordNet needed)."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import pytest

from whichone.language.grounding.knowledge import Knowledge
from whichone.language.grounding.parse import RequestParser, strip_lead_in
from whichone.language.grounding.query import (
    ConceptMod,
    ExclusionMod,
    ExtremeMod,
    MiddleMod,
    NounPhrase,
    OrdinalMod,
    RankMod,
    RelationMod,
    ValueMod,
    Vocabulary,
)
from whichone.language.lexicon import tokens
from whichone.scene_io import load_scene

EXAMPLES = Path(__file__).resolve().parents[3] / "examples"
Parse = Callable[[str, str], NounPhrase]


@pytest.fixture
def parse_on() -> Parse:
    knowledge = Knowledge(use_wordnet=False)

    def parse(request: str, scene_file: str) -> NounPhrase:
        parser = RequestParser(Vocabulary.of(load_scene(EXAMPLES / scene_file)), knowledge)
        query = parser.parse(request)
        assert len(query.phrases) == 1
        return query.phrases[0]

    return parse


@pytest.mark.parametrize(
    ("said", "left"),
    [
        ("could you please bring me the blue cup", "the blue cup"),
        ("I'd like something to eat", "something to eat"),
        ("i want a plum please", "a plum"),
        ("hand me over the toothbrush, thanks", "the toothbrush"),
        ("where is the egg", "the egg"),
        ("a can of cola", "a can of cola"),
        ("give me one", "one"),
    ],
)
def test_lead_ins_and_trailers_are_dropped(said: str, left: str) -> None:
    assert strip_lead_in(tokens(said)) == left.split()


def test_category_value_and_relative_word(parse_on: Parse) -> None:
    np = parse_on("bring me the larger blue cup", "four-cups.yaml")
    assert np.head.kind == "category" and np.head.categories == ("cup",)
    assert [type(m) for m in np.modifiers] == [ValueMod, OrdinalMod]  # nearest the noun first
    assert np.modifiers[0].value == "blue"  # type: ignore[union-attr]
    assert np.unresolved == ()


def test_multi_word_category_and_colour(parse_on: Parse) -> None:
    np = parse_on("the purple chocolate bars", "snack-table.yaml")
    assert np.head.categories == ("chocolate bar",) and np.head.said == "chocolate bars"
    assert np.modifiers == (ValueMod("purple", "purple", "color"),)  # a scene value still a colour


def test_vague_head_with_purpose(parse_on: Parse) -> None:
    np = parse_on("something I can write with", "snack-table.yaml")
    assert np.head.kind == "vague"
    assert np.modifiers == (ConceptMod("i can write with", "writing"),)
    np = parse_on("give me something to eat", "snack-table.yaml")
    assert np.modifiers == (ConceptMod("to eat", "edible"),)


def test_concept_head_and_adjective(parse_on: Parse) -> None:
    np = parse_on("that caffeinated drink", "snack-table.yaml")
    assert np.head.kind == "concept" and np.head.concept == "drinkable"
    assert np.modifiers == (ConceptMod("caffeinated", "caffeinated"),)
    np = parse_on("a decaf drink", "snack-table.yaml")
    assert np.modifiers == (ConceptMod("decaf", "caffeinated", negated=True),)


def test_negated_relative_clause(parse_on: Parse) -> None:
    np = parse_on("a drink that doesn't come in a can", "snack-table.yaml")
    (mod,) = np.modifiers
    assert isinstance(mod, RelationMod) and mod.relation == "in" and mod.negated
    assert mod.ref.head.said == "can"
    (mod,) = parse_on("a drink that comes in a can", "snack-table.yaml").modifiers
    assert isinstance(mod, RelationMod) and not mod.negated


def test_container_relation_with_its_own_modifiers(parse_on: Parse) -> None:
    np = parse_on("the grapes in the white cup", "snack-table.yaml")
    (mod,) = np.modifiers
    assert isinstance(mod, RelationMod) and mod.relation == "in"
    assert mod.ref.head.categories == ("cup",) and mod.ref.modifiers == (ValueMod("white", "white", "color"),)
    np = parse_on("the cup with grapes in it", "snack-table.yaml")
    (mod,) = np.modifiers
    assert isinstance(mod, RelationMod) and mod.relation == "has" and mod.ref.head.categories == ("grapes",)


def test_property_nouns_name_concepts(parse_on: Parse) -> None:
    for said in ("a drink without caffeine", "a drink that has no caffeine", "a drink with no caffeine"):
        (mod,) = parse_on(said, "snack-table.yaml").modifiers
        assert isinstance(mod, ConceptMod) and mod.concept == "caffeinated" and mod.negated, said
    (mod,) = parse_on("a drink with caffeine", "snack-table.yaml").modifiers
    assert mod == ConceptMod("with caffeine", "caffeinated")


def test_positions_ranks_and_layers(parse_on: Parse) -> None:
    assert parse_on("the leftmost plum", "plum-pyramid.yaml").modifiers == (ExtremeMod("leftmost", "x", "min"),)
    assert parse_on("the plum on top", "plum-pyramid.yaml").modifiers == (ExtremeMod("on top", "z", "max"),)
    assert parse_on("the second plum from the right", "plum-pyramid.yaml").modifiers == (
        RankMod("second", 2, ("x", "max")),
    )
    assert parse_on("a plum in the middle layer", "plum-pyramid.yaml").modifiers == (
        MiddleMod("in the middle layer", "z"),
    )
    assert parse_on("a plum from the front row", "plum-pyramid.yaml").modifiers == (
        ExtremeMod("from the front row", "y", "min"),
    )


def test_exclusion_and_alternatives(parse_on: Parse) -> None:
    np = parse_on("anything but the apple", "snack-table.yaml")
    (mod,) = np.modifiers
    assert isinstance(mod, ExclusionMod) and mod.ref.head.categories == ("apple",)
    parser = RequestParser(
        Vocabulary.of(load_scene(EXAMPLES / "snack-table.yaml")), Knowledge(use_wordnet=False)
    )
    query = parser.parse("an apple or a chocolate bar")
    assert [p.head.categories for p in query.phrases] == [("apple",), ("chocolate bar",)]


def test_a_container_of_objects_is_the_container(parse_on: Parse) -> None:
    """'the cup of grapes' where the cup and the grapes are both objects: the cup, which holds
    them, not the grapes in some cup."""
    np = parse_on("a cup of grapes", "snack-table.yaml")
    assert np.head.categories == ("cup",)
    (mod,) = np.modifiers
    assert isinstance(mod, RelationMod) and mod.relation == "has" and mod.ref.head.categories == ("grapes",)
    np = parse_on("a pair of grapes", "snack-table.yaml")  # a measure word: just the grapes
    assert np.head.categories == ("grapes",) and np.modifiers == ()


def test_object_ids_and_unknown_words(parse_on: Parse) -> None:
    np = parse_on("the cup cup-3", "four-cups.yaml")
    assert np.head.kind == "object" and np.head.ids == ("cup-3",) and np.unresolved == ()
    np = parse_on("the shiny other cup", "four-cups.yaml")
    assert np.head.categories == ("cup",) and set(np.unresolved) == {"shiny", "other"}


def test_very_before_a_position_only_stresses_it(parse_on: Parse) -> None:
    np = parse_on("the book at the very bottom", "book-stack.yaml")
    assert np.head.said == "book" and [type(m) for m in np.modifiers] == [ExtremeMod] and np.unresolved == ()
