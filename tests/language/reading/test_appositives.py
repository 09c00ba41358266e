"""Appositive descriptions (`appositives`): 'five buns, currant ones' describes the buns."""

from __future__ import annotations

from whichone.language.reading import make_reader


def test_adjectives_ending_in_ones_after_a_plural_describe_it() -> None:
    """'three vases, green ones, and a bowl': green vases, one bowl (no head borrowed from it)."""
    reading = make_reader("rules").read("Three vases, green ones, and a bowl.")
    vases = [o for o in reading.scene.objects if o.category == "vase"]
    bowls = [o for o in reading.scene.objects if o.category == "bowl"]
    assert [o.attributes.get("color") for o in vases] == ["green"] * 3
    assert len(bowls) == 1 and dict(bowls[0].attributes) == {}


def test_a_flavour_before_ones_is_a_flavour_not_a_thing() -> None:
    reading = make_reader("rules").read("A tray with three muffins on it, the lemon ones.")
    assert sorted(o.category for o in reading.scene.objects) == ["muffin"] * 3 + ["tray"]
    assert {o.attributes.get("flavor") for o in reading.scene.objects if o.category == "muffin"} == {"lemon"}


def test_counted_ones_are_members_not_a_description() -> None:
    """'two jugs, a tall one and a short one': two jugs of two sizes, the tall one the larger."""
    reading = make_reader("rules").read("Two jugs, a tall one and a short one.")
    jugs = sorted((o for o in reading.scene.objects if o.category == "jug"), key=lambda o: o.position[0])
    sizes = [o.attributes.get("size") for o in jugs]
    assert len(jugs) == 2 and isinstance(sizes[0], int) and isinstance(sizes[1], int) and sizes[0] > sizes[1]
