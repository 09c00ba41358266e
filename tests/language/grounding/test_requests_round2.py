"""Requests wrapped in talk, compounds that are no needs, packages judged by what they hold,
and the spatial phrasings people use; every request here is made up for the test.

Each test names the general rule it checks. Tests that need spaCy's parse or WordNet skip
where they are not installed (CI installs both).
"""

from __future__ import annotations

import pytest
from grounding_help import objects_scene as scene

from whichone.language.grounding import Grounding, clauses, dependency, make_grounder
from whichone.language.wordnet import wordnet_installed
from whichone.scene import Scene

needs_wordnet = pytest.mark.skipif(not wordnet_installed(), reason="WordNet is not installed")
needs_spacy = pytest.mark.skipif(not dependency.available(), reason="spaCy's English model is not installed")


def ground(request: str, where: Scene, *, wordnet: bool = True) -> Grounding:
    return make_grounder("rules", use_wordnet=wordnet).ground(request, where)


def fitting(found: Grounding) -> list[str]:
    """The objects knowledge says fit (not the unsure ones kept for recall)."""
    return [v.id for v in found.verdicts if v.status == "fits"]


DESK = scene("""
  - {id: stapler-1, category: stapler, position: [-0.3, 0.3, 0.03], color: black}
  - {id: tape-1, category: tape, position: [-0.2, 0.3, 0.02]}
  - {id: pen-1, category: pen, position: [-0.1, 0.3, 0.01], color: blue}
  - {id: pencil-1, category: pencil, position: [0.0, 0.3, 0.01], color: yellow}
  - {id: keys-1, category: keys, position: [0.1, 0.3, 0.01]}
  - {id: plate-1, category: plate, position: [0.2, 0.3, 0.01], state: dirty}
  - {id: mug-1, category: mug, contents: tea, position: [0.3, 0.3, 0.05]}
""")


# -- clauses: the request, and the talk around it --------------------------------------------


def test_clauses_split_at_punctuation_dashes_and_subordinating_words() -> None:
    assert clauses.split("um, a fork? the salad's here") == ["um", "a fork", "the salad's here"]
    assert clauses.split("the blue one - careful, it's full") == ["the blue one", "careful", "it's full"]
    assert clauses.split("jot this down before I lose it") == ["jot this down", "before I lose it"]
    assert clauses.split("a snack before the meeting") == ["a snack before the meeting"]  # no clause opens


def test_clause_roles_filler_indifference_warning_purpose_reference() -> None:
    said = "uh, a pen or a pencil, I don't mind, hand it over so I can sign"
    found = {c.text: c.role for c in clauses.roles(said)}
    assert found == {"uh": "filler", "a pen or a pencil": "asks", "I don't mind": "indifferent",
                     "hand it over": "reference", "so I can sign": "purpose"}


@needs_spacy
def test_a_request_beside_a_stated_need_is_read_for_what_it_names() -> None:
    # 'these papers keep falling apart' states a need, but the request names two things.
    found = ground("uh, the stapler or the tape? these papers keep falling apart", DESK, wordnet=False)
    assert found.candidates == ("stapler-1", "tape-1")


def test_no_preference_is_no_exclusion() -> None:
    found = ground("a pen or a pencil, doesn't matter", DESK, wordnet=False)
    assert found.candidates == ("pen-1", "pencil-1")


def test_reference_back_takes_the_thing_named_before() -> None:
    assert ground("where did my keys go? pass them over", DESK, wordnet=False).candidates == ("keys-1",)
    found = ground("that plate looks filthy, could you hand it to me so I can rinse it", DESK, wordnet=False)
    assert found.candidates == ("plate-1",)


def test_questions_about_what_is_there_are_requests() -> None:
    assert ground("do we have a stapler?", DESK, wordnet=False).candidates == ("stapler-1",)
    assert ground("got a pencil?", DESK, wordnet=False).candidates == ("pencil-1",)
    assert ground("is my stapler there?", DESK, wordnet=False).candidates == ("stapler-1",)
    assert ground("a pencil would be great", DESK, wordnet=False).candidates == ("pencil-1",)


# -- words that modify a noun state no need ------------------------------------------------------

COOKOUT = scene("""
  - {id: relish-1, category: jar, contents: relish, position: [-0.2, 0.3, 0.05]}
  - {id: mayo-1, category: jar, contents: mayonnaise, position: [-0.1, 0.3, 0.05]}
  - {id: beer-1, category: can, contents: beer, temperature: cold, position: [0.0, 0.3, 0.06]}
  - {id: tea-1, category: cup, contents: tea, position: [0.1, 0.3, 0.05]}
  - {id: cola-1, category: can, contents: cola, temperature: cold, position: [0.2, 0.3, 0.06]}
""")


@needs_spacy
def test_a_compound_is_no_need_a_sauce_for_my_hot_dog() -> None:
    # 'hot' in 'hot dog' is no person feeling hot: never the cold drinks.
    found = ground("a sauce for my hot dog", COOKOUT)
    assert set(found.candidates) == {"relish-1", "mayo-1"} or set(found.candidates) <= {"relish-1", "mayo-1"}
    assert "beer-1" not in found.candidates and "cola-1" not in found.candidates
    assert found.candidates


@needs_spacy
def test_an_adjective_on_a_noun_is_no_need_a_hot_cup() -> None:
    found = ground("I'd like a hot cup of something", COOKOUT)
    assert "beer-1" not in found.candidates and "cola-1" not in found.candidates


@needs_spacy
def test_what_acts_on_the_speaker_states_a_need() -> None:
    camp = scene("""
  - {id: spray-1, category: can, contents: bug spray, position: [0.0, 0.3, 0.1]}
  - {id: plate-1, category: plate, position: [0.2, 0.3, 0.01]}
""")
    assert ground("ugh, the midges are biting me", camp).candidates == ("spray-1",)


# -- packages are what they hold; compounds are kinds of their head --------------------------------

PANTRY = scene("""
  - {id: nuts-1, category: bowl, contents: roasted pistachios, position: [-0.2, 0.3, 0.04]}
  - {id: honey-1, category: jar, contents: honey, position: [-0.1, 0.3, 0.05]}
  - {id: sweets-1, category: box, brand: jolly jumpers, position: [0.0, 0.3, 0.03]}
  - {id: shaker-1, category: salt shaker, position: [0.1, 0.3, 0.05]}
  - {id: grinder-1, category: pepper grinder, position: [0.2, 0.3, 0.08]}
  - {id: sponge-1, category: sponge, position: [0.3, 0.3, 0.02]}
""")


@needs_wordnet
def test_a_bowl_is_as_salty_as_what_it_holds() -> None:
    found = ground("something salty", PANTRY)
    status = {v.id: v.status for v in found.verdicts}
    assert status["nuts-1"] == "fits"  # roasted pistachios are pistachios, which are nuts
    assert status["shaker-1"] == "fits"  # what the shaker holds, salt
    assert status["sponge-1"] == "excluded"  # no food is no flavour


@needs_wordnet
def test_an_unknown_brand_is_never_read_as_a_compound() -> None:
    # 'jolly jumpers' is no kind of jumper: the box stays, unsure, for 'some sweets'.
    found = ground("some sweets", PANTRY)
    verdict = next(v for v in found.verdicts if v.id == "sweets-1")
    assert verdict.status == "unsure" and verdict.reason


def test_pass_the_salt_means_the_salt_shaker() -> None:
    def fits(request: str) -> list[str]:
        return [v.id for v in ground(request, PANTRY).verdicts if v.status == "fits"]

    assert fits("pass the salt") == ["shaker-1"]
    assert fits("salt or pepper") == ["shaker-1", "grinder-1"]
    assert "nuts-1" in ground("pass the salt", PANTRY).excluded


@needs_wordnet
def test_a_cold_drink_counts_what_knowledge_says_is_cold() -> None:
    # The scene marks the cans as cold; iced tea is cold by what it is, a mug of tea is not known to be.
    bar = scene("""
  - {id: can-1, category: can, contents: lemonade, temperature: cold, position: [-0.1, 0.3, 0.06]}
  - {id: glass-1, category: glass, contents: iced tea, position: [0.0, 0.3, 0.07]}
  - {id: mug-1, category: mug, contents: tea, position: [0.1, 0.3, 0.05]}
""")
    found = ground("a cold drink", bar)
    assert found.candidates == ("can-1", "glass-1")


def test_a_mixer_without_alcohol() -> None:
    bar = scene("""
  - {id: gin-1, category: bottle, contents: gin, position: [-0.2, 0.3, 0.12]}
  - {id: tonic-1, category: bottle, contents: tonic water, position: [-0.1, 0.3, 0.1]}
  - {id: cran-1, category: carton, contents: cranberry juice, position: [0.0, 0.3, 0.1]}
  - {id: bitters-1, category: bottle, contents: bitters, position: [0.1, 0.3, 0.06]}
""")
    assert ground("a mixer with no alcohol in it", bar, wordnet=False).candidates == ("tonic-1", "cran-1")
    bitter = ground("something bitter", bar, wordnet=False)
    assert [v.id for v in bitter.verdicts if v.status == "fits"] == ["tonic-1", "bitters-1"]


# -- where things are -----------------------------------------------------------------------------

SHELF = scene("""
  - {id: trivet-1, category: trivet, position: [-0.2, 0.3, 0.01]}
  - {id: kettle-1, category: kettle, position: [-0.2, 0.3, 0.1], rests_on: trivet-1}
  - {id: book-1, category: book, position: [0.1, 0.3, 0.01], color: red}
  - {id: book-2, category: book, position: [0.1, 0.3, 0.04], color: green, rests_on: book-1}
  - {id: bowl-1, category: bowl, position: [0.3, 0.2, 0.03]}
  - {id: cup-1, category: cup, position: [0.3, 0.45, 0.04]}
  - {id: cup-2, category: cup, position: [-0.4, 0.1, 0.04]}
""")


def test_a_clause_without_that_the_thing_the_kettle_is_standing_on() -> None:
    assert ground("grab the thing the kettle is standing on", SHELF, wordnet=False).candidates == ("trivet-1",)


def test_the_other_one_is_the_others_of_the_same_kind() -> None:
    assert ground("the book under the other one", SHELF, wordnet=False).candidates == ("book-1",)
    assert ground("the book on the other one", SHELF, wordnet=False).candidates == ("book-2",)


def test_an_intensifier_before_a_preposition_says_nothing_more() -> None:
    assert ground("the cup right behind the bowl", SHELF, wordnet=False).candidates == ("cup-1",)
    assert ground("the cup sitting just behind the bowl", SHELF, wordnet=False).candidates == ("cup-1",)


# -- every exclusion and every grounding has its reason ---------------------------------------------

REQUESTS = (
    "the stapler", "a pen or a pencil, doesn't matter", "something to eat", "the book under the other one",
    "anything but the tape", "a mug that isn't empty", "I'm thirsty", "my hands are sticky",
    "the frobnicator", "a blue gizmo", "something salty", "pass the salt", "the green one on the left",
    "a cold drink", "where did my keys go? hand them over", "is there any champagne?",
)


@pytest.mark.parametrize("where", [DESK, PANTRY, SHELF, COOKOUT], ids=["desk", "pantry", "shelf", "cookout"])
def test_no_object_is_left_out_or_kept_without_a_reason(where: Scene) -> None:
    for request in REQUESTS:
        found = ground(request, where, wordnet=False)
        assert found.reason, request
        assert [v.id for v in found.verdicts] == [o.id for o in where.objects], request
        for verdict in found.verdicts:
            assert verdict.reason, (request, verdict)
            assert verdict.reason != "the request does not name it", (request, verdict)


# -- narrowing pieces, tag questions, plural brands, packages named by their use -----------------

KITCHEN = scene("""
  - {id: apple-1, category: apple, position: [-0.3, 0.3, 0.04], color: red}
  - {id: pear-1, category: pear, position: [-0.2, 0.3, 0.04], color: green}
  - {id: fizz-1, category: bottle, brand: lemon fizzers, position: [-0.1, 0.3, 0.1]}
  - {id: fizz-2, category: bottle, brand: lemon fizzers, position: [0.0, 0.3, 0.1]}
  - {id: beaker-1, category: beaker cup, contents: milk, position: [0.1, 0.3, 0.05]}
  - {id: cream-1, category: tube, contents: hand cream, position: [0.2, 0.3, 0.02]}
  - {id: towel-1, category: towel, position: [0.3, 0.3, 0.01]}
""")


def test_a_piece_after_a_comma_that_narrows_stays_with_the_thing_it_narrows() -> None:
    assert clauses.split("some fruit, but no apples") == ["some fruit but no apples"]
    assert clauses.split("a pear, the green one") == ["a green pear"]  # the describing words go before its noun
    for request in ("some fruit, but no apples", "fruit, anything but the apple"):
        found = ground(request, KITCHEN, wordnet=False)
        assert fitting(found) == ["pear-1"] and "apple-1" in found.excluded, request


def test_a_tag_question_asks_for_nothing_more() -> None:
    assert ground("hand me the pear, would you", KITCHEN, wordnet=False).candidates == ("pear-1",)


def test_a_brand_said_in_the_plural_is_the_brand() -> None:
    assert ground("one of the lemon fizzers", KITCHEN, wordnet=False).candidates == ("fizz-1", "fizz-2")


@needs_wordnet
def test_the_first_word_of_a_package_names_its_contents_only_when_it_is_a_thing() -> None:
    # a 'beaker cup' holds milk, not 'beaker': it is no fruit, and nothing to wonder about
    found = ground("a piece of fruit", KITCHEN)
    assert fitting(found) == ["apple-1", "pear-1"] and "beaker-1" in found.excluded


def test_dry_hands_want_cream_not_a_towel() -> None:
    dry = ground("my hands are so dry", KITCHEN, wordnet=False)
    assert fitting(dry) == ["cream-1"] and "towel-1" in dry.excluded
    assert "towel-1" in ground("my hands are soaking wet", KITCHEN, wordnet=False).candidates


# -- what a verb acts on, how a thing is changing, parts, kinds --------------------------------------

BENCH = scene("""
  - {id: cutter-1, category: box cutter, position: [-0.3, 0.3, 0.01]}
  - {id: sd-1, category: screwdriver, color: red, kind: flathead, position: [-0.2, 0.3, 0.01]}
  - {id: sd-2, category: screwdriver, color: red, kind: phillips, position: [-0.1, 0.3, 0.01]}
  - {id: mug-1, category: mug, contents: coffee, temperature: hot, position: [0.0, 0.3, 0.05]}
  - {id: can-1, category: can, contents: cola, temperature: cold, position: [0.1, 0.3, 0.06]}
  - {id: knife-1, category: knife, kind: butter, position: [0.2, 0.3, 0.01]}
  - {id: spoon-1, category: spoon, position: [0.3, 0.3, 0.01]}
  - {id: bread-1, category: bread, position: [0.4, 0.3, 0.05]}
""")


def test_a_verb_and_what_it_acts_on_asks_for_a_thing_to_do_it_with() -> None:
    assert ground("I need to open this parcel", BENCH, wordnet=False).candidates == ("cutter-1", "knife-1")


def test_how_a_thing_is_changing_says_nothing_about_which() -> None:
    assert ground("that coffee is getting cold, pass it here", BENCH, wordnet=False).candidates == ("mug-1",)


def test_a_part_the_scene_does_not_list_leaves_none_out() -> None:
    found = ground("the red screwdriver with the flat tip", BENCH, wordnet=False)
    assert found.candidates == ("sd-1", "sd-2") and not found.confident


def test_something_to_eat_with_is_a_utensil_not_food() -> None:
    found = ground("something to eat my soup with", BENCH, wordnet=False)
    assert "bread-1" not in found.candidates and "spoon-1" in found.candidates


def test_a_kind_names_the_thing_with_its_category_a_butter_knife_is_no_butter() -> None:
    assert "knife-1" not in ground("I'm starving", BENCH, wordnet=False).candidates


# -- a relation ends where a purpose starts; needs of the body and of sewing ---------------------------

CABINET = scene("""
  - {id: cola-1, category: can, contents: cola, position: [-0.3, 0.3, 0.06]}
  - {id: water-1, category: bottle, contents: sparkling water, position: [-0.2, 0.3, 0.1]}
  - {id: mouse-1, category: mouse, position: [-0.1, 0.3, 0.02]}
  - {id: swabs-1, category: box, contents: cotton buds, position: [0.0, 0.3, 0.03]}
  - {id: wrap-1, category: elastic bandage, position: [0.1, 0.3, 0.02]}
  - {id: pad-1, category: heat pack, position: [0.2, 0.3, 0.02]}
  - {id: needle-1, category: needle, position: [0.3, 0.3, 0.01]}
  - {id: whisk-1, category: whisk, position: [0.4, 0.3, 0.02]}
""")


def test_a_relation_ends_where_a_purpose_starts() -> None:
    assert ground("something without caffeine to drink", CABINET, wordnet=False).candidates == ("water-1",)


def test_keep_me_going_is_a_need_not_a_container() -> None:
    tired = ground("I'm knackered, need something to keep me going", CABINET, wordnet=False)
    assert tired.candidates == ("cola-1",)
    assert ground("I need to beat the eggs", CABINET, wordnet=False).candidates == ("whisk-1",)


@pytest.mark.parametrize(("request_", "wanted"), [
    ("I think I sprained my wrist", "wrap-1"), ("I need to clean my ears", "swabs-1"),
    ("I pulled a muscle lifting boxes", "pad-1"), ("I need to mend this sock", "needle-1"),
])
def test_needs_of_the_body_and_of_mending(request_: str, wanted: str) -> None:
    assert wanted in ground(request_, CABINET, wordnet=False).candidates


# -- the first word of a brand, a subject named bare, states of things, food-or-drink negations ------

CART = scene("""
  - {id: jw-1, category: bottle, brand: johnnie walker, contents: whisky, position: [-0.3, 0.3, 0.12]}
  - {id: rb-1, category: can, brand: red bull, position: [-0.2, 0.3, 0.06], color: blue}
  - {id: juice-1, category: carton, contents: apple juice, color: red, position: [-0.1, 0.3, 0.1]}
  - {id: jigger-1, category: jigger, position: [0.0, 0.3, 0.03]}
  - {id: atlas-1, category: textbook, subject: geography, position: [0.1, 0.3, 0.02]}
  - {id: sharp-1, category: pencil sharpener, position: [0.2, 0.3, 0.01]}
  - {id: torch-1, category: flashlight, position: [0.3, 0.3, 0.02]}
""")


def test_the_first_word_of_a_brand_names_it_but_a_colour_word_does_not() -> None:
    assert ground("the Johnnie, please", CART, wordnet=False).candidates == ("jw-1",)
    assert "rb-1" not in ground("the red one", CART, wordnet=False).candidates  # not 'red' of Red Bull


def test_a_negated_food_property_asks_for_food_or_drink() -> None:
    found = ground("something non-alcoholic", CART, wordnet=False)
    assert "juice-1" in found.candidates and "jigger-1" in found.excluded and "torch-1" in found.excluded


def test_for_and_a_bare_noun_says_what_it_is_for() -> None:
    assert ground("the book for geography", CART, wordnet=False).candidates == ("atlas-1",)


def test_states_of_things_that_call_for_a_tool() -> None:
    assert ground("ugh, my pencil's gone blunt", CART, wordnet=False).candidates == ("sharp-1",)
    assert ground("it's getting really dark in here", CART, wordnet=False).candidates == ("torch-1",)


@needs_wordnet
def test_a_word_that_is_nothing_alone_joins_its_noun_duct_tape() -> None:
    # 'duct' alone names nothing here: 'duct tape' is one name, and an electrical tape is no duct tape;
    # a tape the scene says nothing more of may be one, so it stays, unsure.
    tapes = scene("""
  - {id: tape-1, category: tape, kind: electrical, position: [0.1, 0.3, 0.01]}
  - {id: tape-2, category: tape, position: [0.2, 0.3, 0.01]}
  - {id: cup-1, category: cup, position: [0.3, 0.3, 0.05]}
""")
    found = ground("a roll of duct tape", tapes)
    status = {v.id: v.status for v in found.verdicts}
    assert status == {"tape-1": "excluded", "tape-2": "unsure", "cup-1": "excluded"}
    assert ground("some tape", tapes).candidates == ("tape-1", "tape-2")


WORKROOM = scene("""
  - {id: level-1, category: spirit level, position: [-0.3, 0.3, 0.02]}
  - {id: meter-1, category: multimeter, position: [-0.2, 0.3, 0.03]}
  - {id: therm-1, category: meat thermometer, position: [-0.1, 0.3, 0.01]}
  - {id: ripper-1, category: seam ripper, position: [0.0, 0.3, 0.01]}
  - {id: thread-1, category: thread, position: [0.1, 0.3, 0.02]}
  - {id: compass-1, category: compass, position: [0.2, 0.3, 0.01]}
  - {id: paint-1, category: tube, contents: paint, color: blue, position: [0.3, 0.3, 0.02]}
  - {id: canvas-1, category: canvas, position: [0.4, 0.3, 0.01]}
""")


@pytest.mark.parametrize(("request_", "wanted"), [
    ("I need to check if it is straight", "level-1"),
    ("something to see if the chicken is cooked", "therm-1"),
    ("I stitched it wrong, something to undo the stitches", "ripper-1"),
    ("something to draw a circle", "compass-1"),
    ("I want to mix some green", "paint-1"),
])
def test_the_longer_more_particular_need_wins(request_: str, wanted: str) -> None:
    found = ground(request_, WORKROOM, wordnet=False)
    assert wanted in found.candidates and "canvas-1" not in found.candidates
