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


def test_contents_are_said_in_the_number_the_text_gives_them() -> None:
    reading = make_reader("rules").read(
        "A jar of buttons, a tin of tomatoes, a cup of tea and a plastic box of cherry tomatoes."
    )
    held = {o.category: o.attributes.get("contents") for o in reading.scene.objects if o.category != "box"}
    assert held == {"jar": "buttons", "tin": "tomatoes", "cup": "tea"}
    box = next(o for o in reading.scene.objects if o.category == "box")
    assert box.attributes.get("contents") == "cherry tomatoes"


def test_contents_said_in_the_singular_somewhere_stay_singular() -> None:
    reading = make_reader("rules").read("A bowl of cherries. The cherry on top is red.")
    bowl = next(o for o in reading.scene.objects if o.category == "bowl")
    assert bowl.attributes.get("contents") in ("cherry", None)


def test_a_code_in_a_brands_place_is_the_kind_or_grade_it_gives() -> None:
    reading = make_reader("rules").read("Four AA batteries, two HB pencils and a box of Duracell AA batteries.")
    said = {(o.category, tuple(sorted(o.attributes.items()))) for o in reading.scene.objects}
    assert ("battery", (("kind", "aa"),)) in said
    assert ("pencil", (("grade", "hb"),)) in said
    assert ("box", (("brand", "duracell"), ("contents", "aa batteries"))) in said


def test_a_value_given_to_some_of_a_group_without_saying_which_is_assumed() -> None:
    reading = make_reader("rules").read("4 pint glasses, 2 of lager, 1 empty.")
    glasses = [o for o in reading.scene.objects if o.category == "glass"]
    assert sorted(str(o.attributes.get("contents")) for o in glasses) == ["None", "None", "lager", "lager"]
    assert {"attr:contents", "attr:state"} <= reading.assumed_features
    assert any("which contents was not said" in a for a in reading.assumptions)


def test_a_comparative_said_of_one_of_two_ranks_the_other_opposite() -> None:
    reading = make_reader("rules").read("Two mugs, the taller one is red. Two jugs, the smaller one is blue.")
    for category, said in (("mug", "red"), ("jug", "blue")):
        objects = [o for o in reading.scene.objects if o.category == category]
        sizes = {o.attributes.get("color"): o.attributes.get("size") for o in objects}
        assert None not in sizes.values() and len(set(sizes.values())) == 2
        other = next(v for k, v in sizes.items() if k != said)
        assert isinstance(other, int) and isinstance(sizes[said], int)
        assert (sizes[said] > other) == (category == "mug")


def test_a_binding_word_is_the_kind_of_book() -> None:
    reading = make_reader("rules").read("A paperback and two hardbacks.")
    kinds = sorted(str(o.attributes.get("kind")) for o in reading.scene.objects)
    assert kinds == ["hardback", "hardback", "paperback"]
    assert all("format" not in o.attributes for o in reading.scene.objects)


def test_contents_as_written_after_a_misspelling_and_for_an_ie_plural() -> None:
    """'a tin of nials' holds nails, as the corrected text gives them; 'brownies' are not 'browny'."""
    reading = make_reader("rules").read("On the shelf: a tin of nials, a box of brownies and a torch.")
    held = {o.category: o.attributes.get("contents") for o in reading.scene.objects}
    assert held["tin"] == "nails"
    assert held["box"] == "brownies"


def test_a_glass_of_a_wines_colour_holds_that_wine() -> None:
    reading = make_reader("rules").read("A glass of white, a carafe of red and a jug of milk.")
    held = {o.category: o.attributes.get("contents") for o in reading.scene.objects}
    assert held == {"glass": "white wine", "carafe": "red wine", "jug": "milk"}
