"""How a request is read, session 13 (tuned on grounding-r1..r10, checked on r11's aggregates).

Each test is a class of English, in scenes written here: 'but' that adds to a description
instead of leaving out ('fizzy but with no sugar'), an adverb of place after the noun that
says where to look ('any vodka up there', 'any bread going'), and a sentence adverb at the
end ('not the car though').
"""

from __future__ import annotations

import pytest
from grounding_help import kept, objects_scene

from whichone.language.grounding import Grounder
from whichone.language.grounding.lead_in import strip_lead_in

DRINKS = objects_scene("""\
  - {id: can-1, category: can, brand: la croix, contents: sparkling water, position: [-0.3, 0.4, 0.05]}
  - {id: can-2, category: can, brand: coca-cola, position: [-0.2, 0.4, 0.05]}
  - {id: bottle-1, category: bottle, contents: orange juice, position: [-0.1, 0.4, 0.1]}
  - {id: bottle-2, category: bottle, contents: vodka, position: [0.0, 0.4, 0.1]}
  - {id: knife-1, category: knife, size: small, position: [0.1, 0.4, 0.01]}
  - {id: scissors-1, category: scissors, size: large, position: [0.2, 0.4, 0.01]}
  - {id: loaf-1, category: bread, position: [0.3, 0.4, 0.05]}
  - {id: car-1, category: toy car, position: [0.4, 0.4, 0.03]}
  - {id: bear-1, category: teddy bear, position: [0.5, 0.4, 0.1]}
""")


@pytest.mark.parametrize(("request_", "wanted"), [
    ("Something fizzy but with no sugar.", {"can-1"}),
    ("A drink but without any sugar in it", {"can-1", "bottle-2"}),
])
def test_but_before_a_preposition_adds_to_the_description(grounder: Grounder, request_: str,
                                                          wanted: set[str]) -> None:
    assert kept(grounder.ground(request_, DRINKS)) == wanted
    # after a vague head, or with 'not', 'but' still leaves out
    assert kept(grounder.ground("anything but the coke", DRINKS)) & {"can-2", "can-1"} == {"can-1"}
    assert kept(grounder.ground("a drink, but not the juice", DRINKS)) == {"can-1", "can-2", "bottle-2"}


def test_a_single_word_after_an_exclusion_is_no_part_of_it(grounder: Grounder) -> None:
    """'something to drink, not the vodka, juice': the vodka stays left out."""
    found = kept(grounder.ground("something to drink, not the vodka, juice", DRINKS))
    assert "bottle-2" not in found and found


@pytest.mark.parametrize(("request_", "left_out"), [
    ("anything fizzy but Coke", "can-2"),
    ("something fizzy but the La Croix", "can-1"),
    ("a drink but vodka", "bottle-2"),
    ("something cold but orange juice", "bottle-1"),
])
def test_a_name_after_but_is_left_out(grounder: Grounder, request_: str, left_out: str) -> None:
    """'but' before a brand or a thing's name leaves it out, after a describing word too."""
    found = kept(grounder.ground(request_, DRINKS))
    assert left_out not in found and found


@pytest.mark.parametrize(("request_", "wanted"), [
    ("Is there any vodka up there?", {"bottle-2"}),
    ("any vodka back there", {"bottle-2"}),
    ("Got any bread going?", {"loaf-1"}),
    ("Is there a knife around?", {"knife-1"}),
    ("Is there a drink here other than the juice?", {"can-1", "can-2", "bottle-2"}),
])
def test_an_adverb_of_place_after_the_noun_says_where_to_look(grounder: Grounder, request_: str,
                                                              wanted: set[str]) -> None:
    found = grounder.ground(request_, DRINKS)
    assert kept(found) == wanted and found.unresolved == ()
    # after a preposition the adverb is the preposition's place, kept
    assert strip_lead_in(["is", "there", "anything", "in", "there"]) == ["anything", "in", "there"]


@pytest.mark.parametrize("request_", [
    "Can I have a toy? Not the car though.",
    "A toy, but not the car, obviously.",
])
def test_a_sentence_adverb_at_the_end_says_nothing_of_which(grounder: Grounder, request_: str) -> None:
    found = grounder.ground(request_, DRINKS)
    assert kept(found) == {"bear-1"} and found.unresolved == ()


CLOTHES = objects_scene("""\
  - {id: sock-1, category: sock, color: black, position: [-0.3, 0.4, 0.0]}
  - {id: sock-2, category: sock, color: white, position: [-0.2, 0.4, 0.0]}
  - {id: sock-3, category: sock, color: red, position: [-0.1, 0.4, 0.0]}
  - {id: shirt-1, category: shirt, color: blue, position: [0.0, 0.4, 0.0]}
  - {id: spool-1, category: spool, contents: thread, color: yellow, position: [0.1, 0.4, 0.02]}
  - {id: spool-2, category: spool, contents: thread, color: green, position: [0.2, 0.4, 0.02]}
  - {id: spool-3, category: spool, contents: thread, color: navy, position: [0.3, 0.4, 0.02]}
""")


@pytest.mark.parametrize(("request_", "wanted"), [
    ("Clothes that aren't white or black.", {"shirt-1", "sock-3"}),
    ("a sock that is not red or white", {"sock-1"}),
    ("a sock, not black or white", {"sock-3"}),
    ("Do you have a sock? Not the red, black or white.", set()),
])
def test_or_after_a_negation_says_neither(grounder: Grounder, request_: str, wanted: set[str]) -> None:
    assert kept(grounder.ground(request_, CLOTHES)) == wanted
    # without a negation 'or' still gives alternatives
    assert kept(grounder.ground("a red or a white sock", CLOTHES)) == {"sock-2", "sock-3"}


@pytest.mark.parametrize(("request_", "wanted"), [
    ("a spool in any colour other than yellow", {"spool-2", "spool-3"}),
    ("a sock in any color but black", {"sock-2", "sock-3"}),
    ("Is there a spool in some other colour? Not the yellow or the navy.", {"spool-2"}),
    ("a sock in red", {"sock-3"}),
])
def test_in_a_colour_says_the_colour_of_the_thing(grounder: Grounder, request_: str, wanted: set[str]) -> None:
    found = grounder.ground(request_, CLOTHES)
    assert kept(found) == wanted and found.unresolved == ()


STUDIO = objects_scene("""\
  - {id: jar-1, category: jar, contents: water, position: [-0.3, 0.4, 0.06]}
  - {id: tin-1, category: tin, position: [-0.2, 0.4, 0.05]}
  - {id: pad-1, category: notepad, position: [-0.1, 0.4, 0.01]}
  - {id: pencil-1, category: pencil, position: [0.0, 0.4, 0.01]}
  - {id: cup-1, category: cup, state: empty, position: [0.1, 0.4, 0.05]}
  - {id: cup-2, category: cup, contents: tea, position: [0.2, 0.4, 0.05]}
  - {id: brush-1, category: paintbrush, in: jar-1, position: [-0.3, 0.4, 0.1]}
  - {id: clip-1, category: paper clip, in: tin-1, position: [-0.2, 0.4, 0.06]}
""")


@pytest.mark.parametrize(("request_", "wanted"), [
    ("Pass the jar I've been soaking my brushes in.", {"jar-1"}),
    ("the tin they're all in", {"tin-1"}),
])
def test_a_preposition_that_ends_a_relative_clause_points_at_the_thing(
        wordnet_grounder: Grounder, request_: str, wanted: set[str]) -> None:
    assert kept(wordnet_grounder.ground(request_, STUDIO)) == wanted


@pytest.mark.parametrize(("request_", "wanted"), [
    ("Something empty I can drink out of.", {"cup-1"}),
    ("a cup I can drink out of", {"cup-1", "cup-2"}),
])
def test_a_use_that_ends_in_a_place_asks_for_the_ground_not_the_tool(grounder: Grounder, request_: str,
                                                                     wanted: set[str]) -> None:
    # a thing to write on is no pen; a thing to drink out of is no drink: neither is left out
    assert kept(grounder.ground(request_, STUDIO)) == wanted
    assert kept(grounder.ground("something I can write with", STUDIO)) == {"pencil-1"}


GARAGE = objects_scene("""\
  - {id: gauge-1, category: tire pressure gauge, position: [-0.3, 0.4, 0.02]}
  - {id: remote-1, category: remote, position: [-0.2, 0.4, 0.02]}
  - {id: tape-1, category: tape, position: [-0.1, 0.4, 0.02]}
  - {id: bowl-1, category: bowl, material: plastic, position: [0.0, 0.4, 0.05]}
""")


@pytest.mark.parametrize(("request_", "wanted"), [
    ("The tyres look soft. Hand me that gauge thing.", {"gauge-1"}),
    ("pass the remote thingy", {"remote-1"}),
])
def test_a_vague_noun_after_a_noun_leaves_the_noun_as_head(grounder: Grounder, request_: str,
                                                           wanted: set[str]) -> None:
    found = grounder.ground(request_, GARAGE)
    assert kept(found) == wanted and found.unresolved == ()
    assert kept(grounder.ground("the plastic thing", GARAGE)) == {"bowl-1"}  # a describing word stays one
