"""Recall first, round 4 of the tuning: classes of error that left the target out.

Each test states the grounding expected of a request any household would make: which
objects fit, which stay unsure, and that what is left out is left out for a reason from
knowledge. The scenes are written here, not taken from a benchmark.
"""

from __future__ import annotations

import pytest
from grounding_help import kept, scene, status

from whichone.errors import InputError
from whichone.language.grounding import Grounder
from whichone.language.grounding.household import parse_household

DESK = scene("""
name: desk
description: a desk
objects:
  - {id: laptop-1, category: laptop, position: [0.0, 0.45, 0.01]}
  - {id: note-1, category: sticky note, rests_on: laptop-1, position: [0.05, 0.47, 0.03], color: blue}
  - {id: mug-1, category: mug, contents: coffee, position: [0.27, 0.42, 0.05]}
  - {id: pen-1, category: pen, position: [-0.45, 0.1, 0.01], color: black}
  - {id: pen-2, category: pen, position: [-0.40, 0.1, 0.01], color: white}
  - {id: pen-3, category: pen, position: [-0.35, 0.1, 0.01], color: red}
  - {id: mouse-1, category: mouse, brand: logitech, position: [0.3, 0.2, 0.02]}
""")


def test_next_to_is_beside_not_on_top(grounder: Grounder) -> None:
    """What rests on the laptop is on it: 'next to the laptop' is the mug beside it."""
    found = grounder.ground("the one next to the laptop", DESK)
    assert "mug-1" in kept(found)
    assert status(found)["note-1"] == "excluded"


def test_neither_nor_negates_both(grounder: Grounder) -> None:
    found = grounder.ground("a pen that's neither black nor white", DESK)
    assert kept(found) == {"pen-3"}


def test_a_verb_that_moves_the_thing_to_the_speaker_is_a_lead_in(grounder: Grounder) -> None:
    found = grounder.ground("can you slide the logitech over to me?", DESK)
    assert kept(found) == {"mouse-1"}


DRINKS = scene("""
name: drinks
description: drinks
objects:
  - {id: coke-1, category: can, brand: coca-cola, contents: cola, position: [-0.4, 0.3, 0.06]}
  - {id: diet-1, category: can, brand: diet coke, contents: cola, position: [-0.3, 0.3, 0.06]}
  - {id: fizzy-1, category: bottle, brand: san pellegrino, contents: sparkling water,
     position: [-0.2, 0.3, 0.1]}
  - {id: oj-1, category: carton, contents: orange juice, position: [-0.1, 0.3, 0.1]}
  - {id: tea-1, category: mug, contents: tea with honey, state: cold, position: [0.0, 0.3, 0.05]}
  - {id: water-1, category: bottle, contents: water, state: chilled, position: [0.1, 0.3, 0.1]}
  - {id: wine-1, category: bottle, contents: red wine, position: [0.2, 0.3, 0.15]}
  - {id: glass-1, category: wine glass, contents: red wine, position: [0.3, 0.3, 0.08]}
  - {id: glass-2, category: glass, contents: water, position: [0.4, 0.3, 0.06]}
  - {id: pack-1, category: pack, brand: oreo, contents: cookies, position: [0.5, 0.3, 0.03]}
""")


def test_the_brand_speaks_before_the_contents(grounder: Grounder) -> None:
    """A can of cola branded Diet Coke is a diet cola: no sugar, although cola is sweet."""
    found = grounder.ground("a fizzy drink with no sugar in it", DRINKS)
    assert kept(found) == {"diet-1", "fizzy-1"}
    assert status(found)["coke-1"] == "excluded"


def test_what_a_drink_is_comes_before_with(grounder: Grounder) -> None:
    """'tea with honey' is tea, a drink; not honey."""
    found = grounder.ground("a drink, but not the water", DRINKS)
    assert "tea-1" in kept(found)


def test_chilled_is_cold_and_a_negated_effect_is_a_property(grounder: Grounder) -> None:
    """'won't keep me up' is not caffeinated; 'state: chilled' is cold."""
    found = grounder.ground("something cold to drink that won't keep me up tonight", DRINKS)
    assert kept(found) == {"water-1"}
    assert status(found)["tea-1"] == "excluded"


def test_a_glass_of_red_is_the_wine_glass(grounder: Grounder) -> None:
    found = grounder.ground("can you hand me that glass of red", DRINKS)
    assert kept(found) == {"glass-1"}


def test_left_after_the_noun_means_remaining(grounder: Grounder) -> None:
    found = grounder.ground("are there any oreos left?", DRINKS)
    assert kept(found) == {"pack-1"}


SHED = scene("""
name: shed
description: a potting bench on a tray
objects:
  - {id: pot-1, category: flower pot, material: terracotta, state: empty, position: [-0.1, 0.3, 0.05]}
  - {id: pot-2, category: flower pot, material: plastic, position: [0.0, 0.3, 0.05]}
  - {id: can-1, category: watering can, contents: water, position: [0.2, 0.3, 0.1]}
  - {id: bottle-1, category: pill bottle, contents: ibuprofen, position: [0.3, 0.3, 0.05]}
  - {id: box-1, category: box, contents: decongestant, position: [0.35, 0.3, 0.03]}
  - {id: twine-1, category: twine, position: [0.4, 0.1, 0.03]}
""")


def test_a_material_is_known_by_its_kinds(grounder: Grounder) -> None:
    """Terracotta is clay: 'made of clay' finds it, and the plastic pot is left out."""
    found = grounder.ground("anything made of clay?", SHED)
    assert kept(found) == {"pot-1"}


def test_on_a_surface_the_scene_does_not_list_leaves_none_out(grounder: Grounder) -> None:
    """'on the tray' where no tray is listed: the tray they all stand on."""
    found = grounder.ground("is there any medicine on the tray?", SHED)
    assert status(found) == {  # without WordNet a flower pot is unknown
        "pot-1": "unsure", "pot-2": "unsure", "can-1": "excluded", "bottle-1": "unsure", "box-1": "unsure",
        "twine-1": "excluded"}


NURSERY = scene("""
name: nursery
description: a changing table
objects:
  - {id: rattle-1, category: rattle, texture: soft, position: [0.3, 0.2, 0.03]}
  - {id: toy-1, category: stuffed animal, kind: bunny, position: [0.4, 0.3, 0.06]}
  - {id: cloth-1, category: muslin cloth, position: [-0.3, 0.15, 0.01]}
  - {id: thermometer-1, category: thermometer, position: [0.45, 0.1, 0.01]}
  - {id: ball-1, category: tennis ball, position: [0.1, 0.1, 0.03]}
  - {id: squeaky-1, category: squeaky toy, position: [0.2, 0.1, 0.03]}
""")


def test_soft_things_known_as_soft_stay_where_the_scene_marks_one(grounder: Grounder) -> None:
    found = grounder.ground("hand me something soft", NURSERY)
    assert {i for i, s in status(found).items() if s == "fits"} == {"rattle-1", "toy-1", "cloth-1"}
    assert kept(found) == {"rattle-1", "toy-1", "cloth-1"}


def test_a_category_word_also_names_what_knowledge_files_under_it(grounder: Grounder) -> None:
    """'a toy' where the scene has a 'squeaky toy': the tennis ball is a toy too."""
    found = grounder.ground("a toy he can fetch", NURSERY)
    assert kept(found) == {"rattle-1", "toy-1", "ball-1", "squeaky-1"}  # what he can fetch is not judged


KITCHEN = scene("""
name: kitchen
description: a dinner table
objects:
  - {id: shaker-1, category: salt shaker, position: [0.1, 0.3, 0.05]}
  - {id: grinder-1, category: pepper grinder, position: [0.2, 0.3, 0.08]}
  - {id: bowl-1, category: bowl, contents: potatoes, position: [0.0, 0.3, 0.05]}
  - {id: sugar-1, category: bowl, contents: sugar packets, position: [0.3, 0.3, 0.04]}
  - {id: candle-1, category: candle, scent: citronella, position: [0.4, 0.3, 0.05]}
  - {id: plugs-1, category: earplugs, position: [0.5, 0.3, 0.01]}
  - {id: tube-1, category: tube, contents: hand cream, position: [0.6, 0.3, 0.02]}
  - {id: lamp-1, category: lamp, position: [0.7, 0.3, 0.2]}
  - {id: mitt-1, category: oven mitt, position: [0.8, 0.3, 0.02]}
""")


@pytest.mark.parametrize(
    ("request_text", "expected"),
    [
        ("these potatoes are a bit bland", {"shaker-1", "grinder-1"}),
        ("could you pass me a sweetener", {"sugar-1"}),
        ("the mosquitoes are eating me alive", {"candle-1"}),
        ("I just can't fall asleep tonight", {"plugs-1"}),
        ("anything moisturising? my knuckles are cracking", {"tube-1"}),
        ("the tray's hot and I need to grab it out of the oven", {"mitt-1"}),
    ],
)
def test_needs_met_by_household_classes(grounder: Grounder, request_text: str, expected: set[str]) -> None:
    found = grounder.ground(request_text, KITCHEN)
    assert kept(found) == expected


FRUIT = scene("""
name: fruit
description: a bar cart and a bread basket
objects:
  - {id: lemon-1, category: lemon, position: [0.2, 0.15, 0.03]}
  - {id: lime-1, category: lime, position: [0.3, 0.15, 0.03]}
  - {id: roll-1, category: bread roll, position: [0.0, 0.4, 0.03]}
  - {id: lantern-1, category: lantern, position: [0.4, 0.4, 0.1]}
  - {id: fork-1, category: fork, position: [0.5, 0.1, 0.01]}
""")


def test_wordnet_other_senses_keep_an_object(wordnet_grounder: Grounder) -> None:
    """'lime' is first a mineral in WordNet, then the fruit: it stays a citrus fruit candidate."""
    found = wordnet_grounder.ground("a citrus fruit", FRUIT)
    assert status(found) == {
        "lemon-1": "fits", "lime-1": "unsure", "roll-1": "excluded", "lantern-1": "excluded",
        "fork-1": "excluded"}


def test_wordnet_compound_head_takes_the_sense_its_modifier_names(wordnet_grounder: Grounder) -> None:
    """A 'bread roll' is the roll that is bread, not a roll of film."""
    found = wordnet_grounder.ground("I'd love some bread", FRUIT)
    assert kept(found) == {"roll-1"}


def test_wordnet_gloss_genus_is_a_doubt_not_an_exclusion(wordnet_grounder: Grounder) -> None:
    """WordNet glosses a lantern as 'light in a transparent protective case'."""
    found = wordnet_grounder.ground("I need a light", FRUIT)
    assert "lantern-1" in kept(found)


def test_materials_must_link_to_materials() -> None:
    text = ("version: 1\nproperties: {}\nthings: {}\n"
            "materials:\n  terracotta: {is: [clay], source: general}\n")
    with pytest.raises(InputError, match=r"materials\.terracotta\.is"):
        parse_household(text, "test.yaml")


COUNTER = scene("""
name: counter
description: a kitchen counter
objects:
  - {id: can-1, category: can, brand: coca-cola, contents: cola, position: [-0.45, 0.3, 0.06]}
  - {id: can-2, category: can, brand: diet coke, contents: cola, position: [-0.35, 0.3, 0.06]}
  - {id: carton-1, category: carton, contents: orange juice, position: [-0.05, 0.45, 0.12]}
  - {id: mug-1, category: mug, contents: coffee, position: [0.1, 0.2, 0.05]}
  - {id: mug-2, category: mug, position: [0.15, 0.2, 0.05]}
  - {id: knife-1, category: knife, kind: bread knife, position: [0.05, 0.1, 0.01]}
  - {id: spoon-1, category: spoon, material: wood, position: [0.2, 0.08, 0.01]}
  - {id: beaker-1, category: beaker, position: [0.3, 0.08, 0.05]}
""")


@pytest.mark.parametrize(
    ("request_text", "expected"),
    [
        ("the mug I poured the coffee into", {"mug-1"}),
        ("the thing I just poured the orange juice out of", {"carton-1"}),
        ("that knife you used for the bread", {"knife-1"}),
        ("the one I cut the bread with", {"knife-1"}),
        ("a drink I can have without caffeine", {"carton-1"}),
    ],
)
def test_a_relative_clause_without_that(grounder: Grounder, request_text: str, expected: set[str]) -> None:
    """'the N I did something to': what went into or out of it is what it holds; a use is
    a purpose; a modal clause ('I can have') says what it must be like."""
    assert kept(grounder.ground(request_text, COUNTER)) == expected


def test_a_relative_clause_has_a_gap(grounder: Grounder) -> None:
    """'that mug is mine, I'll wash it' is two clauses: washing it says nothing of which."""
    found = grounder.ground("that mug, I'll wash it", COUNTER)
    assert kept(found) == {"mug-1", "mug-2"}


@pytest.mark.parametrize(
    ("request_text", "expected"),
    [
        ("pass me the one I was drinking, the coffee", {"mug-1"}),
        ("that cola, the diet one", {"can-2"}),
    ],
)
def test_an_apposition_names_the_same_thing(grounder: Grounder, request_text: str, expected: set[str]) -> None:
    assert kept(grounder.ground(request_text, COUNTER)) == expected


def test_a_kind_of_a_concept_is_in_it(grounder: Grounder) -> None:
    """The household file files a beaker under containers: 'a container' finds it."""
    assert "beaker-1" in kept(grounder.ground("an empty container", COUNTER))


BREAK_ROOM = scene("""
name: break-room
description: an office kitchenette
objects:
  - {id: mug-1, category: mug, contents: coffee, state: hot, position: [-0.3, 0.15, 0.05]}
  - {id: mug-2, category: mug, state: dirty, position: [-0.15, 0.2, 0.05]}
  - {id: mug-3, category: mug, state: empty, position: [-0.05, 0.2, 0.05]}
  - {id: box-1, category: box, contents: tea bags, position: [-0.25, 0.5, 0.05]}
  - {id: box-2, category: box, contents: donuts, position: [0.4, 0.25, 0.05]}
  - {id: kettle-1, category: kettle, contents: water, position: [0.35, 0.55, 0.12]}
""")


def test_states_are_not_exclusive(grounder: Grounder) -> None:
    """No mug is said to be full: the dirty one may be, the one holding coffee is; the empty
    one is not."""
    found = grounder.ground("the mug that's still full", BREAK_ROOM)
    assert kept(found) == {"mug-1", "mug-2"}
    assert status(found)["mug-3"] == "excluded"
    assert status(found)["mug-2"] == "unsure"


def test_empty_is_ruled_out_by_what_it_holds(grounder: Grounder) -> None:
    found = grounder.ground("an empty mug", BREAK_ROOM)
    assert kept(found) == {"mug-3"}


def test_a_pronoun_reference_leaves_none_out(grounder: Grounder) -> None:
    """'next to it': what 'it' is was said before; the scene cannot show it."""
    found = grounder.ground("the mug next to it", BREAK_ROOM)
    assert kept(found) == {"mug-1", "mug-2", "mug-3"}


def test_whatever_is_something_that(grounder: Grounder) -> None:
    assert kept(grounder.ground("hand me whatever's got water in it", BREAK_ROOM)) == {"kettle-1"}


def test_a_content_is_named_by_its_first_word(grounder: Grounder) -> None:
    assert kept(grounder.ground("the box with the tea", BREAK_ROOM)) == {"box-1"}


def test_a_more_general_kind_may_be_the_one_asked_for(grounder: Grounder) -> None:
    """A kettle of water may hold the still water asked for: unsure, not left out."""
    found = grounder.ground("a still water", BREAK_ROOM)
    assert status(found)["kettle-1"] == "unsure"
    assert status(found)["box-2"] == "excluded"


CAMP = scene("""
name: camp
description: a camp table
objects:
  - {id: stove-1, category: camping stove, position: [-0.3, 0.4, 0.08]}
  - {id: pot-1, category: pot, contents: water, state: boiling, position: [-0.3, 0.4, 0.22]}
  - {id: mug-1, category: mug, material: tin, position: [0.45, 0.12, 0.05]}
  - {id: glue-1, category: glue stick, brand: pritt, position: [0.1, 0.1, 0.02]}
  - {id: case-1, category: case, position: [0.2, 0.1, 0.02]}
  - {id: buds-1, category: earbuds, in: case-1, position: [0.2, 0.1, 0.02]}
  - {id: bag-1, category: bag, brand: milk-bone, contents: dog treats, position: [0.3, 0.1, 0.05]}
  - {id: can-1, category: can, contents: cat food, position: [0.4, 0.1, 0.05]}
  - {id: pencil-1, category: pencil, position: [0.5, 0.1, 0.01]}
  - {id: sharpener-1, category: pencil sharpener, position: [0.55, 0.1, 0.01]}
""")


@pytest.mark.parametrize(
    ("request_text", "expected", "unsure"),
    [
        ("watch out, is anything hot on there?", {"stove-1", "pot-1"}, set()),
        ("anything sticky? my worksheet keeps coming apart", {"glue-1"}, {"case-1", "bag-1"}),
        ("my earbuds are in that little case, grab them for me", {"buds-1"}, set()),
        ("can he have a milk-bone? pass them here", {"bag-1"}, set()),
    ],
)
def test_talk_around_the_request(
    grounder: Grounder, request_text: str, expected: set[str], unsure: set[str]
) -> None:
    """A dangling 'on there', a property that is also a need word, a reference clause after
    the statement that names the thing, a modal 'can' with another subject."""
    found = grounder.ground(request_text, CAMP)
    assert {i for i, s in status(found).items() if s == "fits"} == expected
    assert {i for i, s in status(found).items() if s == "unsure"} == unsure  # what the file does not know


def test_what_i_will_do_to_it_is_no_need(grounder: Grounder) -> None:
    """'give it here and I'll sharpen it' asks for the thing to sharpen, not a sharpener."""
    found = grounder.ground("it broke again! give it here and I'll sharpen it", CAMP)
    assert "pencil-1" in kept(found)


BAR = scene("""
name: bar
description: a bar cart and a bedside tray
objects:
  - {id: gin-1, category: bottle, contents: gin, position: [-0.3, 0.35, 0.15]}
  - {id: tonic-1, category: can, contents: tonic water, position: [-0.1, 0.3, 0.06]}
  - {id: opener-1, category: bottle opener, position: [0.15, 0.08, 0.01]}
  - {id: knife-1, category: knife, position: [0.2, 0.08, 0.01]}
  - {id: ruler-1, category: ruler, position: [0.25, 0.08, 0.01]}
  - {id: perfume-1, category: bottle, contents: perfume, position: [0.3, 0.2, 0.1]}
  - {id: glass-1, category: glass, contents: water, position: [0.35, 0.2, 0.06]}
  - {id: cup-1, category: cup, contents: tea, state: cold, position: [0.4, 0.2, 0.06]}
  - {id: tape-1, category: medical tape, position: [0.45, 0.2, 0.02]}
""")


TOOLS_IN_BAR = {"opener-1", "knife-1", "ruler-1"}


@pytest.mark.parametrize(
    ("request_text", "expected", "unsure"),
    [
        ("which of these is a spirit? bring me one", {"gin-1"}, set()),
        ("need something to pop the cap off this beer", {"opener-1", "knife-1"}, set()),  # a knife prises a cap
        ("find me something to halve these strawberries with", {"knife-1"}, set()),
        ("I need something to rule a straight line with", {"ruler-1"}, set()),
        # what may smell (drinks) stays unsure; the file lists what is fragrant, and medical
        # tape, which it knows, is not
        ("something that smells lovely", {"perfume-1"}, {"gin-1", "tonic-1", "glass-1", "cup-1"}),
        ("something to drink, just not that cold tea", {"gin-1", "glass-1", "tonic-1"}, set()),
        ("something sticky to hold the gauze down", {"tape-1"}, set()),
    ],
)
def test_question_forms_uses_and_hedged_exclusions(
    grounder: Grounder, request_text: str, expected: set[str], unsure: set[str]
) -> None:
    """'which of these is', uses the household file names, 'just not that ...' narrows the
    thing named, 'smells lovely' is fragrant, 'hold it down' fastens rather than contains."""
    found = grounder.ground(request_text, BAR)
    assert {i for i, s in status(found).items() if s == "fits"} == expected
    assert {i for i, s in status(found).items() if s == "unsure"} == unsure
