"""The grounder's word lists: tokens, plurals, synonyms, and the concept tables."""

from __future__ import annotations

import pytest

from whichone.language.grounding.concepts import (
    ADJECTIVE_CONCEPTS,
    CONCEPTS,
    HEAD_CONCEPTS,
    PROPERTY_NOUNS,
    PURPOSE_VERBS,
)
from whichone.language.lexicon import (
    ORDINAL_WORDS,
    POSITION_PHRASES,
    POSITION_WORDS,
    phrase_key,
    phrases,
    singular,
    synonym_keys,
    tokens,
    word_forms,
    words,
)


def test_tokens_split_contractions_and_keep_hyphenated_words() -> None:
    assert tokens("A drink that doesn't come in a can, please!") == [
        "a", "drink", "that", "does", "not", "come", "in", "a", "can", "please",
    ]  # fmt: skip
    assert tokens("The LEFT-most plum") == ["the", "left-most", "plum"]
    assert tokens("I'd like the caffeine-free one") == ["i", "'d", "like", "the", "caffeine-free", "one"]
    assert tokens("hand me cup-3") == ["hand", "me", "cup-3"]


@pytest.mark.parametrize(
    ("plural", "single"),
    [("plums", "plum"), ("boxes", "box"), ("berries", "berry"), ("knives", "knife"), ("glasses", "glass"),
     ("tomatoes", "tomato"), ("cup", "cup")],
)  # fmt: skip
def test_word_forms_include_the_singular(plural: str, single: str) -> None:
    assert single in word_forms(plural)
    assert plural in word_forms(plural)


def test_singular_and_phrase_keys() -> None:
    assert singular("grapes") == "grape"
    assert phrase_key("Chocolate-Bars") == "chocolate bar"
    assert phrase_key("box cutters") == "box cutter"
    assert phrase_key("  ") == ""


def test_synonym_groups_share_a_key() -> None:
    assert synonym_keys("coke") == synonym_keys("cola") != frozenset()
    assert synonym_keys("utility knives") == synonym_keys("box cutter")
    assert synonym_keys("plum") == frozenset()


def test_word_and_phrase_helpers() -> None:
    assert words("a b  a") == frozenset({"a", "b"})
    assert phrases("box cutter, utility knife ,") == frozenset({"box cutter", "utility knife"})


def test_relative_words_point_the_right_way() -> None:
    assert ORDINAL_WORDS["larger"].direction == "max" and ORDINAL_WORDS["larger"].degree == "comparative"
    assert ORDINAL_WORDS["smallest"].direction == "min" and ORDINAL_WORDS["smallest"].degree == "superlative"
    assert ORDINAL_WORDS["tall"].keys[0] == "height" and "size" in ORDINAL_WORDS["tall"].keys
    assert POSITION_WORDS["leftmost"] == ("x", "min")
    assert POSITION_WORDS["furthest"] == ("y", "max")
    assert POSITION_WORDS["top"] == ("z", "max")
    assert POSITION_PHRASES["closest to me"] == ("y", "min")
    assert POSITION_PHRASES["in the middle"] is None


def test_every_concept_reference_names_a_concept() -> None:
    named = (
        set(HEAD_CONCEPTS.values())
        | {c for c, _ in ADJECTIVE_CONCEPTS.values()}
        | set(PURPOSE_VERBS.values())
        | set(PROPERTY_NOUNS.values())
    )
    assert named <= set(CONCEPTS)
    for name, concept in CONCEPTS.items():
        assert concept.name == name
        assert not concept.members & concept.non_members, name


def test_concept_word_lists_answer_the_issue_examples() -> None:
    assert {"apple", "plum", "grape", "chocolate bar", "banana"} <= CONCEPTS["edible"].members
    assert {"pen", "pencil"} <= CONCEPTS["writing"].members
    assert {"scissors", "knife", "box cutter"} <= CONCEPTS["cutting"].members
    assert {"coffee", "tea", "cola"} <= CONCEPTS["caffeinated"].members
    assert "water" in CONCEPTS["edible"].non_members and "water" in CONCEPTS["drinkable"].members
    assert "decaf" in CONCEPTS["caffeinated"].anti_markers


def test_concepts_name_one_or_many() -> None:
    drink = CONCEPTS["drinkable"]
    assert drink.called(1) == "a drink" and drink.called(3) == "drinks"
    assert CONCEPTS["edible"].called(1) == "food"
