"""What the grounder knows about words: category matches, object words, concepts, kinds."""

from __future__ import annotations

from pathlib import Path

import pytest

from whichone.language.grounding.concepts import CONCEPTS
from whichone.language.grounding.knowledge import Knowledge, Verdict, key_forms, same_category
from whichone.language.wordnet import wordnet_installed
from whichone.scene import Scene, SceneObject

INSTALLED = wordnet_installed()



@pytest.fixture
def with_wordnet(wordnet_cache: Path) -> Knowledge:
    if not INSTALLED:
        pytest.skip("WordNet not installed: apt-get install -y wordnet-base; pip install nltk")
    knowledge = Knowledge(cache=wordnet_cache)
    assert knowledge.missing() is None
    return knowledge


def thing(category: str, object_id: str = "x-1", **attributes: str) -> SceneObject:
    return SceneObject(object_id, category, (0.0, 0.4, 0.02), attributes=attributes)


@pytest.mark.parametrize(
    ("said", "category", "same"),
    [
        ("plums", "plum", True), ("grapes", "grapes", True), ("grape", "grapes", True),
        ("Chocolate-Bars", "chocolate bar", True), ("coke", "cola", True),
        ("utility knife", "box cutter", True),
        ("car", "toy car", True), ("cutter", "box cutter", True), ("glasses", "glass", True),
        ("plum", "apple", False), ("toy", "toy car", False), ("bar chocolate", "chocolate bar", False),
    ],
)  # fmt: skip
def test_same_category(said: str, category: str, same: bool) -> None:
    assert same_category(said, category) is same


def test_key_forms() -> None:
    assert key_forms("Box Cutters") == {"box cutters", "box cutter"}
    assert key_forms("") == frozenset()


def test_words_of_reads_contents_and_packages() -> None:
    knowledge = Knowledge(use_wordnet=False)
    cola_can = knowledge.words_of(thing("cola can"))
    assert cola_can.contents == ("cola",) and "can" in cola_can.packages
    can_of = knowledge.words_of(thing("can of lemonade"))
    assert can_of.contents == ("lemonade",) and "can" in can_of.packages
    attributed = knowledge.words_of(thing("cup", contents="coffee", color="white"))
    assert attributed.contents == ("coffee",) and "white" in attributed.markers
    mug = thing("coffee mug", "mug-1")
    coffee = SceneObject("coffee-1", "coffee", (0.0, 0.4, 0.02), inside="mug-1")
    holding = Scene("s", "", (mug, coffee))
    assert knowledge.words_of(mug, holding).contents == ()  # its coffee is an object of its own
    assert knowledge.words_of(mug).contents == ("coffee",)


def test_word_list_concepts_without_wordnet() -> None:
    knowledge = Knowledge(use_wordnet=False)
    edible = CONCEPTS["edible"]
    assert knowledge.in_concept(thing("apple"), edible) == Verdict(True, "household")
    assert knowledge.in_concept(thing("grapes"), edible).value is True
    assert knowledge.in_concept(thing("box cutter"), edible) == Verdict(False, "household")  # a tool
    assert knowledge.in_concept(thing("water"), edible).value is False
    assert knowledge.in_concept(thing("stapler"), edible) == Verdict(False, "household")
    assert knowledge.in_concept(thing("strudel"), edible) == Verdict.unknown()  # needs WordNet
    caffeinated = CONCEPTS["caffeinated"]
    assert knowledge.in_concept(thing("coffee"), caffeinated).value is True
    assert knowledge.in_concept(thing("coffee", kind="decaf"), caffeinated).value is False
    assert knowledge.in_concept(thing("herbal tea"), caffeinated).value is False
    canned = CONCEPTS["canned"]
    assert knowledge.in_concept(thing("cola", container="can"), canned).value is True
    assert knowledge.in_concept(thing("cola can"), canned).value is True
    assert knowledge.in_concept(thing("cola", container="bottle"), canned).value is False
    drinkable = CONCEPTS["drinkable"]
    assert knowledge.in_concept(thing("water bottle"), drinkable).value is True  # through its contents
    assert knowledge.in_concept(thing("chocolate bar"), drinkable).value is False
    assert knowledge.missing() == "WordNet is switched off"


def test_missing_wordnet_folder_is_reported(tmp_path: Path) -> None:
    knowledge = Knowledge(tmp_path / "none", tmp_path / "cache")
    message = knowledge.missing()
    assert message is not None and "apt-get install" in message
    assert knowledge.knows_word("banana") is True  # the word list
    assert knowledge.knows_word("strudel") is None  # not in the lists, and no WordNet to ask
    assert knowledge.domain_sense("plum") is None


def test_wordnet_senses_are_filtered(with_wordnet: Knowledge) -> None:
    plum = with_wordnet.domain_sense("plum")
    assert plum is not None and plum.lexname == "noun.food"  # not the tree
    cup = with_wordnet.domain_sense("cup")
    assert cup is not None and cup.lexname == "noun.artifact"  # not the punch
    edible = CONCEPTS["edible"]
    assert with_wordnet.in_concept(thing("toothbrush"), edible).value is False
    assert with_wordnet.in_concept(thing("doorstop"), edible) == Verdict(False, "wordnet")
    assert with_wordnet.in_concept(thing("cup"), edible).value is False
    assert with_wordnet.in_concept(thing("strudel"), edible) == Verdict(True, "wordnet")
    assert with_wordnet.in_concept(thing("lemonade"), edible).value is False  # a beverage
    assert with_wordnet.in_concept(thing("espresso"), CONCEPTS["caffeinated"]).value is True
    assert with_wordnet.in_concept(thing("fountain pen"), CONCEPTS["writing"]).value is True
    assert with_wordnet.in_concept(thing("ballpen"), CONCEPTS["writing"]) == Verdict(True, "wordnet")
    assert with_wordnet.knows_word("eraser") is True and with_wordnet.knows_word("flurb") is False


def test_kinds_by_wordnet(with_wordnet: Knowledge) -> None:
    assert with_wordnet.kind_of(thing("bowl"), "container").value is True
    assert with_wordnet.kind_of(thing("screwdriver"), "tool").value is True
    assert with_wordnet.kind_of(thing("apple"), "tool").value is False
    assert with_wordnet.kind_of(thing("apple"), "flurb") == Verdict.unknown()


def test_a_negated_value_denies_its_state_and_names_nothing() -> None:
    """One rule for every judge: 'not dirty' denies dirty; a plain value denies nothing."""
    from whichone.language.grounding.object_words import affirmed, denied_value

    assert denied_value("Not Dirty") == "dirty"
    assert denied_value("nothing") is None and denied_value("dirty") is None
    assert affirmed(["not empty", "red", "knotted"]) == ["red", "knotted"]
