"""How a request is read, round 5 of the tuning (tuned on grounding-r1..r6, checked on r7).

Each test is a class of request any household makes, in scenes written here: a statement
opened by an interjection, a question for a tool ('what can I cut it with?'), 'besides',
'whichever's handy', 'the bowl of limes', 'still there', and need phrases matched on the
parse (verb and object) rather than as a run of words.
"""

from __future__ import annotations

import pytest
from grounding_help import kept, scene

from whichone.language.grounding import Grounder, dependency
from whichone.language.grounding.clauses import roles
from whichone.language.grounding.lead_in import strip_lead_in
from whichone.language.grounding.needs import find_need, statement
from whichone.language.lexicon import tokens

needs_parse = pytest.mark.skipif(not dependency.available(), reason="spaCy's English model is not installed")


KITCHEN = scene("""
name: kitchen
description: a kitchen counter
objects:
  - {id: knife-1, category: knife, position: [0.0, 0.4, 0.01]}
  - {id: towel-1, category: tea towel, position: [0.1, 0.4, 0.01]}
  - {id: tweezers-1, category: tweezers, position: [0.2, 0.4, 0.01]}
  - {id: bowl-1, category: bowl, position: [0.3, 0.4, 0.03]}
  - {id: lime-1, category: lime, in: bowl-1, position: [0.3, 0.4, 0.05]}
  - {id: lime-2, category: lime, in: bowl-1, position: [0.31, 0.41, 0.05]}
  - {id: can-1, category: can, contents: cola, brand: pepsi, position: [0.4, 0.4, 0.06]}
  - {id: bottle-1, category: bottle, contents: water, position: [0.5, 0.4, 0.1]}
  - {id: carton-1, category: carton, contents: orange juice, position: [0.6, 0.4, 0.1]}
  - {id: ruler-1, category: ruler, position: [0.7, 0.4, 0.01]}
""")


@pytest.mark.parametrize("said", ["Ow, I just nicked my finger.", "Oh no, I just knocked it off the shelf."])
def test_an_interjection_before_the_speaker_leaves_a_statement(said: str) -> None:
    assert statement(tokens(said), said)


def test_a_statement_that_names_nothing_known_keeps_every_object(grounder: Grounder) -> None:
    """'ugh, I just dropped it behind the sofa': no need this file reads, and no thing named;
    never 'nothing fits' (a couch is no object here)."""
    found = grounder.ground("Ugh, I just dropped it behind the sofa.", KITCHEN)
    assert kept(found) == {o.id for o in KITCHEN.objects}


@needs_parse
def test_a_spill_knocked_over_asks_for_something_to_wipe_it(grounder: Grounder) -> None:
    found = grounder.ground("Oops, I just knocked the juice all over the counter.", KITCHEN)
    assert "towel-1" in kept(found) and "ruler-1" not in kept(found)


@pytest.mark.parametrize(("said", "left"), [
    ("what can I cut this rope with", "something i can cut this rope with"),
    ("what could we open it with", "something we can open it with"),
    ("what'll get this stain out", "something that will get this stain out"),
    ("anyone seen the pepsi", "the pepsi"),
    ("has anybody got a ruler", "a ruler"),
    ("is the pepsi still there", "the pepsi"),
    ("a cold drink, or something", "a cold drink"),
    ("is there a towel anywhere on here", "a towel"),
])
def test_questions_and_tails_around_the_thing(said: str, left: str) -> None:
    assert strip_lead_in(tokens(said)) == left.split()


def test_a_question_for_a_tool_reads_its_purpose(grounder: Grounder) -> None:
    assert kept(grounder.ground("What can I slice these limes with?", KITCHEN)) == {"knife-1"}
    assert kept(grounder.ground("Got anything that'll cut it?", KITCHEN)) == {"knife-1"}


def test_besides_leaves_out_what_follows(grounder: Grounder) -> None:
    found = kept(grounder.ground("Anything to drink besides the Pepsi?", KITCHEN))
    assert "can-1" not in found and {"bottle-1", "carton-1"} <= found


def test_whichever_after_the_things_named_is_no_preference() -> None:
    said = roles("The knife or the ruler, whichever you can reach.")
    assert [c.role for c in said] == ["asks", "indifferent"]
    assert [c.role for c in roles("The towel, whichever's handy")] == ["asks", "indifferent"]


def test_where_is_it_points_back() -> None:
    assert [c.role for c in roles("we need the ruler, where is it")] == ["asks", "reference"]


def test_two_bare_nouns_either_side_of_or_are_alternatives(grounder: Grounder) -> None:
    assert kept(grounder.ground("tweezers or ruler, please", KITCHEN)) == {"tweezers-1", "ruler-1"}
    assert kept(grounder.ground("are there limes, or tweezers?", KITCHEN)) == {"lime-1", "lime-2", "tweezers-1"}


def test_the_bowl_of_limes_is_the_bowl(grounder: Grounder) -> None:
    """The bowl and the limes are objects: the bowl holding them is meant. A can of cola is
    one object, so 'a can of cola' is still that can."""
    assert kept(grounder.ground("hand me the bowl of limes", KITCHEN)) == {"bowl-1"}
    assert kept(grounder.ground("a can of cola", KITCHEN)) == {"can-1"}


def test_still_before_a_place_is_time_not_still_water(grounder: Grounder) -> None:
    assert kept(grounder.ground("is the Pepsi still there?", KITCHEN)) == {"can-1"}
    assert kept(grounder.ground("the water that's still there", KITCHEN)) == {"bottle-1"}


@needs_parse
@pytest.mark.parametrize(("said", "kind"), [
    ("I need to rule a straight line", "ruler"),
    ("I want to oil the baking tray", "cooking oil"),
    ("I have to mark the key points", "highlighter"),
    ("There's a splinter stuck in my thumb.", "tweezers"),
    ("the drawer is stuck again", "lubricant"),
])
def test_need_phrases_match_the_parsed_verb_and_object(said: str, kind: str) -> None:
    """The content words of a need phrase hang together in the parse, whatever stands between
    ('rule a line' in 'rule a straight line'); a need word that only describes a noun ('a
    splinter stuck in ...') is no object's need."""
    found = find_need(tokens(said), said)
    assert found is not None and kind in found[0].kinds, (said, found)


@needs_parse
def test_a_question_is_not_a_statement() -> None:
    for said in ("could I get a fork?", "is there a beer?"):
        arcs = dependency.parse(said)
        assert arcs is not None and not dependency.states_a_fact(arcs), said
    arcs = dependency.parse("these papers keep falling apart")
    assert arcs is not None and dependency.states_a_fact(arcs)


TABLE = scene("""
name: table
description: a dining table
objects:
  - {id: plate-1, category: plate, position: [0.0, 0.4, 0.01]}
  - {id: plate-2, category: plate, position: [0.2, 0.4, 0.01]}
  - {id: mug-1, category: mug, contents: coffee, position: [0.4, 0.4, 0.05]}
  - {id: mug-2, category: mug, contents: tea, position: [0.5, 0.4, 0.05]}
  - {id: jar-1, category: jar, contents: nails, position: [0.6, 0.4, 0.05]}
  - {id: hammer-1, category: hammer, position: [0.7, 0.4, 0.02]}
""")


def test_the_subject_of_a_statement_before_it_is_the_thing(grounder: Grounder) -> None:
    """'that coffee's mine, can you pass it?': 'it' is the coffee the statement is about."""
    assert kept(grounder.ground("That coffee's mine, can you pass it?", TABLE)) == {"mug-1"}


def test_the_clause_that_names_a_thing_here_wins_over_a_need_in_talk(grounder: Grounder) -> None:
    """'I just topped up the nails in it, pass that jar back': the jar, not a hammer for nails."""
    assert kept(grounder.ground("I just topped up the nails in it, pass that jar back.", TABLE)) == {"jar-1"}


@needs_parse
@pytest.mark.parametrize(("said", "kind"), [
    ("Ow, I just stabbed my finger again.", "thimble"),
    ("I just nicked my finger.", "bandage"),
    ("I can't tell if these burgers look done", "thermometer"),
])
def test_needs_a_shopper_would_name(said: str, kind: str) -> None:
    found = find_need(tokens(said), said)
    assert found is not None and kind in found[0].kinds, (said, found)
