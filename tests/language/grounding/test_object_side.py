"""The object side of grounding: how each object is judged fits / unsure / excluded.

Each scene and request here is made up for the rule it checks; every test fails without
the rule it names.
"""

from __future__ import annotations

import pytest
from grounding_help import scene, status

from whichone.language.grounding import Grounder
from whichone.scene import Scene


def judged(grounder: Grounder, request: str, on: Scene) -> dict[str, str]:
    """Each object's standing for `request`."""
    return status(grounder.ground(request, on))


MEDICINE = scene("""
name: medicine
description: a bottle of Advil, a Nurofen box and a white mug and a blue mug
objects:
  - {id: advil-1, category: bottle, brand: advil, contents: ibuprofen, position: [-0.2, 0.4, 0.06]}
  - {id: nurofen-1, category: box, brand: nurofen, contents: ibuprofen tablets, position: [-0.1, 0.4, 0.03]}
  - {id: mug-1, category: mug, color: white, state: clean, position: [0.1, 0.4, 0.05]}
  - {id: mug-2, category: mug, color: blue, state: dirty, position: [0.2, 0.4, 0.05]}
""")


@pytest.mark.parametrize("request_text", ["a clean mug, but not the white one",
                                          "a clean mug other than the white one"])
def test_an_exception_by_a_stated_value_may_leave_nothing(grounder: Grounder, request_text: str) -> None:
    """The only clean mug is the white one: 'not the white one' asks for none of them, so
    nothing fits; keeping the white mug would hand over what the person ruled out."""
    assert grounder.ground(request_text, MEDICINE).candidates == ()


def test_an_exception_by_a_brand_may_leave_nothing(wordnet_grounder: Grounder) -> None:
    on = scene("""
name: one-brand
description: a bottle of Advil and a pencil
objects:
  - {id: advil-1, category: bottle, brand: advil, contents: ibuprofen, position: [-0.2, 0.4, 0.06]}
  - {id: pencil-1, category: pencil, position: [0.2, 0.4, 0.01]}
""")
    assert wordnet_grounder.ground("any ibuprofen other than the Advil?", on).candidates == ()


TEA_AND_LAB = scene("""
name: tea-and-lab
description: a tea tray beside a lab bench, with a few baked things and a tackle tub
objects:
  - {id: box-1, category: box, brand: twinings, contents: rooibos tea bags, position: [-0.5, 0.4, 0.05]}
  - {id: box-2, category: box, brand: twinings, contents: earl grey tea bags, position: [-0.4, 0.4, 0.05]}
  - {id: beaker-1, category: beaker, contents: water, position: [-0.3, 0.4, 0.06]}
  - {id: tube-1, category: test tube, position: [-0.2, 0.4, 0.06]}
  - {id: mug-1, category: mug, position: [-0.1, 0.4, 0.05]}
  - {id: danish-1, category: danish, position: [0.0, 0.4, 0.02]}
  - {id: scone-1, category: scone, position: [0.1, 0.4, 0.02]}
  - {id: banana-1, category: banana, position: [0.2, 0.4, 0.02]}
  - {id: tub-1, category: tub, contents: mealworms, position: [0.3, 0.4, 0.04]}
  - {id: kinder-1, category: wrapper, brand: kinder, position: [0.4, 0.4, 0.01]}
  - {id: onesie-1, category: onesie, color: white, position: [0.5, 0.4, 0.01]}
""")


def test_what_a_package_holds_speaks_over_its_makers_usual_kind(grounder: Grounder) -> None:
    """Twinings makes tea (with caffeine); its box of rooibos tea bags holds herbal tea."""
    got = judged(grounder, "a tea without caffeine", TEA_AND_LAB)
    assert got["box-1"] == "fits" and got["box-2"] == "excluded"


def test_lab_glassware_is_glassware(grounder: Grounder) -> None:
    got = judged(grounder, "a piece of glassware", TEA_AND_LAB)
    assert got["beaker-1"] == got["tube-1"] == "fits"
    assert got["danish-1"] == got["tub-1"] == "excluded"


def test_a_pastry_is_any_of_the_bakery_pastries(grounder: Grounder) -> None:
    got = judged(grounder, "a pastry, please", TEA_AND_LAB)
    assert got["danish-1"] == got["scone-1"] == "fits"
    assert got["banana-1"] == "excluded"


def test_live_bait_is_bait(grounder: Grounder) -> None:
    got = judged(grounder, "hand me the bait", TEA_AND_LAB)
    assert got["tub-1"] == "fits" and got["banana-1"] == "excluded"


def test_a_kinder_is_a_chocolate_bar(grounder: Grounder) -> None:
    assert judged(grounder, "a chocolate bar", TEA_AND_LAB)["kinder-1"] == "fits"


def test_clothing_is_no_food(grounder: Grounder) -> None:
    """A onesie is clothing, known to be no food: left out with that reason, not unsure."""
    grounding = grounder.ground("something to eat", TEA_AND_LAB)
    verdict = next(v for v in grounding.verdicts if v.id == "onesie-1")
    assert verdict.status == "excluded" and "household" in verdict.reason
    assert judged(grounder, "clothes that aren't black", TEA_AND_LAB)["onesie-1"] == "fits"


PICNIC = scene("""
name: picnic
description: a picnic basket, a cooler, a bowl of lime wedges, a mug of coffee, a slice of cake, a
  deodorant, tweezers, a face wash, a paper towel and a hand vacuum
objects:
  - {id: basket-1, category: basket, position: [-0.5, 0.4, 0.1]}
  - {id: bowl-1, category: bowl, contents: lime wedges, position: [-0.3, 0.4, 0.04]}
  - {id: mug-1, category: mug, contents: coffee, position: [-0.2, 0.4, 0.05]}
  - {id: cake-1, category: cake, position: [-0.1, 0.4, 0.03]}
  - {id: deo-1, category: deodorant, position: [0.0, 0.4, 0.06]}
  - {id: tweezers-1, category: tweezers, position: [0.1, 0.4, 0.01]}
  - {id: wash-1, category: face wash, position: [0.2, 0.4, 0.06]}
  - {id: towel-1, category: paper towel, position: [0.3, 0.4, 0.06]}
  - {id: vacuum-1, category: hand vacuum, position: [0.4, 0.4, 0.08]}
""")


def test_a_thing_the_file_lacks_is_judged_by_the_nearest_kind_above_it(wordnet_grounder: Grounder) -> None:
    """The household file does not list baskets; WordNet puts a basket under container, and
    the file says a container cleans nothing and is no food: left out, with the reason."""
    grounding = wordnet_grounder.ground("something to clean up with", PICNIC)
    basket = next(v for v in grounding.verdicts if v.id == "basket-1")
    assert basket.status == "excluded" and "wordnet" in basket.reason
    assert {v.id: v.status for v in wordnet_grounder.ground("something to eat", PICNIC).verdicts}[
        "basket-1"] == "excluded"


def test_toiletries_clean_only_when_they_are_cleansers(grounder: Grounder) -> None:
    got = judged(grounder, "something to clean up with", PICNIC)
    assert got["deo-1"] == got["tweezers-1"] == "excluded"
    assert got["wash-1"] == got["towel-1"] == got["vacuum-1"] == "fits"


def test_a_portion_is_what_it_is_cut_from(grounder: Grounder) -> None:
    """Lime wedges are lime, and lime is sour: a bowl of them is known, not unsure."""
    assert judged(grounder, "something sour", PICNIC)["bowl-1"] == "fits"


SPOONS = scene("""
name: spoons
description: a wooden spoon, a wood spatula and a metal spoon
objects:
  - {id: spoon-1, category: spoon, material: wooden, position: [-0.2, 0.4, 0.01]}
  - {id: spatula-1, category: spatula, material: wood, position: [0.0, 0.4, 0.01]}
  - {id: spoon-2, category: spoon, material: metal, position: [0.2, 0.4, 0.01]}
""")


@pytest.mark.parametrize(("request_text", "expected"), [
    ("the wood spoon", ("spoon-1",)), ("the wooden spatula", ("spatula-1",)),
])
def test_a_material_said_as_noun_or_adjective_is_one_material(grounder: Grounder, request_text: str,
                                                               expected: tuple[str, ...]) -> None:
    assert grounder.ground(request_text, SPOONS).candidates == expected


WORKBENCH = scene("""
name: workbench
description: a Stanley tape measure, a utility knife, a hair straightener and a jar of moisturizer
objects:
  - {id: tape-1, category: tape measure, brand: stanley, position: [-0.3, 0.4, 0.03]}
  - {id: knife-1, category: utility knife, position: [-0.1, 0.4, 0.01]}
  - {id: straightener-1, category: hair straightener, position: [0.1, 0.4, 0.02]}
  - {id: jar-1, category: jar, contents: moisturizer, position: [0.3, 0.4, 0.05]}
""")


def test_a_makers_name_gives_way_to_what_the_thing_is(grounder: Grounder) -> None:
    """Stanley makes knives and tape measures: a Stanley tape measure is a tape measure,
    not sharp."""
    got = judged(grounder, "something sharp", WORKBENCH)
    assert got["tape-1"] == "excluded" and got["knife-1"] == "fits"


def test_a_closed_property_rules_out_what_wordnet_files_under_a_known_kind(wordnet_grounder: Grounder) -> None:
    """The file lists what moisturises; a hair straightener, unknown to it, is to WordNet a
    kind of thing the file knows, and that kind is not among them."""
    got = judged(wordnet_grounder, "something moisturizing", WORKBENCH)
    assert got["straightener-1"] == "excluded" and got["jar-1"] == "fits"


SNACKS = scene("""
name: snacks
description: a bag of crisps, an apple, some bread, a chocolate bar, toothpaste, gum and a pen
objects:
  - {id: bag-1, category: bag, contents: crisps, position: [-0.4, 0.4, 0.05]}
  - {id: apple-1, category: apple, position: [-0.3, 0.4, 0.04]}
  - {id: bread-1, category: bread, position: [-0.2, 0.4, 0.02]}
  - {id: bar-1, category: chocolate bar, position: [-0.1, 0.4, 0.01]}
  - {id: tube-1, category: toothpaste, position: [0.0, 0.4, 0.02]}
  - {id: gum-1, category: pack, contents: gum, position: [0.1, 0.4, 0.01]}
  - {id: pen-1, category: pen, position: [0.2, 0.4, 0.01]}
  - {id: bowl-1, category: bowl, brand: "m&m's", contents: "m&m's", position: [0.3, 0.4, 0.04]}
""")


def test_crunchy_chewy_chocolatey_and_minty_are_properties(grounder: Grounder) -> None:
    """Words for how food is to eat or what it tastes of: knowledge says which have it, and
    what is no food (or, for the closed lists, not listed) is left out with a reason."""
    crunchy = judged(grounder, "something crunchy", SNACKS)
    assert crunchy["bag-1"] == crunchy["apple-1"] == "fits" and crunchy["pen-1"] == "excluded"
    chocolatey = judged(grounder, "something chocolatey", SNACKS)
    assert chocolatey["bar-1"] == chocolatey["bowl-1"] == "fits"
    assert chocolatey["pen-1"] == "excluded" and chocolatey["apple-1"] == "unsure"  # a food not listed
    minty = judged(grounder, "something minty", SNACKS)
    assert minty["tube-1"] == minty["gum-1"] == "fits" and minty["bread-1"] == minty["pen-1"] == "excluded"
    biscuits = scene("""
name: biscuits
description: a chocolate chip cookie, a packet of Oreo biscuits and a stapler
objects:
  - {id: cookie-1, category: chocolate chip cookie, position: [-0.2, 0.4, 0.01]}
  - {id: pack-1, category: biscuits, brand: oreo, position: [0.0, 0.4, 0.02]}
  - {id: stapler-1, category: stapler, position: [0.2, 0.4, 0.03]}
""")
    chocolatey = judged(grounder, "something chocolatey", biscuits)  # a chocolate chip cookie is chocolatey
    assert chocolatey == {"cookie-1": "fits", "pack-1": "unsure", "stapler-1": "excluded"}
    assert judged(grounder, "something chewy", SNACKS)["gum-1"] == "fits"


def test_a_brand_that_gives_way_still_names_its_thing(grounder: Grounder) -> None:
    """The Stanley tape measure is no knife, but it is still 'the Stanley'."""
    assert grounder.ground("the Stanley", WORKBENCH).candidates == ("tape-1",)
    on = scene("""
name: notes
description: a pad of Post-it notes and a pen
objects:
  - {id: notes-1, category: sticky notes, brand: post-it, position: [-0.2, 0.4, 0.01]}
  - {id: pen-1, category: pen, position: [0.2, 0.4, 0.01]}
""")
    assert grounder.ground("toss me the Post-its", on).candidates == ("notes-1",)


def test_the_reason_says_fits_only_of_what_fits(grounder: Grounder) -> None:
    """Unsure objects stay candidates, but the reason does not call them crunchy."""
    found = grounder.ground("something crunchy", scene("""
name: crunch
description: a bag of crisps, a banana and a yoghurt
objects:
  - {id: bag-1, category: bag, contents: crisps, position: [-0.2, 0.4, 0.05]}
  - {id: banana-1, category: banana, position: [0.0, 0.4, 0.02]}
  - {id: pot-1, category: yoghurt, position: [0.2, 0.4, 0.04]}
"""))
    assert set(found.candidates) == {"bag-1", "banana-1", "pot-1"}
    steps = found.reason.split("; ")
    assert steps[0] == "bag is crunchy" and "could not tell whether banana and yoghurt are crunchy" in steps
