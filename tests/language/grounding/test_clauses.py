"""Splitting a request into clauses (`grounding.clauses.split`), and reading a side after a place word."""

from __future__ import annotations

from whichone.language.grounding import make_grounder
from whichone.language.grounding.clauses import split
from whichone.language.reading import make_reader
from whichone.pipeline import grounding_scene


def test_an_apposition_refines_a_bare_noun_phrase_only() -> None:
    assert split("that soda, the diet one") == ["that diet soda"]
    for said in ("the mug on the left, the blue one", "a bottle of water, the big one",
                 "a cup please, the blue one"):
        (whole,) = split(said)
        assert "blue left" not in whole and "big water" not in whole and "blue please" not in whole, whole


def test_a_side_after_middle_or_centre_is_still_a_side() -> None:
    read = make_reader("rules").read("A red mug of coffee on the left, an empty blue mug in the middle "
                                     "and a hot cup of tea on the right. A knife and a tray.")
    scene = grounding_scene(read)
    mugs = {o.id for o in scene.objects if o.category == "mug"}
    for request in ("any mug middle left", "any mug centre left"):
        found = set(make_grounder("rules").ground(request, scene).candidates)
        assert found and found <= mugs, (request, found)
