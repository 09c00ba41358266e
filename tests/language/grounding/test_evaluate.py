"""Evaluating parsed requests: wording helpers, and relations checked directly on coordinates."""

from __future__ import annotations

import pytest

from whichone.language.grounding.evaluate import Evaluator
from whichone.language.grounding.knowledge import Knowledge
from whichone.language.grounding.outcome import join_words, plural
from whichone.language.grounding.query import ExtremeMod, Head, MiddleMod, NounPhrase, RelationMod
from whichone.scene_io import parse_scene

ROW = parse_scene(
    """
name: row
description: three cups in a row and a plate behind them
requests: [{text: a cup, targets: [a, b, c]}]
objects:
  - {id: a, category: cup, position: [-0.1, 0.4, 0.05]}
  - {id: b, category: cup, position: [0.0, 0.4, 0.05]}
  - {id: c, category: cup, position: [0.12, 0.41, 0.05]}
  - {id: p, category: plate, position: [0.0, 0.6, 0.01]}
""",
    source="<row>",
)
CUPS = Head("cup", "category", ("cup",))
PLATE = NounPhrase("the plate", Head("plate", "category", ("plate",)))


@pytest.fixture
def evaluator() -> Evaluator:
    return Evaluator(ROW, Knowledge(use_wordnet=False))


def test_join_words_and_plural() -> None:
    assert join_words([]) == "" and join_words(["a"]) == "a"
    assert join_words(["a", "b"]) == "a and b" and join_words(["a", "b", "c"]) == "a, b and c"
    assert plural("cup") == "cups" and plural("glass") == "glasses" and plural("box") == "boxes"
    assert plural("grapes") == "grapes" and plural("berry") == "berries" and plural("knife") == "knives"
    assert plural("chocolate bar") == "chocolate bars" and plural("bread knife") == "bread knives"


def test_rows_within_the_tolerance_are_one_level(evaluator: Evaluator) -> None:
    front = evaluator.phrase(NounPhrase("the front cup", CUPS, (ExtremeMod("front", "y", "min"),)))
    assert front.ids == ["a", "b", "c"]  # 1 cm apart: one row
    assert any("does not tell the 3 candidates apart" in d for d in front.doubts)
    middle = evaluator.phrase(NounPhrase("the middle cup", CUPS, (MiddleMod("middle"),)))
    assert middle.ids == ["b"]


@pytest.mark.parametrize(
    ("relation", "expected"),
    [("front-of", ["a", "b", "c"]), ("behind", []), ("near", ["a", "b", "c"]), ("left-of", ["a"]),
     ("right-of", ["c"])],
)
def test_spatial_relations(evaluator: Evaluator, relation: str, expected: list[str]) -> None:
    out = evaluator.phrase(NounPhrase("cups", CUPS, (RelationMod(relation, relation, PLATE),)))
    assert out.ids == expected
    if not expected:
        assert out.empty_reason == f"no cup is {relation}"


def test_a_relation_to_nothing_says_there_is_none(evaluator: Evaluator) -> None:
    bowl = NounPhrase("the blue bowl", Head("bowl", "noun"))
    out = evaluator.phrase(NounPhrase("cups", CUPS, (RelationMod("in the blue bowl", "in", bowl),)))
    assert out.ids == [] and out.empty_reason == "there is no blue bowl"
