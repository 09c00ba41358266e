"""How a request is read, round 10 of the tuning (tuned on grounding-r1..r8, checked on r9).

Each test is a class of request any household makes, in scenes written here: where a passed
thing should go ('down my end'), an adverb between the speaker and the verb ('I really
need'), 'still' as time ('still in it'), a dose of a substance ('a caffeine fix'), and needs
of taste, of a mistake and of things that must stay stuck.
"""

from __future__ import annotations

import pytest
from grounding_help import kept, objects_scene

from whichone.language.grounding import Grounder

TABLE = objects_scene("""\
  - {id: salt-1, category: salt shaker, position: [-0.3, 0.4, 0.05]}
  - {id: pepper-1, category: pepper grinder, position: [-0.2, 0.4, 0.1]}
  - {id: mustard-1, category: jar, contents: mustard, position: [-0.1, 0.4, 0.06]}
  - {id: bottle-1, category: bottle, contents: apple juice, position: [0.0, 0.4, 0.1]}
  - {id: bottle-2, category: bottle, state: empty, position: [0.1, 0.4, 0.1]}
  - {id: kettle-1, category: kettle, position: [0.2, 0.4, 0.1]}
  - {id: toaster-1, category: toaster, position: [0.3, 0.4, 0.1]}
""")

CAFE = objects_scene("""\
  - {id: mug-1, category: mug, contents: coffee, position: [-0.3, 0.4, 0.05]}
  - {id: can-1, category: can, contents: energy drink, position: [-0.2, 0.4, 0.06]}
  - {id: bottle-1, category: bottle, contents: water, position: [-0.1, 0.4, 0.1]}
  - {id: jar-1, category: jar, contents: honey, position: [0.0, 0.4, 0.06]}
  - {id: bowl-1, category: sugar bowl, position: [0.1, 0.4, 0.05]}
  - {id: napkin-1, category: napkin, position: [0.2, 0.4, 0.0]}
  - {id: apple-1, category: apple, position: [0.3, 0.4, 0.04]}
""")

DESK = objects_scene("""\
  - {id: eraser-1, category: eraser, position: [-0.2, 0.4, 0.01]}
  - {id: ruler-1, category: ruler, position: [-0.1, 0.4, 0.01]}
  - {id: glue-1, category: glue stick, position: [0.0, 0.4, 0.03]}
  - {id: lamp-1, category: lamp, position: [0.1, 0.4, 0.3]}
  - {id: mug-1, category: mug, position: [0.2, 0.4, 0.05]}
""")


@pytest.mark.parametrize(("request_", "wanted"), [
    ("Could you slide the pepper down my end?", {"pepper-1"}),
    ("Pass the salt over our side, would you?", {"salt-1"}),
    ("Pass the mustard down this way.", {"mustard-1"}),  # the longest trailer first, not 'this way'
])
def test_where_a_passed_thing_should_go_says_nothing_of_which(grounder: Grounder, request_: str,
                                                             wanted: set[str]) -> None:
    found = grounder.ground(request_, TABLE)
    assert wanted <= kept(found) and not kept(found) & {"salt-1", "pepper-1", "mustard-1"} - wanted
    assert found.unresolved == ()


def test_an_adverb_between_the_speaker_and_the_verb_is_read_as_a_lead_in(grounder: Grounder) -> None:
    found = grounder.ground("I really want the toaster", TABLE)
    assert kept(found) == {"toaster-1"} and found.unresolved == ()


@pytest.mark.parametrize(("request_", "wanted"), [
    ("the bottle with some juice still in it", {"bottle-1"}),
    ("That kettle's still plugged in, pass it here.", {"kettle-1"}),
])
def test_still_before_a_preposition_or_a_participle_is_time_not_a_flat_drink(
        grounder: Grounder, request_: str, wanted: set[str]) -> None:
    assert kept(grounder.ground(request_, TABLE)) == wanted


@pytest.mark.parametrize("request_", ["I need a caffeine fix", "I could do with a caffeine hit right now"])
def test_a_dose_of_a_substance_is_something_with_it(grounder: Grounder, request_: str) -> None:
    assert kept(grounder.ground(request_, CAFE)) == {"mug-1", "can-1"}


def test_a_drink_too_bitter_needs_something_to_sweeten_or_soften_it(grounder: Grounder) -> None:
    assert kept(grounder.ground("This coffee is far too bitter.", CAFE)) == {"jar-1", "bowl-1"}


@pytest.mark.parametrize(("request_", "wanted"), [
    ("Oh no, I made a mistake on my drawing.", {"eraser-1"}),
    ("The two halves of this card need to stay stuck together.", {"glue-1"}),
])
def test_a_mistake_and_things_that_must_stay_stuck_are_needs(grounder: Grounder, request_: str,
                                                            wanted: set[str]) -> None:
    assert kept(grounder.ground(request_, DESK)) == wanted


FRIDGE = objects_scene("""\
  - {id: carton-1, category: carton, contents: orange juice, position: [-0.2, 0.4, 0.1]}
  - {id: carton-2, category: carton, contents: milk, position: [-0.1, 0.4, 0.1]}
  - {id: bottle-1, category: bottle, contents: water, position: [0.0, 0.4, 0.1]}
  - {id: cheese-1, category: cheese, position: [0.1, 0.4, 0.03]}
""")


def test_a_bare_kind_after_a_negated_copula_is_left_out(grounder: Grounder) -> None:
    found = grounder.ground("A drink that isn't juice.", FRIDGE)
    assert kept(found) == {"carton-2", "bottle-1"} and found.unresolved == ()


def test_a_kind_left_out_beside_a_need_is_left_out_of_what_meets_it(grounder: Grounder) -> None:
    found = grounder.ground("Something to sweeten my coffee that isn't honey.", CAFE)
    assert kept(found) == {"bowl-1"}  # the sugar bowl; not the honey, nor whatever is merely sweet


PANTRY = objects_scene("""\
  - {id: jar-1, category: jar, contents: spread, flavor: hazelnut, position: [-0.3, 0.4, 0.06]}
  - {id: jar-2, category: jar, contents: jam, flavor: strawberry, position: [-0.2, 0.4, 0.06]}
  - {id: box-1, category: box, contents: tea, flavor: mint, position: [-0.1, 0.4, 0.05]}
  - {id: tin-1, category: tin, contents: sweets, flavor: mint, position: [0.0, 0.4, 0.03]}
  - {id: candle-1, category: candle, position: [0.1, 0.4, 0.1]}
""")


@pytest.mark.parametrize(("request_", "wanted"), [
    ("anything hazelnut-flavoured?", {"jar-1"}),
    ("something strawberry flavoured", {"jar-2"}),
    ("something tasting of mint", {"box-1", "tin-1"}),
    ("something mint-flavoured that isn't in a box", {"tin-1"}),  # the clause is the thing's, not the mint's
])
def test_a_flavour_said_of_a_thing_is_what_it_has(grounder: Grounder, request_: str, wanted: set[str]) -> None:
    found = grounder.ground(request_, PANTRY)
    assert kept(found) == wanted and found.unresolved == ()


def test_left_before_where_it_is_means_remaining_not_the_left_side(grounder: Grounder) -> None:
    juices = objects_scene("""\
  - {id: carton-1, category: carton, contents: apple juice, position: [-0.3, 0.4, 0.1]}
  - {id: carton-2, category: carton, contents: apple juice, position: [0.3, 0.4, 0.1]}
  - {id: mug-1, category: mug, position: [0.0, 0.4, 0.05]}
""")
    assert kept(grounder.ground("Any apple juice left on the table?", juices)) == {"carton-1", "carton-2"}


def test_the_furniture_a_thing_is_taken_from_says_nothing_of_which(grounder: Grounder) -> None:
    found = grounder.ground("Grab the toaster off the shelf.", TABLE)
    assert kept(found) == {"toaster-1"} and found.unresolved == ()


def test_a_need_said_about_what_is_left_out_does_not_replace_the_request(grounder: Grounder) -> None:
    camp = objects_scene("""\
  - {id: lighter-1, category: lighter, position: [-0.2, 0.4, 0.02]}
  - {id: matches-1, category: box of matches, position: [0.0, 0.4, 0.02]}
  - {id: towel-1, category: towel, position: [0.2, 0.4, 0.02]}
""")
    found = grounder.ground("something to make a flame with, but not the matches, they're soaked", camp)
    assert "lighter-1" in kept(found) and "matches-1" not in kept(found)
