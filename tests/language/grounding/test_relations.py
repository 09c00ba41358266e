"""Relations on a scene as read: one the scene never states for any object leaves none out.

A reading that lists cups and pens but never says what is in what has not said no cup
holds the pens: "the cup with the pens" keeps the cups, unsure. A scene that does state
its holdings still decides.
"""

from __future__ import annotations

import pytest
from grounding_help import objects_scene as scene

from whichone.language.grounding import Grounder, make_grounder
from whichone.language.wordnet import wordnet_installed

DESK = scene("""\
  - {id: cup-1, category: cup, position: [0.0, 0.4, 0.05]}
  - {id: cup-2, category: cup, position: [0.2, 0.4, 0.05]}
  - {id: pens, category: pens, position: [0.4, 0.4, 0.05]}
  - {id: knife, category: knife, position: [0.6, 0.4, 0.01]}
  - {id: apple, category: apple, position: [0.8, 0.4, 0.04]}
""")


def test_a_mark_the_scene_lists_no_object_for_leaves_no_cup_out(grounder: Grounder) -> None:
    found = grounder.ground("the cup with lipstick on", DESK)
    assert found.candidates == ("cup-1", "cup-2")
    assert set(found.unsure) == {"cup-1", "cup-2"}


def test_a_holding_the_scene_never_states_leaves_no_cup_out(grounder: Grounder) -> None:
    found = grounder.ground("the cup with the pens", DESK)
    assert found.candidates == ("cup-1", "cup-2") and set(found.unsure) == {"cup-1", "cup-2"}


def test_a_holding_the_scene_does_state_still_decides(grounder: Grounder) -> None:
    held = scene("""\
  - {id: cup-1, category: cup, position: [0.0, 0.4, 0.05]}
  - {id: cup-2, category: cup, position: [0.2, 0.4, 0.05]}
  - {id: pens, category: pens, position: [0.2, 0.4, 0.08], in: cup-2}
""")
    assert grounder.ground("the cup with the pens", held).candidates == ("cup-2",)


def test_with_nothing_in_it_is_no_unlisted_thing(grounder: Grounder) -> None:
    assert "cup-1" not in grounder.ground("the cup with nothing in it", DESK).unsure


def test_on_there_is_where_the_user_looks(grounder: Grounder) -> None:
    found = grounder.ground("careful, is there anything sharp on there? I need to cut this", DESK)
    assert "knife" in found.candidates and "apple" not in found.candidates


TOWERS = scene("""\
  - {id: a1, category: block, position: [0.0, 0.4, 0.02]}
  - {id: a2, category: block, position: [0.0, 0.4, 0.06], rests_on: a1}
  - {id: b1, category: block, position: [0.3, 0.4, 0.02]}
  - {id: b2, category: block, position: [0.3, 0.4, 0.06], rests_on: b1}
  - {id: b3, category: block, position: [0.3, 0.4, 0.10], rests_on: b2}
""")


@pytest.mark.skipif(not wordnet_installed(), reason="WordNet not installed: apt-get install -y wordnet-base")
def test_the_bottom_block_of_a_tower_the_scene_lists_no_object_for() -> None:
    found = make_grounder("rules").ground("the bottom block of the tall tower", TOWERS)
    assert found.candidates == ("a1", "b1")  # which tower is the tall one is left to the questions


@pytest.mark.skipif(not wordnet_installed(), reason="WordNet not installed: apt-get install -y wordnet-base")
def test_in_a_pile_the_scene_lists_no_object_for_leaves_none_out() -> None:
    found = make_grounder("rules").ground("a block in the left pile", TOWERS)
    assert set(found.candidates) == {"a1", "a2", "b1", "b2", "b3"}
    assert set(found.unsure) == set(found.candidates)
