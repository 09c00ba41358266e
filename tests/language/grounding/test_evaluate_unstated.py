"""Recall first on a scene as read: what the scene never states for any object is unknown.

A reading that found five markers but the colour of only one has not said the others are
not red: "a red marker" keeps them, unsure, and the questions sort it out. Only what the
scene does state (a black marker is not red) leaves an object out.
"""

from __future__ import annotations

import pytest
from grounding_help import objects_scene as scene

from whichone.language.grounding import Grounder, make_grounder
from whichone.language.wordnet import wordnet_installed

MARKERS = scene("""\
  - {id: m1, category: marker, position: [0.0, 0.4, 0.01]}
  - {id: m2, category: marker, position: [0.1, 0.4, 0.01]}
  - {id: m3, category: marker, position: [0.2, 0.4, 0.01], color: black}
  - {id: pad, category: notepad, position: [0.3, 0.4, 0.01], color: yellow}
""")


def test_a_colour_no_object_is_said_to_have_keeps_those_whose_colour_is_not_given(grounder: Grounder) -> None:
    found = grounder.ground("a red marker", MARKERS)
    assert found.candidates == ("m1", "m2")
    assert set(found.unsure) == {"m1", "m2"}
    reasons = {v.id: v.reason for v in found.verdicts}
    assert "not red" in reasons["m3"] and "does not say" in reasons["m1"]


def test_a_colour_some_object_has_still_narrows_to_it(grounder: Grounder) -> None:
    assert grounder.ground("the black marker", MARKERS).candidates == ("m3",)


def test_a_colour_that_is_a_value_elsewhere_is_still_a_colour(grounder: Grounder) -> None:
    # 'yellow' is the notepad's value: for the markers it is a colour none of them is said to have
    found = grounder.ground("the yellow marker", MARKERS)
    assert found.candidates == ("m1", "m2")
    assert "m3" in found.excluded


def test_a_colour_the_scene_gives_for_none_of_its_kind_marks_them_unsure(grounder: Grounder) -> None:
    plain = scene("""\
  - {id: n1, category: notebook, position: [0.0, 0.4, 0.01]}
  - {id: n2, category: notebook, position: [0.1, 0.4, 0.01]}
  - {id: cup, category: cup, position: [0.3, 0.4, 0.05], color: green}
""")
    found = grounder.ground("the green notebook", plain)
    assert found.candidates == ("n1", "n2")
    assert set(found.unsure) == {"n1", "n2"}


def test_the_red_one_keeps_things_of_a_kind_whose_colours_were_read_for_some(grounder: Grounder) -> None:
    # the markers' colours were read for one of them: "the red one" may be another marker;
    # the notepad's colour was read, and no other notepad's, so it is left out
    found = grounder.ground("the red one", MARKERS)
    assert found.candidates == ("m1", "m2")


@pytest.mark.skipif(not wordnet_installed(), reason="WordNet not installed: apt-get install -y wordnet-base")
def test_a_jar_whose_contents_are_not_given_may_hold_the_spice(grounder: Grounder) -> None:
    jars = scene("""\
  - {id: j1, category: jar, position: [0.0, 0.4, 0.05]}
  - {id: j2, category: jar, contents: honey, position: [0.1, 0.4, 0.05]}
  - {id: spoon, category: spoon, position: [0.3, 0.4, 0.01]}
""")
    found = make_grounder("rules").ground("some cinnamon", jars)
    assert "j1" in found.unsure and "j2" not in found.candidates and "spoon" not in found.candidates


def test_a_tube_named_for_its_contents_holds_them(grounder: Grounder) -> None:
    shelf = scene("""\
  - {id: paste, category: toothpaste tube, position: [0.0, 0.4, 0.02]}
  - {id: brush, category: toothbrush, position: [0.2, 0.4, 0.01]}
""")
    assert make_grounder("rules").ground("the toothpaste", shelf).candidates == ("paste",)
