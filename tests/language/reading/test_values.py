"""Attribute values of expanded objects (`values`): ordinal values only where they rank."""

from __future__ import annotations

from whichone.language.reading import make_reader


def test_a_size_said_alike_of_every_object_of_a_kind_is_no_rank() -> None:
    reading = make_reader("rules").read("Three small bowls in a row, and two jugs: a big one and a small one.")
    bowls = [o for o in reading.scene.objects if o.category == "bowl"]
    jugs = sorted((o for o in reading.scene.objects if o.category == "jug"), key=lambda o: o.position[0])
    assert len(bowls) == 3 and all("size" not in o.attributes for o in bowls)
    sizes = [o.attributes.get("size") for o in jugs]
    assert None not in sizes and len(set(sizes)) == 2
