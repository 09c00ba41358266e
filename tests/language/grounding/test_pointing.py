"""Requests whose thing is pointed at from another clause, and the words around it that say
nothing of which thing it is: where it is to go ('bring it over to the couch'), 'back' as
return, 'whose X is that', and what the speaker did to it.
Scenes and sentences written here, not taken from any benchmark."""

from __future__ import annotations

import pytest
from grounding_help import kept, objects_scene

from whichone.language.grounding import Grounder
from whichone.language.lexicon import tokens

TABLE = objects_scene("""\
  - {id: brush-1, category: toothbrush, state: dirty, position: [-0.3, 0.4, 0.05]}
  - {id: brush-2, category: toothbrush, state: clean, position: [-0.2, 0.4, 0.05]}
  - {id: mug-1, category: mug, contents: coffee, position: [-0.1, 0.4, 0.1]}
  - {id: mug-2, category: mug, contents: tea, position: [0.0, 0.4, 0.1]}
  - {id: can-1, category: can, brand: red bull, position: [0.1, 0.4, 0.05]}
  - {id: glue-1, category: glue stick, position: [0.2, 0.4, 0.01]}
  - {id: plate-1, category: plate, state: dirty, position: [0.3, 0.4, 0.02]}
  - {id: plate-2, category: plate, state: clean, position: [0.3, -0.4, 0.02]}
  - {id: clock-1, category: alarm clock, position: [0.4, 0.4, 0.05]}
  - {id: tongs-1, category: tongs, position: [0.5, -0.4, 0.05]}
  - {id: keys-1, category: keys, position: [0.5, 0.4, 0.02]}
""")


def test_a_verb_that_moves_the_thing_pointed_at_is_no_need(grounder: Grounder) -> None:
    """'stick it in the drawer' moves the clock the other clause names; it asks for no glue."""
    found = kept(grounder.ground("that alarm clock is driving me nuts, stick it in the drawer", TABLE))
    assert found == {"clock-1"}


def test_where_the_thing_is_to_go_says_nothing_of_it(grounder: Grounder) -> None:
    """'bring it over to the couch': the couch is where it goes, the thing is the Red Bull."""
    assert kept(grounder.ground("that red bull is mine, bring it over to the couch", TABLE)) == {"can-1"}


@pytest.mark.parametrize(("request_", "wanted"), [
    ("I left my coffee here, can I have it back?", {"mug-1"}),
    ("I left that red bull here, can I have it back?", {"can-1"}),
])
def test_asking_to_have_it_back_points_at_the_thing_named(grounder: Grounder, request_: str,
                                                          wanted: set[str]) -> None:
    assert kept(grounder.ground(request_, TABLE)) == wanted


def test_back_after_a_verb_means_return(grounder: Grounder) -> None:
    """'pass the mug back to me' asks for a mug, not the one at the back."""
    assert kept(grounder.ground("pass the mug back to me", TABLE)) == {"mug-1", "mug-2"}


@pytest.mark.parametrize(("said", "kept_back"), [
    ("pass the mug back to me", False),
    ("can i have it back", False),
    ("slide that back over", False),
    ("the mug at the back", True),
    ("the back mug", True),
    ("the mug furthest back", True),
    ("the back left one", True),
])
def test_back_is_a_place_only_after_a_determiner_preposition_or_degree(said: str, kept_back: bool) -> None:
    from whichone.language.grounding.lead_in import plain_returns

    assert ("back" in plain_returns(tokens(said))) is kept_back


@pytest.mark.parametrize(("request_", "wanted"), [
    ("whose keys are these?", {"keys-1"}),
    ("whose tongs are those", {"tongs-1"}),
])
def test_asking_whose_a_thing_is_names_the_thing(grounder: Grounder, request_: str, wanted: set[str]) -> None:
    assert kept(grounder.ground(request_, TABLE)) == wanted


@pytest.mark.parametrize(("request_", "dirty", "clean"), [
    ("the plate needs a rinse", "plate-1", "plate-2"),
    ("this toothbrush needs a scrub", "brush-1", "brush-2"),
    ("my plate needs a wipe, can you grab it", "plate-1", "plate-2"),
])
def test_needing_a_rinse_wipe_or_scrub_means_dirty(grounder: Grounder, request_: str, dirty: str,
                                                   clean: str) -> None:
    found = kept(grounder.ground(request_, TABLE))
    assert dirty in found and clean not in found


def test_what_the_speaker_did_to_a_named_thing_names_it(grounder: Grounder) -> None:
    """'I just used that toothbrush, can you put it away': the toothbrush, not a drink."""
    found = kept(grounder.ground("I just used that toothbrush, can you put it away", TABLE))
    assert found == {"brush-1", "brush-2"}


def test_the_clause_beside_a_pointer_becomes_the_asking_one() -> None:
    from whichone.language.grounding import clauses
    from whichone.language.grounding.pointing import pointed_subjects

    found = pointed_subjects([clauses.Clause("i just set that red bull down", "states"),
                              clauses.Clause("pass it over", "reference")])
    assert found[0] == clauses.Clause("that red bull down", "asks")
    assert found[1].role == "reference"
