"""Household facts any shopper agrees with, each shown by a request that failed without it.

Made-up scenes, household knowledge alone (WordNet switched off): booze is what is
alcoholic, dairy is milk, cheese and cream (not oat milk), a syringe is sharp, a fever
wants a thermometer, thirsty plants want a watering can, a headlamp is a light.
"""

from __future__ import annotations

import pytest
from grounding_help import objects_scene as scene

from whichone.language.grounding import Grounder

FRIDGE = scene("""\
  - {id: lager, category: can, contents: beer, position: [0.0, 0.4, 0.06]}
  - {id: red, category: bottle, contents: wine, position: [0.1, 0.4, 0.1]}
  - {id: juice, category: carton, contents: orange juice, position: [0.2, 0.4, 0.1]}
  - {id: milk, category: jug, contents: milk, position: [0.3, 0.4, 0.1]}
  - {id: oat, category: carton, contents: oat milk, position: [0.4, 0.4, 0.1]}
  - {id: brie, category: cheese, position: [0.5, 0.4, 0.03]}
  - {id: cream, category: pot, contents: clotted cream, position: [0.6, 0.4, 0.04]}
""")


def test_booze_is_what_is_alcoholic(grounder: Grounder) -> None:
    assert set(grounder.ground("got any booze in there?", FRIDGE).candidates) == {"lager", "red"}


def test_dairy_is_milk_cheese_and_cream_not_oat_milk(grounder: Grounder) -> None:
    found = grounder.ground("anything dairy?", FRIDGE)
    assert set(found.candidates) == {"milk", "brie", "cream"}
    assert "oat" in found.excluded and "juice" in found.excluded


TROLLEY = scene("""\
  - {id: syringe, category: syringe, position: [0.0, 0.4, 0.01]}
  - {id: cotton, category: cotton balls, position: [0.1, 0.4, 0.02]}
  - {id: therm, category: thermometer, position: [0.2, 0.4, 0.01]}
  - {id: lamp, category: headlamp, position: [0.3, 0.4, 0.03]}
  - {id: can, category: watering can, position: [0.4, 0.4, 0.1]}
  - {id: water, category: glass, contents: water, position: [0.5, 0.4, 0.06]}
  - {id: mist, category: spray bottle, contents: water, position: [0.6, 0.4, 0.1]}
""")


def test_a_syringe_is_sharp(grounder: Grounder) -> None:
    assert "syringe" in grounder.ground("anything sharp here?", TROLLEY).candidates


def test_a_fever_wants_a_thermometer(grounder: Grounder) -> None:
    assert "therm" in grounder.ground("I think she's running a fever", TROLLEY).candidates


def test_thirsty_plants_want_watering_not_a_drink(grounder: Grounder) -> None:
    found = set(grounder.ground("my tomatoes look thirsty", TROLLEY).candidates)
    assert "can" in found and "water" not in found


def test_a_headlamp_is_a_light_to_see_by(grounder: Grounder) -> None:
    assert "lamp" in grounder.ground("it's too dark to see", TROLLEY).candidates


def test_a_spray_bottle_is_a_spray(grounder: Grounder) -> None:
    assert grounder.ground("one of the sprays", TROLLEY).candidates == ("mist",)


BATHROOM = scene("""\
  - {id: wipes, category: makeup remover wipes, position: [0.0, 0.4, 0.02]}
  - {id: tweezers, category: tweezers, position: [0.1, 0.4, 0.01]}
  - {id: cream, category: bottle, contents: sunscreen, position: [0.2, 0.4, 0.08]}
  - {id: comb, category: comb, position: [0.3, 0.4, 0.01]}
  - {id: remote, category: tv remote, position: [0.4, 0.4, 0.01]}
  - {id: napkin, category: napkin, position: [0.5, 0.4, 0.01]}
  - {id: hoover, category: handheld vacuum, position: [0.6, 0.4, 0.08]}
  - {id: apple, category: apple, position: [0.7, 0.4, 0.04]}
""")


@pytest.mark.parametrize(("request_", "wanted"), [
    ("I have to get my mascara off", "wipes"),
    ("there's a hair growing in my eyebrow", "tweezers"),
    ("my arms are getting burnt out here", "cream"),
    ("the telly is too loud", "remote"),
    ("I've spilled wine on my shirt", "napkin"),
    ("there's sand all over the floor", "hoover"),
])
def test_a_stated_need_finds_what_meets_it(grounder: Grounder, request_: str, wanted: str) -> None:
    found = grounder.ground(request_, BATHROOM)
    assert wanted in found.candidates and "apple" not in found.candidates


GARAGE = scene("""\
  - {id: pump, category: floor pump, position: [0.0, 0.4, 0.3]}
  - {id: levers, category: tyre lever, position: [0.1, 0.4, 0.01]}
  - {id: patches, category: tin, contents: puncture patches, position: [0.2, 0.4, 0.02]}
  - {id: tool, category: multi-tool, position: [0.3, 0.4, 0.01]}
  - {id: oil, category: bottle, contents: chain oil, position: [0.4, 0.4, 0.08]}
  - {id: rag, category: rag, position: [0.5, 0.4, 0.01]}
""")


def test_a_flat_tyre_wants_the_pump_the_levers_and_the_patches(grounder: Grounder) -> None:
    found = set(grounder.ground("the front tyre's gone flat", GARAGE).candidates)
    assert {"pump", "levers", "patches"} <= found and "rag" not in found


def test_a_bolt_wants_a_multi_tool(grounder: Grounder) -> None:
    assert "tool" in grounder.ground("something to loosen this bolt", GARAGE).candidates


def test_chain_oil_is_a_lubricant(grounder: Grounder) -> None:
    assert grounder.ground("a lubricant", GARAGE).candidates == ("oil",)


def test_energy_wants_an_energy_gel_or_bar_not_only_caffeine(grounder: Grounder) -> None:
    gym = scene("""\
  - {id: gel, category: packet, contents: energy gel, position: [0.0, 0.4, 0.01]}
  - {id: towel, category: towel, position: [0.2, 0.4, 0.02]}
""")
    found = grounder.ground("I need something for energy", gym)
    assert "gel" in found.candidates and "gel" not in found.unsure and "towel" not in found.candidates


def test_micellar_water_takes_makeup_off_and_a_dummy_is_a_pacifier(grounder: Grounder) -> None:
    table = scene("""\
  - {id: micellar, category: bottle, contents: micellar water, position: [0.0, 0.4, 0.08]}
  - {id: soother, category: pacifier, position: [0.2, 0.4, 0.01]}
  - {id: rattle, category: rattle, position: [0.4, 0.4, 0.02]}
""")
    assert "micellar" in grounder.ground("something to take my makeup off", table).candidates
    assert "micellar" not in grounder.ground("something to take my makeup off", table).unsure
    dummy = grounder.ground("the dummy", table)
    assert "soother" in dummy.candidates and "soother" not in dummy.unsure
