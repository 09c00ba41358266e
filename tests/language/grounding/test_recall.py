"""Recall first: every failure the issue lists, and each kind of request people make.

These run on the household knowledge alone (WordNet switched off), so they hold on any
machine; the last ones check that WordNet, where installed, only adds to them.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from grounding_help import scene

from whichone.language.grounding import Grounder, Grounding, make_grounder
from whichone.language.wordnet import wordnet_installed
from whichone.scene import Scene

FIVE_DRINKS = scene("""
name: five-drinks
description: A Pepsi, a can of Fanta, a Red Bull, a bottle of water and a mug of coffee.
objects:
  - {id: pepsi-1, category: can, brand: pepsi, position: [-0.2, 0.4, 0.06], color: blue}
  - {id: fanta-1, category: can, brand: fanta, flavor: orange, position: [-0.1, 0.4, 0.06], color: orange}
  - {id: redbull-1, category: can, brand: red bull, position: [0.0, 0.4, 0.06], color: silver}
  - {id: water-1, category: bottle, contents: water, position: [0.1, 0.4, 0.1], material: plastic}
  - {id: coffee-1, category: mug, contents: coffee, position: [0.2, 0.4, 0.05], color: white}
""")
TABLE = scene("""
name: table
description: a kitchen table with a desk corner
objects:
  - {id: pepsi-1, category: can, brand: pepsi, position: [-0.4, 0.4, 0.06], color: blue}
  - {id: fanta-1, category: can, brand: fanta, flavor: orange, position: [-0.3, 0.4, 0.06], color: orange}
  - {id: redbull-1, category: can, brand: red bull, position: [-0.2, 0.4, 0.06], color: silver}
  - {id: water-1, category: bottle, contents: water, position: [-0.1, 0.4, 0.1], material: plastic}
  - {id: coffee-1, category: mug, contents: coffee, position: [0.0, 0.4, 0.05], color: red}
  - {id: apple-1, category: apple, position: [0.1, 0.4, 0.04], color: red}
  - {id: orange-1, category: orange, position: [0.15, 0.4, 0.04], color: orange}
  - {id: crisps-1, category: bag, contents: jalapeno crisps, position: [0.2, 0.4, 0.04]}
  - {id: tabasco-1, category: bottle, brand: tabasco, position: [0.25, 0.4, 0.06]}
  - {id: sponge-1, category: sponge, position: [0.3, 0.4, 0.02], color: yellow}
  - {id: napkin-1, category: napkin, position: [0.35, 0.4, 0.01], color: white}
  - {id: plate-1, category: plate, state: dirty, position: [0.4, 0.4, 0.01], color: white}
  - {id: plate-2, category: plate, state: clean, position: [0.45, 0.4, 0.01], color: white}
  - {id: sharpie-1, category: marker, brand: sharpie, position: [0.5, 0.4, 0.01], color: black}
  - {id: scissors-1, category: scissors, position: [0.55, 0.4, 0.01], color: red}
  - {id: notebook-1, category: notebook, position: [0.6, 0.4, 0.01], color: green}
""")
DRINKS = ("pepsi-1", "fanta-1", "redbull-1", "water-1", "coffee-1")


def fits(grounder: Grounder, request: str, on: Scene = TABLE) -> set[str]:
    return set(grounder.ground(request, on).candidates)


# -- the failures under "Why" ------------------------------------------------------------------


def test_caffeine_keeps_the_red_bull(grounder: Grounder) -> None:
    found = grounder.ground("something with caffeine in it", FIVE_DRINKS)
    assert set(found.candidates) == {"pepsi-1", "redbull-1", "coffee-1"}
    assert set(found.excluded) == {"fanta-1", "water-1"}
    reasons = {v.id: v.reason for v in found.verdicts}
    assert "not caffeinated" in reasons["water-1"] and "household" in reasons["water-1"]


def test_a_fizzy_drink_that_is_not_orange(grounder: Grounder) -> None:
    assert fits(grounder, "a fizzy drink that isn't orange", FIVE_DRINKS) == {"pepsi-1", "redbull-1"}


def test_thirsty_means_every_drink(grounder: Grounder) -> None:
    assert fits(grounder, "I'm thirsty", FIVE_DRINKS) == set(DRINKS)
    assert fits(grounder, "I'm thirsty") == set(DRINKS)  # not the apple, not the sponge


def test_a_cola_finds_the_pepsi(grounder: Grounder) -> None:
    assert fits(grounder, "a cola") == {"pepsi-1"}


def test_something_with_a_kick_finds_the_crisps_and_the_energy_drink(grounder: Grounder) -> None:
    found = fits(grounder, "something with a kick")
    assert {"crisps-1", "redbull-1", "tabasco-1"} <= found
    assert not found & {"water-1", "apple-1", "sponge-1", "notebook-1"}


def test_it_needs_to_be_cleaned(grounder: Grounder) -> None:
    found = grounder.ground("it needs to be cleaned, can you give it to me?", TABLE)
    assert found.candidates == ("plate-1",)
    reasons = {v.id: v.reason for v in found.verdicts}
    assert "not dirty" in reasons["plate-2"] and "plate-1" in reasons["sponge-1"]


# -- recall first ------------------------------------------------------------------------------


def test_every_object_has_a_verdict_with_a_reason(grounder: Grounder) -> None:
    found = grounder.ground("something sweet", TABLE)
    assert [v.id for v in found.verdicts] == [o.id for o in TABLE.objects]
    assert all(v.status in ("fits", "unsure", "excluded") and v.reason for v in found.verdicts)
    assert set(found.candidates) == {v.id for v in found.verdicts if v.status != "excluded"}
    assert found.verdicts[0].to_data()["status"] in ("fits", "unsure", "excluded")


def test_what_it_cannot_judge_stays_a_candidate_marked_unsure(grounder: Grounder) -> None:
    odd = scene("""
name: odd
description: two closed tins and an apple
objects:
  - {id: tin-1, category: tin, position: [0, 0.4, 0.05]}
  - {id: tin-2, category: tin, brand: zorblax, position: [0.1, 0.4, 0.05]}
  - {id: apple-1, category: apple, position: [0.2, 0.4, 0.04]}
""")
    found = grounder.ground("something with caffeine", odd)
    assert set(found.unsure) == {"tin-1", "tin-2"} and found.candidates == ("tin-1", "tin-2")
    assert found.excluded == ("apple-1",) and not found.confident
    assert all("could not tell" in v.reason for v in found.verdicts if v.status == "unsure")


def test_a_statement_it_cannot_read_never_becomes_nothing_fits(grounder: Grounder) -> None:
    found = grounder.ground("my zorblax is acting up again", TABLE)
    assert found.candidates == tuple(o.id for o in TABLE.objects) == found.unsure
    assert not found.confident


# -- the kinds of request -----------------------------------------------------------------------


@pytest.mark.parametrize(("request_text", "expected"), [
    ("a drink", set(DRINKS)),
    ("a soft drink", {"pepsi-1", "fanta-1", "redbull-1"}),
    ("a soda", {"pepsi-1", "fanta-1"}),
    ("a cola", {"pepsi-1"}),
    ("an energy drink", {"redbull-1"}),
    ("a hot sauce", {"tabasco-1"}),
    ("a marker", {"sharpie-1"}),
])
def test_category_at_any_level(grounder: Grounder, request_text: str, expected: set[str]) -> None:
    assert fits(grounder, request_text) == expected


@pytest.mark.parametrize(("request_text", "expected"), [
    ("the pepsi", {"pepsi-1"}),
    ("the red bull", {"redbull-1"}),
    ("bring me the Sharpie", {"sharpie-1"}),
])
def test_brand(grounder: Grounder, request_text: str, expected: set[str]) -> None:
    assert fits(grounder, request_text) == expected


def test_property(grounder: Grounder) -> None:
    assert fits(grounder, "something with caffeine") == {"pepsi-1", "redbull-1", "coffee-1"}
    assert {"crisps-1", "tabasco-1"} <= fits(grounder, "something spicy")
    assert "scissors-1" in fits(grounder, "something sharp")
    assert not fits(grounder, "something sharp") & {"apple-1", "water-1", "napkin-1"}
    assert fits(grounder, "a fizzy drink") == {"pepsi-1", "fanta-1", "redbull-1"}


@pytest.mark.parametrize(("request_text", "expected"), [
    ("I'm thirsty", set(DRINKS)),
    ("I need to write this down", {"sharpie-1"}),
    ("my hands are sticky", {"sponge-1", "napkin-1"}),
    ("I'm hungry", {"apple-1", "orange-1", "crisps-1", "tabasco-1"}),
])
def test_need(grounder: Grounder, request_text: str, expected: set[str]) -> None:
    assert fits(grounder, request_text) == expected


def test_negation(grounder: Grounder) -> None:
    assert fits(grounder, "a drink that doesn't come in a can") == {"water-1", "coffee-1"}
    not_red = fits(grounder, "not the red one")
    assert not not_red & {"coffee-1", "apple-1", "scissors-1"} and "pepsi-1" in not_red
    assert fits(grounder, "anything but the pepsi") == {o.id for o in TABLE.objects} - {"pepsi-1"}


def test_demonstratives_and_reference_back(grounder: Grounder) -> None:
    assert fits(grounder, "that soda") == {"pepsi-1", "fanta-1"}
    assert fits(grounder, "it needs to be cleaned, give it to me") == {"plate-1"}


def test_alternatives(grounder: Grounder) -> None:
    assert fits(grounder, "an apple or an orange") == {"apple-1", "orange-1"}  # the fruit, not the Fanta


def test_a_use(grounder: Grounder) -> None:
    assert fits(grounder, "something to cut paper with") == {"scissors-1"}
    assert fits(grounder, "something to wipe the table with") == {"sponge-1", "napkin-1"}


def test_attributes_combined(grounder: Grounder) -> None:
    assert fits(grounder, "the red drink") == {"coffee-1"}
    assert fits(grounder, "a blue soda") == {"pepsi-1"}
    assert fits(grounder, "a caffeinated drink that isn't in a can") == {"coffee-1"}


# -- with WordNet --------------------------------------------------------------------------------


@pytest.mark.skipif(not wordnet_installed(), reason="WordNet not installed: apt-get install -y wordnet-base")
def test_wordnet_only_adds_to_the_household_file(wordnet_cache: Path) -> None:
    rules = make_grounder("rules", cache=wordnet_cache)
    words: Grounding = make_grounder("rules", use_wordnet=False).ground("something sharp", TABLE)
    sharp = rules.ground("something sharp", TABLE)
    assert "scissors-1" in sharp.candidates and set(sharp.candidates) <= set(words.candidates)
    assert set(rules.ground("something with caffeine in it", FIVE_DRINKS).candidates) == {
        "pepsi-1", "redbull-1", "coffee-1"}
    assert set(rules.ground("I'm thirsty", FIVE_DRINKS).candidates) == set(DRINKS)


TWO_MUGS = scene("""
name: two-mugs
description: two mugs, one of them chipped, and a spoon
objects:
  - {id: mug-1, category: mug, position: [-0.2, 0.4, 0.05], color: white}
  - {id: mug-2, category: travel mug, position: [0.0, 0.4, 0.08], color: black}
  - {id: spoon-1, category: spoon, position: [0.2, 0.4, 0.01]}
""")


@pytest.mark.parametrize("request_text", ["a mug, but not the enamel one", "a mug but not the speckled one"])
def test_an_exception_that_would_leave_nothing_keeps_them_all(grounder: Grounder, request_text: str) -> None:
    """Nobody asks for "a mug but not the X one" meaning none of the mugs: the exception was
    misread (no mug here is said to be enamel), so recall first keeps both and the planner asks."""
    grounding = grounder.ground(request_text, TWO_MUGS)
    assert {"mug-1", "mug-2"} <= set(grounding.candidates)
    assert "spoon-1" not in grounding.candidates


def test_an_exception_that_picks_one_still_leaves_it_out(grounder: Grounder) -> None:
    assert fits(grounder, "a mug, but not the black one", TWO_MUGS) == {"mug-1"}


TRAY = scene("""
name: tray
description: a cup on a tray, another cup beside it
objects:
  - {id: tray-1, category: tray, position: [0.0, 0.4, 0.01]}
  - {id: cup-1, category: cup, position: [0.0, 0.4, 0.05], rests_on: tray-1}
  - {id: cup-2, category: cup, position: [0.3, 0.4, 0.05]}
""")


@pytest.mark.parametrize("where", ["on the table", "on the counter", "on the desk"])
def test_the_surface_everything_stands_on_leaves_nothing_out(grounder: Grounder, where: str) -> None:
    assert fits(grounder, f"a cup {where}", TRAY) == {"cup-1", "cup-2"}
    assert fits(grounder, f"is there a cup {where}?", TRAY) == {"cup-1", "cup-2"}


def test_a_surface_that_is_an_object_of_the_scene_still_places(grounder: Grounder) -> None:
    assert fits(grounder, "the cup on the tray", TRAY) == {"cup-1"}
