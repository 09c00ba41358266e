"""The object side for temperatures, smells and tastes: what knowledge decides without the
scene saying it (a box of plasters is neither hot nor cold; detergent smells; coffee is not
sweet), so fewer objects are left unsure and fewer questions are asked.

Scenes and requests are made up for the rule each test checks; each fails without it.
"""

from __future__ import annotations

import pytest
from grounding_help import objects_scene, status

from whichone.errors import InputError
from whichone.language.grounding import Grounder
from whichone.language.grounding.household import parse_household

FIRST_AID = objects_scene("""
  - {id: pack-1, category: cold pack, position: [-0.4, 0.4, 0.02]}
  - {id: tweezers-1, category: tweezers, position: [-0.3, 0.4, 0.01]}
  - {id: box-1, category: box, brand: band-aid, contents: bandages, position: [-0.2, 0.4, 0.03]}
  - {id: can-1, category: can, contents: cola, position: [0.0, 0.4, 0.06]}
  - {id: mug-1, category: mug, contents: coffee, position: [0.1, 0.4, 0.05]}
  - {id: kettle-1, category: kettle, position: [0.3, 0.4, 0.1]}
  - {id: scissors-1, category: scissors, position: [0.4, 0.4, 0.01]}
""")


@pytest.mark.parametrize("request_text", ["anything cold in here?", "something cold"])
def test_a_thing_that_is_neither_food_nor_drink_is_not_cold(grounder: Grounder, request_text: str) -> None:
    """'Cold' is the cold property, not 'not hot': tweezers and plasters are at room
    temperature, a hot drink is not cold, a can of cola may have come from the fridge."""
    judged = status(grounder.ground(request_text, FIRST_AID))
    assert judged["pack-1"] == "fits"
    assert judged["tweezers-1"] == judged["box-1"] == judged["scissors-1"] == "excluded"
    assert judged["mug-1"] == "excluded"
    assert judged["can-1"] == "unsure"


def test_a_thing_that_heats_may_be_hot_where_a_tool_is_not(grounder: Grounder) -> None:
    """A kettle may just have boiled; tweezers are hot only where the scene says so."""
    on = objects_scene("""
  - {id: mug-1, category: mug, contents: tea, position: [-0.3, 0.4, 0.05]}
  - {id: kettle-1, category: kettle, position: [-0.1, 0.4, 0.1]}
  - {id: tweezers-1, category: tweezers, position: [0.2, 0.4, 0.01]}
  - {id: pack-1, category: cold pack, position: [0.4, 0.4, 0.02]}
""")
    judged = status(grounder.ground("careful, which one is hot?", on))
    assert judged["mug-1"] == "fits"
    assert judged["kettle-1"] == "unsure"
    assert judged["tweezers-1"] == judged["pack-1"] == "excluded"


LAUNDRY = objects_scene("""
  - {id: jug-1, category: jug, contents: laundry detergent, position: [-0.3, 0.4, 0.1]}
  - {id: box-1, category: box, contents: dryer sheets, position: [-0.2, 0.4, 0.05]}
  - {id: brush-1, category: hairbrush, position: [0.0, 0.4, 0.02]}
  - {id: tweezers-1, category: tweezers, position: [0.1, 0.4, 0.01]}
  - {id: candle-1, category: candle, position: [0.2, 0.4, 0.05]}
  - {id: candle-2, category: candle, kind: unscented, position: [0.25, 0.4, 0.05]}
  - {id: banana-1, category: banana, position: [0.3, 0.4, 0.02]}
""")


def test_the_file_lists_what_is_fragrant(grounder: Grounder) -> None:
    """Detergent and dryer sheets smell; a hairbrush and tweezers, which the file knows,
    do not; a candle or a food may, so it stays; an unscented candle does not."""
    judged = status(grounder.ground("something fragrant", LAUNDRY))
    assert judged["jug-1"] == judged["box-1"] == "fits"
    assert judged["brush-1"] == judged["tweezers-1"] == "excluded"
    assert judged["candle-1"] == judged["banana-1"] == "unsure"
    assert judged["candle-2"] == "excluded"


def test_spirits_and_beer_are_not_sweet(grounder: Grounder) -> None:
    """Gin and beer are not sweet; a liqueur is. Coffee and tea may be sweetened, so they
    stay for the scene to say."""
    on = objects_scene("""
  - {id: mug-1, category: mug, contents: coffee, position: [-0.3, 0.4, 0.05]}
  - {id: bottle-1, category: bottle, brand: tanqueray, contents: gin, position: [0.0, 0.4, 0.15]}
  - {id: bottle-2, category: bottle, contents: beer, position: [0.1, 0.4, 0.12]}
  - {id: bottle-3, category: bottle, contents: liqueur, position: [0.2, 0.4, 0.12]}
""")
    judged = status(grounder.ground("something sweet", on))
    assert judged["bottle-1"] == judged["bottle-2"] == "excluded"
    assert judged["bottle-3"] == "fits"
    assert judged["mug-1"] == "unsure"


def test_a_protein_shake_is_a_drink_and_ice_is_not(grounder: Grounder) -> None:
    on = objects_scene("""
  - {id: shaker-1, category: shaker bottle, contents: protein shake, position: [-0.2, 0.4, 0.1]}
  - {id: bucket-1, category: ice bucket, contents: ice, position: [0.2, 0.4, 0.1]}
""")
    judged = status(grounder.ground("I could use a drink", on))
    assert judged == {"shaker-1": "fits", "bucket-1": "excluded"}


def test_a_property_may_have_only_kinds_the_file_defines() -> None:
    with pytest.raises(InputError, match="may_have"):
        parse_household("""
version: 1
properties:
  hot: {noun: hot, ambient: true, may_have: [heater], source: general}
things:
  drink: {source: general}
""", "<test>")


ART_BOX = objects_scene("""
  - {id: box-1, category: box, brand: crayola, contents: crayons, position: [-0.3, 0.4, 0.03]}
  - {id: box-2, category: box, brand: faber-castell, contents: pencils, position: [-0.1, 0.4, 0.03]}
  - {id: bottle-1, category: bottle, brand: san pellegrino, contents: soda water, position: [0.1, 0.4, 0.1]}
  - {id: bottle-2, category: bottle, brand: evian, contents: water, position: [0.3, 0.4, 0.12]}
""")


@pytest.mark.parametrize(("request_text", "meant"), [
    ("pass the Crayolas", "box-1"),
    ("hand me the Faber-Castells", "box-2"),
    ("toss me the Pellegrino", "bottle-1"),
])
def test_a_brand_said_in_the_plural_or_without_its_lead_word_names_its_thing(
        grounder: Grounder, request_text: str, meant: str) -> None:
    judged = status(grounder.ground(request_text, ART_BOX))
    assert judged[meant] == "fits"
    assert all(s == "excluded" for i, s in judged.items() if i != meant)
