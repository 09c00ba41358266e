"""The object side of grounding: what an object is, where WordNet or the household file
must be read with care. Each scene and request is made up for the rule it checks, and
every test fails without that rule."""

from __future__ import annotations

import pytest
from grounding_help import objects_scene, status

from whichone.language.grounding import Grounder

SHELF = objects_scene("""
  - {id: tube-1, category: nappy cream, brand: sudocrem, position: [0.0, 0.3, 0.02]}
  - {id: cream-1, category: face cream, brand: olay, position: [0.1, 0.3, 0.02]}
  - {id: yoghurt-1, category: yoghurt, position: [0.2, 0.3, 0.03]}
  - {id: biscuit-1, category: biscuit, position: [0.3, 0.3, 0.01]}
""")


def test_a_compound_is_judged_by_its_modifiers_domain(wordnet_grounder: Grounder) -> None:
    """A 'nappy cream' is the cream of things put on skin, not the cream of milk: WordNet
    lacks the compound, and its modifier (a nappy, a thing) picks the head's sense; the
    bare head 'cream' alone no longer makes it food."""
    judged = status(wordnet_grounder.ground("something to eat", SHELF))
    assert judged["tube-1"] == "excluded"
    assert judged["yoghurt-1"] == "fits" and judged["biscuit-1"] == "fits"


DRINKS = objects_scene("""
  - {id: can-1, category: can, brand: pepsi, product: pepsi zero sugar, contents: cola, position: [0, 0.3, 0]}
  - {id: can-2, category: can, brand: fanta, contents: orange soda, position: [0.1, 0.3, 0.06]}
  - {id: bottle-1, category: bottle, brand: schweppes, kind: no sugar, contents: cola, position: [0.2, 0.3, 0]}
  - {id: bottle-2, category: bottle, brand: tango, kind: sugarless, contents: soda, position: [0.3, 0.3, 0.1]}
""")


@pytest.mark.parametrize("request_text", ["a soda without sugar", "a drink that isn't sweet"])
def test_zero_sugar_products_are_not_sweet(grounder: Grounder, request_text: str) -> None:
    """'Zero sugar', 'no sugar' and 'sugarless' in a product or kind say what a sugar-free
    one says: the cola is sweet, that product of it is not."""
    judged = status(grounder.ground(request_text, DRINKS))
    assert judged["can-2"] == "excluded"
    assert {judged[i] for i in ("can-1", "bottle-1", "bottle-2")} == {"fits"}


GYM = objects_scene("""
  - {id: jar-1, category: jar, contents: sauerkraut, position: [0.0, 0.3, 0.1]}
  - {id: tin-1, category: tin, contents: sardines, position: [0.1, 0.3, 0.04]}
  - {id: band-1, category: resistance band, position: [0.2, 0.3, 0.01]}
""")


def test_a_brand_wordnet_lacks_is_no_food_of_another_kind(wordnet_grounder: Grounder) -> None:
    """WordNet has no 'Pepto-Bismol'; the household file says it is a stomach medicine,
    and WordNet says sauerkraut and sardines (foods) are no medicine: they are left out,
    not left unsure. A thing WordNet files apart from foods (a band) is not judged."""
    judged = status(wordnet_grounder.ground("is there any pepto-bismol?", GYM))
    assert judged["jar-1"] == "excluded" and judged["tin-1"] == "excluded"
    assert judged["band-1"] == "unsure"


def test_a_food_wordnet_lacks_leaves_out_what_is_no_food(wordnet_grounder: Grounder) -> None:
    """WordNet has no 'decaf coffee'; it is coffee, so a coffee maker (a thing) is none."""
    on = objects_scene("""
  - {id: maker-1, category: coffee maker, position: [0.0, 0.3, 0.2]}
  - {id: jar-1, category: jar, contents: instant coffee, position: [0.1, 0.3, 0.1]}
""")
    judged = status(wordnet_grounder.ground("any decaf coffee?", on))
    assert judged["maker-1"] == "excluded"
    assert judged["jar-1"] != "excluded"


LAUNDRY = objects_scene("""
  - {id: hat-1, category: hat, position: [0.0, 0.3, 0.05]}
  - {id: socks-1, category: socks, position: [0.1, 0.3, 0.01]}
  - {id: stick-1, category: usb stick, position: [0.2, 0.3, 0.01]}
  - {id: glass-1, category: hourglass, position: [0.3, 0.3, 0.1]}
""")


def test_reasons_take_the_article_english_does(grounder: Grounder) -> None:
    """A plural takes no article ('a hat is not socks', not 'a socks'), nor a count of one
    ('socks: socks-1', not '1 socks'); 'a USB stick' and 'an hourglass' go by the sound."""
    found = grounder.ground("the socks", LAUNDRY)
    reasons = {v.id: v.reason for v in found.verdicts}
    assert reasons["hat-1"] == "a hat is not socks"
    assert reasons["stick-1"] == "a usb stick is not socks"
    assert reasons["glass-1"] == "an hourglass is not socks"
    assert not any(r.startswith("1 socks") for r in reasons.values())
